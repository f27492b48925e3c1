"""Coverage — the fraction of a pixel an object covers — from the colours. Colours mix linearly
under blur and anti-aliasing, so coverage makes centroids, edges and chords sub-pixel accurate
whatever the HSV thresholds cut through an edge."""
from __future__ import annotations

import math

import cv2
import numpy as np

from .masks import Patch


def soft_weights(patch: Patch, band_px: int = 2, min_contrast: float = 12.0) -> np.ndarray:
    """Per-pixel coverage of the patch: 1 inside, the colour-interpolated fraction in a band of
    `band_px` around the mask boundary, 0 outside. Makes moments sub-pixel accurate whatever the
    HSV thresholds cut through the anti-aliased edge. Falls back to the binary mask when the
    inside and outside colours are too alike."""
    m = patch.mask
    k = np.ones((3, 3), np.uint8)
    inner = cv2.erode(m, k, iterations=band_px)
    grown = cv2.dilate(m, k, iterations=band_px)
    ring = cv2.dilate(m, k, iterations=band_px + 2) & (1 - grown)
    if inner.sum() < 3 or ring.sum() < 3:
        return m.astype(np.float32)
    band = (grown > 0) & (inner == 0)
    yb, xb = np.nonzero(band)
    c_in = _planar_colour(patch.rgb, inner > 0, xb, yb)
    c_out = _planar_colour(patch.rgb, ring > 0, xb, yb)
    d = c_in - c_out
    dd = np.einsum("ij,ij->i", d, d)
    if np.median(dd) < min_contrast ** 2:
        return m.astype(np.float32)
    w = inner.astype(np.float32)
    w[yb, xb] = np.clip(np.einsum("ij,ij->i", patch.rgb[yb, xb] - c_out, d) / np.maximum(dd, 1e-9), 0.0, 1.0)
    return w


def _planar_colour(rgb: np.ndarray, where: np.ndarray, xq: np.ndarray, yq: np.ndarray) -> np.ndarray:
    """Colour of the `where` pixels as a plane c(x, y) (lighting gradients), fitted with one round
    of trimming, evaluated at (xq, yq)."""
    ys, xs = np.nonzero(where)
    col = rgb[ys, xs]
    if len(xs) < 12:
        return np.broadcast_to(np.median(col, axis=0), (len(xq), 3))
    cx, cy = xs.mean(), ys.mean()
    X = np.column_stack([np.ones(len(xs)), xs - cx, ys - cy])
    sel = np.ones(len(xs), bool)
    for _ in range(2):
        coef, *_ = np.linalg.lstsq(X[sel], col[sel], rcond=None)
        res = np.linalg.norm(col - X @ coef, axis=1)
        new = res <= 3.0 * max(float(np.median(res)), 1.0)
        if new.sum() < 12:
            break
        sel = new
    return np.column_stack([np.ones(len(xq)), xq - cx, yq - cy]) @ coef


def interior_colour(patch: Patch) -> np.ndarray:
    k = np.ones((3, 3), np.uint8)
    for it in (2, 1, 0):
        core = cv2.erode(patch.mask, k, iterations=it) if it else patch.mask
        if core.sum() >= 10 or it == 0:
            return median_colour(patch.rgb, core > 0)
    return median_colour(patch.rgb, patch.mask > 0)  # pragma: no cover


def _whole_levels(rgb: np.ndarray) -> np.ndarray | None:
    """rgb as uint8 (C order) when it is a float image of whole levels 0–255 (a Patch's colours:
    a uint8 image as float), else None."""
    if rgb.dtype.kind != "f":
        return None
    with np.errstate(invalid="ignore"):
        u = rgb.astype(np.uint8, order="C")
    return u if np.array_equal(u, rgb) else None


