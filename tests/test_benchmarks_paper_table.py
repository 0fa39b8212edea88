"""benchmarks/paper_table.py without running rollouts: which cells the tables need, when a finished cell
is reused, and what the tables and charts show."""

from __future__ import annotations

import json
from pathlib import Path

import pytest


@pytest.fixture(scope="module")
def pt(load_benchmark):
    return load_benchmark("paper_table")


def _finished(pt, out: Path, c: dict, successes: int, code: str, interrupted: bool = False) -> None:
    eps = [{"seed": c["seed"] + i, "success": i < successes} for i in range(c["episodes"])]
    f = pt.cell_file(out, c)
    f.parent.mkdir(parents=True, exist_ok=True)
    f.write_text(json.dumps({"cell": c, "episodes": eps, "ci95": [0.1, 0.9], "code": code, "interrupted": interrupted}))


def test_the_tables_share_cells_and_each_runs_once(pt):
    cells = pt.planned_cells(["sim", "six", "demonstrators"], ["salt", "toy"], episodes=4, seed=None)
    assert len(cells) == 10  # salt and toy × 3 columns, + demonstrators 2 and 3 of each
    assert len({json.dumps(c, sort_keys=True) for c in cells}) == len(cells)
    assert {c["seed"] for c in cells if c["task"] == "salt"} == {5000}
    assert {c["seed"] for c in cells if c["task"] == "toy"} == {6000}
    assert sorted(c["demonstrator"] for c in cells if c["task"] == "toy" and c["method"] == "okami"
                  and c["localisation"] == "vision") == [1, 2, 3]  # fmt: skip


def test_a_cell_is_rerun_when_the_code_changed_unless_older_cells_are_kept(pt, tmp_path):
    c = pt.make_cell("drawer", "okami", "vision", 1, episodes=4, seed=None)
    other = pt.make_cell("drawer", "orion", "vision", 1, episodes=4, seed=None)
    abc, new = {"drawer": "abc"}, {"drawer": "new"}
    assert pt.to_run(tmp_path, [c], abc, keep_older=False) == [c]
    _finished(pt, tmp_path, c, 3, code="abc")
    _finished(pt, tmp_path, other, 1, code="abc", interrupted=True)
    assert pt.to_run(tmp_path, [c, other], abc, keep_older=False) == [other]
    assert pt.to_run(tmp_path, [c], new, keep_older=False) == [c]
    assert pt.to_run(tmp_path, [c], new, keep_older=True) == []
    bigger = pt.make_cell("drawer", "okami", "vision", 1, episodes=5, seed=None)
    assert pt.to_run(tmp_path, [bigger], abc, keep_older=True) == [bigger]  # other settings: not the same cell


def test_only_the_cells_named_run(pt):
    cells = pt.planned_cells(["sim", "six", "demonstrators"], ["salt", "toy"], episodes=4, seed=None)
    gt = pt.only_named(cells, ["*_ground-truth_*"])
    assert sorted(c["task"] for c in gt) == ["salt", "toy"] and {c["localisation"] for c in gt} == {"ground-truth"}
    toy_vision = pt.only_named(cells, ["toy_*_vision_*"])
    assert len(toy_vision) == 4 and {c["task"] for c in toy_vision} == {"toy"}  # OKAMI × 3 demonstrators, ORION
    assert pt.only_named(cells, ["toy_*_vision_*", "*_ground-truth_*"]) == [c for c in cells if c in gt + toy_vision]
    assert pt.only_named(cells, None) == cells and pt.only_named(cells, ["drawer_*"]) == []


def test_the_longest_cells_run_first(pt, tmp_path):
    a, b, c = (pt.make_cell(t, "okami", "vision", 1, episodes=4, seed=None) for t in ("salt", "toy", "drawer"))
    for cell, wall_s in ((a, 10.0), (b, 300.0)):
        _finished(pt, tmp_path, cell, 1, code="old")
        f = pt.cell_file(tmp_path, cell)
        f.write_text(json.dumps({**json.loads(f.read_text()), "wall_s": wall_s}))
    assert pt.longest_first(tmp_path, [a, b, c]) == [c, b, a]  # never run, then 300 s, then 10 s


def test_tables_mark_older_code_unbuilt_tasks_and_the_demonstrators_spread(pt, tmp_path):
    for d, k in ((1, 4), (2, 1), (3, 3)):
        _finished(pt, tmp_path, pt.make_cell("toy", "okami", "vision", d, 4, None), k, code="abc")
    _finished(pt, tmp_path, pt.make_cell("toy", "okami", "ground-truth", 1, 4, None), 2, code="old")
    codes = {"toy": "abc"}
    doc = pt.build_tables(tmp_path, ["six", "demonstrators"], ["toy", "bagging"], 4, None, codes, {"toy"}, tmp_path)
    md = pt.tables_md(doc, codes)
    assert "| toy | 6000–6003 | 4/4 = 100% (10–90%) | 2/4 = 50% (10–90%) † | — |" in md
    assert "| bagging | — | not built | not built | not built |" in md
    assert doc["demonstrators"][0]["spread_points"] == 75.0
    assert "75 points" in md


