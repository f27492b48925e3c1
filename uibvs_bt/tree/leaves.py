"""Built-in leaves. Each is a py_trees Behaviour doing one tick of work per tick, never blocking.

Leaves are thin: they wire the servo math (`uibvs_bt.servo`) to the rig's robot, cameras and
detectors. Every leaf that moves the robot stops it when it is halted (preempted, timed out,
interrupted) or fails. Parameters are pydantic models (`Params`), so the task file is validated
before anything moves and `uibvs schema` can export them.
"""
from typing import Literal, Optional, Union

import numpy as np
import py_trees
from py_trees.common import Status
from pydantic import Field

from ..servo import (BroydenEstimator, CentralDifferenceProbe, ControllerConfig, Features,
                     Outcome, ProbeError, ServoInputError, ServoLoop, distance_feature,
                     make_estimator, orientation_features, point_features)
from .context import Coordinates, Goal, JacobianEstimate, RunContext
from .ports import (In, LeafParams, OptionalIn, OptionalInOut, OptionalOut, OptionalRole,
                    OptionalRoles, Out, Role, key_name)

Step = Union[float, list[float]]


class LeafError(Exception):
    """A leaf cannot be built for this rig (e.g. an axis name the robot does not have)."""


class Leaf(py_trees.behaviour.Behaviour):
    """Base of all leaves: holds validated params and the run context."""

    Params: type[LeafParams] = LeafParams

    def __init__(self, name: str, params: LeafParams, ctx: RunContext):
        super().__init__(name=name)
        self.params = params
        self.ctx = ctx
        self.reason = ""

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


def _per_axis(name: str, value: Step | None, n: int) -> np.ndarray | None:
    if value is None:
        return None
    arr = np.broadcast_to(np.asarray(value, dtype=float), (n,)) if np.ndim(value) == 0 \
        else np.asarray(value, dtype=float)
    if arr.shape != (n,):
        raise LeafError(f"{name}: expected one value or {n} (one per axis), got {len(arr)}")
    return arr.copy()


# -- features from detections -------------------------------------------------------------------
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
        if kind == "orientation" and goal is not None:
            missing = [c for c in cameras if goal.angles.get(c) is None]
            if missing:
                raise LeafError(f"goal has no image angle in {', '.join(missing)}; detect it with an "
                                f"axis detector (two points or an angle)")

    def observe(self) -> Features:
        dets = self.ctx.detect(self.tool, self.cameras)
        if self.kind == "point":
            pts = [d.points if d.found else None for d in dets]
            n = next((p.shape[0] for p in pts if p is not None), 1)
            return point_features(pts, names=self.cameras, points_per_camera=n)
        goal_angles = [[self.goal_obj.angles[c]] for c in self.cameras] if self.goal_obj else \
            [[0.0] for _ in self.cameras]
        angles = [[d.angle] if d.found and d.angle is not None else None for d in dets]
        return orientation_features(angles, goal_angles, form=self.form, names=self.cameras)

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


# -- detect -----------------------------------------------------------------------------------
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


# -- Jacobian initialisation -------------------------------------------------------------------
class ServoParams(LeafParams):
    """Parameters shared by the servo leaves and init_jacobian."""

    tool: Role("detectors") = Field(description="detector role of the tool feature, e.g. forceps_tip")
    axes: Optional[list[str]] = Field(None, description="robot axes to move (default: all)")
    cameras: OptionalRoles("cameras") = Field(None, description="cameras to use (default: all)")
    probe_step: Optional[Step] = Field(
        None, description="central-difference step per axis in robot units "
                          "(default: 0.1 s of travel at the servo speed)")
    speed: Optional[Step] = Field(None, description="max speed per axis, robot units/s "
                                                    "(default and cap: the robot's limits)")


