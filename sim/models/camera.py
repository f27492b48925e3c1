"""Numpy pinhole camera with radial distortion and pixel noise, for the projective simulation.

Everything is in millimetres (world) and pixels (image). The camera knows the ground truth, so
servo accuracy can be measured against it rather than guessed.
"""
from __future__ import annotations

from typing import Sequence

import numpy as np

_FRONT_EPS = 1e-9  # mm; points at or behind this depth are "behind the camera"


def _vector(value, name: str, size: int) -> np.ndarray:
    """Finite float vector of a given size, or ValueError naming the argument."""
    arr = np.asarray(value, dtype=float)
    if arr.shape != (size,):
        raise ValueError(f"{name}: expected shape ({size},), got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name}: must be finite, got {arr}")
    return arr


def _positive(value, name: str) -> float:
    try:
        val = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name}: expected a number, got {value!r}") from None
    if not np.isfinite(val) or val <= 0:
        raise ValueError(f"{name}: must be finite and > 0, got {value!r}")
    return val


def _finite(value, name: str) -> float:
    try:
        val = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name}: expected a number, got {value!r}") from None
    if not np.isfinite(val):
        raise ValueError(f"{name}: must be finite, got {value!r}")
    return val


def check_rotation(R, name: str) -> np.ndarray:
    """A proper rotation matrix (orthonormal, det +1) or ValueError naming the argument."""
    R = np.asarray(R, dtype=float)
    if R.shape != (3, 3):
        raise ValueError(f"{name}: expected shape (3, 3), got {R.shape}")
    if not np.all(np.isfinite(R)):
        raise ValueError(f"{name}: must be finite")
    if not np.allclose(R @ R.T, np.eye(3), atol=1e-6):
        raise ValueError(f"{name}: must be orthonormal (R @ R.T == I)")
    if np.linalg.det(R) < 0:
        raise ValueError(f"{name}: must have det +1 (a rotation, not a reflection)")
    return R


def rotation_about_axis(axis, angle_rad: float) -> np.ndarray:
    """Rodrigues rotation matrix for a right-handed rotation of angle_rad about axis."""
    axis = np.asarray(axis, dtype=float)
    norm = np.linalg.norm(axis)
    if axis.shape != (3,) or not np.isfinite(norm) or norm < 1e-12:
        raise ValueError(f"axis: expected a finite non-zero 3-vector, got {axis}")
    k = axis / norm
    K = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    return np.eye(3) + np.sin(angle_rad) * K + (1.0 - np.cos(angle_rad)) * (K @ K)


