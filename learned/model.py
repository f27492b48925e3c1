"""Coarse-to-fine heatmap keypoint CNN (torch, CPU) with sub-pixel soft-argmax and a confidence
per keypoint, and the weight-file format.

Why two stages: sub-pixel accuracy needs full-resolution pixels, but a full-resolution network
over the whole 320×240 image costs ~20× a crop, far too slow to train on two CPU cores in
minutes. So `coarse` sees the image at 160×120 (half resolution) with a receptive field larger
than the image and puts each keypoint within a few pixels (heatmap stride 8 px); `fine` sees a
96×96 full-resolution crop centred on that estimate and refines it (heatmap stride 2 px). 96 px
covers the blade's ends (the top edge's middle is defined by both) with room for the coarse
error; the fine stage is trained on crops centred on the truth plus a random offset of up to
`CROP_JITTER_PX` (half of them within ±4 px, as the second pass sees them), i.e. on the coarse
stage's error distribution with margin, and on crops with nothing or a hidden keypoint in them,
so it also rejects false coarse hits. A second fine pass re-centres the crop.

Each stage outputs, per keypoint, heatmap logits → softmax → expected pixel (soft-argmax; the
heatmap cell (i, j) is at input pixel stride·(i, j) + (stride − 1)/2, pixel centres at integers as
everywhere in uibvs) and a presence logit (max over a presence map). Training (train.py) uses an
L1 loss on the soft-argmax point, a cross-entropy against a Gaussian heatmap (σ one cell) that
keeps the softmax unimodal, and a binary cross-entropy on visibility. The reported confidence is
min(coarse, fine) presence probability: both stages must agree that the keypoint is there.

Windowed keypoints (several instances of one object in view, e.g. the three screws of EXP-2).
A soft-argmax channel gives one point per image, so a channel cannot mean "a screw head" when
three are in view. Keypoints listed in `ModelConfig.windowed` are therefore not looked for by the
coarse stage at all: the caller says roughly where the object is (`detect_windows(images,
centres)`: the `near` position of the rig, as the OpenCV screw detectors take it), and the fine
net reads them in the 96×96 crop centred there. Their meaning is "the instance whose *anchor*
(the first windowed keypoint, `screw_head`) is nearest the crop centre"; the other windowed
keypoints (`screw_shank`) belong to that instance. Training (train.py) shows the fine net crops
centred on an instance's anchor plus an offset of up to `window_radius_px` (28 px at 320×240, 7 %
of the diagonal; 36 px at 640×480, where the head must stay well inside the 96 px crop) but never
more than `window_sep_frac` (40 %) of the distance to another instance's anchor, so the target is
always clearly the nearest one; crops with no anchor within the radius + `window_absent_px` (12 px
at 320×240) teach "not here" (in between: not scored). The window is then re-centred on the found
anchor (`window_passes`, 3), which keeps the same instance nearest; a pass whose anchor is not
found keeps the previous centre. Confidence is the minimum over the passes (for the keypoints
other than the anchor, over the re-centred passes only: in the first crop, centred on `near`, they
may lie beyond its edge). So `near` must be within the radius of the head and nearer to it than
40 % of the way to any other screw's head — true of the rig's `near` fractions (rounded to 0.01)
and screws 40–70 px apart at 320×240. Why not the alternatives: one channel per screw would tie
the model to one layout and view (which screw is which is the operator's choice, not something in
the image); several peaks per channel (heatmap maxima) lose the soft-argmax's sub-pixel accuracy
and still need `near` to name the screw.

Work size (`ModelConfig.work_size`, `coarse_downsample`). Each model works at one image size, the
size of the data it was trained on: frames of another size are resized to it and the points
mapped back. The coarse net always sees 160×120 (320×240 / 2, 640×480 / 4): its cost and reach
stay those above, and its error in work px doubles at 640×480, which the fine stage absorbs. The
fine crop stays 96×96 work px, so at 640×480 it reads full-resolution pixels of the camera (a
320×240 model reads a 640×480 frame area-resized by 2, which doubles its errors in the frame's
pixels) but covers half the scene extent; pixel-valued settings (the trained window reach, crop
jitters) are therefore per model, in its work px. The shipped dissector model is 320×240
(weight files without these fields load as 320×240 / 2).

Weight files (`save_weights` / `load_weights`) are `torch.save` dictionaries loaded with
`weights_only=True` (no code runs on load), parameters stored as float16 (half the size; the
held-out figures in the model card are measured after that rounding).
"""
from __future__ import annotations

