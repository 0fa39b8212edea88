"""Which objects matter, and which object is each step's target and reference.

:class:`ObjectIdentifier` is the interface; the planner hands it the evidence it gathered.

- :class:`MotionObjectIdentifier` (offline default): task-relevant = objects that moved, plus those a
  moved object ended on, in or over; target = the moved object with the highest mean keypoint speed
  in the step; reference = the closest object the target ends related to (geometry).
- :class:`VLMObjectIdentifier`: asks a vision-language model (any OpenAI-compatible endpoint, see
  :mod:`okami_expert.vlm`) the paper's three questions — the task-relevant objects, a step's target
  object, a step's reference object — on frames sampled from the demo, with the candidate names.
  Answers outside the candidates fall back to the offline identifier; the fallback is logged in the plan.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np

from okami_envs.human.demo_file import HumanDemo
from okami_expert.relations import Relation

PROMPT_RELEVANT = (
    "These frames show a person demonstrating a manipulation task at a table, in time order. "
    "The objects segmented in the scene are: {candidates}. Which of them are relevant to the task the person performs "
    "(objects they manipulate, and objects the manipulated objects are placed on, in, or poured into)? Ignore objects "
    "that only stand nearby. "
    'Answer with JSON only: {{"task": "<one sentence>", "objects": ["<name>", ...]}} using names from the list.'
)
PROMPT_TARGET = (
    "These frames, in time order, show one step of a person's demonstration. Objects: {candidates}. "
    "Which object does the person move or manipulate in this step? "
    'Answer with JSON only: {{"target_object": "<name from the list>"}}.'
)
PROMPT_REFERENCE = (
    "These frames, in time order, show one step of a person's demonstration in which the person manipulates the "
    "{target}. "
    "Other objects: {candidates}. Relative to which of them is the {target} moved (placed on, put in, poured into, "
    "hung over, pushed into)? "
    'If none, answer null. Answer with JSON only: {{"reference_object": "<name from the list>" or null}}.'
)


@dataclass
class Evidence:
    """What the planner measured, for an identifier to decide from (frames, speeds, clouds, relations)."""

    demo: HumanDemo
    object_names: list[str]  # column order of object_speed_m_s
    object_speed_m_s: np.ndarray  # (T, n_objects) keypoint speed
    hand_speed_m_s: np.ndarray  # (T, 2) [left, right]
    candidates: list[str]
    cloud: Callable[[str | None, int], np.ndarray]  # (name, frame) → (N, 3) world cloud
    relation: Callable[[str, str, int], Relation]  # (target, reference, frame) → relation


class ObjectIdentifier(Protocol):
    def task_relevant(self, ev: Evidence, moved: list[str], references: list[str]) -> set[str]:
        """The task-relevant objects among ``ev.candidates``."""
        ...

    def target(self, ev: Evidence, start: int, end: int, movers: list[str]) -> str | None:
        """The step's target object (``movers``: the objects that moved in it)."""
        ...

    def reference(self, ev: Evidence, start: int, end: int, target: str, geometric: str | None) -> str | None:
        """The step's reference object or None (``geometric``: what the geometry says)."""
        ...


class MotionObjectIdentifier:
    """Offline: motion and geometry decide; no model, no network."""

    def task_relevant(self, ev: Evidence, moved: list[str], references: list[str]) -> set[str]:
        return set(moved) | set(references)

    def target(self, ev: Evidence, start: int, end: int, movers: list[str]) -> str | None:
        if not movers:
            return None
        cols = [ev.object_names.index(n) for n in movers]
        return movers[int(np.argmax(ev.object_speed_m_s[start : end + 1, cols].mean(axis=0)))]

    def reference(self, ev: Evidence, start: int, end: int, target: str, geometric: str | None) -> str | None:
        return geometric


class VLMObjectIdentifier:
    """The paper's VLM queries. ``ask`` picks which of 'relevant', 'target', 'reference' go to the model
    (the rest use the offline answer); ``n_frames`` frames are sampled per query."""

    def __init__(
        self, client: Any = None, ask: tuple[str, ...] = ("relevant", "target", "reference"), n_frames: int = 4
    ) -> None:
        if client is None:
            from okami_expert.vlm import VLMClient

            client = VLMClient()  # raises VLMNotConfigured with the variables to set
        self.client = client
        self.ask = ask
        self.n_frames = n_frames
        self.offline = MotionObjectIdentifier()
        self.log: list[dict[str, Any]] = []

    def _frames(self, ev: Evidence, start: int, end: int) -> list[np.ndarray]:
        idx = np.unique(np.linspace(start, end, self.n_frames).round().astype(int))
        return [ev.demo.rgb[i] for i in idx]

    def _name(self, answer: Any, key: str, allowed: list[str]) -> tuple[str | None, bool]:
        v = answer.get(key) if isinstance(answer, dict) else None
        if v is None or (isinstance(v, str) and v.strip().lower() in ("null", "none", "")):
            return None, True
        if isinstance(v, str):
            for n in allowed:
                if v.strip().lower() == n.lower():
                    return n, True
        return None, False

    def task_relevant(self, ev: Evidence, moved: list[str], references: list[str]) -> set[str]:
        offline = self.offline.task_relevant(ev, moved, references)
        if "relevant" not in self.ask:
            return offline
        ans = self.client.ask_json(
            PROMPT_RELEVANT.format(candidates=", ".join(ev.candidates)), self._frames(ev, 0, ev.demo.n_frames - 1)
        )
        objs = ans.get("objects") if isinstance(ans, dict) else ans if isinstance(ans, list) else None
        names = {
            n for n in ev.candidates for o in (objs or []) if isinstance(o, str) and o.strip().lower() == n.lower()
        }
        self.log.append({"query": "relevant", "answer": ans, "used": bool(names)})
        return names or offline

    def target(self, ev: Evidence, start: int, end: int, movers: list[str]) -> str | None:
        offline = self.offline.target(ev, start, end, movers)
        if "target" not in self.ask:
            return offline
        ans = self.client.ask_json(
            PROMPT_TARGET.format(candidates=", ".join(ev.candidates)), self._frames(ev, start, end)
        )
        name, ok = self._name(ans, "target_object", ev.candidates)
        self.log.append({"query": "target", "frames": [start, end], "answer": ans, "used": ok and name is not None})
        return name if ok and name is not None else offline

    def reference(self, ev: Evidence, start: int, end: int, target: str, geometric: str | None) -> str | None:
        if "reference" not in self.ask:
            return geometric
        others = [n for n in ev.candidates if n != target]
        if not others:
            return None
        ans = self.client.ask_json(
            PROMPT_REFERENCE.format(target=target, candidates=", ".join(others)), self._frames(ev, start, end)
        )
        name, ok = self._name(ans, "reference_object", others)
        self.log.append({"query": "reference", "frames": [start, end], "answer": ans, "used": ok})
        return name if ok else geometric
