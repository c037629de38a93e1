"""Does a model use its context? Validation CE with parts of its input taken away.

    python tools/probe_context.py --shards DIR [DIR …] [--model PATH] [--out F]

Teacher-forced validation cross-entropy (the training metric) with everything, then with
the other agents removed, with the map removed, with the on-route flags cleared, and with
every previous action replaced by the start token (no U-embedding information). A part the
model relies on costs CE when it is removed; one it ignores costs nothing. Prints JSON.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import torch

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_kinematics import emit, machine  # noqa: E402

from kigras_sumo.dataset import ShardSet  # noqa: E402
from kigras_sumo.load import load_model  # noqa: E402
from kigras_sumo.train import evaluate  # noqa: E402


def ablate(model, data: ShardSet) -> dict[str, dict[str, float]]:
    """Validation CE per site for the full input and each part removed."""
    tok, out = data.tokens, {}
    cuts = {"full": None, "no_other_agents": (tok.agent_mask, (slice(None), slice(1, None))),
            "no_map": (tok.map_mask, (slice(None),)),
            "no_route": (tok.map_on_route, (slice(None),)),
            "no_previous_action": (data.prev, (slice(None),))}
    for name, cut in cuts.items():
        saved = None
        if cut is not None:
            array, where = cut
            saved = array.copy()
            array[where] = model.cfg.start_token if array is data.prev else False
        with torch.inference_mode():
            out[name] = evaluate(model, data, torch.device("cpu"), 256)
        if cut is not None:
            cut[0][...] = saved
        print(f"{name:20s} " + "  ".join(f"{k.split('/')[-1]} {v:.3f}"
                                          for k, v in out[name].items()), file=sys.stderr)
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--shards", nargs="+", type=Path, required=True)
    ap.add_argument("--model", type=Path)
    ap.add_argument("--out", type=Path)
    args = ap.parse_args()
    model = load_model(args.model)
    data = ShardSet.load(args.shards, "val")
    emit({"probe": "context", "machine": machine(), "model": str(args.model or "default"),
          "shards": [str(s) for s in args.shards], "val_ce": ablate(model, data)}, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
