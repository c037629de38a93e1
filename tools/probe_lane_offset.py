"""How far learned and SUMO-driven cars stand off their lane's centre, by speed; JSON out.

    python tools/probe_lane_offset.py arterial [--end 1800] [--seed 3] [--takeover 0.5]
        [--ahead] [--out F]

Runs the scenario like ``kigras-sumo run --guard`` (libsumo, the same seed and takeover)
and every 0.5 s reads each car's lateral place on its lane (SUMO's
``getLateralLanePosition``: its centre's offset from the lane's centre line, m; cars on
junctions' internal lanes left out). Per driver (learned / SUMO) and speed band it
prints the samples, the |offset|'s median, 90th and 99th percentile and the share beyond
STRADDLE_M — a car of 1.8 m on a 3.2-m lane that far off reaches over the line — and the
takeovers that follow a handoff on the same edge with the |offset| they took the car at.

Why: the arterial's collisions with ``--ahead`` were contacts between neighbouring lanes
in queues, the learned car 0.85–1.54 m off its lane's centre; this showed (twenty-eighth
session) that half the cars taken back on the edge they were handed over on were
≥ 0.95 m off centre — SUMO had them mid lane change or at the carriageway's edge for a
turn (``kigras_sumo/sumo/handoff.py``). Human reference, I-80 (NGSIM, via the SMARTS
data and its SUMO network): |offset| median 0.28–0.36 m, 90th percentile 0.6–1.05 m.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_kinematics import emit, machine  # noqa: E402
from trace_releases import start_scenario  # noqa: E402

SPEED_BANDS = ((0.0, 0.5), (0.5, 2.0), (2.0, 5.0), (5.0, float("inf")))  # m/s
STRADDLE_M = 0.8  # |offset| beyond this: a car's side over the lane line (1.8 m, 3.2-m lane)
EVERY_S = 0.5  # sampled this often (simulated s)


def sample(sim, learned: set[str]) -> list[tuple]:
    """(vehicle, learned?, lane, offset m, speed m/s) of every car on a normal lane now."""
    rows = []
    for vid in sim.vehicle.getIDList():
        lane = sim.vehicle.getLaneID(vid)
        if lane and not lane.startswith(":"):
            rows.append((vid, vid in learned, lane, sim.vehicle.getLateralLanePosition(vid),
                         sim.vehicle.getSpeed(vid)))
    return rows


def offset_table(samples: list[tuple]) -> dict:
    """Per driver ("learned", "sumo") and speed band: samples, |offset| p50 / p90 / p99
    (m) and the share beyond STRADDLE_M (``samples``: as :func:`sample`'s rows)."""
    out: dict = {}
    for name, who in (("learned", True), ("sumo", False)):
        off = np.array([abs(r[3]) for r in samples if r[1] == who])
        speed = np.array([r[4] for r in samples if r[1] == who])
        bands = {}
        for lo, hi in SPEED_BANDS:
            m = (speed >= lo) & (speed < hi) if len(speed) else np.zeros(0, bool)
            bands[f"{lo:g}-{hi:g} m/s"] = ({"samples": int(m.sum())} if not m.any() else {
                "samples": int(m.sum()),
                "abs_offset_p50_p90_p99_m": np.round(np.percentile(off[m], [50, 90, 99]),
                                                     2).tolist(),
                "share_beyond_straddle": round(float(np.mean(off[m] > STRADDLE_M)), 4)})
        out[name] = bands
    return out


def retakes_on_edge(timeline: list[list[tuple]]) -> list[dict]:
    """The takeovers that follow a handoff on the same edge: vehicle, time index and the
    |offset| (m) it was taken at (``timeline``: :func:`sample`'s rows at each instant)."""
    last: dict[str, tuple] = {}
    handed: dict[str, str] = {}
    found = []
    for k, rows in enumerate(timeline):
        for vid, learned, lane, off, _ in rows:
            edge = lane.rsplit("_", 1)[0]
            before = last.get(vid)
            if before is not None and before[0] and not learned:
                handed[vid] = before[1]
            if before is not None and not before[0] and learned and handed.get(vid) == edge:
                found.append({"vehicle": vid, "instant": k, "abs_offset_m": round(abs(off), 2)})
            last[vid] = (learned, edge)
    return found


def probe(scenario: str, end: float, seed: int, takeover: float, ahead: bool) -> dict:
    from kigras_sumo.guard import GuardConfig
    from kigras_sumo.sumo.controller import attach
    from kigras_sumo.sumo.run import SUBLANE_M

    sim = start_scenario(scenario, seed, SUBLANE_M)
    ctl = attach(sim, guard=GuardConfig(), fraction=takeover, seed=seed, ahead=ahead)
    every = max(round(EVERY_S / sim.simulation.getDeltaT()), 1)
    timeline, k = [], 0
    try:
        while sim.simulation.getTime() < end - 1e-9:
            sim.simulationStep()
            k += 1
            if k % every == 0:
                timeline.append(sample(sim, set(ctl.driven)))
    finally:
        ctl.detach()
        sim.close()
    retaken = retakes_on_edge(timeline)
    offsets = [r["abs_offset_m"] for r in retaken]
    return {"offsets": offset_table([r for rows in timeline for r in rows]),
            "retaken_on_the_handoff_edge": len(retaken),
            "their_abs_offset_p50_p90_m": (np.round(np.percentile(offsets, [50, 90]), 2)
                                           .tolist() if offsets else None)}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scenario", help="a folder of scenarios/")
    ap.add_argument("--end", type=float, default=1800.0, help="simulated s")
    ap.add_argument("--seed", type=int, default=3)
    ap.add_argument("--takeover", type=float, default=0.5)
    ap.add_argument("--ahead", action="store_true", help="as `kigras-sumo run --ahead`")
    ap.add_argument("--out", type=Path)
    args = ap.parse_args()
    emit({"tool": "probe_lane_offset", "machine": machine(), "scenario": args.scenario,
          "end_s": args.end, "seed": args.seed, "ahead": args.ahead,
          **probe(args.scenario, args.end, args.seed, args.takeover, args.ahead)}, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
