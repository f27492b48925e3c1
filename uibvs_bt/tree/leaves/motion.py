"""Leaves that move the robot open-loop or keep its position: store_joints, move_to,
move_relative, and wait (the rig's clock, not the robot)."""
from __future__ import annotations

from typing import Optional

import numpy as np
from py_trees.common import Status
from pydantic import Field

from ...interfaces import UnitConversions
from ...safety import EnvelopeRefusal
from ..context import Coordinates
from ..ports import AxisValues, LeafParams, OptionalAxisValues, OptionalIn, OptionalOut, OptionalRoles
from .base import AxesLeaf, Leaf


class StoreJoints(AxesLeaf):
    """Store the robot's coordinates (with units) under a label in the run's result.yaml."""

    class Params(LeafParams):
        label: str = Field(description="name of the stored result, e.g. home")
        axes: OptionalRoles("axes") = Field(None, description="coordinates to store (default: all)")
        output: OptionalOut("coordinates") = Field(None, description="also write them to this key")
        settle_timeout_s: float = Field(10.0, gt=0, description="wait at most this for the robot to settle")

    def initialise(self) -> None:
        self._t0 = self.ctx.rig.clock.now()

    def update(self) -> Status:
        robot = self.ctx.robot
        if not robot.is_settled():
            if self.ctx.rig.clock.now() - self._t0 > self.params.settle_timeout_s:
                return self.fail("robot did not settle; refusing to store a moving position")
            return self.running("waiting for the robot to settle")
        idx = self.axis_indices(self.params.axes)
        r = robot.coordinates()
        names = [robot.coordinate_names[i] for i in idx]
        values = {n: float(r[i]) for n, i in zip(names, idx)}
        units = {n: robot.coordinate_units[i] for n, i in zip(names, idx)}
        conv = robot.unit_conversions() if isinstance(robot, UnitConversions) else {}
        extra = {}
        if any(n in conv for n in names):
            extra["converted"] = {"values": {n: conv[n][1] * values[n] for n in names if n in conv},
                                  "units": {n: conv[n][0] for n in names if n in conv}}
        self.ctx.store(self.params.label, values, units, extra)
        if self.params.output:
            self.ctx.blackboard.set(self.key("output"), Coordinates(values, units))
        return self.succeed(f"stored {self.params.label}")


class _Move(Leaf):
    """Commands one target when it starts and succeeds once the robot has settled there."""

    _target: np.ndarray | None = None       # set by initialise
    _refused = ""                           # why the envelope refused the move, set by initialise

    def target(self, r: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def check_axes(self, *by_axis: dict[str, float] | None) -> None:
        """Every axis named in these mappings must exist on the robot (LeafError otherwise)."""
        for values in by_axis:
            if values:
                self.axis_indices(list(values))

    def initialise(self) -> None:
        r = self.ctx.robot.coordinates().copy()
        self._target = self.target(r)
        self._t0 = self.ctx.rig.clock.now()
        try:
            self.ctx.robot.command(self._target)
            self._refused = ""
        except EnvelopeRefusal as exc:
            self._refused = f"safety envelope: {exc}"

    def update(self) -> Status:
        if self._refused:
            return self.fail(self._refused)
        self.ctx.telemetry.target = self._target
        if self.ctx.robot.is_settled():
            return self.succeed("arrived")
        if self.ctx.rig.clock.now() - self._t0 > self.params.timeout_s:
            return self.fail(f"did not arrive within {self.params.timeout_s} s")
        return self.running("moving")

    def terminate(self, new_status: Status) -> None:
        if new_status != Status.SUCCESS and self._target is not None:
            self.ctx.robot.stop()

    def _apply(self, r: np.ndarray, values: dict[str, float], relative: bool) -> np.ndarray:
        out = r.copy()
        idx = self.axis_indices(list(values))
        for i, v in zip(idx, values.values()):
            out[i] = out[i] + v if relative else v
        return out


class MoveTo(_Move):
    """Move to absolute coordinates, or to a stored/blackboard position plus an offset."""

    class Params(LeafParams):
        target: OptionalAxisValues = Field(None, description="absolute coordinates by axis name")
        start: OptionalIn("coordinates") = Field(None, description="start from these coordinates (a key)")
        offset: AxisValues = Field(default_factory=dict, description="added after target/start")
        timeout_s: float = Field(60.0, gt=0, description="fail if not arrived by then")

    def check_rig(self) -> None:
        self.check_axes(self.params.target, self.params.offset)

    def target(self, r):
        p = self.params
        if p.start:
            coords = self.ctx.blackboard.get(self.key("start"))
            r = self._apply(r, coords.values, relative=False)
        if p.target:
            r = self._apply(r, p.target, relative=False)
        return self._apply(r, p.offset, relative=True)


class MoveRelative(_Move):
    """Move by an offset from where the robot is when the leaf starts."""

    class Params(LeafParams):
        offset: AxisValues = Field(description="offset per axis name, robot units")
        timeout_s: float = Field(60.0, gt=0, description="fail if not arrived by then")

    def check_rig(self) -> None:
        self.check_axes(self.params.offset)

    def target(self, r):
        return self._apply(r, self.params.offset, relative=True)


class Wait(Leaf):
    """Wait a number of seconds on the rig's clock (simulated time in simulation)."""

    class Params(LeafParams):
        seconds: float = Field(ge=0, description="how long to wait")

    def initialise(self) -> None:
        self._t0 = self.ctx.rig.clock.now()

    def update(self) -> Status:
        if self.ctx.rig.clock.now() - self._t0 >= self.params.seconds:
            return self.succeed()
        return self.running("waiting")
