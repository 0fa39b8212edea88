"""One generation run: plan in, stored episodes and datasets out (see :func:`generate`)."""

from __future__ import annotations

import collections
import json
import os
import platform
import time
from collections.abc import Callable
from importlib import metadata
from pathlib import Path
from typing import Any

from datagen import lerobot_format, store
from datagen.config import EXPERT_CAMERA_PX, GenerateConfig
from datagen.workers import BACKENDS, MakeJob
from okami_envs.cli import write_json

CONFIG_FILE: str = "config.json"
SUMMARY_FILE: str = "summary.json"
PREVIEW_FILE: str = "preview.mp4"
PACKAGES: tuple[str, ...] = ("okami", "robosuite", "mujoco", "lerobot", "torch", "numpy", "open3d-cpu", "pin-pink")


class OutputNotEmpty(RuntimeError):
    """``--out`` holds files and ``--resume`` was not given (or they are not a run to resume)."""


class ResumeMismatch(RuntimeError):
    """``--resume`` with settings or a plan other than the run's own."""


def _job(arg: tuple[GenerateConfig, str]) -> Callable[[int], dict[str, Any]]:
    """Worker side: build the env and expert once, then run and store seeds (see :mod:`datagen.workers`)."""
    from datagen.episode import EpisodeRunner

    cfg, plan_dir = arg
    runner = EpisodeRunner(cfg, Path(plan_dir))
    model_path = store.okami_dir(cfg.out) / "model.xml"
    if not model_path.exists():
        tmp = model_path.with_name(f".model.xml.{os.getpid()}.partial")
        tmp.write_text(runner.env.model_xml())
        tmp.replace(model_path)

    def job(seed: int) -> dict[str, Any]:
        result, data = runner.run(seed)
        store.write_episode(cfg.out, result, data)
        return result

    return job


def versions() -> dict[str, str]:
    out = {"python": platform.python_version()}
    for p in PACKAGES:
        try:
            out[p] = metadata.version(p)
        except metadata.PackageNotFoundError:
            out[p] = "not installed"
    return out


def check_out(cfg: GenerateConfig, resume: bool) -> bool:
    """Check ``--out`` before any work: empty (or absent), or — with ``resume`` — a run of the same
    settings. Returns whether there is a run to resume. Raises :class:`OutputNotEmpty` or
    :class:`ResumeMismatch` with what to do."""
    out = Path(cfg.out)
    cfg_path = store.okami_dir(out) / CONFIG_FILE
    if out.exists() and not out.is_dir():
        raise OutputNotEmpty(f"--out {out}: is a file, not a folder")
    nonempty = out.exists() and any(out.iterdir())
    if not nonempty:
        return False
    if not resume:
        done = len(store.read_results(out)) if cfg_path.is_file() else 0
        what = f"an okami-generate run with {done} finished episode(s)" if cfg_path.is_file() else "other files"
        raise OutputNotEmpty(
            f"--out {out} already holds {what}; pass --resume to finish that run, or choose an empty --out"
        )
    if not cfg_path.is_file():
        raise OutputNotEmpty(f"--out {out}: not an okami-generate run (no okami/{CONFIG_FILE}); nothing to resume")
    old = json.loads(cfg_path.read_text())
    legacy = old["data_settings"].pop("vision", None)
    if legacy is not None:  # runs from before the modes were named: "vision" then meant oracle masks
        old["data_settings"]["localisation"] = "oracle-masks" if legacy else "ground-truth"
    old["data_settings"].setdefault("multi_ccd", True)  # runs from before the option had it on
    new = cfg.data_settings()
    for k in dict.fromkeys([*new, *old["data_settings"]]):  # a setting either side lacks reads None
        v = new.get(k)
        if old["data_settings"].get(k) != v:
            flag = "--" + k.replace("_", "-")
            raise ResumeMismatch(
                f"--resume: {out} was generated with {flag} {old['data_settings'].get(k)!r}, not {v!r}; "
                "resume with the run's own settings, or generate into another --out"
            )
    return True


