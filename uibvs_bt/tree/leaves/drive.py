"""One servo tick on the rig: the part every servo leaf shares, held by composition.

A `ServoDrive` feeds a `ServoLoop` with the robot's coordinates and a source's features, commands
the loop's targets on the servoed axes, reports telemetry, and after convergence optionally makes
one final move before waiting for the robot to come to rest. Leaves differ in their source, how
they report the error and whether they finish with a final move — given to the drive, not
overridden in a shared base class.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np
from py_trees.common import Status

from ...safety import EnvelopeRefusal
from ...servo import Features, Outcome, ProbeError, ServoInputError, ServoLoop
from .base import Leaf

# After convergence: robot target for a final move, None to stay, or why the move is refused.
FinalMove = Callable[[np.ndarray, Features], "np.ndarray | str | None"]


@dataclass(frozen=True)
class ErrorMeasure:
    """How a servo states its error for people: in the task's units (px or deg), next to the
    tolerance the task gave, so a run can say pass or fail per leaf."""

    unit: str                                   # "px" or "deg"
    tolerance: float                            # the task's tolerance, in `unit`
    convert: Callable[[float], float] = float   # the loop's error (feature units) → `unit`


class ServoDrive:
    """Runs `loop` for `leaf` on the robot axes `axes` (indices), one tick per `update()`."""

    def __init__(self, leaf: Leaf, loop: ServoLoop, source, axes: np.ndarray,
                 measure: ErrorMeasure, final_move: FinalMove | None = None,
                 track_goal: Callable[[], None] | None = None):
        self.leaf, self.loop, self.source, self.axes = leaf, loop, source, axes
        self.measure, self.final_move, self.track_goal = measure, final_move, track_goal
        self.settling = False               # converged: waiting for the robot to come to rest
        self.holding = False                # features lost: the robot stopped, waiting for them
        self.start_s = leaf.ctx.rig.clock.now()
        self.last_error = math.nan          # latest measured error, in measure.unit
        self.converged_error = math.nan     # the settle-averaged error that converged
        self._finished = False

    def _report(self, worst: float) -> None:
        value = float(self.measure.convert(worst))
        self.last_error = value
        if self.measure.unit == "deg":
            self.leaf.ctx.telemetry.error_deg = value
        else:
            self.leaf.ctx.telemetry.error_px = value

    def finish(self, status: Status) -> None:
        """Record the servo's outcome once, when its leaf ends: converged, failed or halted, the
        final error against the task's tolerance (result.yaml `servos`)."""
        if self._finished:
            return
        self._finished = True
        state = {Status.SUCCESS: "converged", Status.FAILURE: "failed"}.get(status, "halted")
        error = self.converged_error if state == "converged" else self.last_error
        m = self.measure
        self.leaf.ctx.servo_outcome({
            "leaf": self.leaf.name, "status": state,
            "error": None if not math.isfinite(error) else error, "tolerance": float(m.tolerance),
            "unit": m.unit, "passed": bool(state == "converged" and error <= m.tolerance),
            "start_s": float(self.start_s), "end_s": float(self.leaf.ctx.rig.clock.now())})

    def update(self) -> Status:
        leaf, loop = self.leaf, self.loop
        robot = leaf.ctx.robot
        tel = leaf.ctx.telemetry
        if self.settling:
            if robot.is_settled():
                return leaf.succeed(f"converged, {loop.reinits} re-inits")
            return leaf.running("converged: settling")
        r = robot.coordinates()
        f = self.source.observe()
        if self.track_goal is not None:
            self.track_goal()
        tel.features, tel.goal = f.values, loop.goal
        try:
            tick = loop.tick(r[self.axes], f, settled=robot.is_settled())
        except (ProbeError, ServoInputError) as exc:
            return leaf.fail(str(exc))
        if tick.group_errors is not None and np.all(np.isfinite(tick.group_errors)):
            self._report(float(np.max(tick.group_errors)))
        if tick.control is not None:
            tel.condition = tick.control.condition
        if tick.outcome is Outcome.CONVERGED:
            if tick.control is not None and math.isfinite(tick.control.settled_error):
                self.converged_error = float(self.measure.convert(tick.control.settled_error))
            else:
                self.converged_error = self.last_error
            return self._converged(r, f)
        if tick.outcome.finished:
            detail = tick.reason if tick.reason and tick.reason != tick.outcome.value else ""
            return leaf.fail(f"{tick.outcome.value}: {detail}" if detail else tick.outcome.value)
        if tick.hold:
            robot.stop()                    # blind past the coasting ticks: wait where it is
            if not self.holding:
                leaf.ctx.event(leaf.name, "HOLD", f"robot stopped: {tick.reason}")
        self.holding = tick.hold
        if tick.target is not None:
            full = r.copy()
            full[self.axes] = tick.target
            try:
                robot.command(full)
            except EnvelopeRefusal as exc:
                return leaf.fail(f"safety envelope: {exc}")
            tel.target = full
        return leaf.running(tick.reason or tick.phase.value)

    def _converged(self, r: np.ndarray, f: Features) -> Status:
        robot = self.leaf.ctx.robot
        robot.stop()
        self.settling = True
        finish = self.final_move(r, f) if self.final_move is not None else None
        if isinstance(finish, str):
            return self.leaf.fail(finish)
        if finish is not None:
            try:
                robot.command(finish)
            except EnvelopeRefusal as exc:
                return self.leaf.fail(f"safety envelope: {exc}")
            self.leaf.ctx.telemetry.target = finish
            return self.leaf.running("converged: final move")
        return self.leaf.running("converged: settling")
