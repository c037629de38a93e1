"""How fast a standing queue drains: queue discharge flow of learned and SUMO drivers; JSON out.

    python tools/probe_discharge.py [--drivers sumo,learned] [--lanes 5] [--per-lane 14]
        [--seeds 2] [--no-guard] [--set FIELD=VALUE …] [--out F]

On the freeway network's edge AB (5 lanes, straight, 29.2 m/s), ``--per-lane`` cars of
4.6 m stand in a queue on each of ``--lanes`` lanes, 7.5 m apart, behind a blocker per lane
that stands at x = 500 m until t = 20 s. The queued cars are driven by SUMO
(``sumo``: Krauss, the scenarios' default) or by the model (``learned``: all of them,
taken over after their 1 s of history, with the guard unless ``--no-guard``). Each run
records when each queued car's front bumper crosses x = 560 m (60 m past the stop) and
reports:

- ``flow_veh_h_lane``: the discharge flow between the 20th and 80th percentile crossing,
  per lane (veh/h/lane) — the queue's outflow once it is under way; a freeway lane
  carries about 1,800–2,200 veh/h at capacity, a signal's saturation flow is about
  1,800–1,900 veh/h/lane;
- ``first_s`` / ``last_s``: when the first and the last queued car crossed, s after the
  blockers left (start-up lost time and the time to empty the whole queue);
- ``pull_away_accel``: the acceleration of queued cars falling behind (2–6 m/s, the leader
  15–40 m ahead and ≥ 2 m/s faster), over 0.5 s, beside ``human_i80_pull_away_accel``:
  I-80 drivers in that state (the car-following pairs of ``../shared/data``, 1 s
  smoothed; mean 1.48 m/s², quartiles 1.09 / 1.58 / 1.92 over 134 samples);
- ``crossed``, ``collisions``: cars that crossed by ``--end`` and SUMO collisions among
  queued cars.

This is the freeway's question in a minute of simulation: a queue that forms behind the
merge drains at this rate (docs/benchmarks.md, "Queue discharge").
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_kinematics import emit, machine  # noqa: E402
from tool_options import set_options  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
STOP_X, LINE_X, RELEASE_S = 500.0, 560.0, 20.0  # blockers' stop, the counting line, its end
SPACING_M = 7.5  # initial queue spacing (front to front)


def _populate(sim, lanes: int, per_lane: int) -> list[str]:
    """The blockers and the queue; returns the queued cars' ids."""
    sim.route.add("r", ["AB", "BC", "CD"])
    sim.vehicletype.copy("DEFAULT_VEHTYPE", "car")
    sim.vehicletype.setLength("car", 4.6)
    sim.vehicletype.setWidth("car", 1.8)
    queued = []
    for lane in range(lanes):
        sim.vehicle.add(f"block{lane}", "r", typeID="car", departLane=str(lane),
                        departPos=str(STOP_X - 5.0), departSpeed="0")
        sim.vehicle.setStop(f"block{lane}", "AB", pos=STOP_X, laneIndex=lane, duration=1e6)
        for k in range(per_lane):
            vid = f"q{lane}_{k}"
            sim.vehicle.add(vid, "r", typeID="car", departLane=str(lane),
                            departPos=str(STOP_X - 5.0 - SPACING_M * (k + 1)), departSpeed="0")
            queued.append(vid)
    return queued


def one_run(learned: bool, lanes: int, per_lane: int, seed: int, end: float, guard: bool,
            options: dict) -> dict:
    """One queue's discharge; crossing times in s after the blockers' release."""
    import libsumo as sim

    from kigras_sumo.guard import GuardConfig
    from kigras_sumo.sumo.controller import attach
    from kigras_sumo.sumo.run import COLLISIONS, sublane_args

    sim.start(["sumo", "-n", str(ROOT / "networks/freeway/freeway.net.xml"),
               "--step-length", "0.1", "--seed", str(seed), "--no-step-log", "true",
               "--no-warnings", "true", *COLLISIONS, *sublane_args(0.8)])
    ctl = None
    try:
        queued = _populate(sim, lanes, per_lane)
        if learned:
            fields = set(GuardConfig.__dataclass_fields__)
            cfg = GuardConfig(**{k: v for k, v in options.items() if k in fields})
            ctl = attach(sim, guard=cfg if guard else None, ids=r"^q", seed=seed,
                         **{k: v for k, v in options.items() if k not in fields})
        crossed: dict[str, float] = {}
        pending, hits = set(queued), {}
        behind, accels = {}, []  # falling behind: speed 0.5 s ago; accelerations since
        while sim.simulation.getTime() < end - 1e-9 and pending:
            sim.simulationStep()
            t = sim.simulation.getTime()
            if abs(t - RELEASE_S) < 1e-6:  # the blockers go
                for lane in range(lanes):
                    sim.vehicle.resume(f"block{lane}")
            live = set(sim.vehicle.getIDList())
            for vid in sorted(pending):
                if vid not in live or sim.vehicle.getRoadID(vid) != "AB" \
                        or sim.vehicle.getPosition(vid)[0] >= LINE_X:
                    crossed[vid] = t - RELEASE_S
                    pending.discard(vid)
            if round(t * 10) % 5 == 0:
                accels += _pull_away(sim, live & set(queued), behind)
            for c in sim.simulation.getCollisions():
                pair = frozenset((c.collider, c.victim))
                if pair not in hits and (c.collider.startswith("q") or c.victim.startswith("q")):
                    hits[pair] = {"t": round(t - RELEASE_S, 1), "type": c.type,
                                  "speeds": [round(c.colliderSpeed, 1), round(c.victimSpeed, 1)],
                                  "victim_at": _relative(sim, c.collider, c.victim)}
        driven = ctl.counters.driven if ctl is not None else 0
        return {"seed": seed, **_flow(sorted(crossed.values()), lanes),
                "crossed": len(crossed), "queued": len(queued), "collisions": len(hits),
                "collision_list": list(hits.values()),
                "pull_away_accel": _stats(accels),
                "driven": driven}
    finally:
        if ctl is not None:
            ctl.detach()
        sim.simulationStep()
        sim.close()


