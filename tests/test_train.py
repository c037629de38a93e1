import json
import os
import subprocess
import sys

import numpy as np
import pytest
import torch
from test_shards import _scene

from kigras_sumo.cli import main
from kigras_sumo.data.shards import shard_from_scene
from kigras_sumo.data.split import TRAIN, VAL

TINY = """[model]
d_model = 16
heads = 2
fusion_layers = 1
temporal_layers = 1
max_steps = 6
[train]
batch_size = 8
lr = 3e-3
epochs = {epochs}
seed = 1
"""


@pytest.fixture
def shards(tmp_path):
    for split, seeds in ((TRAIN, range(4)), (VAL, [9])):
        for s in seeds:
            scene, _ = _scene(num_agents=6, num_tokens=8, seed=s)
            shard, _ = shard_from_scene(scene, split)
            shard.save(tmp_path / "data" / split / f"syn{s}.npz", key="k")
    return tmp_path / "data"


def _config(tmp_path, epochs):
    p = tmp_path / f"tiny{epochs}.toml"
    p.write_text(TINY.format(epochs=epochs))
    return p


def test_training_lowers_the_loss_writes_and_resumes(tmp_path, shards):
    run = tmp_path / "run"
    assert main(["train", "--data", str(shards), "--out", str(run),
                 "--config", str(_config(tmp_path, 10))]) == 0
    rows = [json.loads(line) for line in (run / "metrics.jsonl").read_text().splitlines()]
    ce = [r["train_ce"] for r in rows if "train_ce" in r]
    assert ce[-1] < ce[0] - 0.5  # it learns
    summary = json.loads((run / "summary.json").read_text())
    assert summary["epochs"] == 10 and "val_ce/syn" in summary["val"]
    ckpt = torch.load(run / "ckpt.pt", weights_only=False)
    assert ckpt["step"] == summary["steps"] and ckpt["model_config"]["d_model"] == 16
    exported = torch.load(run / "model.pt", weights_only=False)
    assert exported["format"] == "kigras-sumo-model" and len(exported["vocab"]["accel"]) == 63
    # a second run with more epochs resumes where the first stopped
    assert main(["train", "--data", str(shards), "--out", str(run),
                 "--config", str(_config(tmp_path, 10)), "--epochs", "12"]) == 0
    resumed = json.loads((run / "summary.json").read_text())
    assert resumed["epochs"] == 12 and resumed["steps"] > summary["steps"]


def test_a_fixed_number_of_steps(tmp_path, shards):
    run = tmp_path / "steps"
    assert main(["train", "--data", str(shards), "--out", str(run),
                 "--config", str(_config(tmp_path, 10)), "--steps", "7"]) == 0
    summary = json.loads((run / "summary.json").read_text())
    assert summary["steps"] == 7 and summary["train_config"]["steps"] == 7
    assert main(["train", "--data", str(shards), "--out", str(tmp_path / "r"),
                 "--config", str(_config(tmp_path, 10)), "--steps", "-1"]) == 2


def test_fine_tuning_from_a_model_with_previous_actions_hidden(tmp_path, shards):
    from kigras_sumo.load import load_model

    def run(name: str, epochs: int, extra: str = "") -> tuple[dict, float]:
        cfg = tmp_path / f"{name}.toml"
        cfg.write_text(TINY.format(epochs=epochs) + extra)
        assert main(["train", "--data", str(shards), "--out", str(tmp_path / name),
                     "--config", str(cfg)]) == 0
        rows = (tmp_path / name / "metrics.jsonl").read_text().splitlines()
        ce = [json.loads(r)["train_ce"] for r in rows if "train_ce" in r][-1]
        return json.loads((tmp_path / name / "summary.json").read_text()), ce

    run("base", 10)
    _, scratch_ce = run("scratch", 1, "prev_dropout = 0.5\n")
    ft, ft_ce = run("ft", 1, f'prev_dropout = 0.5\ninit = "{tmp_path}/base/model.pt"\n')
    assert ft_ce < scratch_ce - 0.5  # it began from the trained weights
    assert ft["train_config"]["prev_dropout"] == 0.5
    a, b = load_model(tmp_path / "base" / "model.pt"), load_model(tmp_path / "ft" / "model.pt")
    assert not torch.equal(a.head.weight, b.head.weight)  # and trained on


def test_bad_training_config(tmp_path, shards, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text("[model]\nwidth = 3\n")
    assert main(["train", "--data", str(shards), "--out", str(tmp_path / "r"),
                 "--config", str(bad)]) == 2
    assert "unknown [model] keys: width" in capsys.readouterr().err


def test_two_processes_agree_on_the_weights(tmp_path, shards):
    run = tmp_path / "ddp"
    env = {**os.environ, "KIGRAS_DUMP_RANK_WEIGHTS": "1", "OMP_NUM_THREADS": "1"}
    cmd = [sys.executable, "-m", "torch.distributed.run", "--nproc_per_node", "2",
           "--master_port", "29517", "-m", "kigras_sumo.cli", "train", "--data", str(shards),
           "--out", str(run), "--config", str(_config(tmp_path, 2))]
    done = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-2000:]
    a, b = torch.load(run / "rank0.pt"), torch.load(run / "rank1.pt")
    assert a.keys() == b.keys()
    for k in a:
        assert torch.equal(a[k], b[k]), k
    assert json.loads((run / "summary.json").read_text())["world_size"] == 2
    assert np.isfinite(json.loads((run / "summary.json").read_text())["val"]["val_ce"])
