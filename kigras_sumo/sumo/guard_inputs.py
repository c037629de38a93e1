"""What the guard learns from SUMO beyond the tokens: leaders along the lanes, the lines
to stop at (red lights, give way, lanes that do not lead on) and the carriageway's edges.

(The seventeenth session's *blind side* — the fence at the lane line where a SUMO car
closing behind in the next lane could not see a learned car reaching over it — made one
freeway hour 56 collisions against 1–4 and is gone: SUMO's followers now see such a car,
:mod:`kigras_sumo.sumo.shadow`.)"""

from __future__ import annotations

import numpy as np

from kigras_sumo.sumo.right_of_way import approaches, learned_give_way
from kigras_sumo.sumo.world import lane_end, lane_leaders, lateral_room, line_room, speed_lookup


def sumo_leaders(sim, vids: list[str], world, index: dict[str, int], route_steps: list | None,
                 decel: float, caches: tuple[dict, dict], lefthand: bool = False,
                 no_foe_logic: frozenset[str] = frozenset()) -> tuple[np.ndarray, np.ndarray]:
    """Gap (m) and speed (m/s) of what each of ``vids`` must stop for beyond its tokens:
    its SUMO lane leader, red lights, give-way lines (for SUMO's foes and, by the links,
    for learned ones) and — ``route_steps`` given (each vehicle's current and next route
    edge) — the end of a lane that does not lead on along its route: SUMO's drivers
    wait there. ``caches``: junction links and lane → next edges, kept by the caller;
    ``lefthand``, ``no_foe_logic``: the network's (:func:`world.lane_leaders`)."""
    links, leads_to = caches
    give = learned_give_way(sim, approaches(sim, vids, speed_lookup(world, index), links),
                            links)
    for v, step in zip(vids, route_steps or (), strict=False):
        end = lane_end(sim, v, step, leads_to)
        if end < give.get(v, np.inf):
            give[v] = end
    return lane_leaders(sim, vids, world, index, decel=decel, give_way=give, lefthand=lefthand,
                        no_foe_logic=no_foe_logic)


def carriageway_fence(sim, vids: list[str], widths: list[float], cache: dict,
                      lefthand: bool = False, route_steps: list | None = None,
                      leads_to: dict | None = None) -> tuple[np.ndarray, ...]:
    """(room left, room right, heading to the lane, lane curvature, room to the lane's
    left line, to its right line), (B,) each in m, m, rad, 1/m, m, m, of the boxes of
    ``vids`` (``widths`` m) to their carriageway's edges and their lane's lines (inf
    where unknown); ``cache``: kept by the caller (:func:`world.lateral_room`).
    ``route_steps`` (each vehicle's current and next route edge) and ``leads_to`` (the
    caller's cache of :func:`world.lane_end`): a car whose lane does not lead on must
    change lanes — no line room (inf) for it (:mod:`kigras_sumo.lane_line`)."""
    rows = []
    for k, (v, width) in enumerate(zip(vids, widths, strict=True)):
        try:
            lane = sim.vehicle.getLaneID(v)
            lines = line_room(sim, v, width, lane)
            if (route_steps is not None
                    and lane_end(sim, v, route_steps[k], leads_to, lane) < np.inf):
                lines = (np.inf, np.inf)
            rows.append((*lateral_room(sim, v, width, cache, lefthand, lane), *lines))
        except Exception:  # noqa: BLE001 - no fence known for this one
            rows.append((np.inf, np.inf, 0.0, 0.0, np.inf, np.inf))
    return tuple(np.array(c, dtype=np.float64).reshape(len(vids)) for c in zip(*rows, strict=True))
