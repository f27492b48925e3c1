"""Segmentation and sub-pixel geometry of the EXP-2 screwdriving detectors (`vision_screw`).

Conventions as in `vision_core`: RGB uint8 images, OpenCV HSV (H 0–179), points (u, v) with
(0, 0) the centre of the top-left pixel.

The renderer samples each pixel at its centre (no anti-aliasing), so an edge is a staircase and
a single pixel says only on which side of the edge its centre lies. Sub-pixel accuracy therefore
comes from fitting a *model of the whole silhouette* to many pixels at once:

- screwdriver (`fit_screwdriver`): the blue band seeds the axis; chord midpoints of the shaft and
  band along whole pixel rows (or columns) over the full visible length give the axis line by a
  robust least-squares fit, the chords near the tip its width; the tip is then the blunt end of a
  frustum-shaped taper on that axis — the (end position, flank slope) pairs whose silhouette
  classifies every pixel centre near the tip as the image does, averaged (`_fit_tip`).
- screw (`fit_screw`): a parametric silhouette of a round head (cylinder under an oblate dome) on a
  cylindrical shank, seen under weak perspective — head point (2), image axis angle, scale
  (px/mm), view foreshortening q = |cos ψ| (ψ = angle between screw axis and line of sight), the
  shank point's offset along the axis, and the shear and foreshortening of the ellipse where the
  shank meets the platform (weak priors towards an upright screw's; the exposed length softly
  bounded) — fitted by robust least squares to the silhouette's boundary (midpoints between
  inside and outside pixels; boundaries against the screwdriver, which may pass in front, are left
  out) from three starting foreshortenings, then refined on the pixel centres near the outline
  (`_refine_on_pixels`). The head point is the top of the dome, the shank point the centre of the
  ellipse where the shank meets the platform.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np
from scipy.optimize import least_squares

# -- colour classes --------------------------------------------------------------------------------


def hsv_box(hsv: np.ndarray, low, high) -> np.ndarray:
    """Boolean mask of the pixels inside the HSV box [low, high] (inclusive)."""
    return cv2.inRange(hsv, np.array(low, np.uint8), np.array(high, np.uint8)) > 0


def grey_mask(rgb: np.ndarray, max_chroma: float, max_value: float, min_value: float = 0.0) -> np.ndarray:
    """Boolean mask of near-neutral pixels: chroma (max − min of R, G, B, in levels — unlike HSV
    saturation it does not blow up on dark pixels) ≤ max_chroma and brightness in [min, max]."""
    r, g, b = cv2.split(rgb)
    hi = cv2.max(cv2.max(r, g), b)
    chroma = cv2.subtract(hi, cv2.min(cv2.min(r, g), b))
    return (chroma <= max_chroma) & (hi <= max_value) & (hi >= min_value)


def components(mask: np.ndarray, min_area: int = 1) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(labels, stats rows [label, x, y, w, h, area], centroids (u, v)) of 8-connected patches
    with area ≥ min_area, largest first."""
    n, labels, stats, cents = cv2.connectedComponentsWithStats(mask.astype(np.uint8), connectivity=8)
    rows = np.column_stack([np.arange(n), stats[:, :5]])[1:]
    cents = cents[1:]
    keep = rows[:, 5] >= min_area
    rows, cents = rows[keep], cents[keep]
    order = np.argsort(-rows[:, 5], kind="stable")
    return labels, rows[order], cents[order]


# -- sections along a line ---------------------------------------------------------------------------


@dataclass
class Sections:
    """Chords of a mask along whole pixel rows (or columns) crossing a line p0 + s·a.

    `s`: axial coordinate of each row's crossing with the line; `found`: the mask holds a pixel at
    (or next to) the crossing; `mid`: chord middles (u, v); `chord`: chord pixel counts; `band`:
    the chord holds marker-band pixels; `open`: the chord ran into the search limit or the image
    border (its ends are not the object's)."""

    s: np.ndarray
    found: np.ndarray
    mid: np.ndarray
    chord: np.ndarray
    band: np.ndarray
    open: np.ndarray
    by_rows: bool

    def take(self, keep: np.ndarray) -> "Sections":
        return Sections(self.s[keep], self.found[keep], self.mid[keep], self.chord[keep], self.band[keep],
                        self.open[keep], self.by_rows)


