"""tools/random_city.py: a random netgenerate city SUMO loads, with its own end and SUMO's
default step length."""

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))

from random_city import random_city  # noqa: E402

from kigras_sumo.sumo.record import config_step_length  # noqa: E402
from kigras_sumo.sumo.run import sumo_end  # noqa: E402


def test_a_random_city_loads_in_sumo_with_mixed_types(tmp_path):
    import libsumo

    files = random_city(tmp_path, iterations=10, period=5.0, end=60.0)
    cfg = Path(files["config"])
    assert config_step_length(cfg) == 1.0  # none given: SUMO's default
    libsumo.start(["sumo", "-c", str(cfg), "--no-step-log", "true", "--no-warnings", "true"])
    try:
        assert sumo_end(libsumo) == 60.0
        for _ in range(10):  # the route file is read as the simulation goes
            libsumo.simulationStep()
        types = set(libsumo.vehicletype.getIDList())  # those drawn (12 trips here)
        assert "car" in types and types <= {"car", "truck", "bus", "moto", "bike"} | {
            t for t in types if t.startswith("DEFAULT_")}
        assert len(libsumo.lane.getIDList()) > 20
    finally:
        libsumo.close()
