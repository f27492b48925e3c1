"""The screws of the UR10 screwdriving cell (EXP-2), without rendering: the scene file's schema
(`ScrewcellScene`), the screw model (`ScrewModel`, `ScrewState`) and `ScrewDrivingWorld`, a
`UR10World` whose screws turn when the screwdriver's bit is seated on them (`screwdriving_world()`
puts it on the projective UR10 cell of `ur10_world`; `uibvs_sim.worlds.screwcell` renders it).

Screw model. A screw *engages* when the tool tip is within `engage_position_tolerance_mm` of its
head point and the tool axis within `engage_angle_tolerance_deg` of the screw axis (pointing into
it). Turning the tool about its axis while engaged (positive = clockwise seen from behind the
tool = tightening) moves the head into the platform by pitch × turns until `drive_depth_mm`
(driven home); the arm is fed along the screw axis by the same amount, as a screwdriver pressed
onto a screw follows it. Turning while not engaged is refused: `spin_refusal()` says why.
"""
from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Literal

import numpy as np
from pydantic import Field, model_validator

from ..models.ur10 import UR10Arm
from ..models.ur10_urdf import UR10_JOINT_NAMES, ScrewdriverGeometry
from .projective import SHAFT_POINT_MM, UR10_HOME_Q, UR10World, ur10_world
from .rendered import RGB, LightSpec, RenderSpec, Spec, Vec2, Vec3
from .scene_file import SCENES_DIR, load_scene_file

DEFAULT_SCENE = SCENES_DIR / "screwcell.yaml"


# -- the scene file ------------------------------------------------------------------------------------
def _rgb_ok(value, name):
    if any(not 0 <= c <= 255 for c in value):
        raise ValueError(f"{name}: colour components must be in 0..255, got {list(value)}")


class PlatformSpec(Spec):
    centre_xy_mm: Vec2 = Field(..., description="platform centre (x, y)")
    size_mm: tuple[float, float] = Field(..., description="platform extent along x and y")
    thickness_mm: float = Field(20.0, gt=0, description="box thickness below the top surface")
    top_z_mm: float = Field(..., description="z of the top surface (screws' shank points lie on it)")
    rgb: RGB = Field(..., description="colour")

    @model_validator(mode="after")
    def _check(self):
        if min(self.size_mm) <= 0:
            raise ValueError(f"size_mm: both extents must be > 0, got {list(self.size_mm)}")
        _rgb_ok(self.rgb, "rgb")
        return self


class ScrewShapeSpec(Spec):
    head_radius_mm: float = Field(..., gt=0, description="radius of the round head")
    head_height_mm: float = Field(..., gt=0, description="head height; the head point is the centre of its top")
    shank_radius_mm: float = Field(..., gt=0, description="shank radius")
    head_rgb: RGB = Field(..., description="head colour")
    shank_rgb: RGB = Field(..., description="shank colour")

    @model_validator(mode="after")
    def _check(self):
        if self.shank_radius_mm >= self.head_radius_mm:
            raise ValueError("shank_radius_mm must be below head_radius_mm")
        _rgb_ok(self.head_rgb, "head_rgb")
        _rgb_ok(self.shank_rgb, "shank_rgb")
        return self


class ScrewSpec(Spec):
    position_xy_mm: Vec2 = Field(..., description="where the screw axis meets the platform surface (x, y)")
    tilt_deg: float = Field(0.0, ge=0, le=40, description="axis angle from the vertical")
    tilt_azimuth_deg: float = Field(0.0, description="compass direction the head leans towards (+x towards +y)")
    exposed_mm: float = Field(..., gt=0, description="platform surface -> head point along the axis, before driving")


class ScrewModelSpec(Spec):
    engage_position_tolerance_mm: float = Field(0.5, gt=0, description="tool tip within this of the head point")
    engage_angle_tolerance_deg: float = Field(1.0, gt=0, lt=45, description="tool axis within this of the screw axis")
    pitch_mm: float = Field(1.5, gt=0, description="head travel into the platform per turn")
    drive_depth_mm: float = Field(4.5, gt=0, description="travel until the screw is driven home")


