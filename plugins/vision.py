"""OpenCV image-processing detectors for EXP-1 (paper §IP): colour-patch centroid, cone vertex,
tapered tip (the forceps' tip and, in shadow mode, its shadow's) and blade centre.

Every detector takes a `Frame` with an RGB uint8 image and returns one sub-pixel point (u, v)
with (0, 0) the centre of the top-left pixel, or `Detection.not_found(reason)` when the image is
missing, the target is missing or too small, or its geometry does not hold — never a guess.
HSV ranges use OpenCV's convention (H 0–179, S and V 0–255; ranges that wrap past 179 are not
supported); the defaults match the EXP-1 scene colours (`color_centroid` defaults to the cone's):

| object  | RGB            | HSV (OpenCV)    | default range                   |
|---------|----------------|-----------------|---------------------------------|
| cone    | (230, 200, 30) | (25, 222, 230)  | (15, 100, 60) – (35, 255, 255)  |
| blade   | (190, 50, 170) | (154, 188, 190) | (135, 80, 50) – (172, 255, 255) |
| forceps | (60, 70, 95)   | (111, 94, 95)   | (95, 45, 15) – (130, 255, 200)  |
| tray    | (215, 205, 185)| (20, 36, 215)   | (5, 8, 40) – (35, 90, 255)      |

How each works (geometry in `vision_core`). Coverage — the fraction of a pixel the object covers —
comes from the colours: by default (`shaded`) a pixel is split into the object's chromaticity at
any brightness plus the local background, so a lit-and-shaded 3-D object (the rendered cone,
blade and forceps) has coverage 1 on its dark and bright sides alike and exactly the blurred
fraction at its edges; where the object's and background's chromaticities are alike (a shadow on
its own surface) one flat inside colour is used.

- `ColorPatchCentroid`, `BladeCentre` (method `moments`): moments of the largest patch, its
  boundary pixels weighted by their colour-interpolated coverage. `BladeCentre` method
  `min_area_rect`: centre of `cv2.minAreaRect` of the patch's contour (~0.2 px).
- `BladeCentre` (method `top_edge`, the default): the middle of the plate's top (cutting) edge,
  i.e. of its top face. Plate patches split by the tool are merged; the outline's four sides
  (convex hull → quadrilateral) are refined to sub-pixel lines from coverage profiles (tool pixels,
  `occluder_hsv_*`, are not edges; a profile whose outer end is still plate-coloured is not used),
  reaching as far off each rough side as the hull strays from it, then once more between the
  fitted lines' corners (the quadrilateral cuts the outline's short top- and end-face sides, whose
  width in px grows with the image size); the top face's centre line is the upper side moved
  inwards by half the width of the lit top-face band (fitted from the brightness across the side,
  over a depth of a quarter of the plate's image height, at least 6 px; 0 when seen edge-on); its
  crossings with the two end sides are projected to their 3-D middle with the long sides'
  vanishing point. A box shows one end face: that end's side is the back edge and the
  other the front edge, and the midpoint of the centre line's crossings with them is still the
  top face's middle. An end hidden (e.g. by the forceps in front) is not found.
- `ConeVertex`: largest patch → contour → `cv2.HoughLinesWithAccumulator` on it → straight
  edges (supports traversed in one direction) → valid corners → the corner about whose bisector
  the silhouette is mirror-symmetric (any half-angle; ties go to the corner whose weaker line is
  longer — a cone's flanks are long, the lines approximating an elliptical base are short — then
  to the rounded tip's gap) → each flank refined by total least squares on sub-pixel edge points
  from cross-sections, skipping `exclude_tip_px` and `exclude_tip_gap_frac` × the rounded apex's
  gap from the apex and the far `exclude_base_frac` → intersection = the geometric vertex beyond
  the rounded apex. On an aliased (point-sampled) image the vertex is refined from sections along
  whole pixel rows (the staircase model below) when the cone's axis is within 35° of the grid.
  `angle` = direction it points.
- `TaperTip`: largest tool-coloured patch (or, `mode: shadow`, the surface pixels darker than
  `shadow_ratio` × the local median surface brightness, the tool's pixels excluded, the patch
  nearest the tool's tip; an end cut off by another object is not the tip) → principal axis →
  narrow end → sections along whole pixel rows (columns for an axis nearer the rows) from beyond
  the mask's tip (a faint tip is longer than its mask) back into the shaft → the taper ends where
  a hinge (ramp, then constant) fitted to the chord lengths levels off → one line per side through
  the chord ends → intersection. Straight least-squares lines for an anti-aliased image; for an
  aliased one (a renderer sampling pixel centres: edges then sit on a half-pixel staircase, and a
  near-vertical edge's sub-pixel position shows only where it steps) the lines are the centroid of
  all line pairs that reproduce the staircase and the pixel counts of the rows at the tip
  (`fit_grid_flanks`, chosen when it explains the edges markedly better). In shadow mode a taper
  too short for two flank lines (a shadow's, only a few pixels long) is fitted as mirror-symmetric
  about the strip behind it (`symmetric`), whichever of the two predicts the smaller error.

`confidence` of the tip detectors is exp(−σ/0.25 px) with σ the predicted standard error of the
tip (line-fit scatter and lever arm, or the spread of the staircase-consistent lines);
σ > `max_tip_std_px` is not found.

Measured on synthetic images (anti-aliased shapes, blur σ 0.5–0.9 px, noise σ 2, see
tests/test_vision_detectors.py): cone vertex median 0.04 px, max 0.19 px over 60 cones (rounded
apex 3–7 px from the vertex); centroid ≤ 0.05 px; blade top-edge middle of a shaded box median
0.05 px, max 0.10 px; forceps tip median 0.14 px, max 0.54 px; shadow tip median 0.14 px, max
0.29 px. On rendered dissector frames (pybullet TinyRenderer, no anti-aliasing, 320×240 and
640×480, noise 0/2, blur 0/0.7; `python benchmarks/detectors.py`): cone vertex median ≤ 0.25 px,
p95 ≤ 0.6 px; forceps tip median ≤ 0.38 px, p95 ≤ 0.76 px in the side view (overhead p95 up to
1.2 px, and at 320×240 8–38 % not found where the tip is seen against the blade or crossing its
edges); blade top-edge middle median ≤ 0.32 px, p95 ≤ 0.61 px at 320×240 and median ≤ 0.28 px,
p95 ≤ 0.51 px at 640×480 (960×720, 6 frames per goal: median ≤ 0.30 px, p95 ≤ 0.43 px) — mostly
along the edge, where its end sides, near-vertical, are placed to ±0.5 px only in an aliased
image; shadow tip median 0.5–1.0 px — the rendered shadow itself lies ~0.7 px off the geometric
one and within ~1 mm of contact loses its tip to the shadow map.

Limits: the silhouette must show the flanks — a cone seen nearly along its axis (e.g. an
upright cone from a camera < 90° − half-angle off vertical) has its vertex inside the base
ellipse and is reported not found. `edge_window_px` must exceed 1 + 3σ of the blur (penumbra
included). Colours are assumed to mix linearly (blur/anti-aliasing in the stored pixel values);
a strong gamma between optical blur and the stored image biases edges slightly. An object
closer to the tool's flank than the blur (its own shadow running alongside it) cannot be told
apart by colour: the tool tip drifts by up to ~1.5 px before its cross-sections are rejected.
In an aliased image an edge exactly along a pixel row or column has no observable sub-pixel
position (±0.5 px); a slender taper's tip is then known to ~0.2–0.3 px (median) at best.
"""
from __future__ import annotations

