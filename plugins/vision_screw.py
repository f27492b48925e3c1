"""OpenCV image-processing detectors for EXP-2 (the UR10 screwdriving cell, paper §EXP-2): the
screwdriver's tip and shaft axis, and each screw's head point and axis.

| detector          | points                          | angle (atan2(dv, du))                          |
|-------------------|---------------------------------|------------------------------------------------|
| `screwdriver_tip` | [tip]                           | —                                              |
| `shaft_axis`      | [band's tip-side end, far end]  | tip side → far side (up the tool)              |
| `screw_head`      | [head point]                    | —                                              |
| `screw_axis`      | [shank point, head point]       | shank → head (out of the platform)             |

Angles follow the ground-truth `projected_axis` detectors of rigs/screwcell_rendered_truth.yaml
(`tool_tip → tool_shaft`, `screwN_shank → screwN_head`): an aligned screwdriver points into the
screw, so its shaft angle equals the screw's axis angle in every view.

Colours (scene file sim/scenes/screwcell.yaml; defaults of the parameters):

| object              | RGB             | class                                                  |
|---------------------|-----------------|--------------------------------------------------------|
| marker band         | (25, 70, 225)   | HSV (100, 120, 40) – (130, 255, 255)                   |
| shaft, tip, shank   | (165, 165, 170), (120, 120, 125), (105, 105, 100) | grey: max−min of RGB ≤ 16, max ≤ 195 |
| screw head (brass)  | (210, 165, 50)  | HSV (10, 110, 40) – (35, 255, 255)                     |
| platform (plywood)  | (214, 190, 150) | chroma ≥ 29 even in shadow: never grey, never brass    |
| background          | (200, 205, 212) | brighter than 195: never grey                          |

How they work (geometry in `vision_screw_core`):

- Screwdriver: the largest band patch gives a first axis; the grey/blue "tool" pixels are followed
  beyond both band ends — on the tip's side the shaft ends after low / (high − low) of
  `band_from_tip_mm` band lengths (70 / 50 = 1.4, the same in every view: band and shaft are
  foreshortened alike; ± `tip_distance_tolerance`), on the flange side it runs on into the holder
  or out of the image. The axis is a robust line fit through the chord middles of shaft and band
  along whole pixel rows (columns for a near-horizontal shaft) over the whole visible length, from
  the taper to the holder. The tip is the blunt end (radius `tip_point_radius_mm`) of a taper
  symmetric about that axis: the average over all (end, flank slope) pairs whose silhouette
  classifies every pixel centre near the tip as the image does — an exact use of a point-sampled
  image — with the flank slope searched within `taper_slope_tolerance` of the one the tip's shape
  (`tip_length_mm`, `shaft_radius_mm`) predicts from the band's foreshortened length; the end's
  disc, seen as an ellipse, is allowed for.
- Screws: heads are the brass patches (pieces split by the shaft in front joined across it,
  `merge_gap_px`);
  which one is this screw is chosen per camera (`near`: the head nearest an approximate image
  position, as fractions of the image size; or `index` in an `order`, e.g. the 2nd from the left).
  The shank is the grey patch touching the head below it that is not connected to the marker
  band. A silhouette model of the screw — cylinder head under an oblate dome
  (`head_radius_mm`, `head_height_mm`, `dome_height_mm`) on a shank (`shank_radius_mm`), weak
  perspective — is fitted to the outline by robust least squares (head point, axis angle, px/mm,
  view foreshortening, shank point, and the shear and foreshortening of the ellipse where the
  shank meets the platform, with weak priors; the exposed length within `exposed_mm`), then
  refined on the pixel centres near the outline (each must fall on its own side of the model's
  outline); outline pieces against the screwdriver are left out, so a shaft in front of the head,
  or the tip on it, does not move the fit. Only the ratios of the dimensions matter (the image
  scale is fitted).

`confidence`: exp(−σ/0.25 px) for the tip (σ = spread of the consistent tip positions),
exp(−rms/0.5 px) for the axis and screw fits (rms of the outline residuals).

Not found (with the reason) when the image is missing, the band or the head is not in the image
or touches its border, the tip runs out of the image or is hidden (the shaft does not end where
the band says it must), the screw's outline is mostly hidden, its shank is not visible
(`screw_axis`), or the fit is poor — never a guess.

Accuracy on rendered frames (`python benchmarks/screw_detectors.py`: 20 poses per image size and
camera angle 60/90/120°, half approaching, half aligned 1–6 mm over a screw, both views, point-sampled
TinyRenderer images, no noise):

| detector          | 320×240 median / p95     | 640×480 median / p95     |
|-------------------|--------------------------|--------------------------|
| `screwdriver_tip` | 0.16–0.18 / ≤ 0.36 px    | 0.12–0.14 / ≤ 0.36 px    |
| `shaft_axis`      | 0.02–0.03 / ≤ 0.16°      | 0.005–0.01 / ≤ 0.12°     |
| `screw_head`      | 0.10–0.11 / ≤ 0.31 px    | 0.08–0.09 / ≤ 0.17 px    |
| `screw_axis` pt.  | 0.24–0.26 / ≤ 0.55 px    | 0.21–0.25 / ≤ 0.69 px    |
| `screw_axis` ang. | 0.64–0.81 / ≤ 2.9°       | 0.23–0.26 / ≤ 0.96°      |

The screw angle is bounded by the pixel grid: at 320×240 the shank is 4 px wide and 5–8 px long
and its straight edges show their sub-pixel position only where they step, so a near-vertical
shank is placed to ±0.25 px at each end; use 640×480 where the screw axes matter. A shaft passing
right next to another screw's head hides part of that head's outline (up to ~7° at 320×240).
Time per frame (median): ~9 ms for the screwdriver (tip and axis share one fit per frame) and
~50 ms per screw (head and axis share one fit) at 320×240; ~20 ms and ~75 ms at 640×480. In the
rendered cell a screw-driving tree (orientation, point, orientation servo; 0.5 px / 0.2°
tolerances) on these detectors left the tip 0.38 mm from the head and the axis 1.3° off at
320×240, 0.24 mm and 0.2° at 640×480 (engagement needs 0.5 mm and 1°).

Limits. The images must be sharp: a blurred or anti-aliased image (blur ≥ 0.5 px, supersampling)
thins the taper's last pixels below the grey class and the tip is then found ~0.5–1 px short or not
at all (the axis is unaffected). The tip's end of the shaft must be seen against something not grey
(platform, brass, the background); a tip in front of a grey shank is not found. The shank point sits
at the centre of the sheared ellipse where the shank meets the platform; its shear and
foreshortening are fitted with weak priors (an upright screw's), good to ~0.5–0.9 px for the
screw tilted 20°.
"""
from __future__ import annotations

