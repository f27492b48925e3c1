"""Plugin factories that put the projective worlds behind the rig interfaces.

A rig builds the robot first: it creates the world, leaves it in ``context.shared["world"]`` and
installs a `SimClock`, so the cameras and detectors built after it share one scene and one
simulated time. Each factory is called as ``Factory(params, context)`` and the object it builds
is itself the robot / camera / detector.
"""
from __future__ import annotations

from typing import Any, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, PositiveInt

from uibvs_bt.interfaces import Detection, Frame, RigContext, validate_params

from .world import ProjectiveCamera, ProjectiveWorld, SimClock, stage_world


def _seed(params_seed: int | None, context: RigContext) -> int:
    if params_seed is not None:
        return int(params_seed)
    return int(context.seed) if context.seed is not None else 0


class _WorldParams(BaseModel):
    model_config = ConfigDict(extra="forbid")

    seed: int | None = Field(None, description="world seed; None uses the rig's seed, then 0")
    noise_px: float = Field(0.0, ge=0.0, description="Gaussian pixel noise std of both cameras (px)")
    camera_angle_deg: float = Field(90.0, gt=0.0, le=180.0,
                                    description="angle between the two cameras' optical axes (deg)")
    image_size: tuple[PositiveInt, PositiveInt] = Field((640, 480), description="camera image [width, height] (px)")
    frame_rate_hz: float | None = Field(None, gt=0.0, description="camera frame rate = simulated tick rate "
                                                                 "(Hz); None uses the rig's frame_rate_hz")
    realtime_factor: float | None = Field(None, gt=0.0, description="pace the simulation against the wall "
                                                                     "clock (1.0 = real time); None = as fast "
                                                                     "as possible")


class _WorldRobot:
    """Robot protocol by delegation to the world's robot; other attributes fall through to it."""

    def _install(self, world: ProjectiveWorld, context: RigContext, frame_rate_hz: float | None,
                 realtime_factor: float | None = None) -> None:
        rate = frame_rate_hz or context.shared.get("frame_rate_hz", 30.0)
        self.world = world
        self._robot = world.robot
        self.coordinate_names = tuple(world.robot.coordinate_names)
        self.coordinate_units = tuple(world.robot.coordinate_units)
        context.shared["world"] = world
        context.clock = SimClock(world, 1.0 / rate, realtime_factor)

    def coordinates(self) -> np.ndarray:
        return self._robot.coordinates()

    def command(self, target) -> None:
        self._robot.command(target)

    def stop(self) -> None:
        self._robot.stop()

    def is_settled(self) -> bool:
        return self._robot.is_settled()

    def speed_limits(self) -> np.ndarray:
        return self._robot.speed_limits()

    def unit_conversions(self) -> dict[str, tuple[str, float]]:
        """Extra units results are also reported in: axis → (unit, factor); counts → mm for a stage."""
        cpm = getattr(self._robot, "counts_per_mm", None)
        if cpm is None:
            return {}
        return {n: ("mm", 1.0 / cpm) for n, u in zip(self.coordinate_names, self.coordinate_units)
                if u == "counts"}

    def __getattr__(self, name: str) -> Any:
        # Only reached for attributes not found normally (e.g. tip_world, joint_positions).
        robot = self.__dict__.get("_robot")
        if robot is None:
            raise AttributeError(name)
        return getattr(robot, name)


class ProjectiveStageRobot(_WorldRobot):
    """Simulated micro stage (encoder counts) over a tray, with a cone and a blade (projective world)."""

    class Params(_WorldParams):
        k1: float = Field(0.0, description="radial lens distortion k1 of both cameras")
        speed_counts_s: float = Field(8000.0, gt=0.0, description="stage speed limit per axis (counts/s)")
        accel_counts_s2: float = Field(40000.0, gt=0.0, description="stage acceleration limit per axis (counts/s²)")

    def __init__(self, params=None, context: RigContext | None = None):
        p = validate_params(type(self), params)
        context = RigContext() if context is None else context
        world = stage_world(seed=_seed(p.seed, context), noise_px=p.noise_px,
                            camera_angle_deg=p.camera_angle_deg, k1=p.k1, speed_counts_s=p.speed_counts_s,
                            accel_counts_s2=p.accel_counts_s2, image_size=tuple(p.image_size))
        self._install(world, context, p.frame_rate_hz, p.realtime_factor)


