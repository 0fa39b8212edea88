"""Body retargeting: the human's arm, relative to the torso and scaled to the robot's arm, becomes palm and
limb-orientation targets for the robot."""

from __future__ import annotations

import numpy as np

from okami_envs.human import skeleton
from okami_expert.arm_ik import ArmIK
from okami_expert.kinematics import ArmKinematics
from okami_expert.retarget import human_arm_targets


def test_targets_follow_the_human_arm_scaled_to_the_robots(drawer_env, performed):
    demo = performed("drawer", 1, 0).demo
    J = skeleton.SMPLH_JOINTS
    ik = ArmIK(ArmKinematics.from_mujoco(drawer_env.unwrapped.model))
    joints, kps = demo.joints_T_world[:40:8], demo.hand_keypoints[:40:8]
    targets = human_arm_targets(joints, kps, ik, torso_R0=joints[0, J.index("spine3"), :3, :3])
    assert len(targets) == len(joints)
    for t, tg in enumerate(targets):
        for side in ("right", "left"):
            sh, el = (joints[t, J.index(f"{side}_{j}"), :3, 3] for j in ("shoulder", "elbow"))
            for R in (tg.R_upper_arm[side], tg.R_forearm[side], tg.T_world_palm[side][:3, :3]):
                np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-9)
            if t == 0:  # no lean to undo in the first frame: the upper arm points where the human's does
                np.testing.assert_allclose(tg.R_upper_arm[side][:, 0], (el - sh) / np.linalg.norm(el - sh), atol=1e-9)
            reach = np.linalg.norm(tg.T_world_palm[side][:3, 3] - ik.shoulder_m[side])
            assert reach <= ik.arm_length_m[side] + 0.02, (
                "scaled to the robot's arm, the palm is within its reach (+ the palm offset)"
            )
