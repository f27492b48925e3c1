"""Plugin factories that put the simulated worlds behind the rig interfaces: the robots
(`projective_stage`, `projective_ur10`, `rendered_dissector`, `rendered_ur10`), the cameras
(`projective`, `rendered`) and the ground-truth detectors (`projected_point`, `projected_axis`).

A rig builds the robot first: it creates the world, leaves it in ``context.shared["world"]`` and
installs a `SimClock`, so the cameras and detectors built after it share one scene and one
simulated time. Each factory is called as ``Factory(params, context)`` and the object it builds
is itself the robot / camera / detector. Rendered frames carry the image (what detectors on such
a rig use) and the ground-truth projections (for tests and the `projected_point` cheat detectors).

The rendering stack (pybullet) is imported when a rendered rig is built, not when the registry
lists plugins.
"""
from __future__ import annotations

from typing import Annotated, Any, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, PositiveInt

from uibvs_bt.interfaces import Detection, Frame, RigContext, validate_params

from .models.free_camera import COORDINATE_NAMES as CAMERA_AXES
from .models.stage import CartesianStage
from .models.ur10 import UR10Arm
from .worlds.eye_in_hand import eye_in_hand_world
from .worlds.projective import ProjectiveCamera, ProjectiveWorld, SimClock, stage_world
from .worlds.screws import screwdriving_world


def world_seed(params_seed: int | None, context: RigContext) -> int:
    """A world's seed: its own parameter, else the rig's seed, else 0."""
    if params_seed is not None:
        return int(params_seed)
    return int(context.seed) if context.seed is not None else 0


class SimPlugin:
    """Base of every simulation plugin: ``Factory(params, context)`` validates `params` (a mapping
    or a `Params` instance) and builds the plugin in the rig's `context` (`build`)."""

    Params: type[BaseModel]      # each plugin declares its own

    def __init__(self, params=None, context: RigContext | None = None):
        p = validate_params(type(self), params)
        self.build(p, RigContext() if context is None else context)

    def build(self, p, context: RigContext) -> None:
        raise NotImplementedError


# -- robot parameters, each written once ----------------------------------------------------------
ImageSize = Annotated[tuple[PositiveInt, PositiveInt], Field(description="camera image [width, height] (px)")]
FrameRate = Annotated[float | None, Field(gt=0.0, description="camera frame rate = simulated tick rate "
                                                              "(Hz); None uses the rig's frame_rate_hz")]
RealtimeFactor = Annotated[float | None, Field(gt=0.0, description="pace the simulation against the wall "
                                                                   "clock (1.0 = real time); None = as fast "
                                                                   "as possible")]
ToolSpeedLimits = Annotated[list[float] | None, Field(
    min_length=5, max_length=5, description="[x, y, z, alpha, beta] speed limits (mm/s, deg/s); "
                                            "None keeps the arm's defaults")]
ToolAccelLimits = Annotated[list[float] | None, Field(
    min_length=5, max_length=5, description="[x, y, z, alpha, beta] acceleration limits "
                                            "(mm/s², deg/s²); None keeps the arm's defaults")]
NoiseStd = Annotated[float, Field(ge=0.0, description="Gaussian sensor noise std (0–255 intensity levels)")]
BlurSigma = Annotated[float, Field(ge=0.0, description="Gaussian blur sigma (px)")]
LensK1 = Annotated[float, Field(description="radial lens distortion k1 of both cameras (normalised coordinates)")]
LensK2 = Annotated[float, Field(description="radial lens distortion k2 of both cameras (normalised coordinates)")]
Supersample = Annotated[int | None, Field(ge=1, le=4, description="render at N× resolution and box-filter "
                                                                  "down; None uses the scene file's")]


def tool_limits(p) -> dict:
    """The UR10Arm keywords of the tool speed / acceleration limits that are given."""
    return {k: getattr(p, k) for k in ("tool_speed_limits", "tool_accel_limits") if getattr(p, k) is not None}


