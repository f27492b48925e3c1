"""Train the coarse-to-fine keypoint model on a rendered data set, evaluate it on held-out
renders, and write the weights with a model card.

    python -m uibvs_learned.training.data  --n 6000 --out runs/learned/train.npz --seed 0 --workers 2
    python -m uibvs_learned.training.data  --n 600 --out runs/learned/test.npz --seed 1000
    python -m uibvs_learned.training.data  --n 300 --out runs/learned/test_nominal.npz --seed 2000 --recipe nominal
    python -m uibvs_learned.training.train --data runs/learned/train.npz \\
        --test runs/learned/test.npz --test runs/learned/test_nominal.npz \\
        --out learned/weights/dissector_keypoints.pt --keypoints forceps_tip,blade_centre
    python -m uibvs_learned.training.train --evaluate learned/weights/dissector_keypoints.pt --test runs/learned/test.npz

Stages run one after the other (coarse, then fine), each a fixed number of steps (so a run
repeats for a seed), AdamW with a short warm-up and cosine decay. A checkpoint is written every
`--checkpoint-every` steps; `--resume` continues from it. Progress is one line per stage,
rewritten in place (loss, steps/s, ETA). The held-out evaluation runs the saved weight file
(float16 parameters) through the same `KeypointModel.detect` the plugin uses.

Losses per stage (visible keypoints only for the first two): L1 of the soft-argmax point (px,
divided by the heatmap stride), cross-entropy of the heatmap against a Gaussian of one cell, and
binary cross-entropy of the presence logit against the visibility label.

Windowed keypoints (the screw cell: `tool_tip,screw_head,screw_shank`, where `screw_head` and
`screw_shank` are not keypoints of the data set but names of its per-screw instances, meta
`instances`): the coarse stage is not trained on them; half of the fine crops are centred on a
random screw's head plus an offset (half up to `window_radius_px`, half up to the re-centred
jitter, always within `window_sep_frac` of the way to another head), and on every crop the
windowed channels are labelled with the screw whose head is nearest the crop centre when that is
within reach, "absent" when no head is within reach + `window_absent_px`, and not scored in
between (see `uibvs_learned.model`). Held-out windows are centred on each screw head in the image
plus a random offset over the whole trained reach; the `axes` of the data set (screw_axis:
screw_shank -> screw_head) are scored as image-angle errors in degrees.

    python -m uibvs_learned.training.data --scene screwcell --size 640x480 --n 4800 --out runs/learned_screwcell640/train.npz
    python -m uibvs_learned.training.train --data runs/learned_screwcell640/train.npz --test ... \\
        --keypoints tool_tip,screw_head,screw_shank --out learned/weights/screwcell_keypoints.pt

Work size. A model works at the image size of its training data (`ModelConfig.work_size`; a set
rendered with `--size 640x480` trains a 640x480 model, coarse_downsample = width / 160). Pixel
settings of `TrainConfig` left at None are derived from it (`TrainConfig.for_work_size`), from
values chosen at 320x240 and scaled by s = width / 320 where what they measure scales with the
image: the fine crops' jitter (14 px, 4 px re-centred: the coarse net sees 160x120 at every size,
so its error in work px grows with s). The fine crop stays 96x96 work px (half the scene extent at
640x480), so the windowed reach does not scale freely: min(28 s, 36) px, which keeps a head
>= 12 px inside the crop (the shank is 10-24 px from the head at 640x480; the re-centred passes
bring it in), and the unscored band beyond it keeps its 12/28 ratio to the reach (15.4 px at
640x480: "absent" = no head within ~the crop's half width). `crop_border_px` (4) stays: it is about
the fine net's view of its own 96 px crop, which does not change.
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

from .. import resolve_weights
from .data import KeypointDataset
from ..model import (CROP_JITTER_PX, CROP_SIZE, WORK_SIZE, KeypointModel, ModelConfig, coarse_downsample_for,
                    count_parameters, crop_origins, cut_crops, downsample, load_weights, save_weights)


LIMITS_SCREWCELL = (
    "Trained on renders of the EXP-2 screw cell only (pybullet TinyRenderer, no lens distortion, the scene file of "
    "the digest above, its three screws moved by up to 30 mm, tilted 0-25 deg, camera angle 30-150 deg); errors are "
    "against ideal projections of the geometric points, in 320x240 work pixels (a 640x480 frame is area-resized "
    "first, so its errors in its own pixels are about twice these). screw_head and screw_shank are read in a 96x96 "
    "window around the rig's `near` position: the screw meant is the one whose head is nearest it, and `near` must "
    "be within 28 work px of that head and nearer to it than 40 % of the way to any other head. The screw axis is "
    "a 5-12 px line at 320x240, so its angle from two learned points carries their errors magnified (median 0.7 deg "
    "as the rig renders, 1.7 deg randomised, tails of several degrees); the OpenCV screw_axis silhouette fit is "
    "0.6-0.8 deg median at 320x240. Occlusion is learned only roughly: a head or shank point hidden behind the "
    "screwdriver is usually still reported (false positives column, a few dozen cases), and a head mostly hidden by "
    "the shaft, with another head near the window, can be mistaken for that one (one 30 px outlier in the nominal "
    "set, `near` 12 px off).")
LIMITS = ("Trained on renders of the EXP-1 dissector scene only (pybullet TinyRenderer, no lens distortion, "
          "the scene file of the digest above); errors are against ideal projections of the geometric points. "
          "Occlusion is learned only roughly: a blade middle behind the thin forceps shaft is usually still "
          "reported (1-2 px off), and a tip hidden behind the cone or blade is sometimes mistaken for the "
          "visible end of the shaft. A keypoint whose defining parts leave the image (blade end, forceps "
          "taper) is meant to be not found. A few gross outliers remain on the randomised set (max column): "
          "backgrounds of the blade's own hue.")
TARGET_MEDIAN_PX = 1.0        # issue #6: held-out median and 95th percentile (px of the held-out frames;
                              # set at 320x240, so twice as strict for a model evaluated at 640x480)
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
    # pixel settings in work px; None = derived from the work size (`for_work_size`, module docstring)
    crop_jitter_px: float | None = None         # 14 px at 320x240 (CROP_JITTER_PX) x width/320
    recentred_jitter_px: float | None = None    # 4 px at 320x240 x width/320
    fine_centred_frac: float = 0.72     # crops centred near a visible keypoint
    fine_hidden_frac: float = 0.10      # ... near a hidden (occluded) keypoint's projection
    crop_border_px: float = 4.0         # a keypoint closer than this to the crop edge is not scored
    flip_prob: float = 0.5
    threads: int | None = None          # torch CPU threads; 0 = pick 1 or all cores by timing, repeatedly
    fine_window_frac: float = 0.5       # windowed models: fine crops centred near an instance's anchor
    window_radius_px: float | None = None   # ... up to this far (work px), the reach `near` may be off by;
                                            # min(28 x width/320, 36): 28 at 320x240, 36 at 640x480
    window_sep_frac: float = 0.4        # ... and at most this fraction of the way to another instance
    window_absent_px: float | None = None   # no anchor within reach + this = "absent" for the windowed
                                            # channels; reach x 12/28 (12 px at 320x240)

    def to_dict(self) -> dict:
        d = asdict(self)
        d["keypoints"] = list(self.keypoints)
        return d

    def for_work_size(self, work_size) -> "TrainConfig":
        """This config with the pixel settings left at None filled in for a model working at
        `work_size` (W, H); given values are kept (they are work px of that model)."""
        from dataclasses import replace
        s = float(work_size[0]) / REFERENCE_WIDTH
        radius = self.window_radius_px
        if radius is None:
            radius = min(WINDOW_RADIUS_PX * s, WINDOW_RADIUS_MAX_PX)
        return replace(self,
                       crop_jitter_px=CROP_JITTER_PX * s if self.crop_jitter_px is None else self.crop_jitter_px,
                       recentred_jitter_px=4.0 * s if self.recentred_jitter_px is None else self.recentred_jitter_px,
                       window_radius_px=float(radius),
                       window_absent_px=(radius * 12.0 / WINDOW_RADIUS_PX if self.window_absent_px is None
                                         else self.window_absent_px))


REFERENCE_WIDTH = 320           # the pixel defaults of TrainConfig are chosen at 320x240
WINDOW_RADIUS_PX = 28.0         # windowed reach at 320x240 (7 % of the diagonal)
WINDOW_RADIUS_MAX_PX = 0.375 * CROP_SIZE    # 36: a head this far from the crop centre is 12 px inside the crop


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


def stage_loss(pts, pres, logp, target, visible, score_mask, stride: int, cfg: TrainConfig):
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
    """Training batches for both stages from a data set at the model's work size.

    The work size is the data set's image size (`work_size`, if given, must be it); `cfg`'s pixel
    settings left at None are filled in for it (`self.cfg`). Keypoints of `cfg.keypoints` that the
    data set has by name are global; names in the data set's `instances` meta (screw_head ->
    screw1_head, screw2_head, ...) are windowed (module docstring)."""

    def __init__(self, ds: KeypointDataset, cfg: TrainConfig, rng: np.random.Generator,
                 work_size: tuple[int, int] | None = None):
        H, W = ds.images.shape[1:3]
        if work_size is not None and (W, H) != tuple(work_size):
            raise ValueError(f"data set images are {W}x{H}; the model works at {work_size[0]}x{work_size[1]} "
                             "(render the data at that size)")
        self.work_size = (int(W), int(H))
        self.coarse_downsample = coarse_downsample_for(self.work_size)
        cfg = cfg.for_work_size(self.work_size)
        self.cfg, self.rng = cfg, rng
        inst = dict(ds.meta.get("instances") or {})
        self.windowed = tuple(k for k in cfg.keypoints if k not in ds.names and k in inst)
        glob = [k for k in cfg.keypoints if k not in self.windowed]
        missing = [k for k in glob if k not in ds.names]
        if missing:
            raise ValueError(f"keypoints {missing} not in the data set (it has {list(ds.names)}"
                             + (f" and instances of {list(inst)})" if inst else ")"))
        self.images = ds.images
        self.small = downsample(ds.images, self.coarse_downsample)
        N, K = len(ds), len(cfg.keypoints)
        self.N, self.K = N, K
        self.kp = np.full((N, K, 2), np.nan)
        self.vis = np.zeros((N, K), bool)
        for k, name in enumerate(cfg.keypoints):
            if name in glob:
                j = ds.names.index(name)
                self.kp[:, k] = ds.keypoints[:, j]
                self.vis[:, k] = ds.visible[:, j]
        self.glob_idx = np.array([cfg.keypoints.index(k) for k in glob], np.int64)
        self.win_idx = np.array([cfg.keypoints.index(k) for k in self.windowed], np.int64)
        finite = np.isfinite(self.kp).all(-1)
        inside = finite & (self.kp[..., 0] >= 0) & (self.kp[..., 0] <= W - 1) & (self.kp[..., 1] >= 0) \
            & (self.kp[..., 1] <= H - 1)
        self.pos = np.argwhere(self.vis)                 # (n, 2): image, keypoint (global keypoints only)
        self.hidden = np.argwhere(inside & ~self.vis & np.isin(np.arange(K), self.glob_idx)[None, :])
        self.win_pos = np.zeros((0, 2), np.int64)
        if self.windowed:
            counts = {len(inst[k]) for k in self.windowed}
            if len(counts) != 1:
                raise ValueError(f"windowed keypoints {list(self.windowed)} have different numbers of instances")
            cols = [[ds.names.index(n) for n in inst[k]] for k in self.windowed]       # (Kw, I)
            self.inst_kp = np.stack([ds.keypoints[:, c] for c in cols], axis=2).astype(np.float64)  # (N, I, Kw, 2)
            self.inst_vis = np.stack([ds.visible[:, c] for c in cols], axis=2)                       # (N, I, Kw)
            A = self.inst_kp[:, :, 0]
            D = np.linalg.norm(A[:, :, None] - A[:, None, :], axis=-1)
            I = A.shape[1]
            D[:, np.arange(I), np.arange(I)] = np.inf
            D = np.where(np.isfinite(D), D, np.inf)
            self.inst_reach = np.minimum(cfg.window_radius_px, cfg.window_sep_frac * D.min(axis=2))   # (N, I)
            a_in = np.isfinite(A).all(-1) & (A[..., 0] >= 0) & (A[..., 0] <= W - 1) & (A[..., 1] >= 0) \
                & (A[..., 1] <= H - 1) & (self.inst_reach >= 2.0 * W / REFERENCE_WIDTH)
            self.win_pos = np.argwhere(a_in)
        if not len(self.pos) and not len(self.win_pos):
            raise ValueError("the data set has no visible keypoint of " + ", ".join(cfg.keypoints))

    def coarse(self, n: int):
        i = self.rng.integers(0, self.N, n)
        img = self.small[i].copy()
        kp = self.kp[i].copy()
        flip = self.rng.random(n) < self.cfg.flip_prob
        img[flip] = img[flip, :, ::-1]
        kp[flip, :, 0] = (self.work_size[0] - 1) - kp[flip, :, 0]
        vis = torch.from_numpy(self.vis[i])
        score = torch.ones_like(vis)
        score[:, torch.from_numpy(self.win_idx)] = False          # the coarse stage does not see windowed ones
        return img, torch.from_numpy(kp).float(), vis, score

    def window_labels(self, img_idx: np.ndarray, origins: np.ndarray):
        """Windowed channels of crops at `origins`: the instance whose anchor is nearest the crop
        centre, if within its reach: (kp in image px (n, Kw, 2), visible (n, Kw), scored (n,))."""
        cfg = self.cfg
        cc = origins + CROP_SIZE // 2                            # the crop's centre pixel
        A = self.inst_kp[img_idx][:, :, 0]                        # (n, I, 2)
        d = np.linalg.norm(A - cc[:, None, :], axis=-1)
        d = np.where(np.isfinite(d), d, np.inf)
        i_star = np.argmin(d, axis=1)
        rows = np.arange(len(img_idx))
        d_star = d[rows, i_star]
        valid = d_star <= self.inst_reach[img_idx, i_star] + 1.0
        absent = d_star > cfg.window_radius_px + cfg.window_absent_px
        kp = np.where(valid[:, None, None], self.inst_kp[img_idx, i_star], np.nan)
        vis = valid[:, None] & self.inst_vis[img_idx, i_star]
        return kp, vis, valid | absent

    def fine(self, n: int):
        cfg, rng = self.cfg, self.rng
        n_w = int(round(n * cfg.fine_window_frac)) if len(self.win_pos) else 0
        if not len(self.pos):
            n_w = n
        rest = n - n_w
        r = rng.random(rest)
        img_idx = np.empty(n, np.int64)
        centres = np.empty((n, 2))
        n_c = int(np.sum(r < cfg.fine_centred_frac)) if len(self.pos) else 0
        n_h = int(np.sum((r >= cfg.fine_centred_frac) & (r < cfg.fine_centred_frac + cfg.fine_hidden_frac)))
        if not len(self.hidden) or not len(self.pos):
            n_h = 0
        n_r = rest - n_c - n_h
        if n_c:
            j = self.pos[rng.integers(0, len(self.pos), n_c)]
            img_idx[:n_c] = j[:, 0]
            # half the crops as the first fine pass sees them (coarse error), half as the second (re-centred)
            jitter = np.where(rng.random(n_c) < 0.5, cfg.crop_jitter_px, cfg.recentred_jitter_px)[:, None]
            centres[:n_c] = self.kp[j[:, 0], j[:, 1]] + rng.uniform(-1, 1, (n_c, 2)) * jitter
        if n_h:
            j = self.hidden[rng.integers(0, len(self.hidden), n_h)]
            img_idx[n_c:n_c + n_h] = j[:, 0]
            centres[n_c:n_c + n_h] = self.kp[j[:, 0], j[:, 1]] + rng.uniform(-1, 1, (n_h, 2)) * cfg.crop_jitter_px
        s = n_c + n_h
        img_idx[s:s + n_r] = rng.integers(0, self.N, n_r)
        centres[s:s + n_r] = rng.uniform([0, 0], [self.work_size[0] - 1, self.work_size[1] - 1], (n_r, 2))
        if n_w:
            j = self.win_pos[rng.integers(0, len(self.win_pos), n_w)]
            reach = self.inst_reach[j[:, 0], j[:, 1]]
            # half as `near` leaves them (up to the reach), half as the re-centred passes see them
            radius = np.where(rng.random(n_w) < 0.5, reach, np.minimum(reach, cfg.recentred_jitter_px))
            rho = radius * np.sqrt(rng.random(n_w))
            phi = rng.uniform(0, 2 * np.pi, n_w)
            img_idx[n - n_w:] = j[:, 0]
            centres[n - n_w:] = self.inst_kp[j[:, 0], j[:, 1], 0] + np.column_stack([rho * np.cos(phi),
                                                                                   rho * np.sin(phi)])
        origins = crop_origins(centres)
        kp_img = self.kp[img_idx].copy()
        vis = self.vis[img_idx].copy()
        win_score = np.ones((n, self.K), bool)
        if len(self.win_idx):
            wkp, wvis, wscore = self.window_labels(img_idx, origins)
            kp_img[:, self.win_idx] = wkp
            vis[:, self.win_idx] = wvis
            win_score[:, self.win_idx] = wscore[:, None]
        flip = rng.random(n) < cfg.flip_prob
        crops = cut_crops(self.images, img_idx, origins, flip=flip)
        kp = kp_img - origins[:, None, :]
        kp[flip, :, 0] = (CROP_SIZE - 1) - kp[flip, :, 0]
        finite = np.isfinite(kp).all(-1)
        kpn = np.nan_to_num(kp, nan=-1e3)
        b = cfg.crop_border_px
        in_crop = finite & (kpn >= -0.5).all(-1) & (kpn <= CROP_SIZE - 0.5).all(-1)
        inner = finite & (kpn >= b).all(-1) & (kpn <= CROP_SIZE - 1 - b).all(-1)
        pos = vis & inner
        score = ~(vis & in_crop & ~inner) & win_score      # the border band is not scored either way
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


# -- evaluation -------------------------------------------------------------------------------------
def _stats(e: np.ndarray) -> dict:
    if not len(e):
        return {"n": 0}
    return {"n": int(len(e)), "median_px": round(float(np.median(e)), 3), "p95_px": round(float(np.percentile(e, 95)), 3),
            "max_px": round(float(np.max(e)), 3)}


def _keypoint_stats(err, vis, found, cerr=None) -> dict:
    return {
        "visible": int(vis.sum()),
        "found_rate": round(float(np.mean(found[vis])), 4) if vis.any() else None,
        "found": _stats(err[vis & found]),
        "all_visible": _stats(err[vis]),
        "coarse_all_visible": _stats(cerr[vis]) if cerr is not None else {"n": 0},
        "false_positive_rate": round(float(np.mean(found[~vis])), 4) if (~vis).any() else None,
        "false_positives": int(np.sum(found[~vis])),
        "hidden": int((~vis).sum()),
    }


def _angle_stats(e: np.ndarray) -> dict:
    if not len(e):
        return {"n": 0}
    return {"n": int(len(e)), "median_deg": round(float(np.median(e)), 3),
            "p95_deg": round(float(np.percentile(e, 95)), 3), "max_deg": round(float(np.max(e)), 3)}


def _angle(p_from: np.ndarray, p_to: np.ndarray) -> np.ndarray:
    d = p_to - p_from
    return np.degrees(np.arctan2(d[..., 1], d[..., 0]))


def _axis_figures(pts, truth, vis, found, names, axes: dict) -> dict:
    """Image-angle errors (deg) of the axes (name -> (from, to)) whose ends are both among `names`."""
    out = {}
    for ax, (a, b) in axes.items():
        if a not in names or b not in names:
            continue
        ia, ib = names.index(a), names.index(b)
        err = np.abs((_angle(pts[:, ia], pts[:, ib]) - _angle(truth[:, ia], truth[:, ib]) + 180.0) % 360.0 - 180.0)
        both = vis[:, ia] & vis[:, ib]
        fnd = found[:, ia] & found[:, ib]
        length = np.linalg.norm(truth[:, ib] - truth[:, ia], axis=-1)
        out[ax] = {"from": a, "to": b, "both_visible": int(both.sum()),
                   "found_rate": round(float(np.mean(fnd[both])), 4) if both.any() else None,
                   "found": _angle_stats(err[both & fnd]), "all_visible": _angle_stats(err[both]),
                   "axis_length_px": _stats(length[both])}
    return out


def window_set(model: KeypointModel, ds: KeypointDataset, seed: int = 0, radius_px: float | None = None):
    """Held-out windows: one per (image, instance) whose anchor projects into the image, centred on
    the anchor plus a random offset anywhere in the trained reach (uniform over the disc), in the
    data set's pixels (the model's `window_radius_px` is in its work px: scaled by the images'
    width / the work width). `radius_px` (data set px) replaces the reach, e.g. to score models of
    different work sizes on the same windows. Returns (image index, centres, truth (Nw, Kw, 2),
    visible (Nw, Kw))."""
    inst = dict(ds.meta.get("instances") or {})
    win = model.config.windowed
    missing = [k for k in win if k not in inst]
    if missing:
        raise ValueError(f"the data set has no instances of {missing} (scene {ds.meta.get('scene')!r})")
    cols = [[ds.names.index(n) for n in inst[k]] for k in win]
    T = np.stack([ds.keypoints[:, c] for c in cols], axis=2).astype(np.float64)      # (N, I, Kw, 2)
    V = np.stack([ds.visible[:, c] for c in cols], axis=2)                           # (N, I, Kw)
    A = T[:, :, 0]
    N, I = A.shape[:2]
    D = np.linalg.norm(A[:, :, None] - A[:, None, :], axis=-1)
    D[:, np.arange(I), np.arange(I)] = np.inf
    D = np.where(np.isfinite(D), D, np.inf)
    H, W = ds.images.shape[1:3]
    if radius_px is None:
        radius_px = model.config.window_radius_px * W / model.config.work_size[0]
    reach = np.minimum(radius_px, model.config.window_sep_frac * D.min(axis=2))
    ok = np.isfinite(A).all(-1) & (A[..., 0] >= 0) & (A[..., 0] <= W - 1) & (A[..., 1] >= 0) & (A[..., 1] <= H - 1)
    j = np.argwhere(ok)
    rng = np.random.default_rng([seed, 0x3E1D])
    rho = reach[j[:, 0], j[:, 1]] * np.sqrt(rng.random(len(j)))
    phi = rng.uniform(0, 2 * np.pi, len(j))
    centres = A[j[:, 0], j[:, 1]] + np.column_stack([rho * np.cos(phi), rho * np.sin(phi)])
    return j[:, 0], centres, T[j[:, 0], j[:, 1]], V[j[:, 0], j[:, 1]]


def evaluate(model: KeypointModel, ds: KeypointDataset, threshold: float = 0.5, batch: int = 32,
             timing_frames: int = 40, window_radius_px: float | None = None) -> dict:
    """Held-out figures per keypoint (windowed ones over the `window_set` windows, `window_radius_px`
    its reach in the data set's px), image-axis angle errors, and inference time per frame and per
    frame pair (ms). Errors are in the data set's pixels (frames of another size than the model's
    are resized by `detect` and the points mapped back)."""
    glob = model.config.global_keypoints
    H, W = ds.images.shape[1:3]
    out = {"images": len(ds), "image_size": [int(W), int(H)], "threshold": threshold, "keypoints": {},
           "data": {k: ds.meta.get(k) for k in ("recipe_name", "seed", "scene_file_sha256")}}
    gds = ds.select(glob) if glob else None
    gi = [model.keypoints.index(k) for k in glob]
    if glob:
        pts, conf, cpts = [], [], []
        for s in range(0, len(ds), batch):
            r = model.detect(list(ds.images[s:s + batch]))
            pts.append(r.points[:, gi])
            conf.append(r.confidence[:, gi])
            cpts.append(r.coarse_points[:, gi])
        pts, conf, cpts = np.concatenate(pts), np.concatenate(conf), np.concatenate(cpts)
        for k, name in enumerate(glob):
            err = np.linalg.norm(pts[:, k] - gds.keypoints[:, k], axis=-1)
            cerr = np.linalg.norm(cpts[:, k] - gds.keypoints[:, k], axis=-1)
            out["keypoints"][name] = _keypoint_stats(err, gds.visible[:, k], conf[:, k] >= threshold, cerr)
        axes = _axis_figures(pts, gds.keypoints, gds.visible, conf >= threshold, list(glob), ds.meta.get("axes") or {})
    else:
        axes = {}
    if model.config.windowed:
        idx, centres, truth, vis = window_set(model, ds, radius_px=window_radius_px)
        radius = window_radius_px if window_radius_px is not None else \
            model.config.window_radius_px * W / model.config.work_size[0]
        wp, wc = np.full(truth.shape, np.nan), np.zeros(vis.shape)
        for s in range(0, len(ds), batch):
            sel = np.flatnonzero((idx >= s) & (idx < s + batch))
            if not len(sel):
                continue
            r = model.detect_windows(list(ds.images[s:s + batch]), idx[sel] - s, centres[sel])
            wp[sel], wc[sel] = r.points, r.confidence
        found = wc >= threshold
        for k, name in enumerate(model.config.windowed):
            err = np.linalg.norm(wp[:, k] - truth[:, k], axis=-1)
            out["keypoints"][name] = _keypoint_stats(err, vis[:, k], found[:, k])
        out["windows"] = {"n": int(len(idx)), "radius_px": round(float(radius), 3),
                          "offset": f"uniform over a disc of radius min({radius:g} px, "
                          f"{model.config.window_sep_frac:g} x distance to the nearest other anchor)"}
        axes.update(_axis_figures(wp, truth, vis, found, list(model.config.windowed), ds.meta.get("axes") or {}))
    if axes:
        out["axes"] = axes
    out["inference_ms"] = inference_times(model, ds.images, timing_frames)
    return out


def inference_times(model: KeypointModel, images: np.ndarray, frames: int = 40, threads: int | None = 1) -> dict:
    """Mean wall time (ms) of `detect` for one frame and for a pair (both cameras in one batch),
    with `threads` torch threads (the plugin's default, 1); for a windowed model also of
    `detect_windows` with 3 windows per frame on a pair (three screws in both views)."""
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
    out = {"frame": round(1e3 * single, 2), "pair": round(1e3 * pair, 2)}
    if model.config.windowed:
        H, W = images.shape[1:3]
        c = np.array([[0.4 * W, 0.5 * H], [0.55 * W, 0.6 * H], [0.45 * W, 0.75 * H]] * 2)
        ii = np.repeat([0, 1], 3)
        model.detect_windows([images[0], images[1 % len(images)]], ii, c)
        t0 = time.perf_counter()
        for i in range(n):
            model.detect_windows([images[i], images[i + 1]], ii, c)
        out["windows_pair"] = round(1e3 * (time.perf_counter() - t0) / max(n, 1), 2)
        out["windows_per_frame"] = 3
    out.update({"threads": torch.get_num_threads(), "frames_timed": n,
                "machine_load_1min": round(os.getloadavg()[0], 2) if hasattr(os, "getloadavg") else None})
    return out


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
    for ax, r in (ev.get("axes") or {}).items():
        f, a = r["found"], r["all_visible"]
        fm = f"median {f['median_deg']:.2f}°, p95 {f['p95_deg']:.2f}°, max {f['max_deg']:.1f}°" if f["n"] else "—"
        am = f"{a['median_deg']:.2f}°/{a['p95_deg']:.2f}°" if a["n"] else "—"
        fr = f"{100 * r['found_rate']:.1f}%" if r["found_rate"] is not None else "—"
        print(f"  {ax} ({r['from']} -> {r['to']}, {r['both_visible']} with both visible, found {fr}): angle error "
              f"{fm}; all visible median/p95 {am}", file=stream)
    t = ev["inference_ms"]
    extra = (f"; windows: {t['windows_pair']:.1f} ms per pair with {t['windows_per_frame']} windows per frame"
             if "windows_pair" in t else "")
    print(f"  inference: {t['frame']:.1f} ms/frame, {t['pair']:.1f} ms/pair ({t['threads']} threads){extra}",
          file=stream)


# -- model card -------------------------------------------------------------------------------------
def _description(model: KeypointModel) -> str:
    W, H = model.config.work_size
    cw, ch = model.config.coarse_size
    desc = (f"Coarse-to-fine heatmap keypoint CNN (uibvs_learned.model) working at {W}x{H} (other frame sizes are "
            f"resized to it): coarse net on the {cw}x{ch} image, fine net on {CROP_SIZE}x{CROP_SIZE} "
            "full-resolution crops, soft-argmax sub-pixel points, presence confidence per keypoint (min of both "
            "stages).")
    win = list(model.config.windowed)
    if win:
        desc += (f" Windowed keypoints {', '.join(win)}: not found by the coarse stage but by the fine net in a crop "
                 f"centred on a given position (`near`), for the instance whose {win[0]} is nearest it; "
                 f"{model.config.window_passes} passes re-centred on the found {win[0]}, confidence the minimum over "
                 f"the passes (for {', '.join(win[1:]) or 'the others'}: over the re-centred ones).")
    return desc


def model_card(model: KeypointModel, cfg: TrainConfig, report: dict, data_meta: dict, evaluations: dict,
               weights: Path, data_path: str | None) -> dict:
    W, H = model.config.work_size
    cw, ch = model.config.coarse_size
    desc = _description(model)
    win = list(model.config.windowed)
    scene = data_meta.get("scene")
    size = data_meta.get("image_size") or list(WORK_SIZE)
    regen = (f"python -m uibvs_learned.training.data{'' if scene in (None, 'dissector') else f' --scene {scene}'} "
             f"{'' if tuple(size) == tuple(WORK_SIZE) else f'--size {size[0]}x{size[1]} '}"
             f"--n {data_meta.get('n')} --seed {data_meta.get('seed')} --recipe {data_meta.get('recipe_name')} --out FILE")
    card = {
        "model": weights.stem,
        "description": desc,
        "keypoints": list(model.keypoints),
        "scene": data_meta.get("scene"),
        "scene_file_sha256": data_meta.get("scene_file_sha256"),
        "input": {"work_size": [W, H], "coarse_downsample": model.config.coarse_downsample,
                  "coarse_size": [cw, ch], "crop_size": CROP_SIZE,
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
                 "regenerate": regen},
        "held_out": evaluations,
        "targets": _targets(evaluations),
    }
    windowed = ({"keypoints": win, "anchor": win[0], "radius_px": model.config.window_radius_px,
                 "sep_frac": model.config.window_sep_frac, "passes": model.config.window_passes,
                 "instances": data_meta.get("instances"), "axes": data_meta.get("axes")} if win else None)
    card["limits"] = _limits({**card, "windowed": windowed})
    if win:
        card["windowed"] = windowed
    return card


def _limits(card: dict) -> str:
    """The card's limits text: the dissector's, or the screw cell's for the card's work size (at
    320x240 the text written for the first model; otherwise with its reach and axis figures)."""
    if card.get("scene") != "screwcell":
        return LIMITS
    W, H = (card.get("input") or {}).get("work_size") or WORK_SIZE
    if (W, H) == tuple(WORK_SIZE):
        return LIMITS_SCREWCELL
    radius = (card.get("windowed") or {}).get("radius_px")
    s = W / REFERENCE_WIDTH

    def axis_median(kind: str) -> str:
        vals = [ax["found"].get("median_deg") for ev in (card.get("held_out") or {}).values()
                if (ev.get("data") or {}).get("recipe_name") == kind for ax in (ev.get("axes") or {}).values()]
        vals = [v for v in vals if v is not None]
        return f"{vals[0]:.1f} deg" if vals else "?"
    return (f"Trained on renders of the EXP-2 screw cell only (pybullet TinyRenderer, no lens distortion, the scene "
            f"file of the digest above, its three screws moved by up to 30 mm, tilted 0-25 deg, camera angle 30-150 "
            f"deg), rendered at {W}x{H} (the rig's cameras); errors are against ideal projections of the geometric "
            f"points, in {W}x{H} pixels (frames of another size are resized to it first and the points mapped back). "
            f"The fine stage reads {CROP_SIZE}x{CROP_SIZE} crops of the full-resolution frame. screw_head and "
            f"screw_shank are read in a {CROP_SIZE}x{CROP_SIZE} window around the rig's `near` position: the screw "
            f"meant is the one whose head is nearest it, and `near` must be within {radius:g} px of that head "
            f"({100 * radius / np.hypot(W, H):.1f} % of the diagonal: the head must stay well inside the crop) and "
            f"nearer to it than 40 % of the way to any other head. The screw axis is a {5 * s:.0f}-{12 * s:.0f} px "
            f"line at {W}x{H}, so its angle from two learned points carries their errors magnified (median "
            f"{axis_median('nominal')} as the rig renders, {axis_median('randomised')} randomised, tails of several "
            "degrees). Occlusion is learned only roughly: a head or shank point hidden behind the screwdriver is "
            "often still reported (false positives column).")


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
             f"## Held-out accuracy (px, at {_eval_sizes(card)})", "",
             f"Target (issue #6): median ≤ {card['targets']['median_px']} px and 95th percentile ≤ "
             f"{card['targets']['p95_px']} px over visible keypoints that are found. Visible = in the image, "
             "not occluded, and the parts defining it in view (see uibvs_learned.training.data). \"found\" = "
             "confidence ≥ threshold; \"all visible\" ignores the confidence."
             + ("" if _eval_sizes(card) == "320x240" else " The target was set at 320x240: in the pixels of larger "
                "frames it is stricter (twice at 640x480)."), "",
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
    if any(ev.get("axes") for ev in card["held_out"].values()):
        lines += ["", "## Image axes from two keypoints (angle error, degrees)", "",
                  "Angle atan2(dv, du) from the first point to the second, against the same angle of the true "
                  "projections; over windows with both points visible (\"found\": both found).", "",
                  "| test set | axis | both visible | found | median | p95 | max | all visible median / p95 | "
                  "true axis length px (median) |", "|---|---|---|---|---|---|---|---|---|"]
        for tname, ev in card["held_out"].items():
            for ax, r in (ev.get("axes") or {}).items():
                f, a = r["found"], r["all_visible"]
                fr = f"{100 * r['found_rate']:.1f} %" if r["found_rate"] is not None else "—"
                lines.append(f"| {tname} | {ax} ({r['from']} → {r['to']}) | {r['both_visible']} | {fr} | "
                             f"{f.get('median_deg', '—')} | {f.get('p95_deg', '—')} | {f.get('max_deg', '—')} | "
                             f"{a.get('median_deg', '—')} / {a.get('p95_deg', '—')} | "
                             f"{r['axis_length_px'].get('median_px', '—')} |")
    if card.get("windowed"):
        w = card["windowed"]
        lines += ["", f"Windowed keypoints ({', '.join(w['keypoints'])}) are scored on one window per instance whose "
                      f"{w['anchor']} is in the image, centred on it plus a random offset uniform over a disc of radius "
                      f"min({w['radius_px']:g} px, {w['sep_frac']:g} × the distance to the nearest other "
                      f"{w['anchor']}): the whole reach the model was trained for, where a rig's `near` is usually "
                      "within a few px."]
    lines += ["", "## Inference time (CPU)", ""]
    for tname, ev in card["held_out"].items():
        t = ev["inference_ms"]
        extra = (f"; {t['windows_pair']} ms for {t['windows_per_frame']} windows in each frame of a pair"
                 if "windows_pair" in t else "")
        lines.append(f"- {tname}: {t['frame']} ms per frame, {t['pair']} ms per frame pair (batch of 2){extra}, "
                     f"{t['threads']} thread(s), machine load {t.get('machine_load_1min')}")
    if card.get("scene") in (None, "dissector"):
        lines.append("- `python benchmarks/learned_inference.py` compares with the OpenCV detectors on the same frames")

    lines += ["", "## Limits", "", card["limits"], ""]
    return "\n".join(lines)


def _eval_sizes(card: dict) -> str:
    """The held-out frames' size(s) (evaluations before sizes were recorded: the work size)."""
    work = (card.get("input") or {}).get("work_size") or WORK_SIZE
    sizes = []
    for ev in card["held_out"].values():
        sz = "x".join(str(v) for v in (ev.get("image_size") or work))
        if sz not in sizes:
            sizes.append(sz)
    return ", ".join(sizes) or "x".join(str(v) for v in work)


def _targets(evaluations: dict) -> dict:
    return {"median_px": TARGET_MEDIAN_PX, "p95_px": TARGET_P95_PX,
            "met": {t: {k: bool(r["found"].get("median_px", 1e9) <= TARGET_MEDIAN_PX
                                and r["found"].get("p95_px", 1e9) <= TARGET_P95_PX)
                        for k, r in ev["keypoints"].items()} for t, ev in evaluations.items()}}


def update_card(weights: Path, evaluations: dict, model: KeypointModel | None = None) -> tuple[Path, Path]:
    """Re-evaluated held-out figures into an existing card (training facts kept); with `model`
    (the weights' model) also its description and the file's size (e.g. after a copy)."""
    import yaml
    y = weights.with_suffix(".yaml")
    if not y.is_file():
        raise FileNotFoundError(f"no model card {y} to update (train with --out to write one)")
    card = yaml.safe_load(y.read_text())
    if model is not None:
        card["description"] = _description(model)
        card["weights_file_bytes"] = weights.stat().st_size
    card["held_out"] = evaluations
    card["targets"] = _targets(evaluations)
    card["limits"] = _limits(card)
    return write_card(card, weights)


def write_card(card: dict, weights: Path) -> tuple[Path, Path]:
    import yaml
    y = weights.with_suffix(".yaml")
    m = weights.with_suffix(".md")
    y.write_text("# Model card (generated by python -m uibvs_learned.training.train)\n"
                 + yaml.safe_dump(card, sort_keys=False, width=110))
    m.write_text(card_markdown(card))
    return y, m


# -- CLI ------------------------------------------------------------------------------------------------
def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="Train / evaluate the coarse-to-fine keypoint model.")
    ap.add_argument("--data", help="training data set (.npz from python -m uibvs_learned.training.data)")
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
    ap.add_argument("--window-radius", type=float, default=None, metavar="PX",
                    help="with --evaluate: held-out windows' reach in the test frames' px (default: the model's "
                         "trained reach); the same value scores models of different work sizes on the same windows")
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
                evaluations[name] = evaluate(model, ds, args.threshold, window_radius_px=args.window_radius)
                print_evaluation(name, evaluations[name])
            if args.update_card:
                y, m = update_card(resolve_weights(args.evaluate), evaluations, model)
                print(f"updated {y} and {m}")
            return 0
        if not args.data or not args.out:
            ap.error("--data and --out are required to train (or use --evaluate WEIGHTS)")
        ds = KeypointDataset.load(args.data)
        cfg = TrainConfig(keypoints=tuple(k.strip() for k in args.keypoints.split(",") if k.strip()), seed=args.seed,
                          coarse_steps=args.coarse_steps, fine_steps=args.fine_steps, coarse_batch=args.coarse_batch,
                          fine_batch=args.fine_batch, lr=args.lr, threads=args.threads)
        H, W = ds.images.shape[1:3]
        cfg = cfg.for_work_size((W, H))           # the model works at the data's size; px settings for it
        out = Path(args.out)
        ckpt = Path(args.checkpoint) if args.checkpoint else out.with_suffix(".ckpt")
        print(f"training on {len(ds)} images {W}x{H} ({args.data}); keypoints {', '.join(cfg.keypoints)}; "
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
