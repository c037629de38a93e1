"""Scoring one scene's rollouts with the Sim Agents 2025 features and configuration.

The evaluated agents are the driven ones; the world they are measured in holds their
simulated states plus every other agent as logged. Only future steps (from the rollouts'
``current`` on) are scored, and only where the log is valid. The meta-metric is the
weighted sum of the ten feature scores (kinematic 0.20, interactive 0.45, map 0.35).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from kigras_sumo.metrics.features import MetricResult, time_to_collision
from kigras_sumo.metrics.map_features import distance_to_road_edge, red_light_violations
from kigras_sumo.metrics.realism import (
    SPECS,
    HistogramSpec,
    bernoulli_log_likelihood,
    histogram_log_likelihood,
    kinematic_features,
    nearest_object_distance,
    score,
)
from kigras_sumo.types import AgentType, Scene

HIST = {**SPECS, "time_to_collision": HistogramSpec(0.0, 5.0, 10, 0.10),
        "distance_to_road_edge": HistogramSpec(-20.0, 40.0, 10, 0.05)}
SAMPLES = 4000
EVENTS = {"collision": 0.25, "offroad": 0.25, "traffic_light_violation": 0.05}
BUCKETS = {"kinematic": ["linear_speed", "linear_acceleration", "angular_speed",
                         "angular_acceleration"],
           "interactive": ["distance_to_nearest_object", "collision", "time_to_collision"],
           "map": ["distance_to_road_edge", "offroad", "traffic_light_violation"]}


@dataclass(frozen=True)
class SceneScores:
    """Feature scores, meta-metric and bucket scores of one scene, plus minADE (m) and the
    collision / offroad rates of the driven agents in the rollouts and in the log;
    ``samples``: per histogram feature, ≤ SAMPLES valid simulated and logged values (float32,
    for the histogram pictures)."""

    features: dict[str, float]
    meta: float
    buckets: dict[str, float]
    min_ade: float
    collision_rate: float
    offroad_rate: float
    log_collision_rate: float
    log_offroad_rate: float
    samples: dict = field(default_factory=dict, repr=False, compare=False)


def _world(scene: Scene, states: np.ndarray, driven: np.ndarray, c: int):
    """(R, A, F) arrays of every agent from step c on: driven ones simulated."""
    tr = scene.agents
    r = states.shape[0]
    xy = np.broadcast_to(tr.xy[:, c:], (r,) + tr.xy[:, c:].shape).copy()
    yaw = np.broadcast_to(tr.yaw[:, c:], (r,) + tr.yaw[:, c:].shape).copy()
    speed = np.broadcast_to(np.nan_to_num(tr.speed[:, c:]), (r,) + tr.yaw[:, c:].shape).copy()
    valid = np.broadcast_to(tr.valid[:, c:], (r,) + tr.valid[:, c:].shape).copy()
    xy[:, driven], yaw[:, driven] = states[..., :2], states[..., 2]
    speed[:, driven] = states[..., 3]
    # scored where the log is valid (Sim Agents): an agent that left the mapped area in the
    # log is not judged, nor seen, where its rollouts drive on without a map
    valid[:, driven] = tr.valid[driven, c:] & np.isfinite(states[..., :2]).all(-1)
    return xy, yaw, speed, valid


def _features(scene: Scene, xy, yaw, speed, valid, driven, segments, dt) -> dict:
    """Per-step features (…, D, F) and per-agent events (…, D) of the driven agents."""
    tr = scene.agents
    out = kinematic_features(xy[..., driven, :, :], yaw[..., driven, :], valid[..., driven, :], dt)
    near = nearest_object_distance(xy, yaw, tr.length, tr.width, valid, driven)
    ttc = time_to_collision(xy, yaw, speed, tr.length, tr.width, valid, driven)
    edge = distance_to_road_edge(xy[..., driven, :, :], yaw[..., driven, :], tr.length[driven],
                                 tr.width[driven], valid[..., driven, :], segments)
    vehicle = (tr.agent_type == AgentType.VEHICLE)[driven]
    out["distance_to_nearest_object"] = near
    out["time_to_collision"] = MetricResult(ttc.value, ttc.valid & vehicle[:, None])
    out["distance_to_road_edge"] = edge
    events = {"collision": (np.nan_to_num(near.value, nan=1.0) < 0).any(-1),
              "offroad": (np.nan_to_num(edge.value, nan=-1.0) > 0).any(-1),
              "traffic_light_violation": red_light_violations(
                  xy[..., driven, :, :], valid[..., driven, :], scene.roadmap,
                  scene.signals[:, -xy.shape[-2]:]) & vehicle}
    return out, events


def score_scene(scene: Scene, states: np.ndarray, driven: np.ndarray, current: int,
                segments: np.ndarray) -> SceneScores:
    """Scores of rollouts ``states`` (R, D, F, 4) of agents ``driven`` (D,) from ``current``."""
    tr = scene.agents
    c = current
    xy, yaw, speed, valid = _world(scene, states, driven, c)
    sim, sim_ev = _features(scene, xy, yaw, speed, valid, driven, segments, tr.dt)
    log, log_ev = _features(scene, tr.xy[None, :, c:], tr.yaw[None, :, c:],
                            np.nan_to_num(tr.speed[None, :, c:]), tr.valid[None, :, c:],
                            driven, segments, tr.dt)
    feats = {}
    for name, spec in HIST.items():
        one = MetricResult(log[name].value[0], log[name].valid[0])
        feats[name] = score(histogram_log_likelihood(sim[name], one, spec))
    for name in EVENTS:
        feats[name] = float(np.exp(bernoulli_log_likelihood(sim_ev[name], log_ev[name][0]).mean()))
    weights = {**{k: s.weight for k, s in HIST.items()}, **EVENTS}
    ok = {k: v for k, v in feats.items() if np.isfinite(v)}
    meta = sum(weights[k] * ok.get(k, 0.0) for k in weights)
    buckets = {b: sum(weights[k] * ok.get(k, 0.0) for k in ks) / sum(weights[k] for k in ks)
               for b, ks in BUCKETS.items()}
    logged = tr.valid[driven, c:] & np.isfinite(states[..., 0])  # (R, D, F)
    err = np.linalg.norm(states[..., :2] - tr.xy[driven, c:], axis=-1)
    ade = np.where(logged, err, 0).sum(-1) / np.maximum(logged.sum(-1), 1)  # (R, D)
    return SceneScores(feats, meta, buckets, float(ade.min(0).mean()),
                       float(sim_ev["collision"].mean()), float(sim_ev["offroad"].mean()),
                       float(log_ev["collision"].mean()), float(log_ev["offroad"].mean()),
                       {k: (_sample(sim[k]), _sample(log[k])) for k in HIST})


def _sample(m: MetricResult, n: int = SAMPLES) -> np.ndarray:
    """At most n of the valid values (float32), a fixed subsample."""
    v = m.value[m.valid].astype(np.float32)
    return v if len(v) <= n else v[np.random.default_rng(0).choice(len(v), n, replace=False)]
