"""Seeded, ready-to-use projective test rigs: the micro stage and the UR10, each with two cameras.

Everything random (camera poses, stage axes, goal, start) comes from one seed, so a run is
reproducible and nothing is accidentally aligned with the world or robot axes.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .camera import PinholeCamera, rotation_about_axis
from .stage import CartesianStage
from .ur10 import UR10Arm, angles_from_axis

_VISIBILITY_MARGIN_PX = 20.0
_SHAFT_POINT_MM = 100.0  # distance up the UR10 tool shaft of the second feature point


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


# -- stage ----------------------------------------------------------------------------------------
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


# -- UR10 -----------------------------------------------------------------------------------------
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
        return np.vstack([tip, tip - _SHAFT_POINT_MM * a])

    def goal_points(self) -> np.ndarray:
        """The goal's feature points (2, 3) mm, same layout as tool_points()."""
        return np.vstack([self.goal_tip_w, self.goal_tip_w - _SHAFT_POINT_MM * self.goal_axis_w])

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
            pts = np.vstack([tip, tip - _SHAFT_POINT_MM * axis])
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
        goal_pts = np.vstack([goal_tip, goal_tip - _SHAFT_POINT_MM * goal_axis])
        offset = rng.normal(size=3)
        offset *= rng.uniform(20.0, 60.0) / np.linalg.norm(offset)
        start_tip = goal_tip + offset
        start_axis = _tilted_axis(rng, goal_axis, 5.0, 15.0)
        start_pts = np.vstack([start_tip, start_tip - _SHAFT_POINT_MM * start_axis])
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


__all__ = ["StageSetup", "stage_setup", "UR10Setup", "ur10_setup", "UR10_HOME_Q", "UR10_WORK_CENTER_W"]
