"""A camera that is itself the robot (eye-in-hand with an ideal arm): 6-DoF moves in its own frame.

It reports only increments, as a velocity-controlled robot does: it knows how far it moved in
its own frame since the last call (`moved()`), not where it is in any world frame. The pose is
the simulation's ground truth, not something the robot reports.
"""
from __future__ import annotations

import numpy as np

from .camera import check_rotation, rotation_about_axis

COORDINATE_NAMES = ("x", "y", "z", "rx", "ry", "rz")      # camera frame: x right, y down, z forward
COORDINATE_UNITS = ("m", "m", "m", "rad", "rad", "rad")


def small_rotation(rotvec: np.ndarray) -> np.ndarray:
    """Rotation matrix of a rotation vector (axis × angle, rad)."""
    angle = float(np.linalg.norm(rotvec))
    return np.eye(3) if angle < 1e-15 else rotation_about_axis(rotvec / angle, angle)


class FreeCamera:
    """Camera pose R_wc, p_wc (columns of R_wc are the camera axes in the world, metres).

    `move_by(delta)` asks for a move of `delta` = (translation, rotation vector) in the camera
    frame at the time of the command; it is executed at up to `speed` per axis (m/s, rad/s),
    preempting whatever was left of the previous one. `advance(dt)` integrates the motion."""

    coordinate_names = COORDINATE_NAMES
    coordinate_units = COORDINATE_UNITS

    def __init__(self, R_wc, p_wc, speed=(1.0, 1.0, 1.0, 1.0, 1.0, 1.0)):
        self.R_wc = check_rotation(R_wc, "R_wc").copy()
        self.p_wc = np.asarray(p_wc, dtype=float).reshape(3).copy()
        self.speed = np.broadcast_to(np.asarray(speed, dtype=float), (6,)).copy()
        if not np.all(np.isfinite(self.speed)) or np.any(self.speed <= 0):
            raise ValueError(f"speed: expected 6 finite values > 0, got {speed!r}")
        self._remaining = np.zeros(6)
        self._moved = np.zeros(6)

    def move_by(self, delta) -> None:
        d = np.asarray(delta, dtype=float)
        if d.shape != (6,) or not np.all(np.isfinite(d)):
            raise ValueError(f"delta: expected 6 finite values, got {delta!r}")
        self._remaining = d.copy()

    def moved(self) -> np.ndarray:
        """How far the camera moved in its own frame since the last call (sum of its steps)."""
        out, self._moved = self._moved, np.zeros(6)
        return out

    def stop(self) -> None:
        self._remaining = np.zeros(6)

    def is_settled(self) -> bool:
        return not np.any(self._remaining)

    def speed_limits(self) -> np.ndarray:
        return self.speed.copy()

    def advance(self, dt_s: float) -> None:
        """Move for dt_s seconds: the remaining increment shrinks by at most speed·dt per axis, in
        the same proportion on every axis, so the camera travels along the commanded direction."""
        dt = float(dt_s)
        if not np.isfinite(dt) or dt < 0:
            raise ValueError(f"dt_s: must be finite and >= 0, got {dt_s!r}")
        if not np.any(self._remaining):
            return
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = np.abs(self._remaining) / (self.speed * dt) if dt > 0 else np.full(6, np.inf)
        worst = float(np.max(ratio))
        step = self._remaining if worst <= 1.0 else self._remaining / worst
        self.p_wc = self.p_wc + self.R_wc @ step[:3]
        self.R_wc = self.R_wc @ small_rotation(step[3:])
        self._remaining = np.zeros(6) if worst <= 1.0 else self._remaining - step
        self._moved = self._moved + step
