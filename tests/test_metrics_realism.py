import numpy as np
import pytest

from kigras_sumo.metrics.features import MetricResult
from kigras_sumo.metrics.realism import (
    SPECS,
    HistogramSpec,
    bernoulli_log_likelihood,
    histogram_log_likelihood,
    kinematic_features,
    nearest_object_distance,
    score,
)


def _mr(x):
    x = np.asarray(x, float)
    return MetricResult(x, np.isfinite(x))


def test_histogram_likelihood_by_hand():
    spec = HistogramSpec(0.0, 10.0, 5, 1.0)  # bins of 2
    sim = _mr(np.array([[[1.0, 3.0]], [[1.5, 99.0]]]))  # R=2, A=1, T=2; 99 clips to the last bin
    log = _mr([[1.0, 9.5]])
    ll = histogram_log_likelihood(sim, log, spec)
    total = 4 + 5 * 0.1  # 4 samples + pseudocounts
    np.testing.assert_allclose(np.exp(ll.value), [[2.1 / total, 1.1 / total]])


def test_bernoulli_likelihood():
    sim = np.array([[True, False], [False, False], [True, False], [False, False]])
    ll = bernoulli_log_likelihood(sim, np.array([True, False]))
    np.testing.assert_allclose(np.exp(ll), [(2.001) / 4.002, 1 - 0.001 / 4.002])


def test_the_log_scores_itself_higher_than_a_biased_simulator():
    rng = np.random.default_rng(0)
    t = np.arange(60) * 0.1
    xy = np.stack([np.cumsum(rng.uniform(0.8, 1.2, (5, 60)), -1), np.zeros((5, 60))], -1)
    valid = np.ones((5, 60), bool)
    log = kinematic_features(xy, np.zeros((5, 60)), valid, 0.1)["linear_speed"]
    like_log = np.stack([xy + rng.normal(0, 0.01, xy.shape) for _ in range(16)])
    slow = np.stack([xy * 0.5 for _ in range(16)])
    s_good = score(histogram_log_likelihood(
        kinematic_features(like_log, np.zeros((16, 5, 60)), np.ones((16, 5, 60), bool), 0.1)
        ["linear_speed"], log, SPECS["linear_speed"]))
    s_bad = score(histogram_log_likelihood(
        kinematic_features(slow, np.zeros((16, 5, 60)), np.ones((16, 5, 60), bool), 0.1)
        ["linear_speed"], log, SPECS["linear_speed"]))
    assert s_good > 0.4 and s_good > 3 * s_bad  # per-agent histograms pool all steps
    assert t.size == 60


def test_nearest_object_distance_and_collision_sign():
    xy = np.array([[[0.0, 0.0]], [[7.0, 0.0]], [[30.0, 0.0]]])  # A=3, T=1
    d = nearest_object_distance(xy, np.zeros((3, 1)), np.full(3, 4.0), np.full(3, 2.0),
                                np.ones((3, 1), bool))
    np.testing.assert_allclose(d.value[:, 0], [3.0, 3.0, 19.0])
    xy[1, 0, 0] = 3.0  # overlaps the first by 1 m
    d = nearest_object_distance(xy, np.zeros((3, 1)), np.full(3, 4.0), np.full(3, 2.0),
                                np.ones((3, 1), bool))
    assert d.value[0, 0] == pytest.approx(-1.0) and d.value[1, 0] < 0


def test_nearest_object_distance_with_candidates_equals_every_pair():
    from kigras_sumo.metrics.features import rounded_box_distance

    rng = np.random.default_rng(1)
    r, a, t = 3, 25, 7
    xy = rng.uniform(0, 40, (r, a, t, 2))
    yaw = rng.uniform(-3, 3, (r, a, t))
    length, width = rng.uniform(3, 6, a), rng.uniform(1.5, 2.2, a)
    valid = rng.random((r, a, t)) > 0.2
    rows = np.array([0, 3, 5, 24])
    got = nearest_object_distance(xy, yaw, length, width, valid, rows, candidates=2)
    ref = np.full((r, len(rows), t), np.inf)
    for k, i in enumerate(rows):
        for j in set(range(a)) - {i}:
            d = rounded_box_distance(xy[:, i], yaw[:, i], length[i], width[i], xy[:, j],
                                     yaw[:, j], length[j], width[j])
            ok = valid[:, i] & valid[:, j]
            ref[:, k] = np.where(ok, np.minimum(ref[:, k], d), ref[:, k])
    ref = np.where(valid[:, rows] & np.isfinite(ref), ref, np.nan)
    np.testing.assert_allclose(got.value, ref, atol=1e-12)
    assert (got.valid == ~np.isnan(ref)).all()
