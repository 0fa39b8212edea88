"""``okami-generate``: the OKAMI expert's rollouts on seeded random layouts, as training data.

    okami-generate --task drawer                                  # 20 episodes from the bundled demo
    okami-generate --task salt --episodes 1000 --workers 2 --out datasets/okami_salt --format lerobot,hdf5
    okami-generate --task salt --episodes 1000 --workers 2 --out datasets/okami_salt --resume

Episode i is layout seed ``--seed`` + i; by default only successes are kept (the paper's rule). Writes a
LeRobotDataset v3 into ``--out`` (its root), ``--out/robomimic.hdf5`` with ``--format hdf5``, and under
``--out/okami/``: the plan, one file per episode (what survives a crash and what ``--resume`` continues
from), ``summary.json`` and ``preview.mp4`` (the first kept episodes' head-camera frames). Bad input stops
before any work with one line and exit status 2; Ctrl-C keeps the finished episodes and exits 130.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from okami_envs.cli import (
    EXIT_INTERRUPTED,
    ArgumentParser,
    add_env_option_flags,
    env_option_flags,
    non_negative_int,
    positive_int,
    usage_error,
)

LOAD_SNIPPET = """from lerobot.datasets.lerobot_dataset import LeRobotDataset
ds = LeRobotDataset("{repo_id}", root="{root}")"""


def _formats(s: str) -> tuple[str, ...]:
    from datagen.config import FORMATS

    out = tuple(dict.fromkeys(x.strip() for x in s.split(",") if x.strip()))
    bad = [f for f in out if f not in FORMATS]
    if bad or not out:
        raise argparse.ArgumentTypeError(f"a comma-separated subset of {list(FORMATS)}, got {s!r}")
    return out


def build_parser() -> ArgumentParser:
    from datagen.config import BACKENDS, KEEP
    from okami_expert.cli_imitate import add_localisation_args
    from okami_expert.methods import METHODS

    p = ArgumentParser(prog="okami-generate", description=__doc__.splitlines()[0])
    p.add_argument("--task", required=True)
    p.add_argument("--episodes", type=positive_int, default=20, help="layouts to attempt (default 20)")
    p.add_argument("--workers", type=positive_int, default=None, help="worker processes (default: CPU cores)")
    p.add_argument("--out", type=Path, default=None, help="output folder (default datasets/okami_<task>)")
    p.add_argument("--format", type=_formats, default=("lerobot",), help="lerobot, hdf5 or lerobot,hdf5")
    p.add_argument("--image-size", type=positive_int, default=224, help="side of the stored head-camera images")
    p.add_argument("--depth", action="store_true", help="also store head-camera depth (metres)")
    p.add_argument("--keep", choices=KEEP, default="successes")
    p.add_argument("--resume", action="store_true", help="finish the run already in --out")
    p.add_argument("--method", choices=sorted(METHODS), default="okami")
    add_localisation_args(p)
    src = p.add_mutually_exclusive_group()
    src.add_argument(
        "--demo",
        type=Path,
        default=None,
        help="demo file; default: the task's bundled demo (demonstrator 1, layout 0, noise 1)",
    )
    src.add_argument("--plan", type=Path, default=None, help="a plan directory (okami-plan)")
    p.add_argument("--seed", type=non_negative_int, default=0, help="first layout seed (episode i: seed + i)")
    p.add_argument("--distractors", type=non_negative_int, default=0, help="clutter objects per layout (0-8)")
    add_env_option_flags(p)
    p.add_argument("--backend", choices=BACKENDS, default="local", help="local processes, or Ray actors")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    return p


def main(argv: list[str] | None = None) -> int:
    p = build_parser()
    args = p.parse_args(argv)

    from datagen.config import GenerateConfig
    from datagen.generate import GenerationInterrupted, OutputNotEmpty, ResumeMismatch, check_out, generate
    from datagen.lerobot_format import repo_id
    from okami_envs.cli import OutputError, check_writable
    from okami_envs.env import MAX_DISTRACTORS
    from okami_envs.human.demo_file import DemoFileError
    from okami_envs.tasks import TASKS
    from okami_expert.cli_imitate import _load_plan, localisation_name
    from okami_expert.plan import PlanError
    from okami_expert.planner import MasksMissing

    def fail(msg: object) -> int:
        return usage_error(p.prog, msg)

    if args.task not in TASKS:
        return fail(f"unknown task {args.task!r}; valid: {sorted(TASKS)}")
    if args.distractors > MAX_DISTRACTORS:
        return fail(f"--distractors must be at most {MAX_DISTRACTORS}; got {args.distractors}")
    out = args.out or Path("datasets") / f"okami_{args.task}"
    workers = args.workers or min(os.cpu_count() or 1, args.episodes)
    try:
        cfg = GenerateConfig(
            task=args.task,
            out=out,
            episodes=args.episodes,
            seed=args.seed,
            workers=workers,
            formats=args.format,
            image_size=args.image_size,
            depth=args.depth,
            keep=args.keep,
            method=args.method,
            localisation=args.localisation,
            backend=args.backend,
            distractors=args.distractors,
            **env_option_flags(args),
        )
        check_writable(out / "okami" / "summary.json", "--out")
        if args.backend == "ray":
            import importlib.util

            if importlib.util.find_spec("ray") is None:
                return fail("--backend ray needs Ray: pip install 'okami[ray]' (or: uv sync --extra ray)")
        resuming = check_out(cfg, args.resume)
        plan = None
        if not resuming or args.demo or args.plan:
            plan = _load_plan(args)
    except (OutputError, OutputNotEmpty, ResumeMismatch, DemoFileError, MasksMissing, PlanError, ValueError) as e:
        return fail(e)
    except KeyboardInterrupt:
        print("okami-generate: interrupted before the first episode", file=sys.stderr)
        return EXIT_INTERRUPTED
    print(
        f"okami-generate: {args.method} ({localisation_name(cfg.localisation)}) on {args.task}, seeds {cfg.seed}–"
        f"{cfg.seed + cfg.episodes - 1}, {workers} {args.backend} worker(s), keeping {args.keep} → {out}",
        flush=True,
    )
    try:
        summary = generate(cfg, plan=plan, resume=args.resume)
    except (OutputNotEmpty, ResumeMismatch) as e:
        return fail(e)
    except GenerationInterrupted as e:
        s = e.summary
        print(
            f"okami-generate: interrupted; kept {s['kept']} of {s['attempts']} finished episode(s) in {out}; "
            f"--resume finishes the other {len(s['seeds_missing'])}",
            file=sys.stderr,
        )
        return EXIT_INTERRUPTED
    if summary.get("already_complete"):
        print(f"okami-generate: {out} already holds all {summary['attempts']} episode(s) of this run; nothing to run")
    lo, hi = summary["ci95"]
    print(
        f"{summary['successes']}/{summary['attempts']} succeeded = {100 * summary['success_rate']:.0f}% "
        f"(95% CI {100 * lo:.0f}–{100 * hi:.0f}%); kept {summary['kept']} episode(s), {summary['frames_kept']} "
        f"frames; {summary['wall_s']} s"
        + (f", {summary['episodes_per_min']} episodes/min" if summary["episodes_per_min"] else "")
    )
    for reason, c in summary["failure_reasons"].items():
        print(f"  {c:3d} × {reason}")
    paths = summary["paths"]
    if "lerobot" in paths:
        print(f"LeRobot dataset: {paths['lerobot']}   load it with:")
        print("  " + LOAD_SNIPPET.format(repo_id=repo_id(args.task), root=paths["lerobot"]).replace("\n", "\n  "))
    if "hdf5" in paths:
        print(f"robomimic HDF5: {paths['hdf5']}")
    if "preview" in paths:
        print(f"video of the first episodes: {paths['preview']}")
    print(f"summary: {out / 'okami' / 'summary.json'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
