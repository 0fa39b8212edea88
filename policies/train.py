"""``okami-train``: a thin preset over LeRobot's own training loop (``lerobot-train``) for ACT + DINOv2 on an
``okami-generate`` dataset.

    okami-train --dataset datasets/okami_salt --config paper --steps 20000 --out runs/salt
    okami-train --dataset datasets/okami_drawer --config tiny --steps 2000 --device cpu --out runs/drawer_tiny
    okami-train --dataset datasets/okami_salt --out runs/salt --resume          # on from runs/salt's last checkpoint

It builds lerobot-train's arguments from a preset (:data:`PRESETS`), runs it, and keeps its loss log as
``<out>/loss.csv``, written as it trains (+ ``loss.png`` at the end). By default the dataset's video is
first re-encoded once at the policy's input side into ``<dataset>/okami/frames_<side>px``
(:mod:`policies.frames`; reused by later runs) and lerobot-train reads that; ``--video-frames`` trains on
the dataset's own video. Checkpoints, optimiser state and resuming are lerobot-train's. Any argument after
``--`` goes to lerobot-train unchanged (e.g. ``-- --policy.n_encoder_layers=2``).
"""

from __future__ import annotations

import csv
import os
import re
import subprocess
import sys
from pathlib import Path
from typing import Any

from okami_envs.cli import EXIT_INTERRUPTED, ArgumentParser, non_negative_int, positive_int, usage_error

PRESETS: dict[str, dict[str, Any]] = {
    "paper": {  # the OKAMI paper's ACT table; the backbone ViT-S/14 at 224²
        "policy.backbone": "vits14",
        "policy.image_size": 224,
        "policy.chunk_size": 60,
        "policy.dim_model": 512,
        "policy.dim_feedforward": 3200,
        "policy.kl_weight": 10.0,
        "policy.optimizer_lr": 5e-5,
        "policy.optimizer_lr_backbone": 1e-5,
        "policy.temporal_ensemble_coeff": 0.01,
        "batch_size": 45,
    },
    "tiny": {  # a CPU preset: a two-layer DINOv2-architecture ViT at 112² (8×8 tokens), a small ACT
        "policy.backbone": "tiny",
        "policy.image_size": 112,
        "policy.chunk_size": 20,
        "policy.dim_model": 128,
        "policy.dim_feedforward": 512,
        "policy.n_heads": 4,
        "policy.n_encoder_layers": 2,
        "policy.n_vae_encoder_layers": 2,
        "policy.latent_dim": 16,
        "policy.kl_weight": 10.0,
        "policy.optimizer_lr": 1e-4,
        "policy.optimizer_lr_backbone": 1e-4,
        "policy.temporal_ensemble_coeff": 0.01,
        "batch_size": 16,
    },
}
LOG_LINE = re.compile(r"step:(\d+\S*) .*?loss:([0-9.eE+-]+)")
"""lerobot-train's per-step log line: ``step:200 smpl:… loss:0.412 …`` (step may read 1K, 2K…)."""


def device_auto() -> str:
    import torch

    if torch.cuda.is_available():
        return "cuda"
    if getattr(torch.backends, "mps", None) is not None and torch.backends.mps.is_available():
        return "mps"
    return "cpu"


def lerobot_train_args(
    dataset: Path,
    out: Path,
    config: str,
    steps: int,
    device: str,
    backbone_weights: Path | None,
    freeze_backbone: bool,
    seed: int,
    log_freq: int,
    save_freq: int,
    num_workers: int,
) -> list[str]:
    """lerobot-train's command-line arguments for a new run of ``config``."""
    from datagen.lerobot_format import repo_id

    task = _dataset_task(dataset)
    args = {
        "policy.type": "act_dinov2",
        "dataset.repo_id": repo_id(task),
        "dataset.root": str(dataset),
        "dataset.video_backend": "pyav",
        "output_dir": str(out),
        "steps": steps,
        "seed": seed,
        "log_freq": log_freq,
        "save_freq": save_freq,
        "num_workers": num_workers,
        "policy.device": device,
        "policy.push_to_hub": "false",
        "wandb.enable": "false",
        "policy.freeze_backbone": str(freeze_backbone).lower(),
        **PRESETS[config],
    }
    if backbone_weights is not None:
        args["policy.backbone_weights"] = str(backbone_weights)
    return [f"--{k}={v}" for k, v in args.items()]


