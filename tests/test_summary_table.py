"""tools/summary_table.py: the pooled collision rate and its Poisson interval."""

import json
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tools"))
from summary_table import poisson_interval, pooled  # noqa: E402


def test_the_exact_poisson_interval_matches_the_tables():
    assert poisson_interval(0) == pytest.approx((0.0, 3.689), abs=1e-3)  # Garwood 1936
    assert poisson_interval(7) == pytest.approx((2.814, 14.423), abs=1e-3)


def test_the_pooled_row_divides_all_collisions_by_all_driven_km(tmp_path):
    paths = []
    for i, (n, km) in enumerate([(3, 2000.0), (0, 1000.0)]):
        p = tmp_path / f"run{i}.json"
        p.write_text(json.dumps({"collisions_driven": n, "driven_distance_km": km,
                                 "vehicles_driven": 10, "collisions_handed": 0,
                                 "overlaps_driven": 1}))
        paths.append(p)
    row = pooled(paths)
    assert "3,000 driven km" in row and "3 / 1.00" in row
    low, high = poisson_interval(3)
    assert f"{1000 * low / 3000:.2f}–{1000 * high / 3000:.2f}" in row