def sections(mask: np.ndarray, band: np.ndarray, p0, a, s_lo: float, s_hi: float, half_search: int) -> Sections:
    """Chords of `mask` along the pixel rows (axis nearer the columns) or columns crossed by the
    line p0 + s·a for s in [s_lo, s_hi], ordered by s."""
    p0, a = np.asarray(p0, float), np.asarray(a, float)
    by_rows = abs(a[1]) >= abs(a[0])
    if by_rows:
        m, bd, x0, y0, ax, ay = mask, band, p0[0], p0[1], a[0], a[1]
    else:
        m, bd, x0, y0, ax, ay = mask.T, band.T, p0[1], p0[0], a[1], a[0]
    H, W = m.shape
    ya, yb = sorted((y0 + s_lo * ay, y0 + s_hi * ay))
    ys = np.arange(max(0, math.ceil(ya)), min(H - 1, math.floor(yb)) + 1)
    s = (ys - y0) / ay
    xs = x0 + s * ax
    j0 = np.rint(xs).astype(int)
    n, L = len(ys), 2 * half_search + 1
    cols = j0[:, None] + np.arange(-half_search, half_search + 1)[None, :]
    inside = (cols >= 0) & (cols < W)
    cc = np.clip(cols, 0, W - 1)
    win = m[ys[:, None], cc] & inside
    bwin = bd[ys[:, None], cc] & inside
    idx = np.arange(L)[None, :]
    k0 = half_search
    start = np.full(n, -1)
    for k in (k0 + 1, k0 - 1, k0):                   # the crossing pixel first, then its neighbours
        start = np.where(win[:, k], k, start)
    found = start >= 0
    st = np.maximum(start, 0)[:, None]
    holes = ~win
    left = np.where(holes & (idx < st), idx, -1).max(axis=1)
    right = np.where(holes & (idx > st), idx, L).min(axis=1)
    first, last = left + 1, right - 1
    # open: the run reached the window's end or the image border (its ends are not the object's)
    opened = (left < 0) | (right >= L) | ~inside[np.arange(n), np.clip(first, 0, L - 1)] | \
        ~inside[np.arange(n), np.clip(last, 0, L - 1)]
    csum = np.concatenate([np.zeros((n, 1), int), np.cumsum(bwin, axis=1)], axis=1)
    in_band = (csum[np.arange(n), np.clip(last + 1, 0, L)] - csum[np.arange(n), np.clip(first, 0, L)]) > 0
    c = (j0 - half_search) + 0.5 * (first + last)
    mid = np.column_stack([c, ys.astype(float)])
    chord = (last - first + 1).astype(float)
    mid[~found] = np.nan
    chord[~found] = 0.0
    in_band &= found
    opened &= found
    if not by_rows:
        mid = mid[:, ::-1].copy()
    order = np.argsort(s)
    return Sections(s[order], found[order], mid[order], chord[order], in_band[order], opened[order], by_rows)


def _run_end(sec: Sections, max_gap: int = 1) -> tuple[int, bool]:
    """Index of the last found section of the run starting at index 0 (gaps of ≤ max_gap
    sections bridged), and whether the run reaches the end of the sections (image border)."""
    last, gap = -1, 0
    for i, f in enumerate(sec.found):
        if f:
            last, gap = i, 0
        else:
            gap += 1
            if gap > max_gap:
                return last, False
    return last, True


def _robust_line(pts: np.ndarray, by_rows: bool, min_points: int, tol_px: float = 0.6,
                 iterations: int = 4) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """Line through chord middles: lateral coordinate = α + β·(row or column), least squares with
    outlier rejection. Returns (point on line, unit direction, inlier mask) or None."""
    if by_rows:
        x, y = pts[:, 0], pts[:, 1]
    else:
        x, y = pts[:, 1], pts[:, 0]
    keep = np.ones(len(x), bool)
    coef = None
    for _ in range(iterations):
        if keep.sum() < min_points:
            return None
        coef = np.polyfit(y[keep], x[keep], 1)
        res = x - np.polyval(coef, y)
        mad = 1.4826 * np.median(np.abs(res[keep] - np.median(res[keep])))
        new = np.abs(res) <= max(tol_px, 3.0 * mad)
        if np.array_equal(new, keep):
            break
        keep = new
    if keep.sum() < min_points:
        return None
    beta, alpha = coef
    ym = float(np.mean(y[keep]))
    if by_rows:
        p, d = np.array([alpha + beta * ym, ym]), np.array([beta, 1.0])
    else:
        p, d = np.array([ym, alpha + beta * ym]), np.array([1.0, beta])
    return p, d / np.linalg.norm(d), keep


# -- the screwdriver -----------------------------------------------------------------------------------


@dataclass
class ToolConfig:
    band_hsv: tuple
    grey_max_chroma: float
    grey_max_value: float
    min_band_area_px: int
    tip_side: str                      # auto | down | up
    band_from_tip_mm: tuple[float, float]
    shaft_radius_mm: float
    tip_length_mm: float
    tip_point_radius_mm: float
    tip_distance_tolerance: float
    taper_slope_tolerance: float | None
    min_sections: int
    max_tip_std_px: float

    @property
    def tip_band_lengths(self) -> tuple[float, float]:
        """Range of the shaft length from the band to the tip, in band lengths."""
        lo, hi = self.band_from_tip_mm
        nominal = lo / (hi - lo)
        return nominal * (1 - self.tip_distance_tolerance), nominal * (1 + self.tip_distance_tolerance)


@dataclass
class ToolFit:
    """The screwdriver in one image. `axis_point` + s·`tip_dir` is the fitted axis (s grows towards
    the tip); `band_ends` are the band's (tip-side, far) ends on it; `tip` is None when not found
    (`tip_reason` says why)."""

    axis_point: np.ndarray
    tip_dir: np.ndarray
    band_ends: np.ndarray
    half_width_px: float
    axis_rms_px: float
    n_sections: int
    tip_side_rule: str
    tip: np.ndarray | None = None
    tip_std_px: float = math.inf
    tip_reason: str = ""

    @property
    def angle(self) -> float:
        """Image angle of the axis from the tip side to the far side (atan2(dv, du), radians)."""
        return float(math.atan2(-self.tip_dir[1], -self.tip_dir[0]))


def _proj(pts: np.ndarray, p0: np.ndarray, a: np.ndarray) -> np.ndarray:
    return (pts - p0) @ a


