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
reads the world as it is and draws from those logits: the worker builds the guard's view
of it (the tokens with the boxes farther ahead) while this process reads SUMO's leaders
and fence, keeps it, and takes part of the guard's first look. Vehicles taken over since
(no logits yet) are decided at the instant, in a small job of their own. Measured with
``tools/stale_others.py`` before this was built (the same view: others 0.5 s late at
constant velocity), twelve freeway hours: 16 collisions in 34,351 driven km against 19 in
34,322 seeing them as they are — no visible cost (``docs/benchmarks.md``, 24th session).
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
import torch

from kigras_sumo.constants import DT_MODEL
from kigras_sumo.far_view import with_far
from kigras_sumo.guard import OwnRules, take_rows
from kigras_sumo.joint_guard import FirstLook
from kigras_sumo.kinematics import ctra_step
from kigras_sumo.kvcache import TemporalCache
from kigras_sumo.model_worker import ModelWorker, TokenInputs, WorkerError
from kigras_sumo.parallel import beside_map
from kigras_sumo.rollout import token_batch
from kigras_sumo.tokens import StaticMap, TokenSet, WorldState, build_tokens

LOOK_SHARE = 0.45  # of the guard's first look in the worker (it unpacks and packs too) …
LOOK_SPLIT_ROWS = 64  # … from this many targets on
VIEW_SPLIT = True  # … and its rows of the guard's view built there (False: all here, the
# worker's rows sent to it; the same draws — tools/paired_rounds.py --pair view_split)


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
    """The model and its KV cache (``capacity`` slots) in this process; ``static``, the
    network's map, builds the tokens of :class:`TokenInputs`, and the guard's view of
    them has the boxes up to ``view_m`` m farther ahead (``with_far``; 0: the model's
    tokens)."""

    def __init__(self, model, capacity: int, static: StaticMap | None = None,
                 view_m: float = 0.0) -> None:
        with torch.inference_mode(False):  # (made in a decision too: a worker failed)
            self.model, self.cache = model, TemporalCache(model, capacity)
        self.static, self.view_m = static, view_m
        self.failure: str | None = None  # (AheadModel's: why it decides here)

    def reset(self, slot: int) -> None:
        """A new vehicle takes cache ``slot``."""
        self.cache.reset(torch.tensor([slot]))

    def logits(self, vids: list[str], inputs: TokenInputs | TokenSet, prev: torch.Tensor,
               slots: torch.Tensor, beside: Callable[[Any], Any] | None = None
               ) -> tuple[torch.Tensor, Any]:
        """(B, A) logits of the decision now of the targets ``vids`` (what their tokens
        are built from, or the tokens; previous actions ``prev`` (B,), cache ``slots``
        (B,)), and ``beside(view)`` — run beside the fusion
        (:func:`~kigras_sumo.parallel.beside_map`; ``view``: this decider's handle on the
        guard's view of the targets, for :meth:`first_look`); None: not run."""
        ts = self.tokens(inputs)
        batch = token_batch(ts, prev)
        with torch.inference_mode():
            if beside is None:
                return self.cache.step(self.model, self.model.encode(batch)[:, 0], slots), None
            chunks, join = self.model.encode_chunks(batch, torch.get_num_threads())
            parts, extra = beside_map(self.model.fuse, chunks,
                                      lambda: beside(lambda: self.view_of(inputs, ts)))
            return self.cache.step(self.model, join(parts)[:, 0], slots), extra

    def tokens(self, inputs: TokenInputs | TokenSet) -> TokenSet:
        """The model's tokens of ``inputs`` (built: :func:`~kigras_sumo.tokens.build_tokens`)."""
        return inputs if isinstance(inputs, TokenSet) else built_tokens(inputs, self.static)

    def view_of(self, inputs: TokenInputs | TokenSet, ts: TokenSet | None = None) -> TokenSet:
        """The guard's view: the tokens of ``inputs`` (``ts`` if built already) with the
        boxes up to ``view_m`` farther ahead (tokens given as such: those)."""
        if isinstance(inputs, TokenSet):
            return inputs
        return guard_view(inputs, self.static, self.view_m, ts)

    def ahead(self, vids: list[str], slots: torch.Tensor, act: torch.Tensor,
              next_inputs: Callable[[], TokenInputs]) -> None:
        """Nothing: this model decides at the instant."""

    @staticmethod
    def first_look(look: Callable, view: Callable[[], TokenSet], cfg, vocab, leaders, fence
                   ) -> tuple[TokenSet, Any]:
        """The guard's view (``view()``, the handle :meth:`logits` gave ``beside``) and
        ``look(view, cfg, vocab, leaders, fence)`` on it: the guard's first look
        (:func:`~kigras_sumo.joint_guard.first_look`), here."""
        seen = view()
        return seen, look(seen, cfg, vocab, leaders, fence)

    def close(self) -> None:
        """Nothing to end."""