class InitJacobian(Leaf):
    """Estimate the image Jacobian by central differences (paper eq. 3), one probe move a tick."""

    class Params(ServoParams):
        feature: FeatureKind = Field("point", description="feature kind the Jacobian is for")
        goal: OptionalIn("goal") = Field(None, description="goal key (needed for orientation features)")
        form: Literal["signed", "energy"] = Field("signed", description="orientation feature form")
        output: Out("jacobian") = Field(description="key to write the Jacobian to, e.g. '{J}'")
        min_feature_change: float = Field(1.0, ge=0, description="smallest feature change a probe "
                                                                  "must cause (px, or rad for angles)")
        settle_ticks: int = Field(1, ge=0, description="frames to wait after each probe move")

    def initialise(self) -> None:
        p = self.params
        self._axes = self.axis_indices(p.axes)
        self._cams = self.cameras(p.cameras)
        goal = self.ctx.blackboard.get(self.key("goal")) if p.goal else None
        if p.feature == "orientation" and goal is None:
            raise LeafError(f"{self.name}: orientation features need a goal key")
        self._source = FeatureSource(self.ctx, p.tool, self._cams, p.feature, goal, p.form)
        speed = servo_speed(self, p.speed)
        steps = _per_axis("probe_step", p.probe_step, len(self._axes))
        self._steps = steps if steps is not None else 0.1 * speed
        self._r_full = self.ctx.robot.coordinates().copy()
        self._probe = CentralDifferenceProbe(self._r_full[self._axes], self._steps,
                                             p.min_feature_change)
        self._wait = 0
        self._command(self._probe.next_target())

    def _command(self, target_axes) -> None:
        full = self._r_full.copy()
        full[self._axes] = target_axes
        self.ctx.robot.command(full)
        self.ctx.telemetry.target = full

    def update(self) -> Status:
        robot = self.ctx.robot
        if not robot.is_settled():
            self._wait = 0
            return self.running("probing: moving")
        if self._wait < self.params.settle_ticks:
            self._wait += 1
            return self.running("probing: settling")
        f = self._source.observe()
        self.ctx.telemetry.features = f.values
        if not f.complete:
            return self.fail(f"tool not seen during the probe by {', '.join(f.missing)}")
        self._probe.record(robot.coordinates()[self._axes], f.values)
        self._wait = 0
        if not self._probe.done:
            self._command(self._probe.next_target())
            return self.running("probing")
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


def servo_speed(leaf: Leaf, speed: Step | None) -> np.ndarray:
    """Per-axis servo speed: the requested one, never above the robot's limits."""
    axes = leaf.axis_indices(getattr(leaf.params, "axes", None))
    limits = np.asarray(leaf.ctx.robot.speed_limits(), dtype=float)[axes]
    asked = _per_axis("speed", speed, len(axes))
    if asked is None:
        return limits
    if np.any(asked <= 0):
        raise LeafError(f"{leaf.name}: speed must be > 0, got {asked}")
    return np.minimum(asked, limits)


