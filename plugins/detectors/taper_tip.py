"""`taper_tip`: the geometric tip of a tapered tool (the forceps) or of its shadow — the taper's two
flank lines, fitted along the pixel rows, intersected."""
from __future__ import annotations

import math
from typing import Literal

import numpy as np
from pydantic import Field, model_validator

from uibvs_bt.interfaces import Detection, Frame, RigContext, validate_params

from ..geometry.contours import narrow_end
from ..geometry.coverage import image_noise, interior_colour
from ..geometry.lines import tls_line
from ..geometry.masks import (components, cut_patch, dilate, frame_rgb, hsv_image, hsv_mask, morphology,
                              Patch, shadow_mask, too_small_reason)
from ..geometry.sections import BEYOND_TIP_ROWS, coverage_sections, grid_sections, MIN_SECTION_WIDTH
from ..geometry.staircase import fit_grid_flanks
from ..geometry.wedge import MIN_EDGE_SIGMA_PX, Wedge, WedgeConfig
from .common import check_hsv_pair, FORCEPS_HSV, HSV, TipParams, TRAY_HSV, wedge_detection


class TaperTip:
    """Geometric tip of a tapered object (forceps, or in shadow mode the forceps' shadow): taper flanks intersected."""

    class Params(TipParams):
        mode: Literal["color", "shadow"] = Field(
            "color", description="color: the patch in hsv_low–hsv_high (the tool); shadow: the darker-than-"
                                 "surface patch next to the tool (the tool's pixels excluded)")
        hsv_low: HSV = Field(FORCEPS_HSV[0], description="lower corner of the tool's HSV range (in shadow mode: "
                                                         "the tool to exclude)")
        hsv_high: HSV = Field(FORCEPS_HSV[1], description="upper corner of the tool's HSV range")
        exclude_tip_px: float = Field(3.0, ge=0.0, description="cross-sections closer than this to the extreme "
                                                               "tip of the patch (px) are not used")
        max_tip_gap_px: float = Field(15.0, gt=0.0, description="the flank intersection must lie this close "
                                                                "to the patch (px); a slender tip's last "
                                                                "pixels are too faint for the HSV mask")
        max_wedge_deg: float = Field(100.0, gt=0.0, lt=180.0, description="widest taper angle (deg)")
        max_tip_std_px: float = Field(1.0, gt=0.0, description="not found when the tip's predicted standard "
                                      "error (from the flank fits or the staircase's ambiguity) exceeds this (px)")
        window_frac: float = Field(0.5, gt=0.05, le=1.0, description="fraction of the patch length, from its "
                                                                     "narrow end, searched for the taper")
        surface_hsv_low: HSV = Field(TRAY_HSV[0], description="shadow mode: lower HSV corner of the surface "
                                                              "(lit and shadowed)")
        surface_hsv_high: HSV = Field(TRAY_HSV[1], description="shadow mode: upper HSV corner of the surface")
        shadow_ratio: float = Field(0.93, gt=0.0, lt=1.0, description="shadow mode: shadow = V below this × the "
                                                                     "local surface brightness")
        background_px: int = Field(41, ge=5, description="shadow mode: median window for the local surface "
                                                         "brightness (px, > 2 × the shadow's width)")
        exclude_tool_px: float = Field(2.0, ge=0.0, description="shadow mode: tool pixels grown by this are "
                                                                "never shadow, and edges next to them unused")
        symmetric: bool | None = Field(None, description="fit a taper mirror-symmetric about the axis of the "
                                       "strip behind it (a few pixels suffice) instead of one line per flank; "
                                       "None = in shadow mode, whichever of the two predicts the smaller error")
        select: Literal["nearest_tool", "largest"] = Field(
            "nearest_tool", description="shadow mode: take the shadow patch nearest the tool's tip, or the largest")

        @model_validator(mode="after")
        def _surface_order(self):
            check_hsv_pair("surface_hsv_low", self.surface_hsv_low, "surface_hsv_high", self.surface_hsv_high)
            return self

    name = "taper_tip"

    def __init__(self, params=None, context: RigContext | None = None):
        p = self.params = validate_params(type(self), params)
        self.cfg = p.wedge_config()

    def detect(self, frame: Frame) -> Detection:
        p = self.params
        rgb = frame_rgb(frame, self.name)
        if isinstance(rgb, str):
            return Detection.not_found(rgb)
        hsv = hsv_image(rgb)
        tool = morphology(hsv_mask(hsv, p.hsv_low, p.hsv_high), p.open_px, p.close_px)
        blocked = None
        if p.mode == "color":
            mask, kind = tool, f"tool-colour (HSV {tuple(p.hsv_low)}–{tuple(p.hsv_high)})"
        else:
            mask, blocked = shadow_mask(hsv, p.surface_hsv_low, p.surface_hsv_high, p.shadow_ratio,
                                           p.background_px, tool, p.exclude_tool_px)
            mask = morphology(mask, p.open_px, p.close_px)
            kind = f"shadow (V < {p.shadow_ratio:g} × surface)"
        labels, stats = components(mask)
        reason = too_small_reason(kind, stats, p.min_area_px)
        if reason:
            return Detection.not_found(f"{self.name}: {reason}")
        row, tool_tip = stats[0], None
        if p.mode == "shadow" and p.select == "nearest_tool":
            found = self._nearest_tool(rgb, tool, labels, stats)
            if isinstance(found, str):
                return Detection.not_found(f"{self.name}: {found}")
            row, tool_tip = found
        margin = int(math.ceil(self.cfg.edge_window_px)) + 4 + BEYOND_TIP_ROWS
        patch = cut_patch(rgb, labels, row, margin)
        blocked_crop = None
        if blocked is not None:
            blocked_crop = blocked[patch.y0:patch.y0 + patch.mask.shape[0], patch.x0:patch.x0 + patch.mask.shape[1]]
        toward = None if tool_tip is None else tool_tip - patch.offset
        w = self.tip_of(patch, blocked_crop, toward)
        if isinstance(w, str):
            return Detection.not_found(f"{self.name} ({p.mode}): {w}")
        # the shadow mask compares each pixel with the surface's brightness over the whole frame
        # (a median, on a grid anchored at the image's corner): on a crop it is not the same mask,
        # so a shadow is looked for in the full frame every time
        return wedge_detection(w, patch, support=p.mode == "color")

    def tip_of(self, patch: Patch, blocked: np.ndarray | None, toward=None) -> Wedge | str:
        """The taper's tip in `patch`; `toward` (patch coordinates) picks the end nearer it."""
        p = self.params
        if p.symmetric:
            return find_symmetric_taper(patch, self.cfg, p.window_frac, blocked, toward=toward)
        both = p.symmetric is None and p.mode == "shadow"
        # the tip end and the interior colour, found once for both fits
        end = _tip_end(patch, blocked, toward) if both else None
        c_in = interior_colour(patch) if both else None
        w = find_taper(patch, self.cfg, p.window_frac, blocked, toward=toward, end=end, c_in=c_in)
        if both:
            # a short, wide taper has too few rows for a line per flank: take the symmetric fit
            # when it predicts the smaller error
            ws = find_symmetric_taper(patch, self.cfg, p.window_frac, blocked, toward=toward, end=end, c_in=c_in)
            if not isinstance(ws, str) and (isinstance(w, str) or ws.tip_std_px < w.tip_std_px):
                return ws
        return w

    def _nearest_tool(self, rgb, tool_mask, labels, stats):
        """The shadow component nearest the tool's narrow end (its rough tip), and that tip (image px).

        The shadow's tip is then the end of that component nearer the tool's tip: near contact
        the tool hides its shadow's tip, and the far end must not pass for it."""
        p = self.params
        tl, ts = components(tool_mask)
        if len(ts) == 0 or ts[0, 5] < p.min_area_px:
            return ("select=nearest_tool but the tool is not in the image (no patch ≥ min_area_px in "
                    f"HSV {tuple(p.hsv_low)}–{tuple(p.hsv_high)})")
        tpatch = cut_patch(rgb, tl, ts[0], margin=0)
        c, axis, _ = narrow_end(tpatch.mask)
        ys, xs = np.nonzero(tpatch.mask)
        pix = np.column_stack([xs, ys]).astype(float)
        tip = pix[np.argmax((pix - c) @ axis)] + tpatch.offset
        best, best_d = None, np.inf
        for row in stats:
            if row[5] < p.min_area_px:
                break
            ys, xs = np.nonzero(labels[row[2]:row[2] + row[4], row[1]:row[1] + row[3]] == row[0])
            d = np.min(np.hypot(xs + row[1] - tip[0], ys + row[2] - tip[1]))
            if d < best_d:
                best, best_d = row, d
        return best, tip


