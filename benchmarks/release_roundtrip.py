"""The OKAMI release's file set, round trip: a synthetic demo written as the release's pipeline writes its
files (pelvis-relative track in SLAHMR-like axes at its own frame rate, 2D hand keypoints, masks without a
table), loaded back, and planned; placement error against the exact track and the plan against the
native file's.

    .venv/bin/python benchmarks/release_roundtrip.py                          # bundled demos of salt and drawer
    .venv/bin/python benchmarks/release_roundtrip.py --demonstrators 1 2 3 --noise 1 --json out/release.json
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
from pathlib import Path

import numpy as np

os.environ.setdefault("MUJOCO_GL", "egl")


def main(argv: list[str] | None = None) -> int:
    from okami_envs.cli import write_json
    from okami_envs.human import read_demo, skeleton
    from okami_envs.human.bundled import default_demo
    from okami_envs.human.okami_release import load_okami_release_folder, write_okami_release
    from okami_expert.planner import Planner

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--tasks", nargs="+", default=["salt", "drawer"])
    p.add_argument("--demonstrators", type=int, nargs="+", default=[1])
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--noise", type=float, default=0.0, help="motion-track and mask noise of the recorded demos")
    p.add_argument("--track-fps", type=float, default=20.0)
    p.add_argument("--json", type=Path, default=None)
    args = p.parse_args(argv)

    arm = [skeleton.SMPLH_JOINTS.index(f"{s}_{j}") for s in skeleton.HANDS for j in ("shoulder", "elbow", "wrist")]
    rows = []
    print(
        "| demo | track frames / video frames | keypoint error median / max (mm) | arm joints max (mm) | "
        "steps same | boundary shift max (frames) |"
    )
    print("| --- | --- | --- | --- | --- | --- |")
    for task in args.tasks:
        for d in args.demonstrators:
            path = default_demo(task, args.noise, show_progress=False, demonstrator=d, seed=args.seed)
            native = read_demo(path)
            with tempfile.TemporaryDirectory() as tmp:
                folder = write_okami_release(native, Path(tmp) / task, track_fps=args.track_fps)
                demo = load_okami_release_folder(folder, fps=native.fps)
            kp = np.linalg.norm(demo.hand_keypoints - native.hand_keypoints, axis=-1)
            arm_err = np.linalg.norm(demo.joints_T_world[:, arm, :3, 3] - native.joints_T_world[:, arm, :3, 3], axis=-1)
            a, b = Planner().plan(native, "native"), Planner().plan(demo, "release")

            def steps(plan):
                return [(s.segment_type, s.moving_arm, s.target_object, s.reference_object) for s in plan.steps]

            same = steps(a) == steps(b)
            shift = (
                max(abs(x.start_frame - y.start_frame) for x, y in zip(a.steps, b.steps, strict=True)) if same else None
            )
            row = {
                "demo": path.name,
                "track_frames": demo.meta["track_frames"],
                "video_frames": demo.n_frames,
                "keypoint_err_mm": [round(1000 * float(np.median(kp)), 1), round(1000 * float(kp.max()), 1)],
                "arm_err_max_mm": round(1000 * float(arm_err.max()), 1),
                "placement": demo.meta["placement"],
                "steps_same": same,
                "boundary_shift_max": shift,
                "native_keyframes": [s.start_frame for s in a.steps],
                "release_keyframes": [s.start_frame for s in b.steps],
            }
            rows.append(row)
            print(
                f"| {path.name} | {row['track_frames']} / {row['video_frames']} | {row['keypoint_err_mm'][0]} / "
                f"{row['keypoint_err_mm'][1]} | {row['arm_err_max_mm']} | {same} | {shift} |",
                flush=True,
            )
    if args.json:
        write_json(args.json, rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
