"""One straight side of a patch to sub-pixel accuracy from coverage profiles across it, and the
width of a band of different brightness just inside a side (a lit face beside a shaded one)."""
from __future__ import annotations

import cv2
import numpy as np

from .coverage import image_noise, mix_coverage, other_chroma
from .lines import tls_line
from .masks import Patch


def _profiles(patch: Patch, base: np.ndarray, inward: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Colours (S, K, 3) sampled (bilinear) at base[s] + t[k]·inward."""
    xy = base[:, None, :] + t[None, :, None] * inward
    return cv2.remap(patch.rgb, np.ascontiguousarray(xy[..., 0], np.float32),
                     np.ascontiguousarray(xy[..., 1], np.float32), cv2.INTER_LINEAR,
                     borderMode=cv2.BORDER_REPLICATE).astype(float)


_SIDE_OUT_PX = 2.25   # the background of a side's edge is taken this far outside it


def side_line(patch: Patch, p0, p1, centroid, c_in, shaded: bool, blocked=None, R: float = 3.0,
               trim: float = 0.15, outside_chroma: bool = False):
    """Sub-pixel line of one straight side of a patch between rough corners p0, p1: (outward n, c,
    rms, points) or None. Profiles across the side every pixel over its middle, ±R px, coverage
    from the colours against the profile's outer end (shaded model), edge = where the coverage
    integral puts it; total-least-squares line through the edge points, trimmed. R must cover how
    far the rough side is off the edge. `outside_chroma` (the background's chromaticity is not the
    object's): a profile whose outer end has the object's chromaticity is not used — it lies on
    the object, and a step in its shading (a lit face beside a shaded one) would pass for the edge."""
    L = float(np.linalg.norm(p1 - p0))
    if L < 6:
        return None
    d = (p1 - p0) / L
    n = np.array([d[1], -d[0]])
    if (centroid - p0) @ n > 0:
        n = -n                                   # outward
    s = np.arange(trim * L, (1.0 - trim) * L, 1.0)
    base = p0 + s[:, None] * d
    t = np.arange(-R, R + 1e-9, 0.5)                     # inward offsets
    h, w = patch.mask.shape
    xy = base[:, None, :] - t[None, :, None] * n
    inside = np.all((xy[..., 0] >= 0) & (xy[..., 0] <= w - 1) & (xy[..., 1] >= 0) & (xy[..., 1] <= h - 1), axis=1)
    prof = _profiles(patch, base, -n, t)
    c_out = np.broadcast_to(prof[:, :2].mean(axis=1)[:, None, :], prof.shape)
    cov, _resid, gain = mix_coverage(prof, c_out, c_in, shaded)
    slack = 4.0 * image_noise(patch.rgb) * np.max(gain, axis=1)
    ok = inside & (cov[:, -2:].min(axis=1) > 0.8 - slack) & (np.abs(cov[:, :2]).max(axis=1) < 0.2 + slack)
    if outside_chroma:
        ok &= other_chroma(prof[:, :2].mean(axis=1), c_in)
    ok &= np.all((cov > -0.3 - slack[:, None]) & (cov < 1.3 + slack[:, None]), axis=1)
    if blocked is not None:
        xi = np.clip(np.round(xy[..., 0]).astype(int), 0, w - 1)
        yi = np.clip(np.round(xy[..., 1]).astype(int), 0, h - 1)
        ok &= ~np.any(blocked[yi, xi], axis=1)
    if ok.sum() < max(5, 0.3 * len(s)):
        return None
    integ = 0.25 * ((cov[:, 1:] + cov[:, :-1]).sum(axis=1))                # ∫ cov dt, dt = 0.5
    te = R - integ                                                        # inward offset of the edge
    # second pass: the background just outside the edge (a shadow or another surface further out
    # must not count), the coverage integrated from there inwards
    t2 = np.arange(0.0, R + _SIDE_OUT_PX + 1e-9, 0.25)
    xy2 = base[:, None, :] - (te[:, None] - _SIDE_OUT_PX + t2[None, :])[..., None] * n
    prof2 = cv2.remap(patch.rgb, np.ascontiguousarray(xy2[..., 0], np.float32),
                      np.ascontiguousarray(xy2[..., 1], np.float32), cv2.INTER_LINEAR,
                      borderMode=cv2.BORDER_REPLICATE).astype(float)
    bg2 = prof2[:, :3].mean(axis=1)
    cov2, _r2, gain2 = mix_coverage(prof2, np.broadcast_to(bg2[:, None, :], prof2.shape), c_in, shaded)
    ok &= np.abs(cov2[:, :3]).max(axis=1) < 0.1 + slack
    if outside_chroma:
        ok &= other_chroma(bg2, c_in)
    ok &= np.all((xy2[..., 0] >= 0) & (xy2[..., 0] <= w - 1) & (xy2[..., 1] >= 0) & (xy2[..., 1] <= h - 1), axis=1)
    te = te - _SIDE_OUT_PX + (t2[-1] - 0.125 * (cov2[:, 1:] + cov2[:, :-1]).sum(axis=1))
    pts = base - te[:, None] * n
    fit = tls_line(pts[ok])
    if fit is None:
        return None
    nn, c, rms, _used, _m, _stt = fit
    if nn @ n < 0:
        nn, c = -nn, -c
    return nn, c, rms, pts[ok]


def strip_width(patch: Patch, n, c, p0, p1, c_in, depth: float = 6.0, trim: float = 0.15,
                 blocked: np.ndarray | None = None) -> float:
    """Width (px, along −n) of a band of different brightness just inside the side n·x = c (e.g. a
    lit top face above a shaded front face), 0 when there is none or it is not resolved: a
    blurred two-step brightness model fitted to the object's brightness (its colour's component
    along the object's chromaticity, after the background is removed) across the side."""
    from scipy.optimize import least_squares
    d = np.array([-n[1], n[0]])
    L = float(np.linalg.norm(p1 - p0))
    s0 = float((p0 - c * n) @ d)
    s1 = float((p1 - c * n) @ d)
    lo, hi = min(s0, s1), max(s0, s1)
    s = np.arange(lo + trim * L, hi - trim * L, 1.0)
    if len(s) < 5:
        return 0.0
    base = c * n + s[:, None] * d
    t = np.arange(-2.5, depth + 1e-9, 0.25)
    h, w = patch.mask.shape
    xy = base[:, None, :] - t[None, :, None] * n
    keep = np.all((xy[..., 0] >= 0) & (xy[..., 0] <= w - 1) & (xy[..., 1] >= 0) & (xy[..., 1] <= h - 1), axis=1)
    if blocked is not None:
        xi = np.clip(np.round(xy[..., 0]).astype(int), 0, w - 1)
        yi = np.clip(np.round(xy[..., 1]).astype(int), 0, h - 1)
        keep &= ~np.any(blocked[yi, xi], axis=1)
    if keep.sum() < 5:
        return 0.0
    base = base[keep]
    prof = _profiles(patch, base, -n, t)
    c_out = np.broadcast_to(prof[:, :3].mean(axis=1)[:, None, :], prof.shape)
    a = c_in / max(float(np.linalg.norm(c_in)), 1e-9)
    ao = c_out @ a
    oo = np.maximum(np.einsum("...c,...c->...", c_out, c_out), 1e-9)
    det = np.maximum(oo - ao * ao, 1e-9)
    gamma = (np.einsum("...c,...c->...", prof, c_out) - ao * (prof @ a)) / det
    alpha = (prof @ a - gamma * ao).mean(axis=0)          # brightness × coverage, averaged along the side
    cov = (1.0 - gamma).mean(axis=0)                      # coverage, whatever the brightness
    if not (np.all(np.isfinite(alpha)) and np.all(np.isfinite(cov))):
        return 0.0
    from scipy.special import ndtr
    # the silhouette's blur and position from the coverage, then the band from the brightness
    try:
        r1 = least_squares(lambda th: ndtr((t - th[0]) / th[1]) - cov, [0.0, 0.5],
                           bounds=([-1.5, 0.15], [1.5, 2.0]))
    except ValueError:
        return 0.0
    d0, sg = r1.x
    C1 = ndtr((t - d0) / sg)

    def model(th):
        ab, ad, wd = th
        C2 = ndtr((t - d0 - wd) / sg)
        return ab * (C1 - C2) + ad * C2

    inner = float(np.median(alpha[t > depth - 2.0]))
    best = None
    for w0 in np.array([0.5, 1.5, 3.0]) * (depth / 6.0):
        try:
            r = least_squares(lambda th: model(th) - alpha, [float(alpha.max()), inner, float(w0)],
                              bounds=([0.0, 0.0, 0.0], [1e4, 1e4, depth - 1.0]))
        except ValueError:
            continue
        if best is None or r.cost < best.cost:
            best = r
    if best is None:
        return 0.0
    ab, ad, wd = best.x
    if abs(ab - ad) < 0.15 * max(ab, ad) or wd < 0.2:
        return 0.0
    return float(wd)
