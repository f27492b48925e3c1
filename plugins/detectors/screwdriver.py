"""`screwdriver_tip` and `shaft_axis`: the screwdriver's tip and shaft axis from its marker band and
shaft, one fit per frame shared by both."""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import cv2
import numpy as np
from pydantic import BaseModel, ConfigDict, Field, model_validator

from uibvs_bt.interfaces import Detection, Frame, RigContext, validate_params

from ..geometry.chords import lateral, line_exit, proj, run_end, sec_scale, sections
from ..geometry.lines import robust_line
from ..geometry.masks import bbox, components_with_centroids, grey_mask, hsv_box
from .common import BAND_HSV, check_hsv_pair, FIT_CONFIDENCE_PX, HSV
from .fit_cache import CACHE, cached_hsv, frame_image


_TIP_CONFIDENCE_PX = 0.25


class _ToolParams(BaseModel):
    model_config = ConfigDict(extra="forbid")

    band_hsv_low: HSV = Field(BAND_HSV[0], description="lower corner of the marker band's HSV range (H 0–179, "
                                                       "S, V 0–255)")
    band_hsv_high: HSV = Field(BAND_HSV[1], description="upper corner of the marker band's HSV range")
    grey_max_chroma: float = Field(16.0, gt=0.0, le=255.0, description="shaft and tip pixels: max − min of R, G, B "
                                   "at most this (levels; the platform and brass are far more coloured)")
    grey_max_value: float = Field(195.0, gt=0.0, le=255.0, description="shaft and tip pixels: max of R, G, B at "
                                  "most this (the grey background is brighter)")
    min_band_area_px: int = Field(20, ge=4, description="largest marker-band patch smaller than this (px) = "
                                                        "screwdriver not found")
    tip_side: Literal["auto", "down", "up"] = Field(
        "auto", description="which end of the band the tip is beyond: auto = where the shaft ends after "
                            "tip_band_lengths band lengths (the other end runs into the holder); down / up = "
                            "the end lower / higher in the image")
    band_from_tip_mm: tuple[float, float] = Field(
        (70.0, 120.0), description="distances of the marker band's two ends from the tip, along the shaft (mm; "
                                   "only ratios matter): the shaft beyond the band must end after low / (high − "
                                   "low) band lengths (1.4), the same in every view")
    tip_distance_tolerance: float = Field(0.35, gt=0.0, lt=1.0, description="relative tolerance on that length "
                                          "(perspective, the band ends' ellipses, a tip partly hidden)")
    shaft_radius_mm: float = Field(3.5, gt=0.0, description="shaft radius (mm; with the two below: the shape of "
                                                            "the tip)")
    tip_length_mm: float = Field(8.0, gt=0.0, description="length of the tapered tip, base to point (mm)")
    tip_point_radius_mm: float = Field(0.4, ge=0.0, description="radius of the tip's blunt point (mm); the tip "
                                                                "point is the centre of that flat end")
    taper_slope_tolerance: float | None = Field(
        0.15, ge=0.0, lt=1.0, description="search the taper's image flank slope within this relative tolerance of "
                                          "the one predicted from the band's foreshortening and the shaft's width; "
                                          "None = any slope (tips of unknown shape)")
    min_sections: int = Field(12, ge=4, description="clean cross-sections of the shaft and band the axis fit needs")
    max_tip_std_px: float = Field(0.6, gt=0.0, description="tip not found when its predicted standard error "
                                                           "(spread of the consistent tip positions) exceeds this "
                                                           "(px)")

    @model_validator(mode="after")
    def _check(self):
        check_hsv_pair("band_hsv_low", self.band_hsv_low, "band_hsv_high", self.band_hsv_high)
        lo, hi = self.band_from_tip_mm
        if not 0 < lo < hi:
            raise ValueError(f"band_from_tip_mm: expected 0 < low < high, got {list(self.band_from_tip_mm)}")
        if self.tip_point_radius_mm >= self.shaft_radius_mm:
            raise ValueError(f"tip_point_radius_mm ({self.tip_point_radius_mm}) must be below shaft_radius_mm "
                             f"({self.shaft_radius_mm})")
        return self

    def config(self) -> ToolConfig:
        return ToolConfig(band_hsv=(tuple(self.band_hsv_low), tuple(self.band_hsv_high)),
                             grey_max_chroma=self.grey_max_chroma, grey_max_value=self.grey_max_value,
                             min_band_area_px=self.min_band_area_px, tip_side=self.tip_side,
                             band_from_tip_mm=tuple(self.band_from_tip_mm), shaft_radius_mm=self.shaft_radius_mm,
                             tip_length_mm=self.tip_length_mm, tip_point_radius_mm=self.tip_point_radius_mm,
                             tip_distance_tolerance=self.tip_distance_tolerance,
                             taper_slope_tolerance=self.taper_slope_tolerance,
                             min_sections=self.min_sections, max_tip_std_px=self.max_tip_std_px)


