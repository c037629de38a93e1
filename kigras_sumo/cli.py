"""The ``kigras-sumo`` command. The only module that parses arguments."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from kigras_sumo.cli_study import add_study_commands, sampling_config
from kigras_sumo.constants import LOG_SMOOTHING_S
from kigras_sumo.errors import DataError

SIMULATES = ("run", "demo", "compare")  # the commands that share the cores with SUMO: torch's
# idle OpenMP threads sleep there (kigras_sumo.parallel.sleeping_omp_threads)


def _add_actions(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "actions", help="infer the action tokens of recorded tracks (CommonRoad XML)",
        description="Read CommonRoad files or directories, infer every vehicle's KiGRAS "
                    "actions by rolling-horizon inverse kinematics, write FILE.npz + FILE.json.")
    p.add_argument("paths", nargs="+", type=Path, help="CommonRoad .xml files or directories")
    p.add_argument("--out", required=True, type=Path, help="output FILE.npz (FILE.json beside)")
    p.add_argument("--horizon", type=int, default=None, help="actions per MPC window (default 2)")
    p.add_argument("--workers", type=int, default=None, help="processes (default: all CPUs)")
    p.add_argument("--skip-bad", action="store_true",
                   help="skip unreadable files (listed in the JSON) instead of stopping")
    p.set_defaults(run=_run_actions)


def _run_actions(args: argparse.Namespace) -> int:
    from dataclasses import replace

    from kigras_sumo.data.commonroad import find_commonroad_files
    from kigras_sumo.data.labels import label_corpus, read_corpus, write_actions
    from kigras_sumo.inverse import InverseConfig
    from kigras_sumo.parallel import default_workers
    from kigras_sumo.progress import progress_bar

    workers = args.workers or default_workers()
    config = InverseConfig()
    if args.horizon is not None:
        try:
            config = replace(config, horizon=args.horizon)
        except ValueError as e:
            raise DataError("--horizon", str(e)) from None
    if args.out.suffix != ".npz":
        raise DataError(args.out, "the actions file must end in .npz")
    files = find_commonroad_files(args.paths)
    with progress_bar(total=len(files), desc="read", unit="file") as bar:
        corpus = read_corpus(files, skip_bad=args.skip_bad, workers=workers, progress=bar.update)
    with progress_bar(total=corpus.tracks.num_agents, desc="label", unit="track") as bar:
        labels, summary = label_corpus(corpus, config, workers=workers, progress=bar.update)
    npz, js = write_actions(args.out, corpus, labels, summary)
    _print_summary(summary, npz, js)
    return 0


def _print_summary(summary: dict, npz: Path, js: Path) -> None:
    s = summary
    print(f"\n{s['files']} files, {s['tracks']} tracks labelled, {s['skipped']} skipped "
          f"(too short), {len(s['bad_files'])} bad files")
    print(f"{s['tokens']} tokens; replay vs log: position mean {s['pos_err_mean_m']:.3f} m, "
          f"p95 {s['pos_err_p95_m']:.3f} m, max {s['pos_err_max_m']:.2f} m; "
          f"yaw mean {s['yaw_err_mean_rad']:.4f} rad")
    print(f"{s['tracks_per_s']:.0f} tracks/s with {s['workers']} workers")
    print(f"wrote {npz} and {js}")


def _add_tokenize(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "tokenize", help="build training shards (token sets + action labels) from recordings",
        description="Read CommonRoad files or recorded scenes, label every vehicle, write one "
                    "shard per file under DIR/<split>/, plus DIR/summary.json. Shards whose "
                    "inputs and settings did not change are reused.")
    p.add_argument("paths", nargs="+", type=Path,
                   help="CommonRoad .xml files, recorded scene .npz files, or directories")
    p.add_argument("--out", required=True, type=Path, help="output directory")
    p.add_argument("--workers", type=int, default=None, help="processes (default: all CPUs)")
    p.add_argument("--smooth", type=float, default=LOG_SMOOTHING_S, metavar="SECONDS",
                   help="σ of the Gaussian smoothing of real logs before labelling "
                        f"(default {LOG_SMOOTHING_S}; 0 = raw; simulator recordings never)")
    p.set_defaults(run=_run_tokenize)


def _run_tokenize(args: argparse.Namespace) -> int:
    from kigras_sumo.data.tokenize import find_sources, tokenize
    from kigras_sumo.parallel import default_workers
    from kigras_sumo.progress import progress_bar
    from kigras_sumo.smoothing import SmoothConfig

    files = find_sources(args.paths)
    with progress_bar(total=len(files), desc="tokenize", unit="file") as bar:
        summary = tokenize(files, args.out, args.workers or default_workers(),
                           progress=bar.update, smooth=SmoothConfig(args.smooth))
    print(f"\n{len(files)} sources ({summary['cached']} from cache) in {summary['seconds']:.1f} s")
    for group, t in sorted(summary["totals"].items()):
        print(f"  {group:14s} {t['sources']:4d} sources {t['agents']:6d} agents "
              f"{t['steps']:7d} steps  label error {t['pos_err_mean_m']:.3f} m")
    for e in summary["errors"]:
        print(f"  skipped: {e['error']}")
    print(f"wrote {args.out / 'summary.json'}")
    return 0


def _add_record(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "record", help="record SUMO's own drivers as scenes (9.1 s windows)",
        description="Run SUMO scenarios (libsumo, one process per run) and write every "
                    "window as a scene file DIR/<scenario>_s<seed>_t<time>.npz, ready for "
                    "`kigras-sumo tokenize`.")
    p.add_argument("configs", nargs="+", type=Path, help=".sumocfg files")
    p.add_argument("--out", required=True, type=Path, help="output directory")
    p.add_argument("--duration", type=float, default=600.0, help="seconds recorded per run")
    p.add_argument("--warmup", type=float, default=60.0, help="seconds before the first window")
    p.add_argument("--seeds", type=int, default=1, help="runs per scenario (seeds 0 … N−1)")
    p.add_argument("--car-following", help="SUMO car-following model: Krauss, IDM, EIDM, …")
    p.add_argument("--sigma", type=float, help="Krauss driver imperfection for every vType")
    p.add_argument("--speed-dev", type=float, help="spread of the vehicles' speed factors")
    p.add_argument("--workers", type=int, default=None, help="parallel runs (default: CPUs)")
    p.set_defaults(run=_run_record)


def _run_record(args: argparse.Namespace) -> int:
    import json

    from kigras_sumo.atomic import atomic_write
    from kigras_sumo.parallel import default_workers
    from kigras_sumo.progress import progress_bar
    from kigras_sumo.sumo.record import RecordConfig, network_of, record_many

    for cfg in args.configs:
        network_of(cfg)  # fail before starting anything
    rc = RecordConfig(duration=args.duration, warmup=args.warmup,
                      car_following=args.car_following, sigma=args.sigma,
                      speed_dev=args.speed_dev)
    seeds = list(range(args.seeds))
    with progress_bar(total=len(args.configs) * len(seeds), desc="record", unit="run") as bar:
        rows = record_many(args.configs, seeds, args.out, rc, args.workers or default_workers(),
                           progress=bar.update)
    with atomic_write(args.out / "record.json", "w") as f:
        json.dump({"runs": rows, "config": rc.__dict__}, f, indent=2)
    scenes = sum(r.get("scenes", 0) for r in rows)
    sim = sum(r.get("simulated_s", 0) for r in rows)
    print(f"\n{len(rows)} runs, {scenes} scenes, {sim / 3600:.2f} h simulated; "
          f"wrote {args.out}")
    for r in rows:
        if "error" in r:
            print(f"  failed: {r['error']}")
    return 0


def _add_train(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "train", help="train a KiGRAS model on shards (resumes an interrupted run)",
        description="Cross-entropy training with teacher forcing. A TOML --config may hold "
                    "[model] and [train] tables (ModelConfig / TrainConfig fields). Run under "
                    "torchrun for several processes.")
    p.add_argument("--data", nargs="+", required=True, type=Path,
                   help="tokenize output directories (their train/ and val/ shards)")
    p.add_argument("--out", required=True, type=Path, help="run directory")
    p.add_argument("--config", type=Path, help="TOML file with [model] and [train] tables")
    p.add_argument("--epochs", type=int, help="override train.epochs")
    p.add_argument("--steps", type=int, help="override train.steps (optimiser steps in all)")
    p.add_argument("--time-budget", type=float, help="override train.time_budget_s (seconds)")
    p.set_defaults(run=_run_train)


def _load_configs(path: Path | None):
    from dataclasses import fields

    from kigras_sumo.model import ModelConfig
    from kigras_sumo.train import TrainConfig

    try:
        import tomllib
    except ImportError:  # Python 3.10
        import tomli as tomllib

    tables: dict = {}
    if path is not None:
        try:
            tables = tomllib.loads(path.read_text())
        except (OSError, tomllib.TOMLDecodeError) as e:
            raise DataError(path, f"cannot read the TOML config: {e}") from None
    made = []
    for name, cls in (("model", ModelConfig), ("train", TrainConfig)):
        given = tables.get(name, {})
        unknown = set(given) - {f.name for f in fields(cls)}
        if unknown:
            raise DataError(path, f"unknown [{name}] keys: {', '.join(sorted(unknown))}")
        try:
            made.append(cls(**given))
        except (TypeError, ValueError) as e:
            raise DataError(path, f"bad [{name}] values: {e}") from None
    return made


def _run_train(args: argparse.Namespace) -> int:
    from dataclasses import replace

    from kigras_sumo.train import train

    model_cfg, train_cfg = _load_configs(args.config)
    try:
        if args.epochs is not None:
            train_cfg = replace(train_cfg, epochs=args.epochs)
        if args.steps is not None:
            train_cfg = replace(train_cfg, steps=args.steps)
        if args.time_budget is not None:
            train_cfg = replace(train_cfg, time_budget_s=args.time_budget)
    except ValueError as e:
        raise DataError("--epochs/--steps/--time-budget", str(e)) from None
    summary = train(args.data, args.out, model_cfg, train_cfg)
    val = summary["val"]
    print(f"\n{summary['steps']} steps, {summary['epochs']} epochs, "
          f"{summary['parameters']:,} parameters, {summary['seconds']:.0f} s")
    for k, v in val.items():
        print(f"  {k:24s} {v:.3f}")
    print(f"wrote {args.out / 'model.pt'}")
    return 0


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
    p.add_argument("--end", type=float, help="simulated seconds")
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

    network_of(args.config)  # one-line error before anything starts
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
        print(f"interrupted at {s['simulated_s']:.0f} s: the summary covers what was "
              f"simulated; wrote {args.out / 'summary.json'}", file=sys.stderr)
        return 130
    print(f"wrote {args.out / 'summary.json'}")
    return 0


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


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="kigras-sumo", description="Learned KiGRAS drivers for the SUMO simulator.")
    sub = parser.add_subparsers(dest="command", required=True)
    _add_actions(sub)
    _add_tokenize(sub)
    _add_record(sub)
    _add_train(sub)
    add_study_commands(sub)
    _add_run(sub)
    _add_demo(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Entry point; returns the exit status (errors in the input: one line, status 2)."""
    args = build_parser().parse_args(argv)
    if args.command in SIMULATES:
        from kigras_sumo.parallel import sleeping_omp_threads

        sleeping_omp_threads()  # before torch is imported
    from kigras_sumo.allocator import retain_freed_memory

    retain_freed_memory()  # every command's large temporaries: faulted in once
    try:
        return args.run(args)
    except DataError as e:
        print(f"kigras-sumo: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("kigras-sumo: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