def _hist_median(hist: np.ndarray, n: int) -> float:
    """Median (mean of the two middle values, as np.median) of n whole levels from their histogram."""
    cum = np.cumsum(hist.astype(np.int64))
    return 0.5 * float(np.searchsorted(cum, (n - 1) // 2, side="right") + np.searchsorted(cum, n // 2, side="right"))


def median_colour(rgb: np.ndarray, where: np.ndarray) -> np.ndarray:
    """np.median(rgb[where], axis=0) of an (H, W, 3) image, the same values: for whole levels (a
    Patch's colours) from per-channel histograms, without the copy and the sort (which take a few
    hundred µs on a large patch, every frame)."""
    u = _whole_levels(rgb) if rgb.ndim == 3 else None
    m = np.ascontiguousarray(where, dtype=np.uint8)
    n = cv2.countNonZero(m) if u is not None else 0
    if n == 0:
        return np.median(rgb[where], axis=0)
    return np.array([_hist_median(cv2.calcHist([u], [ch], m, [256], [0, 256]).ravel(), n)
                     for ch in range(rgb.shape[2])], dtype=rgb.dtype)


def image_noise(rgb: np.ndarray) -> float:
    """Robust per-channel pixel-noise σ of an image (from horizontal neighbour differences, so
    edges, a minority, do not count). For whole levels (a Patch's colours) the median comes from a
    histogram of the differences — the same value, without the sort."""
    if rgb.shape[1] < 2:
        return 0.0
    u = _whole_levels(rgb)
    if u is None:
        d = np.abs(np.diff(rgb, axis=1))
        return float(1.4826 * np.median(d) / math.sqrt(2.0))
    d = cv2.absdiff(u[:, 1:], u[:, :-1])
    hist = cv2.calcHist([d.reshape(d.shape[0], -1)], [0], None, [256], [0, 256]).ravel()
    med = rgb.dtype.type(_hist_median(hist, d.size))
    return float(1.4826 * med / math.sqrt(2.0))


_MIN_CHROMA_SIN = 0.15   # shaded model only where object and background colours differ in hue/saturation


def mix_coverage(prof: np.ndarray, c_out: np.ndarray, c_in: np.ndarray, shaded: bool,
                 with_resid: bool = True):
    """Coverage of the object in colours `prof` (..., 3) seen against background `c_out` (same
    shape, or broadcastable to it: with one background per profile, (S, 1, 3), its terms are
    computed once per profile): (coverage, residual, gain), gain = coverage change per unit of
    colour noise (shaped like c_out without its last axis); residual None unless `with_resid`
    (it costs about as much as the rest).

    Flat model: coverage = projection of (colour − outside) onto (inside − outside). Shaded model
    (a lit 3-D object: one chromaticity, any brightness; colours mix linearly): colour = α·ĉ +
    γ·outside with ĉ the object's unit colour direction, coverage = 1 − γ whatever the brightness
    α — exact under blur and anti-aliasing even across a shading gradient. Where ĉ and the
    outside colour are nearly parallel (sin < 0.15, e.g. a shadow on its own surface) the flat
    model is used."""
    if shaded:
        a = c_in / max(float(np.linalg.norm(c_in)), 1e-9)
        ao = c_out @ a
        oo = np.maximum(np.einsum("...c,...c->...", c_out, c_out), 1e-9)
        det = oo - ao * ao
        sin = np.sqrt(np.maximum(det, 0.0) / oo)
        use = sin >= _MIN_CHROMA_SIN
        if prof.ndim == 3 and c_out.shape[1:] == (1, 3):
            # one background per profile: the same products as matrix products (3× faster)
            ap = (prof.reshape(-1, 3) @ a).reshape(prof.shape[:2])
            op = (prof @ c_out.transpose(0, 2, 1))[..., 0]
        else:
            ap = prof @ a
            op = np.einsum("...c,...c->...", prof, c_out)
        gamma = (op - ao * ap) / np.where(use, det, 1.0)
        gain_s = 1.0 / (np.sqrt(oo) * np.maximum(sin, 1e-3))
        res_s = None
        if with_resid:
            alpha = ap - gamma * ao
            res_s = np.linalg.norm(prof - alpha[..., None] * a - gamma[..., None] * c_out, axis=-1)
        if use.all():                   # the usual case: the flat model is not needed
            return 1.0 - gamma, res_s, gain_s
    d = c_in - c_out
    dd = np.maximum(np.einsum("...c,...c->...", d, d), 1e-9)
    diff = prof - c_out
    cov = np.einsum("...c,...c->...", diff, d) / dd
    resid = np.linalg.norm(diff - cov[..., None] * d, axis=-1) if with_resid else None
    gain = 1.0 / np.sqrt(dd)
    if not shaded:
        return cov, resid, gain
    return (np.where(use, 1.0 - gamma, cov), np.where(use, res_s, resid) if with_resid else None,
            np.where(use, gain_s, gain))


def other_chroma(colours: np.ndarray, c_in: np.ndarray) -> np.ndarray:
    """Per colour (..., 3): is its chromaticity apart from the object's (c_in), i.e. not the
    object itself at another brightness (same test as the shaded model of `mix_coverage`)?"""
    a = c_in / max(float(np.linalg.norm(c_in)), 1e-9)
    oo = np.maximum(np.einsum("...c,...c->...", colours, colours), 1e-9)
    ao = colours @ a
    return np.sqrt(np.maximum(oo - ao * ao, 0.0) / oo) >= _MIN_CHROMA_SIN