def _dataset_task(dataset: Path) -> str:
    """The task of an okami-generate dataset (from its okami/config.json); raises ValueError naming the file."""
    import json

    cfg = Path(dataset) / "okami" / "config.json"
    if not (Path(dataset) / "meta" / "info.json").is_file():
        raise ValueError(f"--dataset {dataset}: not a LeRobot dataset (no meta/info.json; made by okami-generate?)")
    if not cfg.is_file():
        raise ValueError(f"--dataset {dataset}: no okami/config.json (not an okami-generate dataset)")
    return str(json.loads(cfg.read_text())["data_settings"]["task"])


def train_env(device: str, num_workers: int) -> dict[str, str]:
    """lerobot-train's environment: on CPU, ``OMP_NUM_THREADS`` = the cores the DataLoader workers leave
    (at least 1) unless already set; torch's default (every core) makes the training step and the workers'
    decoding contend, which cost 1.45× in step time on 2 cores with 1 worker."""
    env = dict(os.environ)
    if device == "cpu" and "OMP_NUM_THREADS" not in env:
        env["OMP_NUM_THREADS"] = str(max(1, (os.cpu_count() or 1) - num_workers))
    return env


def image_side(config: str, extra: list[str]) -> int:
    """The policy's input side in pixels: the preset's, or the last ``--policy.image_size=N`` passed through."""
    side = int(PRESETS[config]["policy.image_size"])
    for a in extra:
        if a.startswith("--policy.image_size="):
            side = int(a.split("=", 1)[1])
    return side


def _decoded(dataset: Path, config: str, extra: list[str]) -> Path:
    """``dataset`` with its video decoded once at the policy's input side, kept beside it in
    ``<dataset>/okami/frames_<side>px`` and reused by later runs (lerobot-train wants ``--out`` not to exist)."""
    from policies.frames import decoded_copy

    side = image_side(config, extra)
    dst = Path(dataset) / "okami" / f"frames_{side}px"
    print(f"okami-train: training on {dst} ({dataset}'s video decoded once into {side}² H.264 frames)", flush=True)
    return decoded_copy(dataset, dst, side)


