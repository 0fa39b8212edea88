"""The speed figures of the whole chain, each measured in this one run on this machine.

Per task (``--tasks``, default drawer and salt):
  * env.step without cameras against the raw physics of the same control step (25 × mj_step), and the ratio
  * env.reset; the head camera's RGB, RGB-D and RGB-D + segmentation at 224², ms per frame, with the
    robot's light display meshes (the default) and its full ones
  * planning the bundled demo, s
  * localising each of the plan's objects at a step start, ms, in each mode (``--localisations``)
  * the expert: its step start (localisation, retargeting, reachability), s, and IK, ms per control step
  * rollout speed as a multiple of real time (simulated s per wall s, one core): the expert alone (no
    images), and recording as ``okami-generate`` does (224² head-camera RGB every step)
and ACT + DINOv2 (``--act-config``, default tiny, on ``--act-device``): training samples/s (forward,
backward and optimiser step on a random batch of the preset's size) and inference ms per control step
(``select_action``, temporal ensembling included).

    .venv/bin/python benchmarks/speed.py                                   # drawer + salt, tiny ACT, CPU
    .venv/bin/python benchmarks/speed.py --tasks toy --episodes 1 --json out/speed.json
    .venv/bin/python benchmarks/speed.py --tasks --act-config paper --act-device cuda   # ACT only, GPU

Prints a table per part and, with ``--json``, writes every figure. Figures vary with the machine's load: a
ratio is only meaningful within one run.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path
from typing import Any

os.environ.setdefault("MUJOCO_GL", "egl")

import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))

from env_speed import mean_ms  # noqa: E402


def bench_env(task: str, steps: int) -> dict[str, float]:
    """env.step, raw physics, reset and head-camera frames (``env_speed.bench_task``)."""
    from env_speed import bench_task

    r = bench_task(task, steps)
    return {**r, "step_over_physics": r["step_ms"] / r["physics_ms"]}


def bench_plan_and_localise(task: str, localisations: list[str], layouts: int) -> dict[str, Any]:
    """Plan the bundled demo (s), then localise each object's first plan cloud at ``layouts`` layouts
    (seeds 1 …) with ``delta``, a fresh localiser per layout as an episode's is: ms per object, per mode.
    (The expert registers an object with a hinged part over the part's turn as well, which costs more:
    that is in its step start.)"""
    from localization_accuracy import first_clouds

    import okami_envs
    from okami_envs.human.bundled import default_demo
    from okami_expert.localization import NotVisible, make_localiser
    from okami_expert.planner import Planner

    demo = default_demo(task, show_progress=False)
    t0 = time.perf_counter()
    plan = Planner().plan_file(demo)
    plan_s = time.perf_counter() - t0
    clouds = {n: np.asarray(c, dtype=np.float64) for n, c in first_clouds(plan).items()}
    env = okami_envs.make_env(task, obs_type="state")
    e = env.unwrapped
    out: dict[str, Any] = {"plan_s": plan_s, "demo": str(demo), "localise_ms": {}}
    for mode in localisations:
        times = []
        for seed in range(0, layouts + 1):  # layout 0 warms the renderer up, untimed
            env.reset(seed=seed)
            loc = make_localiser(mode, e, plan)
            for name, cloud in clouds.items():
                t0 = time.perf_counter()
                try:
                    loc.delta(name, cloud)
                except NotVisible:
                    continue
                if seed > 0:
                    times.append(1000.0 * (time.perf_counter() - t0))
        out["localise_ms"][mode] = float(np.mean(times)) if times else float("nan")
    env.close()
    out["plan"] = plan
    return out


def bench_rollouts(task: str, plan, episodes: int, seed: int) -> dict[str, float]:
    """The expert through the rollout seam without images, then ``okami-generate``'s own episode runner
    (224² head-camera RGB recorded every step): simulated seconds per wall second, episodes per minute,
    the expert's step start (s) and IK (ms per control step)."""
    import tempfile

    from datagen.config import GenerateConfig
    from datagen.episode import EpisodeRunner
    from okami_envs.rollout import rollout
    from okami_expert.plan import save_plan

    with tempfile.TemporaryDirectory() as tmp:
        runner = EpisodeRunner(GenerateConfig(task, out=Path(tmp) / "data", image_size=224), save_plan(plan, tmp))
    dt_s = 1.0 / runner.env.unwrapped.control_freq_hz
    out: dict[str, float] = {}
    for label in ("no_images", "rgb224"):
        sim_s = wall_s = 0.0
        ok = 0
        for ep in range(episodes):
            t0 = time.perf_counter()
            if label == "no_images":
                e = rollout(runner.env, runner.expert, seed + ep)
                steps, success = e.steps, e.success
            else:
                row, _ = runner.run(seed + ep)
                steps, success = row["steps"], row["success"]
            wall_s += time.perf_counter() - t0
            sim_s += steps * dt_s
            ok += int(success)
        out[f"{label}_x_real_time"] = sim_s / wall_s
        out[f"{label}_episodes_per_min"] = 60.0 * episodes / wall_s
        out[f"{label}_successes"] = ok
    out["step_start_s"] = runner.expert.begin_time_s / max(runner.expert.begin_calls, 1)
    out["ik_ms_per_step"] = 1000.0 * runner.expert.ik_time_s / max(runner.expert.ik_calls, 1)
    runner.close()
    return out


