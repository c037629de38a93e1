"""Probe a model's car-following reflex: does it brake for a slower or stopped leader?

    python tools/probe_following.py [--model PATH] [--out F]

One decision, no history (the previous action "coast"), follower at speed v on the middle
lane of a straight three-lane road, the leader ``gap`` metres ahead at speed v_lead. Prints
JSON: the model's expected acceleration and the probability of braking harder than 1 and
3 m/s² for each case. A human (or IDM) brakes hard at small gaps to a stopped leader.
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
from kigras_sumo.carfollowing import IDM  # noqa: E402
from kigras_sumo.data.carfollowing import FollowingPair, pair_scene  # noqa: E402
from kigras_sumo.load import load_model  # noqa: E402
from kigras_sumo.rollout import token_batch  # noqa: E402
from kigras_sumo.tokens import StaticMap, WorldState, build_tokens  # noqa: E402


def probe(model, v: float, gap: float, v_lead: float) -> dict:
    vocab, t = ActionVocab(), 20
    pair = FollowingPair("probe", np.zeros(t), np.full(t, v), np.full(t, 4.5 + gap),
                         np.full(t, v_lead), 4.5, 1.8, 4.5, 1.8)
    scene = pair_scene(pair)
    ts = build_tokens(WorldState.from_tracks(scene.agents, 10), np.array([0]),
                      StaticMap.build(scene.roadmap), scene.signals[:, 10], scene.routes[[0]])
    prev = torch.tensor([int(vocab.encode(np.array([0.0, 0.0])))])
    with torch.inference_mode():
        logits, _ = model(token_batch(ts, prev))
    p = torch.softmax(logits[0, 0], -1).reshape(len(vocab.accel_values), -1).sum(1).numpy()
    a = vocab.accel_values
    idm = IDM().next_speed(np.array(v), np.array(gap), np.array(v_lead), 1.0, None) - v
    return {"v": v, "gap": gap, "v_lead": v_lead, "expected_accel": float((p * a).sum()),
            "p_brake_1": float(p[a < -1].sum()), "p_brake_3": float(p[a < -3].sum()),
            "idm_accel": float(max(idm, -9.0))}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", type=Path)
    ap.add_argument("--out", type=Path)
    args = ap.parse_args()
    model = load_model(args.model)
    rows = [probe(model, v, g, vl) for v in (5.0, 15.0) for g in (3.0, 10.0, 20.0, 40.0)
            for vl in (0.0, v)]
    for r in rows:
        print(f"v {r['v']:4.1f} gap {r['gap']:4.0f} v_lead {r['v_lead']:4.1f}: "
              f"E[a] {r['expected_accel']:+.2f}  P(a<-1) {r['p_brake_1']:.2f}  "
              f"P(a<-3) {r['p_brake_3']:.2f}  (IDM {r['idm_accel']:+.1f})", file=sys.stderr)
    emit({"probe": "following", "machine": machine(), "model": str(args.model or "default"),
          "rows": rows}, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