def tip_shadow_distance(tool: Detection, shadow: Detection) -> float | None:
    """Pixel distance between a tool-tip detection and its shadow's (what `shadow_servo` servoes
    to zero); None when either is missing."""
    if not (tool.found and shadow.found):
        return None
    return float(np.linalg.norm(np.asarray(tool.points[0], float) - np.asarray(shadow.points[0], float)))


def find_symmetric_taper(patch: Patch, cfg: WedgeConfig, window_frac: float, blocked: np.ndarray | None = None,
                         step: float = 0.5, toward=None, end=None, c_in=None) -> Wedge | str:
    """Tip of a taper that is mirror-symmetric about its axis (the shadow of a cone on a plane,
    with the strip of its shaft's shadow behind it): the axis from the chord middles of sections
    across the strip; along it, a ramp-and-plateau model of the chord lengths near the tip (the
    width grows linearly from zero at the tip and levels off into the strip) fitted by brute force
    over the tip and shoulder positions. Two unknowns for the taper instead of a line per flank,
    so a taper only a few pixels long still gives a tip; a taper longer than ~2.5 strip widths is
    left to `find_taper`. (`end`, `c_in`: `_tip_end` and the interior colour, when known.)"""
    end = _tip_end(patch, blocked, toward) if end is None else end
    if isinstance(end, str):
        return end
    c, a, length = end
    c_in = interior_colour(patch) if c_in is None else c_in
    ys, xs = np.nonzero(patch.mask)
    pix = np.column_stack([xs, ys]).astype(float)
    noise = image_noise(patch.rgb)
    for _ in range(2):                               # refine the axis from the strip's chord middles
        s_vals, Q, p, (width, mid, ok) = _strip_sections(patch, pix, c, a, length, c_in, cfg, window_frac,
                                                         blocked, step, noise)
        good = ok & (width > 0.3)
        if good.sum() < cfg.min_flank_points:
            return (f"only {int(good.sum())} clean cross-sections along the taper; need min_flank_points="
                    f"{cfg.min_flank_points} (occluded, low contrast or cluttered)")
        w0 = float(np.median(width[good]))
        strip = good & (width >= 0.9 * w0) & (width <= 1.15 * w0)
        if strip.sum() < 3:
            return "no strip of constant width behind the taper"
        e = Q[strip] + mid[strip, None] * p
        fit = tls_line(e)
        if fit is None:
            return "axis fit failed"
        n_ax, c_ax, *_ = fit
        a_new = np.array([n_ax[1], -n_ax[0]])
        if a_new @ a < 0:
            a_new = -a_new
        c = np.array(fit[4]) - ((np.array(fit[4]) - c) @ a_new) * a_new
        a = a_new
    # the taper: a ramp from the tip that levels off into the strip, W = Wp·clip((d − d_tip)/(d_h − d_tip), 0, 1)
    # with d the distance back from the first section, fitted over the sections near the tip by
    # brute force over (d_tip, d_h) and linear least squares for the plateau Wp
    order = np.flatnonzero(good)
    k0 = order[0]
    d_all = s_vals[k0] - s_vals
    span = 2.5 * w0 + 3.0
    k = np.flatnonzero(ok & (d_all >= -2.0) & (d_all <= span))
    if k.size < cfg.min_flank_points:
        return f"the taper has {k.size} clean cross-sections; need min_flank_points={cfg.min_flank_points}"
    dk, wk = d_all[k], width[k]
    best = _ramp_fit(dk, wk, span)
    if best is None:
        return "no taper: the width does not grow from the tip"
    c2, dt, dh, wp = best
    if dh > span - 3.0:
        return "the taper is too long for the symmetric fit (its end is not in view of the tip)"
    slope = wp / (dh - dt)
    s_end = float(s_vals[k0] - dt)
    sig = max(math.sqrt(c2 / max(len(k) - 3, 1)), MIN_EDGE_SIGMA_PX)
    nr = int(np.sum((dk > dt) & (dk < dh)))
    # tip along the axis from the ramp's zero: ~2σ/slope/√n, doubled for the model's simplicity
    # (a ramp and a plateau) and floored by the search grid
    var_s = 4.0 * ((sig / slope) ** 2 * 4.0 / max(nr, 1) + 0.25 ** 2 / 12.0)
    tip = c + s_end * a
    half = math.degrees(math.atan(0.5 * slope))
    wedge = 2 * half
    if wedge < cfg.min_wedge_deg or wedge > cfg.max_wedge_deg:
        return f"taper angle {wedge:.1f}° outside [{cfg.min_wedge_deg:g}, {cfg.max_wedge_deg:g}]°"
    gap = float(np.min(np.linalg.norm(pix - tip, axis=1)))
    if gap > cfg.max_tip_gap_px:
        return f"taper tip {gap:.1f} px off the patch (max_tip_gap_px={cfg.max_tip_gap_px:g})"
    std = float(math.sqrt(var_s))
    if std > cfg.max_tip_std_px:
        return (f"tip too uncertain: predicted error {std:.2f} px > max_tip_std_px={cfg.max_tip_std_px:g} "
                "(taper too short or too few clean sections)")
    p = np.array([-a[1], a[0]])
    t1 = math.tan(math.radians(half))
    normals = [(-p - t1 * a) / math.hypot(1, t1), (p - t1 * a) / math.hypot(1, t1)]
    apex = pix[int(np.argmax((pix - c) @ a))]
    return Wedge(tip, a, wedge, (sig, sig), (len(k), len(k)), apex, tuple((tip, nn) for nn in normals), std)


