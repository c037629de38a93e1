"""The model in a process of its own, and the controller's model a round ahead."""

import numpy as np
import pytest
import torch

from kigras_sumo.kvcache import TemporalCache
from kigras_sumo.model import KigrasModel, ModelConfig
from kigras_sumo.model_worker import ModelWorker, WorkerError
from kigras_sumo.rollout import token_batch
from kigras_sumo.sumo.ahead import AheadModel, HereModel, SplitView, moved_on
from kigras_sumo.tokens import TokenSet, WorldState

NO_RESETS = np.zeros(0, np.int64)


def tiny_model() -> KigrasModel:
    torch.manual_seed(0)
    return KigrasModel(ModelConfig(d_model=16, heads=2, fusion_layers=1, temporal_layers=1,
                                   max_steps=6)).eval()


def random_tokens(b: int, seed: int, ka: int = 5, m: int = 7, v: int = 3) -> TokenSet:
    r = np.random.default_rng(seed)
    f = lambda *s: r.standard_normal(s).astype(np.float32)  # noqa: E731
    i = lambda hi, *s, dt=np.int8: r.integers(0, hi, s).astype(dt)  # noqa: E731
    mask = np.ones((b, ka), bool)
    mask[:, 3:] = r.random((b, ka - 3)) < 0.5
    return TokenSet(agent_vectors=f(b, ka, 4, 4), agent_velocity=f(b, ka, 2),
                    agent_type=i(3, b, ka), agent_mask=mask,
                    agent_index=i(50, b, ka, dt=np.int32), map_vectors=f(b, m, v, 4),
                    vector_mask=np.ones((b, m, v), bool), map_type=i(5, b, m),
                    map_signal=i(5, b, m), map_on_route=i(2, b, m).astype(bool),
                    map_mask=np.ones((b, m), bool), map_index=i(30, b, m, dt=np.int32))


def here_logits(model, cache, ts, prev, slots) -> torch.Tensor:
    with torch.inference_mode():
        batch = token_batch(ts, torch.as_tensor(prev))
        return cache.step(model, model.encode(batch)[:, 0], torch.as_tensor(slots))


@pytest.fixture
def worker():
    w = ModelWorker(tiny_model(), capacity=8)
    yield w
    w.close()


def test_the_workers_logits_are_this_processs_bit_for_bit_step_after_step(worker):
    model = tiny_model()
    cache = TemporalCache(model, 8)
    slots = np.array([3, 0, 5])
    for k in range(4):  # the worker's KV cache fills as this one does
        ts, prev = random_tokens(3, k), np.array([7, 100, model.cfg.start_token])
        worker.submit(ts, prev, slots)
        assert torch.equal(worker.collect(), here_logits(model, cache, ts, prev, slots))
    cache.reset(torch.tensor([0]))  # a new vehicle in slot 0
    ts = random_tokens(3, 9)
    worker.submit(ts, prev, slots, resets=np.array([0]))
    assert torch.equal(worker.collect(), here_logits(model, cache, ts, prev, slots))


def test_a_job_of_token_inputs_gives_the_logits_of_the_tokens_built_here():
    from test_tokens import _grid_map, _world

    from kigras_sumo.model_worker import TokenInputs
    from kigras_sumo.tokens import StaticMap, build_tokens

    rng = np.random.default_rng(4)
    world, static = _world(rng), StaticMap.build(_grid_map())
    rows = np.nonzero(world.valid)[0][:6]
    signals = rng.integers(0, 5, static.num_lanes).astype(np.int8)
    worker = ModelWorker(tiny_model(), capacity=8, static=static)
    try:
        for route in (rng.random((6, static.num_lanes)) > 0.5, None):
            slots, prev = np.arange(6), np.arange(6) + 3
            worker.submit(build_tokens(world, rows, static, signals, route), prev, slots,
                          resets=slots)
            worker.submit(TokenInputs(world, rows, signals, route), prev, slots, resets=slots)
            assert torch.equal(worker.collect(), worker.collect())
    finally:
        worker.close()


def test_the_worker_runs_this_code_whatever_package_its_working_directory_holds(
        tmp_path, monkeypatch):
    """A run from another checkout's folder: ``python -m`` in the child would import that
    checkout's kigras_sumo, and its jobs would not be this code's."""
    other = tmp_path / "kigras_sumo"
    other.mkdir()
    (other / "__init__.py").write_text("raise ImportError('the other checkout')\n")
    monkeypatch.chdir(tmp_path)
    model, ts = tiny_model(), random_tokens(2, 0)
    worker = ModelWorker(model, capacity=4)
    try:
        worker.submit(ts, np.array([1, 2]), np.array([0, 1]))
        want = here_logits(model, TemporalCache(model, 4), ts, np.array([1, 2]), np.arange(2))
        assert torch.equal(worker.collect(), want)
    finally:
        worker.close()


