"""Where and why learned cars are released, and which stand at the end; JSON out.

    python tools/trace_releases.py intersection [--end 600] [--no-guard] [--seed 0]
        [--takeover 0.5] [--sublane 0.8] [--no-approach] [--set FIELD=VALUE …] [--out F]

Runs the scenario like ``kigras-sumo run`` (libsumo, collision checks, no outputs) and
records every SUMO collision with a selected car (type, collider and victim, L = driven by
the model, H = handed to SUMO for a junction, S = SUMO's own, speeds, the learned car's
state, and ``before``: where the victim was in the collider's frame 3, 2, 1 and 0.5 s
earlier — ahead and beside (m, box centres), both speeds, the victim's heading to the
collider's, both cars' SUMO lanes and lateral places on them; a lane change begins
metres beside, a rear-end straight ahead) and every
release that is not
``route_end`` — time, cause, the car's CTRA state and
last action, the lane and edge SUMO put it on, its route — and, at the end, every driven
car still standing: its lane, next signal, SUMO leader and waiting time. This is how the
guard's rules were found (docs/benchmarks.md, "The full guard"): read the first releases
and the first standing cars of a run, not the totals.
"""

from __future__ import annotations

import argparse
import math
import sys
from collections import Counter, deque
from pathlib import Path

import numpy as np
from tqdm import tqdm

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_kinematics import emit, machine  # noqa: E402
from tool_options import set_options  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
BEFORE_S = (3.0, 2.0, 1.0, 0.5)  # a collision's approach: seconds before it


def _state(sim, ctl, vid: str) -> dict:
    car = ctl.driven[vid]
    x, y, yaw, v = (float(a) for a in car.state[:4])
    return {"t": sim.simulation.getTime(), "vid": vid, "xy": [round(x, 2), round(y, 2)],
            "yaw_deg": round(math.degrees(yaw)), "speed": round(v, 2),
            "action": [round(float(a), 2) for a in car.action], "route": list(car.route),
            "lane": sim.vehicle.getLaneID(vid), "road": sim.vehicle.getRoadID(vid)}


def _collision(sim, ctl, c, past: deque) -> dict:
    """One SUMO collision involving a driven car: who hit whom, where, how fast, and how
    they came there (``past``: snapshots of every vehicle, one per step, newest last)."""
    from kigras_sumo.sumo.stats import collision_event

    return {**collision_event(sim, c, ctl),
            "driven": [_state(sim, ctl, v) for v in (c.collider, c.victim) if v in ctl.driven],
            "before": _approach(past, c.collider, c.victim, sim.simulation.getDeltaT())}


def _snapshot(sim, static: dict) -> dict[str, tuple]:
    """Every vehicle's and person's box centre (x, y) m, heading (rad), speed (m/s), and
    for vehicles SUMO's lane and lateral place on it (m, + left of its centre line), by
    id (:func:`world.read_agents`; ``static``: its size cache, kept by the caller)."""
    from kigras_sumo.sumo.world import read_agents

    live = read_agents(sim, static)
    w = live.world
    rows = np.column_stack([w.xy, w.yaw, w.speed]).tolist()
    lanes = [(sim.vehicle.getLaneID(v), sim.vehicle.getLateralLanePosition(v))
             if not person else ("", 0.0) for v, person in zip(live.ids.tolist(),
                                                               live.person.tolist(),
                                                               strict=True)]
    return {v: (*r, *lane) for v, r, lane in zip(live.ids.tolist(), rows, lanes, strict=True)}


def _approach(past: deque, collider: str, victim: str, dt: float) -> list[dict]:
    """The victim in the collider's frame BEFORE_S seconds before the collision."""
    from kigras_sumo.geometry import to_local_frame, wrap_angle

    rows = []
    for back in BEFORE_S:
        k = round(back / dt) + 1
        if k > len(past) or collider not in past[-k] or victim not in past[-k]:
            continue
        (xa, ya, ha, va, la, pa), (xb, yb, hb, vb, lb, pb) = past[-k][collider], past[-k][victim]
        ahead, beside = to_local_frame(np.array([xb, yb]), np.array([xa, ya]), ha)
        rows.append({"dt": -back, "ahead_m": round(float(ahead), 1),
                     "beside_m": round(float(beside), 1), "speeds": [round(va, 1), round(vb, 1)],
                     "heading_deg": round(math.degrees(float(wrap_angle(hb - ha)))),
                     "lanes": [la, lb], "lateral_m": [round(pa, 2), round(pb, 2)]})
    return rows


def _new_overlaps(sim, ctl, before: set) -> tuple[list[dict], set]:
    """The box overlaps with a driven car that began at this decision instant (the run
    summary's ``overlaps_driven``: SUMO sees none of those its sublane model misses),
    each car's id, who drives it, SUMO lane and lateral place, speed and heading; and the
    pairs overlapping now (pass them back). Nothing between decision instants."""
    from kigras_sumo.sumo.stats import driven_overlaps, who

    now = driven_overlaps(ctl, sim.simulation.getTime())
    if now is None:
        return [], before
    live = ctl.live
    index = {v: i for i, v in enumerate(live.ids)}
    w = live.world
    cars = lambda pair: [{"vid": v, "is": who(ctl, v), "lane": sim.vehicle.getLaneID(v),  # noqa: E731
                          "lateral_m": round(sim.vehicle.getLateralLanePosition(v), 2),
                          "speed": round(float(w.speed[index[v]]), 1),
                          "yaw_deg": round(math.degrees(w.yaw[index[v]]))} for v in sorted(pair)]
    return [{"t": sim.simulation.getTime(), "cars": cars(p)} for p in now - before], now


