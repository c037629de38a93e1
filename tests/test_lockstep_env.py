"""tools/lockstep_env.py: the summary of two children's turns on the same rounds."""

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tools"))
from lockstep_env import _environ, summary  # noqa: E402


def _turn(*ms):
    return {"ms": list(ms), "driven": 400, "time_s": 460.0}


def test_turn_ratios_leave_out_each_turns_first_round():
    base = [_turn(900, 500, 500, 500), _turn(100, 600, 600, 600)]
    env = [_turn(100, 400, 400, 400), _turn(900, 660, 660, 660)]
    out = summary([base, env])
    assert out["env_over_base_by_turn"] == [0.8, 1.1]
    assert out["env_over_base"]["median"] == pytest.approx(0.95)
    assert out["env_over_base"]["turns_env_faster"] == 1
    assert out["round_ms"] == {"base": 550.0, "env": 530.0}
    assert out["real_time_factor"]["base"] == pytest.approx(500 / 550)
    assert out["driven_at_end"] == [400, 400]


def test_environment_pairs_need_an_equals_sign():
    assert _environ(["A=1", "B=x=y", "C="]) == {"A": "1", "B": "x=y", "C": ""}
    with pytest.raises(SystemExit, match="KEY=VALUE"):
        _environ(["A"])
