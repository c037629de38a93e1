"""The model in a process of its own, so that a decision can be computed while the
simulator steps.

libsumo holds the GIL for the whole of ``simulationStep`` (measured on ``bench_cosim``'s
city, 1,190 vehicles: a Python thread beside it ran 17 % of the time), so a thread cannot
run the model then; a process can, on the other core. :class:`ModelWorker` starts one —
a fresh interpreter running this file's code (not a ``kigras_sumo`` of its working
directory: ``-m`` would import that one first), over a socket pair (a fork of a process
whose torch has run deadlocks in OpenMP, and multiprocessing's spawn and fork server run
the parent's main script again: a user's script without a ``__main__`` guard would
start its simulation twice) — hands it the model's
configuration and weights once, and then takes *jobs*: a decision's token sets (or the
world they are built from), previous actions and KV-cache slots, and the slots to forget
first; the guard's view of a world (built, answered and kept); the guard's first look at
some rows (of a view sent, or of the one kept). The child keeps the KV cache
(:class:`~kigras_sumo.kvcache.TemporalCache`) and answers each job, in the order the jobs
came. Arrays go through the socket as raw bytes, not pickled (a
405-car decision: 5 MB of tokens, 6.4 MB of logits).
"""

from __future__ import annotations

import queue
import socket
import subprocess
import sys
import threading
import time
from collections import Counter
from dataclasses import dataclass, fields
from multiprocessing.connection import Connection
from pathlib import Path

import numpy as np
import torch

from kigras_sumo.tokens import StaticMap, TokenSet, WorldState, build_tokens

_ROOT = str(Path(__file__).resolve().parents[1])  # where this kigras_sumo was imported from
_CHILD = (f"import sys; sys.path.insert(0, {_ROOT!r}); "  # this code, not the package of
          "from kigras_sumo.model_worker import main; main(sys.argv[1:])")  # the cwd's


class WorkerError(RuntimeError):
    """The worker failed a job or is gone; the caller decides in its own process."""


def send_arrays(conn, header, arrays: list[np.ndarray]) -> None:
    """``header`` (picklable) and ``arrays`` through ``conn``: their dtypes and shapes
    pickled with the header, their bytes raw."""
    arrays = [np.ascontiguousarray(a) for a in arrays]
    conn.send((header, [(a.dtype.str, a.shape) for a in arrays]))
    for a in arrays:
        conn.send_bytes(memoryview(a.reshape(-1)).cast("B"))


def recv_arrays(conn, message: tuple | None = None) -> tuple[object, list[np.ndarray]]:
    """The header and arrays :func:`send_arrays` sent (``message``: its first part, if
    read already)."""
    header, specs = conn.recv() if message is None else message
    out = []
    for dtype, shape in specs:
        a = np.empty(shape, np.dtype(dtype))
        if a.nbytes:
            conn.recv_bytes_into(memoryview(a.reshape(-1)).cast("B"))
        else:
            conn.recv_bytes()
        out.append(a)
    return header, out


_TOKEN_FIELDS = [f.name for f in fields(TokenSet)]
_WORLD_FIELDS = [f.name for f in fields(WorldState)]


@dataclass(frozen=True)
class TokenInputs:
    """What :func:`~kigras_sumo.tokens.build_tokens` builds B targets' tokens from, but the
    static map: the ``world`` (A agents), the targets' world ``rows`` (B,), every lane's
    ``signals`` (L,) int8 and the lanes on each target's route ``on_route`` (B, L) bool
    (None: unknown). A few hundred kB where the tokens are megabytes."""

    world: WorldState
    rows: np.ndarray
    signals: np.ndarray
    on_route: np.ndarray | None


