"""The study subcommands of ``kigras-sumo``: evaluate, carfollowing, compare.

Registered by :func:`kigras_sumo.cli.build_parser`; like cli.py, the only place that
parses their arguments.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from kigras_sumo.constants import LOG_SMOOTHING_S
from kigras_sumo.errors import DataError


def sampling_config(top_p: float | None):
    """The SamplingConfig of a ``--top-p`` option (None: the default nucleus)."""
    from kigras_sumo.sampling import SamplingConfig

    try:
        return SamplingConfig(top_p=top_p) if top_p else SamplingConfig()
    except ValueError as e:
        raise DataError("--top-p", str(e)) from None


def _add_evaluate(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "evaluate", help="score a model (and baselines) on logged scenes, Sim Agents style",
        description="Closed-loop rollouts from each scene's first second; realism features, "
                    "meta-metric, minADE, collision and offroad rates per method and site.")
    p.add_argument("--scenes", nargs="+", required=True, type=Path,
                   help="scene sources: CommonRoad .xml, recorded .npz, .shf, or directories")
    p.add_argument("--model", type=Path, help="model file (default: the shipped one)")
    p.add_argument("--methods", default="kigras,cv,idm,log",
                   help="any of kigras, kigras_guard (with the safe-speed guard), cv (constant "
                        "velocity), idm (lane-keeping IDM), log, "
                        "sumo_krauss, sumo_idm, sumo_eidm, sumo_kigras (the window in SUMO)")
    p.add_argument("--rollouts", type=int, default=32)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--top-p", type=float, default=None, help="nucleus mass (default 0.95)")
    p.add_argument("--pictures", type=int, default=3, help="scenes whose rollouts are drawn")
    p.add_argument("--sumo-rollouts", type=int, default=8,
                   help="seeded SUMO runs per window for the sumo_* methods")
    p.add_argument("--history-smoothing", type=float, default=LOG_SMOOTHING_S,
                   metavar="SECONDS", help="σ of the smoothing of the 1 s history, as the "
                   f"model's training logs were (default {LOG_SMOOTHING_S}; 0 = raw)")
    p.add_argument("--out", required=True, type=Path)
    p.set_defaults(run=_run_evaluate)


def _run_evaluate(args: argparse.Namespace) -> int:
    from kigras_sumo.data.tokenize import find_sources
    from kigras_sumo.evaluate import METHODS, evaluate
    from kigras_sumo.load import load_model
    from kigras_sumo.progress import progress_bar
    from kigras_sumo.rollout import RolloutConfig
    methods = [m.strip() for m in args.methods.split(",") if m.strip()]
    bad = set(methods) - set(METHODS)
    if bad:
        raise DataError("--methods", f"unknown methods {sorted(bad)}; choose from {METHODS}")
    learned = {"kigras", "kigras_guard", "sumo_kigras"} & set(methods)
    model = load_model(args.model) if learned else None
    files = find_sources(args.scenes)
    sampling = sampling_config(args.top_p)
    try:
        cfg = RolloutConfig(num_rollouts=args.rollouts, seed=args.seed, sampling=sampling,
                            history_smoothing_s=args.history_smoothing)
    except ValueError as e:
        raise DataError("--rollouts/--history-smoothing", str(e)) from None
    with progress_bar(total=len(files), desc="evaluate", unit="scene") as bar:
        result = evaluate(files, methods, model, cfg, args.out, progress=bar.update,
                          pictures=args.pictures, sumo_rollouts=args.sumo_rollouts)
    print()
    print((args.out / "report.md").read_text())
    for m, t in result["seconds_per_scene"].items():
        print(f"  {m:7s} {t['simulate']:.2f} s to simulate, {t['score']:.2f} s to score a scene")
    print(f"{result['seconds']:.0f} s; wrote {args.out / 'metrics.json'}, report.md and PNGs")
    return 0


def _add_carfollowing(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "carfollowing", help="KiGRAS vs IDM and Krauss (default, calibrated) on I-80 pairs",
        description="Replay each leader, drive the follower: IDM and Krauss with SUMO's "
                    "defaults and calibrated on the training pairs, and KiGRAS; spacing and "
                    "speed RMSE and collisions on the validation pairs.")
    p.add_argument("--data", type=Path, default=None,
                   help="the pairs parquet (default: ../shared/data/ngsim/i80_carfollowing)")
    p.add_argument("--model", type=Path, help="model file (default: the shipped one)")
    p.add_argument("--rollouts", type=int, default=4, help="KiGRAS samples per pair")
    p.add_argument("--no-kigras", action="store_true", help="rule-based models only")
    p.add_argument("--out", required=True, type=Path)
    p.set_defaults(run=_run_carfollowing)


def _run_carfollowing(args: argparse.Namespace) -> int:
    import json

    from kigras_sumo.atomic import atomic_write
    from kigras_sumo.carfollowing import compare, report
    from kigras_sumo.data.carfollowing import DEFAULT_PATH, read_pairs, split_pairs
    from kigras_sumo.load import load_model
    from kigras_sumo.plots import plot_gaps
    from kigras_sumo.progress import progress_bar

    train, val = split_pairs(read_pairs(args.data or DEFAULT_PATH))
    model = None if args.no_kigras else load_model(args.model)
    with progress_bar(total=2 * len(val) if model else 0, desc="kigras", unit="pair") as bar:
        metrics, gaps = compare(model, train, val, args.rollouts, bar.update)
    args.out.mkdir(parents=True, exist_ok=True)
    with atomic_write(args.out / "metrics.json", "w") as f:
        json.dump({"train_pairs": len(train), "val_pairs": len(val), "methods": metrics}, f,
                  indent=2)
    text = report(metrics)
    with atomic_write(args.out / "report.md", "w") as f:
        f.write(text)
    show = list(range(min(4, len(val))))
    plot_gaps({m: g[show] for m, g in gaps.items()}, [val[k].num_steps for k in show],
              [val[k].pair_id for k in show], args.out / "gaps.png")
    print("\n" + text + f"wrote {args.out}/metrics.json, report.md, gaps.png")
    return 0


def _add_compare(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "compare", help="the same demand driven by KiGRAS, Krauss, IDM and EIDM",
        description="Independent SUMO runs per driver and seed (all CPUs); DIR/report.md "
                    "(trips, travel time, speed, collisions, SSM conflicts), "
                    "DIR/distributions.png, DIR/results.json, and each run's outputs.")
    p.add_argument("scenario", help="a registered scenario name or a .sumocfg")
    p.add_argument("--drivers", default="kigras,kigras_guard,krauss,idm,eidm")
    p.add_argument("--seeds", type=int, default=3)
    p.add_argument("--end", type=float, default=900.0, help="simulated seconds per run")
    p.add_argument("--model", type=Path, help="model file (default: the shipped one)")
    p.add_argument("--workers", type=int, default=None, help="parallel runs (default: CPUs)")
    p.add_argument("--out", required=True, type=Path)
    p.set_defaults(run=_run_compare)


def _run_compare(args: argparse.Namespace) -> int:
    import json

    import numpy as np

    from kigras_sumo import scenarios
    from kigras_sumo.atomic import atomic_write
    from kigras_sumo.parallel import default_workers
    from kigras_sumo.plots import plot_distributions
    from kigras_sumo.progress import progress_bar
    from kigras_sumo.sumo.compare import DRIVERS, HIST_BINS, compare, report
    from kigras_sumo.sumo.record import network_of

    cfg = Path(args.scenario)
    if not cfg.suffix:
        cfg = scenarios.load(args.scenario).config
    network_of(cfg)  # one-line error before anything starts
    drivers = [d.strip() for d in args.drivers.split(",") if d.strip()]
    bad = set(drivers) - set(DRIVERS)
    if bad or args.seeds < 1:
        raise DataError("--drivers/--seeds", f"drivers from {sorted(DRIVERS)}, seeds ≥ 1")
    workers = args.workers or default_workers()
    with progress_bar(total=len(drivers) * args.seeds, desc="compare", unit="run") as bar:
        results = compare(cfg, drivers, args.seeds, args.end, args.out, args.model, workers,
                          bar.update)
    hists = {}
    for r in results:
        for k, v in r.get("histograms", {}).items():
            acc = hists.setdefault(r["driver"], {}).setdefault(k, np.zeros(len(v)))
            acc += np.asarray(v)
    with atomic_write(args.out / "results.json", "w") as f:
        json.dump({"scenario": str(cfg), "end": args.end, "runs": results}, f, indent=1)
    text = report(results, cfg.stem, args.end)
    with atomic_write(args.out / "report.md", "w") as f:
        f.write(text)
    plot_distributions(hists, HIST_BINS, args.out / "distributions.png")
    print("\n" + text + f"wrote {args.out}")
    return 0


def add_study_commands(sub: argparse._SubParsersAction) -> None:
    _add_evaluate(sub)
    _add_carfollowing(sub)
    _add_compare(sub)