class _ToolDetector:
    name = "screwdriver"

    def __init__(self, params=None, context: RigContext | None = None):
        self.params = validate_params(type(self), params)
        self.cfg = self.params.config()
        self._key = ("tool", repr(self.cfg))

    def fit(self, frame: Frame) -> ToolFit | str:
        img = frame_image(frame, self.name)
        if isinstance(img, str):
            return img
        return CACHE.get(img, self._key, lambda: fit_screwdriver(np.ascontiguousarray(img), self.cfg,
                                                                      cached_hsv(img)))


class ScrewdriverTip(_ToolDetector):
    """Screwdriver tip (EXP-2): blunt end of the taper on the shaft axis (from marker band and shaft), sub-pixel."""

    class Params(_ToolParams):
        pass

    name = "screwdriver_tip"

    def detect(self, frame: Frame) -> Detection:
        fit = self.fit(frame)
        if isinstance(fit, str):
            return Detection.not_found(f"{self.name}: {fit}")
        if fit.tip is None:
            return Detection.not_found(f"{self.name}: {fit.tip_reason}")
        conf = math.exp(-fit.tip_std_px / _TIP_CONFIDENCE_PX)
        return Detection(True, fit.tip[None, :].copy(), confidence=float(conf))


class ShaftAxis(_ToolDetector):
    """Screwdriver shaft direction (EXP-2): line fit of marker band and shaft; angle from the tip side up the tool."""

    class Params(_ToolParams):
        pass

    name = "shaft_axis"

    def detect(self, frame: Frame) -> Detection:
        fit = self.fit(frame)
        if isinstance(fit, str):
            return Detection.not_found(f"{self.name}: {fit}")
        conf = math.exp(-fit.axis_rms_px / FIT_CONFIDENCE_PX)
        return Detection(True, fit.band_ends.copy(), angle=fit.angle, confidence=float(conf))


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


def fit_screwdriver(rgb: np.ndarray, cfg: ToolConfig, hsv: np.ndarray | None = None) -> ToolFit | str:
    """Axis, band ends and tip of the screwdriver, or the reason it is not in the image."""
    hsv = cv2.cvtColor(rgb, cv2.COLOR_RGB2HSV) if hsv is None else hsv
    H, W = rgb.shape[:2]
    band = hsv_box(hsv, *cfg.band_hsv)
    b = _find_band(band, cfg, W, H)
    if isinstance(b, str):
        return b
    tool = grey_mask(rgb, cfg.grey_max_chroma, cfg.grey_max_value) | band
    runs = _shaft_runs(tool, band, b, cfg, W, H)
    side = _tip_side(runs, b.a, cfg)
    if isinstance(side, str):
        return side
    sign, rule = side
    t = sign * b.a                                               # towards the tip
    s_band_tip, s_band_far = (b.hi, b.lo) if sign > 0 else (-b.lo, -b.hi)   # in the t coordinate
    r_tip, tip_continues, tip_border = runs[sign]
    axis = _fit_axis(tool, band, b, t, s_band_tip, s_band_far, r_tip, cfg, W, H)
    if isinstance(axis, str):
        return axis
    p0, t, s_band_tip, s_band_far, s_end_rough, (sub, rms, med_shaft) = axis
    near_tip = ~sub.band & (sub.s > s_band_tip)
    chords = sub.chord[near_tip] if near_tip.sum() >= 3 else sub.chord[~sub.band]
    if len(chords) == 0:
        chords = sub.chord
    half_width = 0.5 * float(np.mean(chords)) / sec_scale(t, sub.by_rows)
    fit = ToolFit(axis_point=p0, tip_dir=t, band_ends=np.array([p0 + s_band_tip * t, p0 + s_band_far * t]),
                  half_width_px=half_width, axis_rms_px=rms, n_sections=len(sub.s), tip_side_rule=rule)
    reason = _tip_hidden(r_tip, tip_continues, tip_border, cfg)
    if reason:
        fit.tip_reason = reason
        return fit
    return _find_tip(fit, tool, b.hi - b.lo, s_end_rough, cfg)


@dataclass
class _Band:
    """The marker band's pixels, centre `c` and direction `a` (refined from its own chords), its
    extent [lo, hi] along `a` and the chord search half-window (px)."""

    pts: np.ndarray
    c: np.ndarray
    a: np.ndarray
    lo: float
    hi: float
    half: int


