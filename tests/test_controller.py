"""The SUMO plugin on the shipped intersection scenario, with real libsumo and a tiny model."""

import math
from pathlib import Path

import numpy as np
import pytest
import torch

from kigras_sumo.model import KigrasModel, ModelConfig
from kigras_sumo.sumo.controller import attach
from kigras_sumo.sumo.record import RecordConfig, sumo_command

ROOT = Path(__file__).resolve().parents[1]
SCENARIO = ROOT / "scenarios" / "intersection" / "intersection.sumocfg"


@pytest.fixture
def sim():
    import libsumo

    yield libsumo
    libsumo.close()


def _start(sim, step_length=0.1):
    cmd = sumo_command(SCENARIO, RecordConfig(seed=1))
    cmd[cmd.index("--step-length") + 1] = str(step_length)
    sim.start(cmd)


def _model():
    torch.manual_seed(0)
    return KigrasModel(ModelConfig(d_model=16, heads=2, fusion_layers=1, temporal_layers=1,
                                   max_steps=6)).eval()


def test_takeover_after_the_history_and_feasible_motion(sim):
    _start(sim)
    ctl = attach(sim, _model(), fraction=1.0)
    first_seen, taken, track, before = {}, {}, {}, set()
    for _ in range(300):
        sim.simulationStep()
        now = sim.simulation.getTime()
        for v in sim.vehicle.getIDList():
            first_seen.setdefault(v, now)
        for v in ctl.driven:
            taken.setdefault(v, now)
            if v not in before:  # a new takeover (after a junction SUMO drove): a new track
                track[v, now] = []
            key = max(k for k in track if k[0] == v)
            track[key].append((*sim.vehicle.getPosition(v), sim.vehicle.getAngle(v),
                               sim.vehicle.getLength(v)))
        before = set(ctl.driven)
    assert ctl.counters.driven > 3 and ctl.counters.decisions > 10 and ctl.counters.errors == 0
    assert all(taken[v] - first_seen[v] >= 1.0 - 1e-6 for v in taken)  # ≥ 1 s of history
    for pts in track.values():
        p = np.array(pts)
        if len(p) < 4:
            continue
        yaw = np.unwrap(np.deg2rad(90.0 - p[:, 2]))
        centre = p[:, :2] - 0.5 * p[:, 3:4] * np.stack([np.cos(yaw), np.sin(yaw)], -1)
        speed = np.linalg.norm(np.diff(centre, axis=0), axis=1) / 0.1  # SUMO reports fronts
        assert (np.abs(np.diff(yaw)) / 0.1 <= 1.5 + 1e-6).all()
        assert (np.abs(np.diff(speed)) / 0.1 <= 5.0 + 0.5).all()  # the centre's path: CTRA


@pytest.mark.parametrize("step_length", [0.5, 1.0])
def test_longer_steps_decide_every_half_second(sim, step_length):
    _start(sim, step_length)
    ctl = attach(sim, _model(), fraction=1.0)
    for _ in range(round(40 / step_length)):
        sim.simulationStep()
    assert ctl.counters.driven > 0 and ctl.counters.errors == 0
    per_step = 1 if step_length < 1 else 2
    assert ctl.counters.decisions >= per_step * ctl.counters.driven


def test_removed_vehicles_and_model_errors_do_not_stop_the_simulation(sim):
    _start(sim)
    model = _model()
    ctl = attach(sim, model, fraction=1.0)
    while not ctl.driven:
        sim.simulationStep()
    victim = next(iter(ctl.driven))
    sim.vehicle.remove(victim)
    sim.simulationStep()
    assert victim not in ctl.driven and ctl.counters.releases["vanished"] == 1
    real = model.encode
    model.encode = lambda *a: (_ for _ in ()).throw(RuntimeError("boom"))
    for _ in range(10):
        sim.simulationStep()
    assert ctl.counters.errors > 0
    model.encode = real
    before = ctl.counters.decisions
    for _ in range(300):  # the next takeover may wait for a vehicle to come
        sim.simulationStep()
        if ctl.counters.decisions > before:
            break
    assert ctl.counters.decisions > before  # it recovers
    held = list(ctl.driven)
    ctl.detach()
    assert not ctl.driven and all(sim.vehicle.getSpeedMode(v) != 0 for v in held
                                  if v in sim.vehicle.getIDList())
    assert math.isfinite(sim.simulation.getTime())


