import subprocess, sys, time, json, libsumo
libsumo.start(["sumo", "-c", "out/bench_city/grid10/city.sumocfg", "--no-step-log"])
for _ in range(3000): libsumo.simulationStep()
def steps(n=100):
    t = time.perf_counter()
    for _ in range(n): libsumo.simulationStep()
    return (time.perf_counter() - t) / n * 1e3
load = sys.argv[1]
code = {"fusion": """
import pickle, torch
torch.set_num_threads(1)
from kigras_sumo.load import load_model
from kigras_sumo.rollout import token_batch
c = pickle.load(open('out/capture.pkl','rb')); ts = c[0][1]
m = load_model(); b = token_batch(ts, torch.zeros(len(ts.agent_mask), dtype=torch.long))
print('ready', flush=True)
with torch.inference_mode():
    while True: m.encode(b)
""", "gemm": """
import torch
torch.set_num_threads(1)
a = torch.randn(512, 512)
print('ready', flush=True)
while True: a @ a
""", "spin": """
print('ready', flush=True)
x = 0
while True: x += 1
"""}[load]
import signal, statistics
p = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True)
p.stdout.readline()
ratios, alone, loaded = [], [], []
for _ in range(12):
    p.send_signal(signal.SIGSTOP); time.sleep(0.05); a = steps(20)
    p.send_signal(signal.SIGCONT); time.sleep(0.05); b = steps(20)
    alone.append(a); loaded.append(b); ratios.append(b / a)
p.kill(); p.wait()
print(load, json.dumps({"alone_ms": round(statistics.median(alone), 2), "loaded_ms": round(statistics.median(loaded), 2), "ratio_median": round(statistics.median(ratios), 3)}))
