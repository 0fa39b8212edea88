"""A client for any OpenAI-compatible chat-completions endpoint with image input (GPT-4V/4o, a local
vLLM or Ollama server, …), used by :class:`okami_expert.identify.VLMObjectIdentifier`.

Configuration comes from the environment (or the constructor):

    OKAMI_VLM_BASE_URL   e.g. https://api.openai.com/v1 or http://localhost:8000/v1   (required)
    OKAMI_VLM_MODEL      e.g. gpt-4o                                                 (required)
    OKAMI_VLM_API_KEY    bearer token; optional for local servers (OPENAI_API_KEY is used when unset)

Nothing here runs by default: the planner's offline identifier needs no network.
"""

from __future__ import annotations

import base64
import json
import os
import re
import time
import urllib.error
import urllib.request
from collections.abc import Sequence
from typing import Any

import cv2
import numpy as np

ENV_BASE_URL, ENV_MODEL, ENV_API_KEY = "OKAMI_VLM_BASE_URL", "OKAMI_VLM_MODEL", "OKAMI_VLM_API_KEY"


class VLMNotConfigured(RuntimeError):
    """No endpoint or model configured."""


class VLMError(RuntimeError):
    """The endpoint failed, timed out or kept answering something that is not the JSON asked for."""


def encode_image(rgb: np.ndarray, max_side_px: int = 512) -> str:
    """A ``data:image/jpeg;base64,…`` URL of an (H, W, 3) uint8 RGB frame, downscaled to ``max_side_px``."""
    h, w = rgb.shape[:2]
    s = min(1.0, max_side_px / max(h, w))
    img = cv2.resize(rgb, (int(w * s), int(h * s)), interpolation=cv2.INTER_AREA) if s < 1 else rgb
    ok, buf = cv2.imencode(".jpg", cv2.cvtColor(img, cv2.COLOR_RGB2BGR), [cv2.IMWRITE_JPEG_QUALITY, 90])
    if not ok:
        raise ValueError("could not JPEG-encode the frame")
    return "data:image/jpeg;base64," + base64.b64encode(buf.tobytes()).decode()


def parse_json_answer(text: str) -> Any:
    """The JSON value in a model's answer: inside ```json fences, or the first balanced {…} / […] in
    surrounding prose. Raises ``ValueError`` when there is none."""
    m = re.search(r"```(?:json)?\s*(.*?)```", text, flags=re.S | re.I)
    candidates = [m.group(1)] if m else []
    candidates.append(text)
    for c in candidates:
        c = c.strip()
        try:
            return json.loads(c)
        except json.JSONDecodeError:
            pass
        for opener, closer in (("{", "}"), ("[", "]")):
            start = c.find(opener)
            while start != -1:
                depth, in_str, esc = 0, False, False
                for i in range(start, len(c)):
                    ch = c[i]
                    if in_str:
                        esc = (ch == "\\") and not esc
                        if ch == '"' and not esc:
                            in_str = False
                        continue
                    if ch == '"':
                        in_str = True
                    elif ch == opener:
                        depth += 1
                    elif ch == closer:
                        depth -= 1
                        if depth == 0:
                            try:
                                return json.loads(c[start : i + 1])
                            except json.JSONDecodeError:
                                break
                start = c.find(opener, start + 1)
    raise ValueError(f"no JSON object or list in the answer: {text[:200]!r}")


class VLMClient:
    """Chat completions with images; retries on timeouts, connection errors, HTTP 429/5xx and
    unparseable answers, with exponential backoff."""

    def __init__(
        self,
        base_url: str | None = None,
        model: str | None = None,
        api_key: str | None = None,
        timeout_s: float = 60.0,
        retries: int = 3,
        backoff_s: float = 1.0,
        temperature: float = 0.0,
    ) -> None:
        self.base_url = (base_url or os.environ.get(ENV_BASE_URL) or "").rstrip("/")
        self.model = model or os.environ.get(ENV_MODEL) or ""
        self.api_key = (
            api_key if api_key is not None else os.environ.get(ENV_API_KEY) or os.environ.get("OPENAI_API_KEY")
        )
        if not self.base_url or not self.model:
            missing = [n for n, v in ((ENV_BASE_URL, self.base_url), (ENV_MODEL, self.model)) if not v]
            raise VLMNotConfigured(
                f"no VLM endpoint configured: set {' and '.join(missing)} (and {ENV_API_KEY} if the server needs a "
                "key), "
                "e.g. OKAMI_VLM_BASE_URL=https://api.openai.com/v1 OKAMI_VLM_MODEL=gpt-4o — or plan offline (the "
                "default identifier)"
            )
        self.timeout_s, self.retries, self.backoff_s, self.temperature = timeout_s, retries, backoff_s, temperature
        self.n_requests = 0

    def chat(self, prompt: str, images: Sequence[np.ndarray] = ()) -> str:
        """One completion's text for ``prompt`` with ``images`` (RGB uint8 frames) attached."""
        content: list[dict[str, Any]] = [{"type": "text", "text": prompt}]
        content += [{"type": "image_url", "image_url": {"url": encode_image(im)}} for im in images]
        body = json.dumps(
            {"model": self.model, "messages": [{"role": "user", "content": content}], "temperature": self.temperature}
        ).encode()
        headers = {"Content-Type": "application/json"}
        if self.api_key:
            headers["Authorization"] = f"Bearer {self.api_key}"
        url = self.base_url + "/chat/completions"
        last: Exception | None = None
        for attempt in range(self.retries + 1):
            if attempt:
                time.sleep(self.backoff_s * 2 ** (attempt - 1))
            self.n_requests += 1
            try:
                req = urllib.request.Request(url, data=body, headers=headers, method="POST")
                with urllib.request.urlopen(req, timeout=self.timeout_s) as r:
                    doc = json.loads(r.read().decode())
                return doc["choices"][0]["message"]["content"]
            except urllib.error.HTTPError as e:
                last = e
                if e.code != 429 and e.code < 500:
                    detail = e.read().decode(errors="replace")[:300]
                    raise VLMError(f"{url}: HTTP {e.code} {e.reason}: {detail}") from e
            except (urllib.error.URLError, TimeoutError, ConnectionError) as e:
                last = e
            except (KeyError, IndexError, json.JSONDecodeError) as e:
                raise VLMError(f"{url}: not a chat-completions response ({e!r})") from e
        raise VLMError(f"{url}: no answer after {self.retries + 1} attempts (timeout {self.timeout_s} s): {last!r}")

    def ask_json(self, prompt: str, images: Sequence[np.ndarray] = ()) -> Any:
        """``chat`` and parse the JSON in the answer, asking again (up to ``retries`` times) when there is none."""
        last = ""
        for _ in range(self.retries + 1):
            last = self.chat(prompt, images)
            try:
                return parse_json_answer(last)
            except ValueError:
                continue
        raise VLMError(f"{self.base_url}: {self.retries + 1} answers without the JSON asked for; last: {last[:200]!r}")
