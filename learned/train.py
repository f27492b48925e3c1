"""Train the coarse-to-fine keypoint model on a rendered data set, evaluate it on held-out
renders, and write the weights with a model card.

    python -m uibvs_learned.data  --n 6000 --out runs/learned/train.npz --seed 0 --workers 2
    python -m uibvs_learned.data  --n 600 --out runs/learned/test.npz --seed 1000
    python -m uibvs_learned.data  --n 300 --out runs/learned/test_nominal.npz --seed 2000 --recipe nominal
    python -m uibvs_learned.train --data runs/learned/train.npz \\
        --test runs/learned/test.npz --test runs/learned/test_nominal.npz \\
        --out learned/weights/dissector_keypoints.pt --keypoints forceps_tip,blade_centre
    python -m uibvs_learned.train --evaluate learned/weights/dissector_keypoints.pt --test runs/learned/test.npz

Stages run one after the other (coarse, then fine), each a fixed number of steps (so a run
repeats for a seed), AdamW with a short warm-up and cosine decay. A checkpoint is written every
`--checkpoint-every` steps; `--resume` continues from it. Progress is one line per stage,
rewritten in place (loss, steps/s, ETA). The held-out evaluation runs the saved weight file
(float16 parameters) through the same `KeypointModel.detect` the plugin uses.

Losses per stage (visible keypoints only for the first two): L1 of the soft-argmax point (px,
divided by the heatmap stride), cross-entropy of the heatmap against a Gaussian of one cell, and
binary cross-entropy of the presence logit against the visibility label.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import platform
import sys
import time
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Sequence

import numpy as np
import torch
import torch.nn.functional as F

from .data import KeypointDataset
from .model import (COARSE_DOWNSAMPLE, CROP_JITTER_PX, CROP_SIZE, WORK_SIZE, KeypointModel, ModelConfig,
                    count_parameters, crop_origins, cut_crops, downsample, load_weights, save_weights)


LIMITS = ("Trained on renders of the EXP-1 dissector scene only (pybullet TinyRenderer, no lens distortion, "
          "the scene file of the digest above); errors are against ideal projections of the geometric points. "
          "Occlusion is learned only roughly: a blade middle behind the thin forceps shaft is usually still "
          "reported (1-2 px off), and a tip hidden behind the cone or blade is sometimes mistaken for the "
          "visible end of the shaft. A keypoint whose defining parts leave the image (blade end, forceps "
          "taper) is meant to be not found. A few gross outliers remain on the randomised set (max column): "
          "backgrounds of the blade's own hue.")
TARGET_MEDIAN_PX = 1.0        # issue #6: held-out median and 95th percentile at 320x240
TARGET_P95_PX = 3.0


@dataclass
class TrainConfig:
    keypoints: tuple[str, ...] = ("forceps_tip", "blade_centre")
    seed: int = 0
    coarse_steps: int = 2000
    coarse_batch: int = 32
    fine_steps: int = 1800
    fine_batch: int = 64
    lr: float = 3e-3
    weight_decay: float = 1e-4
    warmup_steps: int = 60
    heatmap_sigma_cells: float = 1.0
    w_point: float = 1.0
    w_heatmap: float = 1.0
    w_presence: float = 1.0
    crop_jitter_px: float = CROP_JITTER_PX
    recentred_jitter_px: float = 4.0
    fine_centred_frac: float = 0.72     # crops centred near a visible keypoint
    fine_hidden_frac: float = 0.10      # ... near a hidden (occluded) keypoint's projection
    crop_border_px: float = 4.0         # a keypoint closer than this to the crop edge is not scored
    flip_prob: float = 0.5
    threads: int | None = None          # torch CPU threads; 0 = pick 1 or all cores by timing, repeatedly

    def to_dict(self) -> dict:
        d = asdict(self)
        d["keypoints"] = list(self.keypoints)
        return d


def _lr(step: int, total: int, cfg: TrainConfig) -> float:
    if step < cfg.warmup_steps:
        return cfg.lr * (step + 1) / cfg.warmup_steps
    t = (step - cfg.warmup_steps) / max(total - cfg.warmup_steps, 1)
    return cfg.lr * (0.02 + 0.98 * 0.5 * (1 + math.cos(math.pi * min(t, 1.0))))


def _gaussian_ce(logp: torch.Tensor, target_px: torch.Tensor, stride: int, sigma_cells: float,
                 mask: torch.Tensor) -> torch.Tensor:
    """Cross-entropy of log-probabilities (N, K, h, w) against normalised Gaussians at target_px."""
    N, K, h, w = logp.shape
    c = (target_px - 0.5 * (stride - 1)) / stride                      # (N, K, 2) in cells
    xs = torch.arange(w, dtype=logp.dtype)
    ys = torch.arange(h, dtype=logp.dtype)
    gx = torch.exp(-0.5 * ((xs[None, None, :] - c[..., :1]) / sigma_cells) ** 2)   # (N, K, w)
    gy = torch.exp(-0.5 * ((ys[None, None, :] - c[..., 1:]) / sigma_cells) ** 2)   # (N, K, h)
    t = gy[..., :, None] * gx[..., None, :]
    t = t / t.sum(dim=(-2, -1), keepdim=True).clamp_min(1e-12)
    ce = -(t * logp).sum(dim=(-2, -1))
    m = mask.float()
    return (ce * m).sum() / m.sum().clamp_min(1.0)


def _stage_loss(pts, pres, logp, target, visible, score_mask, stride: int, cfg: TrainConfig):
    """Total loss and its parts. target (N, K, 2) px; visible: point losses; score_mask: presence."""
    vis = visible & torch.isfinite(target).all(-1)
    tgt = torch.nan_to_num(target)
    m = vis.float()
    l1 = ((pts - tgt).abs().sum(-1) * m).sum() / m.sum().clamp_min(1.0) / stride
    ce = _gaussian_ce(logp, tgt, stride, cfg.heatmap_sigma_cells, vis)
    bce_all = F.binary_cross_entropy_with_logits(pres, vis.float(), reduction="none")
    sm = score_mask.float()
    bce = (bce_all * sm).sum() / sm.sum().clamp_min(1.0)
    total = cfg.w_point * l1 + cfg.w_heatmap * ce + cfg.w_presence * bce
    return total, {"l1": l1.item(), "ce": ce.item(), "bce": bce.item()}


# -- batches --------------------------------------------------------------------------------------
class Batches:
    """Training batches for both stages from a data set at the model's work size."""

    def __init__(self, ds: KeypointDataset, cfg: TrainConfig, rng: np.random.Generator):
        self.cfg, self.rng = cfg, rng
        ds = ds.select(cfg.keypoints)
        H, W = ds.images.shape[1:3]
        if (W, H) != WORK_SIZE:
            raise ValueError(f"data set images are {W}x{H}; the model works at {WORK_SIZE[0]}x{WORK_SIZE[1]} "
                             "(render the data at that size)")
        self.images = ds.images
        self.small = downsample(ds.images)
        self.kp = ds.keypoints.astype(np.float64)
        self.vis = ds.visible.copy()
        self.N, self.K = self.kp.shape[:2]
        finite = np.isfinite(self.kp).all(-1)
        inside = finite & (self.kp[..., 0] >= 0) & (self.kp[..., 0] <= W - 1) & (self.kp[..., 1] >= 0) \
            & (self.kp[..., 1] <= H - 1)
        self.pos = np.argwhere(self.vis)                 # (n, 2): image, keypoint
        self.hidden = np.argwhere(inside & ~self.vis)
        if not len(self.pos):
            raise ValueError("the data set has no visible keypoint of " + ", ".join(cfg.keypoints))

    def coarse(self, n: int):
        i = self.rng.integers(0, self.N, n)
        img = self.small[i].copy()
        kp = self.kp[i].copy()
        flip = self.rng.random(n) < self.cfg.flip_prob
        img[flip] = img[flip, :, ::-1]
        kp[flip, :, 0] = (WORK_SIZE[0] - 1) - kp[flip, :, 0]
        vis = torch.from_numpy(self.vis[i])
        return img, torch.from_numpy(kp).float(), vis, vis.clone().fill_(True)

    def fine(self, n: int):
        cfg, rng = self.cfg, self.rng
        r = rng.random(n)
        img_idx = np.empty(n, np.int64)
        centres = np.empty((n, 2))
        n_c = int(np.sum(r < cfg.fine_centred_frac))
        n_h = int(np.sum((r >= cfg.fine_centred_frac) & (r < cfg.fine_centred_frac + cfg.fine_hidden_frac)))
        if not len(self.hidden):
            n_h = 0
        n_r = n - n_c - n_h
        j = self.pos[rng.integers(0, len(self.pos), n_c)]
        img_idx[:n_c] = j[:, 0]
        # half the crops as the first fine pass sees them (coarse error), half as the second (re-centred)
        jitter = np.where(rng.random(n_c) < 0.5, cfg.crop_jitter_px, cfg.recentred_jitter_px)[:, None]
        centres[:n_c] = self.kp[j[:, 0], j[:, 1]] + rng.uniform(-1, 1, (n_c, 2)) * jitter
        if n_h:
            j = self.hidden[rng.integers(0, len(self.hidden), n_h)]
            img_idx[n_c:n_c + n_h] = j[:, 0]
            centres[n_c:n_c + n_h] = self.kp[j[:, 0], j[:, 1]] + rng.uniform(-1, 1, (n_h, 2)) * cfg.crop_jitter_px
        img_idx[n_c + n_h:] = rng.integers(0, self.N, n_r)
        centres[n_c + n_h:] = rng.uniform([0, 0], [WORK_SIZE[0] - 1, WORK_SIZE[1] - 1], (n_r, 2))
        origins = crop_origins(centres)
        flip = rng.random(n) < cfg.flip_prob
        crops = cut_crops(self.images, img_idx, origins, flip=flip)
        kp = self.kp[img_idx] - origins[:, None, :]
        kp[flip, :, 0] = (CROP_SIZE - 1) - kp[flip, :, 0]
        vis = self.vis[img_idx]
        finite = np.isfinite(kp).all(-1)
        kpn = np.nan_to_num(kp, nan=-1e3)
        b = cfg.crop_border_px
        in_crop = finite & (kpn >= -0.5).all(-1) & (kpn <= CROP_SIZE - 0.5).all(-1)
        inner = finite & (kpn >= b).all(-1) & (kpn <= CROP_SIZE - 1 - b).all(-1)
        pos = vis & inner
        score = ~(vis & in_crop & ~inner)                # the border band is not scored either way
        return crops, torch.from_numpy(kp).float(), torch.from_numpy(pos), torch.from_numpy(score)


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
        loss, parts = _stage_loss(pts, pres, logp, tgt, vis, score, stride, cfg)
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
    """Train both stages; returns (model, report)."""
    if cfg.threads:
        torch.set_num_threads(int(cfg.threads))
    torch.manual_seed(cfg.seed)
    rng = np.random.default_rng([cfg.seed, 0x7EA1])
    model = KeypointModel(model_config or ModelConfig(tuple(cfg.keypoints)))
    batches = Batches(ds, cfg, rng)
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


