"""`blade_centre`: the middle of the blade plate's top (cutting) edge, from its sub-pixel outline and
the lit top face — or the centre of its patch."""
from __future__ import annotations

from typing import Literal

import cv2
import numpy as np
from pydantic import Field, model_validator

from uibvs_bt.interfaces import Detection, Frame

from ..geometry.contours import outer_contour, quad_corners, weighted_centroid
from ..geometry.coverage import image_noise, interior_colour, median_colour, other_chroma
from ..geometry.edges import side_lines, strip_width
from ..geometry.lines import hcross, hline, hmeet
from ..geometry.masks import components, dilate, frame_rgb, hsv_image, hsv_mask, morphology, Patch, too_small_reason
from .color_patch import ColorPatchCentroid
from .common import BLADE_HSV, check_hsv_pair, FORCEPS_HSV, HSV, PatchParams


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
        found = self._plate(rgb)
        if isinstance(found, str):
            return Detection.not_found(f"{self.name}: {found}")
        patch, blocked, support = found
        c = plate_top_middle(patch, p.shaded, blocked)
        if isinstance(c, str):
            return Detection.not_found(f"{self.name}: {c}")
        return Detection(True, (c + patch.offset)[None, :], support=support)

    def _plate(self, rgb: np.ndarray) -> tuple[Patch, np.ndarray, tuple | None] | str:
        """The plate's patch (margin 6 px), the occluder's pixels (grown by 1 px) on it and the
        support of the result, or why not. The plate's pieces split by the occluder are joined:
        those connected to the largest through the occluder, or close to it. The frame is labelled
        only within the mask's bounding box and the occluder only around the patch (the same
        patches as over the whole frame, whose labelling costs ~2 ms at 640x480); over the whole
        frame only when there are pieces to join. The support is the patch and the 1 px the
        occluder's growing reads around it — none when pieces were joined: their connection
        through the occluder may run anywhere in the frame, so that result is not windowed."""
        p = self.params
        hsv = hsv_image(rgb)
        mask = morphology(hsv_mask(hsv, p.hsv_low, p.hsv_high), p.open_px, p.close_px)
        H, W = mask.shape
        bx, by, bw, bh = cv2.boundingRect(mask)
        rx, ry = bx - bx % 2, by - by % 2           # even, as the labelling's 2×2 blocks: the same order
        if bw == 0:
            stats = np.zeros((0, 6), np.int64)
        else:
            labels, stats = components(np.ascontiguousarray(mask[ry:by + bh, rx:bx + bw]))
        reason = too_small_reason(f"blade-colour (HSV {tuple(p.hsv_low)}–{tuple(p.hsv_high)})", stats, p.min_area_px)
        if reason:
            return reason
        big = labels == stats[0, 0]
        pieces = stats[stats[:, 5] >= p.min_area_px]
        occ = None
        if len(pieces) == 1:
            merged = big
        else:
            occ = dilate(hsv_mask(hsv, p.occluder_hsv_low, p.occluder_hsv_high), 1.0)
            _, joined = cv2.connectedComponents(((mask > 0) | (occ > 0)).astype(np.uint8), connectivity=8)
            joined = joined[ry:by + bh, rx:bx + bw]
            near = (dilate(big.astype(np.uint8), p.merge_gap_px) > 0) | (joined == joined[big][0])
            merged = np.isin(labels, [int(r[0]) for r in pieces if np.any(near & (labels == r[0]))])
        merged = merged.astype(np.uint8)
        mx, my, mw, mh = cv2.boundingRect(merged)
        x0, y0 = max(0, rx + mx - 6), max(0, ry + my - 6)
        x1, y1 = min(W, rx + mx + mw + 6), min(H, ry + my + mh + 6)
        crop = np.zeros((y1 - y0, x1 - x0), np.uint8)
        ix0, iy0 = max(x0, rx), max(y0, ry)
        ix1, iy1 = min(x1, rx + merged.shape[1]), min(y1, ry + merged.shape[0])
        crop[iy0 - y0:iy1 - y0, ix0 - x0:ix1 - x0] = merged[iy0 - ry:iy1 - ry, ix0 - rx:ix1 - rx]
        patch = Patch(crop, rgb[y0:y1, x0:x1].astype(np.float32), x0, y0, cv2.countNonZero(merged), (H, W))
        support = None
        if occ is None:                          # 1 px more around the crop for the growing
            ex0, ey0, ex1, ey1 = max(0, x0 - 1), max(0, y0 - 1), min(W, x1 + 1), min(H, y1 + 1)
            occ = dilate(hsv_mask(np.ascontiguousarray(hsv[ey0:ey1, ex0:ex1]), p.occluder_hsv_low,
                                  p.occluder_hsv_high), 1.0)
            support = (ex0, ey0, ex1, ey1)
            x0, y0, x1, y1 = x0 - ex0, y0 - ey0, x1 - ex0, y1 - ey0
        return patch, occ[y0:y1, x0:x1] > 0, support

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
    noise = image_noise(patch.rgb)          # the same for every side
    if blocked is not None and not blocked.any():
        blocked = None                      # nothing in front of the plate: no test per sample
    # a profile still on the plate at its outer end is told by its colour (when the background's
    # chromaticity differs from the plate's)
    outside = patch.mask == 0
    chroma = bool(shaded and outside.any() and other_chroma(median_colour(patch.rgb, outside), c_in))
    # the profiles reach as far off the rough side as the silhouette strays from it
    lines = side_lines(patch, [(quad[i], quad[(i + 1) % 4]) for i in range(4)], centroid, c_in, shaded, blocked,
                       R=[max(3.0, float(np.ceil(2.0 * stray[i] + 3.0)) / 2.0) for i in range(4)],
                       outside_chroma=chroma, noise=noise)
    for i, ln in enumerate(lines):
        if ln is None:
            return (f"side {i + 1} of the plate's outline has too few clean edge points (hidden by another "
                    "object, cut by the image border or low contrast)")
    # second pass between the fitted lines' corners: the hull's corners cut the silhouette's short
    # sides (the top and end faces seen obliquely, a few px wide and wider the finer the image), so a
    # rough side can run several px off its edge at one end, beyond the profiles' window
    refined = [hmeet(hline(*lines[i - 1][:2]), hline(*lines[i][:2])) for i in range(4)]
    if all(q is not None for q in refined):
        refined = np.array(refined)
        if np.all(np.linalg.norm(refined - quad, axis=1) < 0.25 * min(
                np.linalg.norm(quad - np.roll(quad, 1, axis=0), axis=1))):
            second = side_lines(patch, [(refined[i], refined[(i + 1) % 4]) for i in range(4)], centroid, c_in,
                                shaded, blocked, outside_chroma=chroma, noise=noise)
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
    V = hcross(hline(n, c), hline(lines[bot_k][0], lines[bot_k][1]))
    if abs(V[2]) > 1e-12:
        v = float((V[:2] / V[2] - E[0]) @ u)
        if abs(v) < 1e6 and abs(2 * v - L) > 1e-6:
            m = v * L / (2 * v - L)        # harmonic conjugate: image of the 3-D middle
            if 0 < m < L:
                return E[0] + m * u
    return E[0] + 0.5 * L * u
