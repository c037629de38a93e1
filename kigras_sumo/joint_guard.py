"""The guard's second look: learned neighbours by the actions they chose, not by their
velocity.

Every driven car decides at the same instant (one batched forward every 0.5 s) and each
sees the others as boxes at constant velocity: two learned cars may start into the same
gap at the same decision, or one brake hard just after another cut in ahead of it, and
neither knows the other's choice before the next decision. Measured on the freeway (30
min, seed 3, ``docs/trace_freeway_1800_s3_s10.json``): three of five collisions with
learned cars were between two of them.

So after sampling, each learned car's chosen action is held for PLAN_S (CTRA) and its
mean velocity over that time replaces its box's velocity in the other learned cars'
tokens; the guard looks again at the targets with a neighbour whose plan differs from
its velocity by more than PLAN_DIFF_MPS, and a target whose sampled action that second
look removes draws again from what it leaves. Who looks second is not who yields
first: every target sees every neighbour's first choice (a target that draws again is
seen by its first one) — one round, no iteration.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np
import torch

from kigras_sumo.actions import ActionVocab
from kigras_sumo.guard import (
    GuardConfig,
    OwnRules,
    apply_mask,
    guard_mask,
    own_rules,
    surely_kept,
    take_rows,
)
from kigras_sumo.kinematics import ctra_step
from kigras_sumo.sampling import SamplingConfig, sample
from kigras_sumo.tokens import TokenSet

PLAN_S = 1.0  # a chosen action held this long gives the mean velocity others see (s)
PLAN_DIFF_MPS = 0.25  # a neighbour's plan this far from its velocity: look again (m/s)


def planned_velocity(state: np.ndarray, action: np.ndarray, horizon: float = PLAN_S
                     ) -> np.ndarray:
    """(B, 2) mean velocity (m/s, world frame) over ``horizon`` s of cars in ``state``
    (B, 4: x, y, yaw, v) holding ``action`` (B, 2: a m/s², ω rad/s), CTRA."""
    end = ctra_step(state, action, horizon)
    return (end[:, :2] - state[:, :2]) / horizon


def with_plans(ts: TokenSet, slot_rows: np.ndarray, plan: np.ndarray, yaw: np.ndarray
               ) -> tuple[TokenSet, np.ndarray]:
    """``ts`` (B targets) with the velocity of every other box that is a learned car
    replaced by its plan, and (B,) bool: which targets have a box whose plan differs from
    its velocity by more than PLAN_DIFF_MPS. ``slot_rows`` (B, Ka) int: the batch row of
    each slot's car (−1: not learned; slot 0, the target itself, is left alone);
    ``plan`` (B, 2) m/s world frame (:func:`planned_velocity`); ``yaw`` (B,) rad, each
    target's heading (its frame)."""
    learned = slot_rows >= 0
    learned[:, 0] = False
    world = plan[np.maximum(slot_rows, 0)]  # (B, Ka, 2)
    c, s = np.cos(yaw)[:, None], np.sin(yaw)[:, None]
    framed = np.stack([c * world[..., 0] + s * world[..., 1],
                       -s * world[..., 0] + c * world[..., 1]], -1).astype(np.float32)
    velocity = np.where(learned[..., None], framed, ts.agent_velocity)
    differs = np.abs(velocity - ts.agent_velocity).max(-1) > PLAN_DIFF_MPS  # (B, Ka)
    return replace(ts, agent_velocity=velocity), (differs & learned).any(-1)


def slot_rows_of(ts: TokenSet, targets: np.ndarray, agents: int) -> np.ndarray:
    """(B, Ka) the batch row of each slot's agent where it is one of ``targets`` (B,)
    world indices of the batch's targets, in batch order, among ``agents`` in the world;
    −1 where it is not (and in padding slots)."""
    batch_row = np.full(agents, -1)
    batch_row[targets] = np.arange(len(targets))
    index = ts.agent_index
    return np.where(index >= 0, batch_row[np.maximum(index, 0)], -1)


