"""The image servo leaves: tool points onto goal points, tool image angles onto goal angles.

Both are a `ServoLoop` driven by a `ServoDrive` with a `FeatureSource`; they differ in the
feature kind, the tolerance's units and how the error is reported.
"""
from __future__ import annotations

from typing import Literal, Optional

import numpy as np
from py_trees.common import Status
from pydantic import Field, field_validator

from ...interfaces import settle_frames
from ...servo import ControllerConfig, NoiseAware, ServoLoop, form_angle, form_magnitude, make_estimator
from ..context import Goal, JacobianEstimate
from ..ports import In, OptionalInOut, OptionalRole
from .base import AxesLeaf, LeafError, ServoParams, probe_steps, servo_speed
from .drive import ErrorMeasure, ServoDrive
from .sources import FeatureSource


class ImageServo(AxesLeaf):
    """Common servo machinery: a ServoLoop fed each tick with the robot coordinates and features."""

    key_frames = True

    feature_kind = "point"
    _loop: ServoLoop | None = None          # set by initialise; None until the leaf first runs

    class Params(ServoParams):
        goal: In("goal") = Field(description="goal key written by detect, e.g. '{home}'")
        jacobian: OptionalInOut("jacobian") = Field(
            None, description="start from this Jacobian and write the updated one back "
                              "(default: probe a fresh one)")
        settle_ticks: int = Field(3, ge=1, description="ticks the (averaged) error must be in tolerance")
        gain: float = Field(0.5, gt=0, le=2, description="control gain K of Δr = K·J⁺·(f* − f)")
        estimator: Literal["broyden", "lm", "rls"] = Field("broyden", description="online Jacobian update")
        damping: float = Field(1e-3, ge=0, description="relative damping of the pseudo-inverse")
        max_reinits: int = Field(2, ge=0, description="Jacobian re-initialisations on stall/divergence")
        max_ticks: int = Field(3000, ge=1, description="tick budget")
        lost_ticks: int = Field(3, ge=0, description="ticks a feature may be missing (coasting) "
                                                     "before the robot is stopped to wait for it")
        wait_lost_ticks: int = Field(30, ge=0, description="ticks to wait, stopped, for a lost feature to "
                                                           "come back (a dropout, a frozen camera) before failing")
        coast_when_lost: bool = Field(True, description="while a feature is missing (≤ lost_ticks, and ≤ the "
                                                        "envelope's max_blind_ticks), repeat the last step "
                                                        "rather than stop where it is unseen")
        goal_detector: OptionalRole("detectors") = Field(
            None, description="re-detect the goal with this detector while servoing, so the goal "
                              "follows a camera that was moved (default: the goal key stays fixed)")
        redetect_every: int = Field(10, ge=1, description="ticks between goal re-detections, one camera at a "
                                                          "time: a static goal is re-verified at a low rate")
        rest_frames: int = Field(5, ge=0, description="noise-aware servoing: watch the tool this many frames "
                                                      "at rest first and measure its noise σ (>= 2; 0 turns "
                                                      "it off: the paper's plain thresholds)")
        probe_snr: float = Field(10.0, ge=0, allow_inf_nan=False,
                                 description="noise-aware: a probe axis must change some feature by this "
                                             "many σ (its step is grown until it does)")
        outlier_snr: float = Field(12.0, gt=0, allow_inf_nan=False,
                                   description="noise-aware: a frame whose prediction error exceeds this "
                                               "many σ is a missed frame, not an update")

        @field_validator("rest_frames")
        @classmethod
        def _two_or_none(cls, v):
            if v == 1:
                raise ValueError("rest_frames: 0 (off) or at least 2 (one frame has no spread)")
            return v

    def tolerance(self) -> float:
        return self.params.tolerance_px

    def min_feature_step(self) -> float:
        return self.params.min_feature_step_px

    def min_feature_change(self) -> float:
        return 1.0

    def point_tolerance(self) -> float | None:
        return None

    # The measured noise σ is never taken below a tenth of the stop tolerance (feature units:
    # px for points, the orientation form's units for angles), so a noise-free simulation keeps
    # thresholds that mean something.

    def measure(self) -> ErrorMeasure:
        """The error for people: px against `tolerance_px`."""
        return ErrorMeasure("px", self.params.tolerance_px)

    def source_options(self) -> dict:
        """The kind-specific FeatureSource arguments (orientation form, goal points)."""
        return {}

    def make_source(self, goal: Goal | None) -> FeatureSource:
        p = self.params
        return FeatureSource(self.ctx, p.tool, self._cams, self.feature_kind, goal, **self.source_options())

    def initialise(self) -> None:
        p = self.params
        self._axes = self.axis_indices(p.axes)
        self._cams = self.cameras(p.cameras)
        self._goal = self.ctx.blackboard.get(self.key("goal"))
        self._source = self.make_source(self._goal)
        speed = servo_speed(self, self._axes, p.speed)
        steps = probe_steps(p.probe_step, speed)
        f0 = self._source.observe()
        goal_vec = self._source.goal_vector(f0.size)
        J0 = self._start_jacobian(f0.size)
        period = self.ctx.rig.clock.period_s
        config = ControllerConfig(max_step=speed * period, tolerance=self.tolerance(), gain=p.gain,
                                  damping=p.damping, settle_ticks=p.settle_ticks,
                                  max_ticks=p.max_ticks, lost_ticks=p.lost_ticks,
                                  hold_ticks=p.wait_lost_ticks, point_tolerance=self.point_tolerance())
        estimator = make_estimator(p.estimator, min_feature_step=self.min_feature_step())
        noise = NoiseAware(rest_frames=p.rest_frames, probe_snr=p.probe_snr, outlier_snr=p.outlier_snr,
                           floor=self.tolerance() / 10) if p.rest_frames else None
        self._loop = ServoLoop(goal_vec, estimator, config, probe_steps=steps,
                               min_feature_change=self.min_feature_change(), max_reinits=p.max_reinits,
                               J0=J0, coast_when_lost=p.coast_when_lost, noise_aware=noise,
                               probe_settle_ticks=settle_frames(self.ctx.robot),
                               coast_ticks=self._coast_ticks())
        self._drive = ServoDrive(self, self._loop, self._source, self._axes, self.measure(),
                                 track_goal=self._track_goal)

    def _coast_ticks(self) -> int:
        """Coast at most `lost_ticks`, and never past the safety envelope's blind-command limit:
        then the robot is held still (and waits `wait_lost_ticks`) rather than refused."""
        envelope = getattr(self.ctx.robot, "envelope", None)
        limit = envelope.max_blind_ticks if envelope is not None else self.params.lost_ticks
        return min(self.params.lost_ticks, limit)

    def _start_jacobian(self, n_features: int) -> np.ndarray | None:
        """The Jacobian to start from (the `jacobian` key, checked against this servo), or None."""
        p = self.params
        if not (p.jacobian and self.ctx.blackboard.has(self.key("jacobian"))):
            return None
        est = self.ctx.blackboard.get(self.key("jacobian"))
        if est.J.shape != (n_features, len(self._axes)):
            raise LeafError(f"{self.name}: Jacobian {self.params.jacobian} is {est.J.shape[0]}×"
                            f"{est.J.shape[1]} but this servo needs {n_features}×{len(self._axes)}")
        return est.J

    def _track_goal(self) -> None:
        """Re-detect a static goal: if a camera moved, its image position moved with it. One
        camera per re-detection, in turn (every `redetect_every` ticks), so that a tick never pays
        for a full static-goal detection in every camera at once."""
        role = self.params.goal_detector
        if role is None or self.ctx.tick % self.params.redetect_every:
            return
        cam = self._cams[(self.ctx.tick // self.params.redetect_every) % len(self._cams)]
        det = self.ctx.detect(role, (cam,))[0]
        if not det.found:
            return                              # keep the last goal; a miss is not a new goal
        points, angles = dict(self._goal.points), dict(self._goal.angles)
        points[cam], angles[cam] = np.atleast_2d(det.points), det.angle
        self._goal = Goal(points=points, angles=angles, frames=1)
        self._source.goal_obj = self._goal
        if self.feature_kind == "point":
            self._loop.set_goal(self._source.goal_vector(self._loop.goal.size))

    def update(self) -> Status:
        return self._drive.update()

    def terminate(self, new_status: Status) -> None:
        loop = self._loop
        if loop is None:
            return
        self._drive.finish(new_status)
        if new_status != Status.SUCCESS:
            self.ctx.robot.stop()
        if self.params.jacobian and loop.estimator.initialised:
            names = tuple(np.array(self.ctx.robot.coordinate_names)[self._axes])
            self.ctx.blackboard.set(self.key("jacobian"), JacobianEstimate(
                loop.estimator.J.copy(), self.feature_kind, self._cams, names))


class PointServo(ImageServo):
    """Servo tool image points onto the goal's in every camera (3-DoF position, paper eq. 6)."""

    class Params(ImageServo.Params):
        tolerance_px: float = Field(0.5, gt=0, description="error per camera to converge (px)")
        min_feature_step_px: float = Field(1.0, ge=0, description="skip J updates for moves predicted "
                                                                  "to change f by less than this (px)")
        goal_points: Optional[list[int]] = Field(None, description="which goal points to servo to "
                                                                   "(default: all)")
        point_tolerance_px: Optional[float] = Field(
            None, gt=0, allow_inf_nan=False,
            description="also require every image point within this of its goal (px); default: only "
                        "tolerance_px per camera")

    def source_options(self) -> dict:
        return {"goal_points": self.params.goal_points}

    def point_tolerance(self) -> float | None:
        return self.params.point_tolerance_px


class OrientationServo(ImageServo):
    """Align the tool's image angle with the goal's in every camera (2 rotations per tool axis)."""

    feature_kind = "orientation"

    class Params(ImageServo.Params):
        tolerance_deg: float = Field(0.1, gt=0, description="angle error per camera to converge (deg)")
        form: Literal["signed", "energy"] = Field(
            "signed", description="feature: wrapped angle error (default) or the paper's energy")
        min_feature_step_deg: float = Field(0.05, ge=0, description="skip J updates for moves "
                                                                    "predicted to turn less than this")

    def source_options(self) -> dict:
        return {"form": self.params.form}

    def tolerance(self) -> float:
        return form_magnitude(np.radians(self.params.tolerance_deg), self.params.form)

    def min_feature_step(self) -> float:
        return form_magnitude(np.radians(self.params.min_feature_step_deg), self.params.form)

    def min_feature_change(self) -> float:
        return 1e-3 if self.params.form == "signed" else 1e-7

    def measure(self) -> ErrorMeasure:
        form = self.params.form
        return ErrorMeasure("deg", self.params.tolerance_deg,
                            lambda worst: float(np.degrees(form_angle(worst, form))))
