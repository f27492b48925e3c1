"""Feature sources: this tick's detections turned into the servo's feature vector f and its goal.

A servo leaf owns one source; the servo loop only ever sees `Features`. Sources differ in what
they measure (image points, image angles, a tip-to-shadow distance), not in how the servo runs.
"""
from __future__ import annotations

from typing import Literal

import numpy as np

from ...servo import Features, distance_feature, orientation_features, point_features
from ..context import Goal, RunContext
from .base import LeafError

FeatureKind = Literal["point", "orientation"]


class FeatureSource:
    """Builds the servo's feature vector f from this tick's detections of the tool.

    point: tool image points per camera; orientation: tool image angle per camera against the
    goal's angle (form "signed" or the paper's "energy")."""

    def __init__(self, ctx: RunContext, tool: str, cameras: tuple[str, ...], kind: str,
                 goal: Goal | None, form: str = "signed", goal_points: list[int] | None = None):
        self.ctx, self.tool, self.cameras, self.kind, self.form = ctx, tool, cameras, kind, form
        self.goal_obj = goal
        self.goal_points = goal_points
        self._n: int | None = None           # points per camera the tool detector gives
        if kind == "orientation" and goal is not None:
            missing = [c for c in cameras if goal.angles.get(c) is None]
            if missing:
                raise LeafError(f"goal has no image angle in {', '.join(missing)}; detect it with an "
                                f"axis detector (two points or an angle)")

    def observe(self) -> Features:
        f = self._features(self.ctx.detect(self.tool, self.cameras))
        self.ctx.steering_features(f.complete)
        return f

    def _features(self, dets) -> Features:
        if self.kind == "point":
            pts = [d.points if d.found else None for d in dets]
            n = next((p.shape[0] for p in pts if p is not None), None) or self._points_per_camera()
            self._n = n
            return point_features(pts, names=self.cameras, points_per_camera=n)
        goal_angles = [[self.goal_obj.angles[c]] for c in self.cameras] if self.goal_obj else \
            [[0.0] for _ in self.cameras]
        angles = [[d.angle] if d.found and d.angle is not None else None for d in dets]
        return orientation_features(angles, goal_angles, form=self.form, names=self.cameras)

    def _points_per_camera(self) -> int:
        """How many points a camera that saw nothing would have given: as many as last time,
        else as many as the goal has, else one."""
        if self._n is not None:
            return self._n
        if self.goal_obj is not None and self.cameras[0] in self.goal_obj.points:
            p = np.atleast_2d(self.goal_obj.points[self.cameras[0]])
            return len(self.goal_points) if self.goal_points is not None else p.shape[0]
        return 1

    def goal_vector(self, size: int) -> np.ndarray:
        if self.kind == "orientation":
            return np.zeros(size)
        pts = []
        for c in self.cameras:
            p = np.atleast_2d(self.goal_obj.points[c])
            if self.goal_points is not None:
                p = p[self.goal_points]
            pts.append(p.ravel())
        goal = np.concatenate(pts)
        if goal.size != size:
            raise LeafError(f"goal has {goal.size // 2} point(s) per camera pair but the tool detector "
                            f"gives {size // 2}; choose goal points with goal_points: [i]")
        return goal


class ShadowDistanceSource:
    """The pixel distance from a tool tip to its shadow in one camera, servoed down to `stop_px`.

    Keeps every (axis coordinate, distance) pair it measured in `seen`, so the shadow servo can
    fit a line to the descent and finish where it reaches zero."""

    def __init__(self, ctx: RunContext, tool: str, shadow: str, camera: str, axis: int,
                 stop_px: float):
        self.ctx, self.tool, self.shadow, self.camera = ctx, tool, shadow, (camera,)
        self.axis, self.stop_px = axis, stop_px
        self.seen: list[tuple[float, float]] = []        # (axis coordinate, distance px)

    def observe(self) -> Features:
        t = self.ctx.detect(self.tool, self.camera)[0]
        s = self.ctx.detect(self.shadow, self.camera)[0]
        f = distance_feature(t.points[0] if t.found else None,
                             s.points[0] if s.found else None, name=self.camera[0])
        self.ctx.steering_features(f.complete)
        if f.complete:
            self.seen.append((float(self.ctx.robot.coordinates()[self.axis]), float(f.values[0])))
        return f

    def goal_vector(self, size):
        return np.full(size, self.stop_px)
