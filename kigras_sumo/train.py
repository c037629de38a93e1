"""Training: cross-entropy with teacher forcing, AdamW + OneCycleLR, checkpoints, resume, DDP.

``kigras-sumo train --data SHARDS --out RUN`` (or ``torchrun --nproc_per_node N -m
kigras_sumo.cli train …``: one process per rank, gloo on CPU, NCCL on GPU). Every epoch
ends with the validation cross-entropy per site; ``RUN/ckpt.pt`` (written atomically) holds
model, optimiser, scheduler, step, epoch and the resolved configs, and a new run in the same
directory resumes from it. Scalars go to ``RUN/metrics.jsonl`` and, when the tensorboard
package is installed, to TensorBoard under ``RUN/tb``.
"""

from __future__ import annotations

import json
import os
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
import torch
import torch.distributed as dist

from kigras_sumo.atomic import atomic_write
from kigras_sumo.dataset import ShardSet
from kigras_sumo.errors import DataError
from kigras_sumo.model import KigrasModel, ModelConfig


@dataclass(frozen=True)
class TrainConfig:
    """batch_size: windows per step (summed over ranks); lr: OneCycle peak; epochs, or
    ``steps`` optimiser steps in all (0: epochs × steps per epoch); or stop after
    ``time_budget_s`` seconds (the schedule is then fitted to the budget measured on the
    first steps; with ``steps`` too, whichever ends first); ``max_train_sources``: cap
    on windows (0 = all).

    prev_dropout: the share of steps whose previous action is replaced by the start token
    (the model must then read the scene, not copy its last action — against the copycat
    failure of behaviour cloning with history); init: a model file (``RUN/model.pt``) to
    start from instead of random weights (fine-tuning; a checkpoint in ``out`` wins)."""

    batch_size: int = 256
    lr: float = 2e-4
    weight_decay: float = 0.01
    epochs: int = 10
    steps: int = 0
    pct_start: float = 0.1
    grad_clip: float = 1.0
    seed: int = 0
    time_budget_s: float = 0.0
    threads: int = 0  # torch threads per rank (0: torch's default)
    checkpoint_every_s: float = 600.0  # also checkpoint within an epoch, this often
    site_weights: dict[str, float] = field(default_factory=dict)  # site → repeats per epoch
    prev_dropout: float = 0.0
    init: str = ""

    def __post_init__(self) -> None:
        if self.batch_size < 1 or self.lr <= 0 or self.epochs < 1 or self.steps < 0:
            raise ValueError("TrainConfig: batch_size, lr and epochs must be positive, "
                             "steps ≥ 0")
        if not 0.0 <= self.prev_dropout < 1.0:
            raise ValueError("TrainConfig: prev_dropout must be in [0, 1)")
        bad = [k for k, v in self.site_weights.items()
               if not isinstance(v, (int, float)) or v < 0]
        if bad:
            raise ValueError(f"TrainConfig: site_weights must be ≥ 0 numbers ({', '.join(bad)})")


def epoch_order(site: np.ndarray, weights: dict[str, float], seed: int) -> np.ndarray:
    """The windows of one epoch, shuffled: window i (site (n,) str) appears ⌊w⌋ times and
    once more with probability w − ⌊w⌋, w = weights.get(site, 1) — the expected number of
    repeats is w (0 leaves a site out). Returns window indices (m,)."""
    rng = np.random.default_rng(seed)
    w = np.array([float(weights.get(s, 1.0)) for s in site]) if weights else np.ones(len(site))
    count = np.floor(w).astype(np.int64) + (rng.random(len(w)) < w - np.floor(w))
    return rng.permutation(np.repeat(np.arange(len(site)), count))


def _rank() -> tuple[int, int]:
    return (dist.get_rank(), dist.get_world_size()) if dist.is_initialized() else (0, 1)


def _init_distributed() -> torch.device:
    if int(os.environ.get("WORLD_SIZE", "1")) > 1 and not dist.is_initialized():
        backend = "nccl" if torch.cuda.is_available() else "gloo"
        dist.init_process_group(backend)
    if torch.cuda.is_available():
        local = int(os.environ.get("LOCAL_RANK", "0"))
        torch.cuda.set_device(local)
        return torch.device("cuda", local)
    return torch.device("cpu")