# -- robots ------------------------------------------------------------------------------------------
class WorldRobot(SimPlugin):
    """Robot protocol by delegation to the world's robot; other attributes fall through to it.

    A subclass builds its world (`build_world`); its `Params` has `seed`, `frame_rate_hz` and
    `realtime_factor`."""

    settle_frames = 0            # the simulator renders a frame after it has moved the robot

    def build_world(self, p, seed: int):
        raise NotImplementedError

    def build(self, p, context: RigContext) -> None:
        world = self.build_world(p, world_seed(p.seed, context))
        rate = p.frame_rate_hz or context.shared.get("frame_rate_hz", 30.0)
        self.world = world
        self._robot = world.robot
        self.coordinate_names = tuple(world.robot.coordinate_names)
        self.coordinate_units = tuple(world.robot.coordinate_units)
        context.shared["world"] = world
        context.clock = SimClock(world, 1.0 / rate, p.realtime_factor)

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


class ScrewdriverRobot(WorldRobot):
    """A UR10 world robot whose world owns the screwdriver's rotation and the screw model."""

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


class ProjectiveParams(BaseModel):
    model_config = ConfigDict(extra="forbid")

    seed: int | None = Field(None, description="world seed; None uses the rig's seed, then 0")
    noise_px: float = Field(0.0, ge=0.0, description="Gaussian pixel noise std of both cameras (px)")
    camera_angle_deg: float = Field(90.0, gt=0.0, le=180.0,
                                    description="angle between the two cameras' optical axes (deg)")
    image_size: ImageSize = (640, 480)
    frame_rate_hz: FrameRate = None
    realtime_factor: RealtimeFactor = None


class ProjectiveStageRobot(WorldRobot):
    """Simulated micro stage (encoder counts) over a tray, with a cone and a blade (projective world)."""
    coordinate_names = CartesianStage.coordinate_names          # known before build: validate checks axes

    class Params(ProjectiveParams):
        k1: float = Field(0.0, description="radial lens distortion k1 of both cameras")
        speed_counts_s: float = Field(8000.0, gt=0.0, description="stage speed limit per axis (counts/s)")
        accel_counts_s2: float = Field(40000.0, gt=0.0, description="stage acceleration limit per axis (counts/s²)")

    def build_world(self, p, seed: int):
        return stage_world(seed=seed, noise_px=p.noise_px, camera_angle_deg=p.camera_angle_deg, k1=p.k1,
                           speed_counts_s=p.speed_counts_s, accel_counts_s2=p.accel_counts_s2,
                           image_size=tuple(p.image_size))


class ProjectiveUR10Robot(ScrewdriverRobot):
    """Simulated UR10 (5-DoF tool coordinates, spin) over a platform with three screws (projective world)."""
    coordinate_names = UR10Arm.coordinate_names

    class Params(ProjectiveParams):
        tool_speed_limits: ToolSpeedLimits = None
        tool_accel_limits: ToolAccelLimits = None
        spin_drive: Literal["bit", "wrist"] = Field(
            "bit", description="what turns the screwdriver: a motorised bit (no end stop, as in the rendered "
                               "cell) or wrist 3 (within its ±360° joint limit)")

    def build_world(self, p, seed: int):
        return screwdriving_world(seed=seed, noise_px=p.noise_px, camera_angle_deg=p.camera_angle_deg,
                                  image_size=tuple(p.image_size), spin_drive=p.spin_drive, **tool_limits(p))