def _prepare_out(cfg: GenerateConfig, plan, resume: bool) -> Path:
    """:func:`check_out`, then save the plan and the settings of a new run (or check a resumed run's plan);
    returns the plan directory the workers load."""
    from okami_expert.plan import load_plan, plan_hash, save_plan

    okami = store.okami_dir(cfg.out)
    cfg_path = okami / CONFIG_FILE
    if check_out(cfg, resume):
        old = json.loads(cfg_path.read_text())
        saved = load_plan(okami / "plan")
        if plan is not None and plan_hash(plan) != old["plan_hash"]:
            raise ResumeMismatch(
                f"--resume: {cfg.out} was generated from another plan (hash {old['plan_hash'][:12]}…, this one "
                f"{plan_hash(plan)[:12]}…); resume without --demo/--plan to use the run's own"
            )
        if plan_hash(saved) != old["plan_hash"]:
            raise ResumeMismatch(f"{okami / 'plan'}: the saved plan no longer matches the run's hash")
        if old["settings"] != cfg.to_json():  # e.g. more --episodes: the config says what the run now covers
            write_json(cfg_path, {**old, "settings": cfg.to_json()})
        return okami / "plan"
    if plan is None:
        raise ValueError("a plan is needed to start a run")
    okami.mkdir(parents=True, exist_ok=True)
    save_plan(plan, okami / "plan")
    write_json(
        cfg_path, {"data_settings": cfg.data_settings(), "plan_hash": plan_hash(plan), "settings": cfg.to_json()}
    )
    return okami / "plan"


