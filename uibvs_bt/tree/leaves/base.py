"""What every leaf shares: the `Leaf` base, its error, and the parameters of the servo leaves.

Leaves are thin: they wire the servo math (`uibvs_bt.servo`) to the rig's robot, cameras and
detectors. Every leaf that moves the robot stops it when it is halted (preempted, timed out,
interrupted) or fails. Parameters are pydantic models (`Params`), so the task file is validated
before anything moves and `uibvs schema` can export them.
"""
from __future__ import annotations

from typing import Optional, Union

import numpy as np
import py_trees
from py_trees.common import Status
from pydantic import Field

from ...numbers import Positive
from ..context import RunContext
from ..ports import LeafParams, OptionalRoles, Role, key_name

Step = Union[Positive, list[Positive]]     # one value for every axis, or one per axis


class LeafError(Exception):
    """A leaf cannot be built for this rig (e.g. an axis name the robot does not have)."""


class Leaf(py_trees.behaviour.Behaviour):
    """Base of all leaves: holds validated params, the run context and the task-file node
    (`spec`, a `NodeSpec`, None when built outside a task file)."""

    Params: type[LeafParams] = LeafParams
    key_frames = False      # the run keeps this leaf's first and last camera frames (servo leaves)

    def __init__(self, name: str, params: LeafParams, ctx: RunContext, spec=None):
        super().__init__(name=name)
        self.params = params
        self.ctx = ctx
        self.spec = spec
        self.reason = ""

    def check_rig(self) -> None:
        """Raise LeafError when the params do not fit the rig (e.g. an axis the robot lacks).

        Called once when the tree is built, so a mismatch is reported before anything moves;
        leaves that name robot axes override it."""

    def key(self, field_name: str) -> str | None:
        value = getattr(self.params, field_name)
        return None if value is None else key_name(value)

    def fail(self, reason: str) -> Status:
        self.reason = reason
        self.feedback_message = reason
        return Status.FAILURE

    def running(self, message: str = "") -> Status:
        self.feedback_message = message
        return Status.RUNNING

    def succeed(self, message: str = "") -> Status:
        self.feedback_message = message
        return Status.SUCCESS

    # helpers shared by leaves --------------------------------------------------------------
    def axis_indices(self, axes: list[str] | None) -> np.ndarray:
        names = list(self.ctx.robot.coordinate_names)
        if axes is None:
            return np.arange(len(names))
        missing = [a for a in axes if a not in names]
        if missing:
            raise LeafError(f"{self.name}: robot has no axis {missing[0]!r} (axes: {', '.join(names)})")
        return np.array([names.index(a) for a in axes])

    def cameras(self, names: list[str] | None) -> tuple[str, ...]:
        return tuple(names) if names else tuple(self.ctx.rig.cameras)


def per_axis(name: str, value: Step | None, n: int) -> np.ndarray | None:
    """One value per axis from a scalar (broadcast) or a list (checked), None stays None."""
    if value is None:
        return None
    arr = np.broadcast_to(np.asarray(value, dtype=float), (n,)) if np.ndim(value) == 0 \
        else np.asarray(value, dtype=float)
    if arr.shape != (n,):
        raise LeafError(f"{name}: expected one value or {n} (one per axis), got {len(arr)}")
    return arr.copy()


def servo_speed(leaf: Leaf, axes: np.ndarray, speed: Step | None) -> np.ndarray:
    """Per-axis servo speed on `axes` (indices): the requested one, never above the robot's limits."""
    limits = np.asarray(leaf.ctx.robot.speed_limits(), dtype=float)[axes]
    asked = per_axis("speed", speed, len(axes))
    if asked is None:
        return limits
    if np.any(asked <= 0):
        raise LeafError(f"{leaf.name}: speed must be > 0, got {asked}")
    return np.minimum(asked, limits)


def probe_steps(probe_step: Step | None, speed: np.ndarray) -> np.ndarray:
    """Central-difference step per axis: the requested one, else 0.1 s of travel at `speed`."""
    steps = per_axis("probe_step", probe_step, len(speed))
    return steps if steps is not None else 0.1 * speed


class ServoParams(LeafParams):
    """Parameters shared by the servo leaves and init_jacobian."""

    tool: Role("detectors") = Field(description="detector role of the tool feature, e.g. forceps_tip")
    axes: OptionalRoles("axes") = Field(None, description="robot axes to move (default: all)")
    cameras: OptionalRoles("cameras") = Field(None, description="cameras to use (default: all)")
    probe_step: Optional[Step] = Field(
        None, description="central-difference step per axis in robot units "
                          "(default: 0.1 s of travel at the servo speed)")
    speed: Optional[Step] = Field(None, description="max speed per axis, robot units/s "
                                                    "(default and cap: the robot's limits)")


class AxesLeaf(Leaf):
    """A leaf whose `axes` parameter names robot axes (default: all); checked against the rig."""

    def check_rig(self) -> None:
        if self.params.axes is not None:
            self.axis_indices(self.params.axes)
