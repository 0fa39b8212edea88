"""Plan-generation accuracy and speed on synthetic demos, scored against their ground truth.

    .venv/bin/python benchmarks/plan_accuracy.py                       # every task × demonstrators 1–3 × seeds 0–2
    .venv/bin/python benchmarks/plan_accuracy.py --seeds 7 8 --noise 1 --distractors 4 --json out/plan_acc.json

Demos are recorded on first use into ``--cache`` (default ``$OKAMI_CACHE/bench_demos``) and reused.
Acceptance (issue "Reference plan generation"): ≥ 90% of true boundaries within ±5 frames, ≤ 1
spurious keyframe per demo, every step's segment type, target and reference right, and ≤ 10 s to plan
a 300-frame 320×240 demo (the time of the whole pipeline, file reading included, scaled to 300 frames).
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")


def main(argv: list[str] | None = None) -> int:
    from okami_envs.human.bundled import cache_dir
    from okami_envs.human.demo_file import read_ground_truth
    from okami_envs.human.record import record
    from okami_envs.tasks import TASKS
    from okami_expert.planner import Planner
    from okami_expert.scoring import score_plan

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--tasks", nargs="+", default=sorted(TASKS))
    p.add_argument("--presets", nargs="+", type=int, default=[1, 2, 3])
    p.add_argument("--seeds", nargs="+", type=int, default=[0, 1, 2])
    p.add_argument("--noise", type=float, default=0.0)
    p.add_argument("--distractors", type=int, default=0)
    p.add_argument("--tolerance", type=int, default=5)
    p.add_argument("--cache", type=Path, default=cache_dir().parent / "bench_demos")
    p.add_argument("--json", type=Path, default=None)
    args = p.parse_args(argv)

    rows = []
    planner = Planner()
    for task in args.tasks:
        for preset in args.presets:
            for seed in args.seeds:
                path = args.cache / f"{task}_d{preset}_s{seed}_x{args.distractors}_n{args.noise:g}.hdf5"
                if not path.exists():
                    record(
                        task, preset, seed, path, show_progress=False, noise=args.noise, distractors=args.distractors
                    )
                t0 = time.perf_counter()
                plan = planner.plan_file(path)
                dt = time.perf_counter() - t0
                gt = read_ground_truth(path)
                disturbed = gt.get("disturbed_distractors", [])
                sc = score_plan(plan, gt, tolerance=args.tolerance)
                rows.append(
                    {
                        "task": task,
                        "demonstrator": preset,
                        "seed": seed,
                        "frames": plan.demo["n_frames"],
                        "plan_s": round(dt, 3),
                        "boundaries": sc.n_true,
                        "found": sc.n_found,
                        "spurious": sc.n_spurious,
                        "offsets": sc.offsets,
                        "steps_right": sc.steps_right,
                        "errors": sc.errors,
                        "timing_s": plan.info["timing_s"],
                        "disturbed_distractors": disturbed,
                    }
                )
                r = rows[-1]
                print(
                    f"{task:7s} d{preset} s{seed:<3d} {r['frames']:4d} frames  {dt:5.2f} s  boundaries "
                    f"{sc.n_found}/{sc.n_true}  "
                    f"spurious {sc.n_spurious}  offsets {sc.offsets}  steps "
                    f"{'right' if sc.steps_right else 'WRONG ' + '; '.join(sc.errors)}"
                    + (f"  [the person knocked {', '.join(disturbed)}]" if disturbed else ""),
                    flush=True,
                )
    n_true = sum(r["boundaries"] for r in rows)
    recall = sum(r["found"] for r in rows) / max(n_true, 1)
    worst_spurious = max(r["spurious"] for r in rows)
    steps_right = sum(r["steps_right"] for r in rows)
    per_300 = [r["plan_s"] / r["frames"] * 300 for r in rows]
    summary = {
        "demos": len(rows),
        "noise": args.noise,
        "distractors": args.distractors,
        "tolerance_frames": args.tolerance,
        "boundary_recall": round(recall, 4),
        "max_spurious_per_demo": worst_spurious,
        "demos_with_all_steps_right": steps_right,
        "plan_s_per_300_frames": {"mean": round(sum(per_300) / len(per_300), 2), "max": round(max(per_300), 2)},
    }
    ok = recall >= 0.9 and worst_spurious <= 1 and steps_right == len(rows) and max(per_300) <= 10.0
    clean = [r for r in rows if not r["disturbed_distractors"]]
    if len(clean) < len(rows):
        print(
            f"\n{len(rows) - len(clean)} demos in which the person's hand knocked a distractor (the ground truth does "
            "not know); "
            f"on the other {len(clean)}: boundaries "
            f"{sum(r['found'] for r in clean)}/{sum(r['boundaries'] for r in clean)}, "
            f"worst spurious {max([r['spurious'] for r in clean], default=0)}, all steps right in "
            f"{sum(r['steps_right'] for r in clean)}/{len(clean)}"
        )
        summary["undisturbed"] = {
            "demos": len(clean),
            "boundary_recall": round(sum(r["found"] for r in clean) / max(1, sum(r["boundaries"] for r in clean)), 4),
            "max_spurious_per_demo": max([r["spurious"] for r in clean], default=0),
            "demos_with_all_steps_right": sum(r["steps_right"] for r in clean),
        }
    print(
        f"\n{len(rows)} demos (noise {args.noise:g}, {args.distractors} distractors): boundaries within "
        f"±{args.tolerance} frames "
        f"{sum(r['found'] for r in rows)}/{n_true} = {100 * recall:.1f}%, worst spurious keyframes per demo "
        f"{worst_spurious}, "
        f"all steps right in {steps_right}/{len(rows)}; plan time per 300 frames mean "
        f"{summary['plan_s_per_300_frames']['mean']} s, "
        f"max {summary['plan_s_per_300_frames']['max']} s  →  {'PASS' if ok else 'FAIL'}"
    )
    if args.json:
        from okami_envs.cli import write_json

        write_json(Path(args.json), {"summary": summary, "demos": rows})
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
