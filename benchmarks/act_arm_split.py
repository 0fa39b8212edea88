"""Which arm a trained policy works with, against the arm the OKAMI expert would take, per held-out layout.

    .venv/bin/python benchmarks/act_arm_split.py --eval out/visuomotor100c/eval_heldout.json \\
        --dataset out/visuomotor100/drawer_dataset

Reads an ``okami-eval`` JSON (its episodes' seeds, successes, final metrics and ``arm_travel_rad``: the
commanded joint path of each arm) and the dataset the policy was trained on (its plan, in
``okami/plan``). For every evaluated seed it asks the expert, on that layout, which arm it would take (the
demo's, or the mirror-image plan's other arm) with ``--localisation`` (default ground truth: the
question is the layout's, not perception's), then prints the success rate split by that arm and how often
the policy worked with the same arm (the one it moved more). Writes the rows with ``--json``.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")


def expert_arms(dataset: Path, task: str, seeds: list[int], localisation: str) -> dict[int, str]:
    """seed → the arm ('right' / 'left') the OKAMI expert takes on that layout with the dataset's plan."""
    import okami_envs
    from okami_expert.expert import OkamiExpert
    from okami_expert.plan import load_plan

    plan = load_plan(dataset / "okami" / "plan")
    demo_arm = next(s.moving_arm for s in plan.steps if s.moving_arm in ("right", "left"))
    other = {"right": "left", "left": "right"}[demo_arm]
    env = okami_envs.make_env(task, obs_type="state")
    expert = OkamiExpert(plan, env, localisation=localisation)
    out = {}
    for seed in seeds:
        obs, _ = env.reset(seed=seed)
        expert.reset(seed)
        expert.act(obs)
        out[seed] = other if expert.info.get("expert_mirrored") else demo_arm
    env.close()
    return out


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--eval", type=Path, required=True, help="okami-eval --json output")
    p.add_argument("--dataset", type=Path, required=True, help="the okami-generate dataset the policy learnt from")
    p.add_argument("--localisation", default="ground-truth", choices=("vision", "oracle-masks", "ground-truth"))
    p.add_argument("--json", type=Path)
    args = p.parse_args(argv)
    doc = json.loads(args.eval.read_text())
    eps = doc["episodes"]
    if not eps or "arm_travel_rad" not in eps[0]:
        print(
            f"{args.eval}: episodes[0].arm_travel_rad missing (an okami-eval from before it was recorded)",
            file=sys.stderr,
        )
        return 2
    arms = expert_arms(args.dataset, doc["task"], [e["seed"] for e in eps], args.localisation)
    rows = []
    for e in eps:
        travel = e["arm_travel_rad"]
        rows.append(
            {
                "seed": e["seed"],
                "success": e["success"],
                "expert_arm": arms[e["seed"]],
                "policy_arm": max(travel, key=travel.get),
                "arm_travel_rad": travel,
                "final": e.get("final", {}),
            }
        )
    print(f"{doc['task']}: {len(rows)} held-out layouts of {args.eval}")
    for arm in ("right", "left"):
        sub = [r for r in rows if r["expert_arm"] == arm]
        if sub:
            k, n = sum(r["success"] for r in sub), len(sub)
            same = sum(r["policy_arm"] == arm for r in sub)
            print(f"  expert takes the {arm:5} arm: {n:2} layouts, policy succeeds on {k}/{n}, moves it on {same}/{n}")
    agree = [r for r in rows if r["policy_arm"] == r["expert_arm"]]
    if agree:
        k = sum(r["success"] for r in agree)
        print(f"  policy's arm = expert's: {len(agree)}/{len(rows)}, succeeding on {k}/{len(agree)}")
    if args.json:
        from okami_envs.cli import write_json

        write_json(Path(args.json), {"eval": str(args.eval), "dataset": str(args.dataset), "rows": rows})
    return 0


if __name__ == "__main__":
    sys.exit(main())
