"""Rendered UR10 screwdriving cell (EXP-2): the UR10 (a URDF written from its DH table) holding a
screwdriver with a blue marker band, a platform with three tilted screws, two cameras whose
optical axes are a chosen angle apart, rendered by pybullet's TinyRenderer with shadows.

`RenderedScrewcellWorld` is the `ScrewDrivingWorld` of `uibvs_sim.worlds.screws` built from a
scene file (`scenes/screwcell.yaml`) with `render(camera)`; ground-truth pixels come from the same
`PinholeCamera` the renderer uses (render cameras, cache, projection: `RenderedWorld`).

The rendering stack (pybullet) is imported only when a rendered world is built, so listing the
plugins does not load it.
"""
from __future__ import annotations

import numpy as np

from ..models.camera import PinholeCamera, rotation_about_axis
from ..models.ur10 import UR10Arm, angles_from_axis
from ..models.ur10_urdf import BIT_JOINT, UR10_JOINT_NAMES, ArmAppearance, write_ur10_urdf
from .projective import SHAFT_POINT_MM, UR10_WORK_CENTER_W, reachable
from .rendered import VISIBILITY_MARGIN, RenderedWorld, check_image_size, in_view
from .screws import CamerasSpec, ScrewcellScene, ScrewDrivingWorld, ScrewModel, load_scene, screw_states

_UP = np.array([0.0, 0.0, 1.0])


# -- scene geometry ----------------------------------------------------------------------------------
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
    for name, state in screw_states(spec).items():
        out[name] = {}
        for cam_name, cam in cams.items():
            (u, v), = cam.project_ideal(state.head_mm[None, :])[0]
            out[name][cam_name] = [round(float(u) / (W - 1), 2), round(float(v) / (H - 1), 2)]
    return out


def rotation_z_to(axis: np.ndarray) -> np.ndarray:
    """Rotation taking body z to `axis` (the shortest one)."""
    c = float(np.clip(axis[2], -1.0, 1.0))
    k = np.cross(_UP, axis)
    if np.linalg.norm(k) < 1e-12:
        return np.eye(3) if c > 0 else rotation_about_axis([1.0, 0.0, 0.0], np.pi)
    return rotation_about_axis(k, np.arccos(c))