def test_jobs_are_answered_in_order_and_a_failed_job_leaves_the_worker_running(worker):
    a, b = random_tokens(2, 1), random_tokens(1, 2)
    worker.submit(a, np.array([1, 2]), np.array([0, 1]))
    worker.submit(b, np.array([3]), np.array([99]))  # no such slot: the job fails
    worker.submit(b, np.array([3]), np.array([2]))
    assert worker.collect().shape == (2, 3969)
    with pytest.raises(WorkerError, match="failed a job"):
        worker.collect()
    assert worker.collect().shape == (1, 3969) and worker.alive
    assert set(worker.busy_s) == {"logits", "failed"} and worker.busy_s["logits"] > 0


def test_a_job_sent_while_the_last_answer_is_on_its_way_does_not_lock_both_processes(worker):
    """Sending a large job while the worker writes a large answer nobody reads yet: each
    would block writing to the other, were the answers not sent by a thread of their own."""
    import threading
    import time

    big = random_tokens(2000, 3, ka=9, m=12, v=5)  # 2.5 MB of tokens, 32 MB of logits
    slots, prev = np.arange(2000) % 8, np.ones(2000, np.int64)
    done = []

    def both():
        worker.submit(big, prev, slots)
        time.sleep(1.0)  # the answer is being written, and waits for a reader
        worker.submit(big, prev, slots)
        done.extend(worker.collect().shape for _ in range(2))

    thread = threading.Thread(target=both, daemon=True)
    thread.start()
    thread.join(60)
    assert done == [(2000, 3969)] * 2


def test_a_worker_that_died_is_reported_not_waited_for(worker):
    worker._proc.kill()
    worker._proc.wait()
    with pytest.raises(WorkerError, match="gone"):
        worker.submit(random_tokens(1, 0), np.array([1]), np.array([0]))
        worker.collect()


def test_moved_on_is_constant_velocity():
    w = WorldState(np.array([[0.0, 0.0], [10.0, 5.0]]), np.array([0.0, np.pi / 2]),
                   np.array([4.0, 2.0]), np.ones(2), np.ones(2), np.zeros(2, np.int8),
                   np.ones(2, bool))
    m = moved_on(w, 0.5)
    np.testing.assert_allclose(m.xy, [[2.0, 0.0], [10.0, 6.0]], atol=1e-12)
    assert np.array_equal(m.yaw, w.yaw) and np.array_equal(m.speed, w.speed)


def test_the_next_world_puts_the_driven_where_their_actions_take_them():
    from kigras_sumo.sumo.ahead import next_world

    w = WorldState(np.array([[0.0, 0.0], [10.0, 5.0]]), np.zeros(2), np.array([10.0, 2.0]),
                   np.ones(2), np.ones(2), np.zeros(2, np.int8), np.ones(2, bool))
    n = next_world(w, np.array([0]), np.array([[0.0, 0.0, 0.0, 10.0]]), np.array([[2.0, 0.0]]))
    np.testing.assert_allclose(n.xy, [[5.25, 0.0], [11.0, 5.0]], atol=1e-9)  # v·t + a·t²/2
    np.testing.assert_allclose(n.speed, [11.0, 2.0])


def test_a_round_ahead_gives_the_logits_of_the_instant_where_the_prediction_was_right():
    """The job ahead holds the next instant's tokens: the logits are those of deciding
    then — with a vehicle taken over in between (a job of its own, its slot reset first),
    and one released whose slot another takes."""
    here, ahead = HereModel(tiny_model(), 8), AheadModel(tiny_model(), 8)
    t0, t1, t2 = random_tokens(2, 0), random_tokens(3, 1), random_tokens(3, 2)
    p0, p1, p2 = torch.tensor([1, 2]), torch.tensor([3, 4, 5]), torch.tensor([6, 7, 8])
    beside = lambda view: "beside"  # noqa: E731
    try:
        for d in (here, ahead):
            d.reset(0), d.reset(1)
        want = [here.logits(["a", "b"], t0, p0, torch.tensor([0, 1]))[0]]
        got = [ahead.logits(["a", "b"], t0, p0, torch.tensor([0, 1]), beside)]
        ahead.ahead(["a", "b"], torch.tensor([0, 1]), p1[:2], lambda: t1.rows([0, 1]))
        for d in (here, ahead):
            d.reset(2)  # "c" taken over
        want.append(here.logits(["a", "b", "c"], t1, p1, torch.tensor([0, 1, 2]))[0])
        got.append(ahead.logits(["a", "b", "c"], t1, p1, torch.tensor([0, 1, 2]), beside))
        ahead.ahead(["a", "b", "c"], torch.tensor([0, 1, 2]), p2, lambda: t2)
        for d in (here, ahead):
            d.reset(1)  # "b" released, "d" takes its slot
        want.append(here.logits(["a", "d", "c"], t2, p2, torch.tensor([0, 1, 2]))[0])
        got.append(ahead.logits(["a", "d", "c"], t2, p2, torch.tensor([0, 1, 2]), beside))
        assert all(extra == "beside" for _, extra in got) and ahead.failure is None
        for (g, _), w in zip(got, want, strict=True):
            torch.testing.assert_close(g, w, rtol=0, atol=1e-5)
    finally:
        ahead.close()


