"""Time constants shared by every layer.

The logs (and the 10 Hz outputs of rollouts) are sampled every ``DT_LOG`` seconds; the
model decides one action every ``DT_MODEL`` seconds. Code never writes a bare 0.1 or 5.
"""

DT_LOG: float = 0.1
"""Log sampling interval (s): NGSIM, CommonRoad and Waymo scenes are 10 Hz."""

DT_MODEL: float = 0.5
"""Model decision interval (s): one KiGRAS action is held for this long (2 Hz)."""

LOG_STEPS_PER_ACTION: int = round(DT_MODEL / DT_LOG)
"""Log steps covered by one action (5)."""

LOG_SMOOTHING_S: float = 0.5
"""σ (s) of the Gaussian smoothing of real logs before labelling (kigras_sumo.smoothing).
On all NGSIM recordings (``python tools/measure_smoothing.py``, docs/smoothing.json) it
cuts the mean change between consecutive 0.5 s action labels from 1.77 to 0.49 m/s² on
US-101, 2.23 to 0.76 on Peachtree, 1.03 to 0.30 on Lankershim, 0.76 to 0.41 on I-80,
while the labels' replay stays within 0.09 m of the raw US-101 log (p95 0.24 m)."""
