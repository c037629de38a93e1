"""Synthetic cars for the guard's tests: boxes on the pair scene's straight road."""

import numpy as np

from kigras_sumo.data.carfollowing import FollowingPair, pair_scene
from kigras_sumo.tokens import StaticMap, WorldState, build_tokens
from kigras_sumo.types import AgentType


def cars(xy, yaw, speed):
    """A world of 4.5 × 1.8 m cars at ``xy`` (n, 2) m, ``yaw`` (n,) rad, ``speed`` (n,) m/s."""
    n = len(xy)
    return WorldState(xy=np.asarray(xy, float), yaw=np.asarray(yaw, float),
                      speed=np.asarray(speed, float), length=np.full(n, 4.5),
                      width=np.full(n, 1.8), agent_type=np.full(n, AgentType.VEHICLE, np.int8),
                      valid=np.ones(n, bool))


def crowd(n: int, rng: np.random.Generator, yaw_sd: float):
    """Token sets of n cars scattered over the pair scene's road (headings ~ N(0, yaw_sd)
    rad, 0–25 m/s), all on its route."""
    scene = pair_scene(FollowingPair("p", np.zeros(3), np.zeros(3), np.full(3, 50.0),
                                     np.zeros(3), 4.5, 1.8, 4.5, 1.8))
    world = cars(np.column_stack([rng.uniform(-100, 300, n), rng.uniform(-4, 4, n)]),
                 rng.normal(0.0, yaw_sd, n), rng.uniform(0, 25, n))
    return build_tokens(world, np.arange(n), StaticMap.build(scene.roadmap),
                        scene.signals[:, 0], np.repeat(scene.routes[[0]], n, 0))