class ModelWorker:
    """A child process holding ``model`` (a KigrasModel, its weights copied once), a KV
    cache of ``capacity`` slots and ``static``, the network's map (for jobs of token
    inputs), running torch on ``threads`` threads. :meth:`submit` (a decision step's
    logits), :meth:`submit_view` (the guard's view) and :meth:`submit_look` (the guard's
    first look) hand it a job and return once it has the bytes (a job that does not fit
    the socket's buffer waits for the child to finish the one before); :meth:`collect`
    waits for the oldest job's answer. Jobs run one after another, in order; ``busy_s``
    adds up the child's time on the jobs collected, by kind ("logits", "view", "look",
    "failed"). :meth:`close` (or the parent's exit: the child reads the end of its socket)
    ends it."""

    def __init__(self, model, capacity: int, threads: int = 1,
                 static: StaticMap | None = None) -> None:
        ours, theirs = socket.socketpair()
        self._proc = subprocess.Popen([sys.executable, "-c", _CHILD, str(theirs.fileno())],
                                      pass_fds=[theirs.fileno()])
        theirs.close()
        self._conn = Connection(ours.detach())
        self.pending = 0  # jobs submitted, not yet collected
        self.busy_s: Counter = Counter()  # the child's time on the jobs collected, by kind
        state = {k: v.detach().cpu().numpy() for k, v in model.state_dict().items()}
        try:
            send_arrays(self._conn, (model.cfg.to_dict(), list(state), capacity, threads),
                        list(state.values()))
            self._conn.send(static)  # once, for the jobs that send token inputs
        except OSError as e:
            raise WorkerError(f"the model worker did not start: {e}") from None

    def submit(self, ts: TokenSet | TokenInputs, prev: np.ndarray, slots: np.ndarray,
               resets: np.ndarray = np.zeros(0, np.int64)) -> None:
        """A job: the logits of one decision step of B targets — their tokens ``ts``, or
        the inputs the child builds them from (its ``static`` map needed) — their previous
        actions ``prev`` (B,) and cache ``slots`` (B,), after the cache forgot ``resets``
        (slots a new vehicle takes). Raises WorkerError if the child is gone."""
        head = [np.asarray(prev, np.int64), np.asarray(slots, np.int64),
                np.asarray(resets, np.int64)]
        if isinstance(ts, TokenSet):
            header, arrays = ("tokens",), [getattr(ts, f) for f in _TOKEN_FIELDS]
        else:
            header, arrays = _inputs_message("inputs", ts)
        self._send(header, head + arrays)

    def submit_view(self, inputs: TokenInputs, far_m: float = 0.0) -> None:
        """A job: the guard's view of the targets of ``inputs`` — their tokens with the
        boxes up to ``far_m`` m farther ahead (:func:`~kigras_sumo.far_view.with_far`; 0:
        none) —, answered and kept by the child for the looks that name its rows."""
        header, arrays = _inputs_message("view", inputs)
        self._send((*header, far_m), arrays)

    def submit_look(self, view: TokenSet | slice, cfg, leaders: tuple[np.ndarray, ...] | None,
                    fence: tuple[np.ndarray, ...] | None) -> None:
        """A job: the guard's first look (:func:`~kigras_sumo.joint_guard.first_look` with
        ``cfg``, a GuardConfig) at the targets of ``view`` — or of those rows of the view
        the child built last (:meth:`submit_view`) — with their ``leaders`` and ``fence``
        (None: none) — numpy on small arrays, which holds the GIL: two processes share it
        where two threads cannot."""
        parts = [() if x is None else tuple(x) for x in (leaders, fence)]
        kept = (view.start, view.stop) if isinstance(view, slice) else None
        header = ("look", cfg, *(None if x is None else len(p) for x, p in
                                 zip((leaders, fence), parts, strict=True)), kept)
        tokens = [] if kept else [getattr(view, f) for f in _TOKEN_FIELDS]
        self._send(header, tokens + [*parts[0], *parts[1]])

    def _send(self, header, arrays: list[np.ndarray]) -> None:
        try:
            send_arrays(self._conn, header, arrays)
        except (OSError, ValueError) as e:
            raise WorkerError(f"the model worker is gone: {e}") from None
        self.pending += 1

    def collect(self):
        """The answer to the oldest job not yet collected: (B, A) float32 logits, for
        :meth:`submit_view` the view's TokenSet, for :meth:`submit_look` the
        :class:`~kigras_sumo.joint_guard.FirstLook`. Raises
        WorkerError where the child failed that job or is gone."""
        if not self.pending:
            raise WorkerError("no job to collect")
        self.pending -= 1
        try:
            status, arrays = recv_arrays(self._conn)
        except (EOFError, OSError) as e:
            raise WorkerError(f"the model worker is gone (exit code {self._proc.poll()}): "
                              f"{e or 'pipe closed'}") from None
        self.busy_s[status[1] if status[0] == "ok" else "failed"] += status[-1]
        if status[0] != "ok":
            raise WorkerError(f"the model worker failed a job: {status[0]}")
        if status[1] == "logits":
            return torch.from_numpy(arrays[0])
        if status[1] == "view":
            return _token_set(arrays)
        from kigras_sumo.guard import OwnRules
        from kigras_sumo.joint_guard import FirstLook

        unsafe, hard, curve = arrays
        return FirstLook(torch.from_numpy(unsafe),
                         OwnRules(None if status[2] else torch.from_numpy(hard),
                                  None if status[3] else curve))

    def close(self) -> None:
        """End the child (jobs not collected are dropped: it is killed, since an answer
        it is writing would never be read)."""
        if self.pending:
            self._proc.kill()
        else:
            try:
                self._conn.send(None)
            except (OSError, ValueError):
                pass
        self._conn.close()
        try:
            self._proc.wait(5)
        except subprocess.TimeoutExpired:
            self._proc.kill()
            self._proc.wait()

    @property
    def alive(self) -> bool:
        return self._proc.poll() is None


