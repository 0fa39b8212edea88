"""``okami-imitate``: plan from one human demo, then imitate it on seeded random layouts.

    okami-imitate --task drawer                                   # the bundled demo, 50 layouts, head camera
    okami-imitate --task salt --demo demos/salt.hdf5 --episodes 20 --localisation ground-truth \\
                  --method orion --distractors 4 --video out/salt.mp4 --json out/salt.json

``--localisation`` says what finds the objects: ``vision`` (default; the head camera's RGB-D and the
robot's own model, what a real robot has), ``oracle-masks`` (plus the renderer's segmentation),
``ground-truth`` (the simulator's object state; ``--no-vision`` is an alias).

Prints the success rate with a 95% (Wilson) interval and the failure reasons; writes a video of the
first episodes (third-person view) and, with ``--json``, ``{"success_rate", "ci95", "episodes": [{"seed",
"success", "outcome", "reason", …}, …]}``. Bad input stops before any work with one line and exit
status 2; Ctrl-C keeps the finished episodes (``"interrupted": true``) and exits 130.
"""

from __future__ import annotations

import argparse
import collections
import math
import re
import sys
import time
from pathlib import Path
from typing import Any

from okami_envs.cli import (
    EXIT_INTERRUPTED,
    ArgumentParser,
    add_env_option_flags,
    env_option_flags,
    non_negative_int,
    positive_int,
    usage_error,
)
from okami_expert.hand_retarget import THUMB_BEND_RULES
from okami_expert.methods import METHODS
from okami_expert.warping import HINGE_FOLLOWS, WARP_BY

EXPERT_OPTIONS: tuple[str, ...] = (
    "thumb_bend",
    "release_open_per_step",
    "release_only_opens",
    "release_opens_first",
    "warp_by",
    "across_skew_deg",
    "level_grip",
    "hinge_follows",
    "close_in_step",
)
"""The :class:`~okami_expert.expert.OkamiExpert` options this CLI passes on when given (else the expert's defaults)."""


def wilson_ci95(k: int, n: int) -> tuple[float, float]:
    """95% Wilson score interval of a success rate k/n."""
    if n == 0:
        return (0.0, 1.0)
    z = 1.959963984540054
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (max(0.0, c - h), min(1.0, c + h))


def reason_kind(reason: str) -> str:
    """A failure reason without its numbers, for counting ("… misses the warped end pose by # m")."""
    return re.sub(r"-?\d+(\.\d+)?", "#", reason)


def localisation_name(mode: str) -> str:
    """What a localisation mode reads, for reports (:data:`okami_expert.localization.LOCALISATION_READS`)."""
    from okami_expert.localization import LOCALISATION_READS

    return f"{mode}: {LOCALISATION_READS[mode]}"


def run_episodes(
    task: str,
    plan,
    episodes: int,
    seed: int,
    localisation: str,
    method: str,
    video: Path | None = None,
    video_episodes: int = 3,
    show_progress: bool = True,
    distractors: int = 0,
    mirror: bool = True,
    expert_options: dict[str, Any] | None = None,
    env_options: dict[str, Any] | None = None,
) -> dict[str, Any]:
    """Episodes ``seed`` … ``seed + episodes - 1`` of the OKAMI (or ORION) expert through
    :func:`okami_envs.rollout.rollout` (``expert_options``: more keyword arguments of
    :class:`~okami_expert.expert.OkamiExpert`; ``env_options``: of :class:`~okami_envs.env.OkamiEnv`).
    Ctrl-C stops after the finished episodes (``"interrupted": true``)."""
    import numpy as np
    from tqdm import tqdm

    import okami_envs
    from okami_envs.rollout import log_episode, rollout
    from okami_expert.expert import OkamiExpert

    env = okami_envs.make_env(
        task,
        obs_type="state",
        render_mode="rgb_array" if video else None,
        distractors=distractors,
        **(env_options or {}),
    )
    expert = OkamiExpert(plan, env, localisation=localisation, method=method, mirror=mirror, **(expert_options or {}))
    rows: list[dict[str, Any]] = []
    frames: list[np.ndarray] = []
    interrupted = False
    t0 = time.perf_counter()
    desc = f"{method} ({localisation}) {task}"
    bar = tqdm(
        range(episodes),
        desc=desc,
        unit="episode",
        disable=not show_progress or None,
    )
    try:
        for ep in bar:
            release: dict[str, bool] = {}

            def on_step(
                t: int, obs: Any, action: np.ndarray, info: dict[str, Any], ep: int = ep, release=release
            ) -> None:
                for k, v in info.items():  # the OKAMI release's own checks, met at any step
                    if k.startswith("okami_") and k.endswith("_criterion"):
                        release[k] = release.get(k, False) or bool(v)
                if video and ep < video_episodes and t % 2 == 0:
                    frames.append(env.render())

            e = rollout(env, expert, seed + ep, on_step=on_step)
            rows.append(
                {
                    "seed": e.seed,
                    "success": e.success,
                    "outcome": e.outcome.name.lower(),
                    "reason": e.reason,
                    "steps": e.steps,
                    "mirrored": bool(expert.info.get("expert_mirrored")),
                    "release_success": bool(e.success or any(release.values())),
                    "final": e.metrics(),
                }
            )
            log_episode(desc, ep + 1, episodes, e, sum(r["success"] for r in rows), show_progress)
    except KeyboardInterrupt:
        interrupted = True
    finally:
        bar.close()
    wall = time.perf_counter() - t0
    if video and frames:
        from okami_envs.video import write_mp4

        write_mp4(video, np.stack(frames), fps=10)
    env.close()
    k = sum(r["success"] for r in rows)
    return {
        "task": task,
        "method": method,
        "localisation": localisation,
        "localisation_reads": localisation_name(localisation),
        "distractors": distractors,
        "mirror": mirror,
        "success_rate": k / len(rows) if rows else 0.0,
        "ci95": list(wilson_ci95(k, len(rows))),
        "release_success_rate": sum(r["release_success"] for r in rows) / len(rows) if rows else 0.0,
        "episodes": rows,
        "interrupted": interrupted,
        "wall_s": round(wall, 1),
        "ik_ms_per_step": round(1000 * expert.ik_time_s / max(expert.ik_calls, 1), 3),
    }


