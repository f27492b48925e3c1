"""Projective worlds a rig can load: a robot, named cameras, named scene points and ground truth,
and the seeded test rigs (`stage_setup`, `ur10_setup`) they are laid out from.

A world is the single owner of simulated time: the robot, the cameras' frames and the clock all
read it, so a tree ticking on a `SimClock` sees a consistent scene without any sleeping. Cameras
report the pixels of named points (`Frame.projections`) instead of images, so detectors are
look-ups and accuracy is measured against the world's ground truth.

Everything random in a setup (camera poses, stage axes, goal, start) comes from one seed, so a run
is reproducible and nothing is accidentally aligned with the world or robot axes.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from uibvs_bt.interfaces import Frame

from ..models.camera import PinholeCamera, rotation_about_axis
from ..models.stage import CartesianStage
from ..models.ur10 import UR10Arm, angles_from_axis

SHAFT_POINT_MM = 100.0   # distance up the UR10 tool shaft of the `tool_shaft` point

_VISIBILITY_MARGIN_PX = 20.0


# == seeded test rigs (setups) ==================================================================
def _check_setup_args(camera_angle_deg, noise_px, image_size):
    angle = float(camera_angle_deg)
    if not np.isfinite(angle) or not 0.0 < angle <= 180.0:
        raise ValueError(f"camera_angle_deg: must be in (0, 180], got {camera_angle_deg!r}")
    noise = float(noise_px)
    if not np.isfinite(noise) or noise < 0:
        raise ValueError(f"noise_px: must be finite and >= 0, got {noise_px!r}")
    try:
        size = tuple(float(s) for s in image_size)
    except (TypeError, ValueError):
        size = ()
    if len(size) != 2 or any(not s.is_integer() or s <= 0 for s in size):
        raise ValueError(f"image_size: expected (width, height) positive integers, got {image_size!r}")
    return angle, noise, (int(size[0]), int(size[1]))


def _random_unit_perpendicular(rng: np.random.Generator, d: np.ndarray) -> np.ndarray:
    """Seeded random unit vector perpendicular to d."""
    while True:
        v = rng.normal(size=3)
        v -= (v @ d) * d
        n = np.linalg.norm(v)
        if n > 1e-3:
            return v / n


def _random_rotation(rng: np.random.Generator) -> np.ndarray:
    """Uniform random rotation (QR of a Gaussian matrix, sign-fixed, det +1)."""
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    q = q * np.sign(np.diag(r))
    if np.linalg.det(q) < 0:
        q[:, 0] = -q[:, 0]
    return q


def _camera_viewing(name, rng, target_w, direction, distance_mm, fx, image_size, noise_px, k1=0.0,
                    max_roll_deg=10.0):
    """Camera at `distance_mm` from target looking along `direction`, with a seeded small roll."""
    d = direction / np.linalg.norm(direction)
    eye = target_w - distance_mm * d
    up = np.array([0.0, 0.0, 1.0])
    if abs(d @ up) > 0.9:  # looking (nearly) straight down or up: pick a horizontal 'up'
        up = np.array([1.0, 0.0, 0.0])
    cam = PinholeCamera.look_at(name, eye, target_w, up=up, fx=fx, width=image_size[0], height=image_size[1],
                                k1=k1, noise_px=noise_px, seed=int(rng.integers(2**63)))
    cam.perturb(rng.uniform(-max_roll_deg, max_roll_deg), axis_cam=(0.0, 0.0, 1.0))
    return cam


def _visible_with_margin(cameras, points_w, margin_px=_VISIBILITY_MARGIN_PX) -> bool:
    for cam in cameras:
        px, vis = cam.project_ideal(np.atleast_2d(points_w))
        if not np.all(vis):
            return False
        inside = ((px >= margin_px) & (px <= [cam.width - margin_px, cam.height - margin_px])).all()
        if not inside:
            return False
    return True


# -- stage setup ----------------------------------------------------------------------------------
@dataclass
class StageSetup:
    """Micro-stage rig: stage, cameras ("overhead", "side"), a reachable goal (mm) and the workspace."""

    stage: CartesianStage
    cameras: list[PinholeCamera]
    goal_w: np.ndarray
    goal_counts: np.ndarray
    start_counts: np.ndarray
    workspace_center_w: np.ndarray
    workspace_half_size_mm: float
    seed: int

    def tool_points(self) -> np.ndarray:
        """Ground-truth feature points of the tool, (1, 3) mm: the forceps tip."""
        return self.stage.tip_world()[None, :]

    def goal_points(self) -> np.ndarray:
        """Ground-truth goal feature points, (1, 3) mm."""
        return self.goal_w[None, :].copy()

    def camera(self, name: str) -> PinholeCamera:
        return next(c for c in self.cameras if c.name == name)


def stage_setup(seed: int = 0, camera_angle_deg: float = 90.0, noise_px: float = 0.0, k1: float = 0.0,
                image_size=(640, 480)) -> StageSetup:
    """Micro-stage rig at high magnification: 50 mm travel, ~12 mm field of view at 150 mm."""
    angle, noise, size = _check_setup_args(camera_angle_deg, noise_px, image_size)
    rng = np.random.default_rng(seed)
    counts_per_mm = 2000.0
    travel_mm = 50.0
    axes = _random_rotation(rng)
    centre_counts = np.full(3, 0.5 * travel_mm * counts_per_mm)
    origin = -axes @ (centre_counts / counts_per_mm)  # world origin at the middle of the travel
    goal_counts = np.round(rng.uniform(15.0, 35.0, size=3) * counts_per_mm)
    stage_kw = dict(counts_per_mm=counts_per_mm, limits_counts=((0.0, travel_mm * counts_per_mm),) * 3,
                    origin_mm=origin, axes_world=axes)
    probe = CartesianStage(initial_counts=goal_counts, **stage_kw)
    goal_w = probe.tip_world(goal_counts)
    centre_w = goal_w + rng.uniform(-0.5, 0.5, size=3)  # cameras aim near, not exactly at, the goal

    distance, fov_mm = 150.0, 12.0
    fx = distance * min(size) / fov_mm
    tilt = np.deg2rad(rng.uniform(5.0, 15.0))
    down = np.array([0.0, 0.0, -1.0])
    overhead_dir = rotation_about_axis(_random_unit_perpendicular(rng, down), tilt) @ down
    side_dir = rotation_about_axis(_random_unit_perpendicular(rng, overhead_dir), np.deg2rad(angle)) @ overhead_dir
    cameras = [_camera_viewing("overhead", rng, centre_w, overhead_dir, distance, fx, size, noise, k1),
               _camera_viewing("side", rng, centre_w, side_dir, distance, fx, size, noise, k1)]
    if not _visible_with_margin(cameras, goal_w):
        raise RuntimeError("stage_setup: goal not visible; camera geometry is inconsistent")

    for _ in range(1000):
        offset_mm = rng.uniform(-4.0, 4.0, size=3)
        if np.linalg.norm(offset_mm) < 1.0:
            continue
        start_counts = np.round(goal_counts + offset_mm * counts_per_mm)
        if _visible_with_margin(cameras, probe.tip_world(start_counts)):
            break
    else:  # pragma: no cover - geometry makes this practically impossible
        raise RuntimeError("stage_setup: found no visible start position")
    stage = CartesianStage(initial_counts=start_counts, **stage_kw)
    return StageSetup(stage=stage, cameras=cameras, goal_w=goal_w, goal_counts=goal_counts,
                      start_counts=start_counts, workspace_center_w=centre_w, workspace_half_size_mm=5.0,
                      seed=seed)


# -- UR10 setup -----------------------------------------------------------------------------------
# Elbow-up, tool-down configuration over the work area; IK starts from here.
UR10_HOME_Q = np.array([np.pi, -np.pi / 2, np.pi / 2, -np.pi / 2, -np.pi / 2, 0.0])
UR10_WORK_CENTER_W = np.array([700.0, 0.0, 100.0])


def _tilted_axis(rng, base_axis, min_deg, max_deg):
    ang = np.deg2rad(rng.uniform(min_deg, max_deg))
    return rotation_about_axis(_random_unit_perpendicular(rng, base_axis), ang) @ base_axis


@dataclass
class UR10Setup:
    """UR10 rig: arm, two cameras, a goal tip (mm) and tool axis, and a target sampler."""

    arm: UR10Arm
    cameras: list[PinholeCamera]
    goal_tip_w: np.ndarray
    goal_axis_w: np.ndarray
    start_r: np.ndarray
    workspace_center_w: np.ndarray
    workspace_half_size_mm: float
    seed: int
    rng: np.random.Generator = field(repr=False)

    @property
    def goal_r(self) -> np.ndarray:
        """Goal as tool coordinates [x, y, z (mm), alpha, beta (deg)]."""
        return np.concatenate([self.goal_tip_w, angles_from_axis(self.goal_axis_w)])

    def tool_points(self) -> np.ndarray:
        """Ground-truth tool feature points (2, 3) mm: tip, and a point 100 mm up the shaft."""
        tip, a = self.arm.tip_world(), self.arm.tool_axis_world()
        return np.vstack([tip, tip - SHAFT_POINT_MM * a])

    def goal_points(self) -> np.ndarray:
        """The goal's feature points (2, 3) mm, same layout as tool_points()."""
        return np.vstack([self.goal_tip_w, self.goal_tip_w - SHAFT_POINT_MM * self.goal_axis_w])

    def camera(self, name: str) -> PinholeCamera:
        return next(c for c in self.cameras if c.name == name)

    def sample_target_r(self, rng=None, max_tilt_deg: float = 25.0) -> np.ndarray:
        """Random tool target in the work area (tip within the workspace cube, axis <= max_tilt_deg
        from vertical) whose feature points are visible in every camera.

        rng: a seed or Generator; None draws from the setup's own seeded stream.
        """
        rng = self.rng if rng is None else np.random.default_rng(rng)
        for _ in range(1000):
            tip = self.workspace_center_w + rng.uniform(-1, 1, size=3) * self.workspace_half_size_mm
            axis = _tilted_axis(rng, np.array([0.0, 0.0, -1.0]), 0.0, max_tilt_deg)
            pts = np.vstack([tip, tip - SHAFT_POINT_MM * axis])
            if _visible_with_margin(self.cameras, pts):
                return np.concatenate([tip, angles_from_axis(axis)])
        raise RuntimeError("sample_target_r: found no visible target")  # pragma: no cover


