"""tools/paired_rounds.py: the pairs' ratios."""

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tools"))
from paired_rounds import summarise  # noqa: E402


def test_pairs_are_neighbouring_rounds_and_the_first_is_left_out():
    # the machine slows 2× halfway: each pair sees the same speed, its ratio stays 0.8
    seq = [9.0, 1.0, 1.0, 2.0, 2.0]
    times = {"sequential": {"decide": seq, "round": seq},
             "beside": {"decide": [0.1, 0.8, 0.8, 1.6, 1.6], "round": [0.1, 0.8, 0.8, 1.6]}}
    out = summarise(times)
    assert out["decide"]["beside_over_sequential"] == pytest.approx(0.8)
    assert out["decide"]["pairs"] == 4 and out["round"]["pairs"] == 3
    assert out["decide"]["sequential_ms_median"] == pytest.approx(1500.0)