# -- evaluation -------------------------------------------------------------------------------------
def _stats(e: np.ndarray) -> dict:
    if not len(e):
        return {"n": 0}
    return {"n": int(len(e)), "median_px": round(float(np.median(e)), 3), "p95_px": round(float(np.percentile(e, 95)), 3),
            "max_px": round(float(np.max(e)), 3)}


def evaluate(model: KeypointModel, ds: KeypointDataset, threshold: float = 0.5, batch: int = 32,
             timing_frames: int = 40) -> dict:
    """Held-out figures per keypoint, and inference time per frame and per frame pair (ms)."""
    ds = ds.select(model.keypoints)
    pts, conf, cpts = [], [], []
    for s in range(0, len(ds), batch):
        r = model.detect(list(ds.images[s:s + batch]))
        pts.append(r.points)
        conf.append(r.confidence)
        cpts.append(r.coarse_points)
    pts, conf, cpts = np.concatenate(pts), np.concatenate(conf), np.concatenate(cpts)
    out = {"images": len(ds), "threshold": threshold, "keypoints": {},
           "data": {k: ds.meta.get(k) for k in ("recipe_name", "seed", "scene_file_sha256")}}
    for k, name in enumerate(model.keypoints):
        vis = ds.visible[:, k]
        err = np.linalg.norm(pts[:, k] - ds.keypoints[:, k], axis=-1)
        cerr = np.linalg.norm(cpts[:, k] - ds.keypoints[:, k], axis=-1)
        found = conf[:, k] >= threshold
        out["keypoints"][name] = {
            "visible": int(vis.sum()),
            "found_rate": round(float(np.mean(found[vis])), 4) if vis.any() else None,
            "found": _stats(err[vis & found]),
            "all_visible": _stats(err[vis]),
            "coarse_all_visible": _stats(cerr[vis]),
            "false_positive_rate": round(float(np.mean(found[~vis])), 4) if (~vis).any() else None,
            "false_positives": int(np.sum(found[~vis])),
            "hidden": int((~vis).sum()),
        }
    out["inference_ms"] = inference_times(model, ds.images, timing_frames)
    return out