def test_run_command_writes_outputs_and_summary(tmp_path):
    import json

    from kigras_sumo.cli import main
    from kigras_sumo.train import export_model

    export_model(tmp_path / "m.pt", _model(), {})
    out = tmp_path / "run"
    assert main(["run", str(SCENARIO), "--model", str(tmp_path / "m.pt"), "--takeover", "0.5",
                 "--end", "30", "--out", str(out)]) == 0
    s = json.loads((out / "summary.json").read_text())
    assert s["simulated_s"] == pytest.approx(30.0) and s["vehicles_driven"] > 0
    assert s["controller_errors"] == 0 and (out / "fcd.xml").stat().st_size > 0
    assert (out / "tripinfo.xml").exists()
    assert s["sublane_m"] == 0.8  # SUMO's sublane model by default …
    whole = tmp_path / "whole"
    assert main(["run", str(SCENARIO), "--model", str(tmp_path / "m.pt"), "--takeover", "0.5",
                 "--end", "5", "--sublane", "0", "--no-fcd", "--fork-m", "0",
                 "--out", str(whole)]) == 0
    w = json.loads((whole / "summary.json").read_text())
    assert w["sublane_m"] is None  # … or not
    assert s["takeover"]["fork_m"] == 100.0 and w["takeover"]["fork_m"] == 0.0
    assert main(["run", str(SCENARIO), "--model", str(tmp_path / "m.pt"), "--takeover", "0.5",
                 "--fork-m", "-1", "--out", str(tmp_path / "bad")]) == 2
    assert not (tmp_path / "bad").exists()


def test_a_ctrl_c_stops_the_run_after_its_step_and_the_summary_is_still_written(tmp_path):
    """A real SIGINT in the middle of the run: no exception, SUMO closed, the summary of
    what was simulated (and tripinfo) written; a second Ctrl-C would interrupt."""
    import json
    import os
    import signal

    from kigras_sumo.sumo.controller import TakeoverConfig
    from kigras_sumo.sumo.run import run

    clock = {"t": 0.0}

    def progress(dt: float) -> None:
        clock["t"] += dt
        if abs(clock["t"] - 8.0) < 1e-6:
            os.kill(os.getpid(), signal.SIGINT)

    before = signal.getsignal(signal.SIGINT)
    s = run(SCENARIO, tmp_path, _model(), TakeoverConfig(fraction=0.5), end=30.0,
            progress=progress, fcd=False)
    assert s["interrupted"] and s["simulated_s"] == pytest.approx(8.0)
    assert json.loads((tmp_path / "summary.json").read_text())["interrupted"]
    assert (tmp_path / "tripinfo.xml").exists() and s["vehicles_driven"] > 0
    assert signal.getsignal(signal.SIGINT) is before  # the caller's handler is back


def test_a_run_without_end_stops_at_the_configs_end(tmp_path):
    """libsumo does not stop at ``<time><end>`` by itself: ``run`` does, as SUMO's binary
    would, and tells the progress bar the span it will simulate."""
    from kigras_sumo.sumo.controller import TakeoverConfig
    from kigras_sumo.sumo.run import run

    net = ROOT / "networks" / "intersection" / "intersection.net.xml"
    routes = SCENARIO.parent / "intersection.rou.xml"
    cfg = tmp_path / "short.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="{net}"/><route-files '
                   f'value="{routes}"/></input><time><begin value="2"/><end value="9.5"/>'
                   f'</time></configuration>')
    spans = []
    s = run(cfg, tmp_path / "out", _model(), TakeoverConfig(fraction=0.5), fcd=False,
            on_span=lambda begin, end: spans.append((begin, end)))
    assert spans == [(pytest.approx(2.0), pytest.approx(9.5))]
    assert s["begin_s"] == pytest.approx(2.0) and not s["interrupted"]
    assert s["simulated_s"] == pytest.approx(7.5)  # the span, not the clock at the end
    assert s["step_length_s"] == pytest.approx(0.1)


