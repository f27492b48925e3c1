"""The turn_screw leaf: spin the tool about its own axis, on robots that can (`Spinner`)."""
from __future__ import annotations

import numpy as np
from py_trees.common import Status
from pydantic import Field

from ...interfaces import Spinner
from ..ports import LeafParams
from .base import Leaf


class TurnScrew(Leaf):
    """Rotate the tool about its own axis by an angle (drives a screw when engaged)."""

    class Params(LeafParams):
        angle_deg: float = Field(720.0, description="total rotation, degrees (sign = direction)")
        rate_deg_s: float = Field(90.0, gt=0, description="rotation speed, deg/s")

    _ok = False             # the robot is a Spinner (set by initialise)

    def initialise(self) -> None:
        robot = self.ctx.robot
        self._ok = isinstance(robot, Spinner)
        if self._ok:
            self._start = robot.spin_angle_deg()
            robot.spin(np.sign(self.params.angle_deg) * self.params.rate_deg_s)

    def update(self) -> Status:
        robot = self.ctx.robot
        if not self._ok:
            return self.fail("the robot cannot rotate its tool (no spin capability)")
        refusal = robot.spin_refusal()
        if refusal:
            return self.fail(refusal)
        turned = abs(robot.spin_angle_deg() - self._start)
        if turned >= abs(self.params.angle_deg):
            robot.spin(0.0)
            return self.succeed(f"turned {turned:.0f}°")
        return self.running(f"turned {turned:.0f}°")

    def terminate(self, new_status: Status) -> None:
        if self._ok:
            self.ctx.robot.spin(0.0)
            if new_status != Status.SUCCESS:
                self.ctx.robot.stop()
