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


# A road through an unregulated junction B (no right-of-way logic: SUMO's tools/game/grid6
# has fourteen), a side road joining there, a priority junction C behind it.
UNREGULATED_NODES = ('<node id="A" x="0" y="0"/><node id="B" x="200" y="0" type="unregulated"/>'
                     '<node id="C" x="230" y="0"/><node id="D" x="400" y="0"/>'
                     '<node id="S" x="200" y="-100"/><node id="S2" x="230" y="-100"/>')
UNREGULATED_EDGES = ('<edge id="AB" from="A" to="B"/><edge id="BC" from="B" to="C"/>'
                     '<edge id="CD" from="C" to="D"/><edge id="SB" from="S" to="B"/>'
                     '<edge id="S2C" from="S2" to="C"/>')
_FOES = """
import sys, libsumo
from kigras_sumo.data.sumo_network import read_network
from kigras_sumo.sumo.right_of_way import foe_lookahead
net, guarded = sys.argv[1], sys.argv[2] == "guarded"
ends = read_network(net).no_foe_logic
assert ends == {"AB", "SB"}, ends
libsumo.start(["sumo", "-n", net, "--no-step-log", "true", "--no-warnings", "true"])
libsumo.route.add("r", ["AB", "BC", "CD"])
for k, pos in enumerate(range(100, 196, 8)):  # 0–96 m before B, 8 m apart: all inserted
    libsumo.vehicle.add(f"v{k}", "r", departPos=str(pos), departSpeed="0")
libsumo.simulationStep()
assert len(libsumo.vehicle.getIDList()) == 12
for v in sorted(libsumo.vehicle.getIDList(), key=libsumo.vehicle.getLanePosition)[::-1]:
    lane = libsumo.vehicle.getLaneID(v)
    reach = foe_lookahead(libsumo, v, lane, 50.0, ends) if guarded else 50.0
    if reach > 0:
        libsumo.vehicle.getJunctionFoes(v, reach)
print("answered")
"""


def _foes_child(net: Path, mode: str):
    import subprocess
    import sys

    return subprocess.run([sys.executable, "-c", _FOES, str(net), mode], capture_output=True,
                          text=True, timeout=120)


def test_getjunctionfoes_crashes_before_an_unregulated_junction_but_not_within_our_reach(
        tmp_path):
    """The SUMO fact (libsumo 1.28): ``getJunctionFoes(v, 50)`` with an unregulated junction
    within 50 m along the route is a segmentation fault of the whole process (grid6 died so
    at 0 s with learned cars); :func:`foe_lookahead` stops short of it — cars every 8 m
    from 96 to 0 m before it, each asked, the nearest first, in a child process."""
    net = netconvert(tmp_path, UNREGULATED_NODES, UNREGULATED_EDGES)
    bare = _foes_child(net, "bare")
    assert bare.returncode == -11, (bare.returncode, bare.stderr[-500:])  # SIGSEGV
    ours = _foes_child(net, "guarded")
    assert ours.returncode == 0 and "answered" in ours.stdout, ours.stderr[-500:]


def test_learned_cars_with_the_guard_drive_through_an_unregulated_junction(tmp_path):
    net = netconvert(tmp_path, UNREGULATED_NODES, UNREGULATED_EDGES)
    routes = tmp_path / "r.rou.xml"
    routes.write_text('<routes><route id="main" edges="AB BC CD"/><route id="side" '
                      'edges="SB BC CD"/><flow id="m" route="main" begin="0" end="40" '
                      'period="3"/><flow id="s" route="side" begin="0" end="40" period="5"/>'
                      '</routes>')
    cfg = tmp_path / "u.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="{net}"/><route-files '
                   f'value="{routes}"/></input><time><end value="60"/></time></configuration>')
    from kigras_sumo.guard import GuardConfig

    s = run(cfg, tmp_path / "out", _model(), TakeoverConfig(fraction=1.0), fcd=False,
            guard=GuardConfig())
    assert s["simulated_s"] == pytest.approx(60.0) and s["vehicles_driven"] > 5
    assert s["decisions"] > 0 and s["controller_errors"] == 0


def test_a_config_that_begins_at_a_clock_time(tmp_path, capsys):
    """``<begin value="15:0:0">`` (SUMO's tools/game/fokr_bs_demo): ``--end`` is SUMO's end
    time — one before the begin is a one-line error that says so —, and the summary's
    ``simulated_s`` is the span simulated, not the clock at the end."""
    from kigras_sumo.sumo.record import config_begin, sumo_time

    assert sumo_time("15:0:0") == 54000.0 and sumo_time("1:0:0:30") == 86430.0
    assert sumo_time("0.5") == 0.5
    cfg = _config(tmp_path / "clock.sumocfg", NET)
    cfg.write_text(cfg.read_text().replace('<time><end value="15"/>',
                                           '<time><begin value="0:0:20"/>'))
    assert config_begin(cfg) == 20.0
    export_model(tmp_path / "m.pt", _model(), {})
    args = ["run", str(cfg), "--model", str(tmp_path / "m.pt"), "--takeover", "0.5", "--no-fcd",
            "--out", str(tmp_path / "out")]
    assert main([*args, "--end", "10"]) == 2
    err = capsys.readouterr().err.strip().splitlines()[-1]
    assert "--end: 10 s is not after" in err and "--end 30 simulates 10 s" in err
    assert main([*args, "--end", "32"]) == 0
    import json

    s = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert s["begin_s"] == 20.0 and s["simulated_s"] == pytest.approx(12.0)
