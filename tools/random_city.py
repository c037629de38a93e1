"""A user's network, not ours: a random ``netgenerate`` city with mixed traffic.

    python tools/random_city.py OUT_DIR [--seed 7] [--iterations 60] [--period 1.5] [--end 900]
    kigras-sumo run OUT_DIR/rand.sumocfg --takeover 0.5 --guard

Writes ``rand.net.xml`` (``netgenerate --rand``: odd angles, 2-lane roads, guessed
lights, bare bends whose inner lanes turn within a couple of metres), ``routes.rou.xml``
(``randomTrips.py``: one trip every ``period`` s to ``end``, a vType distribution of
cars, trucks, buses, motorcycles and bicycles) and ``rand.sumocfg`` with an ``<end>``
and no ``<step-length>`` — SUMO's 1 s, as most users' configs have it. Nothing of it is
tuned to the plugin: it is where the thirtieth session found that ``run`` ignored a
config's end, that a seeded fraction selected bicycles, that a nearer, faster box hid a
standing one from the guard, and that a learned car cannot follow a bend of radius 1.6 m
(``docs/benchmarks.md``). Prints the files written as JSON.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

TYPES = """<additional>
  <vTypeDistribution id="mix">
    <vType id="car" vClass="passenger" probability="0.7"/>
    <vType id="truck" vClass="truck" probability="0.1"/>
    <vType id="bus" vClass="bus" probability="0.05"/>
    <vType id="moto" vClass="motorcycle" probability="0.1"/>
    <vType id="bike" vClass="bicycle" probability="0.05"/>
  </vTypeDistribution>
</additional>
"""
CONFIG = """<configuration>
  <input>
    <net-file value="rand.net.xml"/>
    <route-files value="routes.rou.xml"/>
  </input>
  <time><end value="{end:g}"/></time>
</configuration>
"""


def random_city(out: Path, seed: int = 7, iterations: int = 60, period: float = 1.5,
                end: float = 900.0) -> dict:
    """Build the network, the trips and the config in ``out``; returns their paths."""
    import sumo

    home = Path(sumo.SUMO_HOME)
    out.mkdir(parents=True, exist_ok=True)
    net, routes, types = out / "rand.net.xml", out / "routes.rou.xml", out / "types.add.xml"
    _call([str(home / "bin" / "netgenerate"), "--rand", "--rand.iterations", str(iterations),
           "--seed", str(seed), "-L", "2", "--default.speed", "16", "--tls.guess", "true",
           "--junctions.join", "-o", str(net)])
    types.write_text(TYPES)
    _call([sys.executable, str(home / "tools" / "randomTrips.py"), "-n", str(net),
           "-o", str(out / "trips.xml"), "-r", str(routes), "--period", str(period),
           "--end", str(end), "--seed", str(seed), "--validate",
           "--trip-attributes", 'type="mix"', "--additional-file", str(types)])
    cfg = out / "rand.sumocfg"  # the vTypes travel in the routes: randomTrips copies them
    cfg.write_text(CONFIG.format(end=end))
    return {"config": str(cfg), "network": str(net), "routes": str(routes)}


def _call(cmd: list[str]) -> None:
    """Run a SUMO tool; its own message on failure, one line."""
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        tail = (done.stderr or done.stdout).strip().splitlines()[-1:]
        raise SystemExit(f"{Path(cmd[0]).name if cmd[0] != sys.executable else cmd[1]}: "
                         f"{tail[0] if tail else f'exit status {done.returncode}'}")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out", type=Path)
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--iterations", type=int, default=60, help="netgenerate's --rand.iterations")
    ap.add_argument("--period", type=float, default=1.5, help="s between trips")
    ap.add_argument("--end", type=float, default=900.0, help="the last departure and the "
                    "config's end, s")
    args = ap.parse_args()
    print(json.dumps(random_city(args.out, args.seed, args.iterations, args.period,
                                 args.end), indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
