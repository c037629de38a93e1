"""Probe a model's car-following reflex: does it brake for a slower or stopped leader?

    python tools/probe_following.py [--model PATH] [--guard] [--out F]

Follower at speed v on the middle lane of a straight three-lane road, the leader ``gap``
metres ahead at constant speed v_lead. Two views, both printed as JSON:

- ``decision``: the first decision of a sequence (previous action = the start token, as
  at the first step of every training sequence): expected acceleration, P(a < −1),
  P(a < −3) m/s², beside IDM's acceleration.
- ``closed_loop``: 1 s of logged approach at v, then 32 rollouts of 8 s driven by the
  model (with ``--guard``, by the model under the safety guard): the share that collide
  with the leader, the median smallest gap, and the mean acceleration of the first second.

(An earlier version fed "coast" as the previous action of a first step — a combination
training never shows — and concluded the model did not brake at all; it does, weakly.)
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import torch

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_kinematics import emit, machine  # noqa: E402

from kigras_sumo.actions import ActionVocab  # noqa: E402
from kigras_sumo.carfollowing import IDM, kigras_follow  # noqa: E402
from kigras_sumo.data.carfollowing import FollowingPair, pair_scene  # noqa: E402
from kigras_sumo.guard import GuardConfig  # noqa: E402
from kigras_sumo.load import load_model  # noqa: E402
from kigras_sumo.rollout import token_batch  # noqa: E402
from kigras_sumo.tokens import StaticMap, WorldState, build_tokens  # noqa: E402

T, DT = 90, 0.1  # 9 s: 1 s of history, 8 s driven


def _pair(v: float, gap: float, v_lead: float) -> FollowingPair:
    """Follower at v reaching ``gap`` behind the leader's rear at step 10."""
    t = np.arange(T) * DT
    lead = 100.0 + v_lead * t
    follower = lead[10] - 4.5 - gap + v * (t - t[10])
    return FollowingPair("probe", follower, np.full(T, v), lead, np.full(T, v_lead),
                         4.5, 1.8, 4.5, 1.8)


def decision(model, v: float, gap: float, v_lead: float) -> dict:
    vocab, scene = ActionVocab(), pair_scene(_pair(v, gap, v_lead))
    ts = build_tokens(WorldState.from_tracks(scene.agents, 10), np.array([0]),
                      StaticMap.build(scene.roadmap), scene.signals[:, 10], scene.routes[[0]])
    with torch.inference_mode():
        logits, _ = model(token_batch(ts, torch.tensor([model.cfg.start_token])))
    p = torch.softmax(logits[0, 0], -1).reshape(len(vocab.accel_values), -1).sum(1).numpy()
    a = vocab.accel_values
    idm = IDM().next_speed(np.array(v), np.array(gap), np.array(v_lead), 1.0, None) - v
    return {"v": v, "gap": gap, "v_lead": v_lead, "expected_accel": float((p * a).sum()),
            "p_brake_1": float(p[a < -1].sum()), "p_brake_3": float(p[a < -3].sum()),
            "idm_accel": float(max(idm, -9.0))}


def closed_loop(model, v: float, gap: float, v_lead: float, guard: bool,
                rollouts: int = 32) -> dict:
    gaps, speeds = kigras_follow(model, _pair(v, gap, v_lead), rollouts, seed=0,
                                 guard=GuardConfig() if guard else None)
    after = gaps[:, 10:]
    return {"v": v, "gap": gap, "v_lead": v_lead, "rollouts": rollouts,
            "collided": float((after.min(1) < 0).mean()),
            "median_min_gap": float(np.median(after.min(1))),
            "first_second_accel": float((speeds[:, 20] - speeds[:, 10]).mean() / 1.0)}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", type=Path)
    ap.add_argument("--guard", action="store_true", help="closed loop under the guard")
    ap.add_argument("--out", type=Path)
    args = ap.parse_args()
    model = load_model(args.model)
    cases = [(v, g, vl) for v in (5.0, 15.0) for g in (5.0, 10.0, 20.0, 40.0)
             for vl in (0.0, v)]
    rows = [decision(model, *c) for c in cases]
    for r in rows:
        print(f"v {r['v']:4.1f} gap {r['gap']:4.0f} v_lead {r['v_lead']:4.1f}: "
              f"E[a] {r['expected_accel']:+.2f}  P(a<-1) {r['p_brake_1']:.2f}  "
              f"P(a<-3) {r['p_brake_3']:.2f}  (IDM {r['idm_accel']:+.1f})", file=sys.stderr)
    loop = [closed_loop(model, *c, args.guard) for c in cases if c[2] == 0.0]
    for r in loop:
        print(f"closed loop v {r['v']:4.1f} gap {r['gap']:4.0f} stopped leader: collided "
              f"{r['collided']:.0%}, median smallest gap {r['median_min_gap']:+.1f} m, "
              f"first-second accel {r['first_second_accel']:+.2f}", file=sys.stderr)
    emit({"probe": "following", "machine": machine(), "model": str(args.model or "default"),
          "guard": args.guard, "rows": rows, "closed_loop": loop}, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
