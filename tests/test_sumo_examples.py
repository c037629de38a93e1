"""SUMO's own example configs (``$SUMO_HOME/tools/game``, in the eclipse-sumo wheel) under
the plugin, each in a child process as ``tools/sumo_examples.py`` runs them: Ingolstadt's
gzipped network, grid6's unregulated junctions (a libsumo segfault at 0 s before the fix),
Braunschweig's config plain SUMO refuses."""

import shutil
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))

from sumo_examples import end_of, game_dir, run_one  # noqa: E402

pytestmark = pytest.mark.skipif(not game_dir().is_dir(), reason="this SUMO has no tools/game")


@pytest.fixture(scope="module")
def game(tmp_path_factory):
    folder = tmp_path_factory.mktemp("examples") / "game"
    shutil.copytree(game_dir(), folder)
    return folder


@pytest.mark.parametrize("name, span", [("fkk_in", 20.0), ("grid6", 45.0)])
def test_a_shipped_city_runs_with_learned_drivers(game, tmp_path, name, span):
    """(grid6's first learned car within 50 m of an unregulated junction: at 36.5 s.)"""
    row = run_one(game / f"{name}.sumocfg", tmp_path / name, span=span, takeover=0.5,
                  ahead=False)
    assert row["returncode"] == 0, row.get("error")
    assert row["simulated_s"] == pytest.approx(span) and row["vehicles_driven"] > 0
    assert row["controller_errors"] == 0


def test_a_config_sumo_refuses_is_a_row_with_its_one_line_reason(game, tmp_path):
    row = run_one(game / "bs3d.sumocfg", tmp_path / "bs3d", span=20.0, takeover=0.5,
                  ahead=False)
    assert row["returncode"] == 2
    assert row["error"].startswith("kigras-sumo: error: ") and "SUMO could not load it" in row[
        "error"]


def test_the_span_counts_from_the_configs_begin(game):
    assert end_of(game / "fokr_bs_demo.sumocfg", 600.0) == 54600.0  # begins at 15:0:0
    assert end_of(game / "fkk_in.sumocfg", 600.0) == 180.0  # its own end comes first