def plot_loss(lines: list[tuple[int, float]], out: Path) -> None:
    """``<out>/loss.png``: the (step, loss) rows of a run's loss log, log scale."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot([s for s, _ in lines], [v for _, v in lines])
    ax.set(xlabel="step", ylabel="training loss (L1 + KL weight × KL)", yscale="log", title=str(out))
    fig.tight_layout()
    fig.savefig(out / "loss.png", dpi=120)
    plt.close(fig)


class LossLog:
    """``<out>/loss.csv`` written row by row as lerobot-train logs its loss, each row flushed, so that a run
    stopped any way (its wall-time budget's SIGINT, a kill, a crash) keeps every loss it logged;
    :meth:`close` draws ``loss.png``. Resuming keeps the old rows before the first new
    step (a run that logged past its last checkpoint trains those steps again)."""

    def __init__(self, out: Path, resume: bool) -> None:
        self.out = out
        self.path = out / "loss.csv"
        self.rows: list[tuple[int, float]] = []
        self._old: list[tuple[int, float]] = []
        if resume and self.path.is_file():
            with open(self.path) as f:
                self._old = [(int(r["step"]), float(r["loss"])) for r in csv.DictReader(f)]
        self._file: Any = None
        self._writer: Any = None

    def add(self, step: int, loss: float) -> None:
        if self._file is None:
            self.rows = [r for r in self._old if r[0] < step]
            self.out.mkdir(parents=True, exist_ok=True)
            self._file = open(self.path, "w", newline="")
            self._writer = csv.writer(self._file)
            self._writer.writerow(["step", "loss"])
            self._writer.writerows(self.rows)
        self.rows.append((step, loss))
        self._writer.writerow([step, loss])
        self._file.flush()

    def close(self) -> Path | None:
        """The loss log's path (and ``loss.png`` drawn beside it); None when nothing new was logged (a
        resumed run's old log is left as it was)."""
        if self._file is None:
            return None
        self._file.close()
        plot_loss(self.rows, self.out)
        return self.path


def _parse_step(s: str) -> int:
    mult = {"K": 1_000, "M": 1_000_000, "B": 1_000_000_000}
    return int(float(s[:-1]) * mult[s[-1]]) if s[-1] in mult else int(s)


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    extra: list[str] = []
    if "--" in argv:
        i = argv.index("--")
        argv, extra = argv[:i], argv[i + 1 :]
    p = ArgumentParser(prog="okami-train", description=__doc__.splitlines()[0])
    p.add_argument("--dataset", type=Path, required=True, help="an okami-generate output folder")
    p.add_argument("--config", choices=sorted(PRESETS), default="paper")
    p.add_argument("--steps", type=positive_int, default=20_000)
    p.add_argument("--device", default="auto", help="auto (cuda, then mps, then cpu), cuda, cpu, mps")
    p.add_argument("--out", type=Path, required=True, help="run folder (lerobot-train's output_dir)")
    p.add_argument("--backbone-weights", type=Path, default=None, help="local DINOv2 checkpoint (HF folder or .pth)")
    p.add_argument("--freeze-backbone", action="store_true")
    p.add_argument("--resume", action="store_true", help="continue --out from its last checkpoint")
    p.add_argument("--seed", type=non_negative_int, default=1000)
    p.add_argument("--log-freq", type=positive_int, default=50)
    p.add_argument("--save-freq", type=positive_int, default=2_000)
    p.add_argument("--num-workers", type=non_negative_int, default=2, help="DataLoader workers")
    p.add_argument(
        "--video-frames",
        action="store_true",
        help="train on the dataset's own video (default: a copy re-encoded at the policy's input side)",
    )
    args = p.parse_args(argv)

    device = device_auto() if args.device == "auto" else args.device
    if args.resume:
        last = args.out / "checkpoints" / "last" / "pretrained_model" / "train_config.json"
        if not last.is_file():
            return usage_error(p.prog, f"--resume: {args.out} has no checkpoint to resume ({last} missing)")
        cmd = [f"--config_path={last}", "--resume=true", f"--steps={args.steps}", f"--output_dir={args.out}"]
        cmd += [f"--log_freq={args.log_freq}"]
    else:
        if args.out.exists() and any(args.out.iterdir()):
            return usage_error(p.prog, f"--out {args.out} is not empty; pass --resume to continue that run")
        if args.backbone_weights is not None:
            from policies.act_dinov2.modeling_act_dinov2 import BackboneWeightsError, load_dinov2

            backbone = PRESETS[args.config]["policy.backbone"]
            try:
                load_dinov2(args.backbone_weights, backbone)
            except BackboneWeightsError as e:
                return usage_error(p.prog, f"--backbone-weights: {e}")
        try:
            _dataset_task(args.dataset)
        except ValueError as e:
            return usage_error(p.prog, e)
    print(
        f"okami-train: ACT + DINOv2 ({args.config} preset) on {args.dataset}, {args.steps} steps on {device} "
        f"→ {args.out}"
    )
    if args.backbone_weights is None and not args.resume:
        print(
            "okami-train: WARNING: the DINOv2 backbone is RANDOMLY INITIALISED and trained from scratch (no "
            "--backbone-weights; weights cannot be downloaded here)",
            flush=True,
        )
    if not args.resume:
        dataset = args.dataset if args.video_frames else _decoded(args.dataset, args.config, extra)
        cmd = lerobot_train_args(
            dataset,
            args.out,
            args.config,
            args.steps,
            device,
            args.backbone_weights,
            args.freeze_backbone,
            args.seed,
            args.log_freq,
            args.save_freq,
            args.num_workers,
        )
    full = [sys.executable, "-m", "lerobot.scripts.lerobot_train", *cmd, *extra]
    log = LossLog(args.out, args.resume)
    proc = subprocess.Popen(
        full,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        bufsize=1,
        env=train_env(device, args.num_workers),
    )
    try:
        assert proc.stdout is not None
        for line in proc.stdout:
            sys.stdout.write(line)
            m = LOG_LINE.search(line)
            if m:
                log.add(_parse_step(m.group(1)), float(m.group(2)))
        rc = proc.wait()
    except KeyboardInterrupt:
        # lerobot-train does not stop on SIGINT/SIGTERM while its DataLoader runs (measured: it went on
        # training for 2 min): end it; what it saved (every --save-freq steps) is the run's last checkpoint
        proc.kill()
        proc.wait()
        print(f"okami-train: interrupted; the last saved checkpoint is in {args.out / 'checkpoints' / 'last'}")
        rc = EXIT_INTERRUPTED
    path = log.close()
    if path:
        print(f"okami-train: loss log {path} (+ loss.png); checkpoints in {args.out / 'checkpoints'}")
    return rc


if __name__ == "__main__":
    sys.exit(main())
