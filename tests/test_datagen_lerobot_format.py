"""The LeRobotDataset of a run: loads offline in a fresh process with ``LeRobotDataset(repo_id, root=...)``,
iterates through a torch DataLoader, and holds the stored episodes' frames, states and actions."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np

from datagen import store
from datagen.lerobot_format import ACTION_KEY, IMAGE_KEY, STATE_KEY, features, repo_id
from okami_envs.robot import ACTION_NAMES

FRESH_PROCESS = r"""
import json, sys, torch
from lerobot.datasets.lerobot_dataset import LeRobotDataset
ds = LeRobotDataset(sys.argv[1], root=sys.argv[2], video_backend="pyav")
dl = torch.utils.data.DataLoader(ds, batch_size=16, shuffle=True, num_workers=0)
batch = next(iter(dl))
print(json.dumps({
    "frames": len(ds), "episodes": ds.num_episodes, "fps": ds.fps, "robot_type": ds.meta.robot_type,
    "names": ds.meta.features["action"]["names"], "shapes": {k: list(v.shape) for k, v in batch.items()
    if hasattr(v, "shape")}, "task": batch["task"][0],
}))
"""


def test_loads_offline_in_a_fresh_process_and_batches(generated_drawer):
    out, summary = generated_drawer
    env = {"HF_HUB_OFFLINE": "1", "HF_DATASETS_OFFLINE": "1", "PATH": "/usr/bin:/bin"}
    res = subprocess.run(
        [sys.executable, "-c", FRESH_PROCESS, repo_id("drawer"), str(out)],
        capture_output=True,
        text=True,
        env=env,
        timeout=300,
    )
    assert res.returncode == 0, res.stderr[-2000:]
    doc = json.loads(res.stdout.strip().splitlines()[-1])
    assert doc["frames"] == summary["frames_kept"] and doc["episodes"] == summary["kept"]
    assert doc["fps"] == 20 and doc["robot_type"] == "gr1_inspire"
    assert doc["names"] == list(ACTION_NAMES)
    assert doc["shapes"][IMAGE_KEY] == [16, 3, 224, 224]
    assert doc["shapes"][STATE_KEY] == doc["shapes"][ACTION_KEY] == [16, 26]
    assert doc["task"] == "close the drawer"


def test_holds_the_stored_episodes_in_seed_order(generated_drawer):
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    out, summary = generated_drawer
    ds = LeRobotDataset(repo_id("drawer"), root=out, video_backend="pyav")
    rows = [json.loads(line) for line in (out / "okami" / "dataset_episodes.jsonl").read_text().splitlines()]
    assert [r["seed"] for r in rows] == summary["seeds_kept"]
    start = 0
    for r in rows:
        data = store.read_data(store.data_path(out, r["seed"]))
        assert r["length"] == len(data) and r["expert_log"], "per episode: its seed, length and the expert's log"
        for t in (0, len(data) - 1):
            item = ds[start + t]
            assert int(item["episode_index"]) == r["episode_index"] and int(item["frame_index"]) == t
            np.testing.assert_array_equal(item[ACTION_KEY].numpy(), data.action[t])
            np.testing.assert_array_equal(item[STATE_KEY].numpy(), data.state[t])
            img = (item[IMAGE_KEY].numpy().transpose(1, 2, 0) * 255).astype(np.float32)
            assert np.abs(img - data.rgb[t]).mean() < 8.0, "the video frame is the recorded head-camera frame"
        start += len(data)


def test_depth_is_a_depth_map_feature():
    f = features(96, depth=True)
    depth = [k for k, v in f.items() if v.get("info", {}).get("is_depth_map")]
    assert len(depth) == 1 and f[depth[0]]["shape"] == (96, 96, 1)
    assert f[IMAGE_KEY]["shape"] == (96, 96, 3) and f[ACTION_KEY]["names"] == list(ACTION_NAMES)


def _episode(rgb: np.ndarray, depth: np.ndarray | None):
    """An episode of these frames, its states, actions and the rest zero."""
    from datagen.episode import EpisodeData

    n = len(rgb)
    z = np.zeros((n, 26), np.float32)
    return EpisodeData(rgb, depth, z, z, np.zeros((n, 3)), z[:, 0], z[:, 0].astype(np.uint8), {"seed": n})


def test_every_frame_is_encoded_and_the_statistics_cover_them_all(tmp_path):
    """Episodes fed faster than the encoder runs keep every frame (lerobot's streaming encoder drops a frame
    when its queue is full), and the image statistics are those of every frame."""
    from lerobot.datasets.lerobot_dataset import LeRobotDataset
    from lerobot.datasets.video_utils import decode_video_frames

    from datagen.lerobot_format import DEPTH_KEY, LeRobotWriter

    rng = np.random.default_rng(0)
    lengths = (150, 90)
    episodes = []
    for n in lengths:
        rgb = rng.integers(0, 256, (n, 64, 64, 3), dtype=np.uint8)  # noise: the slowest thing to encode
        rgb[:, :16, :16] = (np.arange(n) % 8 * 32 + 16).astype(np.uint8)[:, None, None, None]  # a frame counter
        depth = np.broadcast_to(np.linspace(0.4, 1.6, n, dtype=np.float32)[:, None, None], (n, 64, 64)).copy()
        episodes.append(_episode(rgb, depth))
    writer = LeRobotWriter(tmp_path / "run", "drawer", "close the drawer", 20, 64, depth=True)
    for data in episodes:
        writer.add(data)
    out = writer.close()

    ds = LeRobotDataset(repo_id("drawer"), root=out, video_backend="pyav")
    assert ds.num_frames == sum(lengths)
    for ep_idx, data in enumerate(episodes):
        ep = ds.meta.episodes[ep_idx]
        for key in (IMAGE_KEY, DEPTH_KEY):
            shift_s = float(ep[f"videos/{key}/from_timestamp"])
            frames = decode_video_frames(
                ds.root / ds.meta.get_video_file_path(ep_idx, key),
                [shift_s + t / 20 for t in range(len(data))],
                ds.tolerance_s,
                "pyav",
                return_uint8=key == IMAGE_KEY,
            )
            assert len(frames) == len(data), f"episode {ep_idx}: every frame of {key} decodes at its time"
            if key == IMAGE_KEY:  # frame t of the video is frame t: its counter patch reads t
                counter = frames[:, :, 4:12, 4:12].float().mean(dim=(1, 2, 3)).numpy()
                np.testing.assert_allclose(counter, data.rgb[:, 8, 8, 0], atol=12)
    stats = json.loads((out / "meta" / "stats.json").read_text())
    every = np.concatenate([d.rgb for d in episodes]).astype(np.float64).mean(axis=(0, 1, 2)) / 255
    np.testing.assert_allclose(np.ravel(stats[IMAGE_KEY]["mean"]), every, atol=2e-5)
    depth_every = np.concatenate([d.depth for d in episodes]).astype(np.float64).mean()
    np.testing.assert_allclose(np.ravel(stats[DEPTH_KEY]["mean"]), depth_every, atol=2e-5)


def test_an_encoder_slower_than_the_episode_drops_no_frame(tmp_path, monkeypatch):
    """Each frame takes the encoder longer than lerobot's live-camera back-pressure waits (0.1 s): a bounded
    queue would drop frames from the episode's 40; the writer's keeps them all."""
    import time

    from lerobot.datasets import video_utils
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    from datagen.lerobot_format import LeRobotWriter

    slow = video_utils.Image.fromarray

    def fromarray(*args, **kwargs):
        time.sleep(0.12)
        return slow(*args, **kwargs)

    monkeypatch.setattr(video_utils.Image, "fromarray", fromarray)
    n = 40
    data = _episode(np.zeros((n, 32, 32, 3), np.uint8), None)
    writer = LeRobotWriter(tmp_path / "run", "drawer", "close the drawer", 20, 32, depth=False)
    writer.add(data)
    out = writer.close()
    monkeypatch.undo()
    ds = LeRobotDataset(repo_id("drawer"), root=out, video_backend="pyav")
    assert ds.num_frames == n
    last = ds[n - 1]  # decodes only if the video holds a frame at the last timestamp
    assert int(last["frame_index"]) == n - 1 and tuple(last[IMAGE_KEY].shape) == (3, 32, 32)