def _strip_sections(patch: Patch, pix, c, a, length, c_in, cfg: WedgeConfig, window_frac: float, blocked, step,
                    noise=None):
    """Cross-sections of the patch every `step` px along the axis c + s·a, from 4 px beyond its tip
    back over `window_frac` of its length: (s, section points, section direction, (width, middle,
    ok) per section)."""
    p = np.array([-a[1], a[0]])
    sp, qp = (pix - c) @ a, (pix - c) @ p
    s_tip = float(sp.max())
    s_vals = s_tip + 4.0 - step * np.arange(int((window_frac * length + 4.0) / step))
    idx = np.round((s_tip + 4.0 - sp) / step).astype(int)
    inside = (idx >= 0) & (idx < len(s_vals))
    lo = np.full(len(s_vals), np.inf)
    hi = np.full(len(s_vals), -np.inf)
    np.minimum.at(lo, idx[inside], qp[inside])
    np.maximum.at(hi, idx[inside], qp[inside])
    have = np.isfinite(lo)
    q0 = float(np.median(qp))
    lo = np.where(have, lo, q0)
    hi = np.where(have, hi, q0)
    Q = c + s_vals[:, None] * a
    return s_vals, Q, p, coverage_sections(patch, Q, p, lo, hi, c_in, cfg, blocked, noise)


