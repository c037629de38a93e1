"""What the model does when it sees SUMO's cars half a second late: the information a
decision computed a round ahead would have (in another process, while SUMO steps).

    python tools/stale_others.py SCENARIO.sumocfg [--predict cv|hold] [kigras-sumo run options]

Runs ``kigras-sumo run`` with the *model's* tokens built from a world in which every
vehicle and person the plugin does not drive is where it was at the previous decision
instant — moved on by 0.5 s at its speed and heading then (``--predict cv``, the default)
or left there (``hold``); the learned cars are where they are (a round ahead, their next
states are known: CTRA of their own actions). The guard reads the world as it is, as it
would in such a design. A vehicle not seen at the previous instant is where it is. Writes
the run's ``summary.json`` with ``stale_others`` added: the predicted positions' error
(m) against the true ones, over every predicted agent of every round, and the counts.
Nothing of the package changes: the in-process model's ``build_tokens`` and
``token_batch`` (``sumo/ahead.py``) are wrapped in this process only. ``run --ahead``
is this design built; this tool measured it first.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

import kigras_sumo.sumo.ahead as ahead
import kigras_sumo.sumo.controller as controller
from kigras_sumo.atomic import atomic_write
from kigras_sumo.constants import DT_MODEL
from kigras_sumo.sumo.ahead import moved_on
from kigras_sumo.tokens import WorldState


def predicted(world: WorldState, ids: np.ndarray, rows: np.ndarray, before: dict,
              how: str) -> tuple[WorldState, np.ndarray]:
    """``world`` (N agents, ``ids``) with every agent that is not driven (``rows``: exact)
    and is in ``before`` (id → (x, y, yaw, v) at the previous instant) at its state then,
    moved on DT_MODEL at constant velocity (``how`` "cv") or held ("hold"); and the (n,)
    error (m) of those predicted positions against ``world``'s."""
    xy, yaw, speed = world.xy.copy(), world.yaw.copy(), world.speed.copy()
    driven = np.zeros(len(ids), bool)
    driven[rows] = True
    stale = [i for i, v in enumerate(ids.tolist()) if not driven[i] and v in before]
    if stale:
        s = np.array([before[ids[i]] for i in stale])  # (n, 4)
        then = WorldState(s[:, :2], s[:, 2], s[:, 3], world.length[stale], world.width[stale],
                          world.agent_type[stale], world.valid[stale])
        xy[stale] = moved_on(then, DT_MODEL if how == "cv" else 0.0).xy
        yaw[stale], speed[stale] = s[:, 2], s[:, 3]
    err = np.hypot(*(xy[stale] - world.xy[stale]).T) if stale else np.zeros(0)
    return WorldState(xy, yaw, speed, world.length, world.width, world.agent_type,
                      world.valid), err


class StaleTokens:
    """The wrappers: ``read_agents`` keeps the ids of the world read, ``build_tokens``
    builds the true tokens (returned: the guard's) and the stale ones (kept), and
    ``token_batch`` hands the model the stale ones of the same call."""

    def __init__(self, how: str) -> None:
        self.how, self.before, self.ids = how, {}, None
        self.pending: tuple = (None, None)
        self.errors: list[np.ndarray] = []
        self._read, self._build = controller.read_agents, ahead.build_tokens
        self._batch = ahead.token_batch

    def install(self) -> None:
        controller.read_agents, ahead.build_tokens = self.read, self.build
        ahead.token_batch = self.batch

    def read(self, *args, **kwargs):
        live = self._read(*args, **kwargs)
        self.ids = live.ids
        return live

    def build(self, world, rows, *args, **kwargs):
        true = self._build(world, rows, *args, **kwargs)
        stale_world, err = predicted(world, self.ids, np.asarray(rows), self.before, self.how)
        self.errors.append(err)
        self.pending = (true, self._build(stale_world, rows, *args, **kwargs))
        self.before = {v: (world.xy[i, 0], world.xy[i, 1], world.yaw[i], world.speed[i])
                       for i, v in enumerate(self.ids.tolist())}
        return true

    def batch(self, ts, prev):
        true, stale = self.pending
        return self._batch(stale if ts is true else ts, prev)

    def report(self) -> dict:
        err = np.concatenate(self.errors) if self.errors else np.zeros(0)
        stats = {"mean": err.mean(), **{f"p{q}": np.percentile(err, q) for q in (50, 95, 99)},
                 "max": err.max()} if len(err) else {}
        return {"predict": self.how, "rounds": len(self.errors), "predicted": int(len(err)),
                "error_m": {k: round(float(v), 3) for k, v in stats.items()}}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--predict", choices=("cv", "hold"), default="cv")
    args, rest = p.parse_known_args(argv)
    from kigras_sumo.cli import build_parser
    from kigras_sumo.cli import main as cli_main

    out = build_parser().parse_args(["run", *rest]).out
    stale = StaleTokens(args.predict)
    stale.install()
    status = cli_main(["run", *rest])
    path = Path(out) / "summary.json"
    summary = json.loads(path.read_text())
    summary["stale_others"] = stale.report()
    with atomic_write(path, "w") as f:
        json.dump(summary, f, indent=1)
    print(json.dumps(summary["stale_others"]))
    return status


if __name__ == "__main__":
    sys.exit(main())
