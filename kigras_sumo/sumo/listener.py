"""Registering a controller's step listener with SUMO (libsumo or traci), kept alive.

The controller is anything with ``step(t) -> bool``, ``listener_id`` and ``dropped``
(:class:`kigras_sumo.sumo.controller.KigrasController`).
"""

from __future__ import annotations

_ALIVE: list = []  # (listener, controller) pairs SUMO may still call


def add_listener(sim, controller) -> None:
    """Register the controller's step listener with SUMO and keep the listener object
    alive until SUMO has dropped it: SUMO holds only a raw pointer, and libsumo keeps
    listeners across close() and start() — a listener freed before its next call (say,
    its controller went out of scope after the run) crashes the next simulation."""
    _ALIVE[:] = [(lis, ctl) for lis, ctl in _ALIVE if not ctl.dropped]
    listener = _listener(sim, controller)
    controller.listener_id = sim.addStepListener(listener)
    _ALIVE.append((listener, controller))


def _listener(sim, controller):
    """A StepListener of the simulator's own class delegating to the controller."""
    base = sim.StepListener

    class _Listener(base):
        def step(self, t=0):
            return controller.step(t)

    return _Listener()
