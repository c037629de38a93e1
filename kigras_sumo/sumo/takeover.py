"""Who is driven and what a driven vehicle carries: the takeover options, the per-vehicle
state, the controller's counters."""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field

import numpy as np

from kigras_sumo.constants import DT_MODEL
from kigras_sumo.sumo.handoff import FORK_M, JUNCTION_MODES

# SUMO's vehicle classes the model does not drive: it learned motor vehicles on roads
# (NGSIM's cars, trucks and motorcycles); a bicycle, a person or a rail vehicle given its
# actions would leave its own dynamics (and, for rails, its track). Selected vehicles of
# these classes stay SUMO's and are counted (Counters.undrivable).
UNDRIVABLE_VCLASSES = frozenset({
    "pedestrian", "bicycle", "wheelchair", "scooter", "tram", "rail_urban", "rail",
    "rail_electric", "rail_fast", "subway", "cable_car", "ship", "container", "aircraft",
    "drone"})


def drivable(vclass: str) -> bool:
    """Whether the model may drive a vehicle of SUMO's vClass ``vclass``."""
    return vclass not in UNDRIVABLE_VCLASSES


def wanted(sim, vid: str, takeover: TakeoverConfig, pattern, rng: np.random.Generator,
           undrivable: Counter) -> bool:
    """Whether the new vehicle ``vid`` is to be driven: of ``takeover.vtypes``, marked by
    its own or its vType's ``takeover.param``, its id matching ``pattern`` (a compiled
    regex or None) or drawn (``rng``, one draw per vehicle not chosen otherwise) — and of
    a class the model drives (counted in ``undrivable`` by class where not; after the
    draw, so that the other vehicles' draws do not depend on the classes)."""
    vtype = sim.vehicle.getTypeID(vid)
    marked = bool(sim.vehicle.getParameter(vid, takeover.param)
                  or sim.vehicletype.getParameter(vtype, takeover.param))
    chosen = (vtype in takeover.vtypes or marked or bool(pattern and pattern.search(vid))
              or rng.random() < takeover.fraction)
    if chosen and not drivable(vclass := sim.vehicle.getVehicleClass(vid)):
        undrivable[vclass] += 1
        return False
    return chosen


@dataclass(frozen=True)
class TakeoverConfig:
    """Who is driven: a seeded ``fraction`` of vehicles, vehicles of ``vtypes``, ids matching
    ``ids`` (a regex), or vehicles whose vType or own parameter ``kigras.driver`` is set.
    ``history_s`` of SUMO-driven history comes first; ``capacity`` bounds driven vehicles."""

    fraction: float = 0.0
    vtypes: tuple[str, ...] = ()
    ids: str | None = None
    param: str = "kigras.driver"
    history_s: float = 1.0
    seed: int = 0
    capacity: int = 2048
    speed_factor: float = 10.0
    offroad_m: float = 2.0  # release once the box is this far outside its lane
    stuck_s: float = 120.0  # … or once it has stood this long not at a red light (0: never)
    lane_end_s: float = 10.0  # … or this long at the end of a lane off its route (0: no stop)
    junctions: str = "sumo"  # "sumo": SUMO drives each junction crossing with foes (handoff)
    fork_m: float = FORK_M  # … and the last this many m before a fork (handoff.py; 0: none)
    strategic_m: float = 0.0  # > 0: a lane k ≥ 2 changes from the route's best lanes is off
    # the route within k · this many m of its end (world.strategic_off); off by default:
    # 150 m measured mixed on the freeway (docs/benchmarks.md, eighth session)
    shadow: bool = True  # SUMO's followers brake for learned cars reaching into their lane
    # (sumo/shadow.py: SUMO gives a moved car no shadow lane)
    ahead: bool = False  # the model's forward a round ahead, in a process of its own while
    # SUMO steps (sumo/ahead.py): SUMO's vehicles seen 0.5 s ahead at constant velocity

    def __post_init__(self) -> None:
        if not 0.0 <= self.fraction <= 1.0 or self.history_s < DT_MODEL or self.capacity < 1:
            raise ValueError("TakeoverConfig: 0 ≤ fraction ≤ 1, history ≥ 0.5 s, capacity ≥ 1")
        if self.offroad_m <= 0 or min(self.stuck_s, self.lane_end_s, self.strategic_m,
                                      self.fork_m) < 0:
            raise ValueError("TakeoverConfig: offroad_m must be positive, stuck_s, "
                             "lane_end_s, strategic_m and fork_m ≥ 0")
        if self.junctions not in JUNCTION_MODES:
            raise ValueError(f"TakeoverConfig: junctions must be one of {JUNCTION_MODES}")