class AheadModel:
    """The model a round ahead in a :class:`ModelWorker` (which keeps the KV cache and
    builds tokens — those of the next instant, and at the instant the guard's view, up to
    ``view_m`` m farther ahead — from their inputs and ``static``, the network's map).
    Where the worker fails, it is closed and every decision from then on is made here by
    a :class:`HereModel` with an empty cache (``failure`` says why). ``threads``: the
    worker's torch threads (one: on two cores a second thread beside SUMO's step made the
    round 1.17× longer, ``tools/paired_rounds.py --pair worker_threads``)."""

    def __init__(self, model, capacity: int, static: StaticMap | None = None,
                 view_m: float = 0.0, threads: int = 1) -> None:
        self.model, self.capacity, self.static, self.view_m = model, capacity, static, view_m
        self.worker: ModelWorker | None = None
        self.here: HereModel | None = None
        self.failure: str | None = None
        self._resets: list[int] = []  # slots taken since the last job
        self._job: dict[tuple[str, int], int] = {}  # (vehicle, slot) → row of the job ahead
        self._jobs: deque = deque()  # the numbers of the jobs not yet collected, in order
        self._kinds: dict[int, str] = {}  # … and of those collected, not yet wanted: kind
        self._early: dict[int, Any] = {}  # answers collected before they were wanted
        self._sent = 0  # jobs submitted so far (a job's number: its place in the order)
        try:
            self.worker = ModelWorker(model, capacity, threads, static)
        except (WorkerError, OSError) as e:  # no process to be had: decide here
            self._fail(f"the model worker did not start: {e}")

    def reset(self, slot: int) -> None:
        """A new vehicle takes cache ``slot``: the job ahead's row for it is void."""
        if self.here is not None:
            return self.here.reset(slot)
        self._resets.append(slot)
        self._job = {key: row for key, row in self._job.items() if key[1] != slot}

    def logits(self, vids: list[str], inputs: TokenInputs | TokenSet, prev: torch.Tensor,
               slots: torch.Tensor, beside: Callable[[Any], Any] | None = None
               ) -> tuple[torch.Tensor, Any]:
        """As :meth:`HereModel.logits`: those of the job ahead where it holds the vehicle
        (in the same slot), a job now for the others; ``beside(view)`` runs here meanwhile,
        ``view`` the guard's view of ``inputs`` in the making (a :class:`SplitView`: part
        of it built in the worker)."""
        if self.here is None:
            try:
                return self._from_worker(vids, inputs, prev, slots, beside)
            except WorkerError as e:
                self._fail(str(e))
        return self.here.logits(vids, inputs, prev, slots, beside)

    def _from_worker(self, vids, inputs, prev, slots, beside) -> tuple[torch.Tensor, Any]:
        ahead = self._find("ahead")  # the job for this instant, submitted a round ago
        rows_ahead, self._job = (self._job if ahead is not None else {}), {}
        try:
            keys = list(zip(vids, slots.tolist(), strict=True))
            ready = [k for k, key in enumerate(keys) if key in rows_ahead]
            new = np.array([k for k, key in enumerate(keys) if key not in rows_ahead], int)
            view = self._split_view(inputs) if beside is not None else None
            mine = (self._submit(_subset(inputs, new), prev[new], slots[new]) if len(new)
                    else None)
            extra = beside(view) if beside is not None else None
            out = torch.empty(len(vids), self.model.cfg.num_actions)
            if ahead is not None:
                got = self._answer(ahead)
                out[ready] = got[[rows_ahead[keys[k]] for k in ready]]
            if mine is not None:
                out[new] = self._answer(mine)
            return out, extra
        finally:  # every answer of this instant taken (a failure in beside: dropped)
            self._settle()

    def _split_view(self, inputs: TokenInputs | TokenSet) -> SplitView:
        """The guard's view of ``inputs``, its last LOOK_SHARE of the rows (from
        LOOK_SPLIT_ROWS targets on) built in the worker — which keeps them for its share
        of the first look — the others here when asked (tokens given as such: the view,
        all here)."""
        if isinstance(inputs, TokenSet):
            return SplitView(len(inputs.agent_mask), lambda: inputs, None)
        if not VIEW_SPLIT:
            return SplitView(len(inputs.rows),
                             lambda: guard_view(inputs, self.static, self.view_m), None)
        n = len(inputs.rows)
        k = n - round(LOOK_SHARE * n) if n >= LOOK_SPLIT_ROWS else n
        job = None
        if k < n:
            self.worker.submit_view(_subset(inputs, np.arange(k, n)), self.view_m)
            job = self._sent_job("view")
        return SplitView(k, lambda: guard_view(_subset(inputs, np.arange(k)), self.static,
                                               self.view_m), job)

    def first_look(self, look: Callable, view: SplitView | Callable[[], TokenSet], cfg, vocab,
                   leaders, fence) -> tuple[TokenSet, Any]:
        """As :meth:`HereModel.first_look`, the worker's rows of a :class:`SplitView`
        looked at there while ``look`` takes the others here (the rules of a row read only
        that row; the view of the worker's rows is its answer). A view all here is shared
        the same way from LOOK_SPLIT_ROWS rows on, the worker's rows sent."""
        if self.here is not None or not isinstance(view, SplitView):
            return HereModel.first_look(look, view, cfg, vocab, leaders, fence)
        if view.job is None:
            return self._shared_look(look, view.mine(), cfg, vocab, leaders, fence)
        seen, joined = self._look_in_two(look, view.k, slice(None), view.mine, cfg, vocab,
                                         leaders, fence)  # (the worker's kept rows: all)
        return TokenSet.concat([seen, self._answer(view.job)]), joined

    def _shared_look(self, look: Callable, view: TokenSet, cfg, vocab, leaders, fence
                     ) -> tuple[TokenSet, Any]:
        """``view`` and its first look, the last LOOK_SHARE of its rows sent to the worker
        from LOOK_SPLIT_ROWS rows on."""
        n = len(view.agent_mask)
        if n < LOOK_SPLIT_ROWS:
            return view, look(view, cfg, vocab, leaders, fence)
        k = n - round(LOOK_SHARE * n)
        _, joined = self._look_in_two(look, k, view.rows(slice(k, None)),
                                      lambda: view.rows(slice(k)), cfg, vocab, leaders, fence)
        return view, joined

    def _look_in_two(self, look: Callable, k: int, theirs: TokenSet | slice,
                     mine: Callable[[], TokenSet], cfg, vocab, leaders, fence
                     ) -> tuple[TokenSet, FirstLook]:
        """The first look of rows ``[k:]`` in the worker (``theirs``: their view, or the
        rows of the view it keeps) while ``look`` takes rows ``[:k]`` here (``mine()``:
        their view, built meanwhile); returns that view and the two looks joined."""
        back, here = slice(k, None), slice(k)
        self.worker.submit_look(theirs, cfg, take_rows(leaders, back), take_rows(fence, back))
        job = self._sent_job("look")
        seen = mine()
        ours = look(seen, cfg, vocab, take_rows(leaders, here), take_rows(fence, here))
        return seen, joined_looks(ours, self._answer(job))

    def _sent_job(self, kind: str) -> int:
        job, self._sent = self._sent, self._sent + 1
        self._jobs.append(job)
        self._kinds[job] = kind
        return job

    def _find(self, kind: str) -> int | None:
        """The number of the job of ``kind`` not yet wanted (None: there is none)."""
        return next((job for job, k in self._kinds.items() if k == kind), None)

    def _answer(self, job: int):
        """The worker's answer to ``job`` (the answers before it kept for their turn)."""
        while job not in self._early:
            self._early[self._jobs.popleft()] = self.worker.collect()
        del self._kinds[job]
        return self._early.pop(job)

    def _settle(self) -> None:
        """Take and drop the answers of every job but the one ahead (none, after a
        decision that went well)."""
        for job in [j for j, kind in self._kinds.items() if kind != "ahead"]:
            self._answer(job)

    def ahead(self, vids: list[str], slots: torch.Tensor, act: torch.Tensor,
              next_inputs: Callable[[], TokenInputs | TokenSet]) -> None:
        """The job for the next instant: ``next_inputs()``, what the tokens of the targets
        ``vids`` in the world predicted then are built from (or those tokens), ``act`` (B,)
        their previous actions then, their ``slots``."""
        if self.here is not None:
            return
        try:
            self._submit(next_inputs(), act, slots, "ahead")
        except WorkerError as e:
            return self._fail(str(e))
        self._job = {key: row for row, key in enumerate(zip(vids, slots.tolist(), strict=True))}

    def _submit(self, ts: TokenSet | TokenInputs, prev: torch.Tensor, slots: torch.Tensor,
                kind: str = "now") -> int:
        self.worker.submit(ts, prev.numpy(), slots.numpy(), np.array(self._resets, np.int64))
        self._resets = []
        return self._sent_job(kind)

    def _fail(self, why: str) -> None:
        self.failure = why
        self.close()
        self.here = HereModel(self.model, self.capacity, self.static, self.view_m)

    def close(self) -> None:
        """End the worker."""
        self._early.clear()
        self._jobs.clear()
        self._kinds.clear()
        if self.worker is not None:
            self.worker.close()
            self.worker = None