def _ramp_fit(dk: np.ndarray, wk: np.ndarray, span: float):
    """Brute-force fit of W = Wp·clip((d − d_tip)/(d_h − d_tip), 0, 1) to the widths `wk` at
    distances `dk`: (cost, d_tip, d_h, Wp), or None when the width does not grow from a tip.
    (Only the cells with d_h ≥ d_tip + 1 are evaluated: the others are never chosen.)"""
    dt_ = np.arange(-1.5, 0.5 * span, 0.25)
    dh_ = np.arange(-0.5, span, 0.25)
    it, ih = np.nonzero(dh_[None, :] >= dt_[:, None] + 1.0)           # the valid cells, in grid order
    if not it.size:
        return None
    DT, DH = dt_[it], dh_[ih]
    F = dk - DT[:, None]
    F /= np.maximum(DH - DT, 1e-3)[:, None]
    np.maximum(F, 0.0, out=F)
    np.minimum(F, 1.0, out=F)
    FF = np.einsum("ck,ck->c", F, F)
    WP = np.einsum("ck,k->c", F, wk) / np.maximum(FF, 1e-9)
    C2 = float(wk @ wk) - WP * WP * FF
    C2 = np.where((FF > 0) & (WP > 0), C2, np.inf)
    j = int(np.argmin(C2))
    return None if not np.isfinite(C2[j]) else (float(C2[j]), float(DT[j]), float(DH[j]), float(WP[j]))