def fit_screwdriver(rgb: np.ndarray, cfg: ToolConfig, hsv: np.ndarray | None = None) -> ToolFit | str:
    """Axis, band ends and tip of the screwdriver, or the reason it is not in the image."""
    hsv = cv2.cvtColor(rgb, cv2.COLOR_RGB2HSV) if hsv is None else hsv
    H, W = rgb.shape[:2]
    band = hsv_box(hsv, *cfg.band_hsv)
    labels, stats, _ = components(band)
    if len(stats) == 0:
        return f"no marker-band pixels (HSV {tuple(cfg.band_hsv[0])}–{tuple(cfg.band_hsv[1])}) in the image"
    if stats[0, 5] < cfg.min_band_area_px:
        return f"largest marker-band patch has {int(stats[0, 5])} px < min_band_area_px={cfg.min_band_area_px}"
    band_main = labels == stats[0, 0]
    vs, us = np.nonzero(band_main)
    pts = np.column_stack([us, vs]).astype(float)
    c = pts.mean(axis=0)
    evals, evecs = np.linalg.eigh(np.cov((pts - c).T))
    if evals[0] <= 0 or evals[1] / evals[0] < 2.0:
        return "marker band is not elongated (seen end-on or mostly hidden)"
    a = evecs[:, 1]
    bx0, by0, bw, bh = (int(v) for v in stats[0, 1:5])
    if bx0 == 0 or by0 == 0 or bx0 + bw >= W or by0 + bh >= H:
        return "marker band touches the image border"
    tool = grey_mask(rgb, cfg.grey_max_chroma, cfg.grey_max_value) | band
    width0 = math.sqrt(12.0 * evals[0])            # a uniform strip's width is sqrt(12) × its std across
    half = int(max(6, math.ceil(3.0 * width0)))     # chord search half-window (px): room for the holder
    # refine the direction from the band's own chords (PCA of a short, wide band is coarse)
    sp = _proj(pts, c, a)
    lo, hi = sp.min(), sp.max()
    sec = sections(band_main, band_main, c, a, lo + 1, hi - 1, half)
    sec = sec.take(sec.found & ~sec.open)
    line = _robust_line(sec.mid, sec.by_rows, max(4, cfg.min_sections // 3))
    if line is not None:
        c, a = line[0], line[1]
    sp = _proj(pts, c, a)
    lo, hi = sp.min(), sp.max()              # pixel centres: the band's image length to ~±0.5 px
    band_len = hi - lo
    if band_len < 4.0:
        return f"marker band only {band_len:.1f} px long"

    # which end is the tip's: the shaft beyond it ends after `tip_band_lengths` band lengths, while
    # on the flange side it runs on into the holder (or out of the image)
    lo_r, hi_r = cfg.tip_band_lengths
    reach = (hi_r + 1.0) * band_len
    runs = {}
    for sign in (1.0, -1.0):
        d = sign * a
        start = hi if sign > 0 else -lo
        s_run = sections(tool, band, c, d, start, start + reach, half)
        s_run = s_run.take(s_run.s >= start)
        end, continues = _run_end(s_run)
        length = (s_run.s[end] - start) if end >= 0 else 0.0
        to_border = continues and _line_exit(c, d, W, H) < start + reach
        runs[sign] = (length / band_len, continues, to_border)

    def tip_like(sign):
        ratio, continues, _ = runs[sign]
        return lo_r <= ratio <= hi_r and not continues

    if cfg.tip_side in ("down", "up"):
        want = 1.0 if cfg.tip_side == "down" else -1.0
        sign = 1.0 if a[1] * want > 0 else -1.0
        rule = cfg.tip_side
    else:
        cands = [s for s in (1.0, -1.0) if tip_like(s)]
        longs = [s for s in (1.0, -1.0) if runs[s][1]]
        if len(cands) == 1:
            sign, rule = cands[0], "shaft end"
        elif len(longs) == 1:
            sign, rule = -longs[0], "flange side"   # the tip's end is hidden or out of view
        elif len(longs) == 2 and runs[1.0][2] != runs[-1.0][2]:
            # both run on: the one that runs on inside the image (past any tip) is the flange side,
            # the one cut off by the image border the tip's
            sign, rule = (1.0 if runs[1.0][2] else -1.0), "flange side"
        else:
            desc = ", ".join(f"{runs[s][0]:.2f} band lengths{' and on' if runs[s][1] else ''}"
                             for s in (1.0, -1.0))
            return ("cannot tell which end of the marker band is the tip's (shaft beyond the two ends: " + desc +
                    f"; expected {lo_r:g}–{hi_r:g} on the tip side and more on the flange side); set tip_side")
    t = sign * a                                                 # towards the tip
    p0 = c
    s_band_tip, s_band_far = (hi, lo) if sign > 0 else (-lo, -hi)   # in the t coordinate
    r_tip, tip_continues, tip_border = runs[sign]
    s_end_rough = s_band_tip + r_tip * band_len

    # axis: chords of shaft + band from the taper to the holder (or the image border)
    best = None
    for _ in range(2):
        s_far_lim = -_line_exit(p0, -t, W, H)
        sec = sections(tool, band, p0, t, s_far_lim, s_end_rough, half)
        sec = sec.take(sec.found & ~sec.open)
        if len(sec.s) < cfg.min_sections:
            return f"only {len(sec.s)} clean sections across the shaft (need {cfg.min_sections})"
        shaft = ~sec.band
        med_band = np.median(sec.chord[sec.band]) if sec.band.any() else np.nan
        med_shaft = np.median(sec.chord[shaft & (sec.s > s_band_tip)]) if np.any(shaft & (sec.s > s_band_tip)) \
            else (np.median(sec.chord[shaft]) if shaft.any() else med_band)
        # stop at the holder: the first section on the far side markedly wider than the band
        wide = (sec.s < s_band_far) & (sec.chord > 1.6 * np.nanmax([med_band, med_shaft]))
        far_stop = sec.s[wide].max() if wide.any() else -np.inf
        ref = np.where(sec.band, med_band, med_shaft)
        taper_margin = 1.6 * med_shaft / _sec_scale(t, sec.by_rows) + 1.5
        ok = (np.abs(sec.chord - ref) <= 1.5) & (sec.s > far_stop + 2.0) & (sec.s < s_end_rough - taper_margin)
        sub = sec.take(ok)
        line = _robust_line(sub.mid, sub.by_rows, cfg.min_sections)
        if line is None:
            return f"too few consistent sections across the shaft for a line fit (need {cfg.min_sections})"
        q, d, keep = line
        if d @ t < 0:
            d = -d
        p0 = q + ((c - q) @ d) * d                  # keep p0 near the band centre
        # re-express the band ends and the rough tip end on the new line
        sp = _proj(pts, p0, d)
        s_band_tip, s_band_far = sp.max(), sp.min()
        s_end_rough = s_band_tip + r_tip * band_len
        t = d
        lat = _lateral(sub.mid[keep], p0, t)
        best = (sub.take(keep), float(np.sqrt(np.mean(lat ** 2))), med_shaft)
    sub, rms, med_shaft = best
    near_tip = ~sub.band & (sub.s > s_band_tip)
    chords = sub.chord[near_tip] if near_tip.sum() >= 3 else sub.chord[~sub.band]
    if len(chords) == 0:
        chords = sub.chord
    half_width = 0.5 * float(np.mean(chords)) / _sec_scale(t, sub.by_rows)
    fit = ToolFit(axis_point=p0, tip_dir=t, band_ends=np.array([p0 + s_band_tip * t, p0 + s_band_far * t]),
                  half_width_px=half_width, axis_rms_px=rms, n_sections=len(sub.s), tip_side_rule=rule)

    # the tip
    if tip_border:
        fit.tip_reason = "the shaft runs out of the image on the tip side"
        return fit
    if tip_continues:
        fit.tip_reason = (f"the shaft runs on more than {hi_r + 1:g} band lengths beyond the band on the tip side "
                          "(tip in front of another grey object?)")
        return fit
    if not lo_r <= r_tip <= hi_r:
        fit.tip_reason = (f"shaft ends {r_tip:.2f} band lengths beyond the band (expected {lo_r:g}–{hi_r:g}): "
                          "tip hidden or cut off")
        return fit
    k_prior = None
    if cfg.taper_slope_tolerance is not None:
        k_prior = _taper_slope(band_len, half_width, cfg)
    tip = _fit_tip(tool, p0, t, s_end_rough, half_width, cfg.tip_point_radius_mm / cfg.shaft_radius_mm,
                   k_prior, cfg.taper_slope_tolerance or 0.0)
    if isinstance(tip, str):
        fit.tip_reason = tip
        return fit
    s_end, std = tip
    # the blunt end's disc (radius r0) is seen as an ellipse reaching r0·|cos ψ| beyond its centre
    L_band = cfg.band_from_tip_mm[1] - cfg.band_from_tip_mm[0]
    sin_psi = min(1.0, band_len / (L_band * half_width / cfg.shaft_radius_mm))
    s_tip = s_end - cfg.tip_point_radius_mm / cfg.shaft_radius_mm * half_width * math.sqrt(1.0 - sin_psi ** 2)
    if std > cfg.max_tip_std_px:
        fit.tip_reason = f"tip uncertain: predicted std {std:.2f} px > max_tip_std_px={cfg.max_tip_std_px:g}"
        return fit
    fit.tip, fit.tip_std_px = p0 + s_tip * t, std
    return fit


def _sec_scale(a: np.ndarray, by_rows: bool) -> float:
    """Chord length along a row (column) of a strip of unit perpendicular width along a: 1/|a_v|."""
    return 1.0 / max(abs(a[1]) if by_rows else abs(a[0]), 1e-6)


def _lateral(pts: np.ndarray, p0: np.ndarray, a: np.ndarray) -> np.ndarray:
    n = np.array([-a[1], a[0]])
    return (pts - p0) @ n


def _line_exit(p0: np.ndarray, d: np.ndarray, W: int, H: int) -> float:
    """Distance from p0 along d to the image border (pixel-centre box)."""
    best = math.inf
    for k, lim in ((0, W - 1), (1, H - 1)):
        if d[k] > 1e-9:
            best = min(best, (lim - p0[k]) / d[k])
        elif d[k] < -1e-9:
            best = min(best, (0 - p0[k]) / d[k])
    return max(best, 0.0)


def _taper_slope(band_len_px: float, half_width_px: float, cfg: ToolConfig) -> float:
    """Image flank slope (half-width per px along the axis) of the tip taper, predicted from the
    band's image length (foreshortened like the taper) and the shaft's half-width w: the frustum's
    flanks run to an apex D = (tip length + r0·tip length/(r − r0)) / band length × the band's
    image length beyond the base centre and touch the base ellipse (semi-axes w, w·|cos ψ|), so
    slope = w / sqrt(D² − (w cos ψ)²), sin ψ = band image length / (band length · w / r)."""
    r, r0, lt = cfg.shaft_radius_mm, cfg.tip_point_radius_mm, cfg.tip_length_mm
    L = cfg.band_from_tip_mm[1] - cfg.band_from_tip_mm[0]
    w = half_width_px
    D = (lt + r0 * lt / (r - r0)) / L * band_len_px
    sin_psi = min(1.0, band_len_px / (L * w / r))
    cos_psi = math.sqrt(1.0 - sin_psi * sin_psi)
    return w / math.sqrt(max(D * D - (w * cos_psi) ** 2, 1e-6))


def _fit_tip(tool: np.ndarray, p0: np.ndarray, t: np.ndarray, s_end: float, half_width: float,
             point_ratio: float, k_prior: float | None = None, k_tol: float = 0.0) -> tuple[float, float] | str:
    """Axial coordinate of the tip on the axis p0 + s·t and its spread.

    Model: a taper symmetric about the axis, ending flat at s_tip with half-width
    point_ratio × half_width (the blunt point), flanks of slope k: pixel centres with
    |lateral| ≤ min(0.75 × half_width, k·(s_tip − s) + point_ratio·half_width) and s ≤ s_tip are
    inside. The pixels near the tip are classified as the image does by a set of (s_tip, k);
    the tip is that set's mean s_tip (its spread = the uncertainty)."""
    H, W = tool.shape
    w = half_width
    taper_len = 3.0 * w + 3.0
    s_lo, s_hi = s_end - taper_len, s_end + 3.0
    tmax = 0.75 * w                      # clear of the shoulder, where the flanks meet the shaft
    corners = np.array([p0 + s * t + l * np.array([-t[1], t[0]]) for s in (s_lo, s_hi) for l in (-w - 2, w + 2)])
    x0, y0 = np.floor(corners.min(axis=0)).astype(int)
    x1, y1 = np.ceil(corners.max(axis=0)).astype(int)
    if x0 < 0 or y0 < 0 or x1 > W - 1 or y1 > H - 1:
        return "tip too close to the image border"
    yy, xx = np.mgrid[y0:y1 + 1, x0:x1 + 1]
    P = np.column_stack([xx.ravel(), yy.ravel()]).astype(float)
    s = (P - p0) @ t
    lat = np.abs(_lateral(P, p0, t))
    sel = (s >= s_lo) & (s <= s_hi) & (lat <= tmax)
    s, lat = s[sel], lat[sel]
    obs = tool[yy.ravel()[sel], xx.ravel()[sel]]
    if obs.sum() < 4:
        return "too few tool pixels near the tip"
    if k_prior is None:
        k_grid = np.tan(np.deg2rad(np.arange(12.0, 70.01, 0.5)))
    else:
        k_grid = k_prior * np.linspace(1.0 - k_tol, 1.0 + k_tol, max(1, int(round(k_tol / 0.01))) * 2 + 1)
    r0 = point_ratio * w

    def mismatches(s_grid):
        ds = s_grid[:, None, None] - s[None, None, :]
        inside = (ds >= 0) & (lat[None, None, :] <= np.minimum(tmax, k_grid[None, :, None] * ds + r0))
        return (inside != obs[None, None, :]).sum(axis=2)

    lo_s, hi_s = s_end - 2.0, s_end + 2.5
    coarse = np.arange(lo_s, hi_s + 1e-9, 0.2)          # coarse to fine: the misfit is piecewise constant
    miss = mismatches(coarse)
    i, _ = np.nonzero(miss <= miss.min() + 1)
    step = 0.02
    s_grid = np.arange(max(lo_s, coarse[i.min()] - 0.3), min(hi_s, coarse[i.max()] + 0.3) + 1e-9, step)
    miss = mismatches(s_grid)
    best = miss.min()
    if best > max(3, 0.08 * len(obs)):
        return f"tip does not look like a taper ({int(best)} of {len(obs)} pixels disagree with the best taper)"
    i, j = np.nonzero(miss == best)
    st = s_grid[i]
    if (i.min() == 0 and s_grid[0] <= lo_s + 1e-9) or (i.max() == len(s_grid) - 1 and s_grid[-1] >= hi_s - 1e-9):
        return "tip taper not bracketed (search range too small)"
    std = float(np.sqrt(np.var(st) + step ** 2 / 12))
    return float(st.mean()), std


# -- screws ------------------------------------------------------------------------------------------


@dataclass
class ScrewShape:
    """Screw dimensions (mm; only their ratios matter): round head = cylinder of radius
    `head_radius` under an oblate half-spheroid dome of height `dome_height`, total `head_height`
    from its underside to the head point (dome top); shank of radius `shank_radius`, `exposed`
    (min, max) from the platform surface to the head point along the axis."""

    head_radius: float = 7.0
    head_height: float = 4.5
    dome_height: float = 1.8
    shank_radius: float = 3.0
    exposed: tuple[float, float] = (10.0, 20.0)    # platform surface -> head point along the axis


@dataclass
class ScrewFit:
    head: np.ndarray
    shank: np.ndarray
    angle: float                 # image angle from shank to head (rad)
    scale_px_mm: float
    foreshortening: float        # |cos ψ|
    rms_px: float
    n_head_edges: int
    n_shank_edges: int
    n_shank_px: int = 0

    @property
    def points(self) -> np.ndarray:
        return np.vstack([self.shank, self.head])


def _ellipse_sdf(x, y, A, B):
    """Approximate signed distance (px, > 0 outside) to the ellipse (x/A)² + (y/B)² = 1 (Sampson)."""
    g = np.sqrt((x / A) ** 2 + (y / B) ** 2)
    gx, gy = x / (A * A), y / (B * B)
    n = np.sqrt(gx * gx + gy * gy) / np.maximum(g, 1e-9)
    return (g - 1.0) / np.maximum(n, 1e-9)


def screw_sdf(P: np.ndarray, params: np.ndarray, shape: ScrewShape):
    """(head, shank) signed distances (px, > 0 outside) of image points P (N, 2) to the screw's
    silhouette parts, for one parameter vector (6 or 8,) -> (N,) each, or a batch (K, 6 or 8) ->
    (K, N).

    Parameters: head point (u, v), axis angle θ (shank -> head), log scale (px/mm), q = |cos ψ|,
    shank point offset along the axis (px, < 0); optionally the shear and foreshortening of the
    ellipse where the shank meets the platform (default 0 and q: an upright screw). Weak
    perspective, screw frame: the head is a cylinder of radius R from −h to −cap under a
    half-spheroid (R, R, cap) whose top is the head point; seen at ψ from its axis, circles become
    ellipses of semi-axes R, R·q along the axis, the dome's outline an ellipse of semi-axes R,
    sqrt((R q)² + (cap sin ψ)²) around its centre."""
    prm = np.atleast_2d(np.asarray(params, float))
    uh, vh, th, logm, q, ys = (prm[:, i:i + 1] for i in range(6))
    kappa = prm[:, 6:7] if prm.shape[1] > 6 else np.zeros_like(q)
    qs = prm[:, 7:8] if prm.shape[1] > 7 else q
    m = np.exp(logm)
    sin_psi = np.sqrt(np.maximum(0.0, 1.0 - q * q))
    c, s_ = np.cos(th), np.sin(th)
    du, dv = P[None, :, 0] - uh, P[None, :, 1] - vh
    x, y = -s_ * du + c * dv, c * du + s_ * dv
    ax = np.abs(x)
    R, h, cap, r = shape.head_radius * m, shape.head_height * m, shape.dome_height * m, shape.shank_radius * m
    eps = 0.05
    c_d = -cap * sin_psi                              # dome (spheroid) centre along the axis
    B_d = np.maximum(np.sqrt((R * q) ** 2 + (cap * sin_psi) ** 2), eps)
    c_b = -h * sin_psi                                # underside centre
    B_b = np.maximum(R * q, eps)
    # inside the straight part, the nearest outline may also be the top or the bottom
    mid_part = np.maximum(ax - R, np.maximum((c_b - B_b) - y, y - (c_d + B_d)))
    head = np.where(y >= c_d, _ellipse_sdf(x, y - c_d, R, B_d),
                    np.where(y <= c_b, _ellipse_sdf(x, y - c_b, R, B_b), mid_part))
    # the shank meets the (tilted-to-it) platform in an ellipse centred on the shank point: seen
    # as an ellipse of semi-axes r, r·qs sheared along the axis by kappa (0 and q when upright)
    B_s = np.maximum(r * qs, eps)
    yb = y - ys + kappa * x
    shank = np.where(yb <= 0, _ellipse_sdf(x, yb, r, B_s), np.maximum(ax - r, -yb - B_s))
    shank = np.maximum(shank, y - c_b)                # its top is inside the head
    if np.ndim(params) == 1:
        return head[0], shank[0]
    return head, shank


def _batch_jac(fun, lo, hi, step: float = 1e-6):
    """Forward-difference Jacobian of a residual function that takes a (K, n) batch of parameter
    vectors and returns (K, N) residuals: one vectorised call per Jacobian."""
    def jac(x):
        n = len(x)
        h = step * np.maximum(1.0, np.abs(x))
        X = np.repeat(x[None, :], n + 1, axis=0)
        sign = np.where(x + h > hi, -1.0, 1.0)       # stay inside the bounds
        X[1:][np.arange(n), np.arange(n)] += sign * h
        F = fun(X)
        return ((F[1:] - F[0]) / (sign * h)[:, None]).T
    return jac


@dataclass
class ScrewConfig:
    head_hsv: tuple
    grey_max_chroma: float
    grey_max_value: float
    band_hsv: tuple
    min_head_area_px: int
    min_shank_area_px: int
    merge_gap_px: int
    shape: ScrewShape
    max_rms_px: float
    min_head_edges: int


def head_groups(head_mask: np.ndarray, min_area: int, merge_gap: int, through: np.ndarray | None = None):
    """Head-coloured patches as screw heads: list of (pixel mask, centroid (u, v), area), largest
    first. Patches 1 px apart, or up to `merge_gap` px apart across `through` pixels (the
    screwdriver, which can pass in front of a head and split it), are one head."""
    labels, stats, _ = components(head_mask, 1)
    if len(stats) == 0:
        return []
    h8 = head_mask.astype(np.uint8)
    grown = cv2.dilate(h8, np.ones((3, 3), np.uint8)) > 0
    if merge_gap > 0 and through is not None:
        k = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * merge_gap + 1, 2 * merge_gap + 1))
        grown |= (cv2.dilate(h8, k) > 0) & through
    glabels, gstats, _ = components(grown, 1)
    out = []
    for row in gstats:
        pix = (glabels == row[0]) & head_mask
        area = int(pix.sum())
        if area < min_area:
            continue
        vs, us = np.nonzero(pix)
        out.append((pix, np.array([us.mean(), vs.mean()]), area))
    out.sort(key=lambda g: -g[2])
    return out


