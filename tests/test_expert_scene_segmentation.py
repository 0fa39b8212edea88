"""Finding the plan's objects from RGB-D alone: the robot's own pixels from its model, the table by
RANSAC, depth-aware components, and the plan's objects matched in clutter (4 distractors, half of them
coloured like a task object) against the renderer's segmentation, which the method never reads."""

from __future__ import annotations

import numpy as np
import pytest

from okami_expert.localization import plan_appearances
from okami_expert.scene_segmentation import (
    ClusterSegmenter,
    NoTable,
    RGBDFrame,
    depth_components,
    fit_table_plane,
    robot_pixels,
)


def _frame(env) -> RGBDFrame:
    out = env.render_camera(depth=True, rgb=True)
    cam = env.camera_params()
    robot = robot_pixels(out["depth"], env.render_robot_depth())
    return RGBDFrame(out["rgb"], out["depth"], cam.K, cam.T_world_camera, robot)


def test_the_robots_pixels_from_its_model_are_the_renderers_robot(cluttered_envs):
    env = cluttered_envs["salt"]
    env.reset(seed=3)
    seg = env.render_camera(segmentation=True, rgb=False)["segmentation"]
    truth = seg == env.instance_names.index("robot")
    mask = _frame(env).robot_mask
    assert truth.sum() > 1000
    assert np.mean(mask[truth]) > 0.99, "every robot pixel masked"
    assert np.sum(mask & ~truth) < 0.15 * truth.sum(), "and little more than its one-pixel rim"


def test_table_plane_among_clutter_and_none_without_a_horizontal_plane():
    rng = np.random.default_rng(0)
    table = np.column_stack([rng.uniform(-0.5, 0.5, (3000, 2)), np.full(3000, 0.8)])
    clutter = rng.uniform([-0.2, -0.2, 0.8], [0.2, 0.2, 1.0], (800, 3))
    plane, inliers = fit_table_plane(np.vstack([table, clutter]))
    assert plane.normal[2] > 0.999 and plane.height_m(np.array([[0.0, 0.0, 0.9]]))[0] == pytest.approx(0.1, abs=1e-3)
    assert inliers[:3000].all() and inliers[3000:].mean() < 0.05
    wall = np.column_stack([np.full(3000, 0.3), rng.uniform(-0.5, 0.5, (3000, 2))])
    with pytest.raises(NoTable):
        fit_table_plane(wall)


def test_components_are_cut_where_the_depth_jumps():
    depth = np.full((20, 20), 1.0)
    depth[:, 10:] = 1.1  # a farther object right behind the first, touching it in the image
    depth[5:15, 3:6] = 1.0 + np.linspace(0, 0.05, 10)[:, None]  # a steep but continuous face
    v, u = np.nonzero(np.ones((20, 20), bool))
    labels = depth_components(v, u, depth[v, u], (20, 20)).reshape(20, 20)
    assert len(np.unique(labels)) == 2
    assert len(np.unique(labels[:, :10])) == 1 and labels[0, 0] != labels[0, 19]


@pytest.mark.parametrize("task", ["salt", "drawer"])
def test_the_plans_objects_are_found_among_look_alike_clutter(cluttered_envs, plans, task):
    env = cluttered_envs[task]
    looks = plan_appearances(plans(task))
    seg = ClusterSegmenter(looks)
    colours = env._lookalike_rgb
    for seed in (11, 12, 13):
        env.reset(seed=seed)
        lookalike = env.model.geom_rgba[env.model.body("distractor1").geomadr[0], :3]
        assert np.min(np.abs(colours - lookalike).max(axis=1)) <= 0.05 + 1e-6, "a distractor coloured like the task"
        masks = seg.segment(_frame(env), list(looks))
        truth = env.render_camera(segmentation=True, rgb=False)["segmentation"]
        for name in looks:
            t = truth == env.instance_names.index(name)
            m = masks[name]
            assert (m & t).sum() / m.sum() > 0.97, ("nothing else taken for it", seed, name, seg.last_costs)
            assert (m & t).sum() / t.sum() > 0.65, ("most of it found (an open drawer's inside may not be)", seed, name)


def test_a_spilling_mask_is_trimmed_to_its_object():
    """A mask grown past the object onto the table and a far blob is cut back to the object and the piece
    attached to it (an open drawer's front, a depth jump away)."""
    from okami_expert.scene_segmentation import TablePlane, trim_mask

    K = np.array([[200.0, 0, 49.5], [0, 200.0, 49.5], [0, 0, 1]])
    T = np.eye(4)
    T[:3, :3] = np.diag([1.0, -1.0, -1.0])  # looking straight down from 2 m
    T[2, 3] = 2.0
    depth = np.full((100, 100), 1.0)  # the table top, z = 1
    depth[40:60, 40:60] = 0.9  # the object, 10 cm tall
    depth[60:65, 40:60] = 0.93  # a piece attached to it, 3 cm lower: a depth jump away
    depth[10:15, 80:85] = 0.7  # something else, 10 cm away and higher
    obj = np.zeros((100, 100), bool)
    obj[40:65, 40:60] = True
    spilled = np.zeros_like(obj)
    spilled[37:68, 37:63] = True  # 3 px onto the table all round
    spilled[10:15, 80:85] = True
    trimmed = trim_mask(spilled, depth, K, T, TablePlane(np.array([0.0, 0.0, 1.0]), -1.0))
    np.testing.assert_array_equal(trimmed, obj)


