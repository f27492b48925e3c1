"""Rendered UR10 screwdriving cell (EXP-2): the UR10 (a URDF written from its DH table) holding a
screwdriver with a blue marker band, a platform with three tilted screws, two cameras whose
optical axes are a chosen angle apart, rendered by pybullet's TinyRenderer with shadows.

Three layers, each usable on its own:

- the screw model (`ScrewModel`, `ScrewState`) and `ScrewDrivingWorld`, a `UR10World` whose
  screws turn when the screwdriver's bit is seated on them — no rendering, no pybullet
  (`screwdriving_world()` puts it on the projective UR10 cell of `ur10_world`);
- `RenderedScrewcellWorld`: the same world built from a scene file (`scenes/screwcell.yaml`)
  with `render(camera)`; ground-truth pixels come from the same `PinholeCamera` the renderer uses;
- `RenderedUR10Robot`, the `rendered_ur10` robot plugin that puts it behind a rig.

Screw model. A screw *engages* when the tool tip is within `engage_position_tolerance_mm` of its
head point and the tool axis within `engage_angle_tolerance_deg` of the screw axis (pointing into
it). Turning the tool about its axis while engaged (positive = clockwise seen from behind the
tool = tightening) moves the head into the platform by pitch × turns until `drive_depth_mm`
(driven home); the arm is fed along the screw axis by the same amount, as a screwdriver pressed
onto a screw follows it. Turning while not engaged is refused: `spin_refusal()` says why.

The rendering stack (pybullet) is imported only when a rendered world is built, so listing the
plugins does not load it.

    python -m uibvs_sim.screwcell [--frames 10]     # render times per frame
"""
from __future__ import annotations

import argparse
from dataclasses import asdict, dataclass
from typing import Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, PositiveInt, model_validator

from uibvs_bt.interfaces import RigContext, validate_params

from .camera import PinholeCamera, rotation_about_axis
from .plugins import _seed, _WorldRobot
from .scene_file import SCENES_DIR, load_scene_file
from .setups import UR10_HOME_Q, UR10_WORK_CENTER_W
from .ur10 import UR10Arm, angles_from_axis
from .ur10_urdf import BIT_JOINT, UR10_JOINT_NAMES, ArmAppearance, ScrewdriverGeometry, write_ur10_urdf
from .world import SHAFT_POINT_MM, UR10World, _reachable, ur10_world

DEFAULT_SCENE = SCENES_DIR / "screwcell.yaml"
_VISIBILITY_MARGIN = 0.05      # of the image's short side
_UP = np.array([0.0, 0.0, 1.0])

# -- the scene file ------------------------------------------------------------------------------------
Vec2 = tuple[float, float]
Vec3 = tuple[float, float, float]
RGB = tuple[int, int, int]


class _Spec(BaseModel):
    model_config = ConfigDict(extra="forbid")


def _rgb_ok(value, name):
    if any(not 0 <= c <= 255 for c in value):
        raise ValueError(f"{name}: colour components must be in 0..255, got {list(value)}")


class PlatformSpec(_Spec):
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


class ScrewShapeSpec(_Spec):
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


class ScrewSpec(_Spec):
    position_xy_mm: Vec2 = Field(..., description="where the screw axis meets the platform surface (x, y)")
    tilt_deg: float = Field(0.0, ge=0, le=40, description="axis angle from the vertical")
    tilt_azimuth_deg: float = Field(0.0, description="compass direction the head leans towards (+x towards +y)")
    exposed_mm: float = Field(..., gt=0, description="platform surface -> head point along the axis, before driving")


class ScrewModelSpec(_Spec):
    engage_position_tolerance_mm: float = Field(0.5, gt=0, description="tool tip within this of the head point")
    engage_angle_tolerance_deg: float = Field(1.0, gt=0, lt=45, description="tool axis within this of the screw axis")
    pitch_mm: float = Field(1.5, gt=0, description="head travel into the platform per turn")
    drive_depth_mm: float = Field(4.5, gt=0, description="travel until the screw is driven home")


class ScrewdriverSpec(_Spec):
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


class ArmSpec(_Spec):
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