class ProjectiveEyeInHandRobot(SimPlugin):
    """Simulated free camera over a 0.5 m square (Corke's 6-DoF eye-in-hand IBVS); reports increments only."""
    coordinate_names = CAMERA_AXES

    settle_frames = 0            # the simulator renders a frame after it has moved the camera

    class Params(BaseModel):
        model_config = ConfigDict(extra="forbid")

        seed: int | None = Field(None, description="pixel-noise seed; None uses the rig's seed, then 0")
        noise_px: float = Field(0.0, ge=0.0, description="Gaussian pixel noise std of the camera (px)")
        speed_m_s: float = Field(1.0, gt=0.0, description="translation speed limit per axis (m/s)")
        speed_rad_s: float = Field(1.0, gt=0.0, description="rotation speed limit per axis (rad/s)")
        frame_rate_hz: FrameRate = None
        realtime_factor: RealtimeFactor = None

    def build(self, p, context: RigContext) -> None:
        world = eye_in_hand_world(seed=world_seed(p.seed, context), noise_px=p.noise_px,
                                  speed_m_s=p.speed_m_s, speed_rad_s=p.speed_rad_s)
        self.world = world
        self._camera = world.robot
        self.coordinate_names = world.robot.coordinate_names
        self.coordinate_units = world.robot.coordinate_units
        context.shared["world"] = world
        rate = p.frame_rate_hz or context.shared.get("frame_rate_hz", 30.0)
        context.clock = SimClock(world, 1.0 / rate, p.realtime_factor)

    def move_by(self, delta) -> None:
        self._camera.move_by(delta)

    def moved(self) -> np.ndarray:
        return self._camera.moved()

    def stop(self) -> None:
        self._camera.stop()

    def is_settled(self) -> bool:
        return self._camera.is_settled()

    def speed_limits(self) -> np.ndarray:
        return self._camera.speed_limits()


class RenderedDissectorRobot(WorldRobot):
    """Rendered micro stage (encoder counts) with forceps, cone, blade and tray; cameras deliver images."""
    coordinate_names = CartesianStage.coordinate_names

    class Params(BaseModel):
        model_config = ConfigDict(extra="forbid")

        scene: str | None = Field(None, description="scene file (path, or a name in uibvs_sim/scenes); "
                                                    "None = dissector.yaml")
        seed: int | None = Field(None, description="world seed (tip start, sensor noise); None uses the rig's "
                                                   "seed, then 0")
        image_size: ImageSize = (320, 240)
        noise_std: NoiseStd = 0.0
        blur_sigma: BlurSigma = 0.0
        k1: LensK1 = 0.0
        k2: LensK2 = 0.0
        speed_counts_s: float = Field(2000.0, gt=0.0, description="stage speed limit per axis (counts/s; the "
                                                                  "paper's 1–4 mm/s = 2000–8000)")
        supersample: Supersample = None
        frame_rate_hz: FrameRate = None
        realtime_factor: RealtimeFactor = None

    def build_world(self, p, seed: int):
        from .worlds.dissector import dissector_world   # loads pybullet
        return dissector_world(scene=p.scene, seed=seed, image_size=tuple(p.image_size), noise_std=p.noise_std,
                               blur_sigma=p.blur_sigma, k1=p.k1, k2=p.k2, speed_counts_s=p.speed_counts_s,
                               supersample=p.supersample)


class RenderedUR10Robot(ScrewdriverRobot):
    """Rendered UR10 screwdriving cell (5-DoF tool coordinates, screwdriver spin, three screws); cameras deliver images."""
    coordinate_names = UR10Arm.coordinate_names

    class Params(BaseModel):
        model_config = ConfigDict(extra="forbid")

        scene: str | None = Field(None, description="scene file (path, or a name in uibvs_sim/scenes); "
                                                    "None = screwcell.yaml")
        seed: int | None = Field(None, description="world seed (tool start, sensor noise); None uses the rig's "
                                                   "seed, then 0")
        image_size: ImageSize = (320, 240)
        camera_angle_deg: float | None = Field(None, ge=30.0, le=150.0, description="angle between the two "
                                               "cameras' optical axes (deg); None uses the scene file's")
        noise_std: NoiseStd = 0.0
        blur_sigma: BlurSigma = 0.0
        k1: LensK1 = 0.0
        k2: LensK2 = 0.0
        tool_speed_limits: ToolSpeedLimits = None
        tool_accel_limits: ToolAccelLimits = None
        supersample: Supersample = None
        frame_rate_hz: FrameRate = None
        realtime_factor: RealtimeFactor = None

    def build_world(self, p, seed: int):
        from .worlds.screwcell import screwcell_world   # loads pybullet when the world is built
        return screwcell_world(scene=p.scene, seed=seed, image_size=tuple(p.image_size),
                               camera_angle_deg=p.camera_angle_deg, noise_std=p.noise_std, blur_sigma=p.blur_sigma,
                               k1=p.k1, k2=p.k2, supersample=p.supersample, **tool_limits(p))