# -- servo leaves ----------------------------------------------------------------------------
class _Servo(Leaf):
    """Common servo machinery: a ServoLoop fed each tick with the robot coordinates and features."""

    feature_kind = "point"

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
        lost_ticks: int = Field(3, ge=0, description="ticks a feature may be missing before failing")
        coast_when_lost: bool = Field(True, description="while a feature is missing (≤ lost_ticks), repeat "
                                                        "the last step rather than stop where it is unseen")
        goal_detector: OptionalRole("detectors") = Field(
            None, description="re-detect the goal with this detector while servoing, so the goal "
                              "follows a camera that was moved (default: the goal key stays fixed)")
        redetect_every: int = Field(1, ge=1, description="ticks between goal re-detections")

    def tolerance(self) -> float:
        return self.params.tolerance_px

    def make_source(self, goal: Goal | None) -> FeatureSource:
        p = self.params
        return FeatureSource(self.ctx, p.tool, self._cams, self.feature_kind, goal,
                             getattr(p, "form", "signed"), getattr(p, "goal_points", None))

    def initialise(self) -> None:
        p = self.params
        self._axes = self.axis_indices(p.axes)
        self._cams = self.cameras(p.cameras)
        self._goal = self.ctx.blackboard.get(self.key("goal"))
        self._source = self.make_source(self._goal)
        speed = servo_speed(self, p.speed)
        steps = _per_axis("probe_step", p.probe_step, len(self._axes))
        steps = steps if steps is not None else 0.1 * speed
        f0 = self._source.observe()
        goal_vec = self._source.goal_vector(f0.size)
        J0 = None
        if p.jacobian and self.ctx.blackboard.has(self.key("jacobian")):
            est = self.ctx.blackboard.get(self.key("jacobian"))
            if est.J.shape != (f0.size, len(self._axes)):
                raise LeafError(f"{self.name}: Jacobian {self.params.jacobian} is {est.J.shape[0]}×"
                                f"{est.J.shape[1]} but this servo needs {f0.size}×{len(self._axes)}")
            J0 = est.J
        period = self.ctx.rig.clock.period_s
        config = ControllerConfig(max_step=speed * period, tolerance=self.tolerance(), gain=p.gain,
                                  damping=p.damping, settle_ticks=p.settle_ticks,
                                  max_ticks=p.max_ticks, lost_ticks=p.lost_ticks)
        estimator = make_estimator(p.estimator, min_feature_step=self.min_feature_step())
        self._loop = ServoLoop(goal_vec, estimator, config, probe_steps=steps,
                               min_feature_change=self.min_feature_change(), max_reinits=p.max_reinits,
                               J0=J0, coast_when_lost=p.coast_when_lost)
        self._full0 = self.ctx.robot.coordinates().copy()
        self._settling = False
        self._final: Outcome | None = None

    def min_feature_step(self) -> float:
        return self.params.min_feature_step_px

    def _track_goal(self) -> None:
        """Re-detect a static goal: if a camera moved, its image position moved with it."""
        role = getattr(self.params, "goal_detector", None)
        if role is None or self.ctx.tick % self.params.redetect_every:
            return
        dets = self.ctx.detect(role, self._cams)
        if not all(d.found for d in dets):
            return                              # keep the last goal; a miss is not a new goal
        self._goal = Goal(points={c: np.atleast_2d(d.points) for c, d in zip(self._cams, dets)},
                          angles={c: d.angle for c, d in zip(self._cams, dets)}, frames=1)
        self._source.goal_obj = self._goal
        if self.feature_kind == "point":
            self._loop.set_goal(self._source.goal_vector(self._loop.goal.size))

    def report_error(self, worst: float) -> None:
        self.ctx.telemetry.error_px = worst

    def final_move(self, r: np.ndarray, features: Features) -> np.ndarray | str | None:
        """Robot target to move to after converging, None to stay, or why the move is refused
        (for subclasses that stop short of the goal)."""
        return None

    def min_feature_change(self) -> float:
        return 1.0

    def update(self) -> Status:
        robot = self.ctx.robot
        tel = self.ctx.telemetry
        if self._settling:                      # converged: wait until the robot is at rest
            if robot.is_settled():
                return self.succeed(f"converged, {self._loop.reinits} re-inits")
            return self.running("converged: settling")
        r = robot.coordinates()
        f = self._source.observe()
        self._track_goal()
        tel.features, tel.goal = f.values, self._loop.goal
        try:
            tick = self._loop.tick(r[self._axes], f, settled=robot.is_settled())
        except (ProbeError, ServoInputError) as exc:
            return self.fail(str(exc))
        if tick.group_errors is not None and np.all(np.isfinite(tick.group_errors)):
            self.report_error(float(np.max(tick.group_errors)))
        if tick.control is not None:
            tel.condition = tick.control.condition
        if tick.outcome is Outcome.CONVERGED:
            self._final = tick.outcome
            robot.stop()
            self._settling = True
            finish = self.final_move(r, f)
            if isinstance(finish, str):
                return self.fail(finish)
            if finish is not None:
                robot.command(finish)
                tel.target = finish
                return self.running("converged: final move")
            return self.running("converged: settling")
        if tick.outcome.finished:
            detail = tick.reason if tick.reason and tick.reason != tick.outcome.value else ""
            return self.fail(f"{tick.outcome.value}: {detail}" if detail else tick.outcome.value)
        if tick.target is not None:
            full = r.copy()
            full[self._axes] = tick.target
            robot.command(full)
            tel.target = full
        return self.running(tick.reason or tick.phase.value)

    def terminate(self, new_status: Status) -> None:
        loop = getattr(self, "_loop", None)
        if loop is None:
            return
        if new_status != Status.SUCCESS:
            self.ctx.robot.stop()
        if self.params.jacobian and loop.estimator.initialised:
            names = tuple(np.array(self.ctx.robot.coordinate_names)[self._axes])
            self.ctx.blackboard.set(self.key("jacobian"), JacobianEstimate(
                loop.estimator.J.copy(), self.feature_kind, self._cams, names))


class PointServo(_Servo):
    """Servo tool image points onto the goal's in every camera (3-DoF position, paper eq. 6)."""

    class Params(_Servo.Params):
        tolerance_px: float = Field(0.5, gt=0, description="error per camera to converge (px)")
        min_feature_step_px: float = Field(1.0, ge=0, description="skip J updates for moves predicted "
                                                                  "to change f by less than this (px)")
        goal_points: Optional[list[int]] = Field(None, description="which goal points to servo to "
                                                                   "(default: all)")