def test_a_worker_that_dies_mid_run_hands_the_decisions_to_this_process():
    ahead = AheadModel(tiny_model(), 8)
    ts, prev, slots = random_tokens(2, 0), torch.tensor([1, 2]), torch.tensor([0, 1])
    ahead.logits(["a", "b"], ts, prev, slots)
    ahead.ahead(["a", "b"], slots, prev, lambda: ts)
    ahead.worker._proc.kill()
    for _ in range(3):  # the job ahead may have been answered before the kill
        logits, _ = ahead.logits(["a", "b"], ts, prev, slots)
        ahead.ahead(["a", "b"], slots, prev, lambda: ts)
    assert ahead.failure and "gone" in ahead.failure and ahead.worker is None
    assert logits.shape == (2, 3969) and torch.isfinite(logits).all()


def _road_tokens(n: int, seed: int):
    """Tokens of ``n`` cars, all targets, on the three-lane road of the car-following scenes,
    and SUMO-like leaders and carriageway fences for them."""
    from kigras_sumo.data.carfollowing import FollowingPair, pair_scene
    from kigras_sumo.tokens import StaticMap, build_tokens
    from kigras_sumo.types import AgentType

    r = np.random.default_rng(seed)
    scene = pair_scene(FollowingPair("p", np.zeros(3), np.zeros(3), np.full(3, 500.0),
                                     np.zeros(3), 4.5, 1.8, 4.5, 1.8))
    xy = np.column_stack([r.uniform(0, 300, n), r.choice([-3.7, 0.0, 3.7], n)
                          + r.normal(0, 0.3, n)])
    world = WorldState(xy, r.normal(0, 0.05, n), r.uniform(0, 25, n), np.full(n, 4.5),
                       np.full(n, 1.8), np.full(n, AgentType.VEHICLE, np.int8), np.ones(n, bool))
    ts = build_tokens(world, np.arange(n), StaticMap.build(scene.roadmap), scene.signals[:, 0],
                      np.ones((n, 3), bool))
    leaders = (r.uniform(5, 200, n), r.uniform(0, 20, n))
    fence = (r.uniform(0.1, 3, n), r.uniform(0.1, 3, n), r.normal(0, 0.05, n), np.zeros(n))
    return ts, leaders, fence


def test_the_guards_first_look_shared_with_the_worker_is_the_look_of_one_pass(monkeypatch):
    import kigras_sumo.sumo.ahead as ahead_module
    from kigras_sumo.actions import ActionVocab
    from kigras_sumo.guard import GuardConfig
    from kigras_sumo.joint_guard import first_look

    monkeypatch.setattr(ahead_module, "LOOK_SPLIT_ROWS", 4)
    ts, leaders, fence = _road_tokens(30, 5)
    cfg, vocab = GuardConfig(), ActionVocab()
    ahead = AheadModel(tiny_model(), 8)
    try:
        for lead, fen in ((leaders, fence), (None, None)):
            want = first_look(ts, cfg, vocab, lead, fen)
            seen, got = ahead.first_look(first_look, SplitView(30, lambda: ts, None), cfg,
                                         vocab, lead, fen)
            assert seen is ts
            assert torch.equal(got.unsafe, want.unsafe) and got.unsafe.any()
            assert torch.equal(got.own.hard, want.own.hard)
            np.testing.assert_array_equal(got.own.curve, want.own.curve)
        assert ahead.failure is None and not ahead._early
    finally:
        ahead.close()


