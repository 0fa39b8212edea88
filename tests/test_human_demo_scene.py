import numpy as np
import pytest

from okami_envs import layout
from okami_envs.human import body_model, skeleton
from okami_envs.human.demo_scene import PERSON_ID, DemoScene
from okami_envs.human.demonstrator import REST_HAND, REST_WRIST_M
from okami_envs.human.pose import HumanPoser
from okami_envs.tasks import TASKS


@pytest.mark.parametrize("task, height", [("salt", 1.5), ("drawer", 1.95)])
def test_tripod_camera_sees_the_whole_person_at_rest_and_the_objects(task, height):
    s = DemoScene(TASKS[task], body_model.BodyShape(height_m=height))
    s.reset(seed=0)
    poser = HumanPoser(s.human_model, s.human_data)  # the pose a demonstration starts and ends in (never the T-pose)
    for side in ("left", "right"):
        poser.set_arm(side, REST_WRIST_M[side], REST_HAND[side])
    out = s.render()
    cam = s.camera_params()
    assert out["rgb"].shape == (240, 320, 3) and out["depth"].shape == (240, 320)
    joints = s.human_joint_poses()[:, :3, 3]
    head_top = joints[skeleton.SMPLH_JOINTS.index("head")] + [0, 0, body_model.HEAD_TOP_ABOVE_HEAD_M * height / 1.75]
    pts = np.vstack([joints, head_top])
    uv = cam.project(pts)
    assert np.all((uv[:, 0] >= 0) & (uv[:, 0] < 320) & (uv[:, 1] >= 0) & (uv[:, 1] < 240)), uv
    seg = out["segmentation"]
    assert (seg == PERSON_ID).sum() > 1500
    for name in s.task.object_names:
        assert (seg == s.instance_names.index(name)).sum() > 50, name
    s.close()


def test_same_seed_same_layout_as_the_robot_env():
    import okami_envs

    env = okami_envs.make_env("salt", obs_type="state")
    env.reset(seed=9)
    s = DemoScene(TASKS["salt"], body_model.BodyShape())
    s.reset(seed=9)
    for name in ("bottle", "bowl"):
        np.testing.assert_allclose(s.data.xpos[s.model.body(name).id][:2], env.object_pose(name)[:2, 3], atol=2e-3)
    assert layout.DISTRACTOR_REGION.radius_m == 0.0
    s.close()
    env.close()