def ur10_setup(seed: int = 0, camera_angle_deg: float = 90.0, noise_px: float = 0.0,
               image_size=(640, 480), **arm_kw) -> UR10Setup:
    """UR10 rig: work area around (700, 0, 100) mm, cameras ~1500 mm away, ~600 mm field of view.

    Extra keywords go to UR10Arm (e.g. speed limits).
    """
    angle, noise, size = _check_setup_args(camera_angle_deg, noise_px, image_size)
    rng = np.random.default_rng(seed)
    centre_w = UR10_WORK_CENTER_W + rng.uniform(-20.0, 20.0, size=3)
    distance, fov_mm = 1500.0, 600.0
    fx = distance * min(size) / fov_mm
    # Cameras stand in front of the robot, elevated; their directions from the centre are the
    # bisector b rotated by +-angle/2 about an axis n perpendicular to b, so the axes differ by angle.
    azimuth = np.deg2rad(rng.uniform(-15.0, 15.0))
    elevation = np.deg2rad(rng.uniform(20.0, 35.0))
    b = np.array([np.cos(elevation) * np.cos(azimuth), np.cos(elevation) * np.sin(azimuth), np.sin(elevation)])
    up = np.array([0.0, 0.0, 1.0])
    n = up - (up @ b) * b
    n = rotation_about_axis(b, np.deg2rad(rng.uniform(-10.0, 10.0))) @ (n / np.linalg.norm(n))
    half = np.deg2rad(angle) / 2.0
    eye_dirs = [rotation_about_axis(n, s * half) @ b for s in (1.0, -1.0)]
    cameras = [_camera_viewing(name, rng, centre_w, -e, distance, fx, size, noise)
               for name, e in zip(("overhead", "side"), eye_dirs)]
    # Note: names match the stage rig so tasks can address "overhead"/"side" on either robot.

    probe = UR10Arm(UR10_HOME_Q, **arm_kw)
    for _ in range(1000):
        goal_tip = centre_w + rng.uniform(-30.0, 30.0, size=3)
        goal_axis = _tilted_axis(rng, np.array([0.0, 0.0, -1.0]), 0.0, 25.0)
        goal_pts = np.vstack([goal_tip, goal_tip - SHAFT_POINT_MM * goal_axis])
        offset = rng.normal(size=3)
        offset *= rng.uniform(20.0, 60.0) / np.linalg.norm(offset)
        start_tip = goal_tip + offset
        start_axis = _tilted_axis(rng, goal_axis, 5.0, 15.0)
        start_pts = np.vstack([start_tip, start_tip - SHAFT_POINT_MM * start_axis])
        if _visible_with_margin(cameras, goal_pts) and _visible_with_margin(cameras, start_pts):
            break
    else:  # pragma: no cover
        raise RuntimeError("ur10_setup: found no visible goal/start pair")
    start_r = np.concatenate([start_tip, angles_from_axis(start_axis)])
    # Solve from the elbow-up, tool-down home over the work area so q0 stays in that branch.
    q_work = probe.inverse_kinematics(np.concatenate([UR10_WORK_CENTER_W, [0.0, 0.0]]), UR10_HOME_Q)
    q0 = probe.inverse_kinematics(start_r, q_work)
    return UR10Setup(arm=UR10Arm(q0, **arm_kw), cameras=cameras, goal_tip_w=goal_tip,
                     goal_axis_w=goal_axis / np.linalg.norm(goal_axis), start_r=start_r,
                     workspace_center_w=centre_w, workspace_half_size_mm=150.0, seed=seed, rng=rng)


