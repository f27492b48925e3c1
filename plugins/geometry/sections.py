"""Chords across an object from coverage: perpendicular cross-sections, and sections along whole
pixel rows (an aliased image's edges follow the pixel grid). Chord length and middle locate both
flanks at once and stay exact under a symmetric blur."""
from __future__ import annotations

import math

import cv2
import numpy as np

from .coverage import image_noise, mix_coverage
from .masks import Patch
from .wedge import WedgeConfig


# cross-section sanity limits
_AWAY_FRAC, _AWAY_COVERAGE = 0.5, 0.15   # beyond max(1.5, 0.5·R) px outside the edges coverage must be < 0.15
_END_DIFF_MIN, _END_DIFF_FRAC = 10.0, 0.1  # both ends' colours within max(10, 0.1 × contrast)


def coverage_sections(patch: Patch, Q: np.ndarray, p: np.ndarray, lo: np.ndarray, hi: np.ndarray,
                       c_in: np.ndarray, cfg: WedgeConfig, blocked: np.ndarray | None, noise: float | None = None):
    """Width and middle of the object along parallel cross-sections: (width, mid, ok) per section.

    Section k runs through Q[k] along p; the object is expected between offsets lo[k] and hi[k]
    and the section is sampled from lo − R to hi + R (R = `edge_window_px`). Colours are turned
    into coverage by projecting them onto (inside − outside), the outside colour interpolated
    between the section's two ends. The coverage integral is the chord length and its first
    moment the chord's middle; along straight flanks both are linear in the section position, so
    a symmetric blur leaves them exact and the chord ends middle ± width/2 lie on the flanks, even
    where the object is narrower than the blur. A uniform error in the inside colour only scales
    the widths, which does not move the point where they reach zero. Sections that cross anything
    the two colours do not explain, leave the crop, touch a blocked pixel, or see coverage beyond
    blur beyond the measured edges are marked not ok. (`noise`: image_noise(patch.rgb), when known.)"""
    R = cfg.edge_window_px
    length = hi - lo + 2 * R
    K = int(math.ceil(length.max() / 0.5)) + 1
    frac = np.linspace(0.0, 1.0, K)
    t = (lo - R)[:, None] + length[:, None] * frac[None, :]
    xs, ys = Q[:, :1] + t * p[0], Q[:, 1:] + t * p[1]     # the sample points (S, K)
    h, w = patch.mask.shape
    ok = np.all((xs >= 0) & (xs <= w - 1) & (ys >= 0) & (ys <= h - 1), axis=1)
    if blocked is not None:
        xi = np.clip(np.round(xs).astype(int), 0, w - 1)
        yi = np.clip(np.round(ys).astype(int), 0, h - 1)
        ok &= ~np.any(blocked[yi, xi] > 0, axis=1)
    prof = cv2.remap(patch.rgb, xs.astype(np.float32), ys.astype(np.float32), cv2.INTER_LINEAR,
                     borderMode=cv2.BORDER_REPLICATE).astype(float)          # (S, K, 3)
    cL, cR = (prof[:, 0] + prof[:, 1]) / 2, (prof[:, -2] + prof[:, -1]) / 2
    # outside colour cL + (cR − cL)·frac, built on (S, K·3) rows: broadcasting over the colour
    # axis alone is slow
    S = len(prof)
    c_out = (np.tile(cL, K) + np.tile(cR - cL, K) * np.repeat(frac, 3)).reshape(S, K, 3)
    d = (np.tile(c_in, K) - c_out.reshape(S, -1)).reshape(S, K, 3)
    contrast = np.sqrt(np.einsum("skc,skc->sk", d, d))
    # ~4σ of the pixel noise, so tests scale with it
    noise = 4.0 * (image_noise(patch.rgb) if noise is None else noise)
    cov, resid, gain = mix_coverage(prof, c_out, c_in, cfg.shaded)
    ok &= contrast.min(axis=1) >= cfg.min_contrast
    # both ends must see the same background: a section whose one end lies in, e.g., a shadow
    # would get a wrong background model across the object and a biased width
    ok &= np.linalg.norm(cL - cR, axis=1) <= np.maximum(max(_END_DIFF_MIN, noise),
                                                         _END_DIFF_FRAC * contrast.mean(axis=1))
    ok &= np.all(resid <= np.maximum(max(20.0, 1.5 * noise), 0.5 * contrast), axis=1)
    slack = noise * gain
    ok &= np.all((cov >= -0.3 - slack) & (cov <= 1.3 + slack), axis=1)
    dt = length / (K - 1)
    width = dt * (cov.sum(axis=1) - 0.5 * (cov[:, 0] + cov[:, -1]))
    mom = dt * ((cov * t).sum(axis=1) - 0.5 * (cov[:, 0] * t[:, 0] + cov[:, -1] * t[:, -1]))
    ok &= width > 0.5
    mid = np.where(ok, mom / np.where(ok, width, 1.0), 0.0)
    # beyond the measured edges (plus the blur, which the window is sized for) nothing may remain:
    # catches e.g. a shadow running alongside the object, which the colour model cannot tell apart
    margin = max(1.5, _AWAY_FRAC * R)
    away = np.abs(t - mid[:, None]) - 0.5 * width[:, None] > margin
    ok &= ~np.any(away & (np.abs(cov) > np.maximum(_AWAY_COVERAGE, slack)), axis=1)
    return width, mid, ok


