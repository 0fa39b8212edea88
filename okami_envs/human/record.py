"""Recording a synthetic human demonstration of a task to a demo file, with an mp4 preview and a PNG
contact sheet beside it (the ``okami-record-demo`` command is :mod:`okami_envs.cli_record_demo`)."""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from okami_envs.human.demo_file import HumanDemo, write_demo


@dataclass
class Recording:
    """One run of a task's demonstration script in a demo scene: the scene as the person left it (open;
    ``scene.close()`` frees its renderer), the script, the demo and its ground truth."""

    scene: Any
    script: list
    demo: HumanDemo
    ground_truth: dict[str, Any]


def perform(task: str, demonstrator: int, seed: int, show_progress: bool = True, distractors: int = 0) -> Recording:
    """Lay out the demo scene of ``task`` for layout ``seed`` (``distractors`` clutter objects, as in
    ``Okami<Task>-v0(distractors=…)``) and have demonstrator preset ``demonstrator`` perform the task's
    script, filmed; the exact motion track, no reconstruction noise."""
    from okami_envs.human.demo_scene import DemoScene
    from okami_envs.human.demonstrator import PRESETS, Recorder
    from okami_envs.tasks import TASKS

    if task not in TASKS:
        raise ValueError(f"unknown task {task!r}; valid: {sorted(TASKS)}")
    if demonstrator not in PRESETS:
        raise ValueError(f"unknown demonstrator {demonstrator}; valid: {sorted(PRESETS)}")
    dem = PRESETS[demonstrator]
    scene = DemoScene(TASKS[task], dem.shape, distractors=distractors)
    scene.reset(seed)
    script = scene.task.human_demo_script(scene)
    demo, gt = Recorder(scene, dem, show_progress=show_progress).run(script)
    disturbed = [
        d.name for d in scene.distractors if np.abs(gt[f"traj_{d.name}"] - gt[f"traj_{d.name}"][0]).max() > 0.01
    ]
    gt.update(
        {
            "task_success": bool(scene.task.success(scene.model, scene.data)),
            "seed": seed,
            "demonstrator": demonstrator,
            "distractors": distractors,
            "disturbed_distractors": disturbed,
        }
    )  # the person's hand knocked these (a flawed demo)
    demo.meta.update({"seed": seed, "distractors": distractors})
    return Recording(scene, script, demo, gt)


def save(recording: Recording, out: Path, noise: float = 0.0, mask_noise: float = 0.0) -> tuple[Path, dict]:
    """Write a recording to ``out`` (+ ``.mp4`` preview and ``_sheet.png``); returns the path and the ground
    truth written. ``noise`` > 0 applies :mod:`okami_envs.human.noise` to the motion track (the exact
    track is kept in the ground truth as ``joints_T_world_exact``), ``mask_noise`` > 0 to the instance
    masks (boundaries eroded or dilated, a few frames' masks lost, as a video segmenter gives them); the
    RGB-D video stays exact. The recording itself is left as it was."""
    from okami_envs.video import write_mp4

    demo = replace(recording.demo, meta={**recording.demo.meta, "noise_level": noise, "mask_noise_level": mask_noise})
    gt = {**recording.ground_truth, "noise": noise, "mask_noise": mask_noise}
    if noise > 0:
        from okami_envs.human.noise import apply_reconstruction_noise

        gt["joints_T_world_exact"] = demo.joints_T_world.astype(np.float32)
        joints, kps = apply_reconstruction_noise(demo.joints_T_world, noise, seed=int(gt["seed"]))
        demo = replace(demo, joints_T_world=joints, hand_keypoints=kps)
    if mask_noise > 0 and demo.instance_ids is not None:
        from okami_envs.human.noise import apply_mask_noise

        names = demo.id_to_name or {}
        keep = tuple(sorted(i for i, n in names.items() if n in ("background", "table"))) or (0,)
        demo = replace(demo, instance_ids=apply_mask_noise(demo.instance_ids, mask_noise, int(gt["seed"]), keep))
    path = write_demo(out, demo, ground_truth=gt)
    write_mp4(out.with_suffix(".mp4"), demo.rgb, fps=int(demo.fps))
    contact_sheet(demo, gt, out.with_name(out.stem + "_sheet.png"))
    return path, gt


def record(
    task: str,
    demonstrator: int,
    seed: int,
    out: Path,
    show_progress: bool = True,
    noise: float = 0.0,
    distractors: int = 0,
    mask_noise: float = 0.0,
) -> tuple[Path, dict]:
    """:func:`perform` then :func:`save`: one demo to ``out``; returns the path and the ground truth."""
    recording = perform(task, demonstrator, seed, show_progress=show_progress, distractors=distractors)
    recording.scene.close()
    return save(recording, out, noise=noise, mask_noise=mask_noise)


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