@dataclass(frozen=True)
class SplitView:
    """The guard's view of a decision's targets in the making: rows ``[:k]`` built here
    by ``mine()``, the others by the worker's job ``job`` (None: all here)."""

    k: int
    mine: Callable[[], TokenSet]
    job: int | None


def built_tokens(inputs: TokenInputs, static: StaticMap) -> TokenSet:
    """The model's tokens of the targets of ``inputs`` on the map ``static``."""
    return build_tokens(inputs.world, inputs.rows, static, inputs.signals, inputs.on_route)


def guard_view(inputs: TokenInputs, static: StaticMap, view_m: float,
               ts: TokenSet | None = None) -> TokenSet:
    """The guard's view of the targets of ``inputs``: their tokens (``ts`` if built
    already) with the boxes up to ``view_m`` m farther ahead (0: the tokens alone). Each
    row is its target's own: the view of some rows is those rows of the view."""
    ts = built_tokens(inputs, static) if ts is None else ts
    return with_far(ts, inputs.world, inputs.rows, radius_m=view_m) if view_m else ts


def _subset(inputs: TokenInputs | TokenSet, idx: np.ndarray) -> TokenInputs | TokenSet:
    """``inputs`` of the targets ``idx`` only."""
    if isinstance(inputs, TokenSet):
        return inputs.rows(idx)
    return TokenInputs(inputs.world, inputs.rows[idx], inputs.signals,
                       None if inputs.on_route is None else inputs.on_route[idx])


def joined_looks(first: FirstLook, second: FirstLook) -> FirstLook:
    """The first looks of two sets of rows, one after the other."""
    join = lambda a, b, cat: None if a is None else cat([a, b])  # noqa: E731
    own = OwnRules(join(first.own.hard, second.own.hard, torch.cat),
                   join(first.own.curve, second.own.curve, np.concatenate))
    return FirstLook(torch.cat([first.unsafe, second.unsafe]), own)
