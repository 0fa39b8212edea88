"""``okami-eval``: a trained LeRobot policy (ACT + DINOv2, or any LeRobot policy type) in an Okami env, on
seeded layouts the policy never trained on, through the same rollout function as every other policy.

    okami-eval --policy runs/salt --task salt --episodes 50 --video out/eval --json out/eval/salt.json

The policy sees only the head-camera RGB and the robot's 26 measured joints (``pixels_agent_pos``): no
plan, demo or simulator state. Layout seeds start at ``--seed`` (default: the first seed after the training
dataset's) and must not overlap the seeds the training dataset was generated from (read from its
``okami/config.json``); prints the success rate with a 95% (Wilson) interval.
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

from okami_envs.cli import EXIT_INTERRUPTED, ArgumentParser, non_negative_int, positive_int, usage_error
from okami_envs.rollout import Status


class PolicyDirError(ValueError):
    """``--policy`` is not a LeRobot checkpoint (its path and what is missing named)."""


def pretrained_dir(path: Path) -> Path:
    """The ``pretrained_model`` folder of a run folder (its last checkpoint), a checkpoint, or itself."""
    for cand in (path / "checkpoints" / "last" / "pretrained_model", path / "pretrained_model", path):
        if (cand / "config.json").is_file() and (cand / "model.safetensors").is_file():
            return cand
    raise PolicyDirError(f"--policy {path}: no LeRobot checkpoint (config.json + model.safetensors) found in it")


def training_seeds(ckpt: Path) -> tuple[list[int], str | None]:
    """The layout seeds of the dataset a checkpoint was trained on (from lerobot-train's train_config.json
    and the dataset's okami/config.json), and that dataset's task; ([], None) when unknown."""
    tc = ckpt / "train_config.json"
    if not tc.is_file():
        return [], None
    root = json.loads(tc.read_text()).get("dataset", {}).get("root")
    cfg = Path(root) / "okami" / "config.json" if root else None
    if cfg is None or not cfg.is_file():
        return [], None
    doc = json.loads(cfg.read_text())
    first = int(doc["data_settings"]["seed"])
    seeds = set(range(first, first + int(doc["settings"]["episodes"])))
    summary = cfg.with_name("summary.json")
    if summary.is_file():  # the seeds the run really laid out (a resumed run may have extended the range)
        sm = json.loads(summary.read_text())
        seeds |= {int(x) for x in sm.get("seeds_kept", [])}
        seeds |= {int(x["seed"]) if isinstance(x, dict) else int(x) for x in sm.get("seeds_failed", [])}
    return sorted(seeds), str(doc["data_settings"]["task"])


class LeRobotPolicy:
    """A LeRobot policy (with its saved pre/post-processors) as an :class:`okami_envs.rollout.Policy`."""

    def __init__(self, ckpt: Path, device: str = "cpu") -> None:
        from lerobot.configs import PreTrainedConfig
        from lerobot.policies.factory import get_policy_class, make_pre_post_processors

        import policies.act_dinov2  # noqa: F401  (registers act_dinov2 without relying on plugin discovery)

        cfg = PreTrainedConfig.from_pretrained(ckpt)
        cfg.device = device
        self.policy = get_policy_class(cfg.type).from_pretrained(ckpt, config=cfg)
        self.policy.eval()
        self.pre, self.post = make_pre_post_processors(
            cfg, pretrained_path=str(ckpt), preprocessor_overrides={"device_processor": {"device": device}}
        )
        self.image_keys = [k for k in cfg.input_features if k.startswith("observation.images.")]
        self.image_hw = tuple(cfg.input_features[self.image_keys[0]].shape[1:]) if self.image_keys else (224, 224)
        self.status, self.reason = Status.ACTING, None
        self.config = cfg

    def reset(self, seed: int | None = None) -> None:
        self.policy.reset()
        self.pre.reset()
        self.post.reset()

    def act(self, obs: Any) -> np.ndarray:
        import torch

        img = torch.from_numpy(np.ascontiguousarray(obs["pixels"]["robotview"])).permute(2, 0, 1).float() / 255.0
        batch: dict[str, Any] = {k: img[None] for k in self.image_keys}
        batch["observation.state"] = torch.from_numpy(np.asarray(obs["agent_pos"], dtype=np.float32))[None]
        batch["task"] = [""]
        with torch.inference_mode():
            action = self.policy.select_action(self.pre(batch))
            action = self.post(action)
        return action[0].cpu().numpy().astype(np.float32)


def evaluate(
    ckpt: Path,
    task: str,
    episodes: int,
    seed: int,
    device: str = "cpu",
    video_dir: Path | None = None,
    video_episodes: int = 3,
    show_progress: bool = True,
) -> dict[str, Any]:
    """Episodes ``seed`` … ``seed + episodes - 1`` of the policy; Ctrl-C keeps the finished ones."""
    from tqdm import tqdm

    import okami_envs
    from okami_envs.rollout import log_episode, rollout
    from okami_expert.cli_imitate import wilson_ci95

    policy = LeRobotPolicy(ckpt, device)
    h, w = policy.image_hw
    env = okami_envs.make_env(
        task, obs_type="pixels_agent_pos", width=int(w), height=int(h), render_mode="rgb_array" if video_dir else None
    )
    rows: list[dict[str, Any]] = []
    interrupted = False
    t0 = time.perf_counter()
    try:
        for ep in tqdm(range(episodes), desc=f"eval {task}", unit="episode", disable=not show_progress or None):
            frames: list[np.ndarray] = []
            travel = {"right": 0.0, "left": 0.0}
            last: list[np.ndarray] = []

            def keep(
                t: int,
                obs: Any,
                action: np.ndarray,
                info: dict[str, Any],
                ep: int = ep,
                frames: list = frames,
                travel: dict[str, float] = travel,
                last: list[np.ndarray] = last,
            ) -> None:
                if last:  # which arm the policy works with: its commanded joint path per arm
                    step = np.abs(np.asarray(action, dtype=np.float64) - last[0])
                    travel["right"] += float(step[:7].sum())
                    travel["left"] += float(step[7:14].sum())
                    last[0] = np.asarray(action, dtype=np.float64)
                else:
                    last.append(np.asarray(action, dtype=np.float64))
                if video_dir is not None and ep < video_episodes and t % 2 == 0:
                    frames.append(env.render())

            e = rollout(env, policy, seed + ep, on_step=keep)
            rows.append(
                {
                    "seed": e.seed,
                    "success": e.success,
                    "outcome": e.outcome.name.lower(),
                    "steps": e.steps,
                    "final": e.metrics(),
                    "arm_travel_rad": {k: round(v, 3) for k, v in travel.items()},
                }
            )
            log_episode(f"eval {task}", ep + 1, episodes, e, sum(r["success"] for r in rows), show_progress)
            if frames and video_dir is not None:
                from okami_envs.video import write_mp4

                write_mp4(video_dir / f"{task}_seed{seed + ep}.mp4", np.stack(frames), fps=10)
    except KeyboardInterrupt:
        interrupted = True
    env.close()
    k = sum(r["success"] for r in rows)
    return {
        "task": task,
        "policy": str(ckpt),
        "policy_type": policy.config.type,
        "backbone_init": getattr(policy.config, "backbone_init", None),
        "device": device,
        "success_rate": k / len(rows) if rows else 0.0,
        "ci95": list(wilson_ci95(k, len(rows))),
        "episodes": rows,
        "wall_s": round(time.perf_counter() - t0, 1),
        "interrupted": interrupted,
    }


def main(argv: list[str] | None = None) -> int:
    p = ArgumentParser(prog="okami-eval", description=__doc__.splitlines()[0])
    p.add_argument("--policy", type=Path, required=True, help="an okami-train run folder or a checkpoint folder")
    p.add_argument("--task", required=True)
    p.add_argument("--episodes", type=positive_int, default=50)
    p.add_argument("--seed", type=non_negative_int, default=None, help="first layout seed (default: after training's)")
    p.add_argument("--device", default="auto")
    p.add_argument("--video", type=Path, default=None, help="folder for mp4s of the first 3 episodes")
    p.add_argument("--json", type=Path, default=None)
    args = p.parse_args(argv)

    from okami_envs.cli import OutputError, check_writable, write_json
    from okami_envs.tasks import TASKS
    from policies.train import device_auto

    if args.task not in TASKS:
        return usage_error(p.prog, f"unknown task {args.task!r}; valid: {sorted(TASKS)}")
    try:
        ckpt = pretrained_dir(args.policy)
        if args.json is not None:
            check_writable(args.json, "--json")
        if args.video is not None:
            check_writable(args.video, "--video", is_dir=True)
    except (PolicyDirError, OutputError) as e:
        return usage_error(p.prog, e)
    trained, trained_task = training_seeds(ckpt)
    if trained_task and trained_task != args.task:
        return usage_error(p.prog, f"--policy was trained on {trained_task!r}, not {args.task!r}")
    seed = args.seed if args.seed is not None else (max(trained) + 1 if trained else 0)
    overlap = sorted(set(range(seed, seed + args.episodes)) & set(trained))
    if overlap:
        return usage_error(
            p.prog,
            f"layout seeds {overlap[0]}…{overlap[-1]} were in the training dataset (seeds {trained[0]}–{trained[-1]}); "
            f"evaluate on held-out layouts, e.g. --seed {max(trained) + 1}",
        )
    device = device_auto() if args.device == "auto" else args.device
    res = evaluate(ckpt, args.task, args.episodes, seed, device, args.video)
    n = len(res["episodes"])
    k = sum(r["success"] for r in res["episodes"])
    lo, hi = res["ci95"]
    print(
        f"{res['policy_type']} ({res['backbone_init'] or 'backbone: see config'}), {args.task}, layouts {seed}–"
        f"{seed + n - 1}: {k}/{n} = {100 * res['success_rate']:.0f}% (95% CI {100 * lo:.0f}–{100 * hi:.0f}%), "
        f"{res['wall_s']} s on {device}"
    )
    if args.json:
        write_json(args.json, res)
    return EXIT_INTERRUPTED if res["interrupted"] else 0


if __name__ == "__main__":
    sys.exit(main())