def test_run_says_when_it_steps_otherwise_than_the_config(tmp_path, capsys):
    """A config without <step-length> asks for SUMO's 1 s: run steps at 0.1 s and says so;
    ``--step-length`` keeps the config's."""
    import json

    from kigras_sumo.cli import main
    from kigras_sumo.sumo.record import config_step_length

    net = ROOT / "networks" / "intersection" / "intersection.net.xml"
    routes = SCENARIO.parent / "intersection.rou.xml"
    cfg = tmp_path / "one_second.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="{net}"/><route-files '
                   f'value="{routes}"/></input><time><end value="4"/></time></configuration>')
    assert config_step_length(cfg) == 1.0 and config_step_length(SCENARIO) == 0.1
    from kigras_sumo.train import export_model

    export_model(tmp_path / "m.pt", _model(), {})
    for extra, note, step in (([], True, 0.1), (["--step-length", "1"], False, 1.0)):
        out = tmp_path / f"out{step}"
        assert main(["run", str(cfg), "--model", str(tmp_path / "m.pt"), "--takeover", "0.5",
                     "--no-fcd", "--out", str(out), *extra]) == 0
        assert ("stepping SUMO at 0.1 s, not the config's 1 s" in capsys.readouterr().err) == note
        assert json.loads((out / "summary.json").read_text())["step_length_s"] == step


def test_every_registered_scenario_runs_for_a_minute(sim):
    from kigras_sumo import scenarios
    from kigras_sumo.data.sumo_network import read_network
    from kigras_sumo.sumo.controller import KigrasController, TakeoverConfig
    from kigras_sumo.sumo.listener import add_listener
    from kigras_sumo.sumo.record import network_of

    assert scenarios.names() == ["arterial", "freeway", "grid3x3", "intersection", "roundabout"]
    model = _model()
    for name in scenarios.names():
        sc = scenarios.load(name)
        sim.start(sumo_command(sc.config, RecordConfig()))
        ctl = KigrasController(sim, model, read_network(network_of(sc.config)),
                               TakeoverConfig(**sc.takeover))
        add_listener(sim, ctl)
        for _ in range(600):
            sim.simulationStep()
        assert ctl.counters.errors == 0, name
        assert ctl.counters.driven > 0, name
        sim.close()
    with pytest.raises(Exception, match="no such scenario"):
        scenarios.load("nowhere")


def test_a_vehicle_driven_off_the_road_is_released_and_counted(sim):
    _start(sim)
    ctl = attach(sim, _model(), fraction=1.0)
    while not ctl.driven:
        sim.simulationStep()
    vid, car = next(iter(ctl.driven.items()))
    car.state = car.state.copy()
    car.state[:2] += 30.0 * np.array([-np.sin(car.state[2]), np.cos(car.state[2])])
    car.action = np.zeros(2)
    for _ in range(3):
        sim.simulationStep()
    assert vid not in ctl.driven
    assert ctl.counters.releases["offroad"] + ctl.counters.releases["lost_lane"] == 1
    assert vid in ctl.counters.ids and sim.vehicle.getSpeedMode(vid) != 0


