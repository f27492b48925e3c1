"""Geometry for the visibility labels: simple solids of the scenes' bodies (`inside(X)` for points)
and the ray-sampled tests that use them — is a keypoint hidden from a camera (`occluded`), is a
light path blocked (`segment_blocked`) — so no depth buffer is needed; `in_image` for "in view".
How the labels use them: docs/learned.md.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np


# -- geometry for occlusion ---------------------------------------------------------------------------
class Solid:
    """A solid body for ray-sampled occlusion tests: `inside(X)` for points (N, 3) in mm."""

    def inside(self, X: np.ndarray) -> np.ndarray:  # pragma: no cover - interface
        raise NotImplementedError

    def sphere(self) -> tuple[np.ndarray, float] | None:
        """A bounding sphere (centre, radius) that lets `occluded` skip the solid; None = always test."""
        return None


@dataclass
class BoxSolid(Solid):
    centre: np.ndarray
    rotation: np.ndarray          # body -> world
    half: np.ndarray

    def inside(self, X):
        local = (X - self.centre) @ self.rotation
        return np.all(np.abs(local) <= self.half, axis=-1)


@dataclass
class UprightConeSolid(Solid):
    """Cone standing on its base disc at `base` (z up), cut at `top_z` above the base."""

    base: np.ndarray
    radius: float
    height: float
    top_z: float

    def inside(self, X):
        z = X[:, 2] - self.base[2]
        r = np.hypot(X[:, 0] - self.base[0], X[:, 1] - self.base[1])
        return (z >= 0) & (z <= self.top_z) & (r <= self.radius * (1.0 - z / self.height))


@dataclass
class TaperedRodSolid(Solid):
    """Vertical rod pointing down to `tip`: a cone of length `taper` then a cylinder (forceps)."""

    tip: np.ndarray
    radius: float
    taper: float
    length: float                 # taper + shaft

    def inside(self, X):
        z = X[:, 2] - self.tip[2]
        r = np.hypot(X[:, 0] - self.tip[0], X[:, 1] - self.tip[1])
        return (z >= 0) & (z <= self.length) & (r <= self.radius * np.minimum(z / self.taper, 1.0))


@dataclass
class FrustumSolid(Solid):
    """Solid of revolution from `a` (radius `ra`) to `b` (radius `rb`): cylinder, cone or frustum."""

    a: np.ndarray
    b: np.ndarray
    ra: float
    rb: float

    def inside(self, X):
        d = self.b - self.a
        L = float(np.linalg.norm(d))
        u = d / L
        rel = X - self.a
        t = rel @ u
        r = np.linalg.norm(rel - t[:, None] * u, axis=1)
        s = t / L
        return (s >= 0) & (s <= 1) & (r <= self.ra + s * (self.rb - self.ra))

    def sphere(self):
        return 0.5 * (self.a + self.b), 0.5 * float(np.linalg.norm(self.b - self.a)) + max(self.ra, self.rb)


@dataclass
class ScrewHeadSolid(Solid):
    """The screw head of `uibvs_sim.worlds.screwcell`: a cylinder of `radius` from `height` below the head
    point up to 0.4 `height` below it, then an elliptic dome up to the head point (on `axis`)."""

    point: np.ndarray
    axis: np.ndarray
    radius: float
    height: float

    def inside(self, X):
        rel = X - self.point
        z = rel @ self.axis
        r = np.linalg.norm(rel - z[:, None] * self.axis, axis=1)
        z1, cap = -0.4 * self.height, 0.4 * self.height
        side = (z >= -self.height) & (z <= z1) & (r <= self.radius)
        dome = (z > z1) & (z <= 0.0) & ((r / self.radius) ** 2 + ((z - z1) / cap) ** 2 <= 1.0)
        return side | dome

    def sphere(self):
        return self.point - 0.5 * self.height * self.axis, float(np.hypot(self.radius, 0.5 * self.height))


def occluded(point: np.ndarray, camera_centre: np.ndarray, solids: dict[str, Solid], skip: Sequence[str] = (),
             step_mm: float = 0.02, start_mm: float = 0.03, reach_mm: float = 80.0) -> bool:
    """Does any solid (but `skip`) cut the segment from `point` towards the camera centre?

    Samples every `step_mm` from `start_mm` (so a point on its own body's surface is not hidden
    by it) to `reach_mm` or the camera, whichever is nearer; the scenes' bodies all lie within
    `reach_mm` of every keypoint.
    """
    d = camera_centre - point
    dist = float(np.linalg.norm(d))
    stop = min(reach_mm, dist - 1.0)
    if stop <= start_mm:
        return False
    u = d / dist
    t = np.arange(start_mm, stop, step_mm)
    X = point + t[:, None] * u
    for name, s in solids.items():
        if name in skip:
            continue
        sph = s.sphere()
        if sph is not None:
            rel = sph[0] - point
            tc = float(np.clip(rel @ u, start_mm, stop))
            if np.linalg.norm(rel - tc * u) > sph[1]:
                continue
        if np.any(s.inside(X)):
            return True
    return False


def segment_blocked(a: np.ndarray, b: np.ndarray, solids: Sequence[Solid], step_mm: float = 0.02) -> bool:
    """Does any of `solids` cut the open segment a–b (ends excluded by one step)?"""
    dist = float(np.linalg.norm(b - a))
    if dist <= 2 * step_mm:
        return False
    t = np.arange(step_mm, dist - step_mm, step_mm)
    X = a + (t / dist)[:, None] * (b - a)
    return any(bool(np.any(s.inside(X))) for s in solids)


def in_image(cam, point) -> bool:
    """Does `point` project in front of `cam` and inside its image (pixel centres 0..W-1, 0..H-1)?"""
    px, front = cam.project_ideal(np.asarray(point, float))
    return bool(front) and 0 <= px[0] <= cam.width - 1 and 0 <= px[1] <= cam.height - 1


__all__ = ["Solid", "BoxSolid", "UprightConeSolid", "TaperedRodSolid", "FrustumSolid", "ScrewHeadSolid",
           "occluded", "segment_blocked", "in_image"]