# == worlds ======================================================================================
SCREW_SHANK_MM = 15.0    # head -> platform-level shank point, along the screw axis


def _point(value, name: str) -> np.ndarray:
    p = np.asarray(value, dtype=float)
    if p.shape != (3,) or not np.all(np.isfinite(p)):
        raise ValueError(f"points[{name!r}]: expected 3 finite values (mm), got {value!r}")
    return p


class ProjectiveWorld:
    """A robot, named pinhole cameras and named static points (mm), on one simulated clock.

    Tool points follow the robot (`tool_points()`); subclasses add task-specific geometry and
    `ground_truth()`. Every projection is noisy through the cameras' own seeded generators, so a
    run repeats exactly for the same seed and the same sequence of calls.
    """

    def __init__(self, robot, cameras, points: dict[str, np.ndarray] | None = None, seed: int | None = None):
        self.robot = robot
        cams = list(cameras.values()) if isinstance(cameras, dict) else list(cameras)
        if not cams:
            raise ValueError("cameras: a world needs at least one camera")
        self.cameras: dict[str, PinholeCamera] = {}
        for cam in cams:
            if cam.name in self.cameras:
                raise ValueError(f"cameras: duplicate camera name {cam.name!r}")
            self.cameras[cam.name] = cam
        self.points: dict[str, np.ndarray] = {k: _point(v, k) for k, v in (points or {}).items()}
        clash = set(self.points) & set(self.tool_points())
        if clash:
            raise ValueError(f"points: names {sorted(clash)} are reserved for tool points")
        self.seed = seed
        self.time_s = 0.0
        self.frame_index = 0

    # -- names ---------------------------------------------------------------------------------
    @property
    def camera_names(self) -> tuple[str, ...]:
        return tuple(self.cameras)

    @property
    def point_names(self) -> tuple[str, ...]:
        """Every name `project()` reports: static points first, then tool points."""
        return tuple(self.points) + tuple(self.tool_points())

    def camera(self, name: str) -> PinholeCamera:
        try:
            return self.cameras[name]
        except KeyError:
            raise ValueError(f"camera {name!r} not in this world (available: "
                             f"{', '.join(self.cameras)})") from None

    # -- state ---------------------------------------------------------------------------------
    def tool_points(self) -> dict[str, np.ndarray]:
        """World positions (mm) of the tool's feature points at the robot's current state."""
        return {"tool_tip": np.asarray(self.robot.tip_world(), dtype=float).copy()}

    def all_points(self) -> dict[str, np.ndarray]:
        out = {k: v.copy() for k, v in self.points.items()}
        out.update(self.tool_points())
        return out

    def advance(self, dt_s: float) -> None:
        """Advance the robot and the world clock by dt_s seconds; one call is one camera frame."""
        self.robot.advance(dt_s)  # validates dt_s
        self.time_s += float(dt_s)
        self.frame_index += 1

    def project(self, camera_name: str) -> dict[str, np.ndarray]:
        """Noisy pixels (2,) of every static and tool point in one camera; NaN where not visible."""
        cam = self.camera(camera_name)
        pts = self.all_points()
        px, vis = cam.project(np.array(list(pts.values())))
        px = np.where(vis[:, None], px, np.nan)
        return {name: px[i].copy() for i, name in enumerate(pts)}

    def ground_truth(self) -> dict:
        """JSON-ready ground truth for run records; the base world knows only its points."""
        return {"points": {k: {"world_mm": v.tolist()} for k, v in self.points.items()}}

    def __repr__(self) -> str:
        return (f"{type(self).__name__}(cameras={list(self.cameras)}, points={list(self.points)}, "
                f"t={self.time_s:.3f}s, frame={self.frame_index})")


