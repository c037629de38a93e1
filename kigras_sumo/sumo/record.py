"""Record SUMO's own drivers as Scenes: ``kigras-sumo record SCENARIO.sumocfg --out DIR``.

SUMO runs at DT_LOG under libsumo (one simulation per process); after a warm-up, every
``stride`` steps a window of ``window`` steps (default 9.1 s = 1.1 s history + 8 s) becomes
a Scene: every vehicle and person seen in it as agents (centre, yaw, speed, size, type),
the signal state of every lane from the traffic lights' link states, and as each agent's
route the lanes of its route edges (and the junction lanes between them) over the window.
Options diversify the behaviour: car-following model, Krauss imperfection sigma, speed
factor spread, seed.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from kigras_sumo.constants import DT_LOG
from kigras_sumo.data.scene_io import save_scene
from kigras_sumo.data.sumo_network import SumoNetwork, read_network
from kigras_sumo.errors import DataError
from kigras_sumo.parallel import process_pool, shared
from kigras_sumo.sumo.world import LiveAgents, read_agents, read_signals, route_lanes
from kigras_sumo.types import AgentTracks, Scene


@dataclass(frozen=True)
class RecordConfig:
    """What to record: ``duration`` s after ``warmup`` s; windows of ``window`` steps every
    ``stride`` steps; SUMO options (``car_following``: Krauss / IDM / EIDM …, ``sigma``:
    Krauss imperfection for every vType, ``speed_dev``: speed-factor spread, ``seed``)."""

    duration: float = 600.0
    warmup: float = 60.0
    window: int = 91
    stride: int = 91
    car_following: str | None = None
    sigma: float | None = None
    speed_dev: float | None = None
    seed: int = 0

    def __post_init__(self) -> None:
        if self.window < 2 or self.stride < 1 or self.duration <= 0 or self.warmup < 0:
            raise ValueError("RecordConfig: window ≥ 2, stride ≥ 1, duration > 0, warmup ≥ 0")


def network_of(cfg: Path) -> Path:
    """The .net.xml a .sumocfg names (relative to the config's folder)."""
    try:
        root = ET.parse(cfg).getroot()
    except (OSError, ET.ParseError) as e:
        raise DataError(cfg, f"cannot read the SUMO configuration: {e}") from None
    node = root.find("./input/net-file")
    if node is None or not node.get("value"):
        raise DataError(cfg, "the configuration names no net-file")
    net = (cfg.parent / node.get("value")).resolve()
    if not net.is_file():
        raise DataError(cfg, f"its net-file {net} does not exist")
    return net


def start_sumo(sim, cmd: list[str], cfg: Path) -> None:
    """``sim.start(cmd)`` (libsumo or traci); a configuration SUMO refuses (an option this
    binary lacks, such as sumo-gui's ``osg-view``; a route file that fails to load) raises
    DataError naming ``cfg`` — SUMO has printed its own reason on stderr already."""
    try:
        sim.start(cmd)
    except Exception as e:  # libsumo: TraCIException; traci: FatalTraCIError
        why = str(e).strip().rstrip(".") or type(e).__name__
        raise DataError(cfg, f"SUMO could not load it, for the reason SUMO printed above "
                             f"({why})") from None


def config_step_length(cfg: Path) -> float:
    """The step length (s) a .sumocfg asks for: its ``<time><step-length>``, or SUMO's
    default of 1 s (:func:`config_time`)."""
    return config_time(cfg, "step-length", 1.0)


def sumo_time(text: str) -> float:
    """A SUMO time value in s: seconds (``54000``, ``0.5``) or ``[[D:]H:]M:S`` clock time
    (``15:0:0``, as in SUMO's own tools/game/fokr_bs_demo). Raises ValueError."""
    parts = [float(p) for p in text.strip().split(":")]
    if len(parts) > 4:
        raise ValueError(f"not a SUMO time: {text!r}")
    return sum(p * w for p, w in zip(reversed(parts), (1.0, 60.0, 3600.0, 86400.0),
                                     strict=False))


def config_time(cfg: Path, key: str, default: float) -> float:
    """A time (s) a .sumocfg sets in ``<time>`` (``begin``, ``end``), or ``default`` where
    it sets none (a config :func:`network_of` has read already; an unreadable value reads
    as the default)."""
    try:
        node = ET.parse(cfg).getroot().find(f"./time/{key}")
        return sumo_time(node.get("value")) if node is not None else default
    except (OSError, ET.ParseError, TypeError, ValueError):
        return default


def config_begin(cfg: Path) -> float:
    """The simulated time (s) a .sumocfg begins at: its ``<time><begin>``, or 0."""
    return config_time(cfg, "begin", 0.0)


def sumo_command(cfg: Path, rc: RecordConfig) -> list[str]:
    cmd = ["sumo", "-c", str(cfg), "--step-length", str(DT_LOG), "--seed", str(rc.seed),
           "--no-step-log", "true", "--no-warnings", "true", "--duration-log.disable", "true"]
    if rc.car_following:
        cmd += ["--default.carfollowmodel", rc.car_following]
    if rc.speed_dev is not None:
        cmd += ["--default.speeddev", str(rc.speed_dev)]
    return cmd


@dataclass
class _Buffer:
    """The steps of the window being recorded."""

    steps: list[LiveAgents]
    signals: list[np.ndarray]
    routes: dict[str, set[int]]


def _window_scene(buf: _Buffer, net: SumoNetwork, source: str, site: str, t0: float) -> Scene:
    ids = sorted({i for s in buf.steps for i in s.ids})
    row = {i: k for k, i in enumerate(ids)}
    a, t = len(ids), len(buf.steps)
    xy, yaw, speed = np.full((a, t, 2), np.nan), np.full((a, t), np.nan), np.full((a, t), np.nan)
    length, width, kind = np.zeros(a), np.zeros(a), np.zeros(a, np.int8)
    valid = np.zeros((a, t), bool)
    for k, s in enumerate(buf.steps):
        r = np.array([row[i] for i in s.ids], dtype=np.int64)
        w = s.world
        xy[r, k], yaw[r, k], speed[r, k], valid[r, k] = w.xy, w.yaw, w.speed, True
        length[r], width[r], kind[r] = w.length, w.width, w.agent_type
    routes = np.zeros((a, len(net.roadmap.lane_ids)), bool)
    for i, lanes in buf.routes.items():
        if i in row and lanes:
            routes[row[i], list(lanes)] = True
    tracks = AgentTracks(np.array(ids, dtype=str), xy, yaw, speed, length, width, kind, valid,
                         dt=DT_LOG, t_start=t0)
    return Scene(tracks, net.roadmap, np.stack(buf.signals, axis=1), routes, source, site)


def _step_into(sim, net: SumoNetwork, buf: _Buffer) -> None:
    live = read_agents(sim)
    buf.steps.append(live)
    buf.signals.append(read_signals(sim, net))
    for vid in live.ids[~live.person]:
        buf.routes.setdefault(str(vid), set()).update(route_lanes(sim, net, str(vid)).tolist())


def record(cfg: Path, out_dir: Path, rc: RecordConfig = RecordConfig(),
           progress: Callable[[float], None] | None = None) -> list[Path]:
    """Run the scenario and write its windows as ``out_dir/<site>_s<seed>_<t>.npz``."""
    import libsumo as sim

    cfg = Path(cfg)
    net = read_network(network_of(cfg))
    site = cfg.name.removesuffix(".sumocfg")
    start_sumo(sim, sumo_command(cfg, rc), cfg)
    written: list[Path] = []
    try:
        if rc.sigma is not None:
            for vt in sim.vehicletype.getIDList():
                sim.vehicletype.setImperfection(vt, rc.sigma)
        warm = round(rc.warmup / DT_LOG)
        total = round(rc.duration / DT_LOG)
        for _ in range(warm):
            sim.simulationStep()
        for _ in range(0, total - rc.window + 1, rc.stride):
            t0 = sim.simulation.getTime()
            buf = _Buffer([], [], {})
            for _ in range(rc.window):
                _step_into(sim, net, buf)
                sim.simulationStep()
            for _ in range(rc.stride - rc.window):
                sim.simulationStep()
            source = f"{site}_s{rc.seed}_t{t0:07.1f}"
            if any(len(s.ids) for s in buf.steps):  # an empty road makes no scene
                written.append(save_scene(_window_scene(buf, net, source, site, t0),
                                          out_dir / f"{source}.npz"))
            if progress is not None:
                progress(rc.stride * DT_LOG)
    finally:
        sim.close()
    return written


def _record_job(job: tuple[Path, int]) -> dict:
    """One (scenario, seed) run in its own process: libsumo holds one simulation each."""
    import time
    from dataclasses import replace

    out_dir, rc = shared()
    cfg, seed = job
    start = time.perf_counter()
    try:
        files = record(cfg, out_dir, replace(rc, seed=seed))
    except DataError as e:
        return {"scenario": str(cfg), "seed": seed, "error": str(e)}
    except Exception as e:  # one failed run must not take the others down
        return {"scenario": str(cfg), "seed": seed,
                "error": f"{cfg}: seed {seed}: {type(e).__name__}: {e}"}
    return {"scenario": str(cfg), "seed": seed, "scenes": len(files),
            "simulated_s": rc.warmup + rc.duration, "wall_s": time.perf_counter() - start}


def record_many(configs: list[Path], seeds: list[int], out_dir: Path, rc: RecordConfig,
                workers: int, progress: Callable[[int], None] | None = None) -> list[dict]:
    """Record every scenario × seed, ``workers`` simulations at a time (one per process)."""
    jobs = [(Path(c), s) for c in configs for s in seeds]
    rows = []
    with process_pool(max(2, min(workers, len(jobs))), (out_dir, rc)) as pool:
        for row in pool.map(_record_job, jobs):
            rows.append(row)
            if progress is not None:
                progress(1)
    return rows