def inference_times(model: KeypointModel, images: np.ndarray, frames: int = 40, threads: int | None = 1) -> dict:
    """Mean wall time (ms) of `detect` for one frame and for a pair (both cameras in one batch),
    with `threads` torch threads (the plugin's default, 1)."""
    saved = torch.get_num_threads()
    if threads:
        torch.set_num_threads(threads)
    try:
        return _inference_times(model, images, frames)
    finally:
        torch.set_num_threads(saved)


def _inference_times(model: KeypointModel, images: np.ndarray, frames: int) -> dict:
    n = min(frames, len(images) - 1)
    model.detect([images[0]])
    model.detect([images[0], images[1 % len(images)]])
    t0 = time.perf_counter()
    for i in range(n):
        model.detect([images[i]])
    single = (time.perf_counter() - t0) / max(n, 1)
    t0 = time.perf_counter()
    for i in range(n):
        model.detect([images[i], images[i + 1]])
    pair = (time.perf_counter() - t0) / max(n, 1)
    return {"frame": round(1e3 * single, 2), "pair": round(1e3 * pair, 2), "threads": torch.get_num_threads(),
            "frames_timed": n,
            "machine_load_1min": round(os.getloadavg()[0], 2) if hasattr(os, "getloadavg") else None}


def print_evaluation(name: str, ev: dict, stream=sys.stdout) -> None:
    print(f"held-out {name}: {ev['images']} images, threshold {ev['threshold']}", file=stream)
    print(f"  {'keypoint':14} {'visible':>7} {'found':>6} {'median':>7} {'p95':>6} {'max':>6}  "
          f"{'all vis. med/p95':>16}  {'coarse med/p95':>14}  {'false pos.':>10}", file=stream)
    for k, r in ev["keypoints"].items():
        f, a, c = r["found"], r["all_visible"], r["coarse_all_visible"]
        fr = f"{100 * r['found_rate']:5.1f}%" if r["found_rate"] is not None else "    —"
        fp = f"{100 * r['false_positive_rate']:5.1f}%" if r["false_positive_rate"] is not None else "—"
        fm = f"{f['median_px']:7.3f} {f['p95_px']:6.3f} {f['max_px']:6.2f}" if f["n"] else f"{'—':>7} {'—':>6} {'—':>6}"
        am = f"{a['median_px']:.3f}/{a['p95_px']:.3f}" if a["n"] else "—"
        cm = f"{c['median_px']:.2f}/{c['p95_px']:.2f}" if c["n"] else "—"
        print(f"  {k:14} {r['visible']:7d} {fr:>6} {fm}  {am:>16}  {cm:>14}  {fp:>10}", file=stream)
    t = ev["inference_ms"]
    print(f"  inference: {t['frame']:.1f} ms/frame, {t['pair']:.1f} ms/pair ({t['threads']} threads)", file=stream)