class SimClock:
    """Simulated clock: `wait_next()` advances the world by one period instead of sleeping.

    `realtime_factor` (optional) also paces the loop against the wall clock — 1.0 runs the
    simulation at real speed, e.g. to watch it or to interrupt it by hand."""

    def __init__(self, world: ProjectiveWorld, period_s: float, realtime_factor: float | None = None):
        period = float(period_s)
        if not np.isfinite(period) or period <= 0:
            raise ValueError(f"period_s: expected a finite number > 0, got {period_s!r}")
        if realtime_factor is not None and not realtime_factor > 0:
            raise ValueError(f"realtime_factor: expected > 0, got {realtime_factor!r}")
        self.world = world
        self.period_s = period
        self.realtime_factor = realtime_factor
        self._wall0: float | None = None
        self._sim0 = world.time_s

    def now(self) -> float:
        return self.world.time_s

    def wait_next(self) -> None:
        self.world.advance(self.period_s)
        if self.realtime_factor:
            if self._wall0 is None:
                self._wall0, self._sim0 = time.monotonic(), self.world.time_s
            due = self._wall0 + (self.world.time_s - self._sim0) / self.realtime_factor
            delay = due - time.monotonic()
            if delay > 0:
                time.sleep(delay)


class ProjectiveCamera:
    """Camera of a projective world: frames carry point projections (no image).

    `view` is the world camera it looks through, `name` what frames are labelled with (the rig's
    role name may differ from the world's camera name). Each grab is a fresh noisy exposure.
    """

    def __init__(self, world: ProjectiveWorld, view: str, name: str | None = None):
        self.world = world
        self.camera = world.camera(view)  # ValueError listing the available views
        self.view = view
        self.name = view if name is None else str(name)

    def grab(self) -> Frame:
        w = self.world
        return Frame(camera=self.name, index=w.frame_index, time_s=w.time_s, image=None,
                     projections=w.project(self.view))