def _grid_inputs(seed: int, n: int = 6):
    """Token inputs of ``n`` targets on the token tests' grid map, and the static map."""
    from test_tokens import _grid_map, _world

    from kigras_sumo.model_worker import TokenInputs
    from kigras_sumo.tokens import StaticMap

    rng = np.random.default_rng(seed)
    world, static = _world(rng), StaticMap.build(_grid_map())
    rows = np.nonzero(world.valid)[0][:n]
    signals = rng.integers(0, 5, static.num_lanes).astype(np.int8)
    return TokenInputs(world, rows, signals, rng.random((n, static.num_lanes)) > 0.5), static


def _same_tokens(a: TokenSet, b: TokenSet) -> bool:
    from dataclasses import fields

    return all(np.array_equal(getattr(a, f.name), getattr(b, f.name)) for f in fields(TokenSet))


def test_the_guards_view_built_in_the_worker_is_the_view_built_here_and_its_rows_kept():
    from kigras_sumo.actions import ActionVocab
    from kigras_sumo.guard import GuardConfig
    from kigras_sumo.joint_guard import first_look

    inputs, static = _grid_inputs(6)
    here = HereModel(tiny_model(), 8, static, view_m=60.0)
    want = here.view_of(inputs, here.tokens(inputs))
    assert want.agent_mask.shape[1] > here.tokens(inputs).agent_mask.shape[1]  # far boxes
    worker = ModelWorker(tiny_model(), capacity=8, static=static)
    try:
        worker.submit_view(inputs, 60.0)
        got = worker.collect()
        assert _same_tokens(got, want)
        cfg, rows = GuardConfig(), slice(2, None)
        worker.submit_look(rows, cfg, None, None)  # the rows of the view it keeps …
        worker.submit_look(got.rows(rows), cfg, None, None)  # … and the same rows sent
        a, b = worker.collect(), worker.collect()
        assert torch.equal(a.unsafe, b.unsafe)
        assert torch.equal(a.unsafe, first_look(want.rows(rows), cfg, ActionVocab()).unsafe)
    finally:
        worker.close()


def test_a_round_ahead_of_token_inputs_decides_as_here_and_survives_a_failing_look(
        monkeypatch):
    """Inputs, not tokens: the newcomers' tokens and part of the guard's view are built
    in the worker, which looks at its rows of the view itself; a guard that fails in one
    decision leaves none of its answers for the next."""
    import kigras_sumo.sumo.ahead as ahead_module
    from kigras_sumo.actions import ActionVocab
    from kigras_sumo.guard import GuardConfig
    from kigras_sumo.joint_guard import first_look

    monkeypatch.setattr(ahead_module, "LOOK_SPLIT_ROWS", 4)
    inputs, static = _grid_inputs(7)
    cfg, vocab = GuardConfig(), ActionVocab()
    guard = lambda d: lambda view: d.first_look(first_look, view, cfg, vocab, None, None)  # noqa: E731
    vids, slots, prev = list("abcdef"), torch.arange(6), torch.arange(6) + 3
    here = HereModel(tiny_model(), 8, static, view_m=60.0)
    ahead = AheadModel(tiny_model(), 8, static, view_m=60.0)

    def failing(view):
        view.mine()
        raise RuntimeError("a guard's bug")

    try:
        for d in (here, ahead):
            for k in range(6):
                d.reset(k)
        want, (seen, look) = here.logits(vids, inputs, prev, slots, guard(here))
        with pytest.raises(RuntimeError, match="bug"):
            ahead.logits(vids, inputs, prev, slots, failing)
        assert not ahead._early and not ahead._kinds and ahead.failure is None
        ahead.close()
        ahead = AheadModel(tiny_model(), 8, static, view_m=60.0)
        for k in range(6):
            ahead.reset(k)
        got, (view, shared) = ahead.logits(vids, inputs, prev, slots, guard(ahead))
        assert _same_tokens(view, seen) and torch.equal(shared.unsafe, look.unsafe)
        assert torch.equal(shared.own.hard, look.own.hard) and ahead._sent == 3  # view, now, look
        torch.testing.assert_close(got, want, rtol=0, atol=1e-5)
    finally:
        ahead.close()


def test_a_worker_that_cannot_start_leaves_the_decisions_to_this_process(monkeypatch):
    import kigras_sumo.sumo.ahead as ahead_module

    def no_process(*args, **kwargs):
        raise OSError("no processes left")

    monkeypatch.setattr(ahead_module, "ModelWorker", no_process)
    ahead = AheadModel(tiny_model(), 8)
    ts, prev, slots = random_tokens(2, 0), torch.tensor([1, 2]), torch.tensor([0, 1])
    logits, _ = ahead.logits(["a", "b"], ts, prev, slots)
    assert "did not start" in ahead.failure and logits.shape == (2, 3969)