def _occluded_end(mask, blocked, c, a, length, end_frac=0.15, pts=None):
    """Fraction of blocked pixels around the end of the patch that `a` points to (`pts`: the
    mask's pixels (x, y) in np.nonzero order, when known)."""
    if pts is None:
        ys, xs = np.nonzero(mask)
        pts = np.column_stack([xs, ys])
    s = (pts - c) @ a
    sel = s >= s.max() - end_frac * length
    end = np.zeros_like(mask, dtype=np.uint8)
    end[pts[sel, 1], pts[sel, 0]] = 1
    ring = (dilate(end, 3.0) > 0) & (mask == 0)
    return float(blocked[ring].mean()) if ring.any() else 0.0


def _tip_end(patch: Patch, blocked, toward):
    """Centroid, unit axis direction towards the tip end, and length of a tapered patch, or why
    there is no visible tip end.

    The tip end is the narrower end, unless that end is cut off by an occluder (`blocked`) and the
    other is not. With `toward` (a point in patch coordinates: the tool tip, for its shadow) the
    tip end must also be the end nearer that point; when it is not, the real tip is hidden next
    to the tool and the far end (a shadow's flat end) must not pass for it.
    """
    c, a, length = narrow_end(patch.mask)
    pts = None
    if blocked is not None or toward is not None:
        ys, xs = np.nonzero(patch.mask)
        pts = np.column_stack([xs, ys])
    if blocked is not None and _occluded_end(patch.mask, blocked, c, a, length, pts=pts) > \
            _occluded_end(patch.mask, blocked, c, -a, length, pts=pts) + _HIDDEN_END:
        a = -a                                     # that end is cut off by an occluder, not a tip
    if toward is not None:
        s = (pts - c) @ a
        ends = c + np.outer([s.max(), s.min()], a)
        d = np.linalg.norm(ends - np.asarray(toward, float), axis=1)
        if d[0] > d[1]:
            return "its tip end is hidden next to the tool (they nearly touch)"
    return c, a, length


_HIDDEN_END = 0.2            # fraction of the ring around a patch end on an occluder: that end is cut off