def test_own_overlap_check_sees_boxes_side_by_side():
    from kigras_sumo.sumo.stats import overlapping_pairs
    from kigras_sumo.tokens import WorldState

    n = 4  # 0 and 1 overlap side by side (1 m apart, 1.8 m wide); 2 touches nothing
    w = WorldState(np.array([[0.0, 0.0], [0.0, 1.0], [30.0, 0.0], [5.2, 0.0]]), np.zeros(n),
                   np.zeros(n), np.full(n, 4.5), np.full(n, 1.8), np.zeros(n, np.int8),
                   np.ones(n, bool))
    assert overlapping_pairs(w, np.array([0])) == [(0, 1)]
    assert overlapping_pairs(w, np.array([2])) == []
    assert overlapping_pairs(w, np.array([3])) == []  # 0.7 m gap bumper to bumper


def test_trip_summary_splits_driven_and_sumo_vehicles(tmp_path):
    from kigras_sumo.sumo.stats import trip_summary

    f = tmp_path / "tripinfo.xml"
    f.write_text('<tripinfos><tripinfo id="a" duration="10" routeLength="100" timeLoss="2"/>'
                 '<tripinfo id="b" duration="20" routeLength="100" timeLoss="4"/>'
                 '<tripinfo id="c" duration="40" routeLength="100" timeLoss="8"/></tripinfos>')
    s = trip_summary(f, {"a"})
    assert s["driven"] == {"trips": 1, "mean_duration_s": 10.0, "mean_speed_mps": 10.0,
                           "mean_time_loss_s": 2.0}
    assert s["sumo"]["trips"] == 2 and s["sumo"]["mean_speed_mps"] == pytest.approx(3.75)
    assert trip_summary(f, {"a": 50.0})["driven"]["mean_speed_mps"] == 5.0  # known length


def test_the_demo_runs_the_shipped_model_with_the_guard(tmp_path, capsys):
    import json

    from kigras_sumo.cli import main

    assert main(["demo", "--end", "20", "--out", str(tmp_path)]) == 0
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["guard"] is not None and summary["simulated_s"] >= 19.9
    assert "guard: intervened in" in capsys.readouterr().out


def test_the_vehicles_present_at_attach_are_selected_in_sumos_order():
    """Selection draws in a set's order made same-seed runs differ between processes
    (Python hashes strings with a per-process seed)."""
    from sumo_helpers import sumo_on

    with sumo_on("freeway") as (sim, controllers):
        sim.route.add("r", ["AB", "BC", "CD"])
        for k in range(12):
            sim.vehicle.add(f"car{k * 7919 % 1000}", "r", departPos=str(10.0 * k),
                            departLane=str(k % 5), departSpeed="10")
        sim.simulationStep()
        ctl = attach(sim, _model(), fraction=0.5, seed=3)
        controllers.append(ctl)
        sim.simulationStep()
        order = [v for v in sim.vehicle.getIDList() if v in ctl.history]
        assert 0 < len(order) < 12 and list(ctl.history) == order


def test_bicycles_and_other_classes_the_model_does_not_drive_stay_sumos():
    """A seeded fraction of 1 selects every vehicle; the bicycle stays SUMO's (counted),
    the car beside it is taken over (junctions by the model: no settling rule in the way)."""
    from sumo_helpers import sumo_on

    with sumo_on("grid3x3") as (sim, controllers):
        sim.route.add("r", ["A0B0", "B0C0"])
        sim.vehicle.add("bike", "r", typeID="DEFAULT_BIKETYPE", departPos="5",
                        departSpeed="4")
        sim.vehicle.add("car", "r", departPos="30", departSpeed="10")
        sim.simulationStep()
        ctl = attach(sim, _model(), fraction=1.0, junctions="kigras")
        controllers.append(ctl)
        for _ in range(20):
            sim.simulationStep()
        assert "car" in ctl.driven and "bike" not in ctl.driven and "bike" not in ctl.history
        assert dict(ctl.counters.undrivable) == {"bicycle": 1}


