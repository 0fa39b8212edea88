"""The pinocchio arm model matches MuJoCo's forward kinematics to 1e-6 m over random configurations."""

from __future__ import annotations

import mujoco
import numpy as np

from okami_expert.kinematics import ARM_JOINTS, TORSO_BODY, ArmKinematics, collision_geom


def test_fk_matches_mujoco(drawer_env):
    e = drawer_env.unwrapped
    m = e.model
    d = mujoco.MjData(m)
    mujoco.mj_resetData(m, d)
    mujoco.mj_kinematics(m, d)
    kin = ArmKinematics.from_mujoco(m, d)
    assert [kin.model.names[i] for i in range(1, kin.model.njoints)] == list(ARM_JOINTS)
    rng = np.random.default_rng(0)
    pairs = []
    for side in ("right", "left"):
        s = side[0]
        pairs += [
            (f"{side}_shoulder", "body", f"robot0_{s}_upper_arm_yaw"),
            (f"{side}_elbow", "body", f"robot0_{s}_lower_arm_pitch"),
            (f"{side}_wrist", "site", f"gripper0_{side}_grip_site"),
            (f"{side}_forearm_centre", "geom", f"robot0_{s}_hand_yaw"),
        ]
    pairs.append(("torso", "geom", TORSO_BODY))
    worst_p = worst_R = 0.0
    for _ in range(100):
        q = rng.uniform(kin.lower, kin.upper)
        d.qpos[kin.qpos_adr] = q
        mujoco.mj_kinematics(m, d)
        kin.forward(q)
        for frame, kind, name in pairs:
            T = kin.pose(frame)
            if kind == "geom":  # a body's collision box's centre (the frame keeps the body's axes)
                g = collision_geom(m, name)
                worst_p = max(worst_p, np.abs(T[:3, 3] - d.geom_xpos[g]).max())
                continue
            if kind == "body":
                p, R = d.xpos[m.body(name).id], d.xmat[m.body(name).id].reshape(3, 3)
            else:
                p, R = d.site_xpos[m.site(name).id], d.site_xmat[m.site(name).id].reshape(3, 3)
            worst_p = max(worst_p, np.abs(T[:3, 3] - p).max())
            worst_R = max(worst_R, np.abs(T[:3, :3] - R).max())
        # the palm frame sits among the finger-base sites, its x axis towards the middle finger
        for side in ("right", "left"):
            s = side[0]
            palm = kin.pose(f"{side}_palm")
            mid = d.site_xpos[m.site(f"gripper0_{side}_site_{s}_middle_proximal").id]
            wrist = d.site_xpos[m.site(f"gripper0_{side}_grip_site").id]
            f = (mid - wrist) / np.linalg.norm(mid - wrist)
            np.testing.assert_allclose(palm[:3, 0], f, atol=1e-6)
            assert np.linalg.norm(palm[:3, 3] - wrist) < 0.1
    assert worst_p < 1e-6 and worst_R < 1e-6, (worst_p, worst_R)


def test_distal_joints_per_closure_follow_the_fingers(drawer_env):
    """The table of the Inspire's distal-joint centroid in its palm frame: straight fingers put it along
    the fingers, closing draws it back and curls it towards the palm's side; and at any arm pose, the palm frame and the
    table give where MuJoCo puts the distal sites."""
    from okami_expert.kinematics import CLOSURE_GRID, FINGER_DISTAL_SITES, distal_in_palm

    m = drawer_env.unwrapped.model
    for side in ("right", "left"):
        table = distal_in_palm(m, side)
        assert table.shape == (len(CLOSURE_GRID), 3)
        assert table[0, 0] > 0.04 and abs(table[0, 1]) < 0.01
        assert np.all(np.diff(table[:, 0]) < 0) and np.all(np.diff(table[:9, 1]) > 0) and table[-1, 1] > 0.025
    d = mujoco.MjData(m)
    mujoco.mj_kinematics(m, d)
    kin = ArmKinematics.from_mujoco(m, d)
    table = distal_in_palm(m, "right", kin=kin)  # the caller's kinematics, posed at home inside
    np.testing.assert_array_equal(table, distal_in_palm(m, "right"))
    q = np.random.default_rng(1).uniform(kin.lower, kin.upper)
    d.qpos[kin.qpos_adr] = q
    drives = [
        a for a in range(m.nu) if m.actuator(a).name.startswith("gripper0_right_") and "thumb" not in m.actuator(a).name
    ]
    for a in drives:
        d.qpos[m.jnt_qposadr[m.actuator_trnid[a, 0]]] = 0.6 * m.actuator_ctrlrange[a, 1]
    mujoco.mj_kinematics(m, d)
    T = kin.fk(q, "right_palm")
    got = np.mean([d.site(f"gripper0_right_site_r_{n}").xpos for n in FINGER_DISTAL_SITES], axis=0)
    np.testing.assert_allclose(got, T[:3, :3] @ table[6] + T[:3, 3], atol=1e-6)


def test_the_thumb_pinches_across_the_palm_on_its_own_side_mirrored_between_hands(drawer_env):
    """Where the closed thumb meets the index and middle fingers: out of the palm and towards the fingers,
    1–2 cm across the palm's centre on the thumb's side (where the open thumb stands), the left hand the
    right's mirror image; and it is the mean of the three closed distal sites MuJoCo puts there."""
    from okami_expert.kinematics import OPPOSED_SITES, opposition_in_palm

    m = drawer_env.unwrapped.model
    got = {side: opposition_in_palm(m, side) for side in ("right", "left")}
    d = mujoco.MjData(m)
    mujoco.mj_kinematics(m, d)
    kin = ArmKinematics.from_mujoco(m, d)
    for side, p in got.items():
        T = kin.fk(kin.q_from_qpos(d.qpos), f"{side}_palm")
        open_thumb = T[:3, :3].T @ (d.site(f"gripper0_{side}_site_{side[0]}_thumb_distal").xpos - T[:3, 3])
        assert 0.01 < abs(p[2]) < 0.02 and np.sign(p[2]) == np.sign(open_thumb[2])
        assert p[0] > 0.01 and p[1] > 0.02
    np.testing.assert_allclose(got["left"] * [1, 1, -1], got["right"], atol=0.002)
    drives = [a for a in range(m.nu) if m.actuator(a).name.startswith("gripper0_right_")]
    for a in drives:
        d.qpos[m.jnt_qposadr[m.actuator_trnid[a, 0]]] = m.actuator_ctrlrange[a, 1]
    mujoco.mj_kinematics(m, d)
    T = kin.fk(kin.q_from_qpos(d.qpos), "right_palm")
    mean = np.mean([d.site(f"gripper0_right_site_r_{n}").xpos for n in OPPOSED_SITES], axis=0)
    np.testing.assert_allclose(T[:3, :3] @ got["right"] + T[:3, 3], mean, atol=1e-9)