import math
from typing import Literal

import cv2
import numpy as np
from pydantic import BaseModel, ConfigDict, Field, model_validator

from uibvs_bt.interfaces import Detection, Frame, RigContext, validate_params

from . import vision_core as vc

HSV = tuple[int, int, int]

CONE_HSV = ((15, 100, 60), (35, 255, 255))
BLADE_HSV = ((135, 80, 50), (172, 255, 255))
FORCEPS_HSV = ((95, 45, 15), (130, 255, 200))
TRAY_HSV = ((5, 8, 40), (35, 90, 255))
_CONFIDENCE_SCALE_PX = 0.25   # confidence = exp(−predicted tip error / this)


def _check_hsv_pair(low_name: str, low: HSV, high_name: str, high: HSV) -> None:
    for name, v in ((low_name, low), (high_name, high)):
        if not 0 <= v[0] <= 179:
            raise ValueError(f"{name}: hue {v[0]} outside 0–179 (OpenCV HSV)")
        for ch, x in zip("SV", v[1:]):
            if not 0 <= x <= 255:
                raise ValueError(f"{name}: {ch} {x} outside 0–255")
    for ch, lo, hi in zip("HSV", low, high):
        if lo > hi:
            raise ValueError(f"{low_name} must be ≤ {high_name} in every channel, but {ch}: "
                             f"{low_name}={lo} > {high_name}={hi} (hue ranges that wrap past 179 "
                             "are not supported)")