def test_the_guards_first_look_beside_the_model_draws_what_it_draws_after_it(
        sim, monkeypatch):
    # the controller computes the guard's first look while the model's fusion runs
    # (parallel.beside_map); computed after it, on all threads, every action is the same
    import kigras_sumo.sumo.ahead as ahead
    from kigras_sumo.guard import GuardConfig
    from kigras_sumo.parallel import beside_map, thread_map

    shared = []

    def counted(fn, chunks, front):
        shared.append(len(chunks))
        return beside_map(fn, chunks, front)

    def run():
        _start(sim)
        model = _model()
        model.INFERENCE_CHUNK = 1  # several chunks already with a few cars
        ctl = attach(sim, model, guard=GuardConfig(), fraction=1.0)
        states = []
        for _ in range(200):
            sim.simulationStep()
            states += [(v, *c.state.tolist()) for v, c in sorted(ctl.driven.items())]
        sim.close()
        return ctl, states

    threads = torch.get_num_threads()
    torch.set_num_threads(2)
    try:
        monkeypatch.setattr(ahead, "beside_map", counted)
        beside, with_beside = run()
        monkeypatch.setattr(ahead, "beside_map", lambda fn, chunks, front: (
            thread_map(fn, chunks, torch.get_num_threads()), front()))
        after, with_after = run()
    finally:
        torch.set_num_threads(threads)
    assert max(shared) > 1  # the fusion's chunks were shared by both threads
    assert beside.counters.decisions > 50 and beside.counters.errors == 0
    assert beside.counters.decisions == after.counters.decisions
    assert with_beside == with_after


def test_a_driven_cars_state_and_action_are_its_row_of_the_fleet():
    from kigras_sumo.sumo.takeover import Driven, Fleet

    fleet = Fleet(4)
    car = Driven(2, fleet, ("e",), 0, 4.5, 1.8, 0, 0, 1.0)
    car.state = np.array([1.0, 2.0, 0.5, 10.0])  # a write goes into the row …
    car.state[3] += 1.0  # … and so does one through the view
    car.action = (0.5, -0.1)
    assert fleet.states[2].tolist() == [1.0, 2.0, 0.5, 11.0]
    assert fleet.actions[2].tolist() == [0.5, -0.1] and not fleet.states[[0, 1, 3]].any()
    fleet.states[[2]] = 0.0  # the controller's integration writes the rows in place
    assert car.state.tolist() == [0.0] * 4


def test_a_car_sumo_left_on_an_internal_edge_but_no_lane_is_removed_not_stepped(monkeypatch):
    """moveToXY can leave a car on a junction's internal edge with no lane (traced on a
    random netgenerate network: road ':359_0', lane '', position invalid), and SUMO's next
    step then crashes; only remove() repairs it. Here getRoadID and getLaneID answer so for
    one driven car for a step, as SUMO did there: the car leaves the simulation, counted,
    and the others drive on. (Off the road, on a normal edge with no lane, a car is
    released as before: test_a_vehicle_driven_off_the_road_is_released_and_counted.)"""
    import libsumo
    from sumo_helpers import sumo_on

    with sumo_on("freeway") as (sim, controllers):
        sim.route.add("r", ["AB", "BC", "CD"])
        for k in range(3):
            sim.vehicle.add(f"car{k}", "r", departLane=str(k), departPos="50", departSpeed="20")
        ctl = attach(sim, _model(), fraction=1.0, junctions="kigras")
        controllers.append(ctl)
        for _ in range(20):
            sim.simulationStep()
        assert "car1" in ctl.driven
        lane, road = libsumo.vehicle.getLaneID, libsumo.vehicle.getRoadID
        monkeypatch.setattr(libsumo.vehicle, "getLaneID",
                            lambda vid: "" if vid == "car1" else lane(vid))
        monkeypatch.setattr(libsumo.vehicle, "getRoadID",
                            lambda vid: ":B_0" if vid == "car1" else road(vid))
        sim.simulationStep()
        monkeypatch.undo()
        sim.simulationStep()
        assert "car1" not in sim.vehicle.getIDList() and ctl.counters.releases["broken"] == 1
        assert {"car0", "car2"} <= set(ctl.driven) and ctl.counters.errors == 0
