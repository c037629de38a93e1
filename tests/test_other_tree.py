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
    from other_tree import converted, package_at
    from test_guard import _crowd

    from kigras_sumo.actions import ActionVocab
    from kigras_sumo.guard import GuardConfig
    from kigras_sumo.joint_guard import first_look

    name = package_at("HEAD")
    assert name.startswith("kigras_at_") and package_at("HEAD") == name  # made once
    other = importlib.import_module(name + ".joint_guard")
    assert other.__file__ != importlib.import_module("kigras_sumo.joint_guard").__file__
    ts, cfg, vocab = _crowd(30, np.random.default_rng(0), 0.2), GuardConfig(), ActionVocab()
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
