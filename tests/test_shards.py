import json

import numpy as np
import pytest
from crfixture import write_commonroad
from synthetic import on_grid_tracks

from kigras_sumo.cli import main
from kigras_sumo.data.shards import Shard, shard_from_scene
from kigras_sumo.data.split import DROP, TRAIN, VAL, split_of
from kigras_sumo.errors import DataError
from kigras_sumo.tokens import StaticMap, WorldState, build_tokens
from kigras_sumo.types import MapType, RoadMap, Scene, SignalState


def _scene(num_agents=5, num_tokens=6, seed=0):
    tracks, truth = on_grid_tracks(np.random.default_rng(seed), num_agents, num_tokens,
                                   start_tokens=np.arange(num_agents) % 3)
    lines = [np.array([[-300.0, y], [300.0, y]]) for y in (-3.5, 0.0, 3.5)]
    rm = RoadMap.from_polylines(lines, [MapType.LANE_CENTRE] * 3, [0, 1, 2], ["a", "b", "c"])
    signals = np.full((3, tracks.num_steps), SignalState.NONE, np.int8)
    return Scene(tracks, rm, signals, np.ones((num_agents, 3), bool), "synthetic", "syn"), truth


def test_shard_sequences_labels_and_previous_actions():
    scene, truth = _scene()
    shard, labels = shard_from_scene(scene, TRAIN)
    assert len(shard.seq_agent) == 5 and shard.num_samples == 5 * 6
    for n in range(5):
        lo, hi = shard.seq_start[n], shard.seq_start[n + 1]
        np.testing.assert_array_equal(shard.label[lo:hi], truth[n])
        assert shard.prev[lo] == shard.start_token == 3969
        np.testing.assert_array_equal(shard.prev[lo + 1:hi], truth[n][:-1])
        assert (shard.tokens.agent_index[lo:hi, 0] == n).all()
    np.testing.assert_allclose(shard.seq_t0, (np.arange(5) % 3) * 0.5)


def test_shard_tokens_are_the_token_builder_on_the_replayed_world():
    scene, _ = _scene()
    shard, labels = shard_from_scene(scene, TRAIN)
    step = 10  # token time 2: agents 0…4 are all present (they start at token 0, 1 or 2)
    world = WorldState.from_tracks(scene.agents, step)
    k = 2 - labels.t0_index // 5
    world = WorldState(labels.replay[np.arange(5), k, :2], labels.replay[np.arange(5), k, 2],
                       labels.replay[np.arange(5), k, 3], world.length, world.width,
                       world.agent_type, np.ones(5, bool))
    direct = build_tokens(world, np.arange(5), StaticMap.build(scene.roadmap),
                          scene.signals[:, step], scene.routes)
    rows = shard.seq_start[:5] + k
    np.testing.assert_allclose(shard.tokens.map_vectors[rows], direct.map_vectors, atol=1e-6)
    np.testing.assert_allclose(shard.tokens.agent_vectors[rows], direct.agent_vectors, atol=1e-6)


def test_split_rules():
    assert split_of("USA_US101-25_1_T-1.xml") == VAL
    assert split_of("USA_US101-24_2_T-1.xml") == TRAIN
    assert split_of("USA_Lanker-2_15_T-1.xml") == VAL
    assert split_of("USA_Lanker-2_14_T-1.xml") == DROP
    assert split_of("USA_Lanker-1_3_T-1.xml") == TRAIN
    assert split_of("USA_Peach-4_2_T-1.xml") == VAL
    assert split_of("USA_Peach-3_2_T-1.xml") == TRAIN


def test_tokenize_command_writes_and_reuses_shards(tmp_path, capsys):
    tracks, truth = on_grid_tracks(np.random.default_rng(2), 3, 4)
    d = tmp_path / "src"
    d.mkdir()
    vehicles = [(10 + i, 0, np.column_stack([tracks.xy[i], tracks.yaw[i], tracks.speed[i]]))
                for i in range(3)]
    write_commonroad(d / "USA_Fix-1_1_T-1.xml", vehicles)
    (d / "USA_Fix-1_2_T-1.xml").write_text("<commonRoad><broken")
    out = tmp_path / "shards"
    raw = ["--smooth", "0"]  # the CTRA tracks are exact: labels recover the truth unsmoothed
    assert main(["tokenize", str(d), "--out", str(out), "--workers", "1", *raw]) == 0
    shard = Shard.load(out / "train" / "USA_Fix-1_1_T-1.npz")
    np.testing.assert_array_equal(shard.label.reshape(3, 4), truth)
    summary = json.loads((out / "summary.json").read_text())
    assert summary["totals"]["split:train"]["steps"] == 12
    assert len(summary["errors"]) == 1 and "USA_Fix-1_2_T-1.xml" in summary["errors"][0]["error"]
    assert not (out / "train" / "USA_Fix-1_2_T-1.npz").exists()
    assert main(["tokenize", str(d), "--out", str(out), "--workers", "1", *raw]) == 0
    assert json.loads((out / "summary.json").read_text())["cached"] == 1
    assert "1 from cache" in capsys.readouterr().out
    assert main(["tokenize", str(d), "--out", str(out), "--workers", "1"]) == 0  # smoothed
    summary = json.loads((out / "summary.json").read_text())
    assert summary["cached"] == 0 and summary["smooth_config"]["sigma_s"] == 0.5
    assert summary["sources"][0]["smooth_shift_mean_m"] > 0


def test_truncated_shard_is_a_clear_error(tmp_path):
    p = tmp_path / "x.npz"
    p.write_bytes(b"PK\x03\x04broken")
    with pytest.raises(DataError, match="x.npz: not a readable shard"):
        Shard.load(p)


def test_a_scene_without_labelled_agents_is_an_error_and_writes_nothing(tmp_path):
    from kigras_sumo.data.scene_io import save_scene

    scene, _ = _scene()
    a = scene.agents
    one_step = a.valid & (np.cumsum(a.valid, axis=1) == 1)  # keep only each first step
    tracks = type(a)(a.agent_id, np.where(one_step[..., None], a.xy, np.nan),
                     np.where(one_step, a.yaw, np.nan), a.speed, a.length, a.width,
                     a.agent_type, one_step)
    empty = Scene(tracks, scene.roadmap, scene.signals, scene.routes, "empty_s0_t0000.0", "syn")
    with pytest.raises(DataError, match="no agent could be labelled"):
        shard_from_scene(empty, TRAIN)
    src = save_scene(empty, tmp_path / "empty_s0_t0000.0.npz")
    out = tmp_path / "shards"
    assert main(["tokenize", str(src), "--out", str(out), "--workers", "1"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert len(summary["errors"]) == 1 and not list(out.rglob("*.npz"))
