"""The loss of one training stage: L1 of the soft-argmax point, cross-entropy of the heatmap against
a Gaussian, binary cross-entropy of the presence logit (docs/learned.md, training stages).
"""
from __future__ import annotations

import torch
import torch.nn.functional as F

from .config import TrainConfig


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


__all__ = ["stage_loss"]
