import numpy as np
import pytest

from kigras_sumo.actions import ActionVocab
from kigras_sumo.constants import DT_LOG
from kigras_sumo.inverse import infer_actions
from kigras_sumo.smoothing import SmoothConfig, gaussian_kernel, smooth_series, smooth_tracks
from kigras_sumo.types import AgentTracks, AgentType


def _tracks(xy, yaw, speed, valid):
    a = xy.shape[0]
    return AgentTracks(agent_id=np.arange(a).astype(str), xy=xy, yaw=yaw, speed=speed,
                       length=np.full(a, 4.5), width=np.full(a, 1.8),
                       agent_type=np.full(a, AgentType.VEHICLE, np.int8), valid=valid)


def test_kernel_is_normalised_and_sigma_zero_is_the_identity():
    k = gaussian_kernel(5.0)
    assert len(k) == 31 and k.sum() == pytest.approx(1.0) and k.argmax() == 15
    np.testing.assert_array_equal(gaussian_kernel(0.0), [1.0])
    x = np.random.default_rng(0).normal(size=(2, 20))
    tr = _tracks(np.stack([x, x], -1), x, x, np.ones((2, 20), bool))
    assert smooth_tracks(tr, 0.0) is tr


def test_straight_lines_are_kept_exactly_even_at_the_ends_of_a_track():
    # a car at 15 m/s accelerating: positions are a straight line locally, so the
    # local linear fit must not lag at the first and last steps (a plain average would
    # put it metres behind its start)
    t = np.arange(40) * DT_LOG
    x = 15.0 * t
    out = smooth_series(x[None], np.ones((1, 40), bool), gaussian_kernel(5.0))
    np.testing.assert_allclose(out[0], x, atol=1e-9)


def test_noise_is_reduced_and_runs_are_never_smoothed_across_a_gap():
    rng = np.random.default_rng(1)
    n = 200
    truth = 10.0 * np.arange(n) * DT_LOG
    noisy = truth + rng.normal(0.0, 0.3, n)
    valid = np.ones(n, bool)
    valid[100:105] = False
    noisy[100:105] = np.nan
    jump = np.where(np.arange(n) >= 105, 500.0, 0.0)  # a different car after the gap
    out = smooth_series((noisy + jump)[None], valid[None], gaussian_kernel(5.0))[0]
    err = np.abs(out - truth - jump)[valid]
    assert err.mean() < 0.1 and np.abs(noisy - truth)[valid].mean() > 0.2
    assert np.isnan(out[100:105]).all()  # invalid entries left as they were


def test_headings_across_pi_and_missing_speeds():
    n = 30
    yaw = np.pi - 0.01 + 0.002 * np.arange(n)  # crosses +π into −π
    yaw = np.angle(np.exp(1j * yaw))
    speed = np.full(n, 5.0)
    speed[3] = np.nan
    xy = np.zeros((n, 2))
    tr = _tracks(xy[None], yaw[None], speed[None], np.ones((1, n), bool))
    out = smooth_tracks(tr, 0.5)
    diff = np.angle(np.exp(1j * (out.yaw[0] - yaw)))
    assert np.abs(diff).max() < 1e-9 and np.abs(out.yaw[0]).max() <= np.pi
    np.testing.assert_allclose(out.speed[0], 5.0)  # the missing sample filled from neighbours


def test_smoothed_noisy_logs_give_smoother_labels():
    rng = np.random.default_rng(2)
    n = 100
    t = np.arange(n) * DT_LOG
    xy = np.stack([12.0 * t + rng.normal(0, 0.15, n), rng.normal(0, 0.05, n)], -1)[None]
    tr = _tracks(xy, np.zeros((1, n)), np.full((1, n), 12.0), np.ones((1, n), bool))
    vocab = ActionVocab()

    def jitter(tracks):
        tok = infer_actions(tracks, vocab).tokens[0]
        a = vocab.decode(tok[tok >= 0])[:, 0]
        return np.abs(np.diff(a)).mean()

    assert jitter(smooth_tracks(tr, 0.5)) < 0.5 * jitter(tr)


def test_config_rules():
    from pathlib import Path
    assert SmoothConfig().applies_to(Path("x.xml")) and SmoothConfig().applies_to(Path("a.shf"))
    assert not SmoothConfig().applies_to(Path("recorded.npz"))  # simulator output is exact
    assert not SmoothConfig(0.0).applies_to(Path("x.xml"))
    with pytest.raises(ValueError, match="sigma_s"):
        SmoothConfig(float("nan"))
