"""Closed-loop simulation of a logged Scene, SUMO-free: the model drives, CTRA moves.

From the scene's history (the first ``current`` log steps, 1 s by default), every agent
valid now is driven by the model in R rollouts at once; the others are replayed from the
log. Every DT_MODEL all driven agents of all rollouts are re-tokenized from their
*simulated* world (reactive: they see each other's simulated states), decided in one
batched forward with the KV cache, sampled and moved by CTRA, integrated at DT_LOG so the
output is 10 Hz. The history warms the cache: its actions come from the inverse kinematics
of the history alone (no peeking at the future).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from kigras_sumo.actions import ActionVocab
from kigras_sumo.constants import DT_LOG, LOG_SMOOTHING_S, LOG_STEPS_PER_ACTION
from kigras_sumo.guard import GuardConfig
from kigras_sumo.inverse import ActionLabels, infer_actions
from kigras_sumo.joint_guard import guarded_sample, slot_rows_of
from kigras_sumo.kinematics import ctra_step
from kigras_sumo.kvcache import TemporalCache
from kigras_sumo.model import KigrasModel, StepBatch
from kigras_sumo.sampling import SamplingConfig, sample
from kigras_sumo.smoothing import smooth_tracks
from kigras_sumo.tokens import StaticMap, TokenSet, WorldState, build_tokens, replayed_world
from kigras_sumo.types import AgentTracks, Scene


@dataclass(frozen=True)
class RolloutConfig:
    """R rollouts from log step ``current`` (a token time) to the end of the scene."""

    num_rollouts: int = 32
    current: int = 10
    sampling: SamplingConfig = SamplingConfig()
    seed: int = 0
    history_smoothing_s: float = LOG_SMOOTHING_S  # as the training logs were (0 = raw)
    guard: GuardConfig | None = None  # the optional safe-speed ceiling (kigras_sumo.guard)

    def __post_init__(self) -> None:
        if self.num_rollouts < 1 or self.current < 0 or self.current % LOG_STEPS_PER_ACTION:
            raise ValueError("RolloutConfig: num_rollouts ≥ 1, current a multiple of 5 log steps")
        if not self.history_smoothing_s >= 0:
            raise ValueError("RolloutConfig: history_smoothing_s must be ≥ 0")


@dataclass(frozen=True)
class RolloutResult:
    """states: (R, D, F + 1, 4) x, y, yaw, v at 10 Hz from ``current`` (index 0 = now) of
    the D driven agents; agents: (D,) their rows in the scene; tokens: (R, D, K) sampled."""

    states: np.ndarray
    agents: np.ndarray
    tokens: np.ndarray
    current: int


def token_batch(ts: TokenSet, prev: torch.Tensor) -> StepBatch:
    """One step of token sets (B, …) as a StepBatch with T = 1."""
    f = lambda x, dt: torch.from_numpy(np.ascontiguousarray(x))[:, None].to(dt)  # noqa: E731
    return StepBatch(
        agent_vectors=f(ts.agent_vectors, torch.float32),
        agent_velocity=f(ts.agent_velocity, torch.float32),
        agent_type=f(ts.agent_type, torch.long), agent_mask=f(ts.agent_mask, torch.bool),
        map_vectors=f(ts.map_vectors, torch.float32), vector_mask=f(ts.vector_mask, torch.bool),
        map_type=f(ts.map_type, torch.long), map_signal=f(ts.map_signal, torch.long),
        map_on_route=f(ts.map_on_route, torch.bool), map_mask=f(ts.map_mask, torch.bool),
        prev=prev[:, None], step_mask=torch.ones(len(prev), 1, dtype=torch.bool))


def _history(tracks: AgentTracks, current: int, smoothing_s: float) -> ActionLabels:
    """Inverse kinematics of the history only (steps ≤ current), smoothed as the training
    logs were: the future is cut first, so the smoother never sees it."""
    cut = tracks.valid.copy()
    cut[:, current + 1:] = False
    xy = np.where(cut[..., None], tracks.xy, np.nan)
    yaw = np.where(cut, tracks.yaw, np.nan)
    hist = AgentTracks(tracks.agent_id, xy, yaw, tracks.speed, tracks.length, tracks.width,
                       tracks.agent_type, cut, tracks.dt, tracks.t_start)
    return infer_actions(smooth_tracks(hist, smoothing_s))


def _tokens(worlds: list[WorldState], driven: np.ndarray, static: StaticMap, scene: Scene,
            t: int) -> TokenSet:
    """Token sets of the driven agents in every rollout's world, stacked (R · D, …)."""
    sets = [build_tokens(w, driven, static, scene.signals[:, t], scene.routes[driven])
            for w in worlds]
    return TokenSet(**{f: np.concatenate([getattr(s, f) for s in sets])
                       for f in TokenSet.__dataclass_fields__})