# -- the micro stage (EXP-1) ----------------------------------------------------------------------
_STAGE_COUNTS_PER_MM = 2000.0
_STAGE_TRAVEL_MM = 50.0
_STAGE_CAMERA_DISTANCE_MM = 150.0
_STAGE_FOV_MM = 24.0       # on the image's short side; the scene spans ~15 mm
_MIN_POINT_SEPARATION_MM = 4.0


class StageWorld(ProjectiveWorld):
    """Mosquito-dissection micro stage over a horizontal tray, with a homing cone and a blade.

    Static points: `cone_vertex`, `blade_centre`, `tray_point` (on the tray plane z = tray_z_mm).
    Tool points: `tool_tip` and `tool_shadow`, the tip's shadow on the tray plane cast along the
    fixed light direction `light_dir` (unit, pointing from the light down to the scene).
    """

    def __init__(self, stage: CartesianStage, cameras, points, tray_z_mm: float, light_dir, seed=None):
        self.tray_z_mm = float(tray_z_mm)
        L = np.asarray(light_dir, dtype=float)
        if L.shape != (3,) or not np.all(np.isfinite(L)) or not L[2] < -1e-6:
            raise ValueError(f"light_dir: expected a finite 3-vector pointing down, got {light_dir!r}")
        self.light_dir = L / np.linalg.norm(L)
        super().__init__(stage, cameras, points, seed)

    @property
    def stage(self) -> CartesianStage:
        return self.robot

    def shadow_of(self, point_w) -> np.ndarray:
        """Where the line point + t·light_dir meets the tray plane (the point itself if on it)."""
        return shadow_on_plane(point_w, self.tray_z_mm, self.light_dir)

    def tool_points(self) -> dict[str, np.ndarray]:
        tip = self.robot.tip_world()
        return {"tool_tip": tip, "tool_shadow": self.shadow_of(tip)}

    def tray_z_counts(self, xy_counts) -> float:
        """Stage z count where the tip touches the tray plane with the stage at the given x, y counts."""
        return tray_z_counts(self.stage, self.tray_z_mm, xy_counts)

    def above_tray_counts(self, height_mm: float = 2.0) -> np.ndarray:
        """Counts with the x, y of the `tray` label and the tip height_mm above the tray plane.

        Same x, y counts as the tray label (not a point exactly above `tray_point`: the stage is
        tilted by a few degrees) so a 1-DoF z servo from here ends at `tray_z_counts`.
        """
        return _above_tray_counts(self.stage, self.points["tray_point"], self.tray_z_mm, height_mm)

    def _entry(self, counts) -> dict:
        names = self.stage.coordinate_names
        return {"values": {n: float(c) for n, c in zip(names, counts)},
                "units": dict(zip(names, self.stage.coordinate_units)),
                "world_mm": self.stage.tip_world(counts).tolist()}

    def ground_truth(self) -> dict:
        """Stage counts for each calibration label (tip exactly on the point), JSON-ready."""
        s = self.stage
        labels = {"home": "cone_vertex", "blade": "blade_centre", "tray": "tray_point"}
        points = {label: self._entry(s.counts_for_tip_world(self.points[p])) for label, p in labels.items()}
        tray_xy = [points["tray"]["values"]["x"], points["tray"]["values"]["y"]]
        return {"points": points,
                "tray_z_counts": self.tray_z_counts(tray_xy),
                "tray_above_counts": self._entry(self.above_tray_counts()),
                "tray_z_mm": self.tray_z_mm,
                "light_dir": self.light_dir.tolist(),
                "scene_mm": {k: v.tolist() for k, v in self.points.items()}}


