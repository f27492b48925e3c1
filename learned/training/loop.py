"""The training loop: both stages one after the other with AdamW, warm-up and cosine decay, a fixed
number of steps (a run repeats for a seed), checkpoints and resume, a progress line, and a thread
tuner for shared machines.
"""
from __future__ import annotations

import json
import math
import os
import sys
import time
from pathlib import Path

import numpy as np
import torch

from .batches import Batches
from .config import TrainConfig
from .data import KeypointDataset
from .losses import stage_loss
from ..model import KeypointModel, ModelConfig


def _lr(step: int, total: int, cfg: TrainConfig) -> float:
    if step < cfg.warmup_steps:
        return cfg.lr * (step + 1) / cfg.warmup_steps
    t = (step - cfg.warmup_steps) / max(total - cfg.warmup_steps, 1)
    return cfg.lr * (0.02 + 0.98 * 0.5 * (1 + math.cos(math.pi * min(t, 1.0))))


# -- training -------------------------------------------------------------------------------------
class Progress:
    def __init__(self, label: str, total: int, stream=sys.stderr):
        self.label, self.total, self.stream = label, total, stream
        self.t0 = time.perf_counter()
        self.last = 0.0

    def update(self, step: int, loss: float, extra: str = "", force: bool = False) -> None:
        now = time.perf_counter()
        if not force and now - self.last < 0.5 and step < self.total:
            return
        self.last = now
        el = now - self.t0
        rate = step / el if el > 0 else 0.0
        eta = (self.total - step) / rate if rate > 0 else float("nan")
        print(f"\r{self.label}: step {step}/{self.total} ({100 * step / self.total:3.0f} %)  loss {loss:7.4f}  "
              f"{extra}  {rate:5.1f} steps/s  ETA {eta:5.0f} s ", end="", file=self.stream, flush=True)

    def close(self) -> float:
        print(file=self.stream, flush=True)
        return time.perf_counter() - self.t0


