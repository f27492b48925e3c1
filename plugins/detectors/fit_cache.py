"""The last few fits per image, so that two detectors reading one fit (tip and shaft axis; screw
head and screw axis) fit a frame once."""
from __future__ import annotations

import cv2
import numpy as np

from uibvs_bt.interfaces import Frame


def frame_image(frame: Frame, name: str) -> np.ndarray | str:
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
    frame fit once. Holds the image itself, so an entry can never match another array. Room for a
    tick of both cameras: per image the HSV image, the screwdriver, the screw heads and three
    screws."""

    def __init__(self, size: int = 16):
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


CACHE = _Cache()


def cached_hsv(img):
    return CACHE.get(img, "hsv", lambda: cv2.cvtColor(np.ascontiguousarray(img), cv2.COLOR_RGB2HSV))