class Fleet:
    """The CTRA states (capacity, 4: x, y, yaw, v — box centre, m, rad, m/s), pending
    actions (capacity, 2: a, ω) and box lengths (capacity,) of the driven vehicles, one
    row per KV-cache slot: a step integrates and moves them all without gathering them
    from each vehicle."""

    def __init__(self, capacity: int) -> None:
        self.states = np.zeros((capacity, 4))
        self.actions = np.zeros((capacity, 2))
        self.lengths = np.zeros(capacity)


@dataclass(eq=False)
class Driven:
    """A driven vehicle: its cache slot (its row of the ``fleet``: ``state`` and
    ``action`` read and write it), what to restore."""

    slot: int
    fleet: Fleet
    route: tuple[str, ...]  # the demand's route: moveToXY may replace SUMO's copy
    route_index: int
    length: float
    width: float
    speed_mode: int
    lane_change_mode: int
    speed_factor: float
    lanes: tuple | None = None  # (route index, lane rows of the rest of the route)

    @property
    def state(self) -> np.ndarray:
        """(4,) x, y, yaw, v now (a view of the fleet's row: writes go to it)."""
        return self.fleet.states[self.slot]

    @state.setter
    def state(self, value) -> None:
        self.fleet.states[self.slot] = value

    @property
    def action(self) -> np.ndarray:
        """(2,) the action held until the next decision (a, ω; a view of the fleet's row)."""
        return self.fleet.actions[self.slot]

    @action.setter
    def action(self, value) -> None:
        self.fleet.actions[self.slot] = value

    @classmethod
    def take(cls, sim, vid: str, slot: int, fleet: Fleet, state: np.ndarray, length: float,
             width: float, speed_factor: float) -> Driven:
        """Take ``vid`` over in SUMO (speed mode 0, lane-change mode 0, its speed factor
        set to ``speed_factor``) into cache ``slot`` (its row of ``fleet``) at CTRA
        ``state`` (x, y, yaw, speed), its box ``length`` × ``width`` m, no action yet;
        what a release restores is read first."""
        car = cls(slot, fleet, tuple(sim.vehicle.getRoute(vid)),
                  max(sim.vehicle.getRouteIndex(vid), 0), length, width,
                  sim.vehicle.getSpeedMode(vid), sim.vehicle.getLaneChangeMode(vid),
                  sim.vehicle.getSpeedFactor(vid))
        fleet.states[slot], fleet.actions[slot], fleet.lengths[slot] = state, 0.0, length
        sim.vehicle.setSpeedMode(vid, 0)
        sim.vehicle.setLaneChangeMode(vid, 0)
        sim.vehicle.setSpeedFactor(vid, speed_factor)
        return car

    @property
    def route_step(self) -> tuple[str, str] | None:
        """The current edge of its route and the next (None on the last)."""
        i = self.route_index
        return (self.route[i], self.route[i + 1]) if i + 1 < len(self.route) else None


@dataclass
class Counters:
    """Running totals, readable at any time; ``route_m``: every vehicle ever driven → its
    route's length (m, lanes only)."""

    takeovers: int = 0
    handoffs: int = 0  # handed to SUMO before a junction or a fork (junctions="sumo")
    decisions: int = 0
    releases: Counter = field(default_factory=Counter)
    errors: int = 0
    guarded: int = 0  # decisions where the guard removed ≥ 1 % of the model's probability
    second_looks: int = 0  # decisions looked at again with the neighbours' plans …
    redrawn: int = 0  # … and drawn again (kigras_sumo.joint_guard)
    shadow_holds: int = 0  # SUMO followers held behind a learned car reaching into their lane
    undrivable: Counter = field(default_factory=Counter)  # vClass → selected vehicles left
    # to SUMO because the model does not drive that class (UNDRIVABLE_VCLASSES)
    route_m: dict = field(default_factory=dict)

    def count_guard(self, draw) -> None:
        """Add one guarded decision round (a :class:`~kigras_sumo.joint_guard.GuardedDraw`)."""
        self.guarded += draw.guarded
        self.second_looks += draw.looked
        self.redrawn += draw.redrawn

    @property
    def ids(self):
        """Every vehicle ever driven."""
        return self.route_m.keys()

    @property
    def driven(self) -> int:
        """How many vehicles were driven (each once, however often taken over)."""
        return len(self.route_m)