# -- model card -------------------------------------------------------------------------------------
def model_card(model: KeypointModel, cfg: TrainConfig, report: dict, data_meta: dict, evaluations: dict,
               weights: Path, data_path: str | None) -> dict:
    return {
        "model": weights.stem,
        "description": "Coarse-to-fine heatmap keypoint CNN (uibvs_learned.model): coarse net on the 160x120 "
                       "image, fine net on 96x96 full-resolution crops, soft-argmax sub-pixel points, presence "
                       "confidence per keypoint (min of both stages).",
        "keypoints": list(model.keypoints),
        "scene": data_meta.get("scene"),
        "scene_file_sha256": data_meta.get("scene_file_sha256"),
        "input": {"work_size": list(WORK_SIZE), "coarse_downsample": COARSE_DOWNSAMPLE, "crop_size": CROP_SIZE,
                  "other_sizes": "resized to the work size; points mapped back"},
        "parameters": {"coarse": count_parameters(model.coarse), "fine": count_parameters(model.fine)},
        "weights_file_bytes": weights.stat().st_size if weights.is_file() else None,
        "training": {"config": cfg.to_dict(), "seed": cfg.seed,
                     "stages": {k: {kk: vv for kk, vv in v.items() if kk != "history"} for k, v in report.items()},
                     "total_seconds": round(sum(v["seconds"] for v in report.values()), 1),
                     "machine": f"{platform.machine()} {platform.processor() or ''}".strip(),
                     "torch": str(torch.__version__),
                     "threads": "auto (1 or all cores, by timing)" if cfg.threads == 0 else torch.get_num_threads()},
        "data": {"file": data_path, "images": data_meta.get("n"), "seed": data_meta.get("seed"),
                 "recipe": data_meta.get("recipe_name"), "scene_recipe": data_meta.get("scene_recipe"),
                 "appearance": data_meta.get("appearance"), "render_seconds": data_meta.get("render_seconds"),
                 "regenerate": f"python -m uibvs_learned.data --n {data_meta.get('n')} --seed {data_meta.get('seed')} "
                               f"--recipe {data_meta.get('recipe_name')} --out FILE"},
        "held_out": evaluations,
        "targets": _targets(evaluations),
        "limits": LIMITS,
    }


