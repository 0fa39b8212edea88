"""Figures of a plan: keypoint speed with the keyframes marked, and a keyframe contact sheet."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from okami_envs.human.demo_file import HumanDemo
from okami_expert.plan import Plan

SEGMENT_COLOURS = {"reach": "#4C72B0", "manipulation": "#DD8452", "release": "#55A868"}
TARGET_RGB, REFERENCE_RGB = (40, 220, 60), (40, 140, 255)


def speed_plot(plan: Plan, path: str | Path) -> Path:
    """PNG: hand speeds (motion track) and object keypoint speeds over time, steps shaded by segment
    type, keyframes as vertical lines."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fps = plan.demo["fps"]
    hs, os_ = plan.arrays["hand_speed_m_s"], plan.arrays["object_speed_m_s"]
    names = [str(n) for n in plan.arrays["object_names"]]
    t = np.arange(hs.shape[0]) / fps
    fig, ax = plt.subplots(figsize=(10, 3.6), dpi=110)
    for s in plan.steps:
        ax.axvspan(
            s.start_frame / fps, (s.end_frame + 1) / fps, color=SEGMENT_COLOURS[s.segment_type], alpha=0.12, lw=0
        )
        label = f"{s.segment_type}\n{s.target_object}" + (f"→{s.reference_object}" if s.reference_object else "")
        ax.text(
            (s.start_frame + s.end_frame) / 2 / fps,
            1.0,
            label,
            transform=ax.get_xaxis_transform(),
            ha="center",
            va="top",
            fontsize=7,
        )
    for k in plan.keyframes[1:]:
        ax.axvline(k / fps, color="k", lw=1, ls="--")
    ax.plot(t, hs[:, 0], lw=1.2, label="left hand")
    ax.plot(t, hs[:, 1], lw=1.2, label="right hand")
    for k, n in enumerate(names):
        ax.plot(t, os_[:, k], lw=1.0, ls=":", label=f"{n} keypoints")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("speed (m/s)")
    ax.set_xlim(0, t[-1])
    ax.set_ylim(0, max(0.1, float(np.percentile(np.concatenate([hs.ravel(), os_.ravel()]), 99.5)) * 1.35))
    ax.legend(fontsize=7, loc="upper right", bbox_to_anchor=(1.0, 0.82))
    ax.set_title(f"{Path(plan.demo['path']).name}: {len(plan.steps)} steps, keyframes {plan.keyframes[1:]}", fontsize=9)
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path)
    plt.close(fig)
    return path


def _overlay(img: np.ndarray, mask: np.ndarray, rgb: tuple[int, int, int]) -> None:
    img[mask] = (0.5 * img[mask] + 0.5 * np.array(rgb)).astype(np.uint8)
    contours, _ = cv2.findContours(mask.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
    cv2.drawContours(img, contours, -1, rgb, 1)


def contact_sheet(plan: Plan, demo: HumanDemo, path: str | Path, scale: int = 2) -> Path:
    """PNG: one row per step, its first and last frame, target (green) and reference (blue) masks
    overlaid, labelled with the step."""
    ids = {n: o["id"] for n, o in plan.objects.items()}
    rows = []
    for i, s in enumerate(plan.steps):
        tiles = []
        for f, when in ((s.start_frame, "start"), (s.end_frame, "end")):
            img = demo.rgb[f].copy()
            if demo.instance_ids is not None:
                if s.target_object in ids:
                    _overlay(img, demo.instance_ids[f] == ids[s.target_object], TARGET_RGB)
                if s.reference_object in ids:
                    _overlay(img, demo.instance_ids[f] == ids[s.reference_object], REFERENCE_RGB)
            img = cv2.resize(img, None, fx=scale, fy=scale, interpolation=cv2.INTER_NEAREST)
            ref = f" -> {s.reference_object} ({s.relation})" if s.reference_object else ""
            for k, line in enumerate(
                (
                    f"step {i} {when}: frame {f}",
                    f"{s.segment_type}, {s.moving_arm} arm",
                    f"target {s.target_object}{ref}",
                )
            ):
                cv2.putText(img, line, (6, 18 + 18 * k), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (0, 0, 0), 3, cv2.LINE_AA)
                cv2.putText(img, line, (6, 18 + 18 * k), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (255, 255, 255), 1, cv2.LINE_AA)
            tiles.append(img)
        rows.append(np.concatenate(tiles, axis=1))
    import imageio.v3 as iio

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    iio.imwrite(path, np.concatenate(rows, axis=0))
    return path
