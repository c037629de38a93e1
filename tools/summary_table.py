"""The markdown table of docs/benchmarks.md from ``kigras-sumo run`` summaries.

    python tools/summary_table.py out/run_a/summary.json docs/runs_gap/*.json

One row per summary, named by its folder (``…/NAME/summary.json``) or its file stem; with
several, a last row pools them: collisions with driven cars over all their driven km, and
the exact (Garwood) 95 % Poisson interval of that rate — a handful of collisions per run
cannot tell two codes apart that differ by less than it. Summaries that list their
collisions (``collision_events``) get a second table: collisions with selected cars by kind
(SUMO's type, collider -> victim: L learned, H SUMO through a junction, S SUMO's own car)
per run, and how many of each were between cars SUMO had on different lanes (a car
reaching over a line: what sumo/shadow.py is for).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from scipy.stats import chi2

HEADER = ("| run | driven | handoffs | model share of distance | collisions with driven (SUMO) / "
          "1,000 driven km | collisions while SUMO drove a selected car | box overlaps | route "
          "completion | stuck | lane_end | teleports | driven mean speed (m/s) | trips: time "
          "loss driven / SUMO (s) | real-time factor |\n" + "|---" * 14 + "|")


def _num(x, fmt: str) -> str:
    """``x`` formatted, or "–" where the run has no such figure (no car driven)."""
    return "–" if x is None else format(x, fmt)


def row(path: Path) -> str:
    """One table row of the summary at ``path`` (a run with no driven car: dashes)."""
    d = json.loads(path.read_text())
    name = path.parent.name if path.name == "summary.json" else path.stem
    rel, comp, trips = d["releases"], d["route_completion"], d["trips"]
    done = ("–" if comp is None else f"{comp * 100:.1f} %" if comp < 0.9995
            else "100 %")  # never rounded up to 100
    share, per_km = d.get("model_distance_share"), d.get("collisions_driven_per_1000_km")
    cells = [name, d["vehicles_driven"], d["junction_handoffs"],
             "–" if share is None else f"{share * 100:.0f} %",
             f"{d['collisions_driven']} / {_num(per_km, '.2f')}",
             d["collisions_handed"], d["overlaps_driven"],
             f"{done} ({rel.get('route_end', 0)} of {d['releases_finished']})",
             rel.get("stuck", 0), rel.get("lane_end", 0), d["teleports"],
             _num(d.get("driven_mean_speed_mps"), ".1f"),
             f"{_num(trips['driven'].get('mean_time_loss_s'), '.0f')} / "
             f"{_num(trips['sumo'].get('mean_time_loss_s'), '.0f')}",
             f"{d['real_time_factor']:.1f}"]
    return "| " + " | ".join(str(c) for c in cells) + " |"


def poisson_interval(n: int, level: float = 0.95) -> tuple[float, float]:
    """The exact (Garwood) interval of a Poisson mean from ``n`` events."""
    tail = 0.5 * (1.0 - level)
    low = 0.0 if n == 0 else 0.5 * float(chi2.ppf(tail, 2 * n))
    return low, 0.5 * float(chi2.ppf(1.0 - tail, 2 * n + 2))


def pooled(paths: list[Path]) -> str:
    """The pooled row: collisions with driven cars per 1,000 driven km over all runs, with
    its 95 % interval."""
    runs = [json.loads(p.read_text()) for p in paths]
    n = sum(d["collisions_driven"] for d in runs)
    km = sum(d.get("driven_distance_km") or 0.0 for d in runs)
    if km <= 0.0:
        return f"| all {len(runs)} | no driven km |"
    low, high = poisson_interval(n)
    return (f"| all {len(runs)}: {km:,.0f} driven km | {sum(d['vehicles_driven'] for d in runs)}"
            f" | | | {n} / {1000 * n / km:.2f} (95 %: {1000 * low / km:.2f}–"
            f"{1000 * high / km:.2f}) | {sum(d['collisions_handed'] for d in runs)} | "
            f"{sum(d['overlaps_driven'] for d in runs)} | | | | | | | |")


def kinds_table(paths: list[Path]) -> str | None:
    """The collisions-by-kind table of the summaries at ``paths`` that list their
    collisions; None if none does. A cell: collisions of that kind, and of them between
    cars on different SUMO lanes in brackets."""
    from kigras_sumo.sumo.stats import collision_kinds, kind_of

    runs = {(p.parent.name if p.name == "summary.json" else p.stem): d for p in paths
            if "collision_events" in (d := json.loads(p.read_text()))}
    if not runs:
        return None
    events = {name: d["collision_events"] for name, d in runs.items()}
    kinds = list(collision_kinds([e for ev in events.values() for e in ev]))

    def cell(ev: list[dict], kind: str) -> str:
        of = [e for e in ev if kind_of(e) == kind]
        across = sum(_across(e) for e in of)
        return f"{len(of)} ({across})" if of else "0"

    head = "| kind (across lanes) | " + " | ".join(runs) + " | all |\n" + "|---" * (
        len(runs) + 2) + "|"
    rows = [f"| {k} | " + " | ".join(cell(ev, k) for ev in events.values())
            + f" | {cell([e for ev in events.values() for e in ev], k)} |" for k in kinds]
    return "\n".join([head, *rows])


def _across(event: dict) -> bool:
    """Whether SUMO had the two cars of a collision on different lanes."""
    a, b = event.get("collider_place"), event.get("victim_place")
    return a is not None and b is not None and a[0] != b[0]


def main(argv: list[str]) -> int:
    if not argv or argv[0] in ("-h", "--help"):
        print(__doc__.strip(), file=sys.stderr)
        return 0 if argv else 2
    print(HEADER)
    for arg in argv:
        try:
            print(row(Path(arg)))
        except (OSError, KeyError, ValueError) as err:
            print(f"{arg}: not a run summary ({err})", file=sys.stderr)
            return 1
    if len(argv) > 1:
        print(pooled([Path(a) for a in argv]))
    if (table := kinds_table([Path(a) for a in argv])) is not None:
        print("\n" + table)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