MIN_SECTION_WIDTH = 0.3     # px; thinner chords carry no edge positions
BEYOND_TIP_ROWS = 12        # rows sampled beyond the mask's tip (a faint tip is longer than its mask)


def _mix3(prof: np.ndarray, c_left: np.ndarray, c_right: np.ndarray, c_in: np.ndarray):
    """colour = α·ĉ + γL·left + γR·right per sample (S, K, 3), the backgrounds per row (S, 3):
    (coverage 1 − γL − γR, γL, γR, noise gain, well-conditioned per row)."""
    a = c_in / max(float(np.linalg.norm(c_in)), 1e-9)
    B = np.stack([np.broadcast_to(a, c_left.shape), c_left, c_right], axis=2)     # (S, 3, 3) columns
    nrm = np.linalg.norm(B, axis=1, keepdims=True)
    sv = np.linalg.svd(B / np.maximum(nrm, 1e-9), compute_uv=False)
    good = sv[:, -1] >= 0.05 * sv[:, 0]
    Bs = np.where(good[:, None, None], B, np.eye(3)[None])
    Binv = np.linalg.inv(Bs)                                                      # (S, 3, 3)
    coef = np.einsum("sij,skj->ski", Binv, prof)
    gain = np.linalg.norm(Binv[:, 1] + Binv[:, 2], axis=1)
    return 1.0 - coef[..., 1] - coef[..., 2], coef[..., 1], coef[..., 2], gain, good