class ScrewdriverSpec(Spec):
    length_mm: float = Field(250.0, gt=0, description="flange face -> tip (the arm's tool length)")
    holder_radius_mm: float = Field(22.0, gt=0, description="radius of the holder on the flange")
    holder_length_mm: float = Field(60.0, gt=0, description="length of the holder")
    shaft_radius_mm: float = Field(3.5, gt=0, description="shaft radius")
    tip_length_mm: float = Field(8.0, gt=0, description="length of the conical tip")
    tip_point_radius_mm: float = Field(0.4, ge=0, description="radius of the blunt point of the tip")
    band_from_tip_mm: Vec2 = Field((70.0, 120.0), description="marker band (low, high) distances up the shaft")
    band_radius_mm: float = Field(3.9, gt=0, description="marker band radius (>= shaft radius)")
    holder_rgb: RGB = Field((35, 35, 38), description="holder colour")
    shaft_rgb: RGB = Field((165, 165, 170), description="shaft colour")
    band_rgb: RGB = Field((25, 70, 225), description="marker band colour")
    tip_rgb: RGB = Field((120, 120, 125), description="tip colour")
    spin_drive: Literal["bit", "wrist"] = Field("bit", description="what turns the screwdriver: a motorised bit "
                                                "(continuous joint) or wrist 3 (within its joint limits)")
    bit_speed_limit_deg_s: float = Field(720.0, gt=0, description="bit speed limit")
    bit_accel_deg_s2: float = Field(1440.0, gt=0, description="bit acceleration limit")

    def geometry(self) -> ScrewdriverGeometry:
        kw = self.model_dump(exclude={"spin_drive", "bit_accel_deg_s2"})
        return ScrewdriverGeometry(**kw, spinning_bit=self.spin_drive == "bit")

    @model_validator(mode="after")
    def _check(self):
        self.geometry()  # ValueError naming the field
        return self


class ArmSpec(Spec):
    joint_limits_deg: tuple[Vec2, Vec2, Vec2, Vec2, Vec2, Vec2] = Field(((-360.0, 360.0),) * 6,
                                                                         description="(low, high) per joint")
    home_joints_deg: tuple[float, float, float, float, float, float] = Field(
        tuple(np.degrees(UR10_HOME_Q).tolist()), description="joint angles inverse kinematics starts from")
    tube_rgb: RGB = Field((196, 198, 202), description="colour of the links")
    joint_rgb: RGB = Field((90, 94, 100), description="colour of the joint housings")

    @model_validator(mode="after")
    def _check(self):
        for i, (lo, hi) in enumerate(self.joint_limits_deg):
            if not lo < hi:
                raise ValueError(f"joint_limits_deg[{i}]: low must be below high, got ({lo}, {hi})")
            if not lo <= self.home_joints_deg[i] <= hi:
                raise ValueError(f"home_joints_deg[{i}] = {self.home_joints_deg[i]} outside its limits ({lo}, {hi})")
        return self


class StartSpec(Spec):
    centre_mm: Vec3 = Field(..., description="centre of the box the tool tip starts in")
    half_size_mm: Vec3 = Field(..., description="half extents of that box")
    max_tilt_deg: float = Field(12.0, ge=0, lt=60, description="start tool axis within this of straight down")
    min_clearance_mm: float = Field(40.0, ge=0, description="start tip at least this far above every screw head")


class CamerasSpec(Spec):
    names: tuple[str, str] = Field(("overhead", "side"), description="the two cameras' names")
    target_mm: Vec3 = Field(..., description="point both optical axes pass through")
    distance_mm: float = Field(..., gt=0, description="camera centre to target")
    bisector_azimuth_deg: float = Field(0.0, description="compass direction from the target to between the cameras")
    bisector_elevation_deg: float = Field(40.0, gt=0, lt=90, description="that direction's angle above horizontal")
    angle_deg: float = Field(90.0, ge=30, le=150, description="angle between the two optical axes")
    field_of_view_mm: float = Field(..., gt=0, description="scene extent across the image's short side at the target")
    roll_deg: Vec2 = Field((0.0, 0.0), description="roll of each camera about its optical axis")

    @model_validator(mode="after")
    def _check(self):
        if self.names[0] == self.names[1] or not all(self.names):
            raise ValueError(f"names: expected two different non-empty names, got {list(self.names)}")
        return self