def second_look(logits: torch.Tensor, act: torch.Tensor, ts: TokenSet, slot_rows: np.ndarray,
                state: np.ndarray, guard: Callable[[np.ndarray, TokenSet, torch.Tensor],
                                                   torch.Tensor],
                sampling: SamplingConfig, generator: torch.Generator | None = None,
                vocab: ActionVocab = ActionVocab(), first: torch.Tensor | None = None,
                keeps: Callable[[np.ndarray, TokenSet, torch.Tensor], torch.Tensor] | None = None
                ) -> tuple[torch.Tensor, int, int]:
    """The actions (B,) after the second look (module docstring), how many targets it
    looked at and how many drew again. ``logits`` (B, A): the model's, unguarded;
    ``act`` (B,): drawn from ``first`` (B, A), the first look's guarded logits (None:
    ``logits``); ``state`` (B, 4) the targets now; ``guard(rows, ts_rows, logits_rows)`` →
    those rows' guarded logits (the caller's guard with its own inputs for those rows);
    ``keeps(rows, ts_rows, act_rows)`` → (n,) bool, where that guard surely leaves the
    action open (None: nowhere) — those rows skip it.
    A target drawing again draws from what both looks leave (:func:`both_looks`)."""
    plan = planned_velocity(state, vocab.decode(act.numpy()))
    planned, differs = with_plans(ts, slot_rows, plan, state[:, 2])
    looked = np.nonzero(differs)[0]
    rows = looked
    if len(rows) and keeps is not None:
        rows = rows[~keeps(rows, planned.rows(rows), act[torch.as_tensor(rows)]).numpy()]
    if not len(rows):
        return act, len(looked), 0
    taken = torch.as_tensor(rows)
    masked = guard(rows, planned.rows(rows), logits[taken])
    removed = torch.isinf(masked.gather(1, act[taken][:, None]))[:, 0]
    if not bool(removed.any()):
        return act, len(looked), 0
    again = taken[removed]
    masked = (masked[removed] if first is None
              else both_looks(first[again], masked[removed], vocab.num_yaw_rate))
    act = act.clone()
    act[again] = sample(masked, sampling, generator)
    return act, len(looked), int(removed.sum())


def both_looks(first: torch.Tensor, second: torch.Tensor, num_yaw_rate: int) -> torch.Tensor:
    """(N, A) the second look's logits ``second`` with the actions the first look removed
    (−inf in ``first`` (N, A)) removed too — the first look saw SUMO's cars, the map and
    the fence as the second does. Traced on the freeway (seed 3, 1,105.5 s): a car the
    first look allowed only to steer right was drawn again, by the second look alone, into
    a lane change left in front of a car 15 m/s faster. Where together they leave nothing,
    the second's actions no faster than the first look's fastest acceleration (actions:
    accel index · ``num_yaw_rate`` + yaw-rate index, accelerations ascending), and where
    that leaves nothing too, the second alone. Traced on the freeway (seed 24, 2,743.5 s):
    the first look left only the hardest braking behind a car cutting in 4.9 m ahead, the
    second look alone (the cutting car's plan led away) drew −0.3 m/s² instead; braking
    too little for 1.5 s, the car hit it."""
    both = torch.where(torch.isinf(first), first, second)
    n = len(first)
    shut = torch.isinf(first).view(n, -1, num_yaw_rate).all(-1)  # (N, Na) accelerations
    fastest = (~shut).float().cumsum(-1).argmax(-1)  # the first look's fastest open one
    above = torch.arange(shut.shape[1])[None] > fastest[:, None]  # (N, Na)
    capped = second.view(n, -1, num_yaw_rate).masked_fill(above[..., None], float("-inf"))
    capped = capped.view(n, -1)
    fallback = torch.where(torch.isinf(capped).all(-1, keepdim=True), second, capped)
    return torch.where(torch.isinf(both).all(-1, keepdim=True), fallback, both)


