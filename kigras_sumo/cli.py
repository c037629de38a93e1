"""The ``kigras-sumo`` command. The only module that parses arguments."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from kigras_sumo.cli_run import add_run_commands
from kigras_sumo.cli_study import add_study_commands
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


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="kigras-sumo", description="Learned KiGRAS drivers for the SUMO simulator.")
    sub = parser.add_subparsers(dest="command", required=True)
    _add_actions(sub)
    _add_tokenize(sub)
    _add_record(sub)
    _add_train(sub)
    add_study_commands(sub)
    add_run_commands(sub)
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
