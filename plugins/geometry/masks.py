"""Colour masks and connected patches: finding an object by its colour, before any sub-pixel
geometry (the masks only find and seed; the colours give the sub-pixel positions)."""
from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np


def frame_rgb(frame, detector: str) -> np.ndarray | str:
    """The frame's RGB uint8 (H, W, 3) image, or the reason it cannot be used."""
    img = getattr(frame, "image", None)
    cam = getattr(frame, "camera", "?")
    if img is None:
        return (f"{detector} needs an image, but the frame from camera {cam!r} has none (a projective "
                "camera gives only projections; use a rendered or real camera)")
    img = np.asarray(img)
    if img.ndim != 3 or img.shape[2] != 3:
        return f"{detector}: expected an RGB image of shape (H, W, 3), got shape {img.shape} from {cam!r}"
    if img.dtype != np.uint8:
        return f"{detector}: expected a uint8 RGB image, got dtype {img.dtype} from {cam!r}"
    if min(img.shape[:2]) < 8:
        return f"{detector}: image {img.shape[1]}x{img.shape[0]} is too small"
    return np.ascontiguousarray(img)


def hsv_image(rgb: np.ndarray) -> np.ndarray:
    return cv2.cvtColor(rgb, cv2.COLOR_RGB2HSV)


def hsv_mask(hsv: np.ndarray, low, high) -> np.ndarray:
    """uint8 mask (0/255) of the pixels inside the HSV box [low, high] (inclusive)."""
    return cv2.inRange(hsv, np.array(low, np.uint8), np.array(high, np.uint8))


def _disk(diameter_px: int) -> np.ndarray:
    d = max(1, int(diameter_px))
    return cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (d, d))


def morphology(mask: np.ndarray, open_px: int = 0, close_px: int = 0) -> np.ndarray:
    """Opening (drops specks narrower than open_px) then closing (fills gaps narrower than close_px)."""
    if open_px > 1:
        mask = cv2.morphologyEx(mask, cv2.MORPH_OPEN, _disk(open_px))
    if close_px > 1:
        mask = cv2.morphologyEx(mask, cv2.MORPH_CLOSE, _disk(close_px))
    return mask


def dilate(mask: np.ndarray, px: float) -> np.ndarray:
    r = int(math.ceil(px))
    return mask if r <= 0 else cv2.dilate(mask, _disk(2 * r + 1))


@dataclass
class Patch:
    """One connected patch, cut out of the image with a margin: `mask` (uint8 0/1) and `rgb`
    (float32) share the crop; (x0, y0) is the crop's top-left pixel in the full image."""

    mask: np.ndarray
    rgb: np.ndarray
    x0: int
    y0: int
    area: int
    image_shape: tuple[int, int]

    @property
    def offset(self) -> np.ndarray:
        return np.array([self.x0, self.y0], dtype=float)


def components(mask: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Labels image and stats (label, x, y, w, h, area) of the 8-connected patches, largest first."""
    n, labels, stats, _ = cv2.connectedComponentsWithStats(mask, connectivity=8)
    if n <= 1:
        return labels, np.zeros((0, 6), dtype=np.int64)
    rows = np.column_stack([np.arange(1, n), stats[1:, :5]])
    return labels, rows[np.argsort(-rows[:, 5], kind="stable")]


def cut_patch(rgb: np.ndarray, labels: np.ndarray, row: np.ndarray, margin: int) -> Patch:
    label, x, y, w, h, area = (int(v) for v in row)
    H, W = labels.shape
    x0, y0 = max(0, x - margin), max(0, y - margin)
    x1, y1 = min(W, x + w + margin), min(H, y + h + margin)
    mask = (labels[y0:y1, x0:x1] == label).astype(np.uint8)
    return Patch(mask, rgb[y0:y1, x0:x1].astype(np.float32), x0, y0, area, (H, W))


def too_small_reason(kind: str, stats: np.ndarray, min_area: int) -> str | None:
    if len(stats) == 0:
        return f"no {kind} pixels in the image"
    if stats[0, 5] < min_area:
        return f"largest {kind} patch has {int(stats[0, 5])} px < min_area_px={min_area}"
    return None


def shadow_mask(hsv: np.ndarray, surface_low, surface_high, shadow_ratio: float, background_px: int,
                tool_mask: np.ndarray, exclude_tool_px: float) -> tuple[np.ndarray, np.ndarray]:
    """(shadow mask 0/255, blocked mask 0/1): surface-coloured pixels darker than shadow_ratio ×
    the local surface brightness (a median over background_px, which must be wider than twice the
    shadow), minus the tool's own pixels grown by exclude_tool_px. Blocked = not surface or tool:
    a shadow boundary there is not a shadow edge."""
    surf = cv2.inRange(hsv, np.array(surface_low, np.uint8), np.array(surface_high, np.uint8))
    V = hsv[..., 2]
    if not surf.any():
        return np.zeros_like(surf), np.ones_like(surf)
    fill = np.uint8(np.median(V[surf > 0]))
    Vf = np.where(surf > 0, V, fill).astype(np.uint8)
    H, W = V.shape
    f = max(1, int(background_px) // 10)
    small = cv2.resize(Vf, (max(1, W // f), max(1, H // f)), interpolation=cv2.INTER_AREA)
    k = max(3, int(round(background_px / f)) | 1)
    k = min(k, (min(small.shape) - 1) | 1 if min(small.shape) > 3 else 3)
    bg_small = cv2.medianBlur(small, k)
    bg = cv2.resize(bg_small, (W, H), interpolation=cv2.INTER_LINEAR).astype(np.float32)
    dark = (surf > 0) & (V.astype(np.float32) < shadow_ratio * bg)
    excl = dilate(tool_mask, exclude_tool_px) > 0 if tool_mask is not None else np.zeros_like(dark)
    dark &= ~excl
    # not-surface specks from noise (a pale surface's hue is unstable) are not objects
    other = cv2.morphologyEx((surf == 0).astype(np.uint8), cv2.MORPH_OPEN, np.ones((3, 3), np.uint8))
    blocked = ((other > 0) | excl).astype(np.uint8)
    return dark.astype(np.uint8) * 255, blocked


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


def components_with_centroids(mask: np.ndarray, min_area: int = 1) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(labels, stats rows [label, x, y, w, h, area], centroids (u, v)) of 8-connected patches
    with area ≥ min_area, largest first."""
    n, labels, stats, cents = cv2.connectedComponentsWithStats(mask.astype(np.uint8), connectivity=8)
    rows = np.column_stack([np.arange(n), stats[:, :5]])[1:]
    cents = cents[1:]
    keep = rows[:, 5] >= min_area
    rows, cents = rows[keep], cents[keep]
    order = np.argsort(-rows[:, 5], kind="stable")
    return labels, rows[order], cents[order]


def bbox(mask: np.ndarray, margin: int = 0) -> tuple[slice, slice] | None:
    """Slices (rows, columns) of the box around a boolean mask's pixels grown by `margin` (clipped
    to the image), or None when it has none. The box's first row and column are even, so that
    OpenCV's labelling (2x2 blocks) numbers the patches in it in the same order as on the whole
    image: `components_with_centroids` of the box = those of the image, shifted."""
    x, y, w, h = cv2.boundingRect(np.ascontiguousarray(mask).view(np.uint8))
    if w == 0:
        return None
    H, W = mask.shape
    x0, y0 = max(0, x - margin) & ~1, max(0, y - margin) & ~1
    return slice(y0, min(H, y + h + margin)), slice(x0, min(W, x + w + margin))