def card_markdown(card: dict) -> str:
    lines = [f"# Model card: {card['model']}", "", card["description"], "",
             f"- keypoints: {', '.join(card['keypoints'])} (scene `{card['scene']}`)",
             f"- parameters: coarse {card['parameters']['coarse']}, fine {card['parameters']['fine']}; "
             f"file {card['weights_file_bytes']} bytes (float16)",
             f"- training: seed {card['training']['seed']}, {card['training']['total_seconds']} s wall clock, "
             f"CPU threads: {card['training']['threads']} (torch {card['training']['torch']}); machine load "
             + ", ".join(f"{k} {v.get('machine_load_5min')}" for k, v in card['training']['stages'].items())
             + " (5-min load average at the end of each stage, 2 cores)",
             f"- scene file sha256 {card.get('scene_file_sha256')}",
             f"- data: {card['data']['images']} images, seed {card['data']['seed']}, recipe "
             f"`{card['data']['recipe']}` — `{card['data']['regenerate']}`", "",
             "## Held-out accuracy (px, at 320x240)", "",
             f"Target (issue #6): median ≤ {card['targets']['median_px']} px and 95th percentile ≤ "
             f"{card['targets']['p95_px']} px over visible keypoints that are found. Visible = in the image, "
             "not occluded, and the parts defining it in view (see uibvs_learned.data). \"found\" = "
             "confidence ≥ threshold; \"all visible\" ignores the confidence.", "",
             "| test set | keypoint | visible | found | median | p95 | max | all visible median / p95 | false positives |",
             "|---|---|---|---|---|---|---|---|---|"]
    for tname, ev in card["held_out"].items():
        for k, r in ev["keypoints"].items():
            f, a = r["found"], r["all_visible"]
            fr = f"{100 * r['found_rate']:.1f} %" if r["found_rate"] is not None else "—"
            fp = (f"{100 * r['false_positive_rate']:.1f} % ({r.get('false_positives', '?')}/{r['hidden']})"
                  if r["false_positive_rate"] is not None else "—")
            d = ev.get("data") or {}
            lines.append(f"| {tname} ({ev['images']} img, {d.get('recipe_name', '?')}, seed {d.get('seed', '?')}) | {k} | {r['visible']} | {fr} | "
                         f"{f.get('median_px', '—')} | {f.get('p95_px', '—')} | {f.get('max_px', '—')} | "
                         f"{a.get('median_px', '—')} / {a.get('p95_px', '—')} | {fp} |")
    lines += ["", "## Inference time (CPU)", ""]
    for tname, ev in card["held_out"].items():
        t = ev["inference_ms"]
        lines.append(f"- {tname}: {t['frame']} ms per frame, {t['pair']} ms per frame pair (batch of 2), "
                     f"{t['threads']} thread(s), machine load {t.get('machine_load_1min')}")
    lines.append("- `python benchmarks/learned_inference.py` compares with the OpenCV detectors on the same frames")
    lines += ["", "## Limits", "", card["limits"], ""]
    return "\n".join(lines)