import math
from typing import Literal

import cv2
import numpy as np
from pydantic import BaseModel, ConfigDict, Field, model_validator

from uibvs_bt.interfaces import Detection, Frame, RigContext, validate_params

from . import vision_screw_core as sc
from .vision import HSV, _check_hsv_pair

BAND_HSV = ((100, 120, 40), (130, 255, 255))
HEAD_HSV = ((10, 110, 40), (35, 255, 255))
_TIP_CONFIDENCE_PX = 0.25
_FIT_CONFIDENCE_PX = 0.5


def _frame_rgb(frame: Frame, name: str) -> np.ndarray | str:
    img = getattr(frame, "image", None)
    cam = getattr(frame, "camera", "?")
    if img is None:
        return (f"{name} needs an image, but the frame from camera {cam!r} has none (a projective camera gives "
                "only projections; use a rendered or real camera)")
    img = np.asarray(img)
    if img.ndim != 3 or img.shape[2] != 3 or img.dtype != np.uint8:
        return f"{name}: expected an RGB uint8 image (H, W, 3), got {img.dtype} {img.shape} from {cam!r}"
    if min(img.shape[:2]) < 16:
        return f"{name}: image {img.shape[1]}x{img.shape[0]} is too small"
    return img


class _Cache:
    """The last few fits per image, so that e.g. `screwdriver_tip` and `shaft_axis` on the same
    frame fit once. Holds the image itself, so an entry can never match another array."""

    def __init__(self, size: int = 8):
        self.size = size
        self.entries: list[tuple[np.ndarray, object, object]] = []

    def get(self, img, key, compute):
        for im, k, v in self.entries:
            if im is img and k == key:
                return v
        v = compute()
        self.entries.append((img, key, v))
        del self.entries[:-self.size]
        return v


_CACHE = _Cache()


