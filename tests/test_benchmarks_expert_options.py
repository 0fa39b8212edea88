"""benchmarks/expert_options.py: its cells' order and names, and the tables of successes per value."""

from __future__ import annotations

import pytest


@pytest.fixture(scope="module")
def tr(load_benchmark):
    return load_benchmark("expert_options")


def test_cells_run_row_by_row_with_each_rows_rules_together(tr):
    cells = tr.planned_cells(["toy", "snacks"], "thumb_bend", ["swing", "read"], [1, 2], [1], 5, 11)
    assert len(cells) == 2 * 2 * 3
    assert [(c["localisation"], c["demonstrator"]) for c in cells[:4]] == [("ground-truth", 1)] * 4
    assert [(c["task"], c["value"]) for c in cells[:4]] == [
        ("toy", "swing"),
        ("toy", "read"),
        ("snacks", "swing"),
        ("snacks", "read"),
    ]
    assert len({tr.cell_name(c) for c in cells}) == len(cells)


def test_the_table_totals_each_rule_and_marks_cells_not_run(tr):
    cells = tr.planned_cells(["toy"], "thumb_bend", ["swing", "read"], [2], [1], 2, 11)
    ep = lambda *ok: {"episodes": [{"success": s} for s in ok]}  # noqa: E731
    results = {
        "toy_ground-truth_dem1_thumb_bend=swing": ep(True, True),
        "toy_ground-truth_dem1_thumb_bend=read": ep(True, False),
        "toy_vision_dem2_thumb_bend=swing": ep(False, True),
    }
    md = tr.table(cells, results).splitlines()
    assert md[2] == "| toy | ground truth, demonstrator 1 | 2/2 | 1/2 |"
    assert md[3] == "| toy | vision, demonstrator 2 | 1/2 | — |"
    assert md[4] == "| toy | **total** | **3/4** | **1/2** |"
    assert md[-1] == "| all | **total** | **3/4** | **1/2** |"


def test_the_paired_table_counts_layouts_won_and_lost_against_the_first_rule(tr):
    cells = tr.planned_cells(["toy"], "thumb_bend", ["swing", "read"], [], [1], 3, 11)
    ep = lambda *ok: {"episodes": [{"seed": 11 + i, "success": s} for i, s in enumerate(ok)]}  # noqa: E731
    results = {
        "toy_ground-truth_dem1_thumb_bend=swing": ep(True, False, True),
        "toy_ground-truth_dem1_thumb_bend=read": ep(False, True, True),
    }
    md = tr.paired(cells, results).splitlines()
    assert md[0] == "| task | row | read vs swing |"
    assert md[2] == "| toy | ground truth, demonstrator 1 | +1 / −1 |"


def test_a_float_value_is_named_in_its_shortest_form(tr):
    (c,) = tr.planned_cells(["salt"], "release_open_per_step", [0.040], [], [1], 2, 11)
    assert tr.cell_name(c) == "salt_ground-truth_dem1_release_open_per_step=0.04"
    assert tr.value_name(1.0) == "1"


def test_yes_no_values_are_read_and_named_as_0_and_1(tr):
    assert tr.OPTIONS["release_only_opens"]("true") is True
    assert tr.OPTIONS["release_only_opens"]("0") is False
    with pytest.raises(ValueError, match="yes/no"):
        tr.OPTIONS["release_only_opens"]("maybe")
    (c,) = tr.planned_cells(["toy"], "release_only_opens", [True], [], [1], 2, 11)
    assert tr.cell_name(c) == "toy_ground-truth_dem1_release_only_opens=1"


def test_the_hull_size_goes_to_the_env_and_none_means_as_shipped(tr):
    assert tr.OPTIONS["collision_hull_vertices"]("none") is None
    assert tr.OPTIONS["collision_hull_vertices"]("64") == 64
    cells = tr.planned_cells(["salt"], "collision_hull_vertices", [None, 64], [], [1], 2, 11)
    assert [tr.cell_name(c) for c in cells] == [
        "salt_ground-truth_dem1_collision_hull_vertices=none",
        "salt_ground-truth_dem1_collision_hull_vertices=64",
    ]
    shipped, coarse = (tr.table_cell(c) for c in cells)
    assert coarse["env_options"] == {"collision_hull_vertices": 64} and coarse["expert_options"] == {}
    assert shipped["env_options"] == {"collision_hull_vertices": None}
    (single,) = tr.planned_cells(["salt"], "multi_ccd", [tr.OPTIONS["multi_ccd"]("0")], [], [1], 2, 11)
    assert tr.cell_name(single) == "salt_ground-truth_dem1_multi_ccd=0"
    assert tr.table_cell(single)["env_options"] == {"multi_ccd": False}
    (thumb,) = tr.planned_cells(["toy"], "thumb_bend", ["held"], [], [1], 2, 11)
    assert (
        tr.table_cell(thumb)["expert_options"] == {"thumb_bend": "held"} and tr.table_cell(thumb)["env_options"] == {}
    )
