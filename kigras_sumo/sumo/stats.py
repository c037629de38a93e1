"""What a run with learned drivers did: collisions, teleports, distance, route completion, trips.

Two collision counts: SUMO's own (``simulation.getCollisions``, which checks vehicles along
lanes and at junctions, so a moved vehicle overlapping a neighbour in the next lane goes
unseen) and ours — any pair of boxes with rounded corners (the Sim Agents rule, as in the
evaluation) at negative distance with at least one driven vehicle. A pair counts once, at
the step it starts to overlap.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from scipy.spatial import cKDTree

from kigras_sumo.metrics.features import rounded_box_distance
from kigras_sumo.tokens import WorldState

REACH_M = 20.0  # two boxes farther apart than this (centre to centre) cannot touch


def overlapping_pairs(world: WorldState, rows: np.ndarray) -> list[tuple[int, int]]:
    """Pairs (i, j), i < j, of agents of ``world`` whose rounded boxes overlap, with i or j
    in ``rows`` (the driven ones)."""
    if len(rows) == 0 or len(world.xy) < 2:
        return []
    tree = cKDTree(world.xy)
    cand = {(min(i, j), max(i, j)) for i, near in zip(rows, tree.query_ball_point(
        world.xy[rows], REACH_M), strict=True) for j in near if j != i}
    if not cand:
        return []
    a, b = np.array(sorted(cand)).T
    d = rounded_box_distance(world.xy[a], world.yaw[a], world.length[a], world.width[a],
                             world.xy[b], world.yaw[b], world.length[b], world.width[b])
    return [(int(i), int(j)) for i, j in zip(a[d < 0], b[d < 0], strict=True)]


def driven_overlaps(ctl, now: float) -> set[frozenset] | None:
    """The pairs of ids whose boxes overlap with a driven car among them, from the
    controller ``ctl``'s world read at ``now`` (s) — None unless that world is fresh: it is
    read at decision instants only (every 0.5 s)."""
    live = ctl.live
    if live is None or not ctl.driven or ctl.live_time != now:
        return None
    index = {v: i for i, v in enumerate(live.ids)}
    rows = np.array([index[v] for v in ctl.driven if v in index], dtype=np.int64)
    return {frozenset((live.ids[i], live.ids[j])) for i, j in overlapping_pairs(live.world, rows)}


def new_collisions(sim, overlapping: set) -> tuple[dict[frozenset, object], set]:
    """The colliding pairs SUMO lists now that were not overlapping at the last step, each
    with SUMO's record of it, and the pairs overlapping now (pass them back next step): a
    collision counts once."""
    now = {frozenset((c.collider, c.victim)): c for c in sim.simulation.getCollisions()}
    return {p: c for p, c in now.items() if p not in overlapping}, set(now)


def who(ctl, vid: str) -> str:
    """L: driven by the model; H: a selected car SUMO drives through a junction; S: SUMO's."""
    return "L" if vid in ctl.driven else "H" if vid in ctl.paused else "S"


def collision_event(sim, c, ctl) -> dict:
    """One SUMO collision ``c`` of the step just made, as the summary lists it: time (s),
    SUMO's type ("collision": on a lane, "junction", …), lane and position on it (m), both
    ids, who drove each (:func:`who`), their speeds (m/s) and their places (:func:`place`)
    — a SUMO car on one lane that ran into a learned one placed on the next, 1.2 m off
    its centre, is the one SUMO's missing shadow lane lets through (sumo/shadow.py)."""
    return {"t": round(sim.simulation.getTime(), 2), "type": c.type, "lane": c.lane,
            "pos": round(c.pos, 1), "collider": c.collider, "victim": c.victim,
            "collider_is": who(ctl, c.collider), "victim_is": who(ctl, c.victim),
            "collider_speed": round(c.colliderSpeed, 2), "victim_speed": round(c.victimSpeed, 2),
            "collider_place": place(sim, c.collider), "victim_place": place(sim, c.victim)}


def place(sim, vid: str) -> list | None:
    """A vehicle's SUMO lane and lateral place on it (m, + left of its centre line); None
    for a person or a vehicle SUMO no longer has."""
    try:
        return [sim.vehicle.getLaneID(vid), round(sim.vehicle.getLateralLanePosition(vid), 2)]
    except Exception:  # noqa: BLE001 - libsumo and traci raise different types
        return None


def kind_of(event: dict) -> str:
    """A collision's kind, "type:collider->victim" (:func:`collision_event`; e.g.
    "collision:L->S": a learned car ran into a SUMO car on a lane)."""
    return f"{event['type']}:{event['collider_is']}->{event['victim_is']}"


def collision_kinds(events: list[dict]) -> dict[str, int]:
    """How many of ``events`` (:func:`collision_event`) of each kind (:func:`kind_of`),
    most first."""
    return dict(Counter(kind_of(e) for e in events).most_common())