class _PatchParams(BaseModel):
    model_config = ConfigDict(extra="forbid")

    hsv_low: HSV = Field(CONE_HSV[0], description="lower corner of the HSV range (H 0–179, S, V 0–255)")
    hsv_high: HSV = Field(CONE_HSV[1], description="upper corner of the HSV range (H 0–179, S, V 0–255)")
    min_area_px: int = Field(30, ge=1, description="largest patch smaller than this (px) = not found")
    open_px: int = Field(0, ge=0, description="morphological opening diameter (px) against specks; 0 = off")
    close_px: int = Field(0, ge=0, description="morphological closing diameter (px) to fill gaps; 0 = off")

    @model_validator(mode="after")
    def _hsv_order(self):
        _check_hsv_pair("hsv_low", self.hsv_low, "hsv_high", self.hsv_high)
        return self


class _TipParams(_PatchParams):
    exclude_tip_px: float = Field(3.0, ge=0.0, description="cross-sections closer than this to the extreme "
                                                           "apex (px) are not used for the flank fits")
    exclude_base_frac: float = Field(0.15, ge=0.0, lt=0.9, description="far end of each flank (fraction of "
                                                                        "its length from the tip) not used")
    edge_window_px: float = Field(5.0, ge=1.5, le=15.0, description="background margin sampled beyond each "
                                                                     "edge (px); ≥ 1 + 3 × blur σ (incl. penumbra)")
    max_tip_gap_px: float = Field(15.0, gt=0.0, description="the flank intersection must lie this close "
                                                            "to the patch (px)")
    min_wedge_deg: float = Field(4.0, gt=0.0, lt=180.0, description="narrowest angle between the flanks (deg)")
    max_wedge_deg: float = Field(120.0, gt=0.0, lt=180.0, description="widest angle between the flanks (deg)")
    min_flank_points: int = Field(6, ge=3, description="clean cross-sections each flank fit needs")
    min_contrast: float = Field(15.0, gt=0.0, description="RGB distance between inside and outside colour "
                                                          "an edge needs")
    max_tip_std_px: float = Field(0.5, gt=0.0, description="not found when the tip's predicted standard "
                                                           "error (from the flank fits) exceeds this (px)")
    shaded: bool = Field(True, description="coverage from the object's chromaticity at any brightness (a lit "
                                           "3-D object); False = one flat inside colour")

    @model_validator(mode="after")
    def _wedge_order(self):
        if self.min_wedge_deg >= self.max_wedge_deg:
            raise ValueError(f"min_wedge_deg={self.min_wedge_deg} must be < max_wedge_deg={self.max_wedge_deg}")
        return self

    def wedge_config(self, **extra) -> vc.WedgeConfig:
        return vc.WedgeConfig(min_flank_points=self.min_flank_points, min_wedge_deg=self.min_wedge_deg,
                              max_wedge_deg=self.max_wedge_deg, max_tip_gap_px=self.max_tip_gap_px,
                              exclude_tip_px=self.exclude_tip_px, exclude_base_frac=self.exclude_base_frac,
                              exclude_tip_gap_frac=getattr(self, "exclude_tip_gap_frac", 0.0),
                              edge_window_px=self.edge_window_px, min_contrast=self.min_contrast,
                              max_tip_std_px=self.max_tip_std_px, shaded=self.shaded, **extra)


def _segment(rgb: np.ndarray, p: _PatchParams, kind: str):
    """(hsv, mask, labels, stats) or the not_found reason."""
    hsv = vc.hsv_image(rgb)
    mask = vc.morphology(vc.hsv_mask(hsv, p.hsv_low, p.hsv_high), p.open_px, p.close_px)
    labels, stats = vc.components(mask)
    reason = vc.too_small_reason(f"{kind} (HSV {tuple(p.hsv_low)}–{tuple(p.hsv_high)})", stats, p.min_area_px)
    return reason or (hsv, mask, labels, stats)


