"""The init_jacobian leaf: probe the image Jacobian before servoing, one probe move a tick.

The probe itself is the servo core's `ProbeStepper` (the same one `ServoLoop` re-initialises
with); this leaf only commands its targets, feeds it features and writes J to the blackboard.
Unlike a servo's own probe it has no goal features to fall back on, so a pose where the tool is
not seen fails at once.
"""
from __future__ import annotations

from typing import Literal, Optional

import numpy as np
from py_trees.common import Status
from pydantic import Field

from ...interfaces import settle_frames
from ...safety import EnvelopeRefusal
from ...servo import ProbeError, ProbeStep, ProbeStepper, ProbeWait
from ..context import JacobianEstimate
from ..ports import OptionalIn, Out
from .base import AxesLeaf, LeafError, ServoParams, probe_steps, servo_speed
from .sources import FeatureKind, FeatureSource


class InitJacobian(AxesLeaf):
    """Estimate the image Jacobian by central differences (paper eq. 3), one probe move a tick."""

    class Params(ServoParams):
        feature: FeatureKind = Field("point", description="feature kind the Jacobian is for")
        goal: OptionalIn("goal") = Field(None, description="goal key (needed for orientation features)")
        form: Literal["signed", "energy"] = Field("signed", description="orientation feature form")
        output: Out("jacobian") = Field(description="key to write the Jacobian to, e.g. '{J}'")
        min_feature_change: float = Field(1.0, ge=0, description="smallest feature change a probe "
                                                                  "must cause (px, or rad for angles)")
        settle_ticks: Optional[int] = Field(None, ge=0, description="frames to wait after each probe move "
                                                                    "(default: the robot's settle_frames)")

    def initialise(self) -> None:
        p = self.params
        self._axes = self.axis_indices(p.axes)
        self._cams = self.cameras(p.cameras)
        goal = self.ctx.blackboard.get(self.key("goal")) if p.goal else None
        if p.feature == "orientation" and goal is None:
            raise LeafError(f"{self.name}: orientation features need a goal key")
        self._source = FeatureSource(self.ctx, p.tool, self._cams, p.feature, goal, p.form)
        speed = servo_speed(self, self._axes, p.speed)
        self._steps = probe_steps(p.probe_step, speed)
        self._r_full = self.ctx.robot.coordinates().copy()
        self._probe = ProbeStepper(self._r_full[self._axes], self._steps, p.min_feature_change,
                                   settle_ticks=settle_frames(self.ctx.robot) if p.settle_ticks is None
                                   else p.settle_ticks)
        self._refused = self._command(self._probe.next_target())

    def _command(self, target_axes) -> str:
        """Command a probe pose; why the safety envelope refused it, or ""."""
        full = self._r_full.copy()
        full[self._axes] = target_axes
        try:
            self.ctx.robot.command(full)
        except EnvelopeRefusal as exc:
            return f"safety envelope: {exc}"
        self.ctx.telemetry.target = full
        return ""

    def update(self) -> Status:
        robot = self.ctx.robot
        if self._refused:
            return self.fail(self._refused)
        try:
            waiting = self._probe.wait(robot.is_settled())
        except ProbeError as exc:               # ProbeTimeout: the robot never settled
            return self.fail(str(exc))
        if waiting is ProbeWait.MOVING:
            return self.running("probing: moving")
        if waiting is ProbeWait.SETTLING:
            return self.running("probing: settling")
        f = self._source.observe()
        self.ctx.telemetry.features = f.values
        if not f.complete:
            return self.fail(f"tool not seen during the probe by {', '.join(f.missing)}")
        if self._probe.record(robot.coordinates()[self._axes], f) is ProbeStep.NEXT:
            refused = self._command(self._probe.next_target())
            return self.fail(refused) if refused else self.running("probing")
        try:
            J = self._probe.jacobian()
        except ProbeError as exc:
            return self.fail(str(exc))
        names = tuple(np.array(robot.coordinate_names)[self._axes])
        self.ctx.blackboard.set(self.key("output"),
                                JacobianEstimate(J, self.params.feature, self._cams, names))
        self.ctx.telemetry.condition = float(np.linalg.cond(J))
        return self.succeed("Jacobian initialised")

    def terminate(self, new_status: Status) -> None:
        if new_status != Status.SUCCESS:
            self.ctx.robot.stop()
