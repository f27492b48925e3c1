"""Training batches for both stages from a data set: whole downsampled images for the coarse stage,
jittered full-resolution crops for the fine stage, with the windowed keypoints' labels per crop
(docs/learned.md, windowed keypoints).
"""
from __future__ import annotations

import numpy as np
import torch

from .config import REFERENCE_WIDTH, TrainConfig
from .data import KeypointDataset
from ..model import CROP_SIZE, coarse_downsample_for, crop_origins, cut_crops, downsample


class Batches:
    """Training batches for both stages from a data set at the model's work size.

    The work size is the data set's image size (`work_size`, if given, must be it); `cfg`'s pixel
    settings left at None are filled in for it (`self.cfg`). Keypoints of `cfg.keypoints` that the
    data set has by name are global; names in the data set's `instances` meta (screw_head ->
    screw1_head, screw2_head, ...) are windowed (docs/learned.md)."""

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


__all__ = ["Batches"]