class StartSpec(_Spec):
    centre_mm: Vec3 = Field(..., description="centre of the box the tool tip starts in")
    half_size_mm: Vec3 = Field(..., description="half extents of that box")
    max_tilt_deg: float = Field(12.0, ge=0, lt=60, description="start tool axis within this of straight down")
    min_clearance_mm: float = Field(40.0, ge=0, description="start tip at least this far above every screw head")


class CamerasSpec(_Spec):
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


class LightSpec(_Spec):
    tilt_deg: float = Field(..., gt=0, lt=80, description="light direction from the vertical")
    azimuth_deg: float = Field(..., description="compass direction from the scene to the light")
    ambient: float = Field(0.45, ge=0, description="ambient coefficient")
    diffuse: float = Field(0.65, ge=0, description="diffuse coefficient")
    specular: float = Field(0.0, ge=0, description="specular coefficient")


class RenderSpec(_Spec):
    background_rgb: RGB = Field((200, 205, 212), description="colour where no body is")
    shadows: bool = Field(True, description="render shadows")
    shadow_bias_texels: float = Field(1.0, gt=0, description="shadow test margin in shadow-map texels")
    supersample: int = Field(1, ge=1, le=4, description="render at N x resolution and box-filter down")


class ScrewcellScene(_Spec):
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
    light: LightSpec
    render: RenderSpec = Field(default_factory=RenderSpec)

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


def camera_pair(spec: CamerasSpec, image_size, angle_deg: float | None = None, k1: float = 0.0,
                k2: float = 0.0) -> dict[str, PinholeCamera]:
    """The two cameras, `distance_mm` from the target along the bisector turned by +angle/2 (first
    name) and -angle/2 (second) about the bisector's own "up" (the vertical projected
    perpendicular to it): a pan to either side, so the optical axes are exactly angle_deg apart and
    both cameras stand at the same height (lower the wider the angle)."""
    angle = spec.angle_deg if angle_deg is None else float(angle_deg)
    if not 30.0 <= angle <= 150.0:
        raise ValueError(f"camera_angle_deg: expected 30..150, got {angle_deg!r}")
    W, H = image_size
    az, el = np.deg2rad(spec.bisector_azimuth_deg), np.deg2rad(spec.bisector_elevation_deg)
    b = np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])
    n = _UP - (_UP @ b) * b
    n /= np.linalg.norm(n)
    target = np.asarray(spec.target_mm, dtype=float)
    fx = spec.distance_mm * min(W, H) / spec.field_of_view_mm
    cams = {}
    for name, sign, roll in zip(spec.names, (1.0, -1.0), spec.roll_deg):
        d = rotation_about_axis(n, sign * np.deg2rad(0.5 * angle)) @ b
        cam = PinholeCamera.look_at(name, target + spec.distance_mm * d, target, up=(0.0, 0.0, 1.0), fx=fx,
                                    width=W, height=H, k1=k1, k2=k2)
        if roll:
            cam.perturb(roll, axis_cam=(0.0, 0.0, 1.0))
        cams[name] = cam
    return cams


def screw_image_positions(scene=None, camera_angle_deg: float | None = None) -> dict[str, dict[str, list[float]]]:
    """Where each screw's head is in each camera's image, as fractions of the image width and
    height (the same at any resolution), rounded to 0.01: what an operator points at once to say
    which screw is which — the `near` parameter of the screw detectors. Ground truth of the scene,
    for setting up experiments at a camera angle; the detectors only use it to pick a head."""
    spec, _ = load_scene(scene)
    W, H = 640, 480
    cams = camera_pair(spec.cameras, (W, H), camera_angle_deg)
    out: dict[str, dict[str, list[float]]] = {}
    for name, state in _screw_states(spec).items():
        out[name] = {}
        for cam_name, cam in cams.items():
            (u, v), = cam.project_ideal(state.head_mm[None, :])[0]
            out[name][cam_name] = [round(float(u) / (W - 1), 2), round(float(v) / (H - 1), 2)]
    return out