def test_code_hash_follows_the_sources_a_cell_depends_on(pt, tmp_path):
    for name in ("okami_envs", "okami_expert"):
        (tmp_path / name).mkdir()
        (tmp_path / name / "a.py").write_text("x = 1\n")
    (tmp_path / "uv.lock").write_text("lock\n")
    before = pt.code_hash(tmp_path)
    (tmp_path / "README.md").write_text("not code\n")
    (tmp_path / "okami_expert" / "a.py").write_text('"""A docstring."""\n\nx = 1  # a comment\n"""x\'s docstring."""\n')
    assert pt.code_hash(tmp_path) == before
    (tmp_path / "okami_expert" / "a.py").write_text("x = 2\n")
    assert pt.code_hash(tmp_path) != before


def test_a_task_s_code_hash_leaves_out_the_other_tasks_files_only(pt, tmp_path):
    tasks = tmp_path / "okami_envs" / "tasks"
    tasks.mkdir(parents=True)
    (tmp_path / "okami_expert").mkdir()
    (tmp_path / "uv.lock").write_text("lock\n")
    for name in ("base", "salt", "drawer"):
        (tasks / f"{name}.py").write_text("x = 1\n")
    drawer, salt = pt.code_hash(tmp_path, "drawer"), pt.code_hash(tmp_path, "salt")
    (tasks / "salt.py").write_text("x = 2\n")
    assert pt.code_hash(tmp_path, "drawer") == drawer
    assert pt.code_hash(tmp_path, "salt") != salt
    (tasks / "base.py").write_text("x = 2\n")  # shared by every task
    assert pt.code_hash(tmp_path, "drawer") != drawer


def test_bar_chart_draws_the_scored_cells_and_skips_an_empty_table(pt, tmp_path):
    _finished(pt, tmp_path, pt.make_cell("drawer", "okami", "vision", 1, 4, None), 3, code="abc")
    zero = pt.make_cell("drawer", "orion", "vision", 1, 4, None)
    _finished(pt, tmp_path, zero, 0, code="abc")
    r = json.loads(pt.cell_file(tmp_path, zero).read_text())
    r["ci95"] = [1e-17, 0.49]  # as a Wilson interval of 0/4 can come out
    pt.cell_file(tmp_path, zero).write_text(json.dumps(r))
    codes = {"salt": "abc", "drawer": "abc"}
    doc = pt.build_tables(tmp_path, ["sim"], ["salt", "drawer"], 4, None, codes, {"salt", "drawer"}, tmp_path)
    assert pt.bar_chart("sim", doc["sim"], tmp_path / "sim.png")
    assert (tmp_path / "sim.png").stat().st_size > 1000
    assert not pt.bar_chart("visuomotor", [], tmp_path / "v.png")


def test_a_recheck_keeps_a_cell_only_when_its_first_episodes_come_out_the_same(pt):
    c = pt.make_cell("drawer", "okami", "vision", 1, episodes=4, seed=None)
    eps = [{"seed": 5000 + i, "success": i != 1, "steps": 100 + i, "final": {"drawer_open_m": 0.01}} for i in range(4)]
    old = {"cell": c, "demo": "d.hdf5", "episodes": eps}
    small = pt.recheck_cell(c, 2)
    assert small["episodes"] == 2 and {**small, "episodes": 4} == c
    assert pt.recheck_cell(c, 9)["episodes"] == 4
    same = {"cell": small, "demo": "d.hdf5", "episodes": [dict(e) for e in eps[:2]]}
    assert pt.reproduces(old, same)
    one_step_more = {**same, "episodes": [eps[0], {**eps[1], "steps": 102}]}
    other_demo = {**same, "demo": "e.hdf5"}
    cut_short = {**same, "episodes": eps[:1]}
    interrupted = {**same, "interrupted": True}
    assert not any(pt.reproduces(old, r) for r in (one_step_more, other_demo, cut_short, interrupted))


def test_visuomotor_rows_give_their_evaluation_layouts_and_sort_by_training_rollouts(pt, tmp_path):
    def result(name: str, kept: int, seeds: list[int], rate: float) -> None:
        r = {"task": "drawer", "config": "tiny", "dataset": {"kept": kept}, "train_steps": 100 * kept,
             "train_wall_s": 60.0 * kept, "success_rate": rate, "ci95": [0.1, 0.9], "device": "cpu",
             "backbone_init": "random", "eval_seeds": seeds}  # fmt: skip
        (tmp_path / name).write_text(json.dumps(r))

    result("a_100.json", 100, list(range(111, 161)), 0.8)
    result("b_50.json", 50, list(range(111, 161)), 0.6)
    result("c_20.json", 20, [20, 21, 30], 1 / 3)
    (tmp_path / "notes.json").write_text(json.dumps({"task": "drawer"}))  # not a visuomotor.py result: skipped
    rows = pt.visuomotor_rows(tmp_path)
    assert [(r["rollouts"], r["layouts"], r["score"]["k"]) for r in rows] == [
        (20, "3 seeds in 20–30", 1),
        (50, "111–160", 30),
        (100, "111–160", 40),
    ]
    md = pt.tables_md({"visuomotor": rows}, {"drawer": "abc"})
    assert "| drawer | 50 | tiny | 5000 | 50.0 min | cpu | random | 111–160 | 30/50 = 60%" in md
