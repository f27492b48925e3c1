"""The shadow servo leaf: bring a tool tip down onto a surface by its shadow in a side view."""
from __future__ import annotations

from typing import Optional

import numpy as np
from py_trees.common import Status
from pydantic import Field

from ...interfaces import settle_frames
from ...servo import BroydenEstimator, ControllerConfig, Features, ServoLoop, fit_line
from ..ports import LeafParams, Role
from .base import Leaf, servo_speed
from .drive import ErrorMeasure, ServoDrive
from .sources import ShadowDistanceSource


class ShadowServo(Leaf):
    """1-DoF servo of the tip-to-shadow pixel distance in one camera down to zero (tray surface).

    In the last pixels the tip hides its own shadow, so the servo can stop `stop_px` short and
    cover the rest in one move: to where the straight line fitted to every (axis, distance) pair
    measured on the way down reaches zero. The distance is linear in height, and a fit over the
    whole descent averages out the detector noise that a Jacobian from a few small steps keeps.
    """

    _loop: ServoLoop | None = None          # set by initialise; None until the leaf first runs
    key_frames = True

    class Params(LeafParams):
        tool: Role("detectors") = Field(description="detector role of the tool tip")
        shadow: Role("detectors") = Field(description="detector role of the tip's shadow")
        camera: Role("cameras") = Field("side", description="camera that sees tip and shadow apart")
        axis: str = Field("z", description="the one robot axis to move")
        probe_step: Optional[float] = Field(None, gt=0, description="probe step (robot units); start "
                                                                    "at least this far from the surface")
        speed: Optional[float] = Field(None, gt=0, description="max speed, robot units/s")
        tolerance_px: float = Field(0.5, gt=0, description="tolerance on the tip-to-shadow distance (px)")
        stop_px: float = Field(0.0, ge=0, description="servo the distance down to this (px), then move "
                                                      "open-loop to where a line fitted to the distances "
                                                      "measured on the way down reaches zero; > 0 where "
                                                      "the shadow vanishes under the tip before they meet")
        max_final_move: Optional[float] = Field(None, gt=0, description="refuse a final move longer than "
                                                                        "this (robot units; default: no "
                                                                        "limit)")
        settle_ticks: int = Field(3, ge=1, description="ticks the distance must stay in tolerance")
        gain: float = Field(0.5, gt=0, le=1, description="gain (≤ 1 so the tip never overshoots)")
        max_reinits: int = Field(1, ge=0, description="Jacobian re-initialisations on stall")
        max_ticks: int = Field(3000, ge=1, description="tick budget")
        lost_ticks: int = Field(3, ge=0, description="ticks tip or shadow may be missing before the robot "
                                                     "is stopped to wait for them")
        wait_lost_ticks: int = Field(30, ge=0, description="ticks to wait, stopped, for tip and shadow to "
                                                           "come back before failing")

    def check_rig(self) -> None:
        self.axis_indices([self.params.axis])

    def initialise(self) -> None:
        p = self.params
        self._axes = self.axis_indices([p.axis])
        self._source = ShadowDistanceSource(self.ctx, p.tool, p.shadow, p.camera, self._axes[0],
                                            p.stop_px)
        speed = servo_speed(self, self._axes, p.speed)
        step = np.array([p.probe_step]) if p.probe_step else 0.1 * speed
        config = ControllerConfig(max_step=speed * self.ctx.rig.clock.period_s,
                                  tolerance=p.tolerance_px, gain=p.gain,
                                  settle_ticks=p.settle_ticks, max_ticks=p.max_ticks,
                                  lost_ticks=p.lost_ticks, hold_ticks=p.wait_lost_ticks)
        # Skip J updates for steps predicted to change the distance by < 1 px: at slow speeds one
        # step is below the detectors' noise, and such secants flip J's sign (the servo stalls).
        self._loop = ServoLoop(np.full(1, p.stop_px), BroydenEstimator(min_feature_step=1.0), config,
                               probe_steps=step,
                               min_feature_change=0.5, max_reinits=p.max_reinits,
                               probe_settle_ticks=settle_frames(self.ctx.robot))
        # The error is the distance's distance to stop_px, against tolerance_px.
        self._drive = ServoDrive(self, self._loop, self._source, self._axes,
                                 ErrorMeasure("px", p.tolerance_px), final_move=self.final_move)

    def final_move(self, r: np.ndarray, features: Features) -> np.ndarray | str | None:
        """Robot target where the line through the descent's distances reaches zero, None when
        the servo went all the way (stop_px 0), or why the move is refused."""
        p = self.params
        if p.stop_px <= 0:
            return None
        pts = np.array(self._source.seen)
        if len(pts) < 5 or np.ptp(pts[:, 1]) < p.stop_px:
            return (f"final move: the descent measured too little ({len(pts)} distances spanning "
                    f"{np.ptp(pts[:, 1]) if len(pts) else 0:.1f} px) to extrapolate to zero; start higher")
        line = fit_line(pts[:, 0], pts[:, 1])
        if line.rms > max(1.0, 0.1 * p.stop_px):
            return f"final move: the distance is not linear on the way down (line fit rms {line.rms:.2f} px)"
        target = r.copy()
        target[self._axes[0]] = line.zero
        move = target[self._axes[0]] - r[self._axes[0]]
        limit = p.max_final_move if p.max_final_move is not None else np.inf
        if abs(move) > limit:
            return f"final move {move:.4g} exceeds max_final_move={limit:g} (distance {features.values[0]:.2f} px)"
        return target

    def update(self) -> Status:
        return self._drive.update()

    def terminate(self, new_status: Status) -> None:
        if self._loop is None:
            return
        self._drive.finish(new_status)
        if new_status != Status.SUCCESS:
            self.ctx.robot.stop()