def start_scenario(scenario: str, seed: int, sublane: float | None,
                   extra: tuple[str, ...] = ()):
    """libsumo started on ``scenarios/<scenario>`` (or a ``.sumocfg`` path of one's own) as
    ``kigras-sumo run`` starts it (its step length, collision checks, sublanes of
    ``sublane`` m, None: whole lanes), quiet; returns it."""
    import libsumo as sim

    from kigras_sumo.constants import DT_LOG
    from kigras_sumo.sumo.run import COLLISIONS, sublane_args

    cfg = (Path(scenario) if scenario.endswith(".sumocfg")
           else ROOT / "scenarios" / scenario / f"{scenario}.sumocfg")
    sim.start(["sumo", "-c", str(cfg), "--seed", str(seed), "--step-length", str(DT_LOG),
               "--no-step-log", "true", "--no-warnings", "true", *COLLISIONS,
               *sublane_args(sublane), *extra])
    return sim


def trace(scenario: str, end: float, guard: bool, seed: int, takeover: float,
          extra: tuple[str, ...] = (), options: dict | None = None,
          sublane: float | None = None, approach: bool = True) -> dict:
    """``extra``: more SUMO options; ``options``: GuardConfig and TakeoverConfig fields;
    ``sublane``: SUMO's lateral resolution (m; None: whole lanes); ``approach``: keep the
    per-step snapshots of every vehicle for the collisions' ``before`` (the cost of long
    traces: off makes an hour of the freeway several times faster)."""
    from kigras_sumo.guard import GuardConfig
    from kigras_sumo.sumo.controller import attach
    from kigras_sumo.sumo.stats import new_collisions

    sim = start_scenario(scenario, seed, sublane, extra)
    fields = set(GuardConfig.__dataclass_fields__)
    opts = options or {}
    cfg_guard = GuardConfig(**{k: v for k, v in opts.items() if k in fields})
    ctl = attach(sim, guard=cfg_guard if guard else None, fraction=takeover, seed=seed,
                 **{k: v for k, v in opts.items() if k not in fields})
    released, plain = [], ctl.release

    def logged(vid: str, cause: str) -> None:
        if vid in ctl.driven and cause not in ("route_end", "detach"):
            released.append({"cause": cause, **_state(sim, ctl, vid)})
        plain(vid, cause)

    ctl.release = logged
    collisions, seen, overlaps, overlapping = [], set(), [], set()
    past = deque(maxlen=round(max(BEFORE_S) / sim.simulation.getDeltaT()) + 1)
    sizes: dict = {}  # read_agents' size cache
    bar = tqdm(total=end, desc="trace", unit="s", file=sys.stderr,
               bar_format="{l_bar}{bar}| {n:.0f}/{total_fmt} s [{elapsed}<{remaining}]")
    try:
        while sim.simulation.getTime() < end - 1e-9:
            sim.simulationStep()
            bar.update(min(sim.simulation.getDeltaT(), max(0.0, end - bar.n)))
            if approach:
                past.append(_snapshot(sim, sizes))
            new, seen = new_collisions(sim, seen)
            mine = set(ctl.driven) | set(ctl.paused)  # paused: SUMO drives it for a junction
            collisions += [_collision(sim, ctl, c, past) for c in new.values()
                           if c.collider in mine or c.victim in mine]
            began, overlapping = _new_overlaps(sim, ctl, overlapping)
            overlaps += began
        standing = [{**_state(sim, ctl, v), "waiting_s": sim.vehicle.getWaitingTime(v),
                     "next_signal": [s[3] for s in sim.vehicle.getNextTLS(v)[:1]],
                     "sumo_leader": sim.vehicle.getLeader(v, 100.0)}
                    for v in ctl.driven if sim.vehicle.getSpeed(v) < 0.1]
        releases = dict(ctl.counters.releases)
    finally:
        bar.close()
        ctl.detach()
        sim.simulationStep()
        sim.close()
    from kigras_sumo.sumo.stats import collision_kinds

    return {"releases": releases, "by_cause": dict(Counter(r["cause"] for r in released)),
            "collisions_by_kind": collision_kinds(collisions), "collisions": collisions,
            "overlaps": overlaps, "released": released, "standing_at_end": standing}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scenario", help="a folder of scenarios/, or a .sumocfg path")
    ap.add_argument("--end", type=float, default=600.0, help="simulated seconds")
    ap.add_argument("--no-guard", action="store_true", help="the model alone")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--takeover", type=float, default=0.5)
    ap.add_argument("--out", type=Path)
    ap.add_argument("--sublane", type=float, default=0.8, metavar="M",
                    help="SUMO's lateral resolution as in kigras-sumo run (0: whole lanes)")
    ap.add_argument("--sumo-args", default="", help="more SUMO options, e.g. "
                    "'--lateral-resolution 0.8'")
    ap.add_argument("--no-approach", action="store_true",
                    help="skip the collisions' approach (per-step snapshots; long traces)")
    ap.add_argument("--set", action="append", default=[], metavar="FIELD=VALUE",
                    help="a GuardConfig or TakeoverConfig field, e.g. lane_end_s=0")
    args = ap.parse_args()
    options = set_options(args.set)
    result = trace(args.scenario, args.end, not args.no_guard, args.seed, args.takeover,
                   tuple(args.sumo_args.split()), options, args.sublane,
                   not args.no_approach)
    emit({"tool": "trace_releases", "machine": machine(), "scenario": args.scenario,
          "end_s": args.end, "guard": not args.no_guard, "seed": args.seed,
          "sumo_args": args.sumo_args, "sublane_m": args.sublane, "set": options, **result},
         args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
