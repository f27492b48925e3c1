"""Where the goal is, before any servo runs: `detect` finds it in a few frames of a detector,
`image_goal` takes it as given pixel positions (a goal taught from an image or a drawing)."""
from __future__ import annotations

import math

import numpy as np
from py_trees.common import Status
from pydantic import Field, field_validator

from ..context import Goal
from ..ports import LeafParams, OptionalRoles, Out, Role
from .base import Leaf, LeafError


class Detect(Leaf):
    """Run a detector on the cameras and write the (frame-averaged) goal features to a key."""

    class Params(LeafParams):
        detector: Role("detectors") = Field(description="detector role in the rig, e.g. cone_vertex")
        output: Out("goal") = Field(description="blackboard key to write the goal to, e.g. '{home}'")
        cameras: OptionalRoles("cameras") = Field(None, description="cameras to use (default: all)")
        frames: int = Field(3, ge=1, description="frames to average (static goals: noise / √frames)")
        max_misses: int = Field(30, ge=0, description="frames a camera may miss before failing (the robot "
                                                        "is still: a dropout or a frozen stream may pass)")

    def initialise(self) -> None:
        self._cams = self.cameras(self.params.cameras)
        self._pts = {c: [] for c in self._cams}
        self._ang = {c: [] for c in self._cams}
        self._miss = {c: 0 for c in self._cams}

    def update(self) -> Status:
        p = self.params
        for cam, det in zip(self._cams, self.ctx.detect(p.detector, self._cams)):
            if len(self._pts[cam]) >= p.frames:
                continue
            if det.found and det.points is not None:
                self._pts[cam].append(np.atleast_2d(det.points))
                if det.angle is not None:
                    self._ang[cam].append(det.angle)
            else:
                self._miss[cam] += 1
                if self._miss[cam] > p.max_misses:
                    return self.fail(f"{p.detector} not found in {cam}: {det.reason or 'no detection'}")
        if all(len(v) >= p.frames for v in self._pts.values()):
            goal = Goal(points={c: np.mean(v, axis=0) for c, v in self._pts.items()},
                        angles={c: (float(np.angle(np.mean(np.exp(1j * np.array(a))))) if a else None)
                                for c, a in self._ang.items()},
                        frames=p.frames, noise_px={c: _spread(v) for c, v in self._pts.items()})
            self.ctx.blackboard.set(self.key("output"), goal)
            return self.succeed(f"{p.detector} detected in {len(self._cams)} cameras")
        return self.running(f"detecting {p.detector}")


def _spread(points: list[np.ndarray]) -> float | None:
    """Std of one image coordinate at rest (px, pooled over points and u/v): the detector's
    noise as these frames show it; None from a single frame."""
    if len(points) < 2:
        return None
    return float(np.sqrt(np.mean(np.var(np.stack(points), axis=0, ddof=1))))


class ImageGoal(Leaf):
    """Write a goal given as pixel positions per camera (e.g. where a taught image had the
    features) to a key, for servos whose goal is not something a detector can find."""

    class Params(LeafParams):
        output: Out("goal") = Field(description="blackboard key to write the goal to, e.g. '{goal}'")
        points: dict[str, list[tuple[float, float]]] = Field(
            description="camera role → goal image points [[u, v], ...] (px), in the tool detector's order")

        @field_validator("points")
        @classmethod
        def _finite(cls, value):
            for cam, pts in value.items():
                if not pts:
                    raise ValueError(f"camera {cam!r}: give at least one point")
                if not all(math.isfinite(x) for p in pts for x in p):
                    raise ValueError(f"camera {cam!r}: points must be finite")
            return value

    def check_rig(self) -> None:
        unknown = [c for c in self.params.points if c not in self.ctx.rig.cameras]
        if unknown:
            raise LeafError(f"{self.name}: the rig has no camera {unknown[0]!r} "
                            f"(cameras: {', '.join(self.ctx.rig.cameras)})")

    def update(self) -> Status:
        pts = {c: np.array(v, dtype=float) for c, v in self.params.points.items()}
        self.ctx.blackboard.set(self.key("output"), Goal(points=pts, angles={c: None for c in pts}, frames=0))
        return self.succeed(f"goal given in {len(pts)} camera(s)")
