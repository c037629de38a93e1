"""What the guard saw and let through for some learned cars over a time window; JSON out.

    python tools/trace_guard.py freeway f0.1400[,f0.1401…] 1379 1384 [--seed 2] [--takeover 0.5]
        [--sublane 0.8] [--ahead] [--out F]

Runs the scenario like ``kigras-sumo run --guard`` (libsumo, the same seed and takeover:
the same simulation as ``tools/trace_releases.py`` with those options) up to the
window's end and, at each decision of each car inside the window, records its SUMO lane
and lateral place, speed, the room to the carriageway's edges and heading to the lane
(the fence's inputs), the yaw rates each lateral rule alone would leave open
(``fence_open`` — with the lane line's, whose own removals are ``line_shut`` —,
``route_open``, ``side_open`` — the steering rule's fewest-conflict
set; each as the smallest, the largest and how many, rad/s), those every rule together
left (``open``; the first look's) and the accelerations (``accel_open``, m/s²), the
leader in its tokens and SUMO's along its lanes (``leader``, ``sumo_leader``: gap m,
speed m/s), the steering rule's conflict count per yaw rate within ±0.5 rad/s
(``side_counts``) and which rules alone remove each of them (``removed_by``: F the
fence, R route keeping, S steering clear, . none), the boxes near it in its frame (x
ahead, y left, m; heading deg; speed m/s; within 40 m ahead or behind and 5 m beside),
the second look
(``first_action`` drawn at the first; ``looked``: a learned neighbour's plan differed;
``redrawn``; the learned boxes with their planned velocity ahead and left, ``plans``)
and the action it drove (``action``: a m/s², yaw rate rad/s). Read it beside a collision
of ``trace_releases``: which rule let it through.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np
import torch

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_kinematics import emit, machine  # noqa: E402
from trace_releases import start_scenario  # noqa: E402

COUNTS_WITHIN = 0.5  # the steering rule's conflict counts of the yaw rates within this, rad/s


def _boxes(ts, k: int, with_slot: bool = False) -> list:
    """The boxes near target ``k`` of token set ``ts``, in its frame (``with_slot``: each
    as (box, its slot))."""
    from kigras_sumo.side_guard import box_shapes

    c, h, _, _ = box_shapes(ts.rows(slice(k, k + 1)))
    m = ts.agent_mask[k]
    near = [([round(float(c[0, j, 0]), 1), round(float(c[0, j, 1]), 1),
              round(math.degrees(h[0, j])), round(float(ts.agent_velocity[k, j, 0]), 1)], j)
            for j in range(1, len(m)) if m[j] and abs(c[0, j, 0]) < 40 and abs(c[0, j, 1]) < 5]
    return near if with_slot else [b for b, _ in near]


def _view(sim, vid: str, k: int, logits, ts, cfg, vocab, fence, leaders=None) -> dict:
    """One decision of car ``vid`` (row ``k``): see the module docstring."""
    from kigras_sumo.guard import leader_ahead
    from kigras_sumo.lane_fence import fence_mask
    from kigras_sumo.lane_line import line_mask
    from kigras_sumo.route_guard import off_route
    from kigras_sumo.side_guard import steering_counts

    w, one = vocab.yaw_rate_values, ts.rows(slice(k, k + 1))
    count = steering_counts(one, w, cfg.steer_margin_m)[0].numpy()
    side = count > count.min()
    v = one.agent_velocity[:, 0, 0].astype(float)
    rows = None if fence is None else [f[k:k + 1] for f in fence]
    fenced = (np.zeros(len(w), bool) if fence is None else
              fence_mask(*rows[:4], v, w)[0].numpy())
    lined = (np.zeros(len(w), bool) if fence is None or len(rows) < 6 or not cfg.lane_line
             else line_mask(one, rows[4], rows[5], rows[2], v, w)[0].numpy())
    if not (fenced | lined).all():  # as hard_lateral: the fence alone where both shut all
        fenced = fenced | lined
    route = off_route(one, w, cfg.route_margin_m, cfg.route_heading_deg, cfg.route_horizon_s,
                      cfg.route_tolerance_m, ~fenced[None])[0].numpy()  # as the guard asks:
    # among the yaw rates the fence leaves open
    shut = torch.isinf(logits[k]).reshape(vocab.num_accel, -1).numpy()
    open_all = w[~shut.all(0)]
    gap, v_lead = leader_ahead(one, cfg.corridor_m, cfg)
    return {"t": sim.simulation.getTime(), "speed": round(float(v[0]), 2),
            "lane": sim.vehicle.getLaneID(vid),
            "lateral_m": round(sim.vehicle.getLateralLanePosition(vid), 2),
            "fence": None if fence is None else [round(float(f[k]), 3) for f in fence],
            "fence_open": _span(w[~fenced]), "line_shut": _span(w[lined]),
            "route_open": _span(w[~route]),
            "side_open": _span(w[~side]), "open": _span(open_all),
            "accel_open": _span(vocab.accel_values[~shut.all(1)]),
            "leader": _pair(gap[0], v_lead[0]),
            "sumo_leader": None if leaders is None else _pair(leaders[0][k], leaders[1][k]),
            "side_counts": {f"{x:+.2f}": int(c) for x, c in zip(w, count, strict=True)
                            if abs(x) <= COUNTS_WITHIN + 1e-9},
            "removed_by": {f"{x:+.2f}": "".join(c for c, on in zip("FRS", r, strict=True)
                                                 if on) or "."
                           for x, *r in zip(w, fenced, route, side, strict=True)
                           if abs(x) <= COUNTS_WITHIN + 1e-9},
            "boxes": _boxes(ts, k)}


def _pair(gap: float, speed: float) -> list[float] | None:
    """A leader as [gap m, speed m/s] (None: none)."""
    return [round(float(gap), 1), round(float(speed), 1)] if np.isfinite(gap) else None


def _span(yaw: np.ndarray) -> list[float]:
    """Smallest and largest of a set of yaw rates (rad/s) and how many (empty: [])."""
    return [round(float(yaw.min()), 2), round(float(yaw.max()), 2), len(yaw)] if len(yaw) else []


def trace_guard(scenario: str, vids: list[str], t0: float, t1: float, seed: int,
                takeover: float, sublane: float, ahead: bool = False) -> list[dict]:
    import kigras_sumo.joint_guard as joint_guard
    import kigras_sumo.sumo.controller as controller
    from kigras_sumo.guard import GuardConfig, guard_logits, take_rows

    sim = start_scenario(scenario, seed, sublane)
    ctl = controller.attach(sim, guard=GuardConfig(), fraction=takeover, seed=seed, ahead=ahead)
    rows, plain, plain_look = [], controller.guarded_sample, joint_guard.second_look
    now: dict[int, dict] = {}  # batch row → this decision's record, for the second look

    def watched(logits, ts, cfg, vocab, sampling, generator, state, slot_rows, leaders=None,
                fence=None, first=None):
        order = list(ctl.driven)  # the order of the controller's batch
        now.clear()
        if t0 <= sim.simulation.getTime() <= t1:
            for vid in (v for v in vids if v in order):
                k = slice(order.index(vid), order.index(vid) + 1)  # the rules see its row
                out, _ = guard_logits(logits[k], ts.rows(k), cfg, vocab, take_rows(leaders, k),
                                      take_rows(fence, k))
                rows.append({"vid": vid, **_view(sim, vid, 0, out, ts.rows(k), cfg, vocab,
                                                 take_rows(fence, k), take_rows(leaders, k))})
                now[k.start] = rows[-1]
        return plain(logits, ts, cfg, vocab, sampling, generator, state, slot_rows, leaders,
                     fence, first)

    def looked(logits, act, ts, slot_rows, state, guard, sampling, generator, vocab,
               first=None, keeps=None):
        out = plain_look(logits, act, ts, slot_rows, state, guard, sampling, generator, vocab,
                         first, keeps)
        _second(now, act, out[0], ts, slot_rows, state, vocab)
        return out

    controller.guarded_sample, joint_guard.second_look = watched, looked
    try:
        while sim.simulation.getTime() < t1 - 1e-9:
            sim.simulationStep()
            for row in rows:
                if "action" not in row and row["vid"] in ctl.driven:
                    row["action"] = [round(float(a), 2) for a in ctl.driven[row["vid"]].action]
    finally:
        controller.guarded_sample, joint_guard.second_look = plain, plain_look
        ctl.detach()
        sim.close()
    if ctl.counters.errors:  # a wrapper out of step with the controller's calls fails there
        raise RuntimeError(f"trace_guard: {ctl.counters.errors} controller errors: this is not "
                           "the simulation `kigras-sumo run` makes")
    return rows


def _second(now: dict[int, dict], first, final, ts, slot_rows, state, vocab) -> None:
    """Adds the second look to the records ``now`` (batch row → record): the first draw,
    whether it looked again and drew again, and the learned boxes' planned velocity."""
    from kigras_sumo.joint_guard import planned_velocity, with_plans

    plan = planned_velocity(state, vocab.decode(first.numpy()))
    planned, differs = with_plans(ts, slot_rows, plan, state[:, 2])
    for k, row in now.items():
        row["first_action"] = [round(float(a), 2) for a in vocab.decode(first[k:k + 1].numpy())[0]]
        row["looked"], row["redrawn"] = bool(differs[k]), bool(first[k] != final[k])
        row["plans"] = [b + [round(float(planned.agent_velocity[k, j, 0]), 1),
                             round(float(planned.agent_velocity[k, j, 1]), 1)]
                        for b, j in _boxes(ts, k, with_slot=True) if slot_rows[k, j] >= 0]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scenario", help="a folder of scenarios/, or a .sumocfg path")
    ap.add_argument("vehicles", help="the learned cars' SUMO ids, comma-separated")
    ap.add_argument("start", type=float, help="window start, simulated s")
    ap.add_argument("end", type=float, help="window end, simulated s")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--takeover", type=float, default=0.5)
    ap.add_argument("--sublane", type=float, default=0.8, metavar="M")
    ap.add_argument("--ahead", action="store_true",
                    help="the model a round ahead in its worker, as `kigras-sumo run --ahead`")
    ap.add_argument("--out", type=Path)
    args = ap.parse_args()
    if not args.start < args.end:
        ap.error("the window's start must be before its end")
    rows = trace_guard(args.scenario, args.vehicles.split(","), args.start, args.end, args.seed,
                       args.takeover, args.sublane, args.ahead)
    emit({"tool": "trace_guard", "machine": machine(), "scenario": args.scenario,
          "vehicles": args.vehicles.split(","), "window_s": [args.start, args.end],
          "seed": args.seed, "ahead": args.ahead,
          "decisions": rows}, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
