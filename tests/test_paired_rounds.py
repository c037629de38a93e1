"""tools/paired_rounds.py: the pairs' ratios, the reference chunk order."""

import sys
from pathlib import Path

import pytest
import torch
from test_model import random_batch

from kigras_sumo.model import KigrasModel, ModelConfig

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tools"))
from paired_rounds import _by_agents, choose, summarise  # noqa: E402


def test_pairs_are_neighbouring_rounds_and_the_first_is_left_out():
    # the machine slows 2× halfway: each pair sees the same speed, its ratio stays 0.8
    seq = [9.0, 1.0, 1.0, 2.0, 2.0]
    times = {"sequential": {"decide": seq, "round": seq, "faults": [50, 3, 5, 4, 9]},
             "beside": {"decide": [0.1, 0.8, 0.8, 1.6, 1.6], "round": [0.1, 0.8, 0.8, 1.6],
                        "faults": [7, 1, 2, 3]}}
    out = summarise(times)
    assert out["page_faults_per_round_median"] == {"sequential": 4.5, "beside": 2.0}
    assert out["decide"]["beside_over_sequential"] == pytest.approx(0.8)
    assert out["decide"]["pairs"] == 4 and out["round"]["pairs"] == 3
    assert out["decide"]["sequential_ms_median"] == pytest.approx(1500.0)


def test_the_chunk_orders_it_pairs_give_the_same_scene_tokens():
    torch.manual_seed(0)
    model = KigrasModel(ModelConfig(d_model=16, heads=2, fusion_layers=2, temporal_layers=1))
    model.INFERENCE_CHUNK = 2
    b = random_batch(9, 1)
    with torch.no_grad():
        whole = model.fuse(b)
        for chunks, join in (_by_agents(model, b, 2), model.encode_chunks(b, 2)):
            assert len(chunks) == 5
            torch.testing.assert_close(join([model.fuse(c) for c in chunks]), whole,
                                       atol=1e-6, rtol=1e-6)


def test_the_worker_share_pairs_switch_the_module_setting_they_name():
    import kigras_sumo.sumo.ahead as ahead

    shares = {"share_a": 0.3, "share_b": 0.6}
    try:
        choose(None, "look_share", "share_b", shares)
        assert ahead.LOOK_SHARE == 0.6
        choose(None, "view_split", "here")
        assert ahead.VIEW_SPLIT is False
        choose(None, "view_split", "split")
        assert ahead.VIEW_SPLIT is True
    finally:
        ahead.LOOK_SHARE, ahead.VIEW_SPLIT = 0.45, True


def test_the_thread_pairs_set_this_process_threads_and_pick_the_worker_they_name():
    import torch

    threads = torch.get_num_threads()
    try:
        choose(None, "main_threads", "one")
        assert torch.get_num_threads() == 1
        choose(None, "main_threads", "two")
        assert torch.get_num_threads() == 2
    finally:
        torch.set_num_threads(threads)

    class Controller:
        decider = None
    ctl, workers = Controller(), {"one": object(), "two": object()}
    choose(ctl, "worker_threads", "two", workers)
    assert ctl.decider is workers["two"]