def _hsv(img):
    return _CACHE.get(img, "hsv", lambda: cv2.cvtColor(np.ascontiguousarray(img), cv2.COLOR_RGB2HSV))


# -- the screwdriver ---------------------------------------------------------------------------------------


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
        _check_hsv_pair("band_hsv_low", self.band_hsv_low, "band_hsv_high", self.band_hsv_high)
        lo, hi = self.band_from_tip_mm
        if not 0 < lo < hi:
            raise ValueError(f"band_from_tip_mm: expected 0 < low < high, got {list(self.band_from_tip_mm)}")
        if self.tip_point_radius_mm >= self.shaft_radius_mm:
            raise ValueError(f"tip_point_radius_mm ({self.tip_point_radius_mm}) must be below shaft_radius_mm "
                             f"({self.shaft_radius_mm})")
        return self

    def config(self) -> sc.ToolConfig:
        return sc.ToolConfig(band_hsv=(tuple(self.band_hsv_low), tuple(self.band_hsv_high)),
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

    def fit(self, frame: Frame) -> sc.ToolFit | str:
        img = _frame_rgb(frame, self.name)
        if isinstance(img, str):
            return img
        return _CACHE.get(img, self._key, lambda: sc.fit_screwdriver(np.ascontiguousarray(img), self.cfg,
                                                                      _hsv(img)))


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
        conf = math.exp(-fit.axis_rms_px / _FIT_CONFIDENCE_PX)
        return Detection(True, fit.band_ends.copy(), angle=fit.angle, confidence=float(conf))


# -- screws ------------------------------------------------------------------------------------------------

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
        _check_hsv_pair("head_hsv_low", self.head_hsv_low, "head_hsv_high", self.head_hsv_high)
        _check_hsv_pair("band_hsv_low", self.band_hsv_low, "band_hsv_high", self.band_hsv_high)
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

    def config(self) -> sc.ScrewConfig:
        shape = sc.ScrewShape(self.head_radius_mm, self.head_height_mm, self.dome_height_mm, self.shank_radius_mm,
                              tuple(self.exposed_mm))
        return sc.ScrewConfig(head_hsv=(tuple(self.head_hsv_low), tuple(self.head_hsv_high)),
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

    def _fit(self, img: np.ndarray, camera: str) -> sc.ScrewFit | str:
        hsv = _hsv(img)
        cfg = self.cfg
        occluder = sc.grey_mask(img, cfg.grey_max_chroma, cfg.grey_max_value) | sc.hsv_box(hsv, *cfg.band_hsv)
        groups = sc.head_groups(sc.hsv_box(hsv, *cfg.head_hsv), cfg.min_head_area_px, cfg.merge_gap_px, occluder)
        if not groups:
            return (f"no screw-head patch (HSV {cfg.head_hsv[0]}–{cfg.head_hsv[1]}, ≥ min_head_area_px="
                    f"{cfg.min_head_area_px} px) in the image")
        head = self._select(groups, camera, img.shape[:2])
        if isinstance(head, str):
            return head
        # the shank is optional here (screw_head works without it); screw_axis checks it after
        return sc.fit_screw(np.ascontiguousarray(img), head, cfg, hsv, need_shank=False)

    def fit(self, frame: Frame) -> sc.ScrewFit | str:
        img = _frame_rgb(frame, self.name)
        if isinstance(img, str):
            return img
        cam = str(getattr(frame, "camera", ""))
        return _CACHE.get(img, self._key + (cam,), lambda: self._fit(img, cam))


class ScrewHead(_ScrewDetector):
    """Screw head point (EXP-2): top of the dome, from a head-and-shank silhouette model fitted to the outline."""

    class Params(_ScrewParams):
        pass

    name = "screw_head"

    def detect(self, frame: Frame) -> Detection:
        fit = self.fit(frame)
        if isinstance(fit, str):
            return Detection.not_found(f"{self.name}: {fit}")
        return Detection(True, fit.head[None, :].copy(), confidence=float(math.exp(-fit.rms_px / _FIT_CONFIDENCE_PX)))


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
        conf = math.exp(-fit.rms_px / _FIT_CONFIDENCE_PX)
        return Detection(True, fit.points, angle=fit.angle, confidence=float(conf))


__all__ = ["ScrewdriverTip", "ShaftAxis", "ScrewHead", "ScrewAxis"]
