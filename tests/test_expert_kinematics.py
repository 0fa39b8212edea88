"""The pinocchio arm model matches MuJoCo's forward kinematics to 1e-6 m over random configurations."""

from __future__ import annotations

import mujoco
import numpy as np

from okami_expert.kinematics import ARM_JOINTS, ArmKinematics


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
        ]
    worst_p = worst_R = 0.0
    for _ in range(100):
        q = rng.uniform(kin.lower, kin.upper)
        d.qpos[kin.qpos_adr] = q
        mujoco.mj_kinematics(m, d)
        kin.forward(q)
        for frame, kind, name in pairs:
            T = kin.pose(frame)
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
