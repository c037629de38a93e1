"""Every example configuration SUMO ships, under the plugin: real cities, a motorway, demos.

    python tools/sumo_examples.py WORK_DIR [--names fkk_in,grid6] [--span 600] [--ahead]
        [--takeover 0.5] [--out F]

SUMO's wheel carries ``$SUMO_HOME/tools/game``: the configs of its traffic-light game and
demos — Ingolstadt (``fkk_in``, a gzipped network), Braunschweig (``bs3d``, ``fokr_bs_demo``:
a city hour from 15:00:00 with bicycles and pedestrians), Berlin's A10 motorway
(``A10KW``, OSM, 0.5 s step), an on-ramp in a jam (``ramp``), a corridor, grids with
unregulated junctions (``grid6``), demand-responsive buses (``DRT``), rail. None was made for
the plugin: they are where the thirty-first session found a gzipped network and a
config SUMO refuses stopping ``run`` with a traceback, a libsumo segfault before
unregulated junctions, and a config beginning at 15:00:00 read as 29,546× real time.

The folder is copied to ``WORK_DIR/game`` (the configs write outputs beside themselves);
each config then runs as ``kigras-sumo run CONFIG --takeover F --guard --no-fcd`` in a
child process (a crash is a row: its return code, not the end of the sweep), to the
config's end or ``--span`` s after its begin, whichever is first, at the plugin's 0.1 s
step. Prints JSON: one row per config — return code, the last line of stderr where it
failed, and the summary's figures.
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
from pathlib import Path

from bench_kinematics import emit, machine

FIGURES = ("simulated_s", "wall_s", "vehicles_driven", "decisions", "junction_handoffs",
           "model_distance_share", "collisions_all", "collisions_driven",
           "collisions_driven_per_1000_km", "overlaps_driven", "driven_distance_km",
           "teleports", "route_completion", "releases", "undrivable_selected",
           "controller_errors")


def game_dir() -> Path:
    import sumo

    return Path(sumo.SUMO_HOME) / "tools" / "game"


def configs(folder: Path, names: list[str] | None) -> list[Path]:
    """The folder's enabled ``*.sumocfg`` (``names``: those only, in that order)."""
    if names:
        return [folder / f"{n}.sumocfg" for n in names]
    return sorted(folder.glob("*.sumocfg"))


def end_of(cfg: Path, span: float) -> float:
    """SUMO's end time (s) for a run of at most ``span`` s from the config's begin."""
    from kigras_sumo.sumo.record import config_begin, config_time

    return min(config_time(cfg, "end", float("inf")), config_begin(cfg) + span)


def run_one(cfg: Path, out: Path, span: float, takeover: float, ahead: bool) -> dict:
    """One config in a child ``kigras-sumo run``; its row."""
    cmd = [sys.executable, "-m", "kigras_sumo.cli", "run", str(cfg), "--takeover",
           str(takeover), "--guard", "--no-fcd", "--end", f"{end_of(cfg, span):g}", "--out",
           str(out), *(["--ahead"] if ahead else [])]
    done = subprocess.run(cmd, cwd=cfg.parent, capture_output=True, text=True)
    row = {"config": cfg.stem, "returncode": done.returncode}
    if done.returncode != 0:
        lines = done.stderr.strip().splitlines()
        row["error"] = lines[-1] if lines else ""
    summary = out / "summary.json"
    if done.returncode == 0 and summary.is_file():
        s = json.loads(summary.read_text())
        row.update({k: s.get(k) for k in FIGURES})
    return row


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("work", type=Path)
    ap.add_argument("--names", help="comma-separated config names (default: all)")
    ap.add_argument("--span", type=float, default=600.0, help="simulated s at most per config")
    ap.add_argument("--takeover", type=float, default=0.5)
    ap.add_argument("--ahead", action="store_true")
    ap.add_argument("--out", type=Path)
    args = ap.parse_args()
    folder = args.work / "game"
    if not folder.is_dir():
        shutil.copytree(game_dir(), folder)
    rows = []
    for cfg in configs(folder, args.names.split(",") if args.names else None):
        print(f"{cfg.name} …", file=sys.stderr, flush=True)
        rows.append(run_one(cfg, args.work / "runs" / cfg.stem, args.span, args.takeover,
                            args.ahead))
    emit({"benchmark": "sumo_examples", "machine": machine(), "span_s": args.span,
          "takeover": args.takeover, "ahead": args.ahead, "rows": rows}, args.out)


if __name__ == "__main__":
    main()
