"""okami_expert.object_clouds: which frame's cloud of an object stands for it at a step's start."""

from __future__ import annotations

import numpy as np

from okami_envs.human.demo_file import HumanDemo
from okami_expert.object_clouds import DemoClouds

H, W = 80, 80
BOX = 1  # instance id of the object


def _demo(frames: list[tuple[np.ndarray, np.ndarray]]) -> HumanDemo:
    """A demo whose camera looks straight at a flat object 1 m away in front of a wall 1.5 m away; per
    frame, (where the object is, what its mask covers), each an (H, W) bool."""
    T = len(frames)
    ids = np.zeros((T, H, W), np.int32)
    depth_m = np.full((T, H, W), 1.5, np.float32)
    for t, (surface, mask) in enumerate(frames):
        depth_m[t][surface] = 1.0
        ids[t][mask] = BOX
    return HumanDemo(
        rgb=np.zeros((T, H, W, 3), np.uint8),
        depth_m=depth_m,
        fx=200.0,
        fy=200.0,
        cx=W / 2,
        cy=H / 2,
        T_world_camera=np.eye(4),
        fps=30.0,
        joints_T_world=np.tile(np.eye(4), (T, 52, 1, 1)),
        hand_keypoints=np.zeros((T, 2, 21, 3)),
        instance_ids=ids,
        id_to_name={BOX: "box"},
    )


def _patch(r0: int, r1: int, c0: int, c1: int) -> np.ndarray:
    m = np.zeros((H, W), bool)
    m[r0:r1, c0:c1] = True
    return m


def _clouds(frames: list[tuple[np.ndarray, np.ndarray]]) -> DemoClouds:
    return DemoClouds(_demo(frames), {"box": BOX}, voxel_m=0.004, moved_m=0.015)


def test_a_start_view_cut_short_is_stood_for_by_an_earlier_full_view_of_the_object_in_place():
    full, top_half = _patch(20, 60, 20, 60), _patch(20, 40, 20, 60)
    clouds = _clouds([(full, full)] * 2 + [(full, top_half)] * 2)  # the mask shrinks, the object stays
    assert len(clouds.get("box", 2)) < 0.6 * len(clouds.get("box", 0))
    assert clouds.fullest_view("box", 3) == 1  # the latest of the fullest (every 2nd frame back)


def test_a_full_enough_start_view_is_kept():
    full, most = _patch(20, 60, 20, 60), _patch(20, 56, 20, 60)  # 90% of it
    clouds = _clouds([(full, full)] * 2 + [(full, most)] * 2)
    assert clouds.fullest_view("box", 3) == 3


def test_an_earlier_view_of_the_object_elsewhere_does_not_stand_for_it():
    # the object was carried 10 cm (20 pixels at 1 m) sideways since frame 0
    before, after, cut = _patch(20, 60, 0, 40), _patch(20, 60, 40, 80), _patch(20, 40, 40, 80)
    clouds = _clouds([(before, before)] * 2 + [(after, cut)] * 2)
    assert clouds.fullest_view("box", 3) == 3


def test_a_handful_of_points_now_says_nothing_about_where_the_object_is():
    full, sliver = _patch(20, 60, 20, 60), _patch(20, 23, 20, 26)
    clouds = _clouds([(full, full)] * 2 + [(full, sliver)] * 2)
    assert 0 < len(clouds.get("box", 3, clean=False)) < 20
    assert clouds.fullest_view("box", 3) == 3


def test_no_object_or_an_unknown_one_keeps_the_frame():
    clouds = _clouds([(_patch(20, 60, 20, 60), _patch(20, 60, 20, 60))] * 2)
    assert clouds.fullest_view(None, 1) == 1
    assert clouds.fullest_view("cup", 1) == 1