import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Sequence

import cv2
import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F

from .runtime import normalise_np, soft_argmax_np

FORMAT = "uibvs_learned.keypoints/1"
WORK_SIZE = (320, 240)          # default (width, height) a model works at (ModelConfig.work_size)
COARSE_DOWNSAMPLE = 2           # default coarse input = work image / 2 (ModelConfig.coarse_downsample)
COARSE_WIDTH = WORK_SIZE[0] // COARSE_DOWNSAMPLE    # the coarse net always sees 160 px wide (160×120)
CROP_SIZE = 96                  # fine crop, full resolution (work px), at every work size
CROP_JITTER_PX = 14.0           # fine training at 320×240: crop centre = truth + uniform offset in ±this (px)
PAD_VALUE = 128                 # crops beyond the image are filled with mid grey (0 after normalising)


class WeightsError(ValueError):
    """A weight file is missing, unreadable, or not a keypoint model of this format."""


# -- network ------------------------------------------------------------------------------------------
def _cbr(cin: int, cout: int, stride: int = 1, dilation: int = 1) -> nn.Sequential:
    return nn.Sequential(nn.Conv2d(cin, cout, 3, stride, dilation, dilation=dilation, bias=False),
                         nn.BatchNorm2d(cout), nn.ReLU(inplace=True))


@dataclass(frozen=True)
class NetConfig:
    """Widths of the four resolution levels (/2, /2, /4, /8) and the heatmap stride (2 or 4)."""

    widths: tuple[int, int, int, int] = (16, 24, 32, 64)
    out_stride: int = 2