def shadow_on_plane(point_w, tray_z_mm: float, light_dir: np.ndarray) -> np.ndarray:
    p = np.asarray(point_w, dtype=float)
    out = p + (tray_z_mm - p[2]) / light_dir[2] * light_dir
    out[2] = tray_z_mm  # exactly on the plane, not up to rounding
    return out


def tray_z_counts(stage: CartesianStage, tray_z_mm: float, xy_counts) -> float:
    xy = np.asarray(xy_counts, dtype=float)
    A, cpm = stage.axes_world, stage.counts_per_mm
    return float(((tray_z_mm - stage.origin_mm[2]) * cpm - A[2, 0] * xy[0] - A[2, 1] * xy[1]) / A[2, 2])


def _above_tray_counts(stage: CartesianStage, tray_point, tray_z_mm: float, height_mm: float) -> np.ndarray:
    xy = stage.counts_for_tip_world(tray_point)[:2]
    z = tray_z_counts(stage, tray_z_mm, xy) + float(height_mm) * stage.counts_per_mm / stage.axes_world[2, 2]
    return np.array([xy[0], xy[1], z])


def _small_rotation(rng: np.random.Generator, max_deg: float) -> np.ndarray:
    axis = rng.normal(size=3)
    return rotation_about_axis(axis, np.deg2rad(rng.uniform(0.0, max_deg)))


def _box_corners(points: np.ndarray, axes: np.ndarray) -> np.ndarray:
    """Corners of the box (edges along `axes` columns) around points: the stage moves each axis
    on its own, so the tip stays inside this box between any two of the points."""
    local = points @ axes
    lo, hi = local.min(axis=0), local.max(axis=0)
    corners = np.array([[(hi if (i >> k) & 1 else lo)[k] for k in range(3)] for i in range(8)])
    return corners @ axes.T


def _side_direction(rng, overhead_dir: np.ndarray, angle_rad: float) -> np.ndarray:
    """Rotate the overhead direction by angle towards the horizon, so the side camera looks
    (nearly) horizontally and sees the tip lift off its shadow."""
    up = np.array([0.0, 0.0, 1.0])
    n = np.cross(overhead_dir, up)
    n = rotation_about_axis(overhead_dir, np.deg2rad(rng.uniform(-15.0, 15.0))) @ (n / np.linalg.norm(n))
    options = [rotation_about_axis(n, s * angle_rad) @ overhead_dir for s in (1.0, -1.0)]
    down = [d for d in options if d[2] <= -np.sin(np.deg2rad(2.0))]
    if down:
        return max(down, key=lambda d: d[2])  # closest to horizontal while still looking down
    return min(options, key=lambda d: abs(d[2]))


