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
