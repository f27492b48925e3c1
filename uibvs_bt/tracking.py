"""Tracking windows: after a detector has found its feature, look for it next in a window around
where it was, so the per-frame cost follows the window, not the image.

A detector takes part by saying, in `Detection.support`, which pixels its result depended on (the
patch it fitted, with the margins its own filters read). The next frame is cropped to that box
moved by the feature's last motion and grown by `margin_px` plus that motion; the detector runs
on the crop (`Frame.crop`: it sees an ordinary, smaller frame that knows its `origin`), and its
result is shifted back. A windowed result is used only when everything it depended on lies inside
the window (a support that touches an inner edge of the window may have been cut) and its points
lie in the window: otherwise — and whenever the window misses — the same tick runs the detector
on the full frame, so a window can cost a detection but never change what a full frame finds
beyond its crop. A miss on the full frame too forgets the window (the next tick starts full).

Detectors that report no support always run on the full frame. Windows are per detector role and
camera and belong to a run (`RunContext`), so runs never share them.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Sequence

import numpy as np

from .interfaces import Detection, Detector, Frame, detect_all

Box = tuple[int, int, int, int]          # (x0, y0, x1, y1): pixel columns x0..x1-1, rows y0..y1-1

DEFAULT_MARGIN_PX = 16.0
FULL_FRAME_FRACTION = 0.6    # a window larger than this share of the image is no saving: use the frame


def clip_box(box: Sequence[float], width: int, height: int) -> Box | None:
    """The integer box covering `box`, clipped to the image; None when nothing is left."""
    x0, y0 = max(0, int(math.floor(box[0]))), max(0, int(math.floor(box[1])))
    x1, y1 = min(width, int(math.ceil(box[2]))), min(height, int(math.ceil(box[3])))
    if x1 <= x0 or y1 <= y0:
        return None
    return x0, y0, x1, y1


def support_fits(support: Box, window: Box, width: int, height: int) -> bool:
    """Does a result's support lie inside the window? It may touch a window edge only where that
    edge is the image's own (beyond it there was nothing to see anyway)."""
    sx0, sy0, sx1, sy1 = support
    wx0, wy0, wx1, wy1 = window
    return ((sx0 > wx0 or wx0 == 0) and (sy0 > wy0 or wy0 == 0)
            and (sx1 < wx1 or wx1 == width) and (sy1 < wy1 or wy1 == height))


def points_inside(det: Detection, box: Box) -> bool:
    if det.points is None:
        return True
    p = np.asarray(det.points, float).reshape(-1, 2)
    x0, y0, x1, y1 = box
    return bool(np.all(np.isfinite(p)) and np.all((p[:, 0] >= x0) & (p[:, 0] <= x1 - 1)
                                                  & (p[:, 1] >= y0) & (p[:, 1] <= y1 - 1)))


def shifted(det: Detection, origin: tuple[int, int]) -> Detection:
    """A detection made on a crop, in the full image's pixels."""
    if not det.found or origin == (0, 0):
        return det
    ox, oy = origin
    points = None if det.points is None else np.asarray(det.points, float) + np.array([ox, oy], float)
    support = None if det.support is None else (det.support[0] + ox, det.support[1] + oy,
                                                det.support[2] + ox, det.support[3] + oy)
    return replace(det, points=points, support=support)


