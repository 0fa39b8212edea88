"""``okami-record-demo``: record a synthetic human demonstration of a task to a demo file, with an mp4
preview and a PNG contact sheet beside it.

    okami-record-demo --task drawer --demonstrator 1 --seed 0 --out demos/drawer.hdf5

Without ``--out`` the demo goes to the bundled-default cache (``$OKAMI_CACHE`` or
``~/.cache/okami/demos``), which :func:`default_demo` also fills on first use, deterministically.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

import numpy as np

from okami_envs.human.demo_file import FORMAT_VERSION, HumanDemo, write_demo


def cache_dir() -> Path:
    return Path(os.environ.get("OKAMI_CACHE", Path.home() / ".cache" / "okami")) / "demos"


def default_demo_path(task: str, demonstrator: int = 1, seed: int = 0) -> Path:
    from okami_envs.human.demo_scene import SCENE_REVISION

    return cache_dir() / f"{task}_d{demonstrator}_s{seed}_v{FORMAT_VERSION}r{SCENE_REVISION}.hdf5"


def record(task: str, demonstrator: int, seed: int, out: Path, show_progress: bool = True, noise: float = 0.0, distractors: int = 0) -> tuple[Path, dict]:
    """Record one demo to ``out`` (+ ``.mp4`` and ``_sheet.png``); returns the path and the ground truth.
    ``noise`` > 0 applies :mod:`okami_envs.human.noise` to the motion track (the video stays exact);
    the exact track is kept in the ground truth as ``joints_T_world_exact``. ``distractors`` clutter
    objects stand on the table, laid out as in ``Okami<Task>-v0(distractors=…)`` for the same seed."""
    from okami_envs.human.demo_scene import DemoScene
    from okami_envs.human.demonstrator import PRESETS, Recorder
    from okami_envs.tasks import TASKS
    from okami_envs.video import write_mp4

    if task not in TASKS:
        raise ValueError(f"unknown task {task!r}; valid: {sorted(TASKS)}")
    if demonstrator not in PRESETS:
        raise ValueError(f"unknown demonstrator {demonstrator}; valid: {sorted(PRESETS)}")
    dem = PRESETS[demonstrator]
    scene = DemoScene(TASKS[task], dem.shape, distractors=distractors)
    scene.reset(seed)
    demo, gt = Recorder(scene, dem, show_progress=show_progress).run(scene.task.human_demo_script(scene))
    disturbed = [d["name"] for d in scene.distractors if np.abs(gt[f"traj_{d['name']}"] - gt[f"traj_{d['name']}"][0]).max() > 0.01]
    gt.update({"task_success": bool(scene.task.success(scene.model, scene.data)), "seed": seed, "demonstrator": demonstrator, "noise": noise,
               "distractors": distractors, "disturbed_distractors": disturbed})  # the person's hand knocked these (a flawed demo)
    demo.meta.update({"seed": seed, "noise_level": noise, "distractors": distractors})
    if noise > 0:
        from okami_envs.human.noise import apply_reconstruction_noise

        gt["joints_T_world_exact"] = demo.joints_T_world.astype(np.float32)
        demo.joints_T_world, demo.hand_keypoints = apply_reconstruction_noise(demo.joints_T_world, noise, seed=seed)
    scene.close()
    path = write_demo(out, demo, ground_truth=gt)
    write_mp4(out.with_suffix(".mp4"), demo.rgb, fps=int(demo.fps))
    contact_sheet(demo, gt, out.with_name(out.stem + "_sheet.png"))
    return path, gt


def contact_sheet(demo: HumanDemo, gt: dict, path: Path, n: int = 8) -> Path:
    """A 2-row grid of frames, each labelled with its frame number and the ground-truth step."""
    import cv2
    import imageio.v3 as iio

    idx = np.linspace(0, demo.n_frames - 1, n).astype(int)
    tiles = []
    for i in idx:
        img = demo.rgb[i].copy()
        step = next((s for s in gt.get("steps", []) if s["start_frame"] <= i <= s["end_frame"]), None)
        label = f"#{i} {step['kind']} {step['target']}" if step else f"#{i}"
        cv2.putText(img, label, (4, 14), cv2.FONT_HERSHEY_SIMPLEX, 0.4, (255, 255, 255), 1, cv2.LINE_AA)
        tiles.append(img)
    rows = [np.concatenate(tiles[k : k + n // 2], axis=1) for k in (0, n // 2)]
    path.parent.mkdir(parents=True, exist_ok=True)
    iio.imwrite(path, np.concatenate(rows, axis=0))
    return path


def default_demo(task: str) -> Path:
    """The bundled default demo of ``task`` (demonstrator 1, seed 0), recorded on first use and cached."""
    path = default_demo_path(task)
    if not path.exists():
        record(task, 1, 0, path)
    return path


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="okami-record-demo", description=__doc__.splitlines()[0])
    p.add_argument("--task", required=True)
    p.add_argument("--demonstrator", type=int, default=1, help="preset 1–3 (body size and speed)")
    p.add_argument("--seed", type=int, default=0, help="layout seed (the same seed gives the same layout as Okami<Task>-v0)")
    p.add_argument("--out", type=Path, default=None, help="demo file (.hdf5); default: the bundled-default cache")
    p.add_argument("--noise", type=float, default=0.0,
                   help="reconstruction-noise level on the motion track: 0 exact, 1 typical SLAHMR/HaMeR error (8 mm jitter, 8° wrist bias, 5 mm fingers, lag)")
    p.add_argument("--distractors", type=int, default=0, help="clutter objects on the table (0–8), as in the env's distractors=")
    args = p.parse_args(argv)
    if args.out is None and args.distractors:
        p.error("--distractors needs --out (the bundled-default cache holds clutter-free demos)")
    out = args.out or default_demo_path(args.task, args.demonstrator, args.seed)
    t0 = time.perf_counter()
    path, gt = record(args.task, args.demonstrator, args.seed, out, noise=args.noise, distractors=args.distractors)
    steps = ", ".join(f"{s['kind']} {s['start_frame']}–{s['end_frame']}" for s in gt["steps"])
    print(f"{path}: {args.task}, demonstrator {args.demonstrator}, seed {args.seed}, success {gt['task_success']}, "
          f"{gt['steps'][-1]['end_frame'] + 1}+ frames in {time.perf_counter() - t0:.1f} s; steps: {steps}")
    print(f"preview {out.with_suffix('.mp4')}, contact sheet {out.with_name(out.stem + '_sheet.png')}")
    print(json.dumps({"task_success": gt["task_success"]}))
    return 0 if gt["task_success"] else 1


if __name__ == "__main__":
    sys.exit(main())
