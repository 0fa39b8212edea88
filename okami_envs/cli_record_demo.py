"""``okami-record-demo``: record a synthetic human demonstration of a task to a demo file, with an mp4
preview and a PNG contact sheet beside it.

    okami-record-demo --task drawer --demonstrator 1 --seed 0 --out demos/drawer.hdf5

Without ``--out`` the demo goes to the bundled-default cache (``$OKAMI_CACHE`` or
``~/.cache/okami/demos``, see :mod:`okami_envs.human.bundled`). Exit status 0 when the synthetic
person succeeded at the task, 1 when not, 2 on bad input.
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

from okami_envs.cli import ArgumentParser, OutputError, check_writable, non_negative_int, usage_error
from okami_envs.human.bundled import default_demo_path
from okami_envs.human.record import record


def main(argv: list[str] | None = None) -> int:
    p = ArgumentParser(prog="okami-record-demo", description=__doc__.splitlines()[0])
    p.add_argument("--task", required=True)
    p.add_argument("--demonstrator", type=int, default=1, help="preset 1–3 (body size and speed)")
    p.add_argument(
        "--seed",
        type=non_negative_int,
        default=0,
        help="layout seed (the same seed gives the same layout as Okami<Task>-v0)",
    )
    p.add_argument("--out", type=Path, default=None, help="demo file (.hdf5); default: the bundled-default cache")
    p.add_argument(
        "--noise",
        type=float,
        default=0.0,
        help="reconstruction-noise level on the motion track: 0 exact, 1 typical SLAHMR/HaMeR error (8 mm jitter, 8° "
        "wrist bias, 5 mm fingers, lag)",
    )
    p.add_argument(
        "--mask-noise",
        type=float,
        default=0.0,
        help="segmentation-noise level on the instance masks: 0 exact, 1 typical Cutie error (boundaries ±2 px, 3%% "
        "of an object's frames lost)",
    )
    p.add_argument(
        "--distractors", type=int, default=0, help="clutter objects on the table (0–8), as in the env's distractors="
    )
    args = p.parse_args(argv)
    from okami_envs.human.demonstrator import PRESETS
    from okami_envs.tasks import TASKS

    def fail(msg: object) -> int:
        return usage_error(p.prog, msg)

    if args.task not in TASKS:
        return fail(f"unknown task {args.task!r}; valid: {sorted(TASKS)}")
    if args.demonstrator not in PRESETS:
        return fail(f"unknown demonstrator {args.demonstrator}; valid: {sorted(PRESETS)}")
    if not 0 <= args.distractors <= 8:
        return fail(f"--distractors {args.distractors} must be in [0, 8]")
    if args.noise < 0:
        return fail(f"--noise {args.noise} must be 0 or more")
    if args.mask_noise < 0:
        return fail(f"--mask-noise {args.mask_noise} must be 0 or more")
    if args.out is None and args.distractors:
        p.error("--distractors needs --out (the bundled-default cache holds clutter-free demos)")
    out = args.out or default_demo_path(args.task, args.demonstrator, args.seed, args.noise, args.mask_noise)
    try:
        check_writable(out, "--out")
    except OutputError as e:
        return fail(str(e))
    t0 = time.perf_counter()
    path, gt = record(
        args.task,
        args.demonstrator,
        args.seed,
        out,
        noise=args.noise,
        distractors=args.distractors,
        mask_noise=args.mask_noise,
    )
    steps = ", ".join(f"{s['kind']} {s['start_frame']}–{s['end_frame']}" for s in gt["steps"])
    print(
        f"{path}: {args.task}, demonstrator {args.demonstrator}, seed {args.seed}, success {gt['task_success']}, "
        f"{gt['steps'][-1]['end_frame'] + 1}+ frames in {time.perf_counter() - t0:.1f} s; steps: {steps}"
    )
    print(f"preview {out.with_suffix('.mp4')}, contact sheet {out.with_name(out.stem + '_sheet.png')}")
    print(json.dumps({"task_success": gt["task_success"]}))
    return 0 if gt["task_success"] else 1


if __name__ == "__main__":
    sys.exit(main())
