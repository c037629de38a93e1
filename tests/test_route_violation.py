"""Route keeping over a batch: blocks, the asked yaw rates, the open ends of the route."""

import numpy as np
import torch
from crowd import crowd

from kigras_sumo.actions import ActionVocab

VOCAB = ActionVocab()


def test_route_keeping_in_blocks_of_targets_equals_one_pass():
    from kigras_sumo.route_guard import ROW_BLOCK, route_violation

    ts = crowd(2 * ROW_BLOCK + 5, np.random.default_rng(1), 0.3)
    args = (VOCAB.yaw_rate_values, 1.6, 30.0, 1.5)
    blocks, whole = route_violation(ts, *args), route_violation(ts, *args, block=len(ts.map_mask))
    assert torch.equal(blocks[0], whole[0]) and torch.equal(blocks[1], whole[1])
    assert (whole[0] > 0).any() and (whole[0] == 0).any()  # some yaw rates leave the route


def test_route_keeping_of_the_asked_yaw_rates_is_theirs_of_all():
    """Asked for some yaw rates per target (those the fence leaves open), route keeping
    gives their violations to the bit as when asked for all, inf for the rest; off_route
    removes every yaw rate not asked and never all of those asked."""
    from kigras_sumo.route_guard import ROW_BLOCK, off_route, route_violation

    rng = np.random.default_rng(2)
    ts = crowd(2 * ROW_BLOCK + 5, rng, 0.3)
    args = (VOCAB.yaw_rate_values, 1.6, 30.0, 1.5)
    asked = rng.random((len(ts.map_mask), len(args[0]))) < 0.2
    asked[:, 31] |= ~asked.any(1)  # at least one each …
    asked[3] = False  # … but one target asked for none
    whole, some = route_violation(ts, *args), route_violation(ts, *args, asked=asked)
    assert torch.equal(some[0][torch.from_numpy(asked)], whole[0][torch.from_numpy(asked)])
    assert torch.isinf(some[0][torch.from_numpy(~asked)]).all() and torch.equal(some[1], whole[1])
    off = off_route(ts, *args, 0.5, asked=asked).numpy()
    rows = asked.any(1) & some[1].numpy()  # asked for some, with a route in the tokens
    assert rows.sum() > len(rows) // 2 and off[rows][~asked[rows]].all()
    assert not (off | ~asked)[rows].all(1).any()  # something asked is always left
    assert not off[3].any()  # asked for none: route keeping leaves the fence to decide


def _open_ends_over_all_pieces(ts):
    """Route keeping's open ends as first written: every piece's end against every route
    piece's start, (B, M, M) — the reference of the compacted form."""
    from kigras_sumo.types import MapType

    b, m, v, _ = ts.map_vectors.shape
    valid = ts.vector_mask
    route = ts.map_on_route & (ts.map_type == MapType.LANE_CENTRE) & valid[..., 0]
    n = np.maximum(valid.sum(-1), 1) - 1
    end = np.take_along_axis(ts.map_vectors, n[..., None, None], 2)[:, :, 0, 2:]
    start = np.where(route[..., None], ts.map_vectors[:, :, 0, :2], np.inf)
    dx = end[:, :, None, 0] - start[:, None, :, 0]
    dy = end[:, :, None, 1] - start[:, None, :, 1]
    continued = (dx * dx + dy * dy < 0.25).any(-1)
    last = np.zeros((b, m, v), bool)
    np.put_along_axis(last, n[..., None], (route & ~continued)[..., None], 2)
    return last.reshape(b, m * v)


def test_open_ends_from_the_route_pieces_alone_equal_those_over_all_pieces():
    from dataclasses import replace

    from kigras_sumo.route_guard import _open_pieces

    def _open_ends(ts):  # the pieces' open last vectors, spread over (B, M·V)
        b, m, v, _ = ts.map_vectors.shape
        opened, last = _open_pieces(ts)
        out = np.zeros((b, m, v), bool)
        np.put_along_axis(out, last[..., None], opened[..., None], 2)
        return out.reshape(b, m * v)

    rng = np.random.default_rng(2)
    ts = crowd(40, rng, 0.3)
    some = replace(ts, map_on_route=ts.map_on_route & (rng.random(ts.map_on_route.shape) < 0.6))
    for case in (ts, some):
        found = _open_ends(case)
        np.testing.assert_array_equal(found, _open_ends_over_all_pieces(case))
        assert found.any()  # the lanes known stop somewhere
    assert (_open_ends(some) & ~_open_ends(ts)).any()  # a piece left off the route opens one
