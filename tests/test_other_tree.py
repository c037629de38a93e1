"""tools/other_tree.py: a commit's package imported beside this tree's, for paired timings
(``paired_rounds.py --pair against``) and bit-for-bit checks (``same_draws.py``)."""

import importlib
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
sys.path.insert(0, str(ROOT / "tests"))


def _committed() -> bool:
    """A git checkout whose HEAD holds the package (a user's unpacked copy may not)."""
    try:
        subprocess.run(["git", "-C", str(ROOT), "cat-file", "-e", "HEAD:kigras_sumo/guard.py"],
                       check=True, capture_output=True)
        return True
    except (OSError, subprocess.CalledProcessError):
        return False


@pytest.mark.skipif(not _committed(), reason="needs a git checkout")
def test_heads_guard_imported_beside_this_tree_gives_its_masks():
    from crowd import crowd
    from other_tree import converted, package_at

    from kigras_sumo.actions import ActionVocab
    from kigras_sumo.guard import GuardConfig
    from kigras_sumo.joint_guard import first_look

    name = package_at("HEAD")
    assert name.startswith("kigras_at_") and package_at("HEAD") == name  # made once
    other = importlib.import_module(name + ".joint_guard")
    assert other.__file__ != importlib.import_module("kigras_sumo.joint_guard").__file__
    ts, cfg, vocab = crowd(30, np.random.default_rng(0), 0.2), GuardConfig(), ActionVocab()
    theirs = other.first_look(converted(ts, name), converted(cfg, name),
                              converted(vocab, name))
    assert type(theirs).__module__ == name + ".joint_guard"
    mine = first_look(ts, cfg, vocab)
    assert theirs.unsafe.shape == mine.unsafe.shape and theirs.unsafe.dtype == torch.bool
    clean = subprocess.run(["git", "-C", str(ROOT), "diff", "--quiet", "HEAD", "--",
                            "kigras_sumo"]).returncode == 0
    if clean:  # the package as committed is this tree's: the same masks to the bit
        assert torch.equal(theirs.unsafe, mine.unsafe) and bool(mine.unsafe.any())
    assert converted(None, name) is None and converted(3, name) == 3


@pytest.mark.skipif(not _committed(), reason="needs a git checkout")
def test_same_draws_finds_heads_draws_on_a_capture_of_a_crowd(tmp_path):
    import pickle

    from crowd import crowd
    from same_draws import main, outputs

    from kigras_sumo.actions import ActionVocab
    from kigras_sumo.guard import GuardConfig
    from kigras_sumo.joint_guard import slot_rows_of
    from kigras_sumo.sampling import SamplingConfig

    n, vocab = 30, ActionVocab()
    ts = crowd(n, np.random.default_rng(1), 0.2)  # every car its own world index
    logits = torch.randn(n, len(vocab), generator=torch.Generator().manual_seed(0))
    state = np.column_stack([np.zeros((n, 3)), ts.agent_velocity[:, 0, 0]])
    args = (logits, ts, GuardConfig(), vocab, SamplingConfig(), None, state,
            slot_rows_of(ts, np.arange(n), n), None, None, None)
    found = outputs("kigras_sumo", (args, {}), seeds=2)
    assert {"unsafe", "guarded_draw_1", "top_p_1.0", "greedy_0.7"} <= set(found)
    assert found["unsafe"].any() and len(found["guarded_draw_0"]) == n + 3
    capture = tmp_path / "capture.pkl"
    capture.write_bytes(pickle.dumps((args, {})))
    clean = subprocess.run(["git", "-C", str(ROOT), "diff", "--quiet", "HEAD", "--",
                            "kigras_sumo"]).returncode == 0
    code = main([str(capture), "--rev", "HEAD", "--seeds", "2", "--out",
                 str(tmp_path / "same.json")])
    assert code == 0 or not clean  # HEAD's package is this tree's where the tree is clean
