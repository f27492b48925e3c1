"""`screw_head` and `screw_axis`: a screw's head point and axis from a head-and-shank silhouette
model fitted to its outline, one fit per frame shared by both."""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import cv2
import numpy as np
from pydantic import BaseModel, ConfigDict, Field, model_validator

from uibvs_bt.interfaces import Detection, Frame, RigContext, validate_params

from ..geometry.masks import components_with_centroids, grey_mask, hsv_box
from .common import BAND_HSV, check_hsv_pair, FIT_CONFIDENCE_PX, HEAD_HSV, HSV
from .fit_cache import CACHE, cached_hsv, frame_image


Order = Literal["left_to_right", "right_to_left", "top_to_bottom", "bottom_to_top"]


class _ScrewParams(BaseModel):
    model_config = ConfigDict(extra="forbid")

    near: dict[str, tuple[float, float]] = Field(
        default_factory=dict, description="per camera name: approximate image position of this screw's head as "
                                          "[fraction of the width, fraction of the height] ([0.5, 0.5] = image "
                                          "centre); the head nearest to it is this screw")
    max_offset_frac: float = Field(0.12, gt=0.0, le=1.5, description="with `near`: the nearest head must be within "
                                   "this fraction of the image diagonal of it")
    index: int | None = Field(None, ge=1, description="for cameras not in `near`: take the index-th head (1 = "
                                                      "first) in `order`")
    order: Order = Field("left_to_right", description="with `index`: order of the heads by their centre")
    head_hsv_low: HSV = Field(HEAD_HSV[0], description="lower corner of the screw heads' HSV range")
    head_hsv_high: HSV = Field(HEAD_HSV[1], description="upper corner of the screw heads' HSV range")
    grey_max_chroma: float = Field(16.0, gt=0.0, le=255.0, description="shank pixels: max − min of R, G, B at "
                                                                       "most this (levels)")
    grey_max_value: float = Field(195.0, gt=0.0, le=255.0, description="shank pixels: max of R, G, B at most this")
    band_hsv_low: HSV = Field(BAND_HSV[0], description="lower HSV corner of the screwdriver's marker band (grey "
                                                       "pixels connected to it are the screwdriver, not a shank)")
    band_hsv_high: HSV = Field(BAND_HSV[1], description="upper HSV corner of the marker band")
    min_head_area_px: int = Field(12, ge=3, description="head patches smaller than this (px) are ignored")
    min_shank_area_px: int = Field(4, ge=1, description="screw_axis: fewer visible shank pixels = not found")
    merge_gap_px: int = Field(6, ge=0, le=30, description="head patches up to this far apart (px) across "
                                                          "screwdriver-coloured pixels are one head (split by the "
                                                          "shaft in front of it)")
    head_radius_mm: float = Field(7.0, gt=0.0, description="screw head radius (only ratios of the dimensions "
                                                           "matter)")
    head_height_mm: float = Field(4.5, gt=0.0, description="head height, underside to the head point (top of "
                                                           "the dome)")
    dome_height_mm: float = Field(1.8, ge=0.0, description="height of the head's domed top (0 = flat)")
    shank_radius_mm: float = Field(3.0, gt=0.0, description="shank radius")
    exposed_mm: tuple[float, float] = Field((10.0, 20.0), description="[min, max] length of the screw's axis from "
                                            "the platform surface to the head point, over its driving (a soft "
                                            "bound of the fit)")
    max_rms_px: float = Field(0.6, gt=0.0, description="not found when the outline's rms distance to the fitted "
                                                       "model exceeds this (px)")
    min_head_edges: int = Field(12, ge=6, description="visible head-outline points (pixel boundaries) the fit "
                                                      "needs")

    @model_validator(mode="after")
    def _check(self):
        check_hsv_pair("head_hsv_low", self.head_hsv_low, "head_hsv_high", self.head_hsv_high)
        check_hsv_pair("band_hsv_low", self.band_hsv_low, "band_hsv_high", self.band_hsv_high)
        if not self.near and self.index is None:
            raise ValueError("say which screw: give `near` (per camera, e.g. {overhead: [0.5, 0.76], side: "
                             "[0.63, 0.62]}) and/or `index` with `order`")
        for cam, (fu, fv) in self.near.items():
            if not (0.0 <= fu <= 1.0 and 0.0 <= fv <= 1.0):
                raise ValueError(f"near.{cam}: expected fractions of the image size in 0..1, got [{fu}, {fv}]")
        if self.dome_height_mm >= self.head_height_mm:
            raise ValueError(f"dome_height_mm ({self.dome_height_mm}) must be below head_height_mm "
                             f"({self.head_height_mm})")
        lo, hi = self.exposed_mm
        if not self.head_height_mm < lo < hi:
            raise ValueError(f"exposed_mm: expected head_height_mm ({self.head_height_mm}) < min < max, got "
                             f"{list(self.exposed_mm)}")
        if self.shank_radius_mm >= self.head_radius_mm:
            raise ValueError(f"shank_radius_mm ({self.shank_radius_mm}) must be below head_radius_mm "
                             f"({self.head_radius_mm})")
        return self

    def config(self) -> ScrewConfig:
        shape = ScrewShape(self.head_radius_mm, self.head_height_mm, self.dome_height_mm, self.shank_radius_mm,
                              tuple(self.exposed_mm))
        return ScrewConfig(head_hsv=(tuple(self.head_hsv_low), tuple(self.head_hsv_high)),
                              grey_max_chroma=self.grey_max_chroma, grey_max_value=self.grey_max_value,
                              band_hsv=(tuple(self.band_hsv_low), tuple(self.band_hsv_high)),
                              min_head_area_px=self.min_head_area_px, min_shank_area_px=self.min_shank_area_px,
                              merge_gap_px=self.merge_gap_px, shape=shape, max_rms_px=self.max_rms_px,
                              min_head_edges=self.min_head_edges)