def _relative(sim, a: str, b: str) -> list[float]:
    """Where b's front bumper is in a's frame (ahead, left) m, and b's heading to a's, deg."""
    (xa, ya), (xb, yb) = sim.vehicle.getPosition(a), sim.vehicle.getPosition(b)
    ha, hb = (math.radians(90.0 - sim.vehicle.getAngle(v)) for v in (a, b))
    dx, dy = xb - xa, yb - ya
    ahead, left = dx * math.cos(ha) + dy * math.sin(ha), -dx * math.sin(ha) + dy * math.cos(ha)
    turn = (math.degrees(hb - ha) + 180.0) % 360.0 - 180.0
    return [round(ahead, 1), round(left, 1), round(turn)]


def _pull_away(sim, vids: set[str], behind: dict[str, float]) -> list[float]:
    """Accelerations (m/s²) over the last 0.5 s of the cars that were then falling behind
    (2–6 m/s, their leader 15–40 m ahead and ≥ 2 m/s faster); ``behind`` is updated to the
    cars falling behind now and their speeds."""
    out = []
    for vid in list(behind):
        if vid in vids:
            out.append((sim.vehicle.getSpeed(vid) - behind[vid]) / 0.5)
    behind.clear()
    for vid in sorted(vids):
        v, lead = sim.vehicle.getSpeed(vid), sim.vehicle.getLeader(vid, 40.0)
        if lead and lead[0] and 2.0 < v < 6.0:
            gap = lead[1] + sim.vehicle.getMinGap(vid)
            if 15.0 < gap < 40.0 and sim.vehicle.getSpeed(lead[0]) - v > 2.0:
                behind[vid] = v
    return out


def human_pull_away() -> dict:
    """The same state in the I-80 car-following pairs (``../shared/data``): follower at
    2–6 m/s, its leader 15–40 m ahead (bumper to bumper) and ≥ 2 m/s faster; the
    follower's acceleration smoothed over 1 s. ``{"n": 0}`` without the data."""
    from kigras_sumo.data.carfollowing import DEFAULT_PATH, read_pairs

    if not (ROOT / DEFAULT_PATH).exists():
        return {"n": 0}
    out = []
    for p in read_pairs(ROOT / DEFAULT_PATH):
        v, gap = p.follower_speed, p.gap()
        a = np.convolve(np.gradient(v, p.dt), np.ones(10) / 10, "same")
        state = (v > 2.0) & (v < 6.0) & (gap > 15.0) & (gap < 40.0) & (p.leader_speed - v > 2.0)
        out += a[state].tolist()
    return _stats(out)


def _stats(a: list[float]) -> dict:
    """Count, mean and quartiles of accelerations (m/s²)."""
    if not a:
        return {"n": 0}
    q = np.percentile(a, [25, 50, 75])
    return {"n": len(a), "mean": round(float(np.mean(a)), 2),
            "quartiles": [round(float(x), 2) for x in q]}


def _flow(times: list[float], lanes: int) -> dict:
    """Discharge flow (veh/h/lane) between the 20th and 80th percentile of the sorted
    crossing times (s), and the first and last crossing."""
    if len(times) < 5:
        return {"flow_veh_h_lane": None, "first_s": times[0] if times else None,
                "last_s": times[-1] if times else None}
    lo, hi = int(0.2 * (len(times) - 1)), int(0.8 * (len(times) - 1))
    span = times[hi] - times[lo]
    flow = 3600.0 * (hi - lo) / span / lanes if span > 0 else None
    return {"flow_veh_h_lane": round(flow, 1) if flow else None,
            "first_s": round(times[0], 2), "last_s": round(times[-1], 2)}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--drivers", default="sumo,learned", help="comma-separated: sumo, learned")
    ap.add_argument("--lanes", type=int, default=5, help="queued lanes of AB (1–5)")
    ap.add_argument("--per-lane", type=int, default=14, help="queued cars per lane")
    ap.add_argument("--seeds", type=int, default=2)
    ap.add_argument("--end", type=float, default=150.0, help="simulated seconds per run")
    ap.add_argument("--no-guard", action="store_true", help="the model alone")
    ap.add_argument("--set", action="append", default=[], metavar="FIELD=VALUE",
                    help="a GuardConfig or TakeoverConfig field, e.g. restart_clear=2.0")
    ap.add_argument("--out", type=Path)
    args = ap.parse_args()
    if not 1 <= args.lanes <= 5:
        ap.error("--lanes must be 1 … 5 (edge AB has 5 lanes)")
    options = set_options(args.set)
    result = {}
    for drivers in args.drivers.split(","):
        if drivers not in ("sumo", "learned"):
            ap.error(f"--drivers: unknown {drivers!r} (sumo, learned)")
        runs = [one_run(drivers == "learned", args.lanes, args.per_lane, seed, args.end,
                        not args.no_guard, options) for seed in range(args.seeds)]
        flows = [r["flow_veh_h_lane"] for r in runs if r["flow_veh_h_lane"]]
        result[drivers] = {"mean_flow_veh_h_lane": round(float(np.mean(flows)), 1)
                           if flows else None, "runs": runs}
    emit({"tool": "probe_discharge", "machine": machine(), "lanes": args.lanes,
          "per_lane": args.per_lane, "guard": not args.no_guard, "set": options,
          "end_s": args.end, "human_i80_pull_away_accel": human_pull_away(), **result},
         args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