@dataclass
class TrackingWindow:
    """Where one detector role last found its feature in one camera, and where to look next."""

    margin_px: float = DEFAULT_MARGIN_PX
    support: Box | None = None
    centre: np.ndarray | None = None
    motion: np.ndarray = field(default_factory=lambda: np.zeros(2))    # px per detection

    def box(self, width: int, height: int) -> Box | None:
        """The window for the next frame, or None for the full frame."""
        if self.support is None:
            return None
        dx, dy = self.motion
        grow = self.margin_px + float(np.hypot(dx, dy))
        x0, y0, x1, y1 = self.support
        box = clip_box((x0 + dx - grow, y0 + dy - grow, x1 + dx + grow, y1 + dy + grow), width, height)
        if box is None or (box[2] - box[0]) * (box[3] - box[1]) > FULL_FRAME_FRACTION * width * height:
            return None
        return box

    def found(self, det: Detection) -> None:
        centre = np.asarray(det.points, float).reshape(-1, 2).mean(axis=0) if det.points is not None else None
        if det.support is None or centre is None or not np.all(np.isfinite(centre)):
            self.lost()
            return
        self.motion = centre - self.centre if self.centre is not None else np.zeros(2)
        self.support, self.centre = tuple(int(v) for v in det.support), centre

    def lost(self) -> None:
        self.support, self.centre, self.motion = None, None, np.zeros(2)


@dataclass
class WindowCounts:
    """How one role's detections were made during a run: in a window, on the full frame after the
    window missed (recovered), or on the full frame from the start."""

    windowed: int = 0
    recovered: int = 0
    full: int = 0

    def as_dict(self) -> dict[str, int]:
        return {"windowed": self.windowed, "recovered": self.recovered, "full": self.full}


class TrackingWindows:
    """The tracking windows of a run, by (detector role, camera)."""

    def __init__(self, margin_px: float = DEFAULT_MARGIN_PX, enabled: bool = True):
        self.margin_px, self.enabled = margin_px, enabled
        self._windows: dict[tuple[str, str], TrackingWindow] = {}
        self._crops: list[tuple[Frame, Box, Frame]] = []     # the last few crops made
        self.counts: dict[str, WindowCounts] = {}

    def window(self, role: str, camera: str) -> TrackingWindow:
        key = (role, camera)
        if key not in self._windows:
            self._windows[key] = TrackingWindow(self.margin_px)
        return self._windows[key]

    def detect(self, role: str, detector: Detector, frames: Sequence[Frame]) -> list[Detection]:
        """The role's detections in these frames (one per frame), windowed where it can be."""
        counts = self.counts.setdefault(role, WindowCounts())
        boxes = [self._box(role, f) for f in frames]
        looked = [self._crop(f, b) if b is not None else f for f, b in zip(frames, boxes)]
        results = [shifted(d, f.origin) for d, f in zip(detect_all(detector, looked), looked)]
        again = [i for i, (d, b, f) in enumerate(zip(results, boxes, frames))
                 if b is not None and not self._accepted(d, b, f)]
        if again:
            for i, d in zip(again, detect_all(detector, [frames[i] for i in again])):
                results[i] = d
        for i, (d, b, f) in enumerate(zip(results, boxes, frames)):
            if b is None:
                counts.full += 1
            elif i in again:
                counts.recovered += 1
            else:
                counts.windowed += 1
            w = self.window(role, f.camera)
            if d.found:
                w.found(d)
            else:
                w.lost()
        return results

    def _crop(self, frame: Frame, box: Box) -> Frame:
        """The same crop object for the same frame and box, so that detectors that share one fit
        per image (a tool's tip and its axis) still fit it once."""
        for f, b, c in self._crops:
            if f is frame and b == box:
                return c
        crop = frame.crop(box)
        self._crops.append((frame, box, crop))
        del self._crops[:-8]
        return crop

    def _box(self, role: str, frame: Frame) -> Box | None:
        if not self.enabled or frame.image is None:
            return None
        h, w = frame.image.shape[:2]
        return self.window(role, frame.camera).box(w, h)

    @staticmethod
    def _accepted(det: Detection, box: Box, frame: Frame) -> bool:
        if not det.found or det.support is None:
            return False
        h, w = frame.image.shape[:2]
        return support_fits(det.support, box, w, h) and points_inside(det, box)

    def summary(self) -> dict[str, dict[str, int]]:
        """Per role: detections made in a window, recovered on the full frame, full frame."""
        return {role: c.as_dict() for role, c in sorted(self.counts.items())}
