"""Car-following on leader–follower pairs: IDM and Krauss (default and calibrated) and KiGRAS.

Each pair's leader is replayed from the log; the follower starts from its logged state
and is driven by a model for the rest of the pair. The rule-based models are the ones SUMO
implements, in their textbook form on SUMO's update (Euler: the new speed moves the
vehicle over the step), with SUMO's default parameters as the "default" variant:

- IDM (Treiber): a = a_max (1 − (v / v0)^δ − (s* / s)²), s* = s0 + max(0, vT + v Δv /
  (2 √(a_max b))), s the bumper gap;
- Krauss (SUMO's default model): v_safe = v_l + (g − v_l τ) / ((v + v_l) / (2b) + τ) with
  g the gap beyond minGap, v' = max(0, min(v + a dt, v_safe, v_max) − σ a dt ξ), ξ ~ U[0, 1).

Calibration minimises the mean spacing RMSE over the training pairs (bounded Powell from
the defaults; Krauss calibrated deterministic, σ = 0). KiGRAS drives the follower with the
SUMO-free closed-loop rollout on a straight three-lane road, the leader its only neighbour.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from kigras_sumo.baselines import B_MAX, IDMParams, idm_accel
from kigras_sumo.data.carfollowing import FollowingPair

SPEED_LIMIT = 29.06  # m/s: I-80's 65 mph, the desired speed of the default variants


@dataclass(frozen=True)
class IDM:
    """SUMO's IDM defaults: accel, decel (b), tau (T), minGap (s0); v0 the speed limit."""

    a_max: float = 2.6
    b: float = 4.5
    headway: float = 1.0
    s0: float = 2.5
    v0: float = SPEED_LIMIT
    delta: float = 4.0

    def next_speed(self, v, gap, v_lead, dt: float, rng) -> np.ndarray:
        p = IDMParams(self.a_max, self.b, self.headway, self.s0, self.delta)
        a = idm_accel(v, np.asarray(self.v0), gap, v - v_lead, p)  # the one IDM formula
        return np.maximum(v + np.maximum(a, -B_MAX) * dt, 0.0)


@dataclass(frozen=True)
class Krauss:
    """SUMO's Krauss defaults: accel, decel, tau, minGap, sigma; v_max the speed limit."""

    accel: float = 2.6
    decel: float = 4.5
    tau: float = 1.0
    min_gap: float = 2.5
    v_max: float = SPEED_LIMIT
    sigma: float = 0.5

    def next_speed(self, v, gap, v_lead, dt: float, rng) -> np.ndarray:
        g = gap - self.min_gap
        v_safe = v_lead + (g - v_lead * self.tau) / ((v + v_lead) / (2 * self.decel) + self.tau)
        v_des = np.minimum(np.minimum(v + self.accel * dt, v_safe), self.v_max)
        noise = rng.random(np.shape(v)) if self.sigma > 0 else 0.0
        return np.maximum(v_des - self.sigma * self.accel * dt * noise, 0.0)


BOUNDS = {"IDM": {"a_max": (0.2, 4.0), "b": (0.5, 6.0), "headway": (0.3, 3.0),
                  "s0": (0.5, 6.0), "v0": (5.0, 40.0)},
          "Krauss": {"accel": (0.2, 4.0), "decel": (0.5, 8.0), "tau": (0.3, 3.0),
                     "min_gap": (0.5, 6.0), "v_max": (5.0, 40.0)}}


@dataclass(frozen=True)
class Batch:
    """P pairs padded to T steps: leader front (P, T), speeds, follower start, mask."""

    leader_pos: np.ndarray
    leader_speed: np.ndarray
    leader_length: np.ndarray
    follower_pos0: np.ndarray
    follower_speed0: np.ndarray
    log_gap: np.ndarray
    log_speed: np.ndarray
    mask: np.ndarray

    @staticmethod
    def of(pairs: list[FollowingPair]) -> Batch:
        t = max(p.num_steps for p in pairs)

        def pad(x: np.ndarray) -> np.ndarray:
            return np.concatenate([x, np.full(t - len(x), x[-1])])

        mask = np.array([np.arange(t) < p.num_steps for p in pairs])
        return Batch(np.stack([pad(p.leader_pos) for p in pairs]),
                     np.stack([pad(p.leader_speed) for p in pairs]),
                     np.array([p.leader_length for p in pairs]),
                     np.array([p.follower_pos[0] for p in pairs]),
                     np.array([p.follower_speed[0] for p in pairs]),
                     np.stack([pad(p.gap()) for p in pairs]),
                     np.stack([pad(p.follower_speed) for p in pairs]), mask)


