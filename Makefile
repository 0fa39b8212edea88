# okami: the two commands a newcomer runs are `make demo` and `make test` (see README).
SHELL := /bin/bash
PY ?= python3
export UV_PYTHON_DOWNLOADS := never
export MUJOCO_GL := egl
UV := $(PY) -m uv

.PHONY: setup demo test test-all lint bench clean

setup:  ## create .venv from uv.lock (bootstraps uv with pip if missing), its packages compiled to bytecode once
	@$(UV) --version >/dev/null 2>&1 || $(PY) -m pip install --quiet uv
	$(UV) sync --frozen --compile-bytecode

demo: setup  ## the main job on the bundled default: 20 OKAMI rollouts of the bundled drawer demo → a LeRobot dataset
	.venv/bin/okami-generate --task drawer --out datasets/okami_drawer --resume

test: setup lint  ## lint, types, then the fast tier plus small end-to-end cases (what CI runs)
	.venv/bin/python -m pytest -m "not slow" -q --durations=20

lint: setup  ## ruff (lint + format check) and mypy on the packages
	.venv/bin/ruff check .
	.venv/bin/ruff format --check .
	.venv/bin/mypy

test-all: setup lint  ## every test, slow end-to-end ones included
	.venv/bin/python -m pytest -q

bench: setup
	.venv/bin/python benchmarks/env_speed.py
	.venv/bin/python benchmarks/plan_accuracy.py
	.venv/bin/python benchmarks/expert_ik_speed.py
	.venv/bin/python benchmarks/localization_accuracy.py
	.venv/bin/python benchmarks/trivial_policies.py

clean:
	rm -rf out .pytest_cache