def _in_view(cams, pts: np.ndarray, margin_frac: float = _VISIBILITY_MARGIN) -> list[tuple[str, int]]:
    """(camera, point index) of every point not inside every image (with a margin)."""
    out = []
    for name, c in cams.items():
        m = margin_frac * min(c.width, c.height)
        px, vis = c.project_ideal(np.atleast_2d(pts))
        ok = vis & (px[:, 0] >= m) & (px[:, 0] <= c.width - 1 - m) & (px[:, 1] >= m) & (px[:, 1] <= c.height - 1 - m)
        out += [(name, int(i)) for i in np.flatnonzero(~ok)]
    return out


def _screw_states(spec: ScrewcellScene) -> dict[str, ScrewState]:
    z = spec.platform.top_z_mm
    return {n: ScrewState(np.array([*s.position_xy_mm, z]), screw_axis(s.tilt_deg, s.tilt_azimuth_deg), s.exposed_mm)
            for n, s in spec.screws.items()}


def rotation_z_to(axis: np.ndarray) -> np.ndarray:
    """Rotation taking body z to `axis` (the shortest one)."""
    c = float(np.clip(axis[2], -1.0, 1.0))
    k = np.cross(_UP, axis)
    if np.linalg.norm(k) < 1e-12:
        return np.eye(3) if c > 0 else rotation_about_axis([1.0, 0.0, 0.0], np.pi)
    return rotation_about_axis(k, np.arccos(c))