def _warm(model: KigrasModel, cache: TemporalCache, prev: torch.Tensor, scene: Scene,
          static: StaticMap, hist: ActionLabels, driven: np.ndarray, r: int, c: int) -> None:
    """Feed the history steps (before ``c``) of the driven agents through the cache and set
    ``prev`` (R · D,) to their last history action."""
    d, start = len(driven), model.cfg.start_token
    t0 = hist.t0_index[driven]
    for t in range(0, c, LOG_STEPS_PER_ACTION):
        idx = np.nonzero((t0 >= 0) & (t0 <= t))[0]  # agents with a history token at t
        if idx.size == 0:
            continue
        sel = driven[idx]
        world = replayed_world(scene.agents, hist, t)
        ts = build_tokens(world, sel, static, scene.signals[:, t], scene.routes[sel])
        rows = torch.from_numpy((idx[None] + d * np.arange(r)[:, None]).ravel())
        cache.step(model, model.encode(token_batch(_rep(ts, r), prev[rows]))[:, 0], rows)
        tok = hist.tokens[sel, (t - t0[idx]) // LOG_STEPS_PER_ACTION]
        prev[rows] = torch.from_numpy(np.tile(np.where(tok >= 0, tok, start), r))


@torch.inference_mode()
def rollout(model: KigrasModel, scene: Scene, static: StaticMap,
            cfg: RolloutConfig = RolloutConfig(), driven: np.ndarray | None = None
            ) -> RolloutResult:
    """Simulate the scene's agents valid at ``cfg.current`` (or the rows ``driven`` of
    them) in R rollouts; the other agents are replayed from the log."""
    tr, c, r = scene.agents, cfg.current, cfg.num_rollouts
    if tr.dt != DT_LOG or c >= tr.num_steps:
        raise ValueError("rollout: the scene must be at DT_LOG and longer than its history")
    valid_now = np.nonzero(tr.valid[:, c])[0]
    driven = valid_now if driven is None else np.intersect1d(valid_now, driven)
    d = len(driven)
    hist = _history(tr, c, cfg.history_smoothing_s)
    cache = TemporalCache(model, capacity=r * d)
    prev = torch.full((r * d,), model.cfg.start_token, dtype=torch.long)
    _warm(model, cache, prev, scene, static, hist, driven, r, c)
    now = replayed_world(tr, hist, c)
    state = np.tile(np.column_stack([now.xy[driven], now.yaw[driven], now.speed[driven]]),
                    (r, 1))  # (R·D, 4), rollout-major
    out = np.zeros((r * d, tr.num_steps - c, 4))
    out[:, 0] = state
    tokens, gen, vocab = [], torch.Generator().manual_seed(cfg.seed), ActionVocab()
    rows = torch.arange(r * d)
    for t in range(c, tr.num_steps - 1, LOG_STEPS_PER_ACTION):
        base = WorldState.from_tracks(tr, t)
        worlds = [base.with_states(driven, state[i * d:(i + 1) * d]) for i in range(r)]
        ts = _tokens(worlds, driven, static, scene, t)
        logits = cache.step(model, model.encode(token_batch(ts, prev))[:, 0], rows)
        prev = (sample(logits, cfg.sampling, gen) if cfg.guard is None else guarded_sample(
            logits, ts, cfg.guard, vocab, cfg.sampling, gen, state,
            _slot_rows(ts, driven, len(tr.valid), r)).actions)
        tokens.append(prev.numpy())
        u = vocab.decode(prev.numpy())
        for s in range(min(LOG_STEPS_PER_ACTION, tr.num_steps - 1 - t)):
            state = ctra_step(state, u, DT_LOG)  # 10 Hz output, exact CTRA
            out[:, t - c + s + 1] = state
    return RolloutResult(out.reshape(r, d, -1, 4), driven,
                         np.stack(tokens, -1).reshape(r, d, -1), c)


def _slot_rows(ts: TokenSet, driven: np.ndarray, agents: int, r: int) -> np.ndarray:
    """(R · D, Ka) the batch row of each slot's agent where it is driven (−1 where not):
    rows are rollout-major, and each rollout's slots index its own world."""
    d = len(driven)
    pos = slot_rows_of(ts, driven, agents)  # the position among the driven
    rollout_of = np.repeat(np.arange(r), d)[:, None]
    return np.where(pos >= 0, rollout_of * d + pos, -1)


def _rep(ts: TokenSet, r: int) -> TokenSet:
    """The token sets (B, …) repeated for R rollouts: (R · B, …), rollout-major."""
    return TokenSet.concat([ts] * r)
