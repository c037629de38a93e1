"""tools/probe_lane_offset.py: its tables on hand-made samples, and a real libsumo run."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tools"))
from probe_lane_offset import STRADDLE_M, offset_table, probe, retakes_on_edge  # noqa: E402


def test_offset_table_bands_the_offsets_by_driver_and_speed():
    rows = [("a", True, "E_1", -1.2, 0.2), ("a", True, "E_1", 0.1, 0.3),
            ("b", False, "E_2", 0.0, 12.0), ("c", True, "E_2", 0.4, 7.0)]
    t = offset_table(rows)
    slow = t["learned"]["0-0.5 m/s"]
    assert slow["samples"] == 2 and slow["share_beyond_straddle"] == 0.5
    assert abs(slow["abs_offset_p50_p90_p99_m"][0] - 0.65) < 1e-9
    assert t["learned"]["5-inf m/s"]["share_beyond_straddle"] == 0.0 < STRADDLE_M
    assert t["sumo"]["5-inf m/s"]["samples"] == 1 and t["sumo"]["0-0.5 m/s"] == {"samples": 0}


def test_retakes_on_edge_are_takeovers_behind_a_handoff_on_the_same_edge():
    timeline = [[("a", True, "E_1", 0.0, 9.0), ("b", True, "E_1", 0.0, 9.0)],
                [("a", False, "E_1", 0.5, 5.0), ("b", False, "E_1", 0.0, 5.0)],
                [("a", True, "E_2", -1.1, 5.0), ("b", True, "F_1", 0.2, 5.0)]]
    assert retakes_on_edge(timeline) == [{"vehicle": "a", "instant": 2, "abs_offset_m": 1.1}]


def test_probe_runs_a_scenario():
    out = probe("intersection", 40.0, 0, 0.5, ahead=False)
    assert sum(b["samples"] for b in out["offsets"]["sumo"].values()) > 0
    assert sum(b["samples"] for b in out["offsets"]["learned"].values()) > 0