def simulate(model: IDM | Krauss, batch: Batch, dt: float = 0.1, seed: int = 0
             ) -> tuple[np.ndarray, np.ndarray]:
    """Follower gaps and speeds (P, T) under ``model``, the leaders replayed."""
    rng = np.random.default_rng(seed)
    p, t = batch.mask.shape
    pos, v = batch.follower_pos0.copy(), batch.follower_speed0.copy()
    gaps, speeds = np.zeros((p, t)), np.zeros((p, t))
    for k in range(t):
        gap = batch.leader_pos[:, k] - batch.leader_length - pos
        gaps[:, k], speeds[:, k] = gap, v
        if k + 1 < t:
            v = model.next_speed(v, gap, batch.leader_speed[:, k], dt, rng)
            pos = pos + v * dt
    return gaps, speeds


def scores(gaps: np.ndarray, speeds: np.ndarray, batch: Batch) -> dict[str, np.ndarray]:
    """Per pair (P,): spacing RMSE (m), speed RMSE (m/s), collided, minimum gap (m)."""
    m = batch.mask
    n = m.sum(1)
    rmse = lambda a, b: np.sqrt((np.where(m, a - b, 0.0) ** 2).sum(1) / n)  # noqa: E731
    return {"spacing_rmse": rmse(gaps, batch.log_gap), "speed_rmse": rmse(speeds, batch.log_speed),
            "collided": (np.where(m, gaps, np.inf) < 0).any(1),
            "min_gap": np.where(m, gaps, np.inf).min(1)}


def calibrate(kind: type[IDM] | type[Krauss], pairs: list[FollowingPair],
              max_evals: int = 2000) -> tuple[IDM | Krauss, float]:
    """The parameters minimising the mean spacing RMSE over ``pairs`` and that RMSE."""
    from scipy.optimize import minimize

    batch = Batch.of(pairs)
    base = kind() if kind is IDM else kind(sigma=0.0)
    names = list(BOUNDS[kind.__name__])
    bounds = [BOUNDS[kind.__name__][k] for k in names]

    def objective(x: np.ndarray) -> float:
        model = replace(base, **dict(zip(names, map(float, x), strict=True)))
        return float(scores(*simulate(model, batch), batch)["spacing_rmse"].mean())

    x0 = np.array([getattr(base, k) for k in names])
    res = minimize(objective, x0, method="Powell", bounds=bounds,
                   options={"maxfev": max_evals, "xtol": 1e-3, "ftol": 1e-4})
    best = replace(base, **dict(zip(names, map(float, res.x), strict=True)))
    return best, float(res.fun)


def kigras_follow(model, pair: FollowingPair, rollouts: int = 4, seed: int = 0,
                  sampling=None, guard=None) -> tuple[np.ndarray, np.ndarray]:
    """Gaps and speeds (R, T) of the follower driven by KiGRAS from 1 s of logged history
    (the first 10 steps are the log), the leader replayed as the only other agent;
    ``guard``: the optional safe-speed guard (:class:`kigras_sumo.guard.GuardConfig`)."""
    from kigras_sumo.data.carfollowing import pair_scene
    from kigras_sumo.rollout import RolloutConfig, rollout
    from kigras_sumo.sampling import SamplingConfig
    from kigras_sumo.tokens import StaticMap

    scene = pair_scene(pair)
    cfg = RolloutConfig(num_rollouts=rollouts, current=10, seed=seed,
                        sampling=sampling or SamplingConfig(), guard=guard)
    res = rollout(model, scene, StaticMap.build(scene.roadmap), cfg, driven=np.array([0]))
    st = res.states[:, 0]  # (R, F, 4) centre x, y, yaw, v from step 10 on
    front = st[..., 0] + 0.5 * pair.follower_length * np.cos(st[..., 2])
    lead = pair.leader_pos - pair.leader_length
    gaps = np.concatenate([np.broadcast_to(pair.gap()[:10], (rollouts, 10)),
                           lead[None, 10:] - front], 1)
    speeds = np.concatenate([np.broadcast_to(pair.follower_speed[:10], (rollouts, 10)),
                             st[..., 3]], 1)
    return gaps, speeds


