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


def test_mask_noise_moves_boundaries_a_little_and_loses_a_few_frames():
    import cv2

    from okami_envs.human.noise import apply_mask_noise

    T = 200
    ids = np.zeros((T, 60, 80), np.int32)
    ids[:, 40:, :] = 1  # table
    ids[:, 10:30, 10:30] = 3
    ids[:, 10:30, 30:50] = 4  # touching object 3
    np.testing.assert_array_equal(apply_mask_noise(ids, 0.0), ids)
    noisy = apply_mask_noise(ids, 1.0, seed=1)
    assert np.all(np.isin(noisy[0], [0, 1, 3, 4])) and {3, 4} <= set(np.unique(noisy[0]))
    lost = [t for t in range(T) if not (noisy[t] == 3).any()]
    assert 0 not in lost and 1 <= len(lost) <= 20, lost
    changed = noisy != ids
    for t in (t for t in range(T) if t not in lost):
        obj = (ids[t] == 3).astype(np.uint8)
        near = cv2.dilate(obj, np.ones((5, 5), np.uint8)) & ~cv2.erode(obj, np.ones((5, 5), np.uint8))
        assert not np.any(changed[t] & (ids[t] == 3) & ~near.astype(bool)), "only within 2 px of the boundary"
    assert not np.any((ids == 4) & (noisy == 3)), "a mask grows over the table and background, not over another object"
    with pytest.raises(ValueError):
        apply_mask_noise(ids, -1.0)