def add_localisation_args(p: argparse.ArgumentParser) -> None:
    """``--localisation MODE`` and its alias ``--no-vision`` (= ground-truth), into ``args.localisation``."""
    from okami_expert.localization import LOCALISATION_READS, LOCALISATIONS

    g = p.add_mutually_exclusive_group()
    g.add_argument(
        "--localisation",
        choices=LOCALISATIONS,
        default="vision",
        help="what finds the objects: " + "; ".join(f"{k}: {v}" for k, v in LOCALISATION_READS.items()),
    )
    g.add_argument(
        "--no-vision",
        dest="localisation",
        action="store_const",
        const="ground-truth",
        help="alias of --localisation ground-truth",
    )


def _load_plan(args: argparse.Namespace):
    """The plan to imitate (from ``--plan``, ``--demo`` or the bundled demo), checked to be of ``--task``
    and, for ``--localisation vision``, to carry its objects' appearances."""
    from okami_envs.human.demo_file import read_demo
    from okami_expert.plan import load_plan
    from okami_expert.planner import Planner

    if args.plan:
        plan = load_plan(args.plan)
        source = str(args.plan)
    else:
        if args.demo is None:
            from okami_envs.human.bundled import default_demo

            args.demo = default_demo(args.task)
        demo = read_demo(args.demo)
        recorded = demo.meta.get("task")
        if recorded and recorded != args.task:
            raise ValueError(f"{args.demo}: a demo of task {recorded!r}, not {args.task!r} (use --task {recorded})")
        plan = Planner().plan_file(args.demo, demo=demo)
        source = str(args.demo)
    recorded = plan.demo.get("task")
    if recorded and recorded != args.task:
        raise ValueError(f"{source}: a plan of task {recorded!r}, not {args.task!r} (use --task {recorded})")
    if args.localisation == "vision":
        from okami_expert.localization import plan_appearances

        plan_appearances(plan)  # a plan from before appearances were recorded: say so before any work
    return plan


