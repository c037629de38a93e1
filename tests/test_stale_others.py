"""tools/stale_others.py: the world a decision a round ahead would see."""

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tools"))
from stale_others import predicted  # noqa: E402

from kigras_sumo.tokens import WorldState  # noqa: E402


def _world(xy, yaw, speed) -> WorldState:
    n = len(xy)
    return WorldState(np.array(xy, float), np.array(yaw, float), np.array(speed, float),
                      np.full(n, 4.5), np.full(n, 1.8), np.zeros(n, int), np.ones(n, bool))


def test_others_move_on_from_where_they_were_the_driven_and_the_new_stay_true():
    now = _world([[10, 0], [0, 5], [3, 3], [7, 7]], [0, np.pi / 2, 0, 0], [10, 4, 1, 2])
    ids = np.array(["a", "b", "me", "new"])
    before = {"a": (4.0, 0.0, 0.0, 10.0), "b": (0.0, 3.0, np.pi / 2, 4.0),
              "me": (0.0, 0.0, 0.0, 9.0)}
    cv, err = predicted(now, ids, np.array([2]), before, "cv")
    assert cv.xy[0] == pytest.approx([9.0, 0.0])  # 4 + 10 m/s × 0.5 s
    assert cv.xy[1] == pytest.approx([0.0, 5.0])  # 3 + 4 × 0.5 northwards
    assert cv.xy[2:].tolist() == now.xy[2:].tolist()  # driven, and not seen before
    assert err == pytest.approx([1.0, 0.0])
    held, err = predicted(now, ids, np.array([2]), before, "hold")
    assert held.xy[0] == pytest.approx([4.0, 0.0]) and err == pytest.approx([6.0, 2.0])
    assert held.speed[0] == 10.0 and now.xy[0].tolist() == [10.0, 0.0]  # a copy


def test_the_report_gives_the_error_quantiles_and_none_before_any_round():
    from stale_others import StaleTokens

    stale = StaleTokens("cv")
    assert stale.report()["error_m"] == {} and stale.report()["predicted"] == 0
    stale.errors = [np.array([0.0, 1.0]), np.array([2.0])]
    out = stale.report()
    assert out["predicted"] == 3 and out["rounds"] == 2
    assert out["error_m"]["mean"] == 1.0 and out["error_m"]["max"] == 2.0
    assert out["error_m"]["p50"] == 1.0
