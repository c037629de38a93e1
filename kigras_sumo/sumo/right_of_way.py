"""Right of way among learned vehicles at junctions (the guard's give-way lines).

SUMO's ``getJunctionFoes`` reports the foes SUMO knows to be approaching a junction, and
a vehicle moved by ``moveToXY`` registers no approach: learned foes are invisible to it
until they are inside the junction (measured, 2026-12-13: a learned left-turner on 'g'
turned into an oncoming learned car on 'G' that ``getJunctionFoes`` never listed; the two
then stood locked for two minutes). So among learned vehicles the rule is read from the
links themselves: a vehicle whose next link must yield (lower-case state) stops at the
end of its lane while a learned vehicle on a link with the right of way whose internal
lanes cross its own (``lane.getInternalFoes``) would reach the junction before it has
cleared it (+ ``GIVE_WAY_MARGIN_S``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

MAJOR = "GMO"  # link states with the right of way (green, major, signal off)
MINOR = "gmsow="  # … and those that must give way; any other state is a stop
GIVE_WAY_MARGIN_S = 1.5  # a foe this much later than our clearing the junction is no foe
FOE_START = 2.0  # m/s: a standing foe counts as one about to go (its light just turned)
CLEAR_SPEED = 3.0  # m/s: the least speed assumed for crossing


@dataclass(frozen=True)
class Approach:
    """A vehicle before a junction: the internal lanes of its connection, their length
    (m), its distance to the junction (m), its speed (m/s) and whether it has the right
    of way."""

    internal: tuple[str, ...]
    length: float
    dist: float
    speed: float
    major: bool


def internal_chain(sim, via: str, cache: dict) -> tuple[tuple[str, ...], float]:
    """The internal lanes from ``via`` on to the next normal lane, and their length (m)."""
    if via not in cache:
        chain, lane = [], via
        while lane.startswith(":") and len(chain) < 4:
            chain.append(lane)
            nxt = sim.lane.getLinks(lane)  # (to lane, …, via internal lane, …) as getNextLinks
            lane = nxt[0][4] if nxt else ""
        cache[via] = (tuple(chain), float(sum(sim.lane.getLength(x) for x in chain)))
    return cache[via]


def approaches(sim, vids: list[str], speed: dict[str, float], cache: dict
               ) -> dict[str, Approach]:
    """The approach of every vehicle of ``vids`` that is on a normal lane with a link ahead
    that it may use (major or minor)."""
    out = {}
    for v in vids:
        lane = sim.vehicle.getLaneID(v)
        links = sim.vehicle.getNextLinks(v) if lane and not lane.startswith(":") else ()
        if not links or links[0][5] not in MAJOR + MINOR or not links[0][4]:
            continue
        chain, length = internal_chain(sim, links[0][4], cache)
        dist = sim.lane.getLength(lane) - sim.vehicle.getLanePosition(v)
        out[v] = Approach(chain, length, max(dist, 0.0), speed[v], links[0][5] in MAJOR)
    return out


def learned_give_way(sim, approach: dict[str, Approach], cache: dict) -> dict[str, float]:
    """Distance (m) to the junction for each minor approach that must wait for a major
    one crossing its path; the others are absent."""
    major = [(a, v) for v, a in approach.items() if a.major]
    out = {}
    for v, a in approach.items():
        if a.major or not major:
            continue
        foes = _foes(sim, a.internal, cache)
        clear = (a.dist + a.length) / max(a.speed, CLEAR_SPEED) + GIVE_WAY_MARGIN_S
        for b, u in major:
            arrives = b.dist / max(b.speed, FOE_START)
            if u != v and foes.intersection(b.internal) and arrives < clear:
                out[v] = a.dist
                break
    return out


def _foes(sim, internal: tuple[str, ...], cache: dict) -> set[str]:
    key = ("foes",) + internal
    if key not in cache:
        cache[key] = set(np.concatenate([sim.lane.getInternalFoes(x) for x in internal]
                                        ).tolist()) if internal else set()
    return cache[key]