class ScrewcellLightSpec(LightSpec):
    ambient: float = Field(0.45, ge=0, description="ambient coefficient")
    diffuse: float = Field(0.65, ge=0, description="diffuse coefficient")


class ScrewcellRenderSpec(RenderSpec):
    background_rgb: RGB = Field((200, 205, 212), description="colour where no body is")
    shadows: bool = Field(True, description="render shadows")


class ScrewcellScene(Spec):
    """The scene file: every length in mm, world = UR10 base frame, z up."""

    units: Literal["mm"] = Field("mm", description="length unit of every value")
    description: str = Field("", description="free text")
    platform: PlatformSpec
    screw_shape: ScrewShapeSpec
    screws: dict[str, ScrewSpec] = Field(..., min_length=1, description="screws by name (screw1, screw2, ...)")
    screw_model: ScrewModelSpec = Field(default_factory=ScrewModelSpec)
    screwdriver: ScrewdriverSpec = Field(default_factory=ScrewdriverSpec)
    arm: ArmSpec = Field(default_factory=ArmSpec)
    start_region: StartSpec
    cameras: CamerasSpec
    light: ScrewcellLightSpec
    render: ScrewcellRenderSpec = Field(default_factory=ScrewcellRenderSpec)

    @model_validator(mode="after")
    def _check(self):
        p, shape, m = self.platform, self.screw_shape, self.screw_model
        hx, hy = 0.5 * p.size_mm[0], 0.5 * p.size_mm[1]
        problems = []
        for name, s in self.screws.items():
            dx, dy = s.position_xy_mm[0] - p.centre_xy_mm[0], s.position_xy_mm[1] - p.centre_xy_mm[1]
            if abs(dx) > hx - shape.head_radius_mm or abs(dy) > hy - shape.head_radius_mm:
                problems.append(f"screws.{name}.position_xy_mm {list(s.position_xy_mm)} is not on the platform")
            # the head's lowest rim reaches the platform after this much travel
            room = s.exposed_mm - shape.head_height_mm - shape.head_radius_mm * np.tan(np.deg2rad(s.tilt_deg))
            if m.drive_depth_mm > room + 1e-9:
                problems.append(f"screws.{name}: screw_model.drive_depth_mm {m.drive_depth_mm} would sink the head "
                                f"into the platform (room {room:.2f} mm: exposed_mm - head_height_mm - "
                                f"head_radius_mm * tan(tilt_deg)); raise exposed_mm or lower drive_depth_mm")
        if problems:
            raise ValueError("; ".join(problems))
        return self


def load_scene(scene=None) -> tuple[ScrewcellScene, str]:
    """Scene spec from a path, a scene name in `uibvs_sim/scenes/`, a mapping or None (the
    default file); see `load_scene_file`. Returns (spec, source)."""
    return load_scene_file(ScrewcellScene, scene, DEFAULT_SCENE, "screwcell")


# -- the screw model ---------------------------------------------------------------------------------
@dataclass(frozen=True)
class ScrewModel:
    """When a screw turns and how far (see the module docstring)."""

    engage_position_tolerance_mm: float = 0.5
    engage_angle_tolerance_deg: float = 1.0
    pitch_mm: float = 1.5
    drive_depth_mm: float = 4.5

    def __post_init__(self):
        for k, v in asdict(self).items():
            if not (np.isfinite(v) and v > 0):
                raise ValueError(f"{k}: must be finite and > 0, got {v!r}")

    @property
    def turns_to_home(self) -> float:
        return self.drive_depth_mm / self.pitch_mm


@dataclass
class ScrewState:
    """One screw: a fixed axis line through `shank_mm` (where it meets the platform surface), a
    head that moves down that line as the screw is driven."""

    shank_mm: np.ndarray
    axis: np.ndarray            # unit, shank -> head (out of the platform); the tool points along -axis
    exposed_mm: float           # shank -> head point before driving
    depth_mm: float = 0.0       # driven so far

    def __post_init__(self):
        self.shank_mm = np.asarray(self.shank_mm, dtype=float).copy()
        a = np.asarray(self.axis, dtype=float)
        self.axis = a / np.linalg.norm(a)

    @property
    def head_mm(self) -> np.ndarray:
        return self.shank_mm + (self.exposed_mm - self.depth_mm) * self.axis

    @property
    def start_head_mm(self) -> np.ndarray:
        return self.shank_mm + self.exposed_mm * self.axis