def fit_screw(rgb: np.ndarray, head: np.ndarray, cfg: ScrewConfig, hsv: np.ndarray | None = None,
              need_shank: bool = True, debug: dict | None = None) -> ScrewFit | str:
    """Fit the screw whose head pixels are `head` (boolean mask, one screw). `debug`, if given,
    receives the outline points, their classes, the start parameters and the residual function."""
    hsv = cv2.cvtColor(rgb, cv2.COLOR_RGB2HSV) if hsv is None else hsv
    H, W = head.shape
    vs, us = np.nonzero(head)
    x0, x1, y0, y1 = us.min(), us.max(), vs.min(), vs.max()
    size = max(x1 - x0, y1 - y0) + 1
    if x0 == 0 or y0 == 0 or x1 == W - 1 or y1 == H - 1:
        return "screw head touches the image border"
    pad = int(2 * size + 4)
    cx0, cy0, cx1, cy1 = max(0, x0 - pad), max(0, y0 - pad), min(W, x1 + pad + 1), min(H, y1 + pad + 1)
    crop = (slice(cy0, cy1), slice(cx0, cx1))
    hd = head[crop]
    grey = grey_mask(rgb[crop], cfg.grey_max_chroma, cfg.grey_max_value)
    band = hsv_box(hsv[crop], *cfg.band_hsv)
    # the screwdriver: grey pixels connected to the marker band; never the shank
    glab, gstats, gcent = components(grey | band, 1)
    head_c = np.array([us.mean() - cx0, vs.mean() - cy0])
    touch = cv2.dilate(hd.astype(np.uint8), np.ones((3, 3), np.uint8)) > 0
    tool = np.zeros_like(hd)
    shank = np.zeros_like(hd)
    for row, cen in zip(gstats, gcent):
        comp = glab == row[0]
        if (comp & band).any():
            tool |= comp
            continue
        if not (comp & touch).any():
            continue
        # a grey patch touching the head below its centre is the shank; above it, the tool
        if cen[1] > head_c[1]:
            shank |= comp
        else:
            tool |= comp
    if shank.any():
        # keep the shank pixels near the head (a long grey patch can be something else behind)
        sv, su = np.nonzero(shank)
        far = np.hypot(su - head_c[0], sv - head_c[1]) > 2.5 * size
        shank[sv[far], su[far]] = False
    n_shank = int(shank.sum())
    if n_shank < cfg.min_shank_area_px:
        if need_shank:
            return (f"screw shank not visible ({n_shank} px < min_shank_area_px={cfg.min_shank_area_px}; hidden "
                    "or merged with the screwdriver)")
        shank[:] = False
        n_shank = 0
    screw = hd | shank
    occl = cv2.dilate((tool | band).astype(np.uint8), np.ones((3, 3), np.uint8)) > 0
    pts, cls = _boundary(screw, hd, shank, occl)
    n_head = int(np.sum(cls <= 1))
    n_sh = int(np.sum(cls == 2))
    if n_head < cfg.min_head_edges:
        return f"only {n_head} visible head-outline points (need {cfg.min_head_edges}; head hidden?)"
    pts = pts + np.array([cx0, cy0], float)
    head_c = head_c + np.array([cx0, cy0])
    # initial guess
    if n_shank:
        sv, su = np.nonzero(shank)
        sh_c = np.array([su.mean() + cx0, sv.mean() + cy0])
        dv = head_c - sh_c
        th0 = math.atan2(dv[1], dv[0])
    else:
        th0 = -math.pi / 2
    vhat = np.array([math.cos(th0), math.sin(th0)])
    uhat = np.array([-vhat[1], vhat[0]])
    hp = np.column_stack([us, vs]).astype(float)
    width = np.ptp(hp @ uhat) + 1.0
    shp = cfg.shape
    m0 = width / (2 * shp.head_radius)
    along = hp @ vhat
    top = along.max() + 0.5
    q0 = 0.55
    # head point below the dome's top by the spheroid's semi-axis less its centre depth
    sin0 = math.sqrt(1 - q0 * q0)
    bd0 = m0 * math.sqrt((shp.head_radius * q0) ** 2 + (shp.dome_height * sin0) ** 2)
    off0 = bd0 - shp.dome_height * sin0 * m0
    ph0 = head_c + ((top - off0) - head_c @ vhat) * vhat
    if n_shank:
        sp = np.column_stack([su + cx0, sv + cy0]).astype(float)
        ys0 = min((sp - ph0) @ vhat) - 0.5 + shp.shank_radius * m0 * q0
    else:
        ys0 = -(shp.head_height + 8.0) * m0
    x0v = np.array([ph0[0], ph0[1], th0, math.log(m0), q0, min(ys0, -shp.head_height * m0 * 0.5), 0.0, q0])
    head_only = cls <= 1
    head_out = cls == 0

    def resid_batch(X):
        hsdf, ssdf = screw_sdf(pts, X, shp)
        if not n_sh:
            return np.where(head_only, hsdf, 0.0)
        r = np.where(head_out | (cls == 2), np.minimum(hsdf, ssdf), hsdf)
        return np.concatenate([r, _shank_priors(X, shp)], axis=1)

    def resid(p):
        return resid_batch(p[None, :])[0]

    lo = np.array([-np.inf, -np.inf, -np.inf, math.log(m0 * 0.75), 0.02, -np.inf, -1.0, 0.02])
    hi = np.array([np.inf, np.inf, np.inf, math.log(m0 * 1.33), 1.0, 0.0, 1.0, 1.0])
    if debug is not None:
        debug.update(points=pts, classes=cls, start=x0v.copy(), resid=resid)
    def start(qs):
        xs = x0v.copy()
        xs[4] = xs[7] = qs
        sin_s = math.sqrt(1 - qs * qs)
        bd = m0 * math.sqrt((shp.head_radius * qs) ** 2 + (shp.dome_height * sin_s) ** 2)
        xs[:2] = head_c + ((top - (bd - shp.dome_height * sin_s * m0)) - head_c @ vhat) * vhat
        return np.clip(xs, lo + 1e-9, hi - 1e-9)

    # the model's kinks make a single start land in local minima: fit from three foreshortenings
    # (the head point placed under the observed top for each) and keep the best
    sol = None
    for qs in (0.3, 0.55, 0.8):
        cand = least_squares(resid, start(qs), jac=_batch_jac(resid_batch, lo, hi), bounds=(lo, hi),
                             loss="soft_l1", f_scale=0.35, x_scale="jac", max_nfev=100, ftol=1e-5, xtol=1e-5)
        if sol is None or cand.cost < sol.cost:
            sol = cand
    p = sol.x
    r = resid(p)[:len(pts)]
    inl = np.abs(r) < 0.75
    rms = float(np.sqrt(np.mean(r[inl] ** 2))) if inl.any() else math.inf
    if rms > cfg.max_rms_px or inl.mean() < 0.9:
        return (f"screw silhouette does not fit the head/shank model (rms {rms:.2f} px, {100 * inl.mean():.0f} % "
                f"of {len(r)} outline points within 0.75 px)")
    p = _refine_on_pixels(p, hd, shank, occl, np.array([cx0, cy0], float), shp, lo, hi, use_shank=n_sh > 0)
    vhat = np.array([math.cos(p[2]), math.sin(p[2])])
    ph = p[:2].copy()
    return ScrewFit(head=ph, shank=ph + p[5] * vhat, angle=float(math.atan2(vhat[1], vhat[0])),
                    scale_px_mm=float(math.exp(p[3])), foreshortening=float(p[4]), rms_px=rms,
                    n_head_edges=n_head, n_shank_edges=n_sh, n_shank_px=n_shank)