# -- cameras -----------------------------------------------------------------------------------------
class ProjectiveCameraPlugin(SimPlugin, ProjectiveCamera):
    """Camera of the projective world: frames carry the pixels of every named point (no image)."""

    class Params(BaseModel):
        model_config = ConfigDict(extra="forbid")

        view: str | None = Field(None, description="world camera to look through; None uses the role name")

    kind = "projective"
    robots_hint = "projective_stage or projective_ur10"

    @staticmethod
    def accepts(world) -> bool:
        return isinstance(world, ProjectiveWorld)

    def build(self, p, context: RigContext) -> None:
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
        ProjectiveCamera.__init__(self, world, view, name=role if role is not None else view)


class RenderedCameraPlugin(ProjectiveCameraPlugin):
    """Camera of a rendered world: frames carry the RGB image and the ground-truth point projections."""

    kind = "rendered"
    robots_hint = "rendered_dissector"

    @staticmethod
    def accepts(world) -> bool:
        return callable(getattr(world, "render", None))

    def grab(self) -> Frame:
        w = self.world
        return Frame(camera=self.name, index=w.frame_index, time_s=w.time_s, image=w.render(self.view),
                     projections=w.project(self.view))


# -- ground-truth detectors ----------------------------------------------------------------------------
def _known_names(context: RigContext) -> tuple[str, ...] | None:
    world = context.shared.get("world")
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


def _check_names(names: list[str], context: RigContext) -> None:
    """Fail at rig build time when a projective world is there to say the names are wrong."""
    known = _known_names(context)
    if known is None:
        return  # names are checked against each frame instead
    bad = [n for n in names if n not in known]
    if bad:
        raise ValueError(f"unknown point {bad[0]!r} (known: {', '.join(known)})")


class ProjectedPointDetector(SimPlugin):
    """Reads named world points from a projective camera's frame (ground-truth pixels plus noise)."""

    class Params(BaseModel):
        model_config = ConfigDict(extra="forbid")

        points: list[str] = Field(..., min_length=1, description="names of the world points to report, in order")

    def build(self, p, context: RigContext) -> None:
        self.points = list(p.points)
        _check_names(self.points, context)

    def detect(self, frame: Frame) -> Detection:
        pts = _lookup("projected_point", self.points, frame)
        if isinstance(pts, Detection):
            return pts
        return Detection(found=True, points=pts)


class ProjectedAxisDetector(SimPlugin):
    """Image direction from one named world point to another in a projective frame (e.g. a shaft)."""

    class Params(BaseModel):
        model_config = ConfigDict(extra="forbid")

        from_point: str = Field(..., description="name of the axis start point (points[0])")
        to_point: str = Field(..., description="name of the axis end point (points[1]); angle = atan2(dv, du)")

    def build(self, p, context: RigContext) -> None:
        self.names = [p.from_point, p.to_point]
        _check_names(self.names, context)

    def detect(self, frame: Frame) -> Detection:
        pts = _lookup("projected_axis", self.names, frame)
        if isinstance(pts, Detection):
            return pts
        d = pts[1] - pts[0]
        return Detection(found=True, points=pts, angle=float(np.arctan2(d[1], d[0])))


__all__ = ["SimPlugin", "WorldRobot", "ScrewdriverRobot", "ProjectiveStageRobot", "ProjectiveUR10Robot",
           "RenderedDissectorRobot", "RenderedUR10Robot", "ProjectiveCameraPlugin", "RenderedCameraPlugin",
           "ProjectedPointDetector", "ProjectedAxisDetector", "world_seed"]