# -- the rendered world ------------------------------------------------------------------------------
class RenderedScrewcellWorld(ScrewDrivingWorld):
    """The screwdriving world with pybullet images of the UR10 URDF, the screws and the platform.

    `cameras` are the ground-truth `PinholeCamera`s (no pixel noise: noise is in the images);
    `render_cameras` render through them, so perturbing a camera moves image and ground truth.
    `project()` gives ideal ground-truth pixels (lens distortion, no noise).
    """

    def __init__(self, spec: ScrewcellScene, arm: UR10Arm, cameras: dict[str, PinholeCamera], seed=None,
                 noise_std: float = 0.0, blur_sigma: float = 0.0, supersample: int | None = None,
                 source: str = "<spec>", camera_angle_deg: float | None = None):
        from .render import Light, RenderCamera, RenderScene, lathe, tray_mesh

        self.spec = spec
        self.source = source
        self.camera_angle_deg = spec.cameras.angle_deg if camera_angle_deg is None else float(camera_angle_deg)
        sd = spec.screwdriver
        m = spec.screw_model
        model = ScrewModel(m.engage_position_tolerance_mm, m.engage_angle_tolerance_deg, m.pitch_mm, m.drive_depth_mm)
        super().__init__(arm, cameras, _screw_states(spec), spec.platform.top_z_mm, model, sd.band_from_tip_mm,
                         sd.spin_drive, sd.bit_speed_limit_deg_s, sd.bit_accel_deg_s2, seed)

        light = Light.from_angles(spec.light.tilt_deg, spec.light.azimuth_deg, ambient=spec.light.ambient,
                                  diffuse=spec.light.diffuse, specular=spec.light.specular)
        supersample = spec.render.supersample if supersample is None else int(supersample)
        fx_min = min(c.fx for c in self.cameras.values()) * supersample
        # Render unit as in the dissector: big enough for the shadow bias the light needs
        # (TinyRenderer's shadow margin is a fixed 0.05 units). The shadow map covers the whole
        # arm (a partly covered arm paints clipped shadows), which puts the light about 5 camera
        # distances away.
        nominal_bias = spec.render.shadow_bias_texels * 5.0 * spec.cameras.distance_mm / fx_min
        self.scene = RenderScene(light, spec.render.background_rgb, shadows=spec.render.shadows,
                                 unit_mm=max(1.0, nominal_bias / 0.045),
                                 shadow_bias_texels=spec.render.shadow_bias_texels)
        p = spec.platform
        pc = np.array([*p.centre_xy_mm, p.top_z_mm])
        hx, hy = 0.5 * p.size_mm[0], 0.5 * p.size_mm[1]
        self.scene.add_mesh("platform", tray_mesh(hx, hy, p.thickness_mm), p.rgb, pc, caster=False)
        self.scene.add_receiver(pc + np.array([[-hx, -hy, 0], [hx, -hy, 0], [hx, hy, 0], [-hx, hy, 0]]))

        sh = spec.screw_shape
        R, h, r = sh.head_radius_mm, sh.head_height_mm, sh.shank_radius_mm
        z1, cap = -0.4 * h, 0.4 * h           # straight side up to z1, then an elliptic dome to the head point
        dome = [(R * np.cos(t), z1 + cap * np.sin(t), cap * np.cos(t), R * np.sin(t))
                for t in np.linspace(0.0, 0.5 * np.pi, 7)]
        head_mesh = lathe([(0.0, -h, 0.0, -1.0), (R, -h, 0.0, -1.0), (R, -h, 1.0, 0.0), (R, z1, 1.0, 0.0)] + dome,
                          segments=32)
        for name, s in self.screw_states.items():
            shank_len = s.exposed_mm - h + m.drive_depth_mm + 5.0   # always reaches into the platform
            shank_mesh = lathe([(0.0, -h - shank_len, 0.0, -1.0), (r, -h - shank_len, 0.0, -1.0),
                                (r, -h - shank_len, 1.0, 0.0), (r, -h, 1.0, 0.0)], segments=24)
            rot = rotation_z_to(s.axis)
            self.scene.add_mesh(f"{name}_head", head_mesh, sh.head_rgb, s.head_mm, rot)
            self.scene.add_mesh(f"{name}_shank", shank_mesh, sh.shank_rgb, s.head_mm, rot)

        a = spec.arm
        self.urdf = write_ur10_urdf(sd.geometry(), joint_limits_deg=a.joint_limits_deg,
                                    appearance=ArmAppearance(tube_rgb=a.tube_rgb, joint_rgb=a.joint_rgb))
        self.scene.add_urdf("ur10", self.urdf.path)
        root = np.random.SeedSequence([0 if seed is None else int(seed), 0x5C2E11])
        self.render_cameras = {name: RenderCamera(cam, blur_sigma, noise_std, seed=child, supersample=supersample)
                               for (name, cam), child in zip(self.cameras.items(), root.spawn(len(self.cameras)))}
        self._cache: dict[str, tuple[tuple, np.ndarray]] = {}
        self.renders = 0

    # -- ground truth --------------------------------------------------------------------------------
    def project(self, camera_name: str) -> dict[str, np.ndarray]:
        """Ideal ground-truth pixels (lens distortion, no noise) of every point; NaN where not visible."""
        cam = self.camera(camera_name)
        pts = self.all_points()
        px, vis = cam.project_ideal(np.array(list(pts.values())))
        px = np.where(vis[:, None], px, np.nan)
        return {name: px[i].copy() for i, name in enumerate(pts)}

    def ground_truth(self) -> dict:
        gt = super().ground_truth()
        gt["scene_file"] = self.source
        gt["camera_angle_deg"] = self.camera_angle_deg
        return gt

    # -- images --------------------------------------------------------------------------------------
    def _pose_scene(self) -> None:
        q = self.arm.joint_positions()
        joints = dict(zip(UR10_JOINT_NAMES, q))
        if self.urdf.spinning_bit:
            joints[BIT_JOINT] = np.deg2rad(self._bit_angle)
        self.scene.set_joints("ur10", joints)
        for name, s in self.screw_states.items():
            rot = rotation_z_to(s.axis)
            self.scene.set_pose(f"{name}_head", s.head_mm, rot)
            self.scene.set_pose(f"{name}_shank", s.head_mm, rot)

    def render(self, camera_name: str) -> np.ndarray:
        """RGB uint8 (H, W, 3) of one camera at the current state (one exposure per frame).

        A second call in the same frame with the arm, screws and camera unchanged returns the same
        exposure without rendering again.
        """
        rc = self.render_cameras.get(camera_name)
        if rc is None:
            self.camera(camera_name)  # ValueError listing the cameras
        cam = rc.camera
        depths = tuple(s.depth_mm for s in self.screw_states.values())
        key = (self.frame_index, self.arm.joint_positions().tobytes(), self._bit_angle, depths,
               cam.R_cw.tobytes(), cam.t_cw.tobytes())
        hit = self._cache.get(camera_name)
        if hit is not None and hit[0] == key:
            return hit[1].copy()
        self._pose_scene()
        img = rc.render(self.scene, light_anchor_w=self.robot.tip_world())
        self.renders += 1
        self._cache[camera_name] = (key, img)
        return img.copy()

    def segmentation(self, camera_name: str) -> np.ndarray:
        """Per-pixel pybullet body/link ids of the camera's current frame, as rendered before
        post-processing (the image's own pixels unless supersampling or lens distortion is on)."""
        self.render(camera_name)
        return self.render_cameras[camera_name].last_render.segmentation

    def body_mask(self, camera_name: str, body: str, links=None) -> np.ndarray:
        """Pixels of one scene body (`platform`, `screwN_head`, `screwN_shank`, `ur10` with
        optional URDF link names) in the camera's current frame (no supersampling)."""
        return self.scene.mask(self.segmentation(camera_name), body, links)

    def visibility_problems(self, margin_frac: float = _VISIBILITY_MARGIN) -> list[str]:
        """Screws (head, shank) and tool points not inside both images (with a margin): [] when all is well."""
        must = {}
        for name, s in self.screw_states.items():
            must[f"{name}_head"] = s.head_mm
            must[f"{name}_shank"] = s.shank_mm
        must.update(self.tool_points())
        names = list(must)
        return [f"{cam}: {names[i]} not in view" for cam, i in _in_view(self.cameras, np.array(list(must.values())),
                                                                          margin_frac)]

    def close(self) -> None:
        """Release the pybullet client (also done when the world is garbage-collected)."""
        self.scene.close()