_ORDER_KEY = {"left_to_right": lambda c: c[0], "right_to_left": lambda c: -c[0],
              "top_to_bottom": lambda c: c[1], "bottom_to_top": lambda c: -c[1]}


class _ScrewDetector:
    name = "screw"

    def __init__(self, params=None, context: RigContext | None = None):
        self.params = validate_params(type(self), params)
        self.cfg = self.params.config()
        p = self.params
        self._key = ("screw", repr(self.cfg),
                     repr((sorted(p.near.items()), p.max_offset_frac, p.index, p.order)))

    def _select(self, groups, camera: str, shape) -> np.ndarray | str:
        p = self.params
        H, W = shape
        if camera in p.near:
            fu, fv = p.near[camera]
            target = np.array([fu * (W - 1), fv * (H - 1)])
            d = [float(np.linalg.norm(g[1] - target)) for g in groups]
            i = int(np.argmin(d))
            lim = p.max_offset_frac * math.hypot(W, H)
            if d[i] > lim:
                return (f"no screw head within {lim:.0f} px of near.{camera} = [{fu:g}, {fv:g}] (nearest "
                        f"{d[i]:.0f} px away)")
            return groups[i][0]
        if p.index is None:
            return f"no `near` position for camera {camera!r} (have: {', '.join(p.near) or 'none'}) and no `index`"
        ranked = sorted(groups, key=lambda g: _ORDER_KEY[p.order](g[1]))
        if p.index > len(ranked):
            return f"index {p.index} ({p.order}) but only {len(ranked)} screw heads in view"
        return ranked[p.index - 1][0]

    def _fit(self, img: np.ndarray, camera: str) -> ScrewFit | str:
        hsv = cached_hsv(img)
        cfg = self.cfg
        occluder = grey_mask(img, cfg.grey_max_chroma, cfg.grey_max_value) | hsv_box(hsv, *cfg.band_hsv)
        groups = head_groups(hsv_box(hsv, *cfg.head_hsv), cfg.min_head_area_px, cfg.merge_gap_px, occluder)
        if not groups:
            return (f"no screw-head patch (HSV {cfg.head_hsv[0]}–{cfg.head_hsv[1]}, ≥ min_head_area_px="
                    f"{cfg.min_head_area_px} px) in the image")
        head = self._select(groups, camera, img.shape[:2])
        if isinstance(head, str):
            return head
        # the shank is optional here (screw_head works without it); screw_axis checks it after
        return fit_screw(np.ascontiguousarray(img), head, cfg, hsv, need_shank=False)

    def fit(self, frame: Frame) -> ScrewFit | str:
        img = frame_image(frame, self.name)
        if isinstance(img, str):
            return img
        cam = str(getattr(frame, "camera", ""))
        return CACHE.get(img, self._key + (cam,), lambda: self._fit(img, cam))


class ScrewHead(_ScrewDetector):
    """Screw head point (EXP-2): top of the dome, from a head-and-shank silhouette model fitted to the outline."""

    class Params(_ScrewParams):
        pass

    name = "screw_head"

    def detect(self, frame: Frame) -> Detection:
        fit = self.fit(frame)
        if isinstance(fit, str):
            return Detection.not_found(f"{self.name}: {fit}")
        return Detection(True, fit.head[None, :].copy(), confidence=float(math.exp(-fit.rms_px / FIT_CONFIDENCE_PX)))


