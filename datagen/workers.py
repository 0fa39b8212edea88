"""Run seeds in parallel: one env + expert per worker, created inside the worker (EGL contexts do not
survive a fork), each storing its own episodes (:mod:`datagen.store`) and answering with a small result row.

* :func:`run_local` — ``spawn``-ed processes, one seed at a time each; a worker that dies (segfault, out
  of memory, killed) is restarted and its seed retried once, then reported as failed.
* :func:`run_ray` — the same workers as Ray actors (``pip install 'okami[ray]'``), for users who outgrow
  one machine (the output folder must then be on a file system every node sees).

A worker is made by ``make_job(arg)`` → ``job(seed) -> dict``, both picklable top-level functions, so that
tests can run the pool machinery with jobs of their own.
"""

from __future__ import annotations

import collections
import multiprocessing as mp
import os
import signal
import traceback
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from multiprocessing.connection import Connection, wait
from typing import Any

Job = Callable[[int], dict[str, Any]]
MakeJob = Callable[[Any], Job]
OnResult = Callable[[dict[str, Any]], None]
OnEvent = Callable[[str], None]

MAX_ATTEMPTS: int = 2
"""A seed whose worker died is run at most this often (the first try and one retry)."""


class WorkerInitError(RuntimeError):
    """A worker could not start (its env or expert failed to build): retrying would fail the same way."""


def _one_core() -> None:
    """One thread per numerical library in a worker: N workers on N cores, not N × N threads."""
    for var in ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS"):
        os.environ.setdefault(var, "1")


def _worker_main(conn: Connection, make_job: MakeJob, arg: Any) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to handle
    _one_core()
    try:
        job = make_job(arg)
    except BaseException:
        conn.send(("init_error", traceback.format_exc()))
        return
    conn.send(("ready", None))
    while True:
        seed = conn.recv()
        if seed is None:
            return
        try:
            conn.send(("result", job(seed)))
        except Exception as e:
            conn.send(
                ("error", {"seed": seed, "error": f"{type(e).__name__}: {e}", "traceback": traceback.format_exc()})
            )


@dataclass
class _Worker:
    proc: Any
    conn: Connection
    seed: int | None = None
    ready: bool = False


def _error_row(seed: int, reason: str) -> dict[str, Any]:
    return {"seed": seed, "success": False, "kept": False, "outcome": "error", "reason": reason, "steps": 0}


def _on_death(
    seed: int,
    deaths: collections.Counter[int],
    pending: collections.deque[int],
    on_result: OnResult,
    on_event: OnEvent,
    what: str,
) -> None:
    """A worker died running ``seed`` (``what``: how, e.g. its exit code): queue the seed again the first
    time, report it as failed the second."""
    deaths[seed] += 1
    if deaths[seed] < MAX_ATTEMPTS:
        on_event(f"worker died ({what}) on seed {seed}: restarting it, retrying the seed")
        pending.appendleft(seed)
    else:
        on_event(f"worker died ({what}) on seed {seed} again: seed reported as failed")
        on_result(_error_row(seed, f"worker died twice ({what})"))


