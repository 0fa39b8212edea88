"""benchmarks/memory.py: the growth figure it reports, and one short run of its reset loop."""

from __future__ import annotations

import pytest


@pytest.fixture(scope="module")
def mem(load_benchmark):
    return load_benchmark("memory")


def test_growth_is_the_slope_past_the_first_tenth_per_1000(mem):
    x = [0.0, 10.0, 100.0, 200.0, 300.0, 400.0]
    leaking = [50.0, 500.0, 100.0, 102.0, 104.0, 106.0]  # a start-up jump, then 2 MB per 100
    assert mem.growth_per_1000(x, leaking) == pytest.approx(20.0)
    assert mem.growth_per_1000(x, [80.0] * 6) == pytest.approx(0.0, abs=1e-9)
    assert mem.growth_per_1000([], []) == 0.0 and mem.growth_per_1000([1.0, 2.0], [1.0, 9.0]) == 0.0


def test_a_short_reset_run_reads_rss_after_the_warm_up(mem):
    r = mem.resets("drawer", 4)
    assert r["x"] == [1.0, 2.0, 3.0, 4.0] and len(r["rss_mb"]) == 4
    assert 100 < r["first_mb"] < 20_000 and r["last_mb"] >= r["first_mb"] - 50