def _fmt_over(x: float, tol: float) -> str:
    """x with the fewest decimals (1..3) that still show it above tol."""
    for d in (1, 2, 3):
        if round(x, d) > tol:
            return f"{x:.{d}f}"
    return f"{x:.4f}"


class ScrewDrivingWorld(UR10World):
    """A `UR10World` whose screws turn under the screwdriver (no rendering).

    Static points: `screwN_head` (moves as the screw is driven) and `screwN_shank` (axis ∩
    platform surface, fixed). Tool points: `tool_tip`, `tool_shaft` (SHAFT_POINT_MM up the
    shaft), `tool_band_lower` / `tool_band_upper` (the marker band's ends on the axis, nearer the
    tip / nearer the flange) and `tool_band` (its middle).

    `spin_drive`: "wrist" turns the screwdriver with wrist 3 (`UR10Arm.spin`, within the joint
    limits), "bit" with a motorised bit (own speed and acceleration limits, no end stop).
    """

    def __init__(self, arm: UR10Arm, cameras, screws: dict[str, ScrewState], platform_z_mm: float,
                 model: ScrewModel | None = None, band_from_tip_mm=(70.0, 120.0), spin_drive: str = "wrist",
                 bit_speed_limit_deg_s: float = 720.0, bit_accel_deg_s2: float = 1440.0, seed=None):
        if spin_drive not in ("wrist", "bit"):
            raise ValueError(f"spin_drive: expected 'wrist' or 'bit', got {spin_drive!r}")
        lo, hi = (float(x) for x in band_from_tip_mm)
        if not 0 <= lo < hi:
            raise ValueError(f"band_from_tip_mm: expected 0 <= low < high, got {band_from_tip_mm!r}")
        self.band_from_tip_mm = (lo, hi)
        self.model = ScrewModel() if model is None else model
        self.spin_drive = spin_drive
        self.bit_speed_limit_deg_s = float(bit_speed_limit_deg_s)
        self.bit_accel_deg_s2 = float(bit_accel_deg_s2)
        self._bit_angle = 0.0
        self._bit_rate = 0.0
        self._spin_cmd = 0.0
        self._holding = False      # after stop(): do not feed the arm (it is braking)
        self.screw_states = {k: ScrewState(v.shank_mm, v.axis, v.exposed_mm, v.depth_mm) for k, v in screws.items()}
        super().__init__(arm, cameras, {k: {"head": s.head_mm, "axis": s.axis} for k, s in self.screw_states.items()},
                         platform_z_mm, seed)
        for name, s in self.screw_states.items():
            self.points[f"{name}_shank"] = s.shank_mm.copy()
        self._sync_points()

    # -- points --------------------------------------------------------------------------------------
    def tool_points(self) -> dict[str, np.ndarray]:
        tip, a = self.robot.tip_world(), self.robot.tool_axis_world()
        lo, hi = self.band_from_tip_mm
        return {"tool_tip": tip, "tool_shaft": tip - SHAFT_POINT_MM * a, "tool_band_lower": tip - lo * a,
                "tool_band_upper": tip - hi * a, "tool_band": tip - 0.5 * (lo + hi) * a}

    def _sync_points(self) -> None:
        for name, s in self.screw_states.items():
            head = s.head_mm
            self.points[f"{name}_head"] = head.copy()
            self.screws[name]["head"] = head.copy()

    # -- spin ----------------------------------------------------------------------------------------
    def spin(self, rate_deg_s: float) -> None:
        """Turn the screwdriver about its axis at rate_deg_s (positive tightens) until told otherwise."""
        rate = float(rate_deg_s)
        if not np.isfinite(rate):
            raise ValueError(f"rate_deg_s: must be finite, got {rate_deg_s!r}")
        self._spin_cmd = rate
        if rate != 0.0:
            self._holding = False
        if self.spin_drive == "wrist":
            self.robot.spin(rate)

    def spin_angle_deg(self) -> float:
        """Accumulated rotation of the screwdriver about its axis (deg)."""
        return self.robot.spin_angle_deg() if self.spin_drive == "wrist" else self._bit_angle

    def bit_angle_deg(self) -> float:
        """Angle of the motorised bit (deg; 0 with spin_drive 'wrist')."""
        return self._bit_angle

    def spin_at_rest(self) -> bool:
        if self.spin_drive == "wrist":
            # the arm's own is_settled() covers the wrist's motion; a joint limit halted it
            return self._spin_cmd == 0.0 or bool(getattr(self.robot, "at_joint_limit", False))
        return self._spin_cmd == 0.0 and self._bit_rate == 0.0

    def stop(self) -> None:
        """Stop the arm and the screwdriver's rotation (the arm is no longer fed after a screw)."""
        self._spin_cmd = 0.0
        self._holding = True
        self.robot.stop()

    def is_settled(self) -> bool:
        return bool(self.robot.is_settled() and self.spin_at_rest())

    def _advance_bit(self, dt: float) -> None:
        cmd = float(np.clip(self._spin_cmd, -self.bit_speed_limit_deg_s, self.bit_speed_limit_deg_s))
        v0, acc = self._bit_rate, self.bit_accel_deg_s2
        dv = cmd - v0
        t1 = min(dt, abs(dv) / acc)
        s = np.sign(dv)
        self._bit_angle += v0 * t1 + 0.5 * s * acc * t1 * t1 + (cmd * (dt - t1) if t1 < dt else 0.0)
        self._bit_rate = cmd if t1 < dt else v0 + s * acc * t1

    # -- engagement ----------------------------------------------------------------------------------
    def engagement(self, name: str) -> tuple[float, float]:
        """(tip to head distance in mm, tool axis to screw axis angle in deg) for one screw."""
        s = self.screw_states[name]
        tip, a = self.robot.tip_world(), self.robot.tool_axis_world()
        dist = float(np.linalg.norm(tip - s.head_mm))
        ang = float(np.degrees(np.arccos(np.clip(-a @ s.axis, -1.0, 1.0))))
        return dist, ang

    def nearest_screw(self) -> tuple[str, float, float]:
        """(name, distance mm, angle deg) of the screw whose head is nearest the tool tip."""
        best = min(self.screw_states, key=lambda n: self.engagement(n)[0])
        return (best, *self.engagement(best))

    def engaged_screw(self) -> str | None:
        """The screw the bit is seated on (within both tolerances), or None."""
        m = self.model
        name, dist, ang = self.nearest_screw()
        if dist <= m.engage_position_tolerance_mm and ang <= m.engage_angle_tolerance_deg:
            return name
        return None

    def spin_refusal(self) -> str:
        """Why turning the screwdriver now drives no screw ("" when it would)."""
        if getattr(self.robot, "at_joint_limit", False):
            joints = ", ".join(UR10_JOINT_NAMES[i] for i in self.robot.joints_at_limit) or "a joint"
            return f"{joints} at its joint limit: the arm halted and cannot turn the screwdriver"
        m = self.model
        name, dist, ang = self.nearest_screw()
        tol_p, tol_a = m.engage_position_tolerance_mm, m.engage_angle_tolerance_deg
        if dist > tol_p:
            return f"tip {_fmt_over(dist, tol_p)} mm from {name} head (tolerance {tol_p:g} mm)"
        if ang > tol_a:
            return f"axis {_fmt_over(ang, tol_a)}° off {name} (tolerance {tol_a:g}°)"
        return ""

    def _drive(self, name: str, turned_deg: float) -> None:
        s, m = self.screw_states[name], self.model
        new = float(np.clip(s.depth_mm + m.pitch_mm * turned_deg / 360.0, 0.0, m.drive_depth_mm))
        moved = new - s.depth_mm
        if moved == 0.0:
            return
        s.depth_mm = new
        self._sync_points()
        if not self._holding and not getattr(self.robot, "at_joint_limit", False):
            # Feed the tool after the head, along the screw axis (the bit stays seated), also
            # while the screwdriver runs down after spin(0) — but not against a stop().
            target = self.robot.target()
            target[:3] -= moved * s.axis
            self.robot.command(target)

    def turning(self) -> bool:
        """The screwdriver is being turned or still runs down. Only a turn drives a screw: a tool
        that merely passes through a screw's engagement zone leaves it exactly as it was."""
        if self.spin_drive == "wrist":
            return self.robot.spinning()
        return self._spin_cmd != 0.0 or self._bit_rate != 0.0

    def advance(self, dt_s: float) -> None:
        """One camera frame: arm, screwdriver rotation, and the screw the bit was seated on."""
        engaged = self.engaged_screw() if self.turning() else None
        before = self.spin_angle_deg()
        dt = float(dt_s)
        if self.spin_drive == "bit" and np.isfinite(dt) and dt > 0:
            self._advance_bit(dt)
        super().advance(dt_s)
        turned = self.spin_angle_deg() - before
        if engaged is not None and turned != 0.0:
            self._drive(engaged, turned)

    # -- ground truth --------------------------------------------------------------------------------
    def screw_truth(self, name: str) -> dict:
        s, m = self.screw_states[name], self.model
        dist, ang = self.engagement(name)
        return {"head_mm": s.head_mm.tolist(), "start_head_mm": s.start_head_mm.tolist(),
                "shank_mm": s.shank_mm.tolist(), "axis": s.axis.tolist(),
                "tilt_deg": float(np.degrees(np.arccos(np.clip(s.axis[2], -1.0, 1.0)))),
                "depth_mm": float(s.depth_mm), "turns": float(s.depth_mm / m.pitch_mm),
                "driven_home": bool(s.depth_mm >= m.drive_depth_mm - 1e-9),
                "tip_distance_mm": dist, "axis_error_deg": ang}

    def ground_truth(self) -> dict:
        """UR10World's (goal r per screw) plus the tool pose, the screw model and each screw's drive state."""
        gt = super().ground_truth()
        for name in self.screw_states:
            gt["screws"][name].update(self.screw_truth(name))
        tip, a = self.robot.tip_world(), self.robot.tool_axis_world()
        names = self.arm.coordinate_names
        gt["tool"] = {"tip_mm": tip.tolist(), "axis": a.tolist(),
                      "r": dict(zip(names, map(float, self.arm.coordinates()))),
                      "spin_deg": float(self.spin_angle_deg()), "spin_drive": self.spin_drive,
                      "band_from_tip_mm": list(self.band_from_tip_mm), "length_mm": self.arm.tool_length_mm}
        gt["screw_model"] = asdict(self.model)
        gt["engaged_screw"] = self.engaged_screw()
        return gt