def _find_band(band: np.ndarray, cfg: ToolConfig, W: int, H: int) -> _Band | str:
    """The largest marker-band patch, or why it cannot seed the axis."""
    box = bbox(band)                         # label the box around the band pixels, not the image
    if box is None:
        return f"no marker-band pixels (HSV {tuple(cfg.band_hsv[0])}–{tuple(cfg.band_hsv[1])}) in the image"
    labels, stats, _ = components_with_centroids(band[box])
    if stats[0, 5] < cfg.min_band_area_px:
        return f"largest marker-band patch has {int(stats[0, 5])} px < min_band_area_px={cfg.min_band_area_px}"
    oy, ox = box[0].start, box[1].start
    stats[:, 1] += ox
    stats[:, 2] += oy
    main = labels == stats[0, 0]
    band_main = np.zeros_like(band)
    band_main[box] = main
    vs, us = np.nonzero(main)
    pts = np.column_stack([us + ox, vs + oy]).astype(float)
    c = pts.mean(axis=0)
    evals, evecs = np.linalg.eigh(np.cov((pts - c).T))
    if evals[0] <= 0 or evals[1] / evals[0] < 2.0:
        return "marker band is not elongated (seen end-on or mostly hidden)"
    a = evecs[:, 1]
    bx0, by0, bw, bh = (int(v) for v in stats[0, 1:5])
    if bx0 == 0 or by0 == 0 or bx0 + bw >= W or by0 + bh >= H:
        return "marker band touches the image border"
    width0 = math.sqrt(12.0 * evals[0])            # a uniform strip's width is sqrt(12) × its std across
    half = int(max(6, math.ceil(3.0 * width0)))     # chord search half-window (px): room for the holder
    # refine the direction from the band's own chords (PCA of a short, wide band is coarse)
    sp = proj(pts, c, a)
    lo, hi = sp.min(), sp.max()
    sec = sections(band_main, band_main, c, a, lo + 1, hi - 1, half)
    sec = sec.take(sec.found & ~sec.open)
    line = robust_line(sec.mid, sec.by_rows, max(4, cfg.min_sections // 3))
    if line is not None:
        c, a = line[0], line[1]
    sp = proj(pts, c, a)
    lo, hi = sp.min(), sp.max()              # pixel centres: the band's image length to ~±0.5 px
    band_len = hi - lo
    if band_len < 4.0:
        return f"marker band only {band_len:.1f} px long"
    return _Band(pts, c, a, lo, hi, half)


def _shaft_runs(tool: np.ndarray, band: np.ndarray, b: _Band, cfg: ToolConfig, W: int, H: int) -> dict:
    """Per end of the band (sign of `b.a`): how far the tool's pixels run on beyond it (band
    lengths), whether they run on past the search reach, and whether that is to the image border."""
    band_len = b.hi - b.lo
    lo_r, hi_r = cfg.tip_band_lengths
    reach = (hi_r + 1.0) * band_len
    runs = {}
    for sign in (1.0, -1.0):
        d = sign * b.a
        start = b.hi if sign > 0 else -b.lo
        s_run = sections(tool, band, b.c, d, start, start + reach, b.half)
        s_run = s_run.take(s_run.s >= start)
        end, continues = run_end(s_run)
        length = (s_run.s[end] - start) if end >= 0 else 0.0
        to_border = continues and line_exit(b.c, d, W, H) < start + reach
        runs[sign] = (length / band_len, continues, to_border)
    return runs


def _tip_side(runs: dict, a: np.ndarray, cfg: ToolConfig) -> tuple[float, str] | str:
    """Which end of the band is the tip's (sign of `a`) and by what rule: the shaft beyond it ends
    after `tip_band_lengths` band lengths, while on the flange side it runs on into the holder (or
    out of the image)."""
    lo_r, hi_r = cfg.tip_band_lengths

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
    return sign, rule


def _fit_axis(tool: np.ndarray, band: np.ndarray, b: _Band, t: np.ndarray, s_band_tip, s_band_far, r_tip: float,
              cfg: ToolConfig, W: int, H: int):
    """The axis from the chords of shaft + band, from the taper to the holder (or the image border),
    fitted twice: (p0, t, band ends and rough tip end on it, (chords used, rms, shaft chord)) or a
    reason."""
    pts, c, half = b.pts, b.c, b.half
    band_len = b.hi - b.lo
    p0 = c
    s_end_rough = s_band_tip + r_tip * band_len
    best = None
    for _ in range(2):
        s_far_lim = -line_exit(p0, -t, W, H)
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
        taper_margin = 1.6 * med_shaft / sec_scale(t, sec.by_rows) + 1.5
        ok = (np.abs(sec.chord - ref) <= 1.5) & (sec.s > far_stop + 2.0) & (sec.s < s_end_rough - taper_margin)
        sub = sec.take(ok)
        line = robust_line(sub.mid, sub.by_rows, cfg.min_sections)
        if line is None:
            return f"too few consistent sections across the shaft for a line fit (need {cfg.min_sections})"
        q, d, keep = line
        if d @ t < 0:
            d = -d
        p0 = q + ((c - q) @ d) * d                  # keep p0 near the band centre
        # re-express the band ends and the rough tip end on the new line
        sp = proj(pts, p0, d)
        s_band_tip, s_band_far = sp.max(), sp.min()
        s_end_rough = s_band_tip + r_tip * band_len
        t = d
        lat = lateral(sub.mid[keep], p0, t)
        best = (sub.take(keep), float(np.sqrt(np.mean(lat ** 2))), med_shaft)
    return p0, t, s_band_tip, s_band_far, s_end_rough, best


def _tip_hidden(r_tip: float, tip_continues: bool, tip_border: bool, cfg: ToolConfig) -> str:
    """Why the shaft beyond the band's tip end shows no tip ("" when it may)."""
    lo_r, hi_r = cfg.tip_band_lengths
    if tip_border:
        return "the shaft runs out of the image on the tip side"
    if tip_continues:
        return (f"the shaft runs on more than {hi_r + 1:g} band lengths beyond the band on the tip side "
                "(tip in front of another grey object?)")
    if not lo_r <= r_tip <= hi_r:
        return (f"shaft ends {r_tip:.2f} band lengths beyond the band (expected {lo_r:g}–{hi_r:g}): "
                "tip hidden or cut off")
    return ""


def _find_tip(fit: ToolFit, tool: np.ndarray, band_len: float, s_end_rough: float, cfg: ToolConfig) -> ToolFit:
    """`fit` with its tip: the blunt end of the taper on the axis, or the reason it is not found."""
    p0, t, half_width = fit.axis_point, fit.tip_dir, fit.half_width_px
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
             point_ratio: float, k_prior: float | None = None, k_tol: float = 0.0,
             shifts: int = 2) -> tuple[float, float] | str:
    """Axial coordinate of the tip on the axis p0 + s·t and its spread.

    The search covers s_end − 2 … s_end + 2.5 px around the rough end; when the best fit lies on
    an edge of that range (the rough end was off, e.g. a foreshortened band), the search moves by
    2 px that way, at most `shifts` times, so a tip is never reported on a search boundary.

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
    lat = np.abs(lateral(P, p0, t))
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
    k_lo, k_hi = k_grid.min(), k_grid.max()

    def mismatches(s_grid):
        """(s_tip, k) grid of the numbers of pixels the taper classifies unlike the image. The
        model is monotonic in s_tip and k (also as rounded), so the pixels it classifies alike at
        both corners of the grid are alike everywhere and only add a constant; the 3-D comparison
        runs on the others, the few near the flanks' and the point's edges. (All pixels have
        lat ≤ tmax, so the min(tmax, ...) of the model never decides.)"""
        ds_lo, ds_hi = s_grid.min() - s, s_grid.max() - s
        always_out = (ds_hi < 0) | (k_hi * ds_hi + r0 < lat)
        always_in = (ds_lo >= 0) & (k_lo * ds_lo + r0 >= lat)
        some = ~(always_out | always_in)
        const = np.count_nonzero(always_in & ~obs) + np.count_nonzero(always_out & obs)
        ds = s_grid[:, None, None] - s[some][None, None, :]
        inside = (ds >= 0) & (lat[some][None, None, :] <= k_grid[None, :, None] * ds + r0)
        return (inside != obs[some][None, None, :]).sum(axis=2) + const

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
    at_lo = i.min() == 0 and s_grid[0] <= lo_s + 1e-9
    at_hi = i.max() == len(s_grid) - 1 and s_grid[-1] >= hi_s - 1e-9
    if at_lo or at_hi:
        if shifts > 0 and at_lo != at_hi:
            return _fit_tip(tool, p0, t, s_end + (2.0 if at_hi else -2.0), half_width, point_ratio,
                            k_prior, k_tol, shifts - 1)
        return "tip taper not bracketed (search range too small)"
    std = float(np.sqrt(np.var(st) + step ** 2 / 12))
    return float(st.mean()), std