def _largest_patch(frame: Frame, p: _PatchParams, name: str, kind: str, margin: int):
    """The largest patch in the HSV range, cut out with `margin`, or a not-found Detection."""
    rgb = vc.frame_rgb(frame, name)
    if isinstance(rgb, str):
        return Detection.not_found(rgb)
    seg = _segment(rgb, p, kind)
    if isinstance(seg, str):
        return Detection.not_found(f"{name}: {seg}")
    _, _, labels, stats = seg
    return vc.cut_patch(rgb, labels, stats[0], margin=margin)


def _wedge_detection(w: vc.Wedge, patch: vc.Patch) -> Detection:
    conf = float(math.exp(-w.tip_std_px / _CONFIDENCE_SCALE_PX))
    return Detection(True, (w.vertex + patch.offset)[None, :],
                     angle=float(math.atan2(w.pointing[1], w.pointing[0])), confidence=conf)


# -- detectors -----------------------------------------------------------------------------------


class ColorPatchCentroid:
    """Centroid (image moments) of the largest patch within an HSV colour range."""

    class Params(_PatchParams):
        subpixel: bool = Field(True, description="weight the boundary pixels by their colour-interpolated "
                                                 "coverage (sub-pixel); False = binary-mask moments")

    name = "color_centroid"

    def __init__(self, params=None, context: RigContext | None = None):
        self.params = validate_params(type(self), params)

    def detect(self, frame: Frame) -> Detection:
        patch = _largest_patch(frame, self.params, self.name, "colour", margin=4)
        if isinstance(patch, Detection):
            return patch
        c = self._centre(patch)
        if c is None:
            return Detection.not_found(f"{self.name}: empty patch")
        return Detection(True, (c + patch.offset)[None, :])

    def _centre(self, patch: vc.Patch):
        w = vc.soft_weights(patch) if self.params.subpixel else patch.mask
        return vc.weighted_centroid(w)


class BladeCentre(ColorPatchCentroid):
    """Blade plate: middle of its top (cutting) edge, or the centre of its magenta patch (moments or min-area rectangle)."""

    class Params(_PatchParams):
        hsv_low: HSV = Field(BLADE_HSV[0], description="lower corner of the blade's HSV range")
        hsv_high: HSV = Field(BLADE_HSV[1], description="upper corner of the blade's HSV range")
        method: Literal["top_edge", "moments", "min_area_rect"] = Field(
            "top_edge", description="top_edge: middle of the plate's upper (cutting) edge, sub-pixel; "
                                    "moments: area centroid of the patch (sub-pixel coverage weights); "
                                    "min_area_rect: centre of the minimum-area rectangle around its contour")
        subpixel: bool = Field(True, description="for moments: weight boundary pixels by their coverage")
        shaded: bool = Field(True, description="top_edge: coverage from the plate's chromaticity at any "
                                               "brightness (its faces are lit differently)")
        occluder_hsv_low: HSV = Field(FORCEPS_HSV[0], description="top_edge: lower HSV corner of an object "
                                      "that may pass in front of the plate (the tool); its pixels are not edges")
        occluder_hsv_high: HSV = Field(FORCEPS_HSV[1], description="top_edge: upper HSV corner of that object")
        merge_gap_px: int = Field(12, ge=0, description="top_edge: plate patches this close to the largest (split "
                                                        "by the occluder) belong to it (px)")

        @model_validator(mode="after")
        def _occluder_order(self):
            _check_hsv_pair("occluder_hsv_low", self.occluder_hsv_low, "occluder_hsv_high", self.occluder_hsv_high)
            return self

    name = "blade_centre"

    def detect(self, frame: Frame) -> Detection:
        p = self.params
        if p.method != "top_edge":
            return super().detect(frame)
        rgb = vc.frame_rgb(frame, self.name)
        if isinstance(rgb, str):
            return Detection.not_found(rgb)
        seg = _segment(rgb, p, "blade-colour")
        if isinstance(seg, str):
            return Detection.not_found(f"{self.name}: {seg}")
        hsv, mask, labels, stats = seg
        occ = vc.dilate(vc.hsv_mask(hsv, p.occluder_hsv_low, p.occluder_hsv_high), 1.0)
        big = (labels == stats[0, 0]).astype(np.uint8)
        # pieces of the plate split by the occluder: joined through it, or close to the largest
        _, joined = cv2.connectedComponents(((mask > 0) | (occ > 0)).astype(np.uint8), connectivity=8)
        near = (vc.dilate(big, p.merge_gap_px) > 0) | (joined == joined[big > 0][0])
        keep = [int(r[0]) for r in stats if r[5] >= p.min_area_px and np.any(near & (labels == r[0]))]
        merged = np.isin(labels, keep).astype(np.int32)
        ys, xs = np.nonzero(merged)
        row = np.array([1, xs.min(), ys.min(), xs.max() - xs.min() + 1, ys.max() - ys.min() + 1, len(xs)])
        patch = vc.cut_patch(rgb, merged, row, margin=6)
        blocked = occ[patch.y0:patch.y0 + patch.mask.shape[0], patch.x0:patch.x0 + patch.mask.shape[1]] > 0
        c = vc.plate_top_middle(patch, p.shaded, blocked)
        if isinstance(c, str):
            return Detection.not_found(f"{self.name}: {c}")
        return Detection(True, (c + patch.offset)[None, :])

    def _centre(self, patch: vc.Patch):
        if self.params.method == "moments":
            return super()._centre(patch)
        pts = vc.outer_contour(patch.mask)
        if len(pts) < 3:
            return None
        (cx, cy), _, _ = cv2.minAreaRect(pts.astype(np.float32))
        return np.array([cx, cy])