def stage_world(seed: int = 0, noise_px: float = 0.0, camera_angle_deg: float = 90.0, k1: float = 0.0,
                speed_counts_s: float = 8000.0, accel_counts_s2: float = 40000.0,
                image_size=(640, 480)) -> StageWorld:
    """Micro stage (50 mm travel, 2000 counts/mm) over a tray, cameras "overhead" and "side".

    Stage axes within 5 deg of the world's (z up); every static point, the start, the tray
    approach and the boxes the tip sweeps between them are visible in both cameras.
    """
    angle, noise, size = _check_setup_args(camera_angle_deg, noise_px, image_size)
    rng = np.random.default_rng(seed)
    cpm, travel = _STAGE_COUNTS_PER_MM, _STAGE_TRAVEL_MM
    fx = _STAGE_CAMERA_DISTANCE_MM * min(size) / _STAGE_FOV_MM
    for _ in range(200):
        axes = _small_rotation(rng, 5.0)
        origin = -axes @ np.full(3, 0.5 * travel)  # world origin at the middle of the travel
        stage_kw = dict(counts_per_mm=cpm, limits_counts=((0.0, travel * cpm),) * 3,
                        max_speed_counts_s=speed_counts_s, max_accel_counts_s2=accel_counts_s2,
                        origin_mm=origin, axes_world=axes)
        probe = CartesianStage(**stage_kw)

        tray_z = rng.uniform(-7.0, -5.0)
        pts = {"cone_vertex": np.array([*rng.uniform(-5.0, 5.0, 2), tray_z + rng.uniform(3.0, 5.0)]),
               "blade_centre": np.array([*rng.uniform(-5.0, 5.0, 2), tray_z + rng.uniform(2.0, 4.0)]),
               "tray_point": np.array([*rng.uniform(-5.0, 5.0, 2), tray_z])}
        P = np.array(list(pts.values()))
        gaps = [np.linalg.norm(P[i] - P[j]) for i in range(3) for j in range(i + 1, 3)]
        if min(gaps) < _MIN_POINT_SEPARATION_MM:
            continue
        tilt, azim = np.deg2rad(rng.uniform(20.0, 40.0)), rng.uniform(0.0, 2 * np.pi)
        light = np.array([np.sin(tilt) * np.cos(azim), np.sin(tilt) * np.sin(azim), -np.cos(tilt)])
        start_w = np.array([*(P[:, :2].mean(axis=0) + rng.uniform(-3.0, 3.0, 2)),
                            P[:, 2].max() + rng.uniform(3.0, 6.0)])
        start_counts = np.round(probe.counts_for_tip_world(start_w))
        if np.any(start_counts < 0) or np.any(start_counts > travel * cpm):
            continue  # pragma: no cover - the scene sits in the middle of the travel
        start = probe.tip_world(start_counts)
        above = probe.tip_world(_above_tray_counts(probe, pts["tray_point"], tray_z, 2.0))
        tips = np.vstack([P, start, above])
        must_see = np.vstack([_box_corners(tips, axes), shadow_on_plane(above, tray_z, light),
                              shadow_on_plane(start, tray_z, light)])

        centre = 0.5 * (must_see.min(axis=0) + must_see.max(axis=0))
        for _ in range(20):
            aim = centre + rng.uniform(-0.5, 0.5, size=3)
            down = np.array([0.0, 0.0, -1.0])
            overhead_dir = rotation_about_axis(_random_unit_perpendicular(rng, down),
                                               np.deg2rad(rng.uniform(5.0, 15.0))) @ down
            side_dir = _side_direction(rng, overhead_dir, np.deg2rad(angle))
            cams = [_camera_viewing(name, rng, aim, d, _STAGE_CAMERA_DISTANCE_MM, fx, size, noise, k1)
                    for name, d in (("overhead", overhead_dir), ("side", side_dir))]
            if _visible_with_margin(cams, must_see):
                stage = CartesianStage(initial_counts=start_counts, **stage_kw)
                return StageWorld(stage, cams, pts, tray_z, light, seed)
    raise RuntimeError(f"stage_world: found no consistent layout for seed {seed}")  # pragma: no cover


# -- the UR10 screwdriving cell (EXP-2) -----------------------------------------------------------
class UR10World(ProjectiveWorld):
    """UR10 over a horizontal platform with three tilted screws.

    Static points `screwN_head` and `screwN_shank` (on the screw axis, level with the platform,
    SCREW_SHANK_MM below the head). A screw's `axis` is the unit vector shank -> head, i.e. out of
    the platform; the screwdriver must point along -axis (into the screw). Tool points `tool_tip`
    and `tool_shaft` (SHAFT_POINT_MM up the shaft: tip - 100·a).
    """

    def __init__(self, arm: UR10Arm, cameras, screws: dict[str, dict], platform_z_mm: float, seed=None):
        self.screws = {k: {"head": np.asarray(v["head"], float), "axis": np.asarray(v["axis"], float)}
                       for k, v in screws.items()}
        self.platform_z_mm = float(platform_z_mm)
        points = {}
        for name, s in self.screws.items():
            s["axis"] = s["axis"] / np.linalg.norm(s["axis"])
            points[f"{name}_head"] = s["head"]
            points[f"{name}_shank"] = s["head"] - SCREW_SHANK_MM * s["axis"]
        super().__init__(arm, cameras, points, seed)

    @property
    def arm(self) -> UR10Arm:
        return self.robot

    def tool_points(self) -> dict[str, np.ndarray]:
        tip, a = self.robot.tip_world(), self.robot.tool_axis_world()
        return {"tool_tip": tip, "tool_shaft": tip - SHAFT_POINT_MM * a}

    def screw_r(self, name: str) -> np.ndarray:
        """Tool coordinates [x, y, z, alpha, beta] with the tip on the head, pointing into the screw."""
        s = self.screws[name]
        return np.concatenate([s["head"], angles_from_axis(-s["axis"])])

    def ground_truth(self) -> dict:
        """Per screw: head, shank (mm), axis (shank -> head) and the goal tool coordinates r."""
        names, units = self.arm.coordinate_names, self.arm.coordinate_units
        screws, points = {}, {}
        for name, s in self.screws.items():
            r = self.screw_r(name)
            screws[name] = {"head_mm": s["head"].tolist(),
                            "shank_mm": self.points[f"{name}_shank"].tolist(),
                            "axis": s["axis"].tolist(), "r": r.tolist()}
            points[name] = {"values": {n: float(v) for n, v in zip(names, r)},
                            "units": dict(zip(names, units)), "world_mm": s["head"].tolist()}
        return {"screws": screws, "points": points, "platform_z_mm": self.platform_z_mm,
                "axis_convention": "axis = unit shank->head (out of the platform); tool axis = -axis"}


