"""Real NGSIM windows driven inside SUMO: rule-based car-following or KiGRAS co-simulation.

Each recorded window ``…_T-1.xml`` has a SUMO package ``…_I-1-1/`` (same ids, same
coordinates; ``../shared/data/README.md``). One run: every vehicle enters at 0.1 s
(``--insertion-checks none``); until the window's ``current`` step every logged vehicle is
held at its logged pose and speed (``moveToXY`` + ``setPreviousSpeed``); from then on the
vehicles valid at ``current`` are driven — by SUMO's car-following model (its lane-change
model too), or by the KiGRAS controller — and the others keep being replayed from the log
(removed while the log does not have them, put back when it does). The driven vehicles'
states are recorded at 10 Hz, as a rollout of the scene for the realism metrics.
"""

from __future__ import annotations

import re
import tempfile
from pathlib import Path

import numpy as np

from kigras_sumo.constants import DT_LOG
from kigras_sumo.geometry import (
    centre_to_front,
    front_to_centre,
    sumo_angle_to_yaw,
    yaw_to_sumo_angle,
)
from kigras_sumo.sumo.run import COLLISIONS
from kigras_sumo.types import Scene

CAR_FOLLOWING = {"sumo_krauss": "Krauss", "sumo_idm": "IDM", "sumo_eidm": "EIDM",
                 "sumo_kigras": "Krauss"}


def package_of(source: str | Path) -> Path | None:
    """The SUMO package (.sumo.cfg) of a recorded CommonRoad window, if there is one."""
    src = Path(source)
    m = re.match(r"^(.*)_T-1$", src.stem)
    if m is None:
        return None
    name = f"{m.group(1)}_I-1-1"
    cfg = src.parents[2] / "sumo" / src.parent.name / name / f"{name}.sumo.cfg"
    return cfg if cfg.is_file() else None


def _place(sim, vid: str, scene: Scene, row: int, t: int) -> None:
    tr = scene.agents
    front = centre_to_front(tr.xy[row, t], tr.yaw[row, t], tr.length[row])
    sim.vehicle.moveToXY(vid, "", -1, float(front[0]), float(front[1]),
                         float(yaw_to_sumo_angle(tr.yaw[row, t])), keepRoute=2)
    sim.vehicle.setPreviousSpeed(vid, float(np.nan_to_num(tr.speed[row, t])))


def _replay(sim, scene: Scene, rows: dict[str, int], t: int, routes: dict[str, str],
            present: set[str]) -> None:
    """Hold every replayed vehicle of ``rows`` at its logged state of step t (adding it
    back or removing it as the log has it or not)."""
    valid = scene.agents.valid[:, t]
    for vid, row in rows.items():
        try:
            if valid[row]:
                if vid not in present:
                    sim.vehicle.add(vid, routes[vid], departSpeed="0")
                _place(sim, vid, scene, row, t)
            elif vid in present:
                sim.vehicle.remove(vid)
        except Exception:  # noqa: BLE001 - a vehicle SUMO will not place stays as it is
            pass


def drive_window(scene: Scene, cfg: Path, method: str, current: int, seed: int = 0,
                 model=None) -> tuple[np.ndarray, np.ndarray]:
    """One SUMO run of the window: states (D, F, 4) of the driven agents (D,) from step
    ``current`` to the end (NaN where SUMO no longer has them)."""
    import libsumo as sim

    tr = scene.agents
    driven = np.nonzero(tr.valid[:, current])[0]
    ids = [str(i) for i in tr.agent_id]
    with tempfile.TemporaryDirectory() as tmp:
        sim.start(["sumo", "-c", str(cfg), "--seed", str(seed), "--no-step-log", "true",
                   "--no-warnings", "true", "--verbose", "false", "--ignore-route-errors",
                   "true", "--insertion-checks", "none", "--lanechange-output",
                   f"{tmp}/lc.txt", "--default.carfollowmodel", CAR_FOLLOWING[method],
                   *COLLISIONS])
        try:
            return _run(sim, scene, ids, driven, current, method, seed, model), driven
        finally:
            sim.close()