def _targets(evaluations: dict) -> dict:
    return {"median_px": TARGET_MEDIAN_PX, "p95_px": TARGET_P95_PX,
            "met": {t: {k: bool(r["found"].get("median_px", 1e9) <= TARGET_MEDIAN_PX
                                and r["found"].get("p95_px", 1e9) <= TARGET_P95_PX)
                        for k, r in ev["keypoints"].items()} for t, ev in evaluations.items()}}


def update_card(weights: Path, evaluations: dict) -> tuple[Path, Path]:
    """Re-evaluated held-out figures into an existing card (training facts kept)."""
    import yaml
    y = weights.with_suffix(".yaml")
    if not y.is_file():
        raise FileNotFoundError(f"no model card {y} to update (train with --out to write one)")
    card = yaml.safe_load(y.read_text())
    card["held_out"] = evaluations
    card["targets"] = _targets(evaluations)
    card["limits"] = LIMITS
    return write_card(card, weights)


def write_card(card: dict, weights: Path) -> tuple[Path, Path]:
    import yaml
    y = weights.with_suffix(".yaml")
    m = weights.with_suffix(".md")
    y.write_text("# Model card (generated by python -m uibvs_learned.train)\n"
                 + yaml.safe_dump(card, sort_keys=False, width=110))
    m.write_text(card_markdown(card))
    return y, m


