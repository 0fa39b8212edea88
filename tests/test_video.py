import numpy as np

from okami_envs.video import read_mp4, write_mp4


def test_mp4_round_trip(tmp_path):
    frames = np.zeros((12, 45, 61, 3), dtype=np.uint8)
    for t in range(12):
        frames[t, :, : 5 * t] = (200, 30, 30)
    path = write_mp4(tmp_path / "v.mp4", frames, fps=10)
    back = read_mp4(path)
    assert back.shape == (12, 46, 62, 3)  # padded to even size
    assert abs(int(back[11, 20, 10, 0]) - 200) < 25 and back[0, 20, 10, 0] < 25
