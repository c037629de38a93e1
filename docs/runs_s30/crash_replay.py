"""Replay calls.jsonl on libsumo without the model: python replay.py [--drop VID,…] [--drop-after T] [--until T]"""
import argparse, json, faulthandler, sys
from collections import defaultdict
faulthandler.enable()
import libsumo
ap = argparse.ArgumentParser()
ap.add_argument("--drop", default="")
ap.add_argument("--drop-after", type=float, default=-1.0)
ap.add_argument("--drop-fn", default="")
ap.add_argument("--until", type=float, default=900.0)
ap.add_argument("--drop-before", type=float, default=1e9)
args = ap.parse_args()
drop = set(filter(None, args.drop.split(",")))
dropfn = set(filter(None, args.drop_fn.split(",")))
lines = open("/tmp/s30/crash/calls.jsonl").read().splitlines()
cmd = json.loads(lines[0])["cmd"]
calls = defaultdict(list)
for l in lines[1:]:
    c = json.loads(l); calls[round(c["t"], 2)].append(c)
cmd = [x for x in cmd]
libsumo.start(cmd)
n = 0
while libsumo.simulation.getTime() < args.until - 1e-9:
    libsumo.simulationStep()
    t = round(libsumo.simulation.getTime(), 2)
    for c in calls.get(t, ()):
        if args.drop_after <= t <= args.drop_before and (c["a"][0] in drop or c["f"] in dropfn or not (drop or dropfn)):
            continue
        try:
            getattr(libsumo.vehicle, c["f"])(*c["a"], **c["k"]); n += 1
        except Exception as e:
            pass
print("replayed to", libsumo.simulation.getTime(), "calls", n, flush=True)
libsumo.close()
