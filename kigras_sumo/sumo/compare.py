"""``kigras-sumo compare``: the same demand driven by KiGRAS and by SUMO's Krauss, IDM, EIDM.

Every (driver, seed) is an independent SUMO run in its own process (libsumo runs one
simulation per process; the runs use every core). Rule-based drivers are chosen with
``--default.carfollowmodel`` (the scenarios' vTypes name no model of their own); KiGRAS
takes over every car after its first second (SUMO's Krauss drives that second and any
released vehicle). Each run writes SUMO's tripinfo and SSM outputs (TTC, DRAC, PET) into
its folder and samples, at every step, the speed and acceleration of every vehicle (jerk
from consecutive accelerations) and, every second, each vehicle's time headway to its
leader — the distributions an FCD output would give, without writing gigabytes of XML.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from kigras_sumo.constants import DT_LOG
from kigras_sumo.parallel import process_pool
from kigras_sumo.sumo.run import COLLISIONS
from kigras_sumo.sumo.stats import new_collisions, trip_summary

DRIVERS = {"kigras": "Krauss", "kigras_guard": "Krauss", "krauss": "Krauss", "idm": "IDM",
           "eidm": "EIDM"}  # driver → SUMO's model for the vehicles it does not drive
HIST_BINS = {"speed": np.linspace(0, 30, 61), "acceleration": np.linspace(-8, 8, 65),
             "jerk": np.linspace(-20, 20, 81), "time_headway": np.linspace(0, 6, 61)}


@dataclass(frozen=True)
class CompareRun:
    """One (driver, seed) run of ``config`` for ``end`` simulated seconds into ``out``."""

    config: Path
    driver: str
    seed: int
    end: float
    out: Path
    model: Path | None = None


def sumo_args(run: CompareRun) -> list[str]:
    return ["sumo", "-c", str(run.config), "--seed", str(run.seed), "--end", str(run.end),
            "--step-length", str(DT_LOG), "--no-step-log", "true", "--no-warnings", "true",
            "--default.carfollowmodel", DRIVERS[run.driver],
            "--tripinfo-output", str(run.out / "tripinfo.xml"),
            "--device.ssm.probability", "1", "--device.ssm.measures", "TTC DRAC PET",
            "--device.ssm.file", str(run.out / "ssm.xml"), *COLLISIONS]


class _Samples:
    """Histogram counts of the sampled quantities, accumulated step by step."""

    def __init__(self) -> None:
        self.counts = {k: np.zeros(len(b) - 1, np.int64) for k, b in HIST_BINS.items()}
        self.last_accel: dict[str, float] = {}
        self.speed_sum, self.speed_n = 0.0, 0

    def add(self, name: str, values: np.ndarray) -> None:
        b = HIST_BINS[name]
        self.counts[name] += np.histogram(np.clip(values, b[0], b[-1] - 1e-9), b)[0]

    def step(self, sim, every_second: bool) -> None:
        ids = sim.vehicle.getIDList()
        v = np.array([sim.vehicle.getSpeed(i) for i in ids])
        a = np.array([sim.vehicle.getAcceleration(i) for i in ids])
        self.add("speed", v)
        self.speed_sum, self.speed_n = self.speed_sum + float(v.sum()), self.speed_n + len(v)
        self.add("acceleration", a)
        prev = np.array([self.last_accel.get(i, np.nan) for i in ids])
        self.add("jerk", ((a - prev) / DT_LOG)[np.isfinite(prev)])
        self.last_accel = dict(zip(ids, a, strict=True))
        if every_second:
            th = [lead[1] / s for i, s in zip(ids, v, strict=True) if s > 1.0
                  and (lead := sim.vehicle.getLeader(i, 100.0)) and lead[0]]
            self.add("time_headway", np.array(th))


def run_one(run: CompareRun) -> dict:
    """Run it (in this process) and return its summary; never raises for a SUMO error."""
    import libsumo as sim
    import torch

    torch.set_num_threads(1)
    run.out.mkdir(parents=True, exist_ok=True)
    samples, ctl, collisions, pairs = _Samples(), None, 0, set()
    try:
        sim.start(sumo_args(run))
        if run.driver.startswith("kigras"):
            from kigras_sumo.guard import GuardConfig
            from kigras_sumo.load import load_model
            from kigras_sumo.sumo.controller import attach

            guard = GuardConfig() if run.driver == "kigras_guard" else None
            ctl = attach(sim, load_model(run.model), fraction=1.0, seed=run.seed, guard=guard)
        k = 0
        while sim.simulation.getMinExpectedNumber() > 0 and sim.simulation.getTime() < run.end:
            sim.simulationStep()
            new, pairs = new_collisions(sim, pairs)
            collisions += len(new)
            samples.step(sim, k % 10 == 0)
            k += 1
        if ctl is not None:
            ctl.detach()
        simulated = sim.simulation.getTime()
    except Exception as e:  # noqa: BLE001 - one failed run is reported, not fatal
        return {"driver": run.driver, "seed": run.seed, "error": str(e)}
    finally:
        sim.close()
    return {"driver": run.driver, "seed": run.seed, "simulated_s": simulated,
            "collisions": collisions,
            "mean_speed_mps": samples.speed_sum / max(samples.speed_n, 1),
            "trips": trip_summary(run.out / "tripinfo.xml", set()).get("sumo", {}),
            "ssm": ssm_summary(run.out / "ssm.xml"),
            "kigras": None if ctl is None else {"driven": ctl.counters.driven,
                                                "decisions": ctl.counters.decisions,
                                                "guarded": ctl.counters.guarded,
                                                "junction_handoffs": ctl.counters.handoffs,
                                                "releases": dict(ctl.counters.releases)},
            "histograms": {k: v.tolist() for k, v in samples.counts.items()}}


def ssm_summary(path: Path) -> dict:
    """Conflicts of SUMO's SSM device: how many, and how many with min TTC < 1.5 s,
    max DRAC > 3.4 m/s² and PET < 1 s (common critical thresholds)."""
    out = {"conflicts": 0, "ttc_below_1_5s": 0, "drac_above_3_4": 0, "pet_below_1s": 0}
    if not path.is_file():
        return out
    for _, el in ET.iterparse(path):
        if el.tag != "conflict":
            continue
        out["conflicts"] += 1
        for tag, key, test in (("minTTC", "ttc_below_1_5s", lambda x: x < 1.5),
                               ("maxDRAC", "drac_above_3_4", lambda x: x > 3.4),
                               ("PET", "pet_below_1s", lambda x: x < 1.0)):
            node = el.find(tag)
            value = node.get("value") if node is not None else None
            try:
                out[key] += bool(value not in (None, "NA") and test(float(value)))
            except ValueError:
                pass
        el.clear()
    return out


def compare(config: Path, drivers: list[str], seeds: int, end: float, out: Path,
            model: Path | None = None, workers: int = 1, progress=None) -> list[dict]:
    """Every (driver, seed) run, ``workers`` at a time; their summaries in run order."""
    out = out.resolve()  # SUMO resolves relative output paths against the config's folder
    runs = [CompareRun(config, d, s, end, out / f"{d}_s{s}", model)
            for d in drivers for s in range(seeds)]
    results = []
    with process_pool(workers) as pool:
        for r in pool.map(run_one, runs):
            results.append(r)
            if progress is not None:
                progress(1)
    return results


COLUMNS = [("trips", "trips", "{:.0f}"), ("travel time (s)", "mean_duration_s", "{:.1f}"),
           ("mean speed (m/s)", "mean_speed_mps", "{:.2f}"), ("time loss (s)", "mean_time_loss_s",
                                                        "{:.1f}"),
           ("collisions", "collisions", "{:.1f}"), ("SSM conflicts", "conflicts", "{:.1f}"),
           ("TTC < 1.5 s", "ttc_below_1_5s", "{:.1f}"), ("DRAC > 3.4", "drac_above_3_4",
                                                         "{:.1f}"),
           ("PET < 1 s", "pet_below_1s", "{:.1f}")]


def table(results: list[dict]) -> dict[str, dict[str, tuple[float, float]]]:
    """driver → column → (mean, std) over its seeds (failed runs left out)."""
    out: dict[str, dict[str, list[float]]] = {}
    for r in results:
        if "error" in r:
            continue
        # the speed over every vehicle-step: tripinfo's routeLength counts moveToXY jumps
        flat = {**r["trips"], **r["ssm"], "collisions": r["collisions"],
                "mean_speed_mps": r["mean_speed_mps"]}
        row = out.setdefault(r["driver"], {})
        for _, key, _ in COLUMNS:
            row.setdefault(key, []).append(float(flat.get(key, np.nan)))
    return {d: {k: (float(np.nanmean(v)), float(np.nanstd(v))) for k, v in row.items()}
            for d, row in out.items()}


def report(results: list[dict], scenario: str, end: float) -> str:
    """The driver × measure table (mean ± std over seeds) and the failed runs."""
    seeds = max((r["seed"] for r in results), default=0) + 1
    lines = [f"# {scenario}: {end:.0f} s of traffic, {seeds} seed(s) per driver\n",
             "| driver | " + " | ".join(c[0] for c in COLUMNS) + " |",
             "|---|" + "---|" * len(COLUMNS)]
    for d, row in table(results).items():
        cells = [(fmt.format(row[k][0]) + (f" ± {fmt.format(row[k][1])}" if seeds > 1 else ""))
                 for _, k, fmt in COLUMNS]
        lines.append(f"| {d} | " + " | ".join(cells) + " |")
    failed = [r for r in results if "error" in r]
    lines += [""] + [f"- {r['driver']} seed {r['seed']} failed: {r['error']}" for r in failed]
    lines.append("\nDistributions (speed, acceleration, jerk, time headway): distributions.png")
    return "\n".join(lines) + "\n"