def find_taper(patch: Patch, cfg: WedgeConfig, window_frac: float, blocked: np.ndarray | None = None,
               sampling: str = "auto", toward=None, end=None, c_in=None) -> Wedge | str:
    """Geometric tip of a tapered patch (a shaft ending in a cone, or just a cone).

    Principal axis → narrow end → sections along whole pixel rows (or columns, for an axis nearer
    the rows) from beyond the tip back over `window_frac` of the patch (`grid_sections`) → the
    taper is the run of rows from the tip to where the width reaches the shaft's (95 % of the
    90th-percentile width), its far `exclude_base_frac` dropped → one line per side through the
    chord ends (`fit_grid_flanks`: straight least squares, or for an aliased image the
    half-pixel staircase it must produce) → their intersection. Rows follow the pixel grid so
    that a point-sampled renderer's steps are modelled exactly; a chord needs no perpendicular
    section to end on both flanks. (`end`, `c_in`: `_tip_end` and the interior colour, when known.)"""
    end = _tip_end(patch, blocked, toward) if end is None else end
    if isinstance(end, str):
        return end
    c, a, length = end
    rgb, mask, blk = patch.rgb, patch.mask, blocked
    swap = abs(a[0]) > abs(a[1])
    if swap:                                       # work with the axis nearer the columns
        rgb = rgb.transpose(1, 0, 2)
        mask = mask.T
        blk = None if blk is None else blk.T
        a, c = a[::-1].copy(), c[::-1].copy()
    ys, xs = np.nonzero(mask)
    pix = np.column_stack([xs, ys]).astype(float)
    sp = (pix - c) @ a
    tip_px = pix[int(np.argmax(sp))]
    dr = 1 if a[1] > 0 else -1                     # row step towards the tip
    n_back = int(math.ceil(window_frac * length * abs(a[1])))
    if n_back < cfg.min_flank_points:
        return f"patch too short ({length:.0f} px) for a taper"
    rows = int(tip_px[1]) + dr * (BEYOND_TIP_ROWS - np.arange(n_back + BEYOND_TIP_ROWS + 1))
    lo, hi = _row_bounds(ys, xs, tip_px, a, dr, rows)
    W, M, ok = grid_sections(rgb, rows, lo, hi, interior_colour(patch) if c_in is None else c_in, cfg, blk)
    use = ok & (W >= MIN_SECTION_WIDTH)
    _drop_beyond_tip(use)
    k_ok = np.flatnonzero(use)
    if k_ok.size < cfg.min_flank_points:
        return (f"only {int(k_ok.size)} clean cross-sections near the narrow end; need min_flank_points="
                f"{cfg.min_flank_points} (occluded, low contrast or cluttered)")
    k_end = _taper_end(k_ok, W)
    k_first = int(k_ok[0])
    k_end -= max(2.0, cfg.exclude_base_frac * (k_end - k_first))
    taper = k_ok[k_ok <= k_end]
    r = rows[taper].astype(float)
    tip_k = np.arange(max(0, k_first - 4), min(k_first + 3, len(rows)))
    tip_ok = ok[tip_k]
    xl, xr = (M - W / 2)[taper], (M + W / 2)[taper]
    res = _fit_row_flanks(r, xl, xr, cfg, sampling, rows[tip_k][tip_ok], W[tip_k][tip_ok], a)
    if isinstance(res, str):
        return res
    lines, tip, std, rms, n_pts, _model = res
    wedge, u, normals, pts = _row_wedge(lines, dr)
    if swap:
        tip, u, tip_px = tip[::-1].copy(), u[::-1].copy(), tip_px[::-1].copy()
        a = a[::-1].copy()
        normals = [v[::-1].copy() for v in normals]
        pts = [q[::-1].copy() for q in pts]
        pix = pix[:, ::-1]
    bad = _taper_reason(wedge, u, a, tip, tip_px, pix, std, len(r), cfg)
    if bad:
        return bad
    return Wedge(tip, u, wedge, rms, n_pts, tip_px, tuple(zip(pts, normals)), std)


def _row_bounds(ys, xs, tip_px, a, dr: int, rows: np.ndarray):
    """Per row: the mask's first and last column, or where the axis crosses a row without mask."""
    idx = (int(tip_px[1]) + BEYOND_TIP_ROWS * dr - ys) * dr
    inside = (idx >= 0) & (idx < len(rows))
    lo_v = np.full(len(rows), np.inf)
    hi_v = np.full(len(rows), -np.inf)
    np.minimum.at(lo_v, idx[inside], xs[inside].astype(float))
    np.maximum.at(hi_v, idx[inside], xs[inside].astype(float))
    have = np.isfinite(lo_v)
    axis_x = tip_px[0] + (rows - tip_px[1]) * a[0] / a[1]
    lo = np.where(have, lo_v, axis_x)
    hi = np.where(have, hi_v, axis_x)
    return lo, hi


def _drop_beyond_tip(use: np.ndarray) -> None:
    """Clear `use` beyond the tip end: from the mask's tip row, follow the clean rows wide enough
    for edges outwards (gaps of up to two rows, e.g. behind a background edge)."""
    k = BEYOND_TIP_ROWS
    while k > 0 and (use[k - 1] or (k > 2 and use[k - 3] and (use[k - 2] or k > 3 and use[k - 4]))):
        k -= 1
    while k < len(use) and not use[k]:
        k += 1
    use[:k] = False


