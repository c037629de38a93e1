import numpy as np
import torch
from test_shards import _scene

from kigras_sumo.metrics.map_features import edge_segments
from kigras_sumo.metrics.sim_agents import score_scene
from kigras_sumo.model import KigrasModel, ModelConfig
from kigras_sumo.rollout import RolloutConfig, rollout
from kigras_sumo.tokens import StaticMap


def _log_as_rollouts(scene, driven, c, r):
    tr = scene.agents
    s = np.concatenate([tr.xy[driven, c:], tr.yaw[driven, c:, None],
                        tr.speed[driven, c:, None]], -1)
    return np.broadcast_to(s, (r,) + s.shape).copy()


def test_the_log_scores_itself_higher_than_a_random_model():
    scene, _ = _scene(num_agents=5, num_tokens=8, seed=3)
    c = 10
    driven = np.nonzero(scene.agents.valid[:, c])[0]
    seg = edge_segments(scene.roadmap)
    ceiling = score_scene(scene, _log_as_rollouts(scene, driven, c, 4), driven, c, seg)
    assert ceiling.min_ade < 1e-9 and ceiling.collision_rate == ceiling.log_collision_rate
    torch.manual_seed(0)
    model = KigrasModel(ModelConfig(d_model=16, heads=2, fusion_layers=1, temporal_layers=1,
                                    max_steps=6)).eval()
    res = rollout(model, scene, StaticMap.build(scene.roadmap), RolloutConfig(num_rollouts=4))
    random = score_scene(scene, res.states, res.agents, res.current, seg)
    assert ceiling.meta > random.meta and random.min_ade > 0.5
    assert set(ceiling.features) == {"linear_speed", "linear_acceleration", "angular_speed",
                                     "angular_acceleration", "distance_to_nearest_object",
                                     "collision", "time_to_collision", "distance_to_road_edge",
                                     "offroad", "traffic_light_violation"}
    assert 0 < ceiling.meta <= 1 and all(0 < b <= 1 for b in ceiling.buckets.values())


def test_evaluate_command_writes_metrics_and_report(tmp_path):
    import json

    from kigras_sumo.cli import main
    from kigras_sumo.data.scene_io import save_scene
    from kigras_sumo.train import export_model

    scene, _ = _scene(num_agents=5, num_tokens=8, seed=4)
    src = save_scene(scene, tmp_path / "syn_s0_t0000.0.npz")
    torch.manual_seed(0)
    model = KigrasModel(ModelConfig(d_model=16, heads=2, fusion_layers=1, temporal_layers=1,
                                    max_steps=6))
    export_model(tmp_path / "m.pt", model, {})
    out = tmp_path / "eval"
    assert main(["evaluate", "--scenes", str(src), "--model", str(tmp_path / "m.pt"),
                 "--rollouts", "3", "--out", str(out)]) == 0
    m = json.loads((out / "metrics.json").read_text())["metrics"]
    assert set(m) == {"kigras", "cv", "idm", "log"} and m["log"]["all"]["min_ade"] < 1e-9
    assert m["log"]["all"]["meta"] > m["kigras"]["all"]["meta"]
    assert "| kigras | syn |" in (out / "report.md").read_text()


def test_lane_idm_follows_the_lane_and_keeps_its_distance():
    from kigras_sumo.baselines import idm_accel, lane_idm
    from kigras_sumo.types import AgentTracks, MapType, RoadMap, Scene, SignalState

    t = 60  # a follower at 15 m/s, 30 m behind a leader at 5 m/s, both near lane y = 0
    xy = np.zeros((2, t, 2))
    xy[0, :, 0] = 15.0 * 0.1 * np.arange(t)
    xy[1, :, 0] = 30.0 + 5.0 * 0.1 * np.arange(t)
    xy[:, :, 1] = 0.3
    speed = np.stack([np.full(t, 15.0), np.full(t, 5.0)])
    tracks = AgentTracks(np.array(["f", "l"]), xy, np.zeros((2, t)), speed, np.full(2, 4.5),
                         np.full(2, 1.8), np.zeros(2, np.int8), np.ones((2, t), bool))
    lines = [np.array([[-100.0, y], [400.0, y]]) for y in (-3.5, 0.0, 3.5)]
    rm = RoadMap.from_polylines(lines, [MapType.LANE_CENTRE] * 3, [0, 1, 2], ["a", "b", "c"])
    scene = Scene(tracks, rm, np.full((3, t), SignalState.NONE, np.int8), np.ones((2, 3), bool))
    s = lane_idm(scene, np.array([0]), 10, 1)[0, 0]  # only the follower is driven
    np.testing.assert_allclose(s[0, 1], 0.3)  # starts where the agent is
    np.testing.assert_allclose(s[20:, 1], 0.0, atol=1e-9)  # on the lane centre after 2 s
    assert (np.diff(s[:21, 1]) <= 1e-12).all()  # joining it smoothly
    gap = xy[1, 10:, 0] - s[:, 0] - 4.5
    assert gap.min() > 2.0 and s[-1, 3] < 7.0  # slowed to the leader's speed, no crash
    assert idm_accel(np.array(10.0), np.array(15.0), np.array(np.inf), np.array(0.0)) > 0
    assert idm_accel(np.array(10.0), np.array(15.0), np.array(3.0), np.array(5.0)) < -3
