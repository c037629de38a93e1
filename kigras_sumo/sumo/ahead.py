"""Where the controller's model runs: here, at the decision instant (:class:`HereModel`),
or a round ahead in a process of its own while SUMO steps (:class:`AheadModel`) — one
interface, so the controller has one code path.

A round ahead: right after the decision at τ the controller knows where its learned cars
will be at τ + 0.5 s (CTRA of the actions just drawn — exactly where it will put them)
and predicts everything else (SUMO's vehicles and persons at constant velocity,
:func:`moved_on`); the model's tokens for τ + 0.5 are built from that world and the
forward runs in a :class:`~kigras_sumo.model_worker.ModelWorker` (which builds those
tokens itself, from the world's few hundred kB) while SUMO steps
(libsumo holds the GIL for its whole step: a thread could not). At τ + 0.5 the guard
reads the world as it is and draws from those logits. Vehicles taken over since (no
logits yet) are decided at the instant, in a small job of their own. Measured with
``tools/stale_others.py`` before this was built (the same view: others 0.5 s late at
constant velocity), twelve freeway hours: 16 collisions in 34,351 driven km against 19 in
34,322 seeing them as they are — no visible cost (``docs/benchmarks.md``, 24th session).
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable
from typing import Any

import numpy as np
import torch

from kigras_sumo.constants import DT_MODEL
from kigras_sumo.guard import OwnRules, take_rows
from kigras_sumo.joint_guard import FirstLook
from kigras_sumo.kinematics import ctra_step
from kigras_sumo.kvcache import TemporalCache
from kigras_sumo.model_worker import ModelWorker, TokenInputs, WorkerError
from kigras_sumo.parallel import beside_map
from kigras_sumo.rollout import token_batch
from kigras_sumo.tokens import StaticMap, TokenSet, WorldState

LOOK_SHARE = 0.45  # of the guard's first look in the worker (it unpacks and packs too) …
LOOK_SPLIT_ROWS = 64  # … from this many targets on


def moved_on(world: WorldState, h: float) -> WorldState:
    """``world`` with every agent moved ``h`` s along its heading at its speed (yaw and
    speed held: constant velocity)."""
    step = (h * world.speed)[:, None] * np.stack([np.cos(world.yaw), np.sin(world.yaw)], 1)
    return WorldState(world.xy + step, world.yaw, world.speed, world.length, world.width,
                      world.agent_type, world.valid)


def next_world(world: WorldState, rows: np.ndarray, states: np.ndarray, actions: np.ndarray,
               h: float = DT_MODEL) -> WorldState:
    """The world ``h`` s from now: the driven agents ``rows`` (n,) from ``states`` (n, 4:
    x, y, yaw, v) where ``actions`` (n, 2: a, ω) take them (CTRA, exactly where the
    controller will put them), every other agent :func:`moved_on`."""
    return moved_on(world, h).with_states(rows, ctra_step(states, actions, h))


class HereModel:
    """The model and its KV cache (``capacity`` slots) in this process (``static``, the
    network's map, is not needed here)."""

    def __init__(self, model, capacity: int, static: StaticMap | None = None) -> None:
        with torch.inference_mode(False):  # (made in a decision too: a worker failed)
            self.model, self.cache = model, TemporalCache(model, capacity)
        self.failure: str | None = None  # (AheadModel's: why it decides here)

    def reset(self, slot: int) -> None:
        """A new vehicle takes cache ``slot``."""
        self.cache.reset(torch.tensor([slot]))

    def logits(self, vids: list[str], ts: TokenSet, prev: torch.Tensor, slots: torch.Tensor,
               beside: Callable[[], Any] | None = None) -> tuple[torch.Tensor, Any]:
        """(B, A) logits of the decision now of the targets ``vids`` (their tokens ``ts``,
        previous actions ``prev`` (B,), cache ``slots`` (B,)), and ``beside()`` — run beside
        the fusion (:func:`~kigras_sumo.parallel.beside_map`); None: not run."""
        batch = token_batch(ts, prev)
        with torch.inference_mode():
            if beside is None:
                return self.cache.step(self.model, self.model.encode(batch)[:, 0], slots), None
            chunks, join = self.model.encode_chunks(batch, torch.get_num_threads())
            parts, extra = beside_map(self.model.fuse, chunks, beside)
            return self.cache.step(self.model, join(parts)[:, 0], slots), extra

    def ahead(self, vids: list[str], slots: torch.Tensor, act: torch.Tensor,
              next_inputs: Callable[[], TokenInputs]) -> None:
        """Nothing: this model decides at the instant."""

    @staticmethod
    def first_look(look: Callable, view: TokenSet, cfg, vocab, leaders, fence):
        """``look(view, cfg, vocab, leaders, fence)``: the guard's first look
        (:func:`~kigras_sumo.joint_guard.first_look`), here."""
        return look(view, cfg, vocab, leaders, fence)

    def close(self) -> None:
        """Nothing to end."""


class AheadModel:
    """The model a round ahead in a :class:`ModelWorker` (which keeps the KV cache and
    builds the tokens of the next instant from their inputs and ``static``, the network's
    map). Where the worker fails, it is closed and every decision from then on is made
    here by a :class:`HereModel` with an empty cache (``failure`` says why)."""

    def __init__(self, model, capacity: int, static: StaticMap | None = None) -> None:
        self.model, self.capacity = model, capacity
        self.worker: ModelWorker | None = None
        self.here: HereModel | None = None
        self.failure: str | None = None
        self._resets: list[int] = []  # slots taken since the last job
        self._job: dict[tuple[str, int], int] = {}  # (vehicle, slot) → row of the job ahead
        self._in_flight = False  # a job ahead is submitted and not yet collected
        self._early: deque = deque()  # answers collected before they were wanted, in order
        try:
            self.worker = ModelWorker(model, capacity, static=static)
        except (WorkerError, OSError) as e:  # no process to be had: decide here
            self._fail(f"the model worker did not start: {e}")

    def reset(self, slot: int) -> None:
        """A new vehicle takes cache ``slot``: the job ahead's row for it is void."""
        if self.here is not None:
            return self.here.reset(slot)
        self._resets.append(slot)
        self._job = {key: row for key, row in self._job.items() if key[1] != slot}

    def logits(self, vids: list[str], ts: TokenSet, prev: torch.Tensor, slots: torch.Tensor,
               beside: Callable[[], Any] | None = None) -> tuple[torch.Tensor, Any]:
        """As :meth:`HereModel.logits`: those of the job ahead where it holds the vehicle
        (in the same slot), a job now for the others (run while ``beside()`` runs here)."""
        if self.here is None:
            try:
                return self._from_worker(vids, ts, prev, slots, beside)
            except WorkerError as e:
                self._fail(str(e))
        return self.here.logits(vids, ts, prev, slots, beside)

    def _from_worker(self, vids, ts, prev, slots, beside) -> tuple[torch.Tensor, Any]:
        keys = list(zip(vids, slots.tolist(), strict=True))
        ready = [k for k, key in enumerate(keys) if key in self._job]
        new = np.array([k for k, key in enumerate(keys) if key not in self._job], int)
        in_flight, self._in_flight = self._in_flight, False
        if len(new):
            self._submit(ts.rows(new), prev[new], slots[new])
        extra = beside() if beside is not None else None
        out = torch.empty(len(vids), self.model.cfg.num_actions)
        if in_flight:  # the worker answers in order: the job ahead first
            got = self._collect()
            out[ready] = got[[self._job[keys[k]] for k in ready]]
        if len(new):
            out[new] = self._collect()
        self._job = {}
        return out, extra

    def first_look(self, look: Callable, view: TokenSet, cfg, vocab, leaders, fence):
        """As :meth:`HereModel.first_look`, the last LOOK_SHARE of the rows in the worker
        while ``look`` takes the others here (the rules of a row read only that row)."""
        n = len(view.agent_mask)
        if self.here is not None or n < LOOK_SPLIT_ROWS:
            return look(view, cfg, vocab, leaders, fence)
        k = n - round(LOOK_SHARE * n)
        theirs = slice(k, None)
        self.worker.submit_look(view.rows(theirs), cfg, take_rows(leaders, theirs),
                                take_rows(fence, theirs))
        mine = look(view.rows(slice(k)), cfg, vocab, take_rows(leaders, slice(k)),
                    take_rows(fence, slice(k)))
        while self.worker.pending > 1:  # the answers before the look's
            self._early.append(self.worker.collect())
        return joined_looks(mine, self.worker.collect())

    def _collect(self):
        return self._early.popleft() if self._early else self.worker.collect()

    def ahead(self, vids: list[str], slots: torch.Tensor, act: torch.Tensor,
              next_inputs: Callable[[], TokenInputs | TokenSet]) -> None:
        """The job for the next instant: ``next_inputs()``, what the tokens of the targets
        ``vids`` in the world predicted then are built from (or those tokens), ``act`` (B,)
        their previous actions then, their ``slots``."""
        if self.here is not None:
            return
        try:
            self._submit(next_inputs(), act, slots)
        except WorkerError as e:
            return self._fail(str(e))
        self._job = {key: row for row, key in enumerate(zip(vids, slots.tolist(), strict=True))}
        self._in_flight = True

    def _submit(self, ts: TokenSet | TokenInputs, prev: torch.Tensor, slots: torch.Tensor) -> None:
        self.worker.submit(ts, prev.numpy(), slots.numpy(), np.array(self._resets, np.int64))
        self._resets = []

    def _fail(self, why: str) -> None:
        self.failure = why
        self.close()
        self.here = HereModel(self.model, self.capacity)

    def close(self) -> None:
        """End the worker."""
        self._early.clear()
        if self.worker is not None:
            self.worker.close()
            self.worker = None


def joined_looks(first: FirstLook, second: FirstLook) -> FirstLook:
    """The first looks of two sets of rows, one after the other."""
    join = lambda a, b, cat: None if a is None else cat([a, b])  # noqa: E731
    own = OwnRules(join(first.own.hard, second.own.hard, torch.cat),
                   join(first.own.curve, second.own.curve, np.concatenate))
    return FirstLook(torch.cat([first.unsafe, second.unsafe]), own)
