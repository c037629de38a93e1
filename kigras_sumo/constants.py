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
On NGSIM (``python tools/measure_smoothing.py``) it cuts the mean change between
consecutive 0.5 s action labels from 1.9 to 0.5 m/s² on US-101, 2.8 to 0.8 on Peachtree,
1.2 to 0.5 on Lankershim, and moves positions by 0.09 m on average."""