def _taper_end(k_ok: np.ndarray, W: np.ndarray) -> float:
    """Row (counted from the tip) where the taper's width stops growing: a hinge W = w0 − β·max(k_j −
    k, 0) fitted to the chord lengths, the hinge k_j searched on a half-row grid."""
    kf, Wf = k_ok.astype(float), W[k_ok]
    KJ = np.arange(kf[0] + 2.0, kf[-1] + 0.5, 0.5)
    best = (np.inf, float(k_ok[-1]))
    if KJ.size:
        X = -np.maximum(KJ[:, None] - kf[None, :], 0.0)               # (nJ, n): W = w0 + β·X
        n_ = float(len(kf))
        sx, sxx = X.sum(axis=1), (X * X).sum(axis=1)
        sy, sxy = float(Wf.sum()), X @ Wf
        den = n_ * sxx - sx * sx
        beta = np.where(den > 1e-9, (n_ * sxy - sx * sy) / np.where(den > 1e-9, den, 1.0), 0.0)
        w0_ = (sy - beta * sx) / n_
        ssr = ((w0_[:, None] + beta[:, None] * X - Wf[None, :]) ** 2).sum(axis=1)
        ssr = np.where(beta > 0, ssr, np.inf)
        j = int(np.argmin(ssr))
        if np.isfinite(ssr[j]):
            best = (float(ssr[j]), float(KJ[j]))
    return best[1]


def _fit_row_flanks(r, xl, xr, cfg: WedgeConfig, sampling: str, tip_rows, tip_w, a):
    """`fit_grid_flanks` on the taper's rows; for straight (not aliased) edges again without the rows
    next to the tip, where blur rounds it."""
    res = fit_grid_flanks(r, xl, xr, cfg, sampling, tip_rows, tip_w)
    if isinstance(res, str):
        return res
    if res[5] == "area" and cfg.exclude_tip_px > 0:
        # straight edges (not aliased): the rows next to the tip, where blur rounds it, are left out
        far = np.abs(r - res[1][1]) * abs(a[1]) >= cfg.exclude_tip_px
        if far.sum() >= cfg.min_flank_points and not far.all():
            res2 = fit_grid_flanks(r[far], xl[far], xr[far], cfg, "area")
            if not isinstance(res2, str):
                res = res2
    return res


def _row_wedge(lines, dr: int):
    """Wedge geometry of two edge lines x = a·(r − r̄) + b in the working frame: angle between them,
    unit direction towards the tip, outward normals and a point on each."""
    dirs = [np.array([l[0], 1.0]) * dr for l in lines]
    dirs = [d / np.linalg.norm(d) for d in dirs]
    wedge = math.degrees(math.acos(float(np.clip(dirs[0] @ dirs[1], -1.0, 1.0))))
    u = dirs[0] + dirs[1]
    u /= np.linalg.norm(u)
    normals = [np.array([-1.0, lines[0][0]]), np.array([1.0, -lines[1][0]])]
    normals = [v / np.linalg.norm(v) for v in normals]
    pts = [np.array([l[1], l[2]]) for l in lines]
    return wedge, u, normals, pts


def _taper_reason(wedge, u, a, tip, tip_px, pix, std, n_rows: int, cfg: WedgeConfig) -> str:
    """Why the fitted flanks are not the taper's tip ("" when they are)."""
    if wedge < cfg.min_wedge_deg:
        return (f"no taper: the edges near the narrow end are parallel ({wedge:.1f}° < min_wedge_deg="
                f"{cfg.min_wedge_deg:g}); the tip is hidden, cut off or blunt")
    if wedge > cfg.max_wedge_deg:
        return f"taper flanks meet at {wedge:.1f}° > max_wedge_deg={cfg.max_wedge_deg:g}"
    if float(u @ a) < 0.5 or float((tip - tip_px) @ a) < -max(3.0, 0.2 * n_rows):
        return "taper flanks do not point along the patch's axis"
    gap = float(np.min(np.linalg.norm(pix - tip, axis=1)))
    if gap > cfg.max_tip_gap_px:
        return f"taper flanks meet {gap:.1f} px off the patch (max_tip_gap_px={cfg.max_tip_gap_px:g})"
    if std > cfg.max_tip_std_px:
        return (f"tip too uncertain: predicted error {std:.2f} px > max_tip_std_px={cfg.max_tip_std_px:g} "
                "(flanks seen only far from the tip, too few, or nearly parallel)")
    return ""