class ProjectiveUR10Robot(_WorldRobot):
    """Simulated UR10 (5-DoF tool coordinates, spin) over a platform with three screws (projective world)."""

    class Params(_WorldParams):
        tool_speed_limits: list[float] | None = Field(
            None, min_length=5, max_length=5, description="[x, y, z, alpha, beta] speed limits (mm/s, deg/s); "
                                                          "None keeps the arm's defaults")
        tool_accel_limits: list[float] | None = Field(
            None, min_length=5, max_length=5, description="[x, y, z, alpha, beta] acceleration limits "
                                                          "(mm/s², deg/s²); None keeps the arm's defaults")
        spin_drive: Literal["bit", "wrist"] = Field(
            "bit", description="what turns the screwdriver: a motorised bit (no end stop, as in the rendered "
                               "cell) or wrist 3 (within its ±360° joint limit)")

    def __init__(self, params=None, context: RigContext | None = None):
        from .screwcell import screwdriving_world   # screwcell imports this module

        p = validate_params(type(self), params)
        context = RigContext() if context is None else context
        arm_kw = {k: getattr(p, k) for k in ("tool_speed_limits", "tool_accel_limits") if getattr(p, k) is not None}
        world = screwdriving_world(seed=_seed(p.seed, context), noise_px=p.noise_px,
                                   camera_angle_deg=p.camera_angle_deg, image_size=tuple(p.image_size),
                                   spin_drive=p.spin_drive, **arm_kw)
        self._install(world, context, p.frame_rate_hz, p.realtime_factor)

    # The world owns the screwdriver's rotation and the screw model (as in `rendered_ur10`).
    def stop(self) -> None:
        self.world.stop()

    def is_settled(self) -> bool:
        return self.world.is_settled()

    def spin(self, rate_deg_s: float) -> None:
        self.world.spin(rate_deg_s)

    def spin_angle_deg(self) -> float:
        return self.world.spin_angle_deg()

    def spin_refusal(self) -> str:
        """Why turning the screwdriver now drives no screw ("" when the bit is seated on one)."""
        return self.world.spin_refusal()


class ProjectiveCameraPlugin(ProjectiveCamera):
    """Camera of the projective world: frames carry the pixels of every named point (no image)."""

    class Params(BaseModel):
        model_config = ConfigDict(extra="forbid")

        view: str | None = Field(None, description="world camera to look through; None uses the role name")

    kind = "projective"
    robots_hint = "projective_stage or projective_ur10"

    @staticmethod
    def accepts(world) -> bool:
        return isinstance(world, ProjectiveWorld)

    def __init__(self, params=None, context: RigContext | None = None):
        p = validate_params(type(self), params)
        context = RigContext() if context is None else context
        world = context.shared.get("world")
        if world is None or not self.accepts(world):
            raise ValueError(f"{self.kind} camera: no {self.kind} world in this rig; list a {self.kind} "
                             f"robot ({self.robots_hint}) before the cameras")
        role = context.role
        view = p.view if p.view is not None else role
        if view is None:
            raise ValueError(f"{self.kind} camera: no `view` given and no role name to use; set `view` to "
                             f"one of: {', '.join(world.camera_names)}")
        if view not in world.cameras:
            raise ValueError(f"{self.kind} camera: view {view!r} not in the world (available: "
                             f"{', '.join(world.camera_names)})")
        super().__init__(world, view, name=role if role is not None else view)


def _known_names(context: RigContext | None) -> tuple[str, ...] | None:
    world = None if context is None else context.shared.get("world")
    return world.point_names if isinstance(world, ProjectiveWorld) else None


def _lookup(kind: str, names: list[str], frame: Frame) -> np.ndarray | Detection:
    """(P, 2) pixels of the named points in a projective frame, or the Detection saying why not."""
    proj = frame.projections
    if not proj:
        return Detection.not_found(f"{kind} needs a projective camera (frame from {frame.camera!r} "
                                   "has no projections)")
    for n in names:
        if n not in proj:
            return Detection.not_found(f"unknown point {n!r} (known: {', '.join(proj)})")
    for n in names:
        if not np.all(np.isfinite(proj[n])):
            return Detection.not_found(f"{n} not visible in {frame.camera}")
    return np.array([proj[n] for n in names], dtype=float)


def _check_names(names: list[str], context: RigContext | None) -> None:
    """Fail at rig build time when a projective world is there to say the names are wrong."""
    known = _known_names(context)
    if known is None:
        return  # names are checked against each frame instead
    bad = [n for n in names if n not in known]
    if bad:
        raise ValueError(f"unknown point {bad[0]!r} (known: {', '.join(known)})")


class ProjectedPointDetector:
    """Reads named world points from a projective camera's frame (ground-truth pixels plus noise)."""

    class Params(BaseModel):
        model_config = ConfigDict(extra="forbid")

        points: list[str] = Field(..., min_length=1, description="names of the world points to report, in order")

    def __init__(self, params=None, context: RigContext | None = None):
        p = validate_params(type(self), params)
        self.points = list(p.points)
        _check_names(self.points, context)

    def detect(self, frame: Frame) -> Detection:
        pts = _lookup("projected_point", self.points, frame)
        if isinstance(pts, Detection):
            return pts
        return Detection(found=True, points=pts)


class ProjectedAxisDetector:
    """Image direction from one named world point to another in a projective frame (e.g. a shaft)."""

    class Params(BaseModel):
        model_config = ConfigDict(extra="forbid")

        from_point: str = Field(..., description="name of the axis start point (points[0])")
        to_point: str = Field(..., description="name of the axis end point (points[1]); angle = atan2(dv, du)")

    def __init__(self, params=None, context: RigContext | None = None):
        p = validate_params(type(self), params)
        self.names = [p.from_point, p.to_point]
        _check_names(self.names, context)

    def detect(self, frame: Frame) -> Detection:
        pts = _lookup("projected_axis", self.names, frame)
        if isinstance(pts, Detection):
            return pts
        d = pts[1] - pts[0]
        return Detection(found=True, points=pts, angle=float(np.arctan2(d[1], d[0])))


__all__ = ["ProjectiveStageRobot", "ProjectiveUR10Robot", "ProjectiveCameraPlugin", "ProjectedPointDetector",
           "ProjectedAxisDetector"]
