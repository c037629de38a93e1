"""KigrasController: learned drivers take over selected vehicles of a running simulation.

A step listener (libsumo or traci). At every decision instant (every DT_MODEL of simulated
time) it reads the world once (all vehicles and persons as box centres, sizes read once
per vehicle, signal states) — and only when someone is driven or waiting for takeover —
records the states of candidate vehicles, takes over a candidate once it has ``history_s``
of history (its last history interval's action, snapped to the vocabulary, is the first
U-embedding; the KV cache starts empty, like a training window), decides for all driven
vehicles in one batched forward at every decision instant inside the step (with
``TakeoverConfig.ahead``, a round ahead in a worker process while SUMO steps:
:mod:`kigras_sumo.sumo.ahead`), integrates CTRA over the step and moves each vehicle
with ``moveToXY`` (front bumper, SUMO angle, keepRoute=2). While driven: speed mode 0,
lane-change mode 0, the speed-factor cap lifted; all restored on release. Release checks
run every step. With ``junctions="sumo"`` (the default) a driven car is handed to SUMO
shortly before each junction link with foes and taken over again behind it
(:mod:`kigras_sumo.sumo.handoff`). The listener never raises into SUMO; it returns True,
or False to be dropped once its simulation is gone.
"""

from __future__ import annotations

import math
import re

import numpy as np
import torch

from kigras_sumo.actions import ActionVocab
from kigras_sumo.allocator import retain_freed_memory
from kigras_sumo.constants import DT_MODEL
from kigras_sumo.data.sumo_network import SumoNetwork
from kigras_sumo.geometry import centre_to_front, yaw_to_sumo_angle
from kigras_sumo.guard import GuardConfig
from kigras_sumo.joint_guard import first_look, guarded_sample, slot_rows_of
from kigras_sumo.kinematics import ctra_step
from kigras_sumo.model_worker import TokenInputs
from kigras_sumo.sampling import SamplingConfig, sample
from kigras_sumo.sumo.ahead import AheadModel, HereModel, next_world
from kigras_sumo.sumo.guard_inputs import carriageway_fence, sumo_leaders
from kigras_sumo.sumo.handback import hand_back, release_cause, retry_routes
from kigras_sumo.sumo.handoff import conflict_ahead, handed_on, handoff_distance, may_take_over
from kigras_sumo.sumo.listener import add_listener
from kigras_sumo.sumo.shadow import follow_caps, hold_caps, reaching_sides
from kigras_sumo.sumo.takeover import Counters, Driven, Fleet, TakeoverConfig, wanted
from kigras_sumo.sumo.world import edge_of, read_agents, read_signals, route_mask
from kigras_sumo.tokens import StaticMap

# How far (m) SUMO looks for a lane to put a moved vehicle on. moveToXY scores every lane
# of every edge within this radius (default 100 m): in the bench city that is 60 µs a
# call, at 10 m 20 µs. A driven vehicle is released once 2 m off the road, so its front
# bumper is always within a few metres of some lane's centre line.
MATCH_RADIUS_M = 10.0