def _run(sim, scene, ids, driven, current, method, seed, model) -> np.ndarray:
    tr = scene.agents
    for _ in range(10):  # everyone departs at 0.1 s and is in after the second step
        sim.simulationStep()
        if sim.vehicle.getIDCount():
            break
    present = set(sim.vehicle.getIDList())
    routes = {}
    for vid in present:
        routes[vid] = f"kigras_route_{vid}"
        sim.route.add(routes[vid], sim.vehicle.getRoute(vid))
    rows = {v: i for i, v in enumerate(ids) if v in present}
    replayed = {v: r for v, r in rows.items() if r not in set(driven.tolist())}
    if method == "sumo_kigras":
        from kigras_sumo.sumo.controller import attach

        pattern = "^(" + "|".join(re.escape(ids[i]) for i in driven) + ")$"
        ctl = attach(sim, model, ids=pattern, seed=seed, history_s=DT_LOG * current,
                     junctions="kigras")  # the model's own rollout, junctions included
    out = np.full((len(driven), tr.num_steps - current, 4), np.nan)
    for t in range(tr.num_steps):  # a move takes effect in the next step: command, then step
        _replay(sim, scene, rows if t <= current else replayed, t, routes,
                set(sim.vehicle.getIDList()))
        sim.simulationStep()  # SUMO is now at scene step t
        if t >= current:
            live = set(sim.vehicle.getIDList())
            for k, row in enumerate(driven):
                if ids[row] in live:
                    out[k, t - current] = _state(sim, ids[row], tr.length[row])
    if method == "sumo_kigras":
        ctl.detach()
    return out


def _state(sim, vid: str, length: float) -> np.ndarray:
    yaw = float(sumo_angle_to_yaw(sim.vehicle.getAngle(vid)))
    xy = front_to_centre(np.array(sim.vehicle.getPosition(vid)), yaw, length)
    return np.array([xy[0], xy[1], yaw, sim.vehicle.getSpeed(vid)])


def sumo_rollouts(scene: Scene, cfg: Path, method: str, current: int, rollouts: int,
                  model=None) -> tuple[np.ndarray, np.ndarray]:
    """R runs with seeds 0 … R − 1: states (R, D, F, 4) and the driven agents (D,).

    Every run is a child process: libsumo holds one simulation per process, and a
    second co-simulation run in the same process (the controller attached) fails inside
    SUMO's step in 1.28 ("This is not a string vector-option", or a crash)."""
    runs = [_in_child(drive_window, scene, cfg, method, current, seed, model)
            for seed in range(rollouts)]
    return np.stack([r[0] for r in runs]), runs[0][1]


def _child(conn, fn, args) -> None:
    try:
        conn.send(("ok", fn(*args)))
    except Exception as e:  # noqa: BLE001 - handed to the parent
        conn.send(("error", f"{type(e).__name__}: {e}"))
    finally:
        conn.close()


PRELOAD = ["kigras_sumo.sumo.replay", "kigras_sumo.sumo.controller", "kigras_sumo.load"]


def _in_child(fn, *args):
    """fn(*args) in a fresh child process; the arguments and the result are pickled.

    Children come from a fork server (its modules preloaded, so a child starts in
    milliseconds), never from a fork of this process: once torch has run here its OpenMP
    thread pool exists, and a forked child that runs torch deadlocks in it or crashes
    (the "SUMO process died (exit code -11)" of earlier sumo_kigras runs).
    """
    import multiprocessing as mp

    ctx = mp.get_context("forkserver")
    ctx.set_forkserver_preload(PRELOAD)
    parent, child = ctx.Pipe(duplex=False)
    proc = ctx.Process(target=_child, args=(child, fn, args))
    proc.start()
    child.close()
    try:
        status, value = parent.recv()
    except EOFError:
        status, value = "died", None
    proc.join()
    if status == "died":
        status, value = "error", f"the SUMO process died (exit code {proc.exitcode})"
    if status != "ok":
        raise RuntimeError(f"SUMO run of {Path(args[1]).name} failed: {value}")
    return value