class ScrewAxis(_ScrewDetector):
    """Screw axis (EXP-2): [shank point on the platform, head point], angle shank -> head, by silhouette fit."""

    class Params(_ScrewParams):
        pass

    name = "screw_axis"

    def detect(self, frame: Frame) -> Detection:
        fit = self.fit(frame)
        if isinstance(fit, str):
            return Detection.not_found(f"{self.name}: {fit}")
        if fit.n_shank_px < self.cfg.min_shank_area_px:
            return Detection.not_found(f"{self.name}: screw shank not visible ({fit.n_shank_px} px < "
                                       f"min_shank_area_px={self.cfg.min_shank_area_px}; hidden or merged with the "
                                       "screwdriver)")
        conf = math.exp(-fit.rms_px / FIT_CONFIDENCE_PX)
        return Detection(True, fit.points, angle=fit.angle, confidence=float(conf))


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
    labels, stats, _ = components_with_centroids(head_mask, 1)
    if len(stats) == 0:
        return []
    h8 = head_mask.astype(np.uint8)
    grown = cv2.dilate(h8, np.ones((3, 3), np.uint8)) > 0
    if merge_gap > 0 and through is not None:
        k = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * merge_gap + 1, 2 * merge_gap + 1))
        grown |= (cv2.dilate(h8, k) > 0) & through
    glabels, gstats, _ = components_with_centroids(grown, 1)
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
    head_c = np.array([us.mean() - cx0, vs.mean() - cy0])
    parts = _shank_and_tool(rgb[crop], hsv[crop], hd, head_c, size, cfg, need_shank)
    if isinstance(parts, str):
        return parts
    shank, tool, band, n_shank = parts
    screw = hd | shank
    occl = cv2.dilate((tool | band).astype(np.uint8), np.ones((3, 3), np.uint8)) > 0
    pts, cls = _boundary(screw, hd, shank, occl)
    n_head = int(np.sum(cls <= 1))
    n_sh = int(np.sum(cls == 2))
    if n_head < cfg.min_head_edges:
        return f"only {n_head} visible head-outline points (need {cfg.min_head_edges}; head hidden?)"
    pts = pts + np.array([cx0, cy0], float)
    head_c = head_c + np.array([cx0, cy0])
    p, lo, hi, resid = _fit_outline(pts, cls, n_sh, us, vs, head_c, shank, n_shank, (cx0, cy0), cfg.shape, debug)
    r = resid(p)[:len(pts)]
    inl = np.abs(r) < 0.75
    rms = float(np.sqrt(np.mean(r[inl] ** 2))) if inl.any() else math.inf
    if rms > cfg.max_rms_px or inl.mean() < 0.9:
        return (f"screw silhouette does not fit the head/shank model (rms {rms:.2f} px, {100 * inl.mean():.0f} % "
                f"of {len(r)} outline points within 0.75 px)")
    p = _refine_on_pixels(p, hd, shank, occl, np.array([cx0, cy0], float), cfg.shape, lo, hi, use_shank=n_sh > 0)
    vhat = np.array([math.cos(p[2]), math.sin(p[2])])
    ph = p[:2].copy()
    return ScrewFit(head=ph, shank=ph + p[5] * vhat, angle=float(math.atan2(vhat[1], vhat[0])),
                    scale_px_mm=float(math.exp(p[3])), foreshortening=float(p[4]), rms_px=rms,
                    n_head_edges=n_head, n_shank_edges=n_sh, n_shank_px=n_shank)


def _shank_and_tool(rgb: np.ndarray, hsv: np.ndarray, hd: np.ndarray, head_c: np.ndarray, size: int,
                    cfg: ScrewConfig, need_shank: bool):
    """In the crop around the head `hd` (centre `head_c`): the shank's pixels, the screwdriver's
    (grey pixels connected to the marker band; never the shank), the band's, and the number of
    shank pixels (0 when too few and not needed) — or why the shank is missing."""
    grey = grey_mask(rgb, cfg.grey_max_chroma, cfg.grey_max_value)
    band = hsv_box(hsv, *cfg.band_hsv)
    glab, gstats, gcent = components_with_centroids(grey | band, 1)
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
    return shank, tool, band, n_shank


def _fit_outline(pts, cls, n_sh: int, us, vs, head_c, shank, n_shank: int, crop_xy, shp: ScrewShape,
                 debug: dict | None):
    """Robust least-squares fit of the silhouette model to the outline points `pts` (classes `cls`),
    from three starting foreshortenings: (parameters, lower and upper bounds, residual function)."""
    cx0, cy0 = crop_xy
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
    from scipy.optimize import least_squares         # here: 0.7 s to import, only fits need it
    sol = None
    for qs in (0.3, 0.55, 0.8):
        cand = least_squares(resid, start(qs), jac=_batch_jac(resid_batch, lo, hi), bounds=(lo, hi),
                             loss="soft_l1", f_scale=0.35, x_scale="jac", max_nfev=100, ftol=1e-5, xtol=1e-5)
        if sol is None or cand.cost < sol.cost:
            sol = cand
    return sol.x, lo, hi, resid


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

    from scipy.optimize import least_squares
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