def _start_joints(spec: ScrewcellScene, arm_kw: dict, cams, rng, tool_length_mm: float) -> np.ndarray:
    """Seeded start joints: tip in the start region, axis near straight down, tool points in view,
    reachable from the home joints within the joint limits and away from singularities."""
    a = spec.arm
    home = np.deg2rad(np.asarray(a.home_joints_deg, dtype=float))
    probe = UR10Arm(home, tool_length_mm=tool_length_mm, joint_limits_deg=a.joint_limits_deg, **arm_kw)
    sr = spec.start_region
    heads = np.array([s.head_mm for s in _screw_states(spec).values()])
    work = np.array([*spec.platform.centre_xy_mm, max(heads[:, 2].max() + sr.min_clearance_mm,
                                                      UR10_WORK_CENTER_W[2]), 0.0, 0.0])
    q_work = probe.inverse_kinematics(work, home)
    lo_band, hi_band = spec.screwdriver.band_from_tip_mm
    down = -_UP
    for _ in range(500):
        tip = np.asarray(sr.centre_mm) + rng.uniform(-1.0, 1.0, 3) * np.asarray(sr.half_size_mm)
        if tip[2] < heads[:, 2].max() + sr.min_clearance_mm:
            continue
        k = rng.normal(size=3)
        k -= (k @ down) * down
        axis = rotation_about_axis(k, np.deg2rad(rng.uniform(0.0, sr.max_tilt_deg))) @ down
        pts = np.vstack([tip, tip - SHAFT_POINT_MM * axis, tip - lo_band * axis, tip - hi_band * axis])
        if _in_view(cams, pts):
            continue
        r = np.concatenate([tip, angles_from_axis(axis)])
        if not _reachable(probe, r, q_work):
            continue
        return probe.inverse_kinematics(r, q_work)
    raise ValueError("start_region: no tool start in it is reachable and has the tip, band and shaft in view of "
                     "both cameras (move or grow the region)")


def _room_for_wrist_spin(q: np.ndarray, limits_rad: np.ndarray, margin: float = np.deg2rad(10.0)) -> np.ndarray:
    """Turn wrist 3 back by whole turns (same pose) so tightening (positive spin) has the most room."""
    q = q.copy()
    while q[5] - 2 * np.pi >= limits_rad[5, 0] + margin:
        q[5] -= 2 * np.pi
    return q


