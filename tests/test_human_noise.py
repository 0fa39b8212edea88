import numpy as np
import pytest

from okami_envs.human import skeleton
from okami_envs.human.noise import JITTER_M, apply_reconstruction_noise


def _track(T=120):
    t = np.linspace(0, 2 * np.pi, T)
    J = np.tile(np.eye(4), (T, 52, 1, 1))
    J[..., :3, 3] = np.linspace(0, 1, 52)[None, :, None] + np.stack([np.sin(t), np.cos(t), t], axis=1)[:, None, :] * 0.1
    return J


def test_level_zero_is_exact_and_levels_scale_the_error():
    J = _track()
    J0, kp0 = apply_reconstruction_noise(J, 0.0)
    np.testing.assert_array_equal(J0, J)
    errs = []
    for level in (0.5, 1.0, 2.0):
        Jn, kp = apply_reconstruction_noise(J, level, seed=1)
        errs.append(np.linalg.norm(Jn[:, :22, :3, 3] - J[:, :22, :3, 3], axis=-1).mean())
        assert kp.shape == (120, 2, 21, 3)
    assert errs[0] < errs[1] < errs[2]
    assert JITTER_M < errs[1] < 6 * JITTER_M  # level 1: around a centimetre
    with pytest.raises(ValueError, match="≥ 0"):
        apply_reconstruction_noise(J, -1)


def test_wrist_bias_is_constant_and_rigid():
    J = _track()
    Jn, _ = apply_reconstruction_noise(J, 1.0, seed=3)
    w = skeleton.SMPLH_JOINTS.index("right_wrist")
    dR = Jn[:, w, :3, :3] @ np.swapaxes(J[:, w, :3, :3], 1, 2)
    np.testing.assert_allclose(dR, np.broadcast_to(dR[0], dR.shape), atol=1e-9)
    angle = np.degrees(np.arccos((np.trace(dR[0]) - 1) / 2))
    assert angle == pytest.approx(8.0, abs=1e-6)
