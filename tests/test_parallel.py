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


def _fresh(code: str, **env: str) -> str:
    """``code``'s output in a new interpreter, OMP_WAIT_POLICY as ``env`` says (unset
    where it does not)."""
    import os
    import subprocess
    import sys

    base = {k: v for k, v in os.environ.items() if k != "OMP_WAIT_POLICY"}
    return subprocess.run([sys.executable, "-c", code], env={**base, **env}, check=True,
                          capture_output=True, text=True).stdout.strip()


LOOK = ("import os; from kigras_sumo.parallel import sleeping_omp_threads as s; "
        "r = s(); print(r, os.environ.get('OMP_WAIT_POLICY'))")


def test_sleeping_omp_threads_sets_passive_before_torch():
    assert _fresh(LOOK) == "True PASSIVE"


def test_sleeping_omp_threads_keeps_the_users_policy():
    assert _fresh(LOOK, OMP_WAIT_POLICY="ACTIVE") == "False ACTIVE"
    assert _fresh(LOOK, OMP_WAIT_POLICY="passive") == "True passive"


def test_sleeping_omp_threads_is_too_late_once_torch_is_imported():
    assert _fresh("import torch; " + LOOK) == "False None"


def test_the_simulation_commands_set_it_and_training_does_not(tmp_path):
    code = ("import os, sys; from kigras_sumo.cli import main\n"
            "print(main(ARGS), os.environ.get('OMP_WAIT_POLICY'))")
    missing = str(tmp_path / "missing")
    run = _fresh(code.replace("ARGS", repr(["run", missing + ".sumocfg"])))
    assert run.splitlines()[-1] == "2 PASSIVE"  # past the parser: a one-line error, status 2
    train = _fresh(code.replace("ARGS", repr(["train", "--data", missing + ".npz", "--out",
                                              missing, "--config", missing + ".toml"])))
    assert train.splitlines()[-1] == "2 None"
