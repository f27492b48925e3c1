"""What the colour-based detectors share: the scene colours' HSV ranges, the HSV-range and tip
parameters with their checks, and the segmentation step."""
from __future__ import annotations

import math

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, model_validator

from uibvs_bt.interfaces import Detection, Frame

from ..geometry.masks import (components, cut_patch, frame_rgb, hsv_image, hsv_mask, morphology, Patch,
                              too_small_reason)
from ..geometry.wedge import Wedge, WedgeConfig


HSV = tuple[int, int, int]
CONE_HSV = ((15, 100, 60), (35, 255, 255))
BLADE_HSV = ((135, 80, 50), (172, 255, 255))
FORCEPS_HSV = ((95, 45, 15), (130, 255, 200))
TRAY_HSV = ((5, 8, 40), (35, 90, 255))
_CONFIDENCE_SCALE_PX = 0.25   # confidence = exp(−predicted tip error / this)


def check_hsv_pair(low_name: str, low: HSV, high_name: str, high: HSV) -> None:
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


class PatchParams(BaseModel):
    model_config = ConfigDict(extra="forbid")

    hsv_low: HSV = Field(CONE_HSV[0], description="lower corner of the HSV range (H 0–179, S, V 0–255)")
    hsv_high: HSV = Field(CONE_HSV[1], description="upper corner of the HSV range (H 0–179, S, V 0–255)")
    min_area_px: int = Field(30, ge=1, description="largest patch smaller than this (px) = not found")
    open_px: int = Field(0, ge=0, description="morphological opening diameter (px) against specks; 0 = off")
    close_px: int = Field(0, ge=0, description="morphological closing diameter (px) to fill gaps; 0 = off")

    @model_validator(mode="after")
    def _hsv_order(self):
        check_hsv_pair("hsv_low", self.hsv_low, "hsv_high", self.hsv_high)
        return self


class TipParams(PatchParams):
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

    def wedge_config(self, **extra) -> WedgeConfig:
        return WedgeConfig(min_flank_points=self.min_flank_points, min_wedge_deg=self.min_wedge_deg,
                              max_wedge_deg=self.max_wedge_deg, max_tip_gap_px=self.max_tip_gap_px,
                              exclude_tip_px=self.exclude_tip_px, exclude_base_frac=self.exclude_base_frac,
                              exclude_tip_gap_frac=getattr(self, "exclude_tip_gap_frac", 0.0),
                              edge_window_px=self.edge_window_px, min_contrast=self.min_contrast,
                              max_tip_std_px=self.max_tip_std_px, shaded=self.shaded, **extra)


def segment(rgb: np.ndarray, p: PatchParams, kind: str):
    """(hsv, mask, labels, stats) or the not_found reason."""
    hsv = hsv_image(rgb)
    mask = morphology(hsv_mask(hsv, p.hsv_low, p.hsv_high), p.open_px, p.close_px)
    labels, stats = components(mask)
    reason = too_small_reason(f"{kind} (HSV {tuple(p.hsv_low)}–{tuple(p.hsv_high)})", stats, p.min_area_px)
    return reason or (hsv, mask, labels, stats)


def largest_patch(frame: Frame, p: PatchParams, name: str, kind: str, margin: int):
    """The largest patch in the HSV range, cut out with `margin`, or a not-found Detection."""
    rgb = frame_rgb(frame, name)
    if isinstance(rgb, str):
        return Detection.not_found(rgb)
    seg = segment(rgb, p, kind)
    if isinstance(seg, str):
        return Detection.not_found(f"{name}: {seg}")
    _, _, labels, stats = seg
    return cut_patch(rgb, labels, stats[0], margin=margin)


def patch_box(patch: Patch) -> tuple[int, int, int, int]:
    """The image box a patch was cut from (its mask, margins included): what a fit on it read."""
    h, w = patch.mask.shape
    return patch.x0, patch.y0, patch.x0 + w, patch.y0 + h


def wedge_detection(w: Wedge, patch: Patch, support: bool = True) -> Detection:
    """The wedge's vertex as a detection; with `support`, the patch's box is its support (the
    fit read nothing else), so the run tracks it in a window."""
    conf = float(math.exp(-w.tip_std_px / _CONFIDENCE_SCALE_PX))
    return Detection(True, (w.vertex + patch.offset)[None, :],
                     angle=float(math.atan2(w.pointing[1], w.pointing[0])), confidence=conf,
                     support=patch_box(patch) if support else None)


BAND_HSV = ((100, 120, 40), (130, 255, 255))
HEAD_HSV = ((10, 110, 40), (35, 255, 255))
FIT_CONFIDENCE_PX = 0.5