def grid_sections(rgb: np.ndarray, rows: np.ndarray, lo: np.ndarray, hi: np.ndarray, c_in: np.ndarray,
                  cfg: WedgeConfig, blocked: np.ndarray | None = None, noise: float | None = None):
    """Chord length W, chord middle M (column units) and ok of the object along whole pixel rows.

    Row k is sampled at its pixel centres from column lo[k] − R to hi[k] + R (R = edge_window_px)
    and its colours turned into coverage: against one background interpolated between the row's
    two ends (`mix_coverage`), or, where the two ends differ (the object in front of an edge of
    the scene), against both (`_mix3`: each pixel a mix of the object and the two backgrounds).
    Sums over pixel centres make W and M exact for area-sampled (anti-aliased) images and equal to
    the pixel count and centre for point-sampled (aliased) ones, whose edges then lie on the
    half-pixel staircase `_edge_line` models. Rows whose ends are not plain background, that leave
    the crop, touch a blocked pixel, hold colours the model does not explain or coverage beyond
    the chord are not ok. (`noise`: image_noise(rgb), when known.)"""
    H, Wd = rgb.shape[:2]
    R = cfg.edge_window_px
    c0 = np.floor(lo - R).astype(int)
    c1 = np.ceil(hi + R).astype(int)
    n = np.maximum(c1 - c0 + 1, 4)
    c1 = c0 + n - 1
    S, K = len(rows), int(n.max())
    kk = np.arange(K)
    valid = kk[None, :] < n[:, None]
    cols = c0[:, None] + np.minimum(kk[None, :], (n - 1)[:, None])
    ok = (c0 >= 0) & (c1 <= Wd - 1) & (rows >= 0) & (rows <= H - 1)
    ri = np.clip(rows, 0, H - 1)
    ci = np.clip(cols, 0, Wd - 1)
    prof = rgb[ri[:, None], ci].astype(float)                                     # (S, K, 3)
    if blocked is not None:
        ok &= ~np.any((blocked[ri[:, None], ci] > 0) & valid, axis=1)
    sr = np.arange(S)
    cL = prof[:, :2].mean(axis=1)
    cR = prof[sr[:, None], np.stack([n - 2, n - 1], axis=1)].mean(axis=1)
    noise = 4.0 * (image_noise(rgb) if noise is None else noise)
    end_tol = max(_END_DIFF_MIN, noise)
    ok &= np.linalg.norm(prof[:, 0] - prof[:, 1], axis=1) <= end_tol
    ok &= np.linalg.norm(prof[sr, n - 1] - prof[sr, n - 2], axis=1) <= end_tol
    frac = np.minimum(kk[None, :], (n - 1)[:, None]) / (n - 1)[:, None]
    c_out = (np.tile(cL, K) + np.tile(cR - cL, K) * np.repeat(frac, 3, axis=1)).reshape(S, K, 3)
    cov, resid, gain = mix_coverage(prof, c_out, c_in, cfg.shaded)
    contrast = np.minimum(np.linalg.norm(c_in - cL, axis=1), np.linalg.norm(c_in - cR, axis=1))
    ends_differ = np.linalg.norm(cL - cR, axis=1) > np.maximum(end_tol, _END_DIFF_FRAC * contrast)
    three = np.zeros(S, bool)
    gL = gR = None
    if cfg.shaded and ends_differ.any():
        # only the rows whose ends differ use the three-colour model (it is per row)
        k = np.flatnonzero(ends_differ)
        c3, l3, r3, g3, good = _mix3(prof[k], cL[k], cR[k], c_in)
        three[k] = good
        cov3, gL, gR, gain3 = np.zeros(cov.shape), np.zeros(cov.shape), np.zeros(cov.shape), np.zeros(S)
        cov3[k], gL[k], gR[k], gain3[k] = c3, l3, r3, g3
        cov = np.where(three[:, None], cov3, cov)
        resid = np.where(three[:, None], 0.0, resid)
        gain = np.where(three[:, None], gain3[:, None], gain)
    ok &= ~ends_differ | three
    ok &= contrast >= cfg.min_contrast
    ok &= np.all((resid <= np.maximum(max(20.0, 1.5 * noise), 0.5 * contrast)[:, None]) | ~valid, axis=1)
    slack = noise * gain
    ok &= np.all(((cov >= -0.3 - slack) & (cov <= 1.3 + slack)) | ~valid, axis=1)
    cv = np.where(valid, cov, 0.0)
    W = cv.sum(axis=1)
    centre = 0.5 * (lo + hi)
    M = np.where(W > 1e-3, (cv * cols).sum(axis=1) / np.where(W > 1e-3, W, 1.0), centre)
    margin = max(1.5, _AWAY_FRAC * R)
    away = (np.abs(cols - M[:, None]) - 0.5 * W[:, None] > margin) & valid
    tol = np.maximum(_AWAY_COVERAGE, slack)
    ok &= ~np.any(away & (np.abs(cov) > tol), axis=1)
    if gL is not None:   # each background only on its own side of the object
        left = away & (cols < M[:, None])
        right = away & (cols > M[:, None])
        bad = (left & (np.abs(gR) > tol)) | (right & (np.abs(gL) > tol))
        ok &= ~(three & np.any(bad, axis=1))
    return W, M, ok
