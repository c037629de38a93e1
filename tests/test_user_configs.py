"""Configurations as users and SUMO's own examples write them (``$SUMO_HOME/tools/game``:
Ingolstadt's gzipped network, Braunschweig's sumo-gui-only options): ``run`` reads them
or says in one line why SUMO would not."""

import gzip
import shutil
from pathlib import Path

import libsumo
import pytest
import torch
from sumo_helpers import netconvert

from kigras_sumo.cli import main
from kigras_sumo.data.sumo_network import read_network
from kigras_sumo.model import KigrasModel, ModelConfig
from kigras_sumo.sumo.controller import TakeoverConfig
from kigras_sumo.sumo.run import run
from kigras_sumo.train import export_model

ROOT = Path(__file__).resolve().parents[1]
NET = ROOT / "networks" / "intersection" / "intersection.net.xml"
ROUTES = ROOT / "scenarios" / "intersection" / "intersection.rou.xml"


def _model():
    torch.manual_seed(0)
    return KigrasModel(ModelConfig(d_model=16, heads=2, fusion_layers=1, temporal_layers=1,
                                   max_steps=6)).eval()


def _config(path: Path, net: Path, extra: str = "") -> Path:
    path.write_text(f'<configuration><input><net-file value="{net}"/><route-files '
                    f'value="{ROUTES}"/></input><time><end value="15"/></time>{extra}'
                    f'</configuration>')
    return path


def test_a_gzipped_network_runs_as_its_plain_twin(tmp_path):
    """SUMO and sumolib read ``.net.xml.gz``; the network reader's own look at ``<net>``
    (lefthand) did not and stopped the run with an XML traceback (Ingolstadt, fkk_in)."""
    gz = tmp_path / "intersection.net.xml.gz"
    with open(NET, "rb") as src, gzip.open(gz, "wb") as dst:
        shutil.copyfileobj(src, dst)
    plain, packed = read_network(NET), read_network(gz)
    assert packed.lefthand is plain.lefthand is False
    assert (packed.roadmap.points == plain.roadmap.points).all()
    s = run(_config(tmp_path / "gz.sumocfg", gz), tmp_path / "out", _model(),
            TakeoverConfig(fraction=0.5), fcd=False)
    assert s["simulated_s"] == pytest.approx(15.0) and s["vehicles_driven"] > 0


def test_a_gzipped_lefthand_network_reads_as_lefthand(tmp_path):
    nodes = '<node id="A" x="0" y="0"/><node id="B" x="300" y="0"/>'
    edges = '<edge id="AB" from="A" to="B" numLanes="2" speed="20"/>'
    net = netconvert(tmp_path, nodes, edges, "--lefthand", name="lh")
    gz = net.with_suffix(".xml.gz")
    with open(net, "rb") as src, gzip.open(gz, "wb") as dst:
        shutil.copyfileobj(src, dst)
    assert read_network(gz).lefthand is True


def test_a_config_sumo_refuses_is_one_line_naming_it(tmp_path, capsys):
    """An option plain ``sumo`` lacks (Braunschweig's ``<osg-view>``, sumo-gui's 3D view):
    SUMO's binary refuses the config too; ``run`` says so in one line, status 2, and
    libsumo starts again afterwards in the same process."""
    cfg = _config(tmp_path / "gui_only.sumocfg", NET,
                  '<gui_only><osg-view value="true"/></gui_only>')
    export_model(tmp_path / "m.pt", _model(), {})
    assert main(["run", str(cfg), "--model", str(tmp_path / "m.pt"), "--takeover", "0.5",
                 "--no-fcd", "--out", str(tmp_path / "out")]) == 2
    last = capsys.readouterr().err.strip().splitlines()[-1]
    assert last.startswith(f"kigras-sumo: error: {cfg}: SUMO could not load it")
    assert not (tmp_path / "out" / "summary.json").exists()
    libsumo.start(["sumo", "-n", str(NET), "--no-step-log", "true"])
    libsumo.simulationStep()
    libsumo.close()
