import numpy as np
import torch
from test_shards import _scene

from kigras_sumo.actions import ActionVocab
from kigras_sumo.kinematics import ctra_rollout
from kigras_sumo.model import KigrasModel, ModelConfig
from kigras_sumo.rollout import RolloutConfig, rollout
from kigras_sumo.tokens import StaticMap

TINY = ModelConfig(d_model=16, heads=2, fusion_layers=1, temporal_layers=1, max_steps=6)


def _setup():
    """A small synthetic scene, a tiny untrained model and the scene's static map."""
    torch.manual_seed(0)
    scene, _ = _scene(num_agents=4, num_tokens=6)
    return scene, KigrasModel(TINY).eval(), StaticMap.build(scene.roadmap)


def test_rollouts_are_ctra_of_their_tokens_seeded_and_start_at_the_log():
    scene, model, static = _setup()
    # these CTRA tracks are exact (no noise to smooth): the history is used as logged
    cfg = RolloutConfig(num_rollouts=3, current=10, seed=5, history_smoothing_s=0.0)
    a = rollout(model, scene, static, cfg)
    b = rollout(model, scene, static, cfg)
    np.testing.assert_array_equal(a.tokens, b.tokens)
    r, d, f, _ = a.states.shape
    assert (r, d) == (3, len(a.agents)) and f == scene.agents.num_steps - 10
    logged = scene.agents.xy[a.agents, 10]
    np.testing.assert_allclose(a.states[:, :, 0, :2], np.broadcast_to(logged, (3, d, 2)),
                               atol=0.05)  # the replayed state now ≈ the log
    vocab = ActionVocab()
    again = ctra_rollout(a.states[:, :, 0], vocab.decode(a.tokens), 0.5, substeps=5)
    n = min(again.shape[2], f)
    np.testing.assert_allclose(again[:, :, :n], a.states[:, :, :n], atol=1e-9)
    other = rollout(model, scene, static, RolloutConfig(num_rollouts=3, current=10, seed=6,
                                                        history_smoothing_s=0.0))
    assert not np.array_equal(other.tokens, a.tokens)


def test_the_smoothed_history_never_sees_the_future():
    from dataclasses import replace

    scene, model, static = _setup()
    cfg = RolloutConfig(num_rollouts=2, current=10, seed=1, history_smoothing_s=0.5)
    a = rollout(model, scene, static, cfg)
    tr = scene.agents
    xy = tr.xy.copy()
    xy[:, 11:] += 7.0  # a different future
    b = rollout(model, replace(scene, agents=replace(tr, xy=xy)), static, cfg)
    assert set(a.agents) == set(range(tr.num_agents))  # everyone driven: the log is unused
    np.testing.assert_array_equal(a.tokens, b.tokens)
    np.testing.assert_array_equal(a.states, b.states)
    assert np.abs(a.states[:, :, 0, :2] - tr.xy[a.agents, 10]).max() > 1e-3  # it did smooth
