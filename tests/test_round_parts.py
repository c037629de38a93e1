"""tools/round_parts.py and tools/guard_parts.py: the timers, the capture, the summary."""

import pickle
import sys
from collections import defaultdict
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tools"))
from guard_parts import best_ms  # noqa: E402
from round_parts import capturing, per_round, summary, timed  # noqa: E402


def test_a_timed_function_adds_its_time_and_still_raises():
    totals = defaultdict(float)

    def fail():
        raise ValueError("x")
    f = timed(lambda x: x + 1, "plus", totals)
    assert f(1) == 2 and f(2) == 3 and totals["plus"] > 0
    with pytest.raises(ValueError):
        timed(fail, "fail", totals)()
    assert "fail" in totals


def test_the_capture_holds_the_arguments_of_the_chosen_call(tmp_path):
    path = tmp_path / "c.pkl"
    f = capturing(lambda *a, **k: sum(a), path, 2)
    assert f(1, 2) == 3 and not path.exists()
    assert f(3, 4, k=5) == 7
    assert pickle.loads(path.read_bytes()) == ((3, 4), {"k": 5})
    assert not path.with_suffix(".pkl.tmp").exists()


def test_the_summary_splits_sumo_from_the_listener_and_divides_by_rounds():
    out = summary({"decide": 8.0, "cache": 0.4}, wall_s=12.0, listener_s=9.0, rounds=40)
    assert out["sumo_and_rest_s"] == pytest.approx(3.0)
    assert out["parts_ms_per_round"] == {"decide": 200.0, "cache": 10.0}
    assert list(out["parts_s"]) == ["decide", "cache"]  # the largest first


def test_best_ms_is_the_fastest_call():
    import time

    waits = iter([0.03, 0.004, 0.03])
    assert 4.0 <= best_ms(lambda: time.sleep(next(waits)), 3) < 25.0


def test_the_floor_is_the_round_with_the_fusion_beside_the_first_look_for_free():
    totals = {"beside_map": 8.0, "first_look_with_its_inputs": 5.0, "decide": 10.0}
    out = summary(totals, wall_s=20.0, listener_s=13.0, rounds=40)["floor_ms_per_round"]
    assert out["round"] == 500.0 and out["sumo_and_rest"] == 175.0
    assert out["without_fusion"] == 425.0  # 3 s of fusion alone over 40 rounds
    assert out["real_time_without_fusion"] == pytest.approx(20.0 / 17.0, abs=1e-3)


def test_the_workers_time_a_round_counts_only_the_window():
    assert per_round({"logits": 1.0}, {"logits": 5.0, "look": 2.0}, 40) == {
        "logits": 100.0, "look": 50.0}