def _serve(conn) -> None:
    """The child: build the model and its cache, then answer jobs until told to stop. A
    thread of its own sends the answers: the parent may be sending the next job while an
    answer is on its way, and two processes each blocked writing to the other would wait
    for ever."""
    from kigras_sumo.kvcache import TemporalCache
    from kigras_sumo.model import KigrasModel, ModelConfig

    (cfg, names, capacity, threads), weights = recv_arrays(conn)
    torch.set_num_threads(threads)
    model = KigrasModel(ModelConfig(**cfg))
    model.load_state_dict({k: torch.from_numpy(w) for k, w in zip(names, weights, strict=True)})
    model.eval()
    cache = TemporalCache(model, capacity)
    static, kept = conn.recv(), {}  # kept: the last view built (for the looks after it)
    answers: queue.Queue = queue.Queue()
    sender = threading.Thread(target=_send_answers, args=(conn, answers), daemon=True)
    sender.start()
    while True:
        try:
            msg = conn.recv()
        except (EOFError, OSError):
            break
        if msg is None:
            break
        start = time.perf_counter()  # (its header read: from then on the job is its work)
        status, arrays = _answer(conn, msg, model, cache, static, kept)
        answers.put(((*status, time.perf_counter() - start), arrays))
    answers.put(None)
    sender.join()


def _send_answers(conn, answers: queue.Queue) -> None:
    """Send each (status, arrays) of ``answers`` until None (or the parent is gone)."""
    while (answer := answers.get()) is not None:
        try:
            send_arrays(conn, *answer)
        except OSError:
            return


def _answer(conn, msg, model, cache, static, kept: dict) -> tuple[tuple, list[np.ndarray]]:
    """One job (its header ``msg`` already read): (("ok", kind, …), arrays), or the
    error (its one-line text); the caller adds the time it took."""
    header, arrays = recv_arrays(conn, msg)
    try:
        if header[0] == "look":
            return _look(header, arrays, kept.get("view"))
        if header[0] == "view":
            kept.pop("view", None)  # (a failed view leaves none for the looks that follow)
            kept["view"] = _view(header, arrays, static)
            return ("ok", "view"), [getattr(kept["view"], f) for f in _TOKEN_FIELDS]
        return ("ok", "logits"), [_logits(header, arrays, model, cache, static)]
    except Exception as e:  # noqa: BLE001 - a failed job is answered, the worker lives on
        return (f"{type(e).__name__}: {e}",), []