def reachable(arm: UR10Arm, r: np.ndarray, q_guess: np.ndarray) -> bool:
    """IK converges from the start joints, inside the joint limits and away from singularities."""
    try:
        q = arm.inverse_kinematics(r, q_guess)
    except ValueError:
        return False
    lo, hi = arm.joint_limits_rad[:, 0], arm.joint_limits_rad[:, 1]
    margin = np.deg2rad(5.0)
    if np.any(q < lo + margin) or np.any(q > hi - margin):
        return False
    W = 1.0 / np.append(arm.tool_speed_limits, arm.tool_speed_limits[3])  # dimensionless rows
    s = np.linalg.svd(W[:, None] * arm.task_jacobian(q), compute_uv=False)
    return bool(s[-1] > 0.05)


def ur10_world(seed: int = 0, noise_px: float = 0.0, camera_angle_deg: float = 90.0,
               image_size=(640, 480), **arm_kw) -> UR10World:
    """UR10 screwdriving cell from `ur10_setup` (same arm start and cameras) plus three screws.

    Screws stand on a platform at z in [20, 60] mm within 100 mm of (700, 0); one is tilted
    15-25 deg from vertical, the others 0-25 deg. Each screw's head, shank and the tool shaft
    point above it are visible in both cameras, and its goal pose is reachable by IK.
    """
    setup = ur10_setup(seed=seed, camera_angle_deg=camera_angle_deg, noise_px=noise_px,
                       image_size=image_size, **arm_kw)
    arm, cams = setup.arm, setup.cameras
    rng = np.random.default_rng([int(seed), 0x5C2E])  # own stream: setup's draws stay as they are
    q_start = arm.joint_positions()
    up = np.array([0.0, 0.0, 1.0])
    for _ in range(200):
        platform_z = rng.uniform(20.0, 60.0)
        steep = int(rng.integers(3))
        screws: dict[str, dict] = {}
        for i in range(3):
            for _ in range(200):
                xy = UR10_WORK_CENTER_W[:2] + rng.uniform(-100.0, 100.0, 2)
                lo = 15.0 if i == steep else 0.0
                tilt = np.deg2rad(rng.uniform(lo, 25.0))
                axis = rotation_about_axis(_random_unit_perpendicular(rng, up), tilt) @ up
                shank = np.array([xy[0], xy[1], platform_z])
                head = shank + SCREW_SHANK_MM * axis
                if any(np.linalg.norm(head - s["head"]) < 50.0 for s in screws.values()):
                    continue
                pts = np.vstack([head, shank, head + SHAFT_POINT_MM * axis])
                r = np.concatenate([head, angles_from_axis(-axis)])
                if _visible_with_margin(cams, pts) and reachable(arm, r, q_start):
                    screws[f"screw{i + 1}"] = {"head": head, "axis": axis}
                    break
            else:
                break
        if len(screws) == 3:
            return UR10World(arm, cams, screws, platform_z, seed)
    raise RuntimeError(f"ur10_world: found no reachable, visible screws for seed {seed}")  # pragma: no cover


__all__ = ["StageSetup", "stage_setup", "UR10Setup", "ur10_setup", "UR10_HOME_Q", "UR10_WORK_CENTER_W",
           "ProjectiveWorld", "StageWorld", "UR10World", "SimClock", "ProjectiveCamera", "stage_world",
           "ur10_world", "shadow_on_plane", "tray_z_counts", "reachable", "SHAFT_POINT_MM", "SCREW_SHANK_MM"]
