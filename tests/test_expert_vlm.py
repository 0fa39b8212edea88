"""The VLM client against a local stub of an OpenAI-compatible server: recorded answers in fences or
prose are parsed, 5xx and unparseable answers are retried, slow servers time out, and a missing
configuration says which variables to set. The VLM identifier uses the answers and falls back on nonsense."""

from __future__ import annotations

import json
import threading
import time
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

import numpy as np
import pytest

from okami_expert.identify import Evidence, VLMObjectIdentifier
from okami_expert.vlm import ENV_BASE_URL, ENV_MODEL, VLMClient, VLMError, VLMNotConfigured, parse_json_answer


class Stub:
    """Serves queued (status, text, delay_s) answers in order; records the requests."""

    def __init__(self, answers):
        self.answers = list(answers)
        self.requests: list[dict] = []
        stub = self

        class Handler(BaseHTTPRequestHandler):
            def do_POST(self):
                body = json.loads(self.rfile.read(int(self.headers["Content-Length"])))
                stub.requests.append({"path": self.path, "auth": self.headers.get("Authorization"), "body": body})
                status, text, delay = stub.answers.pop(0) if stub.answers else (200, "{}", 0)
                time.sleep(delay)
                payload = json.dumps({"choices": [{"message": {"role": "assistant", "content": text}}]}).encode()
                try:
                    self.send_response(status)
                    self.send_header("Content-Type", "application/json")
                    self.send_header("Content-Length", str(len(payload)))
                    self.end_headers()
                    self.wfile.write(payload)
                except (BrokenPipeError, ConnectionResetError):
                    pass

            def log_message(self, *a):
                pass

        self.server = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.url = f"http://127.0.0.1:{self.server.server_address[1]}/v1"
        threading.Thread(target=self.server.serve_forever, daemon=True).start()

    def close(self):
        self.server.shutdown()


@pytest.fixture
def stub():
    made = []

    def make(*answers):
        s = Stub(answers)
        made.append(s)
        return s

    yield make
    for s in made:
        s.close()


def test_parse_json_in_fences_prose_and_nested():
    assert parse_json_answer('```json\n{"a": [1, 2]}\n```') == {"a": [1, 2]}
    assert parse_json_answer('Sure! The answer is {"target_object": "bottle"} — hope that helps.') == {
        "target_object": "bottle"
    }
    assert parse_json_answer('noise {"x": "a } brace in a string", "y": {"z": null}} tail') == {
        "x": "a } brace in a string",
        "y": {"z": None},
    }
    with pytest.raises(ValueError):
        parse_json_answer("I cannot tell.")


def test_client_sends_images_and_key_and_retries_5xx_and_bad_answers(stub):
    s = stub(
        (503, "busy", 0), (200, "I think it is the bottle.", 0), (200, '```json\n{"target_object": "bottle"}\n```', 0)
    )
    c = VLMClient(base_url=s.url, model="stub-model", api_key="k", backoff_s=0.01, retries=3)
    ans = c.ask_json("which?", [np.zeros((8, 8, 3), np.uint8)])
    assert ans == {"target_object": "bottle"}
    assert (
        len(s.requests) == 3 and s.requests[0]["path"] == "/v1/chat/completions" and s.requests[0]["auth"] == "Bearer k"
    )
    content = s.requests[-1]["body"]["messages"][0]["content"]
    assert content[0]["type"] == "text" and content[1]["image_url"]["url"].startswith("data:image/jpeg;base64,")


def test_client_times_out_and_gives_up(stub):
    s = stub((200, "{}", 2.0), (200, "{}", 2.0))
    c = VLMClient(base_url=s.url, model="m", timeout_s=0.3, retries=1, backoff_s=0.01)
    t0 = time.perf_counter()
    with pytest.raises(VLMError, match="no answer after 2 attempts"):
        c.chat("hello")
    assert time.perf_counter() - t0 < 1.5


def test_client_4xx_is_not_retried(stub):
    s = stub((401, "bad key", 0))
    with pytest.raises(VLMError, match="HTTP 401"):
        VLMClient(base_url=s.url, model="m", retries=3, backoff_s=0.01).chat("hello")
    assert len(s.requests) == 1


def test_missing_configuration_names_the_variables(monkeypatch):
    monkeypatch.delenv(ENV_BASE_URL, raising=False)
    monkeypatch.delenv(ENV_MODEL, raising=False)
    with pytest.raises(VLMNotConfigured, match=f"{ENV_BASE_URL} and {ENV_MODEL}"):
        VLMClient()
    with pytest.raises(VLMNotConfigured):
        VLMObjectIdentifier()


def _evidence():
    from okami_envs.human.demo_file import HumanDemo

    T = 6
    demo = HumanDemo(
        rgb=np.zeros((T, 8, 8, 3), np.uint8),
        depth_m=np.ones((T, 8, 8), np.float32),
        fx=10,
        fy=10,
        cx=3.5,
        cy=3.5,
        T_world_camera=np.eye(4),
        fps=30.0,
        joints_T_world=np.tile(np.eye(4), (T, 52, 1, 1)),
        hand_keypoints=np.zeros((T, 2, 21, 3)),
    )
    return Evidence(
        demo=demo,
        object_names=["bottle", "bowl", "cup"],
        object_speed_m_s=np.array([[0.3, 0.0, 0.0]] * T),
        hand_speed_m_s=np.zeros((T, 2)),
        candidates=["bottle", "bowl", "cup"],
        cloud=lambda n, t: np.zeros((0, 3)),
        relation=lambda a, b, t: None,
    )


def test_vlm_identifier_uses_answers_and_falls_back_on_unknown_names(stub):
    s = stub(
        (200, '{"task": "pour salt", "objects": ["Bottle", "bowl", "spoon"]}', 0),
        (200, '{"target_object": "teapot"}', 0),  # not a candidate: the offline answer is kept
        (200, 'The bottle is poured into the bowl: {"reference_object": "bowl"}', 0),
        (200, '{"reference_object": null}', 0),
    )
    ident = VLMObjectIdentifier(VLMClient(base_url=s.url, model="m", backoff_s=0.01))
    ev = _evidence()
    assert ident.task_relevant(ev, ["bottle"], []) == {"bottle", "bowl"}
    assert ident.target(ev, 0, 5, ["bottle", "cup"]) == "bottle"
    assert ident.reference(ev, 0, 5, "bottle", None) == "bowl"
    assert ident.reference(ev, 0, 5, "bottle", "cup") is None
    assert [e["used"] for e in ident.log] == [True, False, True, True]
    assert (
        "bowl, cup" in s.requests[2]["body"]["messages"][0]["content"][0]["text"]
    )  # the target is not offered as its own reference
