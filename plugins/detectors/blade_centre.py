"""`blade_centre`: the middle of the blade plate's top (cutting) edge, from its sub-pixel outline and
the lit top face — or the centre of its patch."""
from __future__ import annotations

from typing import Literal

import cv2
import numpy as np
from pydantic import Field, model_validator

from uibvs_bt.interfaces import Detection, Frame

from ..geometry.contours import outer_contour, quad_corners, weighted_centroid
from ..geometry.coverage import interior_colour, other_chroma
from ..geometry.edges import side_line, strip_width
from ..geometry.lines import hline, hmeet
from ..geometry.masks import cut_patch, dilate, frame_rgb, hsv_mask, Patch
from .color_patch import ColorPatchCentroid
from .common import BLADE_HSV, check_hsv_pair, FORCEPS_HSV, HSV, PatchParams, segment


class BladeCentre(ColorPatchCentroid):
    """Blade plate: middle of its top (cutting) edge, or the centre of its magenta patch (moments or min-area rectangle)."""

    class Params(PatchParams):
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
            check_hsv_pair("occluder_hsv_low", self.occluder_hsv_low, "occluder_hsv_high", self.occluder_hsv_high)
            return self

    name = "blade_centre"

    def detect(self, frame: Frame) -> Detection:
        p = self.params
        if p.method != "top_edge":
            return super().detect(frame)
        rgb = frame_rgb(frame, self.name)
        if isinstance(rgb, str):
            return Detection.not_found(rgb)
        seg = segment(rgb, p, "blade-colour")
        if isinstance(seg, str):
            return Detection.not_found(f"{self.name}: {seg}")
        hsv, mask, labels, stats = seg
        occ = dilate(hsv_mask(hsv, p.occluder_hsv_low, p.occluder_hsv_high), 1.0)
        big = (labels == stats[0, 0]).astype(np.uint8)
        # pieces of the plate split by the occluder: joined through it, or close to the largest
        _, joined = cv2.connectedComponents(((mask > 0) | (occ > 0)).astype(np.uint8), connectivity=8)
        near = (dilate(big, p.merge_gap_px) > 0) | (joined == joined[big > 0][0])
        keep = [int(r[0]) for r in stats if r[5] >= p.min_area_px and np.any(near & (labels == r[0]))]
        merged = np.isin(labels, keep).astype(np.int32)
        ys, xs = np.nonzero(merged)
        row = np.array([1, xs.min(), ys.min(), xs.max() - xs.min() + 1, ys.max() - ys.min() + 1, len(xs)])
        patch = cut_patch(rgb, merged, row, margin=6)
        blocked = occ[patch.y0:patch.y0 + patch.mask.shape[0], patch.x0:patch.x0 + patch.mask.shape[1]] > 0
        c = plate_top_middle(patch, p.shaded, blocked)
        if isinstance(c, str):
            return Detection.not_found(f"{self.name}: {c}")
        return Detection(True, (c + patch.offset)[None, :])

    def _centre(self, patch: Patch):
        if self.params.method == "moments":
            return super()._centre(patch)
        pts = outer_contour(patch.mask)
        if len(pts) < 3:
            return None
        (cx, cy), _, _ = cv2.minAreaRect(pts.astype(np.float32))
        return np.array([cx, cy])


def plate_top_middle(patch: Patch, shaded: bool = True, blocked: np.ndarray | None = None) -> np.ndarray | str:
    """Middle of the top edge of an upright thin plate (a box), from its silhouette: the four
    sides of the outline (convex hull → quadrilateral), each refined to a sub-pixel line (profiles
    as wide as the hull strays from the side), then again between those lines' corners → the top
    face's centre line = the upper long side moved inwards by half the width of the lit top face
    (`strip_width`, 0 when seen edge-on) → its crossings with the two end sides → the image of
    their 3-D middle (harmonic conjugate of the long sides' vanishing point). A box shows one end
    face beside the front face: that end's side is the back edge, the other the front edge, and
    the midpoint of the centre line's crossings with them is still the top face's middle."""
    found = quad_corners(patch.mask)
    if found is None:
        return "the plate's outline is not a quadrilateral"
    quad, stray = found
    centroid = weighted_centroid(patch.mask)
    c_in = interior_colour(patch)
    # a profile still on the plate at its outer end is told by its colour (when the background's
    # chromaticity differs from the plate's)
    outside = patch.rgb[patch.mask == 0]
    chroma = bool(shaded and len(outside) and other_chroma(np.median(outside, axis=0), c_in))
    lines = []
    for i in range(4):
        # the profiles reach as far off the rough side as the silhouette strays from it
        ln = side_line(patch, quad[i], quad[(i + 1) % 4], centroid, c_in, shaded, blocked,
                        R=max(3.0, float(np.ceil(2.0 * stray[i] + 3.0)) / 2.0), outside_chroma=chroma)
        if ln is None:
            return (f"side {i + 1} of the plate's outline has too few clean edge points (hidden by another "
                    "object, cut by the image border or low contrast)")
        lines.append(ln)
    # second pass between the fitted lines' corners: the hull's corners cut the silhouette's short
    # sides (the top and end faces seen obliquely, a few px wide and wider the finer the image), so a
    # rough side can run several px off its edge at one end, beyond the profiles' window
    refined = [hmeet(hline(*lines[i - 1][:2]), hline(*lines[i][:2])) for i in range(4)]
    if all(q is not None for q in refined):
        refined = np.array(refined)
        if np.all(np.linalg.norm(refined - quad, axis=1) < 0.25 * min(
                np.linalg.norm(quad - np.roll(quad, 1, axis=0), axis=1))):
            second = [side_line(patch, refined[i], refined[(i + 1) % 4], centroid, c_in, shaded, blocked,
                                 outside_chroma=chroma) for i in range(4)]
            if all(ln is not None for ln in second):
                quad, lines = refined, second
    lens = [float(np.linalg.norm(quad[(i + 1) % 4] - quad[i])) for i in range(4)]
    pair = (0, 2) if lens[0] + lens[2] >= lens[1] + lens[3] else (1, 3)
    ends = tuple(k for k in range(4) if k not in pair)
    top_k = min(pair, key=lambda k: lines[k][0][1])           # outward normal most upwards
    bot_k = pair[0] if top_k == pair[1] else pair[1]
    n, c = lines[top_k][0], lines[top_k][1]
    # the band's width grows with the image's resolution: profiles deep enough to see past it
    height = abs(float(n @ (0.5 * (quad[bot_k] + quad[(bot_k + 1) % 4]))) - c)
    depth = max(6.0, 0.25 * height)
    w = strip_width(patch, n, c, quad[top_k], quad[(top_k + 1) % 4], c_in, depth=depth, blocked=blocked)
    mid_line = hline(n, c - 0.5 * w)
    E = [hmeet(mid_line, hline(lines[k][0], lines[k][1])) for k in ends]
    if E[0] is None or E[1] is None:
        return "the plate's end sides are parallel to its top edge"
    L = float(np.linalg.norm(E[1] - E[0]))
    if L < 6:
        return f"the plate's top edge is only {L:.1f} px long"
    u = (E[1] - E[0]) / L
    V = np.cross(hline(n, c), hline(lines[bot_k][0], lines[bot_k][1]))
    if abs(V[2]) > 1e-12:
        v = float((V[:2] / V[2] - E[0]) @ u)
        if abs(v) < 1e6 and abs(2 * v - L) > 1e-6:
            m = v * L / (2 * v - L)        # harmonic conjugate: image of the 3-D middle
            if 0 < m < L:
                return E[0] + m * u
    return E[0] + 0.5 * L * u