@dataclass
class RunStats:
    """Running totals of a run, updated after every SUMO step by :meth:`update`."""

    collisions_all: int = 0
    collisions_driven: int = 0
    collisions_handed: int = 0  # … of selected vehicles SUMO drove through a junction then
    overlaps_driven: int = 0
    teleports: int = 0
    driven_distance_m: float = 0.0
    driven_time_s: float = 0.0
    handed_distance_m: float = 0.0  # selected vehicles SUMO drove through junctions
    events: list = field(default_factory=list)  # collision_event of each with a selected car
    _sumo_pairs: set = field(default_factory=set, repr=False)
    _own_pairs: set = field(default_factory=set, repr=False)

    def update(self, sim, ctl) -> None:
        """Account the step SUMO just made (``ctl`` the KigrasController)."""
        new, self._sumo_pairs = new_collisions(sim, self._sumo_pairs)
        self.collisions_all += len(new)
        driven = [any(v in ctl.driven for v in pair) for pair in new]
        self.collisions_driven += sum(driven)
        handed = [not d and any(v in ctl.paused for v in pair)
                  for d, pair in zip(driven, new, strict=True)]
        self.collisions_handed += sum(handed)
        self.events += [collision_event(sim, c, ctl)
                        for c, d, h in zip(new.values(), driven, handed, strict=True) if d or h]
        own = driven_overlaps(ctl, sim.simulation.getTime())
        if own is not None:
            self.overlaps_driven += len(own - self._own_pairs)
            self._own_pairs = own
        self.teleports += sim.simulation.getStartingTeleportNumber()
        dt = sim.simulation.getDeltaT()
        self.driven_distance_m += sum(car.state[3] for car in ctl.driven.values()) * dt
        self.driven_time_s += len(ctl.driven) * dt
        self.handed_distance_m += sum(sim.vehicle.getSpeed(v) for v in ctl.paused) * dt

    def summary(self, releases: dict[str, int]) -> dict:
        """The totals, per 1,000 driven vehicle-km, and the route completion of releases."""
        km = self.driven_distance_m / 1000.0
        done = {k: v for k, v in releases.items() if k != "detach"}  # detach: run ended
        finished = sum(done.values())
        per_km = (lambda n: 1000.0 * n / km if km > 0 else None)  # noqa: E731
        return {"collisions_all": self.collisions_all,
                "collisions_driven": self.collisions_driven,
                "collisions_handed": self.collisions_handed,
                "overlaps_driven": self.overlaps_driven,
                "collisions_driven_per_1000_km": per_km(self.collisions_driven),
                "overlaps_driven_per_1000_km": per_km(self.overlaps_driven),
                "teleports": self.teleports,
                "driven_distance_km": km, "driven_time_s": self.driven_time_s,
                "handed_distance_km": self.handed_distance_m / 1000.0,
                "model_distance_share": (self.driven_distance_m / total
                                         if (total := self.driven_distance_m
                                             + self.handed_distance_m) > 0 else None),
                "driven_mean_speed_mps": (self.driven_distance_m / self.driven_time_s
                                          if self.driven_time_s > 0 else None),
                "releases_finished": finished,
                "route_completion": releases.get("route_end", 0) / finished if finished else None,
                "offroad_release_rate": (releases.get("offroad", 0) + releases.get("lost_lane", 0))
                / finished if finished else None,
                "collision_events": self.events}


def trip_summary(tripinfo: Path, driven: set[str] | dict[str, float]) -> dict:
    """Trips of ``tripinfo.xml`` (SUMO's output) split into vehicles ever driven by the
    model and the others: count, mean duration (s), mean speed (m/s), mean time loss (s).
    ``driven``: their ids, or their ids → route lengths (m): SUMO's ``routeLength`` of a
    vehicle moved by moveToXY is no distance (measured on the freeway: 12 km for a 2.2 km
    route, a mean speed of 134 m/s), so a known length replaces it."""
    lengths = driven if isinstance(driven, dict) else {}
    groups: dict[str, list[tuple[float, float, float]]] = {"driven": [], "sumo": []}
    if not tripinfo.is_file():
        return {}
    for _, el in ET.iterparse(tripinfo):
        if el.tag != "tripinfo":
            continue
        dur, length = float(el.get("duration", 0)), float(el.get("routeLength", 0))
        length = lengths.get(el.get("id"), length)
        groups["driven" if el.get("id") in driven else "sumo"].append(
            (dur, length / dur if dur > 0 else 0.0, float(el.get("timeLoss", 0))))
        el.clear()
    out = {}
    for name, rows in groups.items():
        a = np.array(rows).reshape(-1, 3)
        out[name] = {"trips": len(a), **({} if not len(a) else {
            "mean_duration_s": float(a[:, 0].mean()), "mean_speed_mps": float(a[:, 1].mean()),
            "mean_time_loss_s": float(a[:, 2].mean())})}
    return out