class KigrasController:
    """Drives the selected vehicles of ``sim`` (the libsumo or traci module) with ``model``.

    Attach with :func:`attach` (or :func:`add_listener`); ``counters`` are
    readable at any time; :meth:`detach` hands every vehicle back to SUMO.
    """

    def __init__(self, sim, model, net: SumoNetwork, takeover: TakeoverConfig = TakeoverConfig(),
                 sampling: SamplingConfig = SamplingConfig(), guard: GuardConfig | None = None
                 ) -> None:
        retain_freed_memory()  # a round's large temporaries without page faults
        self.sim, self.model, self.net = sim, model, net
        self.takeover, self.sampling, self.guard = takeover, sampling, guard
        self.static = StaticMap.build(net.roadmap)
        self.decider = (AheadModel if takeover.ahead else HereModel)(
            model, takeover.capacity, self.static, guard.far_view_m if guard else 0.0)
        self.prev = torch.full((takeover.capacity,), model.cfg.start_token, dtype=torch.long)
        self.free = list(range(takeover.capacity))[::-1]
        self.driven: dict[str, Driven] = {}
        self.fleet = Fleet(takeover.capacity)  # their states and actions, by slot
        self.history: dict[str, list[np.ndarray]] = {}
        self.paused: dict[str, tuple[str, str | None]] = {}  # handed to SUMO at a junction →
        # its route's last edge, the edge it is not taken back on (handoff.handed_on)
        self._reroutes: dict[str, list] = {}  # released, route to restore: [route, tries]
        self._need = round(takeover.history_s / DT_MODEL) + 1  # history samples to take over
        self.selected: dict[str, bool] = {}
        self.counters = Counters()
        self.vocab = ActionVocab()
        self._rng = np.random.default_rng(takeover.seed)
        self._gen = torch.Generator().manual_seed(takeover.seed)
        self._pattern = re.compile(takeover.ids) if takeover.ids else None
        self.listener_id: int | None = None
        self.live = None  # the world as last read (after SUMO's step, before our moves)
        self.live_time = -1.0  # … and when
        self._seen_all = False
        self._last_time = -math.inf
        self._detached = False
        self.dropped = False  # SUMO has let go of the listener
        self._static: dict = {}  # vehicle id → length, width, type (read once)
        self._lane_width: dict[str, float] = {}  # lane → its width (m), read once
        self._links: dict = {}  # junction connections and their foes, read once
        self._leads_to: dict = {}  # lane → the edges it leads to, read once
        self._handoff: dict = {"leads_to": self._leads_to, "links": self._links,
                               "lane_width": self._lane_width}
        self._carriage: dict = {}  # lane, vehicle class → the carriageway around it
        self._lane_row = {lane: i for i, lane in enumerate(net.roadmap.lane_ids)}

    # -- the step listener ------------------------------------------------------------
    def step(self, t: float = 0.0) -> bool:
        """Called by SUMO after every simulation step; never raises. Returns True, or False
        (SUMO then drops the listener) once the simulation it was attached to is gone:
        libsumo keeps step listeners across ``close()`` and ``start()``."""
        if self._detached:
            self.dropped = True
            return False
        try:
            now = self.sim.simulation.getTime()
            if now < self._last_time - 1e-9:  # time ran backwards: a new simulation
                self.driven.clear()
                self.decider.close()
                self.listener_id = None
                self.dropped = True
                return False
            self._last_time = now
            self._step()
        except Exception:  # noqa: BLE001 - a controller error must not stop the simulation
            self.counters.errors += 1
        return True

    def _step(self) -> None:
        sim = self.sim
        now, dt = sim.simulation.getTime(), sim.simulation.getDeltaT()
        present = self._select_new()
        retry_routes(sim, self._reroutes, present)
        for vid in [v for v in self.driven if v not in present]:
            self._forget(vid, "vanished")
        for vid in [v for v in self.history if v not in present]:
            del self.history[vid]
        self._paused_checks(present)
        self._release_checks()
        live, index = None, {}
        decides = math.ceil(now / DT_MODEL - 1e-6) * DT_MODEL < now + dt - 1e-9
        if decides and (self.driven or self.history):  # the world only when it is needed
            live = self.live = read_agents(sim, self._static)
            self.live_time = now
            index = {v: i for i, v in enumerate(live.ids)}
            if _on_grid(now):
                self._record_history(live, index)
        self._advance(live, index, now, dt)
        if live is not None and self.driven and self.takeover.shadow:
            self._shadow(max(dt, DT_MODEL))

    def _shadow(self, hold_s: float) -> None:
        """SUMO's followers behind learned cars that reach into their lane: held at their
        follow speed for ``hold_s`` (:mod:`kigras_sumo.sumo.shadow`)."""
        vids = list(self.driven)
        sides = reaching_sides(self.sim, vids, [self.driven[v].width for v in vids],
                               self._lane_width)
        caps = follow_caps(self.sim, sides, lambda v: float(self.driven[v].state[3]),
                           set(self.driven), self.net.lefthand)
        self.counters.shadow_holds += hold_caps(self.sim, caps, hold_s)

    # -- selection, history and takeover ----------------------------------------------
    def _wants(self, vid: str) -> bool:
        if vid not in self.selected:
            self.selected[vid] = wanted(self.sim, vid, self.takeover, self._pattern,
                                        self._rng, self.counters.undrivable)
        return self.selected[vid]

    def _select_new(self) -> set[str]:
        """Decide for every vehicle that departed (all present ones on the first call)
        whether it is to be driven; returns the ids present now."""
        sim = self.sim
        ids = sim.vehicle.getIDList()
        present = set(ids)
        # SUMO's order, never a set's: the seeded selection draws and the takeover order
        # must not depend on Python's per-process string hashing
        new = ids if not self._seen_all else sim.simulation.getDepartedIDList()
        self._seen_all = True
        for vid in new:
            if vid in present and vid not in self.selected and self._wants(vid):
                self.history[vid] = []
        for vid in sim.simulation.getArrivedIDList():
            self.selected.pop(vid, None)
            self._static.pop(vid, None)
        return present

    def _record_history(self, live, index: dict[str, int]) -> None:
        w = live.world
        for vid, hist in self.history.items():
            i = index.get(vid)
            if i is not None:
                hist.append(np.array([w.xy[i, 0], w.xy[i, 1], w.yaw[i], w.speed[i]]))
                del hist[:-self._need]

    def _take_over(self, vid: str, state: np.ndarray, live, index: dict[str, int]) -> None:
        sim = self.sim
        hist = self.history.pop(vid)
        slot = self.free.pop()
        self.decider.reset(slot)
        a, b = hist[-2], hist[-1]  # the last history interval's action fills the U-embedding
        guess = np.array([(b[3] - a[3]) / DT_MODEL,
                          math.remainder(b[2] - a[2], 2 * math.pi) / DT_MODEL])
        self.prev[slot] = int(self.vocab.encode(guess))
        w, i = live.world, index[vid]
        self.driven[vid] = Driven.take(sim, vid, slot, self.fleet, state, float(w.length[i]),
                                       float(w.width[i]), self.takeover.speed_factor)
        self.paused.pop(vid, None)
        self.counters.takeovers += 1
        if vid not in self.counters.route_m:
            self.counters.route_m[vid] = sum(sim.lane.getLength(f"{e}_0")
                                             for e in sim.vehicle.getRoute(vid))

    def _may_take(self, vid: str, speed: float) -> bool:
        """Whether a candidate with enough history may be taken over now: always, or with
        SUMO driving the junctions, as :func:`~kigras_sumo.sumo.handoff.may_take_over`
        says (off the edge it was handed over on, settled on its lane, …)."""
        return (self.takeover.junctions != "sumo"
                or may_take_over(self.sim, vid, speed, self._handoff, self.takeover.fork_m,
                                 self.takeover.history_s, self.paused.get(vid, (None, None))[1]))

    # -- deciding and moving -----------------------------------------------------------
    def _advance(self, live, index: dict[str, int], now: float, dt: float) -> None:
        """Integrate the driven vehicles from now to now + dt, deciding at every decision
        instant inside, then move them in SUMO."""
        t, end = now, now + dt
        tau = math.ceil(now / DT_MODEL - 1e-6) * DT_MODEL
        while tau < end - 1e-9:
            self._integrate(tau - t)
            t = tau
            if abs(tau - now) < 1e-6:
                for vid, hist in list(self.history.items()):
                    if (len(hist) >= self._need and self.free and vid in index
                            and self._may_take(vid, float(hist[-1][3]))):
                        self._take_over(vid, hist[-1].copy(), live, index)
            if self.driven and live is not None:
                self._decide(live, index)
            tau += DT_MODEL
        self._integrate(end - t)
        self._move()

    def _integrate(self, h: float) -> None:
        if h <= 1e-9 or not self.driven:
            return
        f, slots = self.fleet, self._slots()
        f.states[slots] = ctra_step(f.states[slots], f.actions[slots], h)

    def _slots(self) -> np.ndarray:
        """(B,) the fleet rows of the driven vehicles, in their order."""
        return np.fromiter((c.slot for c in self.driven.values()), np.int64, len(self.driven))

    def _decide(self, live, index: dict[str, int]) -> None:
        vids = list(self.driven)
        rows = np.array([index[v] for v in vids])
        fleet_rows = self._slots()
        states = self.fleet.states[fleet_rows]  # (B, 4) now (a copy)
        world = live.world.with_states(rows, states)
        on_route = route_mask(self.sim, self.net, [(v, self.driven[v]) for v in vids],
                              self._lane_row, self.takeover.strategic_m)
        signals = read_signals(self.sim, self.net)
        inputs = TokenInputs(world, rows, signals, on_route)  # the tokens: the decider's
        slots = torch.from_numpy(fleet_rows)
        with torch.inference_mode():
            if self.guard is None:
                logits, _ = self.decider.logits(vids, inputs, self.prev[slots], slots)
                act = sample(logits, self.sampling, self._gen)
            else:  # the guard's first look reads the world, not the logits: beside the model
                logits, (view, look, leaders, fence) = self.decider.logits(
                    vids, inputs, self.prev[slots], slots,
                    lambda view_of: self._first_look(view_of, vids, world, index))
                draw = guarded_sample(logits, view, self.guard, self.vocab, self.sampling,
                                      self._gen, states,
                                      slot_rows_of(view, rows, len(world.valid)), leaders,
                                      fence, look)
                self.counters.count_guard(draw)
                act = draw.actions
        self.prev[slots] = act
        u = self.vocab.decode(act.numpy())
        self.fleet.actions[fleet_rows] = u
        self.counters.decisions += len(vids)
        self.decider.ahead(vids, slots, act, lambda: TokenInputs(
            next_world(world, rows, states, u), rows, signals, on_route))

    def _first_look(self, view_of, vids: list[str], world, index: dict[str, int]):
        """The guard's first look (:func:`~kigras_sumo.joint_guard.first_look`) on its view
        of the world — the targets' tokens with the boxes farther ahead (``with_far``),
        built by the decider meanwhile (``view_of``: its handle on it) — with what it
        learns from SUMO beyond the tokens (:mod:`guard_inputs`): leaders along the lanes
        and the lines to stop at, the carriageway's edges; returns the view, the look, the
        leaders and the fence."""
        steps = [self.driven[v].route_step for v in vids]
        leaders = sumo_leaders(self.sim, vids, world, index,
                               steps if self.takeover.lane_end_s else None, self.guard.decel,
                               (self._links, self._leads_to), self.net.lefthand,
                               self.net.no_foe_logic)
        widths = [self.driven[v].width for v in vids]
        fence = (carriageway_fence(self.sim, vids, widths, self._carriage, self.net.lefthand,
                                   steps, self._leads_to) if self.guard.lane_fence else None)
        view, look = self.decider.first_look(first_look, view_of, self.guard, self.vocab,
                                             leaders, fence)
        return view, look, leaders, fence

    def _move(self) -> None:
        if not self.driven:
            return
        slots = self._slots()
        state = self.fleet.states[slots]
        front = centre_to_front(state[:, :2], state[:, 2], self.fleet.lengths[slots])
        angle = yaw_to_sumo_angle(state[:, 2])
        for vid, (x, y), a in zip(list(self.driven), front.tolist(), angle.tolist(), strict=True):
            try:
                self.sim.vehicle.moveToXY(vid, "", -1, x, y, a, keepRoute=2,
                                          matchThreshold=MATCH_RADIUS_M)
            except Exception:  # noqa: BLE001 - one vehicle's failure releases only it
                self.release(vid, "error")

    # -- release -------------------------------------------------------------------------
    def _release_checks(self) -> None:
        caches = (self._lane_width, self._leads_to)
        for vid, car in list(self.driven.items()):
            lane = self.sim.vehicle.getLaneID(vid)
            if not lane and self.sim.vehicle.getRoadID(vid).startswith(":"):
                self._remove_broken(vid)  # (on a normal edge with no lane: off the road,
                continue  # release_cause's lost_lane; SUMO steps that state unharmed)
            edge = edge_of(lane)
            try:  # on the rest of its route: where (no slice of the route every step)
                car.route_index = car.route.index(edge, car.route_index)
            except ValueError:
                pass
            cause = release_cause(self.sim, vid, lane, edge == car.route[-1], car.width,
                                  car.route_step, self.takeover, caches)
            if cause is not None:
                self.release(vid, cause)
            elif self.takeover.junctions == "sumo" and conflict_ahead(
                    self.sim, vid, car.route_step, self._handoff, lane,
                    self.takeover.fork_m) < handoff_distance(float(car.state[3])):
                self.hand_off(vid, handed_on(self._handoff, lane, car.route_step))

    def _remove_broken(self, vid: str) -> None:
        """``moveToXY`` left ``vid`` on a junction's internal edge but on none of its lanes
        (road ``:359_0``, lane ``''``, position invalid) and SUMO's next step would crash
        on it — a segmentation fault inside ``simulationStep``, traced on a random
        netgenerate network (thirtieth session; ``tools/replay_calls.py``); no call but
        ``remove`` repairs it. It leaves the simulation (release ``broken``)."""
        try:
            self.sim.vehicle.remove(vid)
        except Exception:  # noqa: BLE001 - gone already
            pass
        self._forget(vid, "broken")

    def _paused_checks(self, present: set[str]) -> None:
        """Vehicles SUMO drives through a junction: gone (arrived or removed), or on their
        route's last edge — a finished trip, as a driven one's release there."""
        for vid, (last, _) in list(self.paused.items()):
            if vid not in present or self.sim.vehicle.getRoadID(vid) == last:
                del self.paused[vid]
                self.history.pop(vid, None)
                self.selected[vid] = False
                self.counters.releases["route_end" if vid in present else "vanished"] += 1

    def hand_off(self, vid: str, edge: str | None = None) -> None:
        """Hand ``vid`` to SUMO for a junction crossing, to be taken over behind it (not on
        ``edge``)."""
        car = self.driven[vid]
        hand_back(self.sim, vid, car, "junction", self._reroutes)
        try:
            self.sim.vehicle.setPreviousSpeed(vid, float(max(car.state[3], 0.0)))
        except Exception:  # noqa: BLE001 - the vehicle may be gone already
            pass
        self.free.append(self.driven.pop(vid).slot)
        self.paused[vid] = (car.route[-1], edge)
        self.history[vid] = []
        self.counters.handoffs += 1

    def release(self, vid: str, cause: str) -> None:
        """Hand ``vid`` back to SUMO (its route, speed and lane-change modes restored)."""
        car = self.driven.get(vid)
        if car is None:
            return
        hand_back(self.sim, vid, car, cause, self._reroutes)
        self._forget(vid, cause)

    def _forget(self, vid: str, cause: str) -> None:
        car = self.driven.pop(vid)
        self.free.append(car.slot)
        self.selected[vid] = False  # a released vehicle is not taken over again
        self.counters.releases[cause] += 1

    def detach(self) -> None:
        """Release every driven vehicle and stop listening."""
        for vid in list(self.driven):
            self.release(vid, "detach")
        self.decider.close()
        self.counters.releases["detach"] += len(self.paused)  # SUMO drives them already
        self.paused.clear()
        self.history.clear()
        # the listener answers False from now on and SUMO drops it at the next step:
        # removeStepListener followed by close() and a new start() crashes libsumo 1.28
        self._detached = True
        self.listener_id = None


def _on_grid(t: float) -> bool:
    """Whether simulated time t (s) is a decision instant (a multiple of DT_MODEL)."""
    k = t / DT_MODEL
    return abs(k - round(k)) < 1e-6


def attach(sim, model=None, net: SumoNetwork | str | None = None,
           sampling: SamplingConfig = SamplingConfig(), guard: GuardConfig | None = None,
           **takeover) -> KigrasController:
    """Attach learned drivers to a running libsumo / traci simulation.

    ``model``: a KigrasModel (default: the shipped one); ``net``: the SumoNetwork or its
    .net.xml (default: the running simulation's); ``sampling``: how actions are drawn;
    ``guard``: the optional safe-speed ceiling (:mod:`kigras_sumo.guard`; off by default);
    ``takeover``: TakeoverConfig fields.
    """
    from kigras_sumo.data.sumo_network import read_network
    from kigras_sumo.load import load_model

    if model is None:
        model = load_model()
    if net is None:
        net = sim.simulation.getOption("net-file")
    if not isinstance(net, SumoNetwork):
        net = read_network(net)
    controller = KigrasController(sim, model, net, TakeoverConfig(**takeover), sampling, guard)
    add_listener(sim, controller)
    return controller