_KAPPA_PRIOR, _QS_PRIOR, _PRIOR_PX = 0.5, 1.0, 0.35


def _shank_priors(X: np.ndarray, shape: ScrewShape) -> np.ndarray:
    """Prior residuals (K, 3), px: the shank's bottom ellipse weakly near an upright screw's (no
    shear, the head's foreshortening — its few outline pixels cannot fix three parameters), and
    the exposed length (shank point to head point, |offset| / (scale · sin ψ)) inside
    `shape.exposed` (how far the shank point would have to move, 0 inside): without it a head seen
    from above with its top hidden can pass for one seen along its axis."""
    m = np.exp(X[:, 3])
    sin_psi = np.sqrt(np.maximum(1.0 - X[:, 4] ** 2, 1e-6))
    lo, hi = shape.exposed
    length_px = -X[:, 5]
    over = np.maximum(0.0, length_px - hi * m * sin_psi) + np.maximum(0.0, lo * m * sin_psi - length_px)
    return np.column_stack([_PRIOR_PX * X[:, 6] / _KAPPA_PRIOR, _PRIOR_PX * (X[:, 7] - X[:, 4]) / _QS_PRIOR, over])


def _softplus(z: np.ndarray, tau: float) -> np.ndarray:
    return tau * np.logaddexp(0.0, z / tau)