class PinholeCamera:
    """Pinhole camera: X_c = R_cw @ X_w + t_cw, looking along +z_c, u right (x_c), v down (y_c).

    Intrinsics fx, fy, cx, cy and image size in pixels; k1, k2 radial distortion on normalised
    coordinates; noise_px Gaussian pixel noise std from a seeded generator so runs repeat.
    """

    def __init__(self, name: str, fx: float, fy: float, cx: float, cy: float, width: int, height: int,
                 R_cw, t_cw, k1: float = 0.0, k2: float = 0.0, noise_px: float = 0.0, seed=None):
        if not isinstance(name, str) or not name:
            raise ValueError(f"name: expected a non-empty string, got {name!r}")
        self.name = name
        self.fx = _positive(fx, "fx")
        self.fy = _positive(fy, "fy")
        self.cx = _finite(cx, "cx")
        self.cy = _finite(cy, "cy")
        for arg, val in (("width", width), ("height", height)):
            try:
                ok = not isinstance(val, bool) and float(val).is_integer() and val > 0
            except (TypeError, ValueError, OverflowError):
                ok = False
            if not ok:
                raise ValueError(f"{arg}: expected a positive integer number of pixels, got {val!r}")
        self.width = int(width)
        self.height = int(height)
        self.R_cw = check_rotation(R_cw, "R_cw").copy()
        self.t_cw = _vector(t_cw, "t_cw", 3).copy()
        self.k1 = _finite(k1, "k1")
        self.k2 = _finite(k2, "k2")
        noise = _finite(noise_px, "noise_px")
        if noise < 0:
            raise ValueError(f"noise_px: must be >= 0, got {noise_px!r}")
        self.noise_px = noise
        self.seed = seed
        self._rng = np.random.default_rng(seed)

    @classmethod
    def look_at(cls, name: str, eye, target, up=(0.0, 0.0, 1.0), fx: float = 500.0, fy: float | None = None,
                width: int = 640, height: int = 480, **kw) -> "PinholeCamera":
        """Camera at eye (mm) looking at target (mm), image 'up' as close to `up` as possible.

        cx, cy default to the image centre; other keywords go to the constructor.
        """
        eye = _vector(eye, "eye", 3)
        target = _vector(target, "target", 3)
        up = _vector(up, "up", 3)
        forward = target - eye
        dist = np.linalg.norm(forward)
        if dist < 1e-9:
            raise ValueError("target: must differ from eye")
        z_c = forward / dist
        right = np.cross(z_c, up)
        if np.linalg.norm(right) < 1e-9 * max(1.0, np.linalg.norm(up)):
            raise ValueError("up: must not be parallel to the viewing direction (target - eye)")
        x_c = right / np.linalg.norm(right)
        y_c = np.cross(z_c, x_c)  # image down
        R_cw = np.vstack([x_c, y_c, z_c])
        t_cw = -R_cw @ eye
        kw.setdefault("cx", width / 2.0)
        kw.setdefault("cy", height / 2.0)
        return cls(name, fx=fx, fy=fx if fy is None else fy, width=width, height=height,
                   R_cw=R_cw, t_cw=t_cw, **kw)

    # -- geometry ------------------------------------------------------------------------------
    @property
    def K(self) -> np.ndarray:
        """3x3 intrinsic matrix (pixels)."""
        return np.array([[self.fx, 0.0, self.cx], [0.0, self.fy, self.cy], [0.0, 0.0, 1.0]])

    @property
    def center_w(self) -> np.ndarray:
        """Camera centre in world coordinates (mm)."""
        return -self.R_cw.T @ self.t_cw

    @property
    def optical_axis_w(self) -> np.ndarray:
        """Unit viewing direction (+z_c) in world coordinates."""
        return self.R_cw[2].copy()

    def to_camera(self, points_w) -> np.ndarray:
        """World points (3,) or (N,3) in camera coordinates (mm), same shape."""
        pts = np.asarray(points_w, dtype=float)
        if pts.shape[-1:] != (3,) or pts.ndim not in (1, 2):
            raise ValueError(f"points_w: expected shape (3,) or (N, 3), got {pts.shape}")
        return pts @ self.R_cw.T + self.t_cw

    def depth(self, point_w) -> np.ndarray | float:
        """Depth z_c (mm) of a point (3,) -> float, or of points (N,3) -> (N,)."""
        z = self.to_camera(point_w)[..., 2]
        return float(z) if np.ndim(z) == 0 else z

    # -- projection ----------------------------------------------------------------------------
    def _project(self, points_w, noisy: bool):
        pts = np.asarray(points_w, dtype=float)
        single = pts.ndim == 1
        X = np.atleast_2d(self.to_camera(pts))
        z = X[:, 2]
        front = z > _FRONT_EPS
        with np.errstate(divide="ignore", invalid="ignore"):
            x = np.where(front, X[:, 0] / np.where(front, z, 1.0), np.nan)
            y = np.where(front, X[:, 1] / np.where(front, z, 1.0), np.nan)
        r2 = x * x + y * y
        radial = 1.0 + self.k1 * r2 + self.k2 * r2 * r2
        u = self.fx * x * radial + self.cx
        v = self.fy * y * radial + self.cy
        pixels = np.column_stack([u, v])
        # Visibility is ground truth (is the point in the field of view), decided before noise.
        visible = front & (u >= 0) & (u < self.width) & (v >= 0) & (v < self.height)
        if noisy and self.noise_px > 0:
            # Draw for every point, visible or not, so the random stream does not depend on geometry.
            pixels = pixels + self._rng.normal(0.0, self.noise_px, size=pixels.shape)
        if single:
            return pixels[0], bool(visible[0])
        return pixels, visible

    def project(self, points_w):
        """Pixels (with distortion and noise) and visibility of world points (mm).

        (N,3) -> ((N,2) pixels, (N,) bool); a single (3,) point -> ((2,) pixels, bool).
        Points behind the camera get NaN pixels and visible False.
        """
        return self._project(points_w, noisy=True)

    def project_ideal(self, points_w):
        """As project(), without pixel noise (distortion still applied)."""
        return self._project(points_w, noisy=False)

    def image_angle(self, p_from_w, p_to_w) -> float:
        """Image angle atan2(dv, du) in radians of the projected segment from->to (no noise).

        NaN when either point is behind the camera.
        """
        a, _ = self.project_ideal(_vector(p_from_w, "p_from_w", 3))
        b, _ = self.project_ideal(_vector(p_to_w, "p_to_w", 3))
        d = b - a
        return float(np.arctan2(d[1], d[0]))

    # -- disturbances --------------------------------------------------------------------------
    def perturb(self, rotation_deg: float, axis_cam=(0.0, 1.0, 0.0), translation_w=(0.0, 0.0, 0.0)) -> None:
        """Bump the camera: rotate it about its own centre (axis in camera frame) and shift the centre (mm).

        Models a camera knocked mid-servo; mutates this camera.
        """
        angle = np.deg2rad(_finite(rotation_deg, "rotation_deg"))
        axis = _vector(axis_cam, "axis_cam", 3)
        if np.linalg.norm(axis) < 1e-12:
            raise ValueError("axis_cam: must be non-zero")
        shift = _vector(translation_w, "translation_w", 3)
        center = self.center_w + shift
        # Camera body rotates by Rot expressed in its own frame: R_wc' = R_wc @ Rot.
        rot = rotation_about_axis(axis, angle)
        R_cw = rot.T @ self.R_cw
        # Re-orthonormalise against drift after many bumps.
        u, _, vt = np.linalg.svd(R_cw)
        self.R_cw = u @ vt
        self.t_cw = -self.R_cw @ center

    def __repr__(self) -> str:
        c = np.round(self.center_w, 3)
        return (f"PinholeCamera({self.name!r}, fx={self.fx:g}, fy={self.fy:g}, {self.width}x{self.height}, "
                f"center_w={c.tolist()})")


def angle_between_optical_axes_deg(cam_a: PinholeCamera, cam_b: PinholeCamera) -> float:
    """Angle (deg) between two cameras' viewing directions; small angles make depth ill-conditioned."""
    c = float(np.clip(np.dot(cam_a.optical_axis_w, cam_b.optical_axis_w), -1.0, 1.0))
    return float(np.degrees(np.arccos(c)))


__all__: Sequence[str] = ["PinholeCamera", "angle_between_optical_axes_deg", "rotation_about_axis",
                          "check_rotation"]