@torch.no_grad()
def evaluate(model: KigrasModel, data: ShardSet, device: torch.device, batch_size: int = 128
             ) -> dict[str, float]:
    """Validation cross-entropy (nats) over all valid steps, overall and per site."""
    model.eval()
    first, length, seq = data.windows(model.cfg.max_steps)
    total: dict[str, list[float]] = {}
    for lo in range(0, len(first), batch_size):
        sl = slice(lo, lo + batch_size)
        batch, targets = data.batch(first[sl], length[sl], model.cfg.max_steps)
        batch, targets = batch.to(device), targets.to(device)
        logits, _ = model(batch)
        ce = torch.nn.functional.cross_entropy(
            logits.flatten(0, 1), targets.flatten(), ignore_index=-1, reduction="none"
        ).view(targets.shape)
        valid = (targets >= 0).cpu().numpy()
        per = (ce.cpu().numpy() * valid).sum(1)
        for site, s, n in zip(data.seq_site[seq[sl]], per, valid.sum(1), strict=True):
            acc = total.setdefault(site, [0.0, 0])
            acc[0] += float(s)
            acc[1] += int(n)
    out = {f"val_ce/{k}": v[0] / max(v[1], 1) for k, v in sorted(total.items())}
    out["val_ce"] = sum(v[0] for v in total.values()) / max(1, sum(v[1] for v in total.values()))
    model.train()
    return out


def save_checkpoint(path: Path, model: KigrasModel, opt, sched, step: int, epoch: int,
                    model_cfg: ModelConfig, train_cfg: TrainConfig, extra: dict) -> None:
    state = {"model": model.state_dict(), "optimizer": opt.state_dict(),
             "scheduler": sched.state_dict(), "step": step, "epoch": epoch,
             "model_config": model_cfg.to_dict(), "train_config": asdict(train_cfg), **extra}
    with atomic_write(path) as f:
        torch.save(state, f)


class _Log:
    """metrics.jsonl (+ TensorBoard when installed), written by rank 0 only."""

    def __init__(self, out: Path, active: bool) -> None:
        self.active, self.file, self.tb = active, None, None
        if not active:
            return
        self.file = (out / "metrics.jsonl").open("a")
        try:
            from torch.utils.tensorboard import SummaryWriter

            self.tb = SummaryWriter(str(out / "tb"))
        except ImportError:
            self.tb = None

    def __call__(self, step: int, **scalars: float) -> None:
        if not self.active:
            return
        self.file.write(json.dumps({"step": step, "time": time.time(), **scalars}) + "\n")
        self.file.flush()
        if self.tb is not None:
            for k, v in scalars.items():
                self.tb.add_scalar(k, v, step)


def _plan_steps(cfg: TrainConfig, steps_per_epoch: int, probe) -> int:
    """Total optimiser steps: ``steps``, or epochs × steps per epoch; at most what fits
    the time budget."""
    total = cfg.steps or cfg.epochs * steps_per_epoch
    if cfg.time_budget_s > 0:
        t = time.perf_counter()
        for _ in range(3):
            probe()
        per_step = (time.perf_counter() - t) / 3
        total = min(total, max(1, int(0.95 * cfg.time_budget_s / per_step)))
    return total


def _schedule(opt, cfg: TrainConfig, total: int, step: int, state: dict | None):
    """OneCycleLR over ``total`` steps; resuming the same plan restores its state, a longer
    plan (more epochs) runs a second cycle over the steps still to go."""
    same = state is not None and state["scheduler"].get("total_steps") == total
    n = total if state is None or same else max(1, total - step)
    sched = torch.optim.lr_scheduler.OneCycleLR(opt, max_lr=cfg.lr, total_steps=n,
                                                pct_start=cfg.pct_start)
    if same:
        sched.load_state_dict(state["scheduler"])
    return sched


