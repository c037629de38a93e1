"""NGSIM windows driven inside SUMO (real libsumo, real packages; skipped without data)."""

from pathlib import Path

import numpy as np
import pytest

from kigras_sumo.sumo.replay import package_of, sumo_rollouts

SRC = Path(__file__).resolve().parents[2] / "shared/data/ngsim/commonroad/recorded/US101" \
    / "USA_US101-25_1_T-1.xml"
pytestmark = pytest.mark.skipif(not SRC.is_file(), reason="../shared data not present")


def test_sumo_drives_the_window_from_the_logged_state():
    from kigras_sumo.data.tokenize import read_source

    scene = read_source(SRC)
    cfg = package_of(SRC)
    assert cfg is not None and cfg.name == "USA_US101-25_1_I-1-1.sumo.cfg"
    states, driven = sumo_rollouts(scene, cfg, "sumo_idm", 10, 2)
    tr = scene.agents
    assert states.shape == (2, len(driven), tr.num_steps - 10, 4)
    np.testing.assert_allclose(states[:, :, 0, :2], np.broadcast_to(tr.xy[driven, 10],
                                                                     (2, len(driven), 2)),
                               atol=1e-6)  # everyone starts exactly where the log has them
    ok = np.isfinite(states[..., 0])
    assert ok.mean() > 0.7  # most stay in SUMO until the end of the window
    speed = states[..., 3][ok]
    assert (speed >= 0).all() and speed.max() < 40


def test_a_file_without_a_package_has_none(tmp_path):
    assert package_of(tmp_path / "USA_US101-99_1_T-1.xml") is None
    assert package_of(tmp_path / "anything.xml") is None