def screwcell_world(scene=None, seed: int = 0, image_size=(320, 240), camera_angle_deg: float | None = None,
                    noise_std: float = 0.0, blur_sigma: float = 0.0, k1: float = 0.0, k2: float = 0.0,
                    supersample: int | None = None, start_joints=None, **arm_kw) -> RenderedScrewcellWorld:
    """Rendered screwdriving cell from a scene file (path, name or dict; default scenes/screwcell.yaml).

    The tool starts at `start_joints` (rad) or, seeded, in the scene's start region. The cameras'
    angle is `camera_angle_deg` (30..150) or the scene's. `noise_std` is in 0–255 intensity levels,
    `blur_sigma` in pixels; k1, k2 distort both cameras. Extra keywords go to `UR10Arm`
    (tool_speed_limits, tool_accel_limits, ...). Raises ValueError when a screw is out of view
    or out of reach.
    """
    spec, source = load_scene(scene)
    try:
        size = tuple(int(s) for s in image_size)
        ok = len(size) == 2 and all(s > 0 and s == float(v) for s, v in zip(size, image_size))
    except (TypeError, ValueError):
        ok = False
    if not ok:
        raise ValueError(f"image_size: expected (width, height) positive integers, got {image_size!r}")
    cams = camera_pair(spec.cameras, size, camera_angle_deg, k1, k2)
    angle = spec.cameras.angle_deg if camera_angle_deg is None else float(camera_angle_deg)
    states = _screw_states(spec)
    pts = np.array([p for s in states.values() for p in (s.head_mm, s.shank_mm)])
    names = [f"{n}_{part}" for n in states for part in ("head", "shank")]
    missing = _in_view(cams, pts)
    if missing:
        raise ValueError(f"{source}: at camera angle {angle:g}°: " + "; ".join(f"{c}: {names[i]} not in view"
                                                                              for c, i in missing))
    L = spec.screwdriver.length_mm
    limits = spec.arm.joint_limits_deg
    if start_joints is None:
        rng = np.random.default_rng([int(seed), 0x57A27])
        q0 = _start_joints(spec, arm_kw, cams, rng, L)
    else:
        q0 = np.asarray(start_joints, dtype=float)
        if q0.shape != (6,) or not np.all(np.isfinite(q0)):
            raise ValueError(f"start_joints: expected 6 finite joint angles (rad), got {start_joints!r}")
    if spec.screwdriver.spin_drive == "wrist" and start_joints is None:
        q0 = _room_for_wrist_spin(q0, np.deg2rad(np.asarray(limits, dtype=float)))
    arm = UR10Arm(q0, tool_length_mm=L, joint_limits_deg=limits, **arm_kw)
    unreachable = [n for n, s in states.items()
                   if not _reachable(arm, np.concatenate([s.head_mm, angles_from_axis(-s.axis)]), q0)]
    if unreachable:
        raise ValueError(f"{source}: screws {unreachable} cannot be reached with the tool aligned from the start "
                         "pose (inside the joint limits, away from singularities)")
    return RenderedScrewcellWorld(spec, arm, cams, seed=seed, noise_std=noise_std, blur_sigma=blur_sigma,
                                  supersample=supersample, source=source, camera_angle_deg=angle)