def top_edge_middle(patch: vc.Patch, shaded: bool = True, blocked: np.ndarray | None = None) -> np.ndarray | None:
    """Middle of the top (cutting) edge of a thin plate standing upright, sub-pixel: the point
    of its top face midway between its ends (`vc.plate_top_middle`); None when not measurable."""
    c = vc.plate_top_middle(patch, shaded, blocked)
    return None if isinstance(c, str) else c


class ConeVertex:
    """Geometric vertex of the yellow homing cone: flank lines (Hough + least squares) intersected beyond the rounded tip."""

    class Params(_TipParams):
        exclude_tip_gap_frac: float = Field(0.8, ge=0.0, le=5.0, description="also skip this fraction of the "
                                            "rounded apex's gap to the vertex beyond the apex (the rounding "
                                            "meets the flanks ≤ 0.65 × the gap beyond it for half-angles ≤ 40°)")
        exclude_base_frac: float = Field(0.05, ge=0.0, lt=0.9, description="far end of each flank (fraction of "
                                         "its straight length from the tip) not used")
        hough_min_votes: int = Field(8, ge=1, description="Hough accumulator votes a straight edge needs")
        hough_theta_deg: float = Field(1.0, gt=0.0, le=10.0, description="Hough angle resolution (deg)")
        hough_max_lines: int = Field(10, ge=2, le=50, description="strongest distinct Hough lines considered")
        line_tol_px: float = Field(1.0, gt=0.0, description="contour points this close to a Hough line "
                                                            "support it (px)")

    name = "cone_vertex"

    def __init__(self, params=None, context: RigContext | None = None):
        p = self.params = validate_params(type(self), params)
        self.cfg = p.wedge_config(hough_min_votes=p.hough_min_votes, hough_theta_deg=p.hough_theta_deg,
                                  hough_max_lines=p.hough_max_lines, line_tol_px=p.line_tol_px)

    def detect(self, frame: Frame) -> Detection:
        p = self.params
        patch = _largest_patch(frame, p, self.name, "cone-colour",
                               margin=int(math.ceil(p.edge_window_px)) + 4)
        if isinstance(patch, Detection):
            return patch
        pts = vc.outer_contour(patch.mask)
        usable = vc.usable_contour(patch, pts)
        centroid = vc.weighted_centroid(patch.mask)
        w = vc.find_wedge(patch, pts, usable, centroid, self.cfg)
        if isinstance(w, str):
            return Detection.not_found(f"{self.name}: {w}")
        return _wedge_detection(w, patch)