@dataclass
class _Loop:
    """One rank's training run once set up: the model (``net`` its DDP wrapper), optimiser,
    training windows (``first``, ``length``, sequence ``site``), and the loop's place —
    what :func:`train` builds and each :meth:`epoch_steps` advances."""

    cfg: TrainConfig
    model: KigrasModel
    net: torch.nn.Module
    opt: torch.optim.Optimizer
    data: ShardSet
    windows: tuple[np.ndarray, np.ndarray, np.ndarray]  # first, length, site
    device: torch.device
    rank: int
    world: int
    per_rank: int
    windows_per_epoch: int  # its expected size under the site weights, every epoch and rank
    drop: torch.Generator  # prev_dropout's draws
    step: int = 0
    epoch: int = 0
    total: int = 0

    @property
    def steps_per_epoch(self) -> int:
        return max(1, self.windows_per_epoch // (self.per_rank * self.world))

    def run_step(self, sel: np.ndarray) -> torch.Tensor:
        """Forward and backward of the windows ``sel`` (no optimiser step); the loss."""
        first, length, _ = self.windows
        w, start = self.model.cfg.max_steps, self.model.cfg.start_token
        batch, targets = self.data.batch(first[sel], length[sel], w)
        if self.cfg.prev_dropout > 0:
            hide = torch.rand(batch.prev.shape, generator=self.drop) < self.cfg.prev_dropout
            batch.prev.masked_fill_(hide, start)
        _, loss = self.net(batch.to(self.device), targets.to(self.device))
        self.opt.zero_grad(set_to_none=True)
        loss.backward()
        torch.nn.utils.clip_grad_norm_(self.model.parameters(), self.cfg.grad_clip)
        return loss

    def plan(self) -> int:
        """Total steps (:func:`_plan_steps`, probed on a typical batch), the same on every
        rank."""
        n = len(self.windows[0])
        probe = np.random.default_rng(self.cfg.seed).choice(n, min(self.per_rank, n),
                                                            replace=False)
        total = _plan_steps(self.cfg, self.steps_per_epoch, lambda: self.run_step(probe))
        if self.world > 1:  # every rank must run the same schedule
            t = torch.tensor([total], device=self.device)
            dist.broadcast(t, 0)
            total = int(t.item())
        return total

    def epoch_steps(self, sched, bar, log, save, started: float) -> None:
        """The rest of this epoch's steps (from ``step``), logging every 10th; ``save()``
        a checkpoint every ``checkpoint_every_s``; stops at ``total`` or out of time."""
        cfg, last_save = self.cfg, time.perf_counter()
        order = epoch_order(self.windows[2], cfg.site_weights, cfg.seed + self.epoch)
        order = np.resize(order, max(len(order), self.steps_per_epoch * self.per_rank
                                     * self.world))
        for i in range(self.step - self.epoch * self.steps_per_epoch, self.steps_per_epoch):
            lo = (i * self.world + self.rank) * self.per_rank
            loss = self.run_step(order[lo:lo + self.per_rank])
            self.opt.step()
            sched.step()
            self.step += 1
            bar.update(1)
            if self.step % 10 == 0 or self.step == self.total:
                ce = float(loss.detach())
                log(self.step, train_ce=ce, lr=sched.get_last_lr()[0])
                bar.set_postfix(ce=f"{ce:.3f}")
            if self.rank == 0 and time.perf_counter() - last_save > cfg.checkpoint_every_s:
                save({})
                last_save = time.perf_counter()
            over = cfg.time_budget_s > 0 and time.perf_counter() - started > cfg.time_budget_s
            if self.step >= self.total or over:  # a slower machine than the probe: stop
                self.total = self.step if over else self.total
                break
        self.epoch += 1


def _setup(data: list[Path], model_cfg: ModelConfig, cfg: TrainConfig
           ) -> tuple[_Loop, ShardSet]:
    """The distributed group, seeds, data, model and optimiser of a run: its loop (at step
    0, nothing planned) and the validation set."""
    device = _init_distributed()
    rank, world = _rank()
    if cfg.threads:
        torch.set_num_threads(cfg.threads)
    torch.manual_seed(cfg.seed + rank)
    train_set = ShardSet.load(data, "train")
    val_set = ShardSet.load(data, "val")
    model = KigrasModel(model_cfg).to(device)
    if cfg.init:
        _init_from(model, Path(cfg.init))
    net = torch.nn.parallel.DistributedDataParallel(model) if world > 1 else model
    opt = torch.optim.AdamW(model.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
    first, length, seq = train_set.windows(model_cfg.max_steps)
    site = train_set.seq_site[seq]
    per_rank = max(1, cfg.batch_size // world)
    expected = int(sum(float(cfg.site_weights.get(s, 1.0)) for s in site))
    loop = _Loop(cfg, model, net, opt, train_set, (first, length, site), device, rank, world,
                 per_rank, expected, torch.Generator().manual_seed(cfg.seed + 1000 + rank))
    return loop, val_set


def train(data: list[Path], out: Path, model_cfg: ModelConfig = ModelConfig(),
          cfg: TrainConfig = TrainConfig(), show_progress: bool = True) -> dict:
    """Train (or resume) a model on the shards under ``data``; returns the summary."""
    from tqdm import tqdm

    out.mkdir(parents=True, exist_ok=True)
    loop, val_set = _setup(data, model_cfg, cfg)
    model, rank = loop.model, loop.rank
    loop.total = loop.plan()
    ckpt = out / "ckpt.pt"
    loop.step, loop.epoch, state = _resume(ckpt, model, loop.opt, loop.device)
    sched = _schedule(loop.opt, cfg, loop.total, loop.step, state)
    log = _Log(out, rank == 0)
    bar = tqdm(total=loop.total, initial=loop.step, desc="train", unit="step",
               disable=not show_progress or rank != 0)

    def save(extra: dict) -> None:
        save_checkpoint(ckpt, model, loop.opt, sched, loop.step, loop.epoch, model_cfg, cfg,
                        extra)

    val: dict[str, float] = {}
    started = time.perf_counter()
    while loop.step < loop.total:
        loop.epoch_steps(sched, bar, log, save, started)
        val = evaluate(model, val_set, loop.device)
        if rank == 0:
            log(loop.step, **val)
            save({"val": val})
            bar.write(f"epoch {loop.epoch}: step {loop.step}/{loop.total}, "
                      f"val CE {val['val_ce']:.3f}")
    bar.close()
    summary = {"steps": loop.step, "epochs": loop.epoch, "val": val,
               "parameters": model.num_parameters(), "train_windows": len(loop.windows[0]),
               "windows_per_epoch": loop.windows_per_epoch,
               "train_samples": loop.data.num_samples, "val_samples": val_set.num_samples,
               "world_size": loop.world, "seconds": time.perf_counter() - started,
               "model_config": model_cfg.to_dict(), "train_config": asdict(cfg)}
    _finish(out, model, summary, rank)
    return summary


def _init_from(model: KigrasModel, path: Path) -> None:
    """Start from the weights of a model file (its architecture must be this one)."""
    from kigras_sumo.load import load_model

    src = load_model(path)
    if src.cfg.to_dict() != model.cfg.to_dict():
        raise DataError(path, "init model's architecture differs from the [model] config")
    model.load_state_dict(src.state_dict())


def _resume(ckpt: Path, model: KigrasModel, opt, device: torch.device
            ) -> tuple[int, int, dict | None]:
    """Load model and optimiser from ``ckpt`` if it exists: (step, epoch, state)."""
    if not ckpt.exists():
        return 0, 0, None
    state = torch.load(ckpt, map_location=device, weights_only=False)
    model.load_state_dict(state["model"])
    opt.load_state_dict(state["optimizer"])
    return state["step"], state["epoch"], state


def _finish(out: Path, model: KigrasModel, summary: dict, rank: int) -> None:
    """Export the model and summary (rank 0), then leave the process group."""
    if rank == 0:
        export_model(out / "model.pt", model, summary)
        with atomic_write(out / "summary.json", "w") as f:
            json.dump(summary, f, indent=2)
    if os.environ.get("KIGRAS_DUMP_RANK_WEIGHTS"):  # for the multi-process test
        torch.save(model.state_dict(), out / f"rank{rank}.pt")
    if dist.is_initialized():
        dist.barrier()
        dist.destroy_process_group()


def export_model(path: Path, model: KigrasModel, info: dict) -> None:
    """The weights a user loads: state dict, model config and vocabulary, and ``info``."""
    from kigras_sumo.actions import ActionVocab

    vocab = ActionVocab()
    state = {"format": "kigras-sumo-model", "version": 1, "model": model.state_dict(),
             "model_config": model.cfg.to_dict(), "info": info,
             "vocab": {"accel": vocab.accel_values.tolist(),
                       "yaw_rate": vocab.yaw_rate_values.tolist()}}
    with atomic_write(path) as f:
        torch.save(state, f)