class HeatmapNet(nn.Module):
    """Small U-Net-like encoder (strides 2, 4, 8; dilated 3×3 convolutions at /8 give a receptive
    field of ~120 input px) and decoder up to `out_stride`; heatmap and presence heads."""

    def __init__(self, n_keypoints: int, config: NetConfig = NetConfig()):
        super().__init__()
        if config.out_stride not in (2, 4):
            raise ValueError(f"out_stride: expected 2 or 4, got {config.out_stride}")
        w0, w1, w2, w3 = config.widths
        self.config = config
        self.stem = nn.Sequential(_cbr(3, w0, 2), _cbr(w0, w1))
        self.down4 = nn.Sequential(_cbr(w1, w2, 2), _cbr(w2, w2))
        self.down8 = nn.Sequential(_cbr(w2, w3, 2), _cbr(w3, w3, 1, 2), _cbr(w3, w3, 1, 4))
        self.up4 = nn.Sequential(nn.Conv2d(w3 + w2, w2, 1, bias=False), nn.BatchNorm2d(w2), nn.ReLU(inplace=True),
                                 _cbr(w2, w2))
        last = w2
        if config.out_stride == 2:
            self.up2 = nn.Sequential(nn.Conv2d(w2 + w1, w1, 1, bias=False), nn.BatchNorm2d(w1),
                                     nn.ReLU(inplace=True), _cbr(w1, w1))
            last = w1
        self.heat = nn.Conv2d(last, n_keypoints, 1)
        self.presence = nn.Conv2d(w3, n_keypoints, 1)

    def forward(self, x: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """x (B, 3, H, W) normalised → heatmap logits (B, K, H/s, W/s), presence logits (B, K)."""
        s2 = self.stem(x)
        s4 = self.down4(s2)
        s8 = self.down8(s4)
        u = F.interpolate(s8, size=s4.shape[-2:], mode="bilinear", align_corners=False)
        u = self.up4(torch.cat([u, s4], 1))
        if self.config.out_stride == 2:
            u = F.interpolate(u, size=s2.shape[-2:], mode="bilinear", align_corners=False)
            u = self.up2(torch.cat([u, s2], 1))
        presence = self.presence(s8).amax(dim=(-2, -1))
        return self.heat(u), presence


def soft_argmax(logits: torch.Tensor, stride: int) -> tuple[torch.Tensor, torch.Tensor]:
    """Expected input pixel (B, K, 2) of the spatial softmax of `logits` (B, K, h, w), and the
    log-probabilities (B, K, h, w). Cell (i, j) sits at stride·(i, j) + (stride − 1)/2."""
    B, K, h, w = logits.shape
    logp = F.log_softmax(logits.reshape(B, K, h * w), dim=-1).reshape(B, K, h, w)
    p = logp.exp()
    xs = torch.arange(w, dtype=logits.dtype, device=logits.device) * stride + 0.5 * (stride - 1)
    ys = torch.arange(h, dtype=logits.dtype, device=logits.device) * stride + 0.5 * (stride - 1)
    u = (p.sum(dim=2) * xs).sum(-1)
    v = (p.sum(dim=3) * ys).sum(-1)
    return torch.stack([u, v], dim=-1), logp


def normalise(images_u8: np.ndarray) -> torch.Tensor:
    """(B, H, W, 3) uint8 RGB → (B, 3, H, W) float32 in about −2..2 (mid grey = 0)."""
    x = torch.from_numpy(np.ascontiguousarray(images_u8)).permute(0, 3, 1, 2).float()
    return (x - 127.5) / 64.0


# -- crops and scales (numpy; shared by training and inference) ------------------------------------
def downsample(images_u8: np.ndarray, factor: int = COARSE_DOWNSAMPLE) -> np.ndarray:
    """Area-average by an integer factor; pixel i of the result is at factor·i + (factor−1)/2."""
    B, H, W, C = images_u8.shape
    h, w = H // factor, W // factor
    out = np.empty((B, h, w, C), np.uint8)
    n = np.float32(factor * factor)
    for s in range(0, B, 256):                  # in chunks: a float copy of a whole data set is GBs
        x = images_u8[s:s + 256, :h * factor, :w * factor]
        # integer sums of rows, then of columns (exact; several times faster than a mean over reshaped
        # axes, which matters at /4), then the float32 mean rounded: the bits of rint(mean(float32))
        rows = x.reshape(len(x), h, factor, w * factor * C)
        acc = rows[:, :, 0].astype(np.uint16)
        for i in range(1, factor):
            acc += rows[:, :, i]
        cols = acc.reshape(len(x), h, w, factor, C)
        tot = cols[:, :, :, 0].copy()
        for j in range(1, factor):
            tot += cols[:, :, :, j]
        out[s:s + 256] = np.rint(tot.astype(np.float32) / n)
    return out


# Crop shifts (px) of the fine stage's extra views; odd rows are read mirrored.
_VIEW_SHIFTS = np.array([[0, 0], [0, 0], [3, 2], [-2, 3], [-3, -2], [2, -3], [2, 3], [-3, 2], [-2, -3]])


def _sigmoid(x: np.ndarray) -> np.ndarray:
    return 1.0 / (1.0 + np.exp(-np.asarray(x, np.float64)))


def crop_origins(centres: np.ndarray, size: int = CROP_SIZE) -> np.ndarray:
    """Integer top-left corners (N, 2) of crops centred (to the nearest pixel) on `centres` (N, 2)."""
    return np.floor(np.asarray(centres, float) + 0.5).astype(np.int64) - size // 2


def cut_crops(images_u8: np.ndarray, image_index: np.ndarray, origins: np.ndarray, size: int = CROP_SIZE,
              flip: np.ndarray | None = None) -> np.ndarray:
    """Crops (N, size, size, 3) uint8 at integer `origins` (x0, y0) of images[image_index], filled
    with `PAD_VALUE` beyond the image; `flip` (N,) bool mirrors a crop left-right."""
    N = len(origins)
    _, H, W, _ = images_u8.shape
    out = np.full((N, size, size, 3), PAD_VALUE, np.uint8)
    for n in range(N):
        x0, y0 = int(origins[n, 0]), int(origins[n, 1])
        xa, ya, xb, yb = max(x0, 0), max(y0, 0), min(x0 + size, W), min(y0 + size, H)
        if xa < xb and ya < yb:
            out[n, ya - y0:yb - y0, xa - x0:xb - x0] = images_u8[image_index[n], ya:yb, xa:xb]
        if flip is not None and flip[n]:
            out[n] = out[n, :, ::-1]
    return out


def coarse_downsample_for(work_size: Sequence[int]) -> int:
    """The integer factor that takes a work image to the coarse net's 160 px width (2 at 320×240,
    4 at 640×480); ValueError for widths that are not a multiple of 160."""
    W, H = int(work_size[0]), int(work_size[1])
    if W < COARSE_WIDTH or W % COARSE_WIDTH or H % (W // COARSE_WIDTH):
        raise ValueError(f"work size {W}x{H}: the width must be a multiple of {COARSE_WIDTH} (the coarse net's "
                         f"input width) and the height divisible by width/{COARSE_WIDTH}")
    return W // COARSE_WIDTH


def to_work_size(images: Sequence[np.ndarray], work_size: Sequence[int] = WORK_SIZE) -> tuple[np.ndarray, np.ndarray]:
    """Stack frames as (B, H, W, 3) uint8 RGB at `work_size` (W, H) (resized when needed) and the
    (B, 2) scale (original px per work px) that maps work pixels back: u = (u_work + 0.5)·s − 0.5."""
    W, H = int(work_size[0]), int(work_size[1])
    out = np.empty((len(images), H, W, 3), np.uint8)
    scale = np.ones((len(images), 2))
    for i, img in enumerate(images):
        img = np.asarray(img)
        if img.ndim != 3 or img.shape[2] < 3 or img.dtype != np.uint8:
            raise ValueError(f"expected an RGB uint8 image (H, W, 3), got {img.dtype} {img.shape}")
        img = img[..., :3]
        h, w = img.shape[:2]
        if (w, h) != (W, H):
            interp = cv2.INTER_AREA if w > W else cv2.INTER_LINEAR
            img = cv2.resize(img, (W, H), interpolation=interp)
            scale[i] = (w / W, h / H)
        out[i] = img
    return out, scale


# -- the two-stage model --------------------------------------------------------------------------
@dataclass
class ModelConfig:
    keypoints: tuple[str, ...]
    coarse: NetConfig = field(default_factory=lambda: NetConfig((12, 16, 32, 48), 4))
    fine: NetConfig = field(default_factory=lambda: NetConfig((16, 24, 32, 64), 2))
    refine_passes: int = 2
    windowed: tuple[str, ...] = ()      # keypoints read in a window around a given position; [0] = anchor
    window_passes: int = 3
    window_radius_px: float = 28.0      # trained reach from the window centre to the anchor (work px)
    window_sep_frac: float = 0.4        # ... and at most this fraction of the way to another instance
    work_size: tuple[int, int] = WORK_SIZE          # (W, H) frames are resized to; that of the training data
    coarse_downsample: int = COARSE_DOWNSAMPLE      # coarse input = work_size / this (always 160×120)

    def __post_init__(self):
        bad = [k for k in self.windowed if k not in self.keypoints]
        if bad:
            raise ValueError(f"windowed keypoints {bad} are not keypoints of the model ({list(self.keypoints)})")
        self.work_size = (int(self.work_size[0]), int(self.work_size[1]))
        self.coarse_downsample = int(self.coarse_downsample)
        if self.coarse_downsample < 1 or self.work_size[0] % self.coarse_downsample \
                or self.work_size[1] % self.coarse_downsample:
            raise ValueError(f"coarse_downsample {self.coarse_downsample} does not divide the work size "
                             f"{self.work_size[0]}x{self.work_size[1]}")

    @property
    def coarse_size(self) -> tuple[int, int]:
        """(W, H) of the coarse net's input."""
        return self.work_size[0] // self.coarse_downsample, self.work_size[1] // self.coarse_downsample

    @property
    def global_keypoints(self) -> tuple[str, ...]:
        """Keypoints the coarse stage finds in the whole image."""
        return tuple(k for k in self.keypoints if k not in self.windowed)

    def to_dict(self) -> dict:
        d = asdict(self)
        d["keypoints"] = list(self.keypoints)
        d["windowed"] = list(self.windowed)
        d["work_size"] = list(self.work_size)
        return d

    @classmethod
    def from_dict(cls, d: dict) -> "ModelConfig":
        return cls(tuple(d["keypoints"]), NetConfig(tuple(d["coarse"]["widths"]), int(d["coarse"]["out_stride"])),
                   NetConfig(tuple(d["fine"]["widths"]), int(d["fine"]["out_stride"])), int(d.get("refine_passes", 2)),
                   tuple(d.get("windowed", ())), int(d.get("window_passes", 3)),
                   float(d.get("window_radius_px", 28.0)), float(d.get("window_sep_frac", 0.4)),
                   # files written before work sizes were per model are 320×240 models
                   tuple(int(v) for v in d.get("work_size", WORK_SIZE)),
                   int(d.get("coarse_downsample", COARSE_DOWNSAMPLE)))


@dataclass
class KeypointResult:
    """Per image and keypoint: point (u, v) px in the original frame, confidence, and the stages'."""

    points: np.ndarray              # (B, K, 2)
    confidence: np.ndarray          # (B, K) = min(coarse, fine)
    coarse_points: np.ndarray       # (B, K, 2)
    coarse_confidence: np.ndarray   # (B, K)
    fine_confidence: np.ndarray     # (B, K)
    seconds: float = 0.0


@dataclass
class WindowResult:
    """Per window: the windowed keypoints (u, v) px in the original frame, their confidence (min over
    the passes), and the last pass's crop centre (original px)."""

    points: np.ndarray              # (N, Kw, 2)
    confidence: np.ndarray          # (N, Kw)
    centres: np.ndarray             # (N, 2)
    keypoints: tuple[str, ...] = ()
    seconds: float = 0.0


class KeypointModel(nn.Module):
    """Coarse (whole image at 160×120) and fine (96×96 crop) heatmap networks for K keypoints,
    at the work size of `config`."""

    def __init__(self, config: ModelConfig):
        super().__init__()
        self.config = config
        self.keypoints = tuple(config.keypoints)
        self.coarse = HeatmapNet(len(self.keypoints), config.coarse)
        self.fine = HeatmapNet(len(self.keypoints), config.fine)
        self.meta: dict = {}
        self.stages = None        # inference on onnxruntime sessions (`runtime.OnnxStages`); None = torch

    @property
    def device(self) -> torch.device:
        return next(self.parameters()).device

    @property
    def coarse_stride_px(self) -> int:
        """Heatmap cell size of the coarse stage in work pixels."""
        return self.config.coarse.out_stride * self.config.coarse_downsample

    @property
    def work_size(self) -> tuple[int, int]:
        return self.config.work_size

    def _clip(self, pts: np.ndarray) -> np.ndarray:
        W, H = self.config.work_size
        return np.clip(pts, [0, 0], [W - 1, H - 1])

    def coarse_forward(self, small_u8: np.ndarray):
        """Downsampled images (B, 120, 160, 3) → points in work px (B, K, 2), presence logits, log-probs."""
        logits, pres = self.coarse(normalise(small_u8).to(self.device))
        pts, logp = soft_argmax(logits, self.config.coarse.out_stride)
        f = self.config.coarse_downsample
        return pts * f + 0.5 * (f - 1), pres, logp

    def fine_forward(self, crops_u8: np.ndarray):
        """Crops (N, 96, 96, 3) → points in crop px (N, K, 2), presence logits (N, K), log-probs."""
        logits, pres = self.fine(normalise(crops_u8).to(self.device))
        pts, logp = soft_argmax(logits, self.config.fine.out_stride)
        return pts, pres, logp

    def _infer_coarse(self, small_u8: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Inference: coarse points (B, K, 2, work px, float64) and presence probabilities (B, K)."""
        f = self.config.coarse_downsample
        if self.stages is None:
            cpts, cpres, _ = self.coarse_forward(small_u8)
            return cpts.cpu().numpy().astype(np.float64), torch.sigmoid(cpres).cpu().numpy().astype(np.float64)
        logits, pres = self.stages.coarse(normalise_np(small_u8))
        pts = soft_argmax_np(logits, self.config.coarse.out_stride)
        return pts * f + 0.5 * (f - 1), _sigmoid(pres)

    def _infer_fine(self, crops_u8: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Inference: fine points (N, K, 2, crop px, float64) and presence logits (N, K)."""
        if self.stages is None:
            fpts, fpres, _ = self.fine_forward(crops_u8)
            return fpts.cpu().numpy().astype(np.float64), fpres.cpu().numpy()
        logits, pres = self.stages.fine(normalise_np(crops_u8))
        return soft_argmax_np(logits, self.config.fine.out_stride), pres

    def fine_points(self, work: np.ndarray, image_index: np.ndarray, centres: np.ndarray,
                    views: int = 1) -> tuple[np.ndarray, np.ndarray]:
        """Fine-net points (N, K, 2, work px) and presence logits (N, K) of crops centred on
        `centres` (N, 2) in work[image_index]. `views` > 1 also reads crops shifted by a few pixels
        and mirrored (the training augmentations) and takes the per-coordinate median: the
        soft-argmax's error depends on where in the crop and in the pixel grid the point falls,
        so a servo's frame-to-frame jitter shrinks at `views`× the fine-net cost."""
        origins = crop_origins(centres)
        if views <= 1:
            fpts, fpres = self._infer_fine(cut_crops(work, image_index, origins))
            return fpts + origins[:, None, :], fpres
        shifts = _VIEW_SHIFTS[:views]
        N, V = len(origins), len(shifts)
        o = (origins[None] + shifts[:, None, :]).reshape(V * N, 2)
        flip = np.repeat(np.arange(V) % 2 == 1, N)
        p, fpres = self._infer_fine(cut_crops(work, np.tile(image_index, V), o, flip=flip))
        p[flip, :, 0] = (CROP_SIZE - 1) - p[flip, :, 0]
        p = (p + o[:, None, :]).reshape(V, N, -1, 2)
        return np.median(p, axis=0), np.median(fpres.reshape(V, N, -1), axis=0)

    @torch.no_grad()
    def detect(self, images: Sequence[np.ndarray], refine_passes: int | None = None,
               views: int = 1) -> KeypointResult:
        """Every global keypoint in each image (any size; RGB uint8): coarse, then `refine_passes`
        fine crops. Windowed keypoints (`detect_windows`) come out as NaN with confidence 0."""
        t0 = time.perf_counter()
        self.eval()
        work, scale = to_work_size(images, self.config.work_size)
        B, K = len(work), len(self.keypoints)
        cpts, c_conf = self._infer_coarse(downsample(work, self.config.coarse_downsample))
        pts = cpts.copy()
        f_conf = np.ones((B, K))
        glob = np.array([k for k, name in enumerate(self.keypoints) if name not in self.config.windowed], np.int64)
        G = len(glob)
        idx_img = np.repeat(np.arange(B), G)
        idx_kp = np.tile(glob, B)
        passes = self.config.refine_passes if refine_passes is None else int(refine_passes)
        for i in range(max(passes, 0) if G else 0):
            centres = pts[:, glob].reshape(B * G, 2)
            centres = self._clip(np.nan_to_num(centres))
            fp, fpres = self.fine_points(work, idx_img, centres, views if i == passes - 1 else 1)
            sel = np.arange(B * G)
            pts[:, glob] = fp[sel, idx_kp].reshape(B, G, 2)
            f_conf[:, glob] = _sigmoid(fpres[sel, idx_kp]).reshape(B, G)
        conf = np.minimum(c_conf, f_conf) if passes > 0 else c_conf
        if len(glob) < K:
            win = np.setdiff1d(np.arange(K), glob)
            pts[:, win] = np.nan
            cpts[:, win] = np.nan
            conf[:, win] = c_conf[:, win] = f_conf[:, win] = 0.0

        def back(p):
            return (p + 0.5) * scale[:, None, :] - 0.5
        return KeypointResult(back(pts), conf, back(cpts), c_conf, f_conf, time.perf_counter() - t0)

    @torch.no_grad()
    def detect_at(self, images: Sequence[np.ndarray], centres: np.ndarray, scales: np.ndarray, keypoint: int,
                  passes: int = 1, views: int = 1) -> tuple[np.ndarray, np.ndarray]:
        """One global keypoint refined by the fine stage alone, from a known place: image n (any
        part of a frame, at `scales[n]` frame px per work px) read in a crop centred on
        `centres[n]` (that image's px), re-centred `passes` − 1 times → points (N, 2) in the
        images' px and fine presence probabilities (N,). What a tracked keypoint needs: its place
        is known from the last frame, so the coarse stage has nothing to add."""
        work, start = [], []
        for n, img in enumerate(images):
            s = np.asarray(scales[n], float)
            img = np.asarray(img)[..., :3]
            h, w = img.shape[:2]
            if not np.allclose(s, 1.0):
                size = (max(int(round(w / s[0])), 1), max(int(round(h / s[1])), 1))
                img = cv2.resize(img, size, interpolation=cv2.INTER_AREA if s[0] > 1 else cv2.INTER_LINEAR)
            work.append(img)
            start.append((np.asarray(centres[n], float) + 0.5) / s - 0.5)
        N, passes = len(work), max(int(passes), 1)
        centre, pres = np.array(start, float).reshape(N, 2), np.zeros(N)
        one = np.zeros(1, np.int64)
        for i in range(passes):
            if views > 1 and i == passes - 1:    # shifted and mirrored views: per image (sizes differ)
                for n in range(N):
                    fp, fpres = self.fine_points(work[n][None], one, centre[n][None], views)
                    centre[n], pres[n] = fp[0, keypoint], fpres[0, keypoint]
                break
            origins = crop_origins(centre)
            crops = np.concatenate([cut_crops(work[n][None], one, origins[n][None]) for n in range(N)])
            fpts, fpres = self._infer_fine(crops)          # every camera's crop in one batch
            centre, pres = fpts[:, keypoint] + origins, fpres[:, keypoint]
        s = np.asarray(scales, float).reshape(N, 2)
        return (centre + 0.5) * s - 0.5, _sigmoid(pres)

    @torch.no_grad()
    def detect_windows(self, images: Sequence[np.ndarray], image_index, centres, passes: int | None = None,
                       anchor_threshold: float = 0.5, views: int = 1) -> WindowResult:
        """The windowed keypoints of the instance nearest each window centre (see the module
        docstring): window n is in images[image_index[n]] around centres[n] (original px)."""
        t0 = time.perf_counter()
        self.eval()
        win = [self.keypoints.index(k) for k in self.config.windowed]
        if not win:
            raise ValueError(f"the model has no windowed keypoints (it has {', '.join(self.keypoints)})")
        idx = np.asarray(image_index, np.int64).reshape(-1)
        c = np.asarray(centres, float).reshape(-1, 2)
        N, Kw = len(idx), len(win)
        if N == 0:
            return WindowResult(np.zeros((0, Kw, 2)), np.zeros((0, Kw)), np.zeros((0, 2)), self.config.windowed)
        work, scale = to_work_size(images, self.config.work_size)
        s = scale[idx]
        start = self._clip((c + 0.5) / s - 0.5)
        centre = start.copy()
        conf = np.ones((N, Kw))
        pts = np.full((N, Kw, 2), np.nan)
        reach = 1.5 * self.config.window_radius_px
        n_pass = self.config.window_passes if passes is None else int(passes)
        n_pass = max(n_pass, 1)
        for i in range(n_pass):
            fp, fpres = self.fine_points(work, idx, centre, views if i == n_pass - 1 else 1)
            pts = fp[:, win]
            pc = _sigmoid(fpres[:, win])
            if i == 0 and n_pass > 1:
                # the first crop is centred on `near`, up to the reach from the anchor: the other
                # windowed keypoints may lie beyond its edge there (a shank 24 px past a head 36 px
                # off-centre at 640x480), so only the anchor's first-pass confidence counts
                pc[:, 1:] = 1.0
            conf = np.minimum(conf, pc)
            p_anchor = _sigmoid(fpres[:, win[0]])
            ok = (p_anchor >= anchor_threshold) & (np.linalg.norm(pts[:, 0] - start, axis=1) <= reach)
            last = centre
            centre = np.where(ok[:, None], self._clip(pts[:, 0]), centre)
        out = (pts + 0.5) * s[:, None, :] - 0.5
        return WindowResult(out, conf, (last + 0.5) * s - 0.5, self.config.windowed, time.perf_counter() - t0)


# -- weight files ---------------------------------------------------------------------------------
def count_parameters(module: nn.Module) -> int:
    return sum(p.numel() for p in module.parameters())


def save_weights(model: KeypointModel, path: str | Path, meta: dict | None = None) -> Path:
    """Write the model (float16 parameters, float32 batch-norm statistics) with its config and meta."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)

    def pack(sd):
        return {k: (v.half() if v.is_floating_point() and "running" not in k else v).clone()
                for k, v in sd.items()}
    blob = {"format": FORMAT, "config": model.config.to_dict(), "coarse": pack(model.coarse.state_dict()),
            "fine": pack(model.fine.state_dict()), "meta": dict(meta or model.meta)}
    torch.save(blob, path)
    return path


def load_weights(path: str | Path, device: str = "cpu") -> KeypointModel:
    """A `KeypointModel` from a weight file, in eval mode; `WeightsError` saying what is wrong."""
    from . import resolve_weights, shipped_weights
    p = resolve_weights(path)
    if not p.is_file():
        shipped = ", ".join(shipped_weights()) or "none"
        raise WeightsError(f"weight file {str(path)!r} not found (looked for it as a path and in "
                           f"{p.parent if p.parent.name == 'weights' else 'uibvs_learned/weights'}; shipped: {shipped}). "
                           "Train one with `python -m uibvs_learned.training.train`.")
    try:
        blob = torch.load(p, map_location=device, weights_only=True)
    except Exception as exc:
        raise WeightsError(f"{p}: not a readable torch weight file ({type(exc).__name__}: "
                           f"{str(exc).splitlines()[0] if str(exc) else 'no detail'}); "
                           "the file may be truncated or corrupt — re-train or re-install it") from None
    if not isinstance(blob, dict) or blob.get("format") != FORMAT:
        found = blob.get("format") if isinstance(blob, dict) else type(blob).__name__
        raise WeightsError(f"{p}: not a uibvs_learned keypoint model (expected format {FORMAT!r}, found {found!r})")
    try:
        model = KeypointModel(ModelConfig.from_dict(blob["config"]))
        for name in ("coarse", "fine"):
            getattr(model, name).load_state_dict({k: v.float() if v.is_floating_point() else v
                                                  for k, v in blob[name].items()})
    except (KeyError, TypeError, ValueError, RuntimeError) as exc:
        raise WeightsError(f"{p}: weights do not match the model ({type(exc).__name__}: "
                           f"{str(exc).splitlines()[0]})") from None
    model.meta = dict(blob.get("meta") or {})
    model.to(device)
    model.eval()
    return model


__all__ = ["KeypointModel", "ModelConfig", "NetConfig", "HeatmapNet", "KeypointResult", "WindowResult",
           "WeightsError",
           "soft_argmax", "save_weights", "load_weights", "cut_crops", "crop_origins", "downsample",
           "to_work_size", "coarse_downsample_for", "normalise", "WORK_SIZE", "CROP_SIZE", "CROP_JITTER_PX",
           "COARSE_DOWNSAMPLE", "COARSE_WIDTH"]
