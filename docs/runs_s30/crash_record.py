"""Record every mutating libsumo call of the plugin (seed 1 of the random city) to calls.jsonl."""
import json, faulthandler
faulthandler.enable()
from pathlib import Path
from kigras_sumo.parallel import sleeping_omp_threads
sleeping_omp_threads()
import libsumo
import kigras_sumo.sumo.run as R
out = open("/tmp/s30/crash/calls.jsonl", "w", buffering=1)
cmd_seen = {}
orig = R.run_command
def cmd(*a, **k):
    c = orig(*a, **k); cmd_seen["cmd"] = c
    out.write(json.dumps({"cmd": c}) + "\n")
    return c
R.run_command = cmd
for name in ("moveToXY", "setPreviousSpeed", "setLaneChangeMode", "setRoute", "setSpeedFactor",
             "setSpeedMode", "slowDown"):
    f = getattr(libsumo.vehicle, name)
    def g(*a, _f=f, _n=name, **k):
        out.write(json.dumps({"t": round(libsumo.simulation.getTime(), 2), "f": _n,
                              "a": list(a), "k": k}) + "\n")
        return _f(*a, **k)
    setattr(libsumo.vehicle, name, g)
from kigras_sumo.load import load_model
from kigras_sumo.guard import GuardConfig
from kigras_sumo.sumo.controller import TakeoverConfig
R.run(Path("/tmp/s30/user/rand.sumocfg"), Path("/tmp/s30/crash/rec"), load_model(None),
      TakeoverConfig(fraction=0.5, seed=1), end=900.0, fcd=False, guard=GuardConfig())