def compare(model, train: list[FollowingPair], val: list[FollowingPair], rollouts: int = 4,
            progress=None) -> tuple[dict, dict]:
    """Every method on the validation pairs: (metrics, gaps). ``metrics``: method → mean
    spacing / speed RMSE over pairs, pairs with a collision, smallest gap, and the
    parameters; ``gaps``: method → (P, T) gaps (KiGRAS: its first rollout) for pictures.
    KiGRAS's figures are means over its ``rollouts`` sampled futures per pair; it runs as
    it is (``kigras``) and with the safe-speed guard (``kigras_guard``)."""
    batch = Batch.of(val)
    out, gaps = {"log": _summary(scores(batch.log_gap, batch.log_speed, batch))}, {
        "log": batch.log_gap}
    variants = {"idm_default": IDM(), "krauss_default": Krauss()}
    for name, kind in (("idm_calibrated", IDM), ("krauss_calibrated", Krauss)):
        variants[name], train_rmse = calibrate(kind, train)
        out[name] = {"train_spacing_rmse": train_rmse}
    for name, m in variants.items():
        g, v = simulate(m, batch)
        s = scores(g, v, batch)
        out[name] = {**out.get(name, {}), **_summary(s), "params": vars(m).copy()}
        gaps[name] = g
    if model is not None:
        from kigras_sumo.guard import GuardConfig

        for name, guard in (("kigras", None), ("kigras_guard", GuardConfig())):
            out[name], gaps[name] = _kigras_rows(model, val, rollouts, guard, batch, progress)
    return out, gaps


def _kigras_rows(model, val: list[FollowingPair], rollouts: int, guard, batch: Batch,
                 progress) -> tuple[dict, np.ndarray]:
    """KiGRAS on every validation pair: its summary and (P, T) gaps of its first rollout."""
    rows = []
    for k, pair in enumerate(val):
        g, v = kigras_follow(model, pair, rollouts, seed=k, guard=guard)
        rows.append((scores(g, v, Batch.of([pair] * rollouts)), g[0]))
        if progress is not None:
            progress(1)
    merged = {key: np.concatenate([r[0][key] for r in rows]) for key in rows[0][0]}
    gaps = np.stack([np.pad(g, (0, batch.mask.shape[1] - len(g)), mode="edge")
                     for _, g in rows])
    return {**_summary(merged), "rollouts": rollouts}, gaps


def _summary(s: dict[str, np.ndarray]) -> dict:
    return {"pairs": int(len(s["spacing_rmse"])),
            "spacing_rmse": float(s["spacing_rmse"].mean()),
            "speed_rmse": float(s["speed_rmse"].mean()),
            "collisions": int(s["collided"].sum()), "min_gap": float(s["min_gap"].min())}


def report(metrics: dict) -> str:
    lines = ["# Car-following on NGSIM I-80 validation pairs\n",
             "| method | pairs | spacing RMSE (m) | speed RMSE (m/s) | with a collision | "
             "smallest gap (m) |", "|---|---|---|---|---|---|"]
    for name, m in metrics.items():
        lines.append(f"| {name} | {m['pairs']} | {m['spacing_rmse']:.2f} | "
                     f"{m['speed_rmse']:.2f} | {m['collisions']} | {m['min_gap']:.2f} |")
    return "\n".join(lines) + "\n"