def test_a_piece_joined_to_the_object_through_another_piece_is_kept():
    """A basket seen from the front: its front wall is the largest piece, its far inner wall is 8 cm
    behind it and 4 cm from a small side-wall piece that touches the front wall. The far wall is kept
    (it is the object, reached through the side wall); a blob as far from every piece is not."""
    from okami_expert.scene_segmentation import TablePlane, trim_mask

    K = np.array([[200.0, 0, 49.5], [0, 200.0, 49.5], [0, 0, 1]])
    T = np.eye(4)
    T[:3, :3] = np.diag([1.0, -1.0, -1.0])  # looking straight down from 2 m: depth = 2 − z
    T[2, 3] = 2.0
    depth = np.full((100, 100), 1.0)  # the table top, z = 1
    depth[40:70, 40:48] = 0.90  # the front wall's top, 10 cm high: the largest piece
    depth[40:44, 48:66] = 0.935  # a side wall's top, 3.5 cm lower: a depth jump, touching the front wall
    depth[40:70, 66:70] = 0.97  # the far wall's top, 3.5 cm lower again and 9 cm from the front wall
    depth[5:9, 5:9] = 0.97  # a blob 17 cm from everything
    obj = np.zeros((100, 100), bool)
    obj[40:70, 40:48] = obj[40:44, 48:66] = obj[40:70, 66:70] = True
    mask = obj.copy()
    mask[5:9, 5:9] = True
    trimmed = trim_mask(mask, depth, K, T, TablePlane(np.array([0.0, 0.0, 1.0]), -1.0))
    np.testing.assert_array_equal(trimmed, obj)


def test_an_object_in_pieces_is_found_when_no_piece_alone_looks_like_it():
    """A shopping bag seen from above: its closed top and its handle, 4 cm over it, are two pieces (a depth
    jump apart). The demo saw it whole, 19 cm tall. The top alone (15 cm) is too unlike it to match; the
    union is the bag: it is found, handle and all, and a grey box beside it is left out."""
    from okami_expert.appearance import describe
    from okami_expert.scene_segmentation import TablePlane

    K = np.array([[200.0, 0, 49.5], [0, 200.0, 49.5], [0, 0, 1]])
    T = np.eye(4)
    T[:3, :3] = np.diag([1.0, -1.0, -1.0])  # looking straight down from 2 m: depth = 2 − z
    T[2, 3] = 2.0
    depth = np.full((100, 100), 1.0)  # the table top, z = 1
    depth[30:70, 30:70] = 0.85  # the bag's top, 15 cm high
    depth[46:50, 38:62] = 0.81  # its handle, 19 cm high
    depth[80:90, 5:15] = 0.9  # a grey box, 10 cm high
    depth[:, 95:] = 5.0  # beyond the table: the far background
    rgb = np.full((100, 100, 3), 230, np.uint8)
    rgb[30:70, 30:70] = (180, 140, 90)
    rgb[46:50, 38:62] = (40, 40, 40)
    rgb[80:90, 5:15] = (120, 120, 120)
    bag = np.zeros((100, 100), bool)
    bag[30:70, 30:70] = True
    frame = RGBDFrame(rgb, depth, K, T, np.zeros((100, 100), bool))
    from okami_envs.camera import backproject

    pts = backproject(depth, bag, K, T)
    heights = TablePlane(np.array([0.0, 0.0, 1.0]), -1.0).height_m(pts)
    side_h = np.linspace(0.004, 0.15, 200)  # the demo also saw its front face, down to the table
    demo_pts = np.concatenate([pts, np.column_stack([np.zeros(200), np.full(200, -0.1), 1.0 + side_h])])
    demo = describe(rgb, bag, demo_pts, np.concatenate([heights, side_h]))
    demo = type(demo)(demo.chroma_hist, 0.19, demo.width_m, demo.n_px, 0.19)
    seg = ClusterSegmenter({"bag": demo}, max_cost=0.5)
    masks = seg.segment(frame, ["bag"])
    assert "bag" in masks, seg.last_costs
    np.testing.assert_array_equal(masks["bag"], bag)  # the handle lies within the top's outline
    assert seg.last_costs["bag"] <= 0.5
    top = bag & (depth > 0.82)
    top_pts = backproject(depth, top, K, T)
    alone = describe(rgb, top, top_pts, TablePlane(np.array([0.0, 0.0, 1.0]), -1.0).height_m(top_pts))
    from okami_expert.appearance import distance

    assert distance(demo, alone) > 0.5, "the top alone does not match: the union had to be found"