def generate(
    cfg: GenerateConfig,
    plan=None,
    resume: bool = False,
    show_progress: bool = True,
    make_job: MakeJob | None = None,
    log: Callable[[str], None] | None = None,
) -> dict[str, Any]:
    """Run (or, with ``resume``, finish) ``cfg``'s episodes and write its datasets; returns the summary,
    also written to ``<out>/okami/summary.json``. ``plan`` is needed for a new run; a resumed run uses
    the plan it saved. Ctrl-C stops after the finished episodes, which go into the datasets
    (``"interrupted": true``)."""
    from tqdm import tqdm

    from okami_envs.env import OkamiEnv
    from okami_envs.tasks import TASKS
    from okami_expert.cli_imitate import localisation_name, reason_kind, wilson_ci95
    from okami_expert.plan import load_plan, plan_hash

    t_start = time.perf_counter()
    plan_dir = _prepare_out(cfg, plan, resume)
    out = Path(cfg.out)
    store.clean_partials(out)
    results: dict[int, dict[str, Any]] = {s: r for s, r in store.read_results(out).items() if s in set(cfg.seeds)}
    todo = [s for s in cfg.seeds if s not in results]
    resumed = len(results)
    finished = _finished_summary(cfg, results)
    if not todo and finished is not None:
        return {**finished, "already_complete": True}  # a complete run resumed: its datasets are written

    lerobot = None
    if "lerobot" in cfg.formats:
        lerobot = lerobot_format.LeRobotWriter(
            out, cfg.task, TASKS[cfg.task].instruction, OkamiEnv.control_freq_hz, cfg.image_size, cfg.depth
        )
    order = list(cfg.seeds)
    written: list[int] = []
    preview: list[Any] = []
    cursor = 0

    def flush(final: bool = False) -> None:
        """Write finished kept episodes into the LeRobot dataset in seed order (at the end, past gaps)."""
        nonlocal cursor
        while cursor < len(order) and (order[cursor] in results or final):
            s = order[cursor]
            cursor += 1
            r = results.get(s)
            if r is None or not r.get("kept"):
                continue
            data = store.read_data(store.data_path(out, s)) if lerobot or len(preview) < cfg.video_episodes else None
            if lerobot is not None and data is not None:
                lerobot.add(data)
            if data is not None and len(preview) < cfg.video_episodes:
                preview.append(data.rgb)
            written.append(s)

    say = log or (lambda m: tqdm.write(m))
    bar = tqdm(
        total=len(cfg.seeds), initial=resumed, desc=f"generate {cfg.task}", unit="ep", disable=not show_progress or None
    )
    events: list[str] = []
    run_t0 = time.perf_counter()
    n_new, new_steps = 0, 0

    def on_result(row: dict[str, Any]) -> None:
        nonlocal n_new, new_steps
        results[int(row["seed"])] = row
        n_new += 1
        new_steps += int(row.get("steps", 0))
        k = sum(bool(r.get("success")) for r in results.values())
        rate = n_new / max(time.perf_counter() - run_t0, 1e-9) * 60
        bar.set_postfix_str(f"success {k}/{len(results)} = {100 * k / len(results):.0f}%, {rate:.1f} ep/min")
        bar.update(1)
        flush()

    def on_event(msg: str) -> None:
        events.append(msg)
        say(f"okami-generate: {msg}")

    flush()
    interrupted = False
    try:
        if todo:
            BACKENDS[cfg.backend](todo, cfg.workers, make_job or _job, (cfg, str(plan_dir)), on_result, on_event)
    except KeyboardInterrupt:
        interrupted = True
    finally:
        bar.close()
    flush(final=True)
    paths: dict[str, str] = {}
    if lerobot is not None:
        paths["lerobot"] = str(lerobot.close())
    kept = [s for s in order if results.get(s, {}).get("kept")]
    if "hdf5" in cfg.formats:
        from datagen.robomimic_format import write_robomimic

        model_xml_path = store.okami_dir(out) / "model.xml"
        env_args = {
            "env_name": TASKS[cfg.task].env_id,
            "type": "okami",
            "env_kwargs": {
                "task": cfg.task,
                "obs_type": "state",
                "width": EXPERT_CAMERA_PX,
                "height": EXPERT_CAMERA_PX,
                **cfg.env_kwargs(),
            },
        }
        xml = model_xml_path.read_text() if model_xml_path.is_file() else ""
        paths["hdf5"] = str(write_robomimic(out, kept, env_args, xml))
    if preview:
        import numpy as np

        from okami_envs.video import write_mp4

        paths["preview"] = str(write_mp4(store.okami_dir(out) / PREVIEW_FILE, np.concatenate(preview), fps=20))

    done = [results[s] for s in order if s in results]
    succ = [r for r in done if r.get("success")]
    failed = [r for r in done if not r.get("success")]
    frames = sum(int(r["steps"]) for r in done if r.get("kept"))
    run_wall = time.perf_counter() - run_t0
    sim_s = new_steps / OkamiEnv.control_freq_hz
    summary: dict[str, Any] = {
        "task": cfg.task,
        "out": str(out),
        "attempts": len(done),
        "successes": len(succ),
        "kept": len(kept),
        "success_rate": len(succ) / len(done) if done else 0.0,
        "ci95": list(wilson_ci95(len(succ), len(done))),
        "frames_kept": frames,
        "seeds_kept": kept,
        "seeds_failed": [{"seed": r["seed"], "outcome": r["outcome"], "reason": r["reason"]} for r in failed],
        "failure_reasons": dict(collections.Counter(reason_kind(r["reason"]) for r in failed).most_common()),
        "seeds_physics_unstable": [r["seed"] for r in done if r["outcome"] == "physics_unstable"],
        "seeds_missing": [s for s in order if s not in results],
        "worker_events": events,
        "localisation": cfg.localisation,
        "localisation_reads": localisation_name(cfg.localisation),
        "plan_hash": plan_hash(load_plan(plan_dir)),
        "settings": cfg.to_json(),
        "versions": versions(),
        "resumed_from": resumed,
        "episodes_this_run": n_new,
        "wall_s": round(time.perf_counter() - t_start, 1),
        "episodes_per_min": round(n_new / run_wall * 60, 2) if n_new else None,
        "sim_s_per_wall_s_per_worker": round(sim_s / run_wall / cfg.workers, 3) if n_new else None,
        "paths": paths,
        "interrupted": interrupted,
    }
    write_json(store.okami_dir(out) / SUMMARY_FILE, summary)
    if interrupted:
        raise GenerationInterrupted(summary)
    return summary


def _finished_summary(cfg: GenerateConfig, results: dict[int, dict[str, Any]]) -> dict[str, Any] | None:
    """The saved summary of a run whose datasets hold exactly ``results``' kept seeds, else None."""
    path = store.okami_dir(cfg.out) / SUMMARY_FILE
    if not path.is_file():
        return None
    s = json.loads(path.read_text())
    kept = [k for k in cfg.seeds if results.get(k, {}).get("kept")]
    written = all(Path(p).exists() for p in s.get("paths", {}).values())
    formats = {"lerobot", "hdf5"} & set(cfg.formats) <= set(s.get("paths", {}))
    if s.get("interrupted") or s.get("seeds_kept") != kept or s.get("attempts") != len(cfg.seeds):
        return None
    return s if written and formats else None


class GenerationInterrupted(KeyboardInterrupt):
    """Ctrl-C during a run: the finished episodes were written (``summary`` says what is missing)."""

    def __init__(self, summary: dict[str, Any]) -> None:
        super().__init__("interrupted")
        self.summary = summary