class TaperTip:
    """Geometric tip of a tapered object (forceps, or in shadow mode the forceps' shadow): taper flanks intersected."""

    class Params(_TipParams):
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
            _check_hsv_pair("surface_hsv_low", self.surface_hsv_low, "surface_hsv_high", self.surface_hsv_high)
            return self

    name = "taper_tip"

    def __init__(self, params=None, context: RigContext | None = None):
        p = self.params = validate_params(type(self), params)
        self.cfg = p.wedge_config()

    def detect(self, frame: Frame) -> Detection:
        p = self.params
        rgb = vc.frame_rgb(frame, self.name)
        if isinstance(rgb, str):
            return Detection.not_found(rgb)
        hsv = vc.hsv_image(rgb)
        tool = vc.morphology(vc.hsv_mask(hsv, p.hsv_low, p.hsv_high), p.open_px, p.close_px)
        blocked = None
        if p.mode == "color":
            mask, kind = tool, f"tool-colour (HSV {tuple(p.hsv_low)}–{tuple(p.hsv_high)})"
        else:
            mask, blocked = vc.shadow_mask(hsv, p.surface_hsv_low, p.surface_hsv_high, p.shadow_ratio,
                                           p.background_px, tool, p.exclude_tool_px)
            mask = vc.morphology(mask, p.open_px, p.close_px)
            kind = f"shadow (V < {p.shadow_ratio:g} × surface)"
        labels, stats = vc.components(mask)
        reason = vc.too_small_reason(kind, stats, p.min_area_px)
        if reason:
            return Detection.not_found(f"{self.name}: {reason}")
        row, tool_tip = stats[0], None
        if p.mode == "shadow" and p.select == "nearest_tool":
            found = self._nearest_tool(rgb, tool, labels, stats)
            if isinstance(found, str):
                return Detection.not_found(f"{self.name}: {found}")
            row, tool_tip = found
        margin = int(math.ceil(self.cfg.edge_window_px)) + 4 + vc.BEYOND_TIP_ROWS
        patch = vc.cut_patch(rgb, labels, row, margin)
        blocked_crop = None
        if blocked is not None:
            blocked_crop = blocked[patch.y0:patch.y0 + patch.mask.shape[0], patch.x0:patch.x0 + patch.mask.shape[1]]
        toward = None if tool_tip is None else tool_tip - patch.offset
        w = self.tip_of(patch, blocked_crop, toward)
        if isinstance(w, str):
            return Detection.not_found(f"{self.name} ({p.mode}): {w}")
        return _wedge_detection(w, patch)

    def tip_of(self, patch: vc.Patch, blocked: np.ndarray | None, toward=None) -> vc.Wedge | str:
        """The taper's tip in `patch`; `toward` (patch coordinates) picks the end nearer it."""
        p = self.params
        if p.symmetric:
            return vc.find_symmetric_taper(patch, self.cfg, p.window_frac, blocked, toward=toward)
        w = vc.find_taper(patch, self.cfg, p.window_frac, blocked, toward=toward)
        if p.symmetric is None and p.mode == "shadow":
            # a short, wide taper has too few rows for a line per flank: take the symmetric fit
            # when it predicts the smaller error
            ws = vc.find_symmetric_taper(patch, self.cfg, p.window_frac, blocked, toward=toward)
            if not isinstance(ws, str) and (isinstance(w, str) or ws.tip_std_px < w.tip_std_px):
                return ws
        return w

    def _nearest_tool(self, rgb, tool_mask, labels, stats):
        """The shadow component nearest the tool's narrow end (its rough tip), and that tip (image px).

        The shadow's tip is then the end of that component nearer the tool's tip: near contact
        the tool hides its shadow's tip, and the far end must not pass for it."""
        p = self.params
        tl, ts = vc.components(tool_mask)
        if len(ts) == 0 or ts[0, 5] < p.min_area_px:
            return ("select=nearest_tool but the tool is not in the image (no patch ≥ min_area_px in "
                    f"HSV {tuple(p.hsv_low)}–{tuple(p.hsv_high)})")
        tpatch = vc.cut_patch(rgb, tl, ts[0], margin=0)
        c, axis, _ = vc.narrow_end(tpatch.mask)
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


__all__ = ["ColorPatchCentroid", "BladeCentre", "ConeVertex", "TaperTip", "tip_shadow_distance"]
