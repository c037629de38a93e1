"""tools/replay_calls.py: the plugin's libsumo calls recorded in a real run, replayed
without the model in a child process."""

import json
import sys
from pathlib import Path

import torch

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))

from replay_calls import read_calls, record, replay  # noqa: E402

from kigras_sumo.model import KigrasModel, ModelConfig  # noqa: E402
from kigras_sumo.train import export_model  # noqa: E402


def test_a_recorded_run_replays_to_its_end(tmp_path):
    torch.manual_seed(0)
    model = KigrasModel(ModelConfig(d_model=16, heads=2, fusion_layers=1, temporal_layers=1,
                                    max_steps=6)).eval()
    export_model(tmp_path / "m.pt", model, {})
    calls = tmp_path / "calls.jsonl"
    cfg = ROOT / "scenarios" / "intersection" / "intersection.sumocfg"
    done = record(cfg, calls, 0.5, 1, 15.0, True, str(tmp_path / "m.pt"))
    assert done["simulated_s"] == 15.0
    cmd, by_time = read_calls(calls)
    assert cmd[0] == "sumo" and "--step-length" in cmd
    made = [c["f"] for cs in by_time.values() for c in cs]
    assert made.count("moveToXY") > 50 and "setSpeedMode" in made
    first = json.loads(calls.read_text().splitlines()[1])
    assert first["f"] in ("setSpeedMode", "setLaneChangeMode", "setSpeedFactor", "moveToXY")
    whole = replay(calls, 15.0, "", (-1.0, -1.0))
    assert not whole["crashed"] and whole["reached_s"] == 15.0
    part = replay(calls, 10.0, "", (5.0, 10.0))  # every call of 5–10 s left out
    assert not part["crashed"] and part["reached_s"] == 10.0
