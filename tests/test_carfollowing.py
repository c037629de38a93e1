"""Car-following models, their calibration, the pairs reader and KiGRAS on a pair."""

from dataclasses import replace

import numpy as np
import pytest

from kigras_sumo.carfollowing import IDM, Batch, Krauss, calibrate, kigras_follow, scores, simulate
from kigras_sumo.data.carfollowing import DEFAULT_PATH, FollowingPair, pair_scene, read_pairs


def _synthetic_pairs(model, n=6, t=400, seed=0) -> list[FollowingPair]:
    """Leaders with wavy speeds; followers driven by ``model`` (so the truth is known)."""
    rng = np.random.default_rng(seed)
    pairs = []
    for k in range(n):
        time = np.arange(t) * 0.1
        v_lead = np.clip(12 + 5 * np.sin(time / (4 + k) + rng.uniform(0, 6))
                         + 3 * np.sin(time / 1.7), 0.5, None)
        lead = 40.0 + np.concatenate([[0], np.cumsum(v_lead[1:] * 0.1)])
        tmp = FollowingPair(str(k), np.zeros(t), np.zeros(t), lead, v_lead, 4.5, 1.8, 4.5, 1.8)
        tmp = replace(tmp, follower_pos=np.full(t, 20.0), follower_speed=np.full(t, 10.0))
        gaps, speeds = simulate(model, Batch.of([tmp]))
        pos = lead - 4.5 - gaps[0]
        pairs.append(replace(tmp, follower_pos=pos, follower_speed=speeds[0]))
    return pairs


def test_simulated_followers_reproduce_their_own_trajectories():
    truth = IDM(a_max=1.2, b=2.0, headway=1.4, s0=2.0, v0=20.0)
    pairs = _synthetic_pairs(truth)
    batch = Batch.of(pairs)
    s = scores(*simulate(truth, batch), batch)
    assert s["spacing_rmse"].max() < 1e-9 and not s["collided"].any()


def test_calibration_recovers_known_idm_parameters():
    truth = IDM(a_max=1.2, b=2.0, headway=1.4, s0=2.0, v0=20.0)
    fit, rmse = calibrate(IDM, _synthetic_pairs(truth))
    assert rmse < 0.1
    for name in ("a_max", "b", "headway", "s0"):
        assert getattr(fit, name) == pytest.approx(getattr(truth, name), rel=0.1), name


def test_krauss_never_collides_with_a_braking_leader():
    pairs = _synthetic_pairs(IDM())  # any leader; the follower is re-simulated
    batch = Batch.of(pairs)
    stop = replace(batch, leader_speed=np.where(np.arange(batch.mask.shape[1]) > 100, 0.0,
                                                batch.leader_speed))
    for model in (Krauss(), Krauss(sigma=0.0), IDM()):
        gaps, speeds = simulate(model, stop)
        assert (speeds >= 0).all()
    assert calibrate(Krauss, pairs, max_evals=200)[0].sigma == 0.0


def test_a_pair_becomes_a_scene_kigras_can_drive():
    import torch

    from kigras_sumo.model import KigrasModel, ModelConfig

    pair = _synthetic_pairs(IDM(), n=1, t=60)[0]
    scene = pair_scene(pair)
    assert scene.agents.num_agents == 2 and len(scene.roadmap.lane_ids) == 3
    np.testing.assert_allclose(scene.agents.xy[1, :, 0] + 2.25, pair.leader_pos)
    torch.manual_seed(0)
    model = KigrasModel(ModelConfig(d_model=16, heads=2, fusion_layers=1, temporal_layers=1,
                                    max_steps=6)).eval()
    gaps, speeds = kigras_follow(model, pair, rollouts=2)
    assert gaps.shape == speeds.shape == (2, 60)
    np.testing.assert_allclose(gaps[:, :10], np.broadcast_to(pair.gap()[:10], (2, 10)))
    assert (speeds >= 0).all()


@pytest.mark.skipif(not DEFAULT_PATH.is_file(), reason="../shared data not present")
def test_the_real_pairs_read_consistently():
    pairs = read_pairs()
    assert len(pairs) == 112
    for p in pairs:
        assert p.num_steps >= 200
        assert np.abs(np.diff(p.follower_pos) / 0.1 - p.follower_speed[1:]).mean() < 0.1
    # NGSIM's positions and lengths are not exact: 2 logged pairs overlap by up to 2.3 m
    assert sum((p.gap() < 0).any() for p in pairs) == 2
    assert min(p.gap().min() for p in pairs) > -2.5


def test_a_bad_file_is_one_clear_error(tmp_path):
    from kigras_sumo.errors import DataError

    with pytest.raises(DataError, match="no such file"):
        read_pairs(tmp_path / "none.parquet")
    (tmp_path / "x.parquet").write_text("not parquet")
    with pytest.raises(DataError, match="not a car-following parquet"):
        read_pairs(tmp_path / "x.parquet")
