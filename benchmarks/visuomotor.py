"""The visuomotor figure: OKAMI rollouts → ACT + DINOv2 → success on held-out layouts, with the compute.

    .venv/bin/python benchmarks/visuomotor.py --task drawer --rollouts 100 --config tiny --minutes 120 \\
        --eval-episodes 50 --json results/visuomotor_drawer.json

Per task: ``okami-generate`` (``--rollouts`` attempts from the bundled demo, successes kept; reused when
``--dataset`` names an existing one), ``okami-train`` for ``--steps`` or until ``--minutes`` of wall time
(whichever is first; LeRobot's loop, checkpoints every ``--save-freq``), then ``okami-eval`` on
``--eval-episodes`` layouts after the dataset's seeds (or from ``--eval-seed``: rows trained on datasets of
different sizes evaluated on the same layouts). Prints and writes the success rate with its 95%
interval, how the episodes ended, the device, the steps trained, the wall times and whether the backbone was
pretrained.
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import subprocess
import sys
import time
from collections import Counter
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")
BIN = Path(sys.executable).parent


def _run(cmd: list[str], minutes: float | None = None) -> tuple[int, float]:
    """Run a command, passing its output through; stop it (SIGINT, then SIGKILL) after ``minutes``."""
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, start_new_session=True)
    try:
        rc = proc.wait(timeout=None if minutes is None else minutes * 60)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGINT)
        try:
            rc = proc.wait(timeout=120)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            rc = proc.wait()
    return rc, time.perf_counter() - t0


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--task", required=True)
    p.add_argument("--rollouts", type=int, default=100)
    p.add_argument("--dataset", type=Path, default=None, help="an existing okami-generate dataset to reuse")
    p.add_argument("--config", default="paper", choices=["paper", "tiny"])
    p.add_argument("--steps", type=int, default=100_000)
    p.add_argument("--minutes", type=float, default=120.0, help="training wall-time budget")
    p.add_argument("--save-freq", type=int, default=500)
    p.add_argument("--device", default="auto")
    p.add_argument("--backbone-weights", type=Path, default=None)
    p.add_argument("--eval-episodes", type=int, default=50)
    p.add_argument(
        "--eval-seed", type=int, default=None, help="first evaluation layout (default: after the dataset's seeds)"
    )
    p.add_argument("--workers", type=int, default=None, help="okami-generate workers")
    p.add_argument("--num-workers", type=int, default=1, help="training DataLoader workers (video decoding)")
    p.add_argument("--work", type=Path, default=Path("out/visuomotor"))
    p.add_argument("--json", type=Path, default=None)
    args = p.parse_args()

    work = args.work / args.task
    res: dict = {"task": args.task, "config": args.config}
    dataset = args.dataset or work / "dataset"
    if args.dataset is None:
        cmd = [str(BIN / "okami-generate"), "--task", args.task, "--episodes", str(args.rollouts)]
        cmd += ["--out", str(dataset), "--resume"] + (["--workers", str(args.workers)] if args.workers else [])
        rc, res["generate_wall_s"] = _run(cmd)
        if rc:
            return rc
    summary = json.loads((dataset / "okami" / "summary.json").read_text())
    res["dataset"] = {k: summary[k] for k in ("attempts", "successes", "kept", "frames_kept")}
    run = work / f"run_{args.config}"
    cmd = [str(BIN / "okami-train"), "--dataset", str(dataset), "--config", args.config, "--steps", str(args.steps)]
    cmd += ["--device", args.device, "--out", str(run), "--save-freq", str(args.save_freq)]
    cmd += ["--num-workers", str(args.num_workers)]
    if args.backbone_weights:
        cmd += ["--backbone-weights", str(args.backbone_weights)]
    if (run / "checkpoints" / "last").exists():
        cmd += ["--resume"]
    rc, res["train_wall_s"] = _run(cmd, args.minutes)
    last = run / "checkpoints" / "last" / "training_state" / "training_step.json"
    if not last.is_file():
        print("visuomotor: no checkpoint was written (raise --minutes or lower --save-freq)", file=sys.stderr)
        return 1
    res["train_steps"] = json.loads(last.read_text())["step"]
    ev = work / f"eval_{args.config}.json"
    cmd = [str(BIN / "okami-eval"), "--policy", str(run), "--task", args.task, "--episodes", str(args.eval_episodes)]
    cmd += ["--device", args.device, "--json", str(ev)]
    cmd += [] if args.eval_seed is None else ["--seed", str(args.eval_seed)]
    rc, res["eval_wall_s"] = _run(cmd)
    if rc:
        return rc
    e = json.loads(ev.read_text())
    res.update({k: e[k] for k in ("success_rate", "ci95", "device", "backbone_init")})
    res["eval_seeds"] = [r["seed"] for r in e["episodes"]]
    res["eval_outcomes"] = dict(Counter(r["outcome"] for r in e["episodes"]))  # how the episodes ended
    k = sum(r["success"] for r in e["episodes"])
    print(
        f"{args.task}: ACT + DINOv2 ({args.config}, {res['backbone_init']}) trained {res['train_steps']} steps in "
        f"{res['train_wall_s'] / 60:.1f} min on {res['device']} on {res['dataset']['kept']} OKAMI rollouts → "
        f"{k}/{len(e['episodes'])} = {100 * e['success_rate']:.0f}% (95% CI {100 * e['ci95'][0]:.0f}–"
        f"{100 * e['ci95'][1]:.0f}%) on held-out layouts"
    )
    if args.json:
        from okami_envs.cli import write_json

        write_json(Path(args.json), res)
    return 0


if __name__ == "__main__":
    sys.exit(main())