def run_local(
    seeds: Iterable[int],
    workers: int,
    make_job: MakeJob,
    arg: Any,
    on_result: OnResult,
    on_event: OnEvent = print,
) -> None:
    """Run ``seeds`` on ``workers`` processes, calling ``on_result(row)`` in the parent as each finishes
    (in completion order). An exception inside a job becomes an ``"error"`` row (not retried: it would
    fail again); a dead worker is replaced and its seed retried once, then given an ``"error"`` row."""
    pending = collections.deque(seeds)
    if not pending:
        return
    ctx = mp.get_context("spawn")
    deaths: collections.Counter[int] = collections.Counter()

    def start() -> _Worker:
        parent, child = ctx.Pipe()
        p = ctx.Process(target=_worker_main, args=(child, make_job, arg), daemon=True)
        p.start()
        child.close()
        return _Worker(p, parent)

    pool = [start() for _ in range(min(workers, len(pending)))]
    try:
        while pending or any(w.seed is not None for w in pool):
            for w in pool:
                if w.ready and w.seed is None and pending:
                    w.seed = pending.popleft()
                    w.conn.send(w.seed)
            live = [w for w in pool if w.seed is not None or not w.ready]
            if not live:
                break
            ready = wait([w.conn for w in live] + [w.proc.sentinel for w in live])
            for i, w in enumerate(pool):
                if w not in live:
                    continue
                msg = None
                if w.conn in ready:
                    try:
                        msg = w.conn.recv()
                    except (EOFError, OSError):
                        msg = None
                if msg is not None:
                    kind, body = msg
                    if kind == "init_error":
                        raise WorkerInitError(f"a worker failed to start:\n{body}")
                    if kind == "ready":
                        w.ready = True
                    elif kind == "result":
                        w.seed = None
                        on_result(body)
                    elif kind == "error":
                        w.seed = None
                        on_event(f"seed {body['seed']}: {body['error']}")
                        on_result(_error_row(body["seed"], f"error: {body['error']}"))
                    continue
                if w.proc.sentinel in ready or not w.proc.is_alive():
                    w.proc.join(timeout=5)
                    code = w.proc.exitcode
                    seed = w.seed
                    if seed is not None:
                        _on_death(seed, deaths, pending, on_result, on_event, f"exit code {code}")
                    elif not w.ready:
                        raise WorkerInitError(f"a worker died while starting (exit code {code})")
                    pool[i] = start()
    finally:
        for w in pool:
            if w.proc.is_alive() and w.ready and w.seed is None:
                try:
                    w.conn.send(None)  # done: let it close its env
                except (OSError, BrokenPipeError):
                    w.proc.kill()
            elif w.proc.is_alive():
                w.proc.kill()  # still starting (no work left for it), or interrupted mid-episode
        for w in pool:
            w.proc.join(timeout=30)
            if w.proc.is_alive():
                w.proc.kill()
                w.proc.join()


def run_ray(
    seeds: Iterable[int],
    workers: int,
    make_job: MakeJob,
    arg: Any,
    on_result: OnResult,
    on_event: OnEvent = print,
) -> None:
    """:func:`run_local`'s contract with the workers as Ray actors (Ray started locally unless a cluster
    is already initialised or ``RAY_ADDRESS`` names one)."""
    try:
        import ray
    except ImportError as e:
        raise RuntimeError("--backend ray needs Ray: pip install 'okami[ray]' (or uv sync --extra ray)") from e
    if not ray.is_initialized():
        ray.init(num_cpus=None if os.environ.get("RAY_ADDRESS") else workers, log_to_driver=False)

    @ray.remote(num_cpus=1, max_restarts=0, max_task_retries=0)
    class Actor:
        def __init__(self, make_job: MakeJob, arg: Any) -> None:
            _one_core()
            self.job = make_job(arg)

        def run(self, seed: int) -> dict[str, Any]:
            try:
                return {"kind": "result", "row": self.job(seed)}
            except Exception as e:
                return {"kind": "error", "seed": seed, "error": f"{type(e).__name__}: {e}"}

    pending = collections.deque(seeds)
    deaths: collections.Counter[int] = collections.Counter()
    actors = [Actor.remote(make_job, arg) for _ in range(min(workers, len(pending)))]  # type: ignore[attr-defined]
    in_flight: dict[Any, tuple[Any, int]] = {}
    try:
        while pending or in_flight:
            busy = {a for a, _ in in_flight.values()}
            for a in actors:
                if a not in busy and pending:
                    seed = pending.popleft()
                    in_flight[a.run.remote(seed)] = (a, seed)
            done, _ = ray.wait(list(in_flight), num_returns=1)
            for ref in done:
                a, seed = in_flight.pop(ref)
                try:
                    out = ray.get(ref)
                except ray.exceptions.RayActorError as e:
                    if "creation task" in str(e):  # its __init__ raised: every restart would fail the same way
                        raise WorkerInitError(f"a Ray worker failed to start: {e}") from e
                    actors[actors.index(a)] = Actor.remote(make_job, arg)  # type: ignore[attr-defined]
                    _on_death(seed, deaths, pending, on_result, on_event, "Ray actor lost")
                    continue
                if out["kind"] == "result":
                    on_result(out["row"])
                else:
                    on_event(f"seed {out['seed']}: {out['error']}")
                    on_result(_error_row(out["seed"], f"error: {out['error']}"))
    finally:
        for a in actors:
            ray.kill(a)


BACKENDS: dict[str, Callable[..., None]] = {"local": run_local, "ray": run_ray}