def _logits(header, arrays, model, cache, static) -> np.ndarray:
    """(B, A) float32: a decision step of the model (its KV cache)."""
    from kigras_sumo.rollout import token_batch

    prev, slots, resets, *arrays = arrays
    ts = _tokens(header, arrays, static)
    with torch.inference_mode():
        if len(resets):
            cache.reset(torch.from_numpy(resets))
        batch = token_batch(ts, torch.from_numpy(prev))
        logits = cache.step(model, model.encode(batch)[:, 0], torch.from_numpy(slots))
    return logits.float().numpy()


def _view(header, arrays, static: StaticMap | None) -> TokenSet:
    """The guard's view of a :meth:`ModelWorker.submit_view` job."""
    from kigras_sumo.far_view import with_far

    ts = _tokens(header[:2], arrays, static)
    far_m, n = header[2], len(_WORLD_FIELDS)
    return with_far(ts, WorldState(*arrays[:n]), arrays[n], radius_m=far_m) if far_m else ts


def _look(header, arrays, kept: TokenSet | None) -> tuple[tuple, list[np.ndarray]]:
    """The guard's first look of a :meth:`ModelWorker.submit_look` job (``kept``: the
    last view built, for a job naming its rows)."""
    from kigras_sumo.actions import ActionVocab
    from kigras_sumo.joint_guard import first_look

    _, cfg, n_leaders, n_fence, rows = header
    if rows is not None and kept is None:
        raise ValueError("a look at the rows of a view the worker has not built")
    k = 0 if rows is not None else len(_TOKEN_FIELDS)
    view = kept.rows(slice(*rows)) if rows is not None else _token_set(arrays[:k])
    rest = arrays[k:]
    leaders = None if n_leaders is None else tuple(rest[:n_leaders])
    fence = None if n_fence is None else tuple(rest[len(rest) - n_fence:])
    with torch.inference_mode():
        look = first_look(view, cfg, ActionVocab(), leaders, fence)
    hard, curve = look.own.hard, look.own.curve
    return (("ok", "look", hard is None, curve is None),
            [look.unsafe.numpy(), np.zeros(0, bool) if hard is None else hard.numpy(),
             np.zeros(0) if curve is None else np.asarray(curve)])


def _inputs_message(kind: str, inputs: TokenInputs) -> tuple[tuple, list[np.ndarray]]:
    """The header and arrays of a job of ``inputs``: the world's fields, the rows, the
    signals and the route lanes packed to bits."""
    route = None if inputs.on_route is None else inputs.on_route.shape
    return (kind, route), [*(getattr(inputs.world, f) for f in _WORLD_FIELDS), inputs.rows,
                           inputs.signals,
                           np.packbits(inputs.on_route) if route else np.zeros(0, np.uint8)]


def _token_set(arrays: list[np.ndarray]) -> TokenSet:
    """The TokenSet of its fields' arrays, in field order (as sent)."""
    return TokenSet(**dict(zip(_TOKEN_FIELDS, arrays, strict=True)))


def _tokens(header: tuple, arrays: list[np.ndarray], static: StaticMap | None) -> TokenSet:
    """A job's token sets: sent, or built from its :class:`TokenInputs`."""
    if header[0] == "tokens":
        return _token_set(arrays)
    if static is None:
        raise ValueError("token inputs sent to a worker started without the static map")
    n = len(_WORLD_FIELDS)
    world = WorldState(*arrays[:n])
    rows, signals, packed = arrays[n:]
    route = header[1]
    on_route = (np.unpackbits(packed, count=int(np.prod(route))).reshape(route).astype(bool)
                if route else None)
    return build_tokens(world, rows, static, signals, on_route)


def main(argv: list[str]) -> None:
    """The child's entry: ``argv`` the socket's file descriptor."""
    _serve(Connection(int(argv[0])))


if __name__ == "__main__":
    main(sys.argv[1:])