class OrientationServo(_Servo):
    """Align the tool's image angle with the goal's in every camera (2 rotations per tool axis)."""

    feature_kind = "orientation"

    class Params(_Servo.Params):
        tolerance_deg: float = Field(0.1, gt=0, description="angle error per camera to converge (deg)")
        form: Literal["signed", "energy"] = Field(
            "signed", description="feature: wrapped angle error (default) or the paper's energy")
        min_feature_step_deg: float = Field(0.05, ge=0, description="skip J updates for moves "
                                                                    "predicted to turn less than this")

    def tolerance(self) -> float:
        tol = np.radians(self.params.tolerance_deg)
        return tol if self.params.form == "signed" else 1 - np.cos(tol)

    def min_feature_step(self) -> float:
        step = np.radians(self.params.min_feature_step_deg)
        return step if self.params.form == "signed" else 1 - np.cos(step)

    def min_feature_change(self) -> float:
        return 1e-3 if self.params.form == "signed" else 1e-7

    def report_error(self, worst: float) -> None:
        rad = worst if self.params.form == "signed" else np.arccos(np.clip(1.0 - worst, -1.0, 1.0))
        self.ctx.telemetry.error_deg = float(np.degrees(rad))


class ShadowServo(_Servo):
    """1-DoF servo of the tip-to-shadow pixel distance in one camera down to zero (tray surface).

    In the last pixels the tip hides its own shadow, so the servo can stop `stop_px` short and
    cover the rest in one move: to where the straight line fitted to every (axis, distance) pair
    measured on the way down reaches zero. The distance is linear in height, and a fit over the
    whole descent averages out the detector noise that a Jacobian from a few small steps keeps.
    """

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
        lost_ticks: int = Field(3, ge=0, description="ticks tip or shadow may be missing")

    class _Source:
        def __init__(self, ctx, tool, shadow, camera):
            self.ctx, self.tool, self.shadow, self.camera = ctx, tool, shadow, (camera,)

        def observe(self) -> Features:
            t = self.ctx.detect(self.tool, self.camera)[0]
            s = self.ctx.detect(self.shadow, self.camera)[0]
            f = distance_feature(t.points[0] if t.found else None,
                                 s.points[0] if s.found else None, name=self.camera[0])
            if f.complete:
                self.seen.append((float(self.ctx.robot.coordinates()[self.axis]), float(f.values[0])))
            return f

        def goal_vector(self, size):
            return np.full(size, self.stop_px)

    def make_source(self, goal):
        p = self.params
        source = self._Source(self.ctx, p.tool, p.shadow, p.camera)
        source.stop_px, source.axis, source.seen = p.stop_px, self._axes[0], []   # seen: (axis, distance px)
        return source

    def final_move(self, r: np.ndarray, features: Features) -> np.ndarray | str | None:
        p = self.params
        if p.stop_px <= 0:
            return None
        pts = np.array(self._source.seen)
        if len(pts) < 5 or np.ptp(pts[:, 1]) < p.stop_px:
            return (f"final move: the descent measured too little ({len(pts)} distances spanning "
                    f"{np.ptp(pts[:, 1]) if len(pts) else 0:.1f} px) to extrapolate to zero; start higher")
        slope, offset = np.polyfit(pts[:, 0], pts[:, 1], 1)
        rms = float(np.sqrt(np.mean((np.polyval([slope, offset], pts[:, 0]) - pts[:, 1]) ** 2)))
        if rms > max(1.0, 0.1 * p.stop_px):
            return f"final move: the distance is not linear on the way down (line fit rms {rms:.2f} px)"
        target = r.copy()
        target[self._axes[0]] = -offset / slope
        move = target[self._axes[0]] - r[self._axes[0]]
        limit = p.max_final_move if p.max_final_move is not None else np.inf
        if abs(move) > limit:
            return f"final move {move:.4g} exceeds max_final_move={limit:g} (distance {features.values[0]:.2f} px)"
        return target

    def initialise(self) -> None:
        p = self.params
        self._axes = self.axis_indices([p.axis])
        self._cams = (p.camera,)
        self._source = self.make_source(None)
        speed = servo_speed(self, p.speed)
        step = np.array([p.probe_step]) if p.probe_step else 0.1 * speed
        config = ControllerConfig(max_step=speed * self.ctx.rig.clock.period_s,
                                  tolerance=p.tolerance_px, gain=p.gain,
                                  settle_ticks=p.settle_ticks, max_ticks=p.max_ticks,
                                  lost_ticks=p.lost_ticks)
        # Skip J updates for steps predicted to change the distance by < 1 px: at slow speeds one
        # step is below the detectors' noise, and such secants flip J's sign (the servo stalls).
        self._loop = ServoLoop(np.full(1, p.stop_px), BroydenEstimator(min_feature_step=1.0), config,
                               probe_steps=step,
                               min_feature_change=0.5, max_reinits=p.max_reinits)
        self._settling = False

    def axis_indices(self, axes):
        return super().axis_indices(axes if axes is not None else [self.params.axis])

    def terminate(self, new_status: Status) -> None:
        if getattr(self, "_loop", None) is not None and new_status != Status.SUCCESS:
            self.ctx.robot.stop()


