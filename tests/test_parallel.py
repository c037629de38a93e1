import pytest
import torch

from kigras_sumo.parallel import beside_map, thread_map


@pytest.fixture
def two_threads():
    before = torch.get_num_threads()
    torch.set_num_threads(2)
    yield
    torch.set_num_threads(before)


def test_beside_map_gives_the_chunks_in_order_and_the_foreground(two_threads):
    chunks = [torch.full((3,), float(i)) for i in range(9)]
    seen = []

    def fn(c):
        seen.append(torch.get_num_threads())
        return c * 2

    parts, front = beside_map(fn, chunks, lambda: "look")
    assert front == "look"
    assert [float(p[0]) for p in parts] == [2.0 * i for i in range(9)]
    assert set(seen) == {1}  # each thread on one torch thread …
    assert torch.get_num_threads() == 2  # … and the caller's count again afterwards
    assert [float(p[0]) for p in thread_map(fn, chunks, 2)] == [2.0 * i for i in range(9)]


def test_beside_map_keeps_inference_mode_in_its_worker(two_threads):
    with torch.inference_mode():
        parts, _ = beside_map(lambda c: torch.is_inference_mode_enabled(), [0, 1, 2, 3],
                              lambda: None)
    assert parts == [True] * 4


def test_beside_map_raises_once_both_have_ended(two_threads):
    done = []

    def fn(c):
        if c == 5:
            raise ValueError("chunk 5")
        return c

    with pytest.raises(ValueError, match="chunk 5"):
        beside_map(fn, list(range(8)), lambda: done.append("front"))
    assert done == ["front"]

    def bad_front():
        raise RuntimeError("front")

    with pytest.raises(RuntimeError, match="front"):
        beside_map(lambda c: done.append(c), list(range(4)), bad_front)
    assert sorted(x for x in done if x != "front") == [0, 1, 2, 3]  # the worker finished
    assert torch.get_num_threads() == 2


def test_beside_map_on_one_thread_runs_in_order():
    before = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        order = []
        parts, _ = beside_map(lambda c: order.append(c) or c, [0, 1, 2],
                              lambda: order.append("front"))
        assert parts == [0, 1, 2] and order == [0, 1, 2, "front"]
    finally:
        torch.set_num_threads(before)