def _refine_on_pixels(p: np.ndarray, head: np.ndarray, shank: np.ndarray, occl: np.ndarray, offset: np.ndarray,
                      shape: ScrewShape, lo, hi, use_shank: bool, taus=(0.15,)) -> np.ndarray:
    """Refine the screw parameters on the pixel centres near the outline: a head pixel must lie
    inside the head's silhouette, a shank pixel inside the shank's and outside the head's (the
    head is in front), any other pixel (occluders excepted) outside both. Softplus penalties of
    the signed distances (temperature tau, px), smallest tau last: on a point-sampled image the
    solution moves to the middle of the parameters that classify every pixel right."""
    screw = head | shank
    k5 = np.ones((5, 5), np.uint8)
    near = (cv2.dilate(screw.astype(np.uint8), k5) > 0) & ~(cv2.erode(screw.astype(np.uint8), k5) > 0) & ~occl
    if not use_shank:
        # without a visible shank, pixels below the head say nothing certain
        near &= ~(cv2.dilate(shank.astype(np.uint8), k5) > 0)
    yy, xx = np.nonzero(near)
    P = np.column_stack([xx, yy]).astype(float) + offset
    is_head = head[yy, xx]
    is_shank = shank[yy, xx]
    is_out = ~(is_head | is_shank)

    def resid_tau(tau):
        def f(X):
            h, sk = screw_sdf(P, X, shape)
            if not use_shank:
                return np.concatenate([_softplus(h[:, is_head], tau), _softplus(-h[:, is_out], tau)], axis=1)
            return np.concatenate([_softplus(h[:, is_head], tau), _softplus(sk[:, is_shank], tau),
                                   _softplus(-h[:, is_shank], tau),
                                   _softplus(-np.minimum(h, sk)[:, is_out], tau), _shank_priors(X, shape)],
                                  axis=1)
        return f

    x = np.clip(p, lo + 1e-9, hi - 1e-9)
    for tau in taus:
        fb = resid_tau(tau)
        x = least_squares(lambda v: fb(v[None, :])[0], x, jac=_batch_jac(fb, lo, hi), bounds=(lo, hi),
                          x_scale="jac", max_nfev=100, ftol=1e-5, xtol=1e-5).x
    return x