def screwdriving_world(seed: int = 0, noise_px: float = 0.0, camera_angle_deg: float = 90.0, image_size=(640, 480),
                       model: ScrewModel | None = None, exposed_mm: float = 15.0, spin_drive: str = "wrist",
                       **arm_kw) -> ScrewDrivingWorld:
    """The projective UR10 cell of `ur10_world` (same seed -> same arm, cameras, screws) with the
    screw model: no images, microseconds per frame."""
    w = ur10_world(seed=seed, noise_px=noise_px, camera_angle_deg=camera_angle_deg, image_size=image_size, **arm_kw)
    screws = {n: ScrewState(w.points[f"{n}_shank"], s["axis"], float(np.linalg.norm(s["head"] - w.points[f"{n}_shank"])))
              for n, s in w.screws.items()}
    return ScrewDrivingWorld(w.arm, list(w.cameras.values()), screws, w.platform_z_mm, model, spin_drive=spin_drive,
                             seed=seed)



# -- scene geometry ----------------------------------------------------------------------------------
def screw_axis(tilt_deg: float, tilt_azimuth_deg: float) -> np.ndarray:
    """Unit axis (out of the platform) tilt_deg from vertical, leaning towards compass tilt_azimuth_deg."""
    t, a = np.deg2rad(tilt_deg), np.deg2rad(tilt_azimuth_deg)
    return np.array([np.sin(t) * np.cos(a), np.sin(t) * np.sin(a), np.cos(t)])


def screw_states(spec: ScrewcellScene) -> dict[str, ScrewState]:
    z = spec.platform.top_z_mm
    return {n: ScrewState(np.array([*s.position_xy_mm, z]), screw_axis(s.tilt_deg, s.tilt_azimuth_deg), s.exposed_mm)
            for n, s in spec.screws.items()}



__all__ = ["ScrewcellScene", "ScrewcellLightSpec", "ScrewcellRenderSpec", "load_scene", "ScrewModel", "ScrewState",
           "ScrewDrivingWorld", "screwdriving_world", "screw_axis", "screw_states", "DEFAULT_SCENE"]