# -- the robot plugin --------------------------------------------------------------------------------
class RenderedUR10Robot(_WorldRobot):
    """Rendered UR10 screwdriving cell (5-DoF tool coordinates, screwdriver spin, three screws); cameras deliver images."""

    class Params(BaseModel):
        model_config = ConfigDict(extra="forbid")

        scene: str | None = Field(None, description="scene file (path, or a name in uibvs_sim/scenes); "
                                                    "None = screwcell.yaml")
        seed: int | None = Field(None, description="world seed (tool start, sensor noise); None uses the rig's "
                                                   "seed, then 0")
        image_size: tuple[PositiveInt, PositiveInt] = Field((320, 240), description="camera image [width, height] "
                                                                                     "(px)")
        camera_angle_deg: float | None = Field(None, ge=30.0, le=150.0, description="angle between the two "
                                               "cameras' optical axes (deg); None uses the scene file's")
        noise_std: float = Field(0.0, ge=0.0, description="Gaussian sensor noise std (0–255 intensity levels)")
        blur_sigma: float = Field(0.0, ge=0.0, description="Gaussian blur sigma (px)")
        k1: float = Field(0.0, description="radial lens distortion k1 of both cameras (normalised coordinates)")
        k2: float = Field(0.0, description="radial lens distortion k2 of both cameras (normalised coordinates)")
        tool_speed_limits: list[float] | None = Field(
            None, min_length=5, max_length=5, description="[x, y, z, alpha, beta] speed limits (mm/s, deg/s); "
                                                          "None keeps the arm's defaults")
        tool_accel_limits: list[float] | None = Field(
            None, min_length=5, max_length=5, description="[x, y, z, alpha, beta] acceleration limits "
                                                          "(mm/s², deg/s²); None keeps the arm's defaults")
        supersample: int | None = Field(None, ge=1, le=4, description="render at N× resolution and box-filter "
                                                                      "down; None uses the scene file's")
        frame_rate_hz: float | None = Field(None, gt=0.0, description="camera frame rate = simulated tick rate "
                                                                     "(Hz); None uses the rig's frame_rate_hz")
        realtime_factor: float | None = Field(None, gt=0.0, description="pace the simulation against the wall "
                                                                         "clock (1.0 = real time); None = as fast "
                                                                         "as possible")

    def __init__(self, params=None, context: RigContext | None = None):
        p = validate_params(type(self), params)
        context = RigContext() if context is None else context
        arm_kw = {k: getattr(p, k) for k in ("tool_speed_limits", "tool_accel_limits") if getattr(p, k) is not None}
        world = screwcell_world(scene=p.scene, seed=_seed(p.seed, context), image_size=tuple(p.image_size),
                                camera_angle_deg=p.camera_angle_deg, noise_std=p.noise_std, blur_sigma=p.blur_sigma,
                                k1=p.k1, k2=p.k2, supersample=p.supersample, **arm_kw)
        self._install(world, context, p.frame_rate_hz, p.realtime_factor)

    def stop(self) -> None:
        self.world.stop()

    def is_settled(self) -> bool:
        return self.world.is_settled()

    def spin(self, rate_deg_s: float) -> None:
        self.world.spin(rate_deg_s)

    def spin_angle_deg(self) -> float:
        return self.world.spin_angle_deg()

    def spin_refusal(self) -> str:
        return self.world.spin_refusal()


# -- timing ------------------------------------------------------------------------------------------
def render_times(image_sizes=((320, 240), (640, 480)), frames: int = 10, supersample: int = 1,
                 shadows: bool | None = None) -> dict:
    """Mean seconds per rendered frame (posing the URDF and screws, rendering, post-processing)
    per image size and camera, the arm moving between frames (its simulation is not timed)."""
    import time
    out = {}
    spec, _ = load_scene(None)
    if shadows is not None:
        spec = spec.model_copy(update={"render": spec.render.model_copy(update={"shadows": bool(shadows)})})
    for size in image_sizes:
        w = screwcell_world(spec, image_size=size, supersample=supersample)
        for name in w.camera_names:
            w.render(name)                       # warm-up
            total = 0.0
            for i in range(frames):
                w.robot.command(w.robot.coordinates() + [0.0, 0.0, 20.0 * ((i % 2) * 2 - 1), 0.0, 0.0])
                w.advance(0.05)
                t0 = time.perf_counter()
                w.render(name)
                total += time.perf_counter() - t0
            out[(tuple(size), name)] = total / frames
        w.close()
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description="Render times of the screwdriving cell (TinyRenderer).")
    ap.add_argument("--frames", type=int, default=10)
    ap.add_argument("--supersample", type=int, default=1)
    ap.add_argument("--sizes", nargs="+", default=["320x240", "640x480"], help="image sizes WxH")
    ap.add_argument("--no-shadows", action="store_true", help="render without shadows")
    args = ap.parse_args(argv)
    shadows = False if args.no_shadows else None
    sizes = [tuple(int(x) for x in s.lower().split("x")) for s in args.sizes]
    for (size, cam), s in render_times(sizes, frames=args.frames, supersample=args.supersample,
                                       shadows=shadows).items():
        print(f"{size[0]}x{size[1]} {cam:9s} {1000 * s:7.1f} ms/frame (supersample {args.supersample}, "
              f"shadows {'off' if args.no_shadows else 'as in the scene'})")
    return 0


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())


__all__ = ["ScrewcellScene", "load_scene", "ScrewModel", "ScrewState", "ScrewDrivingWorld", "screwdriving_world",
           "RenderedScrewcellWorld", "screwcell_world", "RenderedUR10Robot", "camera_pair", "screw_axis",
           "render_times", "DEFAULT_SCENE"]
