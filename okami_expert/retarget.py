"""Body retargeting (OKAMI stage 2): the human's arm poses → GR1 arm joint angles, solved with pink.

The human's shoulder, elbow and hand poses, expressed relative to the human torso (its lean since
the first frame is undone: the robot's torso cannot lean) and scaled about the shoulder by the
robot/human arm-length ratio, become targets in the robot's torso frame:

* the hand: the palm frame (:func:`okami_expert.hand_retarget.hand_frame`), position cost 1.0 and
  orientation cost 0.08 (the paper's wrist weights);
* the upper arm and the forearm: orientation targets with cost 0.04 each (the paper's shoulder and
  elbow weights). Both limb frames are built the same way on human and robot — x along the bone,
  z along the arm-plane normal (the elbow's hinge axis) — so they compare directly; the robot's are
  pinocchio frames on the shoulder and elbow links, calibrated at the ready posture;
* a posture regulariser (cost 1e-3) and the joint limits.

The IK itself is :mod:`okami_expert.arm_ik`; the palm offsets and grasp placement are
:mod:`okami_expert.grasp`.
"""

from __future__ import annotations

import numpy as np

from okami_envs.human import skeleton
from okami_envs.robot import SIDES
from okami_expert.arm_ik import ArmIK, ArmTargets, limb_frames
from okami_expert.grasp import robot_palm_offset
from okami_expert.hand_retarget import hand_frame


def human_arm_targets(
    joints_T_world: np.ndarray,
    hand_keypoints: np.ndarray,
    ik: ArmIK,
    torso_R0: np.ndarray,
    open_closures: dict[str, np.ndarray] | None = None,
) -> list[ArmTargets]:
    """Robot-frame targets for every frame of a (n, 52, 4, 4) joint / (n, 2, 21, 3) keypoint slice.

    ``torso_R0``: the human torso's orientation in the demo's first frame (its lean since then is undone);
    ``open_closures``: each hand's open-hand closures (6,), the palm offsets' calibration."""
    J = skeleton.SMPLH_JOINTS
    out = []
    normals: dict[str, np.ndarray | None] = {s: None for s in SIDES}
    spine = J.index("spine3")
    oc = open_closures or {}
    offsets = {
        side: robot_palm_offset(hand_keypoints[:, skeleton.HANDS.index(side)], side, oc.get(side)) for side in SIDES
    }
    for t in range(joints_T_world.shape[0]):
        dR = joints_T_world[t, spine, :3, :3] @ torso_R0.T  # lean since the first frame
        palms, uppers, fores = {}, {}, {}
        for side in SIDES:
            sh = joints_T_world[t, J.index(f"{side}_shoulder"), :3, 3]
            el = joints_T_world[t, J.index(f"{side}_elbow"), :3, 3]
            kp = hand_keypoints[t, skeleton.HANDS.index(side)]
            R_h, c_h = hand_frame(kp, side)
            c_robot_hand = c_h + R_h @ offsets[side]
            human_len = np.linalg.norm(el - sh) + np.linalg.norm(c_h - el)
            s = ik.arm_length_m[side] / human_len
            T = np.eye(4)
            T[:3, :3] = dR.T @ R_h
            T[:3, 3] = ik.shoulder_m[side] + s * (dR.T @ (c_robot_hand - sh))  # relative to the shoulder, scaled
            palms[side] = T
            U, F, normals[side] = limb_frames(sh, el, kp[0], normals[side])
            uppers[side], fores[side] = dR.T @ U, dR.T @ F
        out.append(ArmTargets(palms, uppers, fores))
    return out