# -- CLI ------------------------------------------------------------------------------------------------
def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="Train / evaluate the coarse-to-fine keypoint model.")
    ap.add_argument("--data", help="training data set (.npz from python -m uibvs_learned.data)")
    ap.add_argument("--test", action="append", default=[], help="held-out data set(s) (.npz); repeatable")
    ap.add_argument("--out", help="weight file to write (.pt); the card goes next to it (.yaml, .md)")
    ap.add_argument("--evaluate", metavar="WEIGHTS", help="only evaluate this weight file on --test")
    ap.add_argument("--update-card", action="store_true", help="with --evaluate: replace the held-out figures "
                                                                "in the weights' model card")
    ap.add_argument("--keypoints", default="forceps_tip,blade_centre")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--coarse-steps", type=int, default=TrainConfig.coarse_steps)
    ap.add_argument("--fine-steps", type=int, default=TrainConfig.fine_steps)
    ap.add_argument("--coarse-batch", type=int, default=TrainConfig.coarse_batch)
    ap.add_argument("--fine-batch", type=int, default=TrainConfig.fine_batch)
    ap.add_argument("--lr", type=float, default=TrainConfig.lr)
    ap.add_argument("--threads", type=int, default=None, help="torch CPU threads; 0 = choose 1 or all cores by "
                                                              "timing during training (shared machines)")
    ap.add_argument("--threshold", type=float, default=0.5, help="confidence threshold for the evaluation")
    ap.add_argument("--checkpoint", default=None, help="checkpoint file (default: OUT with .ckpt)")
    ap.add_argument("--checkpoint-every", type=int, default=200)
    ap.add_argument("--resume", action="store_true", help="continue from the checkpoint")
    args = ap.parse_args(argv)
    if args.threads:
        torch.set_num_threads(args.threads)
    try:
        tests = {Path(t).stem: KeypointDataset.load(t) for t in args.test}
        if args.evaluate:
            model = load_weights(args.evaluate)
            evaluations = {}
            for name, ds in tests.items():
                evaluations[name] = evaluate(model, ds, args.threshold)
                print_evaluation(name, evaluations[name])
            if args.update_card:
                y, m = update_card(Path(args.evaluate), evaluations)
                print(f"updated {y} and {m}")
            return 0
        if not args.data or not args.out:
            ap.error("--data and --out are required to train (or use --evaluate WEIGHTS)")
        ds = KeypointDataset.load(args.data)
        cfg = TrainConfig(keypoints=tuple(k.strip() for k in args.keypoints.split(",") if k.strip()), seed=args.seed,
                          coarse_steps=args.coarse_steps, fine_steps=args.fine_steps, coarse_batch=args.coarse_batch,
                          fine_batch=args.fine_batch, lr=args.lr, threads=args.threads)
        out = Path(args.out)
        ckpt = Path(args.checkpoint) if args.checkpoint else out.with_suffix(".ckpt")
        print(f"training on {len(ds)} images ({args.data}); keypoints {', '.join(cfg.keypoints)}; "
              f"{torch.get_num_threads()} threads", file=sys.stderr)
        model, report = train(ds, cfg, ckpt, args.checkpoint_every, args.resume)
        if cfg.threads == 0:
            torch.set_num_threads(max(1, os.cpu_count() or 1))
        data_meta = dict(ds.meta)
        del ds
    except (ValueError, FileNotFoundError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    save_weights(model, out, {"keypoints": list(model.keypoints), "seed": cfg.seed, "data": data_meta})
    saved = load_weights(out)                # evaluate what was written (float16 parameters)
    evaluations = {}
    for name, tds in tests.items():
        ev = evaluate(saved, tds, args.threshold)
        print_evaluation(name, ev)
        evaluations[name] = ev
    card = model_card(saved, cfg, report, data_meta, evaluations, out, args.data)
    y, m = write_card(card, out)
    print(f"wrote {out} ({out.stat().st_size / 1e3:.0f} kB), {y}, {m}; training "
          f"{card['training']['total_seconds']:.0f} s")
    return 0


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())


__all__ = ["TrainConfig", "train", "train_stage", "evaluate", "inference_times", "Batches", "model_card",
           "write_card", "main"]
