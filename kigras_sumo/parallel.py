"""Process pools for embarrassingly parallel batch work (one code path for 1 or N workers),
a thread pool for splitting one batch's tensor work over the cores, and a thread for
running two independent pieces of work side by side."""

from __future__ import annotations

import multiprocessing as mp
import os
import threading
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor, wait
from typing import Any

SPLIT_ROWS = 64  # rows per thread at least (row_workers): fewer run on one thread, where
# splitting tensors of 64-d tokens or 4,000 actions costs more than it gains
_SHARED: Any = None
_THREADS: dict[int, ThreadPoolExecutor] = {}  # by size, created on first use
_BESIDE: list[ThreadPoolExecutor] = []  # beside_map()'s one worker, created on first use


OMP_WAIT_POLICY = "PASSIVE"  # idle OpenMP threads sleep (see sleeping_omp_threads)


def sleeping_omp_threads() -> bool:
    """Let torch's idle OpenMP threads sleep instead of spinning: ``OMP_WAIT_POLICY=PASSIVE``
    unless the environment sets a policy. OpenMP reads it once, when torch is imported, so
    this sets nothing once torch is; True where the policy will be PASSIVE (as far as the
    environment tells). For co-simulation, where SUMO's step, this process's threads and
    ``--ahead``'s worker share the cores: a thread spinning after its last parallel
    region takes a core from whatever else runs. On a 2-core machine with two other
    simulations running, a guarded decision of 1 to 128 cars took 2.0–16× as long with
    libgomp's default policy as with this one (256 cars 1.4×); on an idle machine the
    same within the noise (500 cars, paired turns: ``tools/lockstep_env.py``;
    docs/benchmarks.md, twenty-ninth session)."""
    import sys

    if "torch" not in sys.modules:
        os.environ.setdefault("OMP_WAIT_POLICY", OMP_WAIT_POLICY)
    return os.environ.get("OMP_WAIT_POLICY", "").upper() == OMP_WAIT_POLICY


def _install(value: Any) -> None:
    global _SHARED
    _SHARED = value


def shared() -> Any:
    """The ``shared`` object of the pool this code runs in (see :func:`process_pool`)."""
    return _SHARED


class _InProcess:
    """The ``map`` of a pool, run in this process: no pickling, the same code path."""

    map = staticmethod(map)

    def __init__(self, value: Any) -> None:
        self._value = value
        self._outer: Any = None

    def __enter__(self) -> _InProcess:
        self._outer = shared()  # pools nest: a worker may run an in-process pool
        _install(self._value)
        return self

    def __exit__(self, *exc: object) -> None:
        _install(self._outer)


def process_pool(workers: int, shared: Any = None) -> ProcessPoolExecutor | _InProcess:
    """A pool of ``workers`` processes, or this process for ``workers`` ≤ 1.

    ``shared`` (large read-only input) is handed to every worker once — with fork, the
    default on Linux, without being copied or pickled at all — and read there with
    :func:`shared`, so jobs need carry only indices. Use as a context manager; ``map``
    keeps input order.
    """
    if workers <= 1:
        return _InProcess(shared)
    method = "fork" if "fork" in mp.get_all_start_methods() else "spawn"
    return ProcessPoolExecutor(workers, mp_context=mp.get_context(method),
                               initializer=_install, initargs=(shared,))


def default_workers() -> int:
    """The CPUs this process may use."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not Linux
        return max(1, os.cpu_count() or 1)


def row_workers(rows: int, min_rows: int) -> int:
    """Threads worth splitting ``rows`` rows over: torch's thread count, at most one per
    ``min_rows`` rows (fewer are one pass; 1 means no split)."""
    import torch

    return max(1, min(torch.get_num_threads(), rows // min_rows))


def row_blocks(rows: int, size: int) -> list[slice]:
    """Consecutive slices of at most ``size`` of ``rows`` rows (the last may be shorter)."""
    return [slice(lo, lo + size) for lo in range(0, rows, size)]


def thread_map(fn: Callable, chunks: list, workers: int) -> list:
    """``[fn(c) for c in chunks]``, the chunks spread over ``workers`` Python threads that
    run torch single-threaded (torch's and numpy's large operations release the GIL): on
    small tensors (64-d tokens, 16-d heads) this scales with the cores where torch's own
    intra-op threads do not. Each thread keeps the caller's grad and inference mode;
    torch's thread count is the caller's again afterwards. Not re-entrant."""
    import torch

    if workers <= 1 or len(chunks) <= 1:
        return [fn(c) for c in chunks]
    pool = _THREADS.get(workers)
    if pool is None:
        pool = _THREADS[workers] = ThreadPoolExecutor(workers, thread_name_prefix="kigras")
    grad, inference = torch.is_grad_enabled(), torch.is_inference_mode_enabled()
    threads = torch.get_num_threads()

    def run(chunk):
        torch.set_num_threads(1)
        with torch.inference_mode(inference), torch.set_grad_enabled(grad):
            return fn(chunk)

    try:
        return list(pool.map(run, chunks))
    finally:
        torch.set_num_threads(threads)


def beside_map(fn: Callable, chunks: list, foreground: Callable[[], Any]) -> tuple[list, Any]:
    """``([fn(c) for c in chunks], foreground())``: a worker thread maps ``fn`` over the
    chunks while this thread runs ``foreground``, then joins in on the chunks left — each
    thread on one torch thread. For two pieces of work that need each other only
    afterwards, one torch's (its operations release the GIL) and the other numpy on small
    arrays (which holds it, and gains little from a thread of its own); the shared chunks
    keep both cores busy however the two compare. One after the other, in this thread,
    where torch has a single thread. The worker keeps the caller's grad and inference
    mode; torch's thread count is the caller's again afterwards. An exception of either
    is raised once both have ended. Not re-entrant."""
    import torch

    threads = torch.get_num_threads()
    if threads <= 1 or len(chunks) <= 1:
        return [fn(c) for c in chunks], foreground()
    if not _BESIDE:
        _BESIDE.append(ThreadPoolExecutor(1, thread_name_prefix="kigras-beside"))
    grad, inference = torch.is_grad_enabled(), torch.is_inference_mode_enabled()
    parts: list = [None] * len(chunks)
    taken = iter(range(len(chunks)))  # next() on a shared iterator: one chunk per call
    lock = threading.Lock()

    def drain() -> None:
        while True:
            with lock:
                i = next(taken, None)
            if i is None:
                return
            parts[i] = fn(chunks[i])

    def run() -> None:
        torch.set_num_threads(1)
        with torch.inference_mode(inference), torch.set_grad_enabled(grad):
            drain()

    torch.set_num_threads(1)
    try:
        future = _BESIDE[0].submit(run)
        try:
            front = foreground()
            drain()
        finally:
            wait([future])
        future.result()
        return parts, front
    finally:
        torch.set_num_threads(threads)
