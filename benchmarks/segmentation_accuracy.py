"""Vision's object masks against the renderer's, in clutter: how often the offline segmenter finds each
of the plan's objects, and how well.

    .venv/bin/python benchmarks/segmentation_accuracy.py --tasks salt drawer --layouts 30 --seed 1000 \\
        --distractors 4 --json out/segmentation.json

For each task: the bundled demo's plan (its objects' appearances), then on layouts ``--seed`` …
``--seed + --layouts - 1`` with ``--distractors`` clutter objects (every second one coloured like a task
object), :class:`~okami_expert.scene_segmentation.ClusterSegmenter` on the head camera's RGB-D and the
robot's own pixels; each mask scored by IoU, precision and recall against the renderer's segmentation
(which the segmenter never reads). Prints median / min per object, the layouts below 0.5 IoU, and the
segmentation time per frame.
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

import numpy as np

os.environ.setdefault("MUJOCO_GL", "egl")


def main(argv: list[str] | None = None) -> int:
    import okami_envs
    from okami_envs.human.bundled import default_demo
    from okami_expert.localization import plan_appearances
    from okami_expert.planner import Planner
    from okami_expert.scene_segmentation import ClusterSegmenter, RGBDFrame, robot_pixels

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--tasks", nargs="+", default=["salt", "drawer"])
    p.add_argument("--layouts", type=int, default=30)
    p.add_argument("--seed", type=int, default=1000, help="first layout seed")
    p.add_argument("--distractors", type=int, default=4)
    p.add_argument("--json", type=Path, default=None)
    args = p.parse_args(argv)

    rows = []
    for task in args.tasks:
        looks = plan_appearances(Planner().plan_file(default_demo(task, noise=0.0)))
        seg = ClusterSegmenter(looks)
        env = okami_envs.make_env(task, obs_type="state", distractors=args.distractors)
        for seed in range(args.seed, args.seed + args.layouts):
            env.reset(seed=seed)
            t0 = time.perf_counter()
            out = env.render_camera(depth=True, rgb=True)
            cam = env.camera_params()
            robot = robot_pixels(out["depth"], env.render_robot_depth())
            masks = seg.segment(RGBDFrame(out["rgb"], out["depth"], cam.K, cam.T_world_camera, robot), list(looks))
            ms = 1000 * (time.perf_counter() - t0)
            truth = env.render_camera(segmentation=True, rgb=False)["segmentation"]
            for name in looks:
                t = truth == env.instance_names.index(name)
                m = masks.get(name, np.zeros_like(t))
                inter = float((m & t).sum())
                rows.append(
                    {
                        "task": task,
                        "seed": seed,
                        "object": name,
                        "iou": inter / max(float((m | t).sum()), 1.0),
                        "precision": inter / max(float(m.sum()), 1.0),
                        "recall": inter / max(float(t.sum()), 1.0),
                        "ms": ms,
                    }
                )
        env.close()

    print(
        f"{'task':7s} {'object':8s} {'n':>3s}  IoU median / min   precision min   recall min   < 0.5 IoU (seeds)"
        "   ms/frame"
    )
    for task, obj in sorted({(r["task"], r["object"]) for r in rows}):
        sel = [r for r in rows if (r["task"], r["object"]) == (task, obj)]
        iou = np.array([r["iou"] for r in sel])
        bad = [r["seed"] for r in sel if r["iou"] < 0.5]
        print(
            f"{task:7s} {obj:8s} {len(sel):3d}  {np.median(iou):.3f} / {iou.min():.3f}        "
            f"{min(r['precision'] for r in sel):.3f}          {min(r['recall'] for r in sel):.3f}        "
            f"{bad or '-'}   {np.median([r['ms'] for r in sel]):.0f}"
        )
    if args.json:
        from okami_envs.cli import write_json

        write_json(Path(args.json), rows)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