def bench_act(config: str, device: str, iters: int) -> dict[str, Any]:
    """ACT + DINOv2 at a ``policies.train`` preset: training samples/s on random batches of the preset's
    batch size and image side, and ``select_action`` ms per control step. Random weights: speed only."""
    import torch
    from lerobot.configs.types import FeatureType, PolicyFeature

    from policies.act_dinov2 import ACTDinov2Config
    from policies.act_dinov2.modeling_act_dinov2 import ACTDinov2Policy
    from policies.train import PRESETS

    preset = PRESETS[config]
    side = int(preset["policy.image_size"])
    batch = int(preset["batch_size"])
    kw = {k.removeprefix("policy."): v for k, v in preset.items() if k.startswith("policy.")}
    cfg = ACTDinov2Config(
        **kw,
        input_features={
            "observation.images.robotview": PolicyFeature(FeatureType.VISUAL, (3, side, side)),
            "observation.state": PolicyFeature(FeatureType.STATE, (26,)),
        },
        output_features={"action": PolicyFeature(FeatureType.ACTION, (26,))},
        device=device,
    )
    torch.manual_seed(0)
    policy = ACTDinov2Policy(cfg).to(device)
    opt = torch.optim.AdamW(policy.parameters(), lr=1e-5)
    chunk = cfg.chunk_size

    def sync() -> None:
        if device.startswith("cuda"):
            torch.cuda.synchronize()

    def train_step() -> None:
        b = {
            "observation.images.robotview": torch.rand(batch, 3, side, side, device=device),
            "observation.state": torch.randn(batch, 26, device=device),
            "action": torch.randn(batch, chunk, 26, device=device),
            "action_is_pad": torch.zeros(batch, chunk, dtype=torch.bool, device=device),
        }
        policy.train()
        loss, _ = policy.forward(b)
        opt.zero_grad()
        loss.backward()
        opt.step()
        sync()

    train_ms = mean_ms(train_step, iters)
    policy.eval()
    policy.reset()
    obs = {
        "observation.images.robotview": torch.rand(1, 3, side, side, device=device),
        "observation.state": torch.randn(1, 26, device=device),
    }

    def infer() -> None:
        with torch.no_grad():
            policy.select_action(obs)
        sync()

    infer_ms = mean_ms(infer, max(iters, 20))
    return {
        "config": config,
        "device": device,
        "batch": batch,
        "image_px": side,
        "train_samples_per_s": 1000.0 * batch / train_ms,
        "infer_ms_per_step": infer_ms,
        "parameters_m": sum(p.numel() for p in policy.parameters()) / 1e6,
    }


def main(argv: list[str] | None = None) -> int:
    from okami_expert.localization import LOCALISATIONS

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--tasks", nargs="*", default=["drawer", "salt"], help="none: ACT only")
    p.add_argument("--steps", type=int, default=200, help="env steps timed per task")
    p.add_argument("--layouts", type=int, default=3, help="layouts localised per mode")
    p.add_argument("--localisations", nargs="+", choices=LOCALISATIONS, default=["vision", "ground-truth"])
    p.add_argument("--episodes", type=int, default=2, help="rollouts per task and recording mode")
    p.add_argument("--seed", type=int, default=1, help="the first rollout layout")
    p.add_argument("--act-config", choices=["tiny", "paper", "none"], default="tiny")
    p.add_argument("--act-device", default="cpu")
    p.add_argument("--act-iters", type=int, default=5)
    p.add_argument("--json", default=None)
    args = p.parse_args(argv)

    print(f"speed, {os.cpu_count()} CPU cores, MUJOCO_GL={os.environ['MUJOCO_GL']}")
    results: dict[str, Any] = {"cpu_count": os.cpu_count(), "tasks": {}}
    for task in args.tasks:
        r: dict[str, Any] = bench_env(task, args.steps)
        pl = bench_plan_and_localise(task, args.localisations, args.layouts)
        plan = pl.pop("plan")
        r.update(pl)
        r.update(bench_rollouts(task, plan, args.episodes, args.seed))
        results["tasks"][task] = r
        loc = ", ".join(f"{m} {v:.0f} ms" for m, v in r["localise_ms"].items())
        print(
            f"{task}: env.step {r['step_ms']:.2f} ms vs physics {r['physics_ms']:.2f} ms "
            f"({r['step_over_physics']:.2f}x); reset {r['reset_ms']:.1f} ms; head camera 224²: RGB "
            f"{r['cam_rgb_ms']:.1f}, RGB-D {r['cam_rgbd_ms']:.1f}, RGB-D+seg {r['cam_rgbd_seg_ms']:.1f} ms "
            f"(full meshes: {r['full_cam_rgb_ms']:.1f}, {r['full_cam_rgbd_ms']:.1f}, "
            f"{r['full_cam_rgbd_seg_ms']:.1f} ms); env build in a fresh process "
            f"{r['make_s']:.1f} s (full meshes {r['full_make_s']:.1f} s)\n"
            f"  plan {r['plan_s']:.1f} s; localise an object: {loc}; expert step start {r['step_start_s']:.2f} s, "
            f"IK {r['ik_ms_per_step']:.2f} ms per step\n"
            f"  rollouts ({args.episodes} each, one core): {r['no_images_x_real_time']:.2f}x real time without "
            f"images ({r['no_images_episodes_per_min']:.1f} episodes/min), {r['rgb224_x_real_time']:.2f}x "
            f"recording 224² RGB ({r['rgb224_episodes_per_min']:.1f} episodes/min)"
        )
    if args.act_config != "none":
        a = bench_act(args.act_config, args.act_device, args.act_iters)
        results["act"] = a
        print(
            f"ACT + DINOv2 ({a['config']}, {a['parameters_m']:.1f} M parameters, {a['image_px']}² image, batch "
            f"{a['batch']}, {a['device']}): training {a['train_samples_per_s']:.1f} samples/s, inference "
            f"{a['infer_ms_per_step']:.1f} ms per step"
        )
    if args.json:
        from okami_envs.cli import write_json

        write_json(Path(args.json), results)
        print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
