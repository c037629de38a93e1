"""The simulating subcommands of ``kigras-sumo``: run and demo.

Registered by :func:`kigras_sumo.cli.build_parser`; like cli.py, the only place that
parses their arguments.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from kigras_sumo.cli_study import sampling_config
from kigras_sumo.errors import DataError


def add_run_commands(sub: argparse._SubParsersAction) -> None:
    """``run`` and ``demo``."""
    _add_run(sub)
    _add_demo(sub)


def _add_run(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("run", help="run a SUMO scenario with learned drivers",
                       description="Run SCENARIO.sumocfg under libsumo; KiGRAS drivers take "
                                   "over the selected vehicles. Writes DIR/summary.json, "
                                   "DIR/fcd.xml and DIR/tripinfo.xml.")
    p.add_argument("config", type=Path, help="the .sumocfg")
    p.add_argument("--model", type=Path, help="model file (default: the shipped one)")
    who = p.add_mutually_exclusive_group()
    who.add_argument("--takeover", type=float, default=None, help="fraction of vehicles")
    who.add_argument("--vtypes", help="comma-separated vType ids to drive")
    who.add_argument("--ids", help="regex of vehicle ids to drive")
    p.add_argument("--gui", action="store_true", help="run sumo-gui (needs a display)")
    p.add_argument("--end", type=float,
                   help="SUMO's end time in s, as sumo's --end (default: the config's end, "
                        "else until no vehicle is left)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--top-p", type=float, default=None, help="nucleus mass (default 0.95)")
    p.add_argument("--no-fcd", action="store_true", help="skip fcd.xml (large for long runs)")
    p.add_argument("--guard", action="store_true",
                   help="cap each learned acceleration at Krauss's safe speed behind what is "
                        "ahead (off by default: the model as it is; the summary counts how "
                        "often it intervened)")
    p.add_argument("--sublane", type=float, default=None, metavar="M",
                   help="SUMO's lateral resolution in m, so that its drivers see learned "
                        "ones across lane lines (default 0.8; 0: whole lanes)")
    p.add_argument("--step-length", type=float, default=None, metavar="S",
                   help="SUMO's step length in s (default 0.1 whatever the config says: "
                        "the plugin's figures are measured at 0.1 s; the model decides "
                        "every 0.5 s at any step length)")
    p.add_argument("--junctions", choices=("sumo", "kigras"), default="sumo",
                   help="who drives junction crossings with foes: SUMO (default; learned "
                        "cars are handed over before and taken over again behind) or the "
                        "learned model")
    p.add_argument("--fork-m", type=float, default=None, metavar="M",
                   help="with --junctions sumo, SUMO also drives the last M m (plus the "
                        "junction handoff distance) before a fork, where lanes part for "
                        "different edges: a freeway diverge (default 100; 0: the model)")
    p.add_argument("--no-shadow", action="store_true",
                   help="SUMO's cars do not brake for learned ones that reach into their "
                        "lane from the next (SUMO gives a moved car no shadow lane; by "
                        "default the plugin holds them at their follow speed)")
    p.add_argument("--ahead", action="store_true",
                   help="compute each decision's model forward a round ahead, in a process "
                        "of its own while SUMO steps (faster with many learned cars and a "
                        "spare core; the model then sees SUMO's vehicles predicted 0.5 s on "
                        "at constant velocity; see docs/benchmarks.md for its hours)")
    p.add_argument("--out", type=Path, default=Path("out/run_sumo"))
    p.set_defaults(run=_run_run)


def _run_run(args: argparse.Namespace) -> int:
    from kigras_sumo.load import load_model
    from kigras_sumo.progress import progress_bar
    from kigras_sumo.sumo.controller import TakeoverConfig
    from kigras_sumo.sumo.record import network_of
    from kigras_sumo.sumo.run import SUBLANE_M, run

    network_of(args.config)  # one-line errors before anything starts
    _check_end(args.config, args.end)
    step = _step_length(args)
    try:
        takeover = TakeoverConfig(
            fraction=args.takeover if args.takeover is not None else 0.0,
            vtypes=tuple(v for v in (args.vtypes or "").split(",") if v), ids=args.ids,
            seed=args.seed, junctions=getattr(args, "junctions", "sumo"),
            shadow=not getattr(args, "no_shadow", False), ahead=getattr(args, "ahead", False),
            **({} if getattr(args, "fork_m", None) is None else {"fork_m": args.fork_m}))
    except ValueError as e:
        raise DataError("--takeover", str(e)) from None
    from kigras_sumo.guard import GuardConfig

    sampling = sampling_config(args.top_p)
    model = load_model(args.model)
    with progress_bar(total=args.end, desc="simulate", unit="s",
                      bar_format="{l_bar}{bar}| {n:.0f}/{total_fmt} s [{elapsed}<{remaining}]"
                      ) as bar:
        def advance(dt: float) -> None:  # never past the total (float sums overshoot)
            bar.update(dt if bar.total is None else max(0.0, min(dt, bar.total - bar.n)))

        def span(begin: float, end: float | None) -> None:  # the config's end, if any
            bar.total = None if end is None else max(0.0, end - begin)
            bar.refresh()

        s = run(args.config, args.out, model, takeover, args.end, args.gui, advance,
                sampling, not getattr(args, "no_fcd", False),
                GuardConfig() if getattr(args, "guard", False) else None,
                SUBLANE_M if getattr(args, "sublane", None) is None else args.sublane,
                on_span=span, step_length=step)
    _print_run(s)
    if s["interrupted"]:
        at = s["begin_s"] + s["simulated_s"]
        print(f"interrupted at {at:.0f} s: the summary covers what was simulated; wrote "
              f"{args.out / 'summary.json'}", file=sys.stderr)
        return 130
    print(f"wrote {args.out / 'summary.json'}")
    return 0


def _check_end(cfg: Path, end: float | None) -> None:
    """``--end`` is SUMO's end time: one at or before the config's begin is an error here
    (SUMO's own is "The end time should be after the begin time", a failed start)."""
    from kigras_sumo.sumo.record import config_begin

    begin = config_begin(cfg)
    if end is not None and end <= begin:
        raise DataError("--end", f"{end:g} s is not after {cfg}'s begin ({begin:g} s); --end is "
                                 f"SUMO's end time, not a duration: --end {begin + end:g} "
                                 f"simulates {end:g} s")


def _step_length(args: argparse.Namespace) -> float:
    """SUMO's step length for ``run`` (s), the note on stderr where it is not the config's."""
    from kigras_sumo.sumo.run import step_length_for

    step, note = step_length_for(args.config, getattr(args, "step_length", None))
    if note:
        print(note, file=sys.stderr)
    return step


def _print_run(s: dict) -> None:
    """The summary of ``kigras-sumo run`` in a few lines."""
    from kigras_sumo.sumo.stats import collision_kinds

    print(f"\n{s['simulated_s']:.0f} s simulated in {s['wall_s']:.0f} s "
          f"({s['real_time_factor']:.1f}× real time); {s['vehicles_driven']} vehicles driven, "
          f"{s['decisions']} decisions ({s['decisions_per_s']:.0f}/s)")
    if s["junction_handoffs"]:
        share = s["model_distance_share"]
        print(f"handed to SUMO before a junction or a fork: {s['junction_handoffs']}; the "
              f"model drove {'n/a' if share is None else f'{100 * share:.0f} %'} of the selected "
              f"vehicles' distance")
    per_km = s["collisions_driven_per_1000_km"]
    print(f"collisions involving driven vehicles: {s['collisions_driven']} (SUMO's check; "
          f"{per_km if per_km is None else round(per_km, 1)} per 1,000 driven km), box "
          f"overlaps {s['overlaps_driven']}; all collisions {s['collisions_all']}; teleports "
          f"{s['teleports']}")
    if s["collision_events"]:
        kinds = ", ".join(f"{k} {n}" for k, n in collision_kinds(s["collision_events"]).items())
        print(f"  by kind (type:collider->victim; L learned, H handed to SUMO, S SUMO's): "
              f"{kinds} — each listed in summary.json's collision_events")
    done = s["route_completion"]
    if s["guard"]:
        print(f"guard: intervened in {s['guarded_decisions']} of {s['decisions']} decisions"
              f"; looked again at {s['second_looks']}, {s['redrawn_decisions']} drawn again")
    print(f"releases {s['releases']}; route completion "
          f"{'n/a' if done is None else f'{100 * done:.0f} %'} of finished takeovers")
    if s.get("undrivable_selected"):
        left = ", ".join(f"{n} {c}" for c, n in sorted(s["undrivable_selected"].items()))
        print(f"selected but left to SUMO (a class the model does not drive): {left}")


def _add_demo(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("demo", help="the default model driving half the cars of a scenario",
                       description="Run a registered scenario (default: intersection) with its "
                                   "kigras.toml takeover options and the safety guard, and "
                                   "print the summary.")
    p.add_argument("scenario", nargs="?", default="intersection")
    p.add_argument("--end", type=float, default=300.0, help="simulated seconds")
    p.add_argument("--no-guard", action="store_true",
                   help="the model alone, without the safety guard (run's --guard)")
    p.add_argument("--out", type=Path, default=Path("out/demo"))
    p.set_defaults(run=_run_demo)


def _run_demo(args: argparse.Namespace) -> int:
    from kigras_sumo import scenarios
    from kigras_sumo.sumo.controller import TakeoverConfig

    sc = scenarios.load(args.scenario)
    t = TakeoverConfig(**sc.takeover)
    ns = argparse.Namespace(config=sc.config, model=None, takeover=t.fraction, vtypes=None,
                            ids=None, gui=False, end=args.end, seed=t.seed, out=args.out,
                            top_p=None, guard=not args.no_guard, junctions=t.junctions)
    return _run_run(ns)