def main(argv: list[str] | None = None) -> int:
    p = ArgumentParser(prog="okami-imitate", description=__doc__.splitlines()[0])
    p.add_argument("--task", required=True)
    src = p.add_mutually_exclusive_group()
    src.add_argument(
        "--demo",
        type=Path,
        default=None,
        help="demo file; default: the bundled demo (demonstrator 1, layout 0, noise 1; recorded on first use)",
    )
    src.add_argument(
        "--plan", type=Path, default=None, help="a plan directory (okami-plan) instead of planning from the demo"
    )
    p.add_argument("--episodes", type=positive_int, default=50)
    p.add_argument("--seed", type=non_negative_int, default=0, help="first layout seed; episode i uses seed + i")
    add_localisation_args(p)
    p.add_argument("--distractors", type=non_negative_int, default=0, help="clutter objects on the table")
    p.add_argument(
        "--no-mirror",
        action="store_true",
        help="the paper's protocol: the demo's arm only (by default a layout it cannot reach is served by the "
        "mirror-image plan, this project's addition)",
    )
    p.add_argument("--method", choices=sorted(METHODS), default="okami")
    p.add_argument(
        "--thumb-bend",
        choices=THUMB_BEND_RULES,
        default=None,
        help="the thumb's bend while a hand wraps an object: the grip's median reading (the expert's default), "
        "the most following its swing, or each frame's reading (benchmarks/expert_options.py compares them)",
    )
    p.add_argument(
        "--release-open-per-step",
        type=float,
        default=None,
        help="how fast a hand opens to let go of what it carried, closure per control step, in (0, 1] (default: "
        "okami_expert.expert.RELEASE_OPEN_PER_STEP; 1 opens at once)",
    )
    p.add_argument(
        "--release-only-opens",
        action=argparse.BooleanOptionalAction,
        default=None,
        help="a hand letting go of what it carried never closes a joint again on the way (default: the expert's)",
    )
    p.add_argument(
        "--release-opens-first",
        action=argparse.BooleanOptionalAction,
        default=None,
        help="a hand letting go of what it carried holds its palm still while its fingers are more than "
        "okami_expert.expert.RELEASE_LAG more closed than the demo's, then moves on (default: the expert's, off)",
    )
    p.add_argument(
        "--warp-by",
        choices=WARP_BY,
        default=None,
        help="what a step's warp advances with: its share of the step's time (the paper's, the default) or of "
        "the demo palm path's horizontal length (a lift keeps the hand where it is)",
    )
    p.add_argument(
        "--across-skew-deg",
        type=float,
        default=None,
        help="how far off square across an elongated object's long axis a hand wrapping its middle may close, "
        "degrees in [0, 90) (default: okami_expert.expert.ACROSS_SKEW_DEG; 0: square across it)",
    )
    p.add_argument(
        "--level-grip",
        action=argparse.BooleanOptionalAction,
        default=None,
        help="a hand wrapping an object whole closes every finger in its grip (closed at least "
        "okami_expert.hand_retarget.GRIP_LEVEL_AT) as far as its most closed finger (default: the expert's, on)",
    )
    p.add_argument(
        "--hinge-follows",
        choices=HINGE_FOLLOWS,
        default=None,
        help="what a hand holding a hinged part and drawing it after it (a flap lifted by its handle) follows "
        "while it swings it: the demo palm's path turned about the hinge (demo) or the part, from where the hand "
        "holds it (part, the default)",
    )
    p.add_argument(
        "--close-in-step",
        action=argparse.BooleanOptionalAction,
        default=None,
        help="a hand closing on an object it wraps whole moves all its joints the same share of their way to "
        "the grip each control step, so they arrive together (default: the expert's, on); off, each joint "
        "closes at the gentle rate until it is there",
    )
    add_env_option_flags(p)
    p.add_argument("--video", type=Path, default=None, help="mp4 of the first 3 episodes")
    p.add_argument("--json", type=Path, default=None)
    args = p.parse_args(argv)

    from okami_envs.cli import OutputError, check_writable, write_json
    from okami_envs.human.demo_file import DemoFileError
    from okami_envs.tasks import TASKS
    from okami_expert.expert import check_across_skew_deg, check_release_open_per_step
    from okami_expert.plan import PlanError
    from okami_expert.planner import MasksMissing

    def fail(msg: object) -> int:
        return usage_error(p.prog, msg)

    if args.task not in TASKS:
        return fail(f"unknown task {args.task!r}; valid: {sorted(TASKS)}")
    # the expert's own checks, run before the plan is made so a bad value exits at once
    for flag, value, in_range in (
        ("--release-open-per-step", args.release_open_per_step, check_release_open_per_step),
        ("--across-skew-deg", args.across_skew_deg, check_across_skew_deg),
    ):
        if value is not None:
            try:
                in_range(value)
            except ValueError as e:
                return fail(f"{flag}: {e}")
    try:
        for opt, path in (("--json", args.json), ("--video", args.video)):
            if path is not None:
                check_writable(path, opt)
        plan = _load_plan(args)
    except (OutputError, DemoFileError, MasksMissing, PlanError, ValueError) as e:
        return fail(e)
    except KeyboardInterrupt:
        print("okami-imitate: interrupted before the first episode", file=sys.stderr)
        return EXIT_INTERRUPTED
    res = run_episodes(
        args.task,
        plan,
        args.episodes,
        args.seed,
        args.localisation,
        args.method,
        args.video,
        distractors=args.distractors,
        mirror=not args.no_mirror,
        expert_options={k: getattr(args, k) for k in EXPERT_OPTIONS if getattr(args, k) is not None},
        env_options=env_option_flags(args) or None,
    )
    res["demo"] = str(args.demo or plan.demo.get("path"))
    n = len(res["episodes"])
    k = sum(r["success"] for r in res["episodes"])
    lo, hi = res["ci95"]
    print(
        f"{args.method} ({localisation_name(args.localisation)}), {args.task}"
        f"{f', {args.distractors} distractors' if args.distractors else ''}: {k}/{n} = "
        f"{100 * res['success_rate']:.0f}% "
        f"(95% CI {100 * lo:.0f}–{100 * hi:.0f}%), {res['wall_s']} s, IK {res['ik_ms_per_step']} ms per control step"
    )
    kr = sum(r["release_success"] for r in res["episodes"])
    from okami_envs.tasks import TASKS

    check = TASKS[args.task].release_check
    if check is not None:
        print(f"  under the OKAMI release's own check ({check}): {kr}/{n}")
    fails = collections.Counter(reason_kind(r["reason"]) for r in res["episodes"] if not r["success"])
    for reason, c in fails.most_common():
        print(f"  {c:3d} × {reason}")
    if args.video and Path(args.video).exists():
        print(f"video: {args.video}")
    if args.json:
        write_json(args.json, res)
    if res["interrupted"]:
        print(
            f"okami-imitate: interrupted; kept {n} finished episode(s){f' in {args.json}' if args.json else ''}",
            file=sys.stderr,
        )
        return EXIT_INTERRUPTED
    return 0


if __name__ == "__main__":
    sys.exit(main())
