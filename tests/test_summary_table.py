"""tools/summary_table.py: the pooled collision rate and its Poisson interval."""

import json
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tools"))
from summary_table import kinds_table, poisson_interval, pooled  # noqa: E402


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


def test_collisions_by_kind_per_run_and_across_lanes(tmp_path):
    def event(kind: str, lanes: tuple[str, str]) -> dict:
        kind_type, who = kind.split(":")
        a, b = who.split("->")
        return {"type": kind_type, "collider_is": a, "victim_is": b,
                "collider_place": [lanes[0], 0.0], "victim_place": [lanes[1], 1.2]}

    runs = {"a": [event("collision:S->L", ("e_1", "e_0")), event("collision:L->S", ("e_0", "e_0"))],
            "b": [event("collision:S->L", ("e_1", "e_1"))], "old": None}
    paths = []
    for name, events in runs.items():
        p = tmp_path / name / "summary.json"
        p.parent.mkdir()
        p.write_text(json.dumps({} if events is None else {"collision_events": events}))
        paths.append(p)
    lines = kinds_table(paths).splitlines()
    assert lines[0] == "| kind (across lanes) | a | b | all |"  # "old" lists none: left out
    assert lines[2] == "| collision:S->L | 1 (1) | 1 (0) | 2 (1) |"
    assert lines[3] == "| collision:L->S | 1 (0) | 0 | 1 (0) |"
    assert kinds_table(paths[2:]) is None
