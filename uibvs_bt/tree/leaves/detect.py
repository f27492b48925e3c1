"""The detect leaf: where the goal is, from a few frames of a detector, before any servo runs."""
from __future__ import annotations

import numpy as np
from py_trees.common import Status
from pydantic import Field

from ..context import Goal
from ..ports import LeafParams, OptionalRoles, Out, Role
from .base import Leaf


class Detect(Leaf):
    """Run a detector on the cameras and write the (frame-averaged) goal features to a key."""

    class Params(LeafParams):
        detector: Role("detectors") = Field(description="detector role in the rig, e.g. cone_vertex")
        output: Out("goal") = Field(description="blackboard key to write the goal to, e.g. '{home}'")
        cameras: OptionalRoles("cameras") = Field(None, description="cameras to use (default: all)")
        frames: int = Field(3, ge=1, description="frames to average (static goals: noise / √frames)")
        max_misses: int = Field(5, ge=0, description="frames a camera may miss before failing")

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
                        frames=p.frames)
            self.ctx.blackboard.set(self.key("output"), goal)
            return self.succeed(f"{p.detector} detected in {len(self._cams)} cameras")
        return self.running(f"detecting {p.detector}")