# -- the rendered world ------------------------------------------------------------------------------
class RenderedScrewcellWorld(RenderedWorld, ScrewDrivingWorld):
    """The screwdriving world with pybullet images of the UR10 URDF, the screws and the platform.

    `cameras` are the ground-truth `PinholeCamera`s (no pixel noise: noise is in the images);
    `render_cameras` render through them, so perturbing a camera moves image and ground truth.
    `project()` gives ideal ground-truth pixels (lens distortion, no noise).
    """

    def __init__(self, spec: ScrewcellScene, arm: UR10Arm, cameras: dict[str, PinholeCamera], seed=None,
                 noise_std: float = 0.0, blur_sigma: float = 0.0, supersample: int | None = None,
                 source: str = "<spec>", camera_angle_deg: float | None = None):
        from .render import lathe, tray_mesh

        self.spec = spec
        self.source = source
        self.camera_angle_deg = spec.cameras.angle_deg if camera_angle_deg is None else float(camera_angle_deg)
        sd = spec.screwdriver
        m = spec.screw_model
        model = ScrewModel(m.engage_position_tolerance_mm, m.engage_angle_tolerance_deg, m.pitch_mm, m.drive_depth_mm)
        super().__init__(arm, cameras, screw_states(spec), spec.platform.top_z_mm, model, sd.band_from_tip_mm,
                         sd.spin_drive, sd.bit_speed_limit_deg_s, sd.bit_accel_deg_s2, seed)

        # The shadow map covers the whole arm (a partly covered arm paints clipped shadows), which
        # puts the light about 5 camera distances away.
        supersample = self.open_scene(spec.light.light(), spec.render, spec.render.shadows, 5.0,
                                      spec.cameras.distance_mm, supersample)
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
        self.open_render_cameras(seed, 0x5C2E11, blur_sigma, noise_std, supersample)

    # -- ground truth --------------------------------------------------------------------------------
    def ground_truth(self) -> dict:
        gt = super().ground_truth()
        gt["scene_file"] = self.source
        gt["camera_angle_deg"] = self.camera_angle_deg
        return gt

    # -- images --------------------------------------------------------------------------------------
    def scene_state(self) -> tuple:
        depths = tuple(s.depth_mm for s in self.screw_states.values())
        return (self.arm.joint_positions().tobytes(), self._bit_angle, depths)

    def pose_scene(self) -> None:
        """The arm's joints (and the bit) and each screw's head and shank at the world state."""
        q = self.arm.joint_positions()
        joints = dict(zip(UR10_JOINT_NAMES, q))
        if self.urdf.spinning_bit:
            joints[BIT_JOINT] = np.deg2rad(self._bit_angle)
        self.scene.set_joints("ur10", joints)
        for name, s in self.screw_states.items():
            rot = rotation_z_to(s.axis)
            self.scene.set_pose(f"{name}_head", s.head_mm, rot)
            self.scene.set_pose(f"{name}_shank", s.head_mm, rot)

    def segmentation(self, camera_name: str) -> np.ndarray:
        """Per-pixel pybullet body/link ids of the camera's current frame, as rendered before
        post-processing (the image's own pixels unless supersampling or lens distortion is on)."""
        self.render(camera_name)
        return self.render_cameras[camera_name].last_render.segmentation

    def body_mask(self, camera_name: str, body: str, links=None) -> np.ndarray:
        """Pixels of one scene body (`platform`, `screwN_head`, `screwN_shank`, `ur10` with
        optional URDF link names) in the camera's current frame (no supersampling)."""
        return self.scene.mask(self.segmentation(camera_name), body, links)

    def visibility_problems(self, margin_frac: float = VISIBILITY_MARGIN) -> list[str]:
        """Screws (head, shank) and tool points not inside both images (with a margin): [] when all is well."""
        must = {}
        for name, s in self.screw_states.items():
            must[f"{name}_head"] = s.head_mm
            must[f"{name}_shank"] = s.shank_mm
        must.update(self.tool_points())
        names = list(must)
        return [f"{cam}: {names[i]} not in view" for cam, i in in_view(self.cameras, np.array(list(must.values())),
                                                                          margin_frac)]


def _start_joints(spec: ScrewcellScene, arm_kw: dict, cams, rng, tool_length_mm: float) -> np.ndarray:
    """Seeded start joints: tip in the start region, axis near straight down, tool points in view,
    reachable from the home joints within the joint limits and away from singularities."""
    a = spec.arm
    home = np.deg2rad(np.asarray(a.home_joints_deg, dtype=float))
    probe = UR10Arm(home, tool_length_mm=tool_length_mm, joint_limits_deg=a.joint_limits_deg, **arm_kw)
    sr = spec.start_region
    heads = np.array([s.head_mm for s in screw_states(spec).values()])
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
        if in_view(cams, pts):
            continue
        r = np.concatenate([tip, angles_from_axis(axis)])
        if not reachable(probe, r, q_work):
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
    size = check_image_size(image_size)
    cams = camera_pair(spec.cameras, size, camera_angle_deg, k1, k2)
    angle = spec.cameras.angle_deg if camera_angle_deg is None else float(camera_angle_deg)
    states = screw_states(spec)
    pts = np.array([p for s in states.values() for p in (s.head_mm, s.shank_mm)])
    names = [f"{n}_{part}" for n in states for part in ("head", "shank")]
    missing = in_view(cams, pts)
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
                   if not reachable(arm, np.concatenate([s.head_mm, angles_from_axis(-s.axis)]), q0)]
    if unreachable:
        raise ValueError(f"{source}: screws {unreachable} cannot be reached with the tool aligned from the start "
                         "pose (inside the joint limits, away from singularities)")
    return RenderedScrewcellWorld(spec, arm, cams, seed=seed, noise_std=noise_std, blur_sigma=blur_sigma,
                                  supersample=supersample, source=source, camera_angle_deg=angle)


# -- the robot plugin --------------------------------------------------------------------------------


__all__ = ["RenderedScrewcellWorld", "screwcell_world", "camera_pair", "screw_image_positions", "rotation_z_to"]