def _boundary(screw: np.ndarray, head: np.ndarray, shank: np.ndarray, occl: np.ndarray):
    """Midpoints between 4-neighbour pixels on either side of the screw's outline, with a class:
    0 head | outside, 1 head | shank (the head's underside, in front of the shank),
    2 shank | outside. Pairs whose outside pixel belongs to an occluder are left out."""
    pts, cls = [], []
    for dy, dx in ((0, 1), (1, 0)):
        a = (slice(0, screw.shape[0] - dy), slice(0, screw.shape[1] - dx))
        b = (slice(dy, None), slice(dx, None))
        sa, sb = screw[a], screw[b]
        ha, hb, ka, kb = head[a], head[b], shank[a], shank[b]
        oa, ob = occl[a], occl[b]
        for cond, c in (((ha & ~sb & ~ob) | (hb & ~sa & ~oa), 0),
                        ((ha & kb) | (hb & ka), 1),
                        ((ka & ~sb & ~ob) | (kb & ~sa & ~oa), 2)):
            yy, xx = np.nonzero(cond)
            pts.append(np.column_stack([xx + 0.5 * dx, yy + 0.5 * dy]))
            cls.append(np.full(len(yy), c))
    return np.vstack(pts).astype(float), np.concatenate(cls)


__all__ = ["hsv_box", "grey_mask", "components", "sections", "Sections", "ToolConfig", "ToolFit",
           "fit_screwdriver", "ScrewShape", "ScrewConfig", "ScrewFit", "head_groups", "fit_screw", "screw_sdf"]