def subset_guard(cfg: GuardConfig, vocab: ActionVocab,
                 leaders: tuple[np.ndarray, ...] | None = None,
                 fence: tuple[np.ndarray, ...] | None = None,
                 own: OwnRules | None = None
                 ) -> Callable[[np.ndarray, TokenSet, torch.Tensor], torch.Tensor]:
    """:func:`second_look`'s ``guard``: the logits of some rows with what
    :func:`~kigras_sumo.guard.guard_mask` removes set to −inf (``guard_logits``' without
    the mass removed, which the second look does not count), with those rows of the
    batch's ``leaders``, ``fence`` (None: none) and ``own``
    (:func:`~kigras_sumo.guard.own_rules`, None: computed again)."""
    return lambda rows, ts_rows, logits_rows: logits_rows.masked_fill(guard_mask(
        ts_rows, cfg, vocab, take_rows(leaders, rows), take_rows(fence, rows),
        None if own is None else own.rows(rows)).to(logits_rows.device), float("-inf"))


def subset_keeps(cfg: GuardConfig, vocab: ActionVocab,
                 leaders: tuple[np.ndarray, ...] | None, own: OwnRules
                 ) -> Callable[[np.ndarray, TokenSet, torch.Tensor], torch.Tensor]:
    """:func:`second_look`'s ``keeps`` for :func:`subset_guard` with the same inputs:
    :func:`~kigras_sumo.guard.surely_kept` of those rows."""
    return lambda rows, ts_rows, act_rows: surely_kept(
        ts_rows, cfg, vocab, act_rows, own.rows(rows), take_rows(leaders, rows))


@dataclass(frozen=True)
class FirstLook:
    """What the guard removes before it sees the model's logits (:func:`first_look`)."""

    unsafe: torch.Tensor  # (B, A) bool, the actions removed (guard_mask)
    own: OwnRules  # what the rules read from the targets and the map alone (both looks')


def first_look(ts: TokenSet, cfg: GuardConfig, vocab: ActionVocab,
               leaders: tuple[np.ndarray, ...] | None = None,
               fence: tuple[np.ndarray, ...] | None = None) -> FirstLook:
    """The first look's masks of the B targets of ``ts`` with ``leaders`` and ``fence``
    (:func:`~kigras_sumo.guard.guard_mask`): they read the world, not the logits, so a
    caller may compute them while the model runs."""
    own = own_rules(ts, cfg, vocab, fence)
    return FirstLook(guard_mask(ts, cfg, vocab, leaders, fence, own), own)


@dataclass(frozen=True)
class GuardedDraw:
    """The actions (B,) drawn under the guard, and how many targets it touched."""

    actions: torch.Tensor
    guarded: int  # whose model probability the rules cut by 1 % or more
    looked: int  # looked at again with their neighbours' plans …
    redrawn: int  # … and drawn again


def guarded_sample(logits: torch.Tensor, ts: TokenSet, cfg: GuardConfig, vocab: ActionVocab,
                   sampling: SamplingConfig, generator: torch.Generator | None,
                   state: np.ndarray, slot_rows: np.ndarray,
                   leaders: tuple[np.ndarray, ...] | None = None,
                   fence: tuple[np.ndarray, ...] | None = None,
                   first: FirstLook | None = None) -> GuardedDraw:
    """Draw from the guarded ``logits`` (B, A) (:func:`first_look` with ``leaders`` and
    ``fence``, or ``first`` if the caller computed it), then — ``cfg.second_look`` — look
    again (:func:`second_look`; ``state`` (B, 4) the targets now, ``slot_rows``
    :func:`slot_rows_of`). The one way both SUMO and the NGSIM rollouts decide."""
    if first is None:
        first = first_look(ts, cfg, vocab, leaders, fence)
    masked, removed = apply_mask(logits, first.unsafe)
    act, looked, redrawn = sample(masked, sampling, generator), 0, 0
    if cfg.second_look:
        act, looked, redrawn = second_look(logits, act, ts, slot_rows, state,
                                           subset_guard(cfg, vocab, leaders, fence, first.own),
                                           sampling, generator, vocab, masked,
                                           subset_keeps(cfg, vocab, leaders, first.own))
    return GuardedDraw(act, int((removed >= 0.01).sum()), looked, redrawn)