# -- robot bookkeeping and motion --------------------------------------------------------------
class StoreJoints(Leaf):
    """Store the robot's coordinates (with units) under a label in the run's result.yaml."""

    class Params(LeafParams):
        label: str = Field(description="name of the stored result, e.g. home")
        axes: Optional[list[str]] = Field(None, description="coordinates to store (default: all)")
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
        conv = getattr(robot, "unit_conversions", lambda: {})()
        extra = {}
        if any(n in conv for n in names):
            extra["converted"] = {"values": {n: conv[n][1] * values[n] for n in names if n in conv},
                                  "units": {n: conv[n][0] for n in names if n in conv}}
        self.ctx.store(self.params.label, values, units, extra)
        if self.params.output:
            self.ctx.blackboard.set(self.key("output"), Coordinates(values, units))
        return self.succeed(f"stored {self.params.label}")


class _Move(Leaf):
    def target(self, r: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def initialise(self) -> None:
        r = self.ctx.robot.coordinates().copy()
        self._target = self.target(r)
        self._t0 = self.ctx.rig.clock.now()
        self.ctx.robot.command(self._target)

    def update(self) -> Status:
        self.ctx.telemetry.target = self._target
        if self.ctx.robot.is_settled():
            return self.succeed("arrived")
        if self.ctx.rig.clock.now() - self._t0 > self.params.timeout_s:
            return self.fail(f"did not arrive within {self.params.timeout_s} s")
        return self.running("moving")

    def terminate(self, new_status: Status) -> None:
        if new_status != Status.SUCCESS and hasattr(self, "_target"):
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
        target: Optional[dict[str, float]] = Field(None, description="absolute coordinates by axis name")
        start: OptionalIn("coordinates") = Field(None, description="start from these coordinates (a key)")
        offset: dict[str, float] = Field(default_factory=dict, description="added after target/start")
        timeout_s: float = Field(60.0, gt=0, description="fail if not arrived by then")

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
        offset: dict[str, float] = Field(description="offset per axis name, robot units")
        timeout_s: float = Field(60.0, gt=0, description="fail if not arrived by then")

    def target(self, r):
        return self._apply(r, self.params.offset, relative=True)


class TurnScrew(Leaf):
    """Rotate the tool about its own axis by an angle (drives a screw when engaged)."""

    class Params(LeafParams):
        angle_deg: float = Field(720.0, description="total rotation, degrees (sign = direction)")
        rate_deg_s: float = Field(90.0, gt=0, description="rotation speed, deg/s")

    def initialise(self) -> None:
        robot = self.ctx.robot
        self._ok = callable(getattr(robot, "spin", None)) and callable(getattr(robot, "spin_angle_deg", None))
        if self._ok:
            self._start = robot.spin_angle_deg()
            robot.spin(np.sign(self.params.angle_deg) * self.params.rate_deg_s)

    def update(self) -> Status:
        robot = self.ctx.robot
        if not self._ok:
            return self.fail("the robot cannot rotate its tool (no spin capability)")
        refusal = getattr(robot, "spin_refusal", lambda: "")()
        if refusal:
            return self.fail(refusal)
        turned = abs(robot.spin_angle_deg() - self._start)
        if turned >= abs(self.params.angle_deg):
            robot.spin(0.0)
            return self.succeed(f"turned {turned:.0f}°")
        return self.running(f"turned {turned:.0f}°")

    def terminate(self, new_status: Status) -> None:
        if getattr(self, "_ok", False):
            self.ctx.robot.spin(0.0)
            if new_status != Status.SUCCESS:
                self.ctx.robot.stop()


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