class _ThreadTuner:
    """threads = 0: every `period` steps, time a few steps at 1 and at the machine's CPU count
    threads and keep the faster — on a shared machine two OpenMP threads can be several times
    slower than one when another process holds a core."""

    def __init__(self, _unused, period: int = 150, probe: int = 8):
        import os
        self.choices = sorted({1, max(1, os.cpu_count() or 1)})
        self.period, self.probe = period, probe
        self.times: dict[int, list[float]] = {}
        self.current = torch.get_num_threads()

    def before(self, step: int) -> None:
        phase = step % self.period
        if len(self.choices) > 1 and phase < self.probe * len(self.choices):
            torch.set_num_threads(self.choices[phase // self.probe])
        else:
            torch.set_num_threads(self.current)

    def after(self, step: int, seconds: float) -> None:
        phase = step % self.period
        if len(self.choices) < 2 or phase >= self.probe * len(self.choices):
            return
        n = torch.get_num_threads()
        if phase % self.probe == 0:
            self.times[n] = []                  # the first step at a thread count warms up
        else:
            self.times[n].append(seconds)
        if phase == self.probe * len(self.choices) - 1:
            self.current = min(self.choices, key=lambda c: float(np.median(self.times.get(c) or [np.inf])))


def _save_checkpoint(path: Path, model, opt, stage: str, step: int, rng, history) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp")
    torch.save({"model": model.state_dict(), "config": model.config.to_dict(), "opt": opt.state_dict(),
                "stage": stage, "step": step, "rng": json.dumps(rng.bit_generator.state),
                "torch_rng": torch.get_rng_state(), "history": history}, tmp)
    tmp.replace(path)


def train_stage(model: KeypointModel, stage: str, batches: Batches, steps: int, cfg: TrainConfig,
                checkpoint: Path | None = None, checkpoint_every: int = 200, start_step: int = 0,
                opt_state=None, history: list | None = None, progress: bool = True) -> dict:
    """Train one stage ("coarse" or "fine") for `steps` steps; returns losses and timing."""
    net = getattr(model, stage)
    other = model.fine if stage == "coarse" else model.coarse
    net.train()
    other.eval()
    opt = torch.optim.AdamW(net.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
    if opt_state is not None:
        opt.load_state_dict(opt_state)
    history = [] if history is None else history
    stride = model.coarse_stride_px if stage == "coarse" else model.config.fine.out_stride
    bar = Progress(f"train {stage}", steps) if progress else None
    ema = None
    t0 = time.perf_counter()
    tuner = _ThreadTuner(cfg.threads) if cfg.threads == 0 else None
    for step in range(start_step, steps):
        if tuner:
            tuner.before(step)
        ts = time.perf_counter()
        for g in opt.param_groups:
            g["lr"] = _lr(step, steps, cfg)
        if stage == "coarse":
            x, tgt, vis, score = batches.coarse(cfg.coarse_batch)
            pts, pres, logp = model.coarse_forward(x)
        else:
            x, tgt, vis, score = batches.fine(cfg.fine_batch)
            pts, pres, logp = model.fine_forward(x)
        loss, parts = stage_loss(pts, pres, logp, tgt, vis, score, stride, cfg)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        torch.nn.utils.clip_grad_norm_(net.parameters(), 5.0)
        opt.step()
        lv = loss.item()
        ema = lv if ema is None else 0.98 * ema + 0.02 * lv
        history.append([stage, step, round(lv, 5), round(parts["l1"] * stride, 4), round(parts["ce"], 4),
                        round(parts["bce"], 4)])
        if tuner:
            tuner.after(step, time.perf_counter() - ts)
        if bar:
            thr = f", {torch.get_num_threads()} thr" if tuner else ""
            bar.update(step + 1, ema, f"(L1 {parts['l1'] * stride:5.2f} px{thr})")
        if checkpoint is not None and (step + 1) % checkpoint_every == 0:
            _save_checkpoint(checkpoint, model, opt, stage, step + 1, batches.rng, history)
    seconds = bar.close() if bar else time.perf_counter() - t0
    load = os.getloadavg()[1] if hasattr(os, "getloadavg") else None
    net.eval()
    losses = [h[2] for h in history if h[0] == stage]
    head = float(np.mean(losses[:20])) if losses else float("nan")
    tail = float(np.mean(losses[-50:])) if losses else float("nan")
    return {"steps": steps, "seconds": round(seconds, 1), "steps_per_s": round((steps - start_step) / max(seconds, 1e-9), 2),
            "machine_load_5min": None if load is None else round(load, 2),
            "loss_first_20": round(head, 4), "loss_last_50": round(tail, 4), "history": history}


def train(ds: KeypointDataset, cfg: TrainConfig, checkpoint: Path | None = None, checkpoint_every: int = 200,
          resume: bool = False, progress: bool = True, model_config: ModelConfig | None = None):
    """Train both stages; returns (model, report). The model works at the data set's image size;
    `cfg`'s pixel settings left at None are filled in for it (`TrainConfig.for_work_size`)."""
    if cfg.threads:
        torch.set_num_threads(int(cfg.threads))
    torch.manual_seed(cfg.seed)
    rng = np.random.default_rng([cfg.seed, 0x7EA1])
    batches = Batches(ds, cfg, rng, model_config.work_size if model_config is not None else None)
    cfg = batches.cfg
    model = KeypointModel(model_config or ModelConfig(tuple(cfg.keypoints), windowed=batches.windowed,
                                                      window_radius_px=cfg.window_radius_px,
                                                      window_sep_frac=cfg.window_sep_frac,
                                                      work_size=batches.work_size,
                                                      coarse_downsample=batches.coarse_downsample))
    start = {"coarse": 0, "fine": 0}
    opt_state, history = {"coarse": None, "fine": None}, []
    if resume and checkpoint is not None and checkpoint.is_file():
        ck = torch.load(checkpoint, map_location="cpu", weights_only=True)
        model = KeypointModel(ModelConfig.from_dict(ck["config"]))
        model.load_state_dict(ck["model"])
        rng.bit_generator.state = json.loads(ck["rng"])
        torch.set_rng_state(ck["torch_rng"])
        history = list(ck["history"])
        if ck["stage"] == "coarse":
            start["coarse"], opt_state["coarse"] = ck["step"], ck["opt"]
        else:
            start["coarse"], start["fine"], opt_state["fine"] = cfg.coarse_steps, ck["step"], ck["opt"]
        print(f"resumed from {checkpoint} ({ck['stage']} step {ck['step']})", file=sys.stderr)
    report = {}
    for stage, steps in (("coarse", cfg.coarse_steps), ("fine", cfg.fine_steps)):
        if start[stage] >= steps:
            continue
        report[stage] = train_stage(model, stage, batches, steps, cfg, checkpoint, checkpoint_every, start[stage],
                                    opt_state[stage], history, progress)
    model.eval()
    return model, report


__all__ = ["train", "train_stage", "Progress"]
