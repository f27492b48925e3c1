"""The textbook 6-DoF eye-in-hand IBVS problem as a projective world.

Corke, *Robotics, Vision and Control* (3rd ed.), §15.2.2: four points at the corners of a 0.5 m
square in the plane z = 0; a camera with K = [[800, 0, 500], [0, 800, 500], [0, 0, 1]] (1000 ×
1000 px) starts at Trans(1, 1, −3)·Rz(0.6) and should end 1 m in front of the square, looking
at it square-on, where the corners image at (300, 300), (300, 700), (700, 700), (700, 300).
The camera is the robot (`FreeCamera`): it moves in its own frame and reports only increments.
Units are metres and radians.
"""
from __future__ import annotations

import numpy as np

from ..models.camera import PinholeCamera, rotation_about_axis
from ..models.free_camera import FreeCamera
from .projective import ProjectiveWorld

SQUARE_SIDE_M = 0.5
FOCAL_PX = 800.0
IMAGE_PX = 1000
GOAL_PIXELS = ((300.0, 300.0), (300.0, 700.0), (700.0, 700.0), (700.0, 300.0))
START_POSITION_M = (1.0, 1.0, -3.0)
START_ROLL_RAD = 0.6
GOAL_POSITION_M = (0.0, 0.0, -1.0)
POINT_NAMES = ("p1", "p2", "p3", "p4")


def square_corners(side_m: float = SQUARE_SIDE_M) -> dict[str, np.ndarray]:
    """The target's corners, in the order of `GOAL_PIXELS`."""
    h = side_m / 2
    return dict(zip(POINT_NAMES, (np.array(p) for p in ((-h, -h, 0.0), (-h, h, 0.0), (h, h, 0.0), (h, -h, 0.0)))))


class EyeInHandWorld(ProjectiveWorld):
    """Static target points seen by the camera that the robot carries (here: is)."""

    def __init__(self, camera_robot: FreeCamera, eye: PinholeCamera, points, seed=None):
        super().__init__(camera_robot, {eye.name: eye}, points, seed)
        self.eye_name = eye.name
        self.start_position = camera_robot.p_wc.copy()
        self.goal_position = np.array(GOAL_POSITION_M)
        self.path: list[np.ndarray] = [self.start_position.copy()]   # camera centre after each frame

    def tool_points(self) -> dict[str, np.ndarray]:
        return {}                          # nothing in view moves with the robot

    def _place_eye(self) -> None:
        cam, robot = self.cameras[self.eye_name], self.robot
        cam.R_cw = robot.R_wc.T.copy()
        cam.t_cw = -cam.R_cw @ robot.p_wc

    def advance(self, dt_s: float) -> None:
        super().advance(dt_s)
        self.path.append(self.robot.p_wc.copy())

    def project(self, camera_name: str) -> dict[str, np.ndarray]:
        self._place_eye()
        return super().project(camera_name)

    def path_deviation_m(self) -> float:
        """Farthest the camera centre has been from the straight start → goal segment."""
        a, b = self.start_position, self.goal_position
        d = b - a
        worst = 0.0
        for p in self.path:
            s = np.clip((p - a) @ d / (d @ d), 0.0, 1.0)
            worst = max(worst, float(np.linalg.norm(p - (a + s * d))))
        return worst

    def ground_truth(self) -> dict:
        robot = self.robot
        return {"points": {k: {"world_m": v.tolist()} for k, v in self.points.items()},
                "camera": {"start_m": self.start_position.tolist(), "goal_m": self.goal_position.tolist(),
                           "now_m": robot.p_wc.tolist(), "R_wc": robot.R_wc.tolist()},
                "goal_pixels": [list(p) for p in GOAL_PIXELS]}


def eye_in_hand_world(seed: int = 0, noise_px: float = 0.0, speed_m_s: float = 1.0,
                      speed_rad_s: float = 1.0) -> EyeInHandWorld:
    """Corke's §15.2.2 set-up; `seed` seeds the pixel noise only (the geometry is the textbook's)."""
    # Trans(1, 1, -3)·Rz(0.6): the camera looks along world +z at the square, rolled by 0.6 rad.
    R_wc = rotation_about_axis([0.0, 0.0, 1.0], START_ROLL_RAD)
    robot = FreeCamera(R_wc, START_POSITION_M, speed=[speed_m_s] * 3 + [speed_rad_s] * 3)
    eye = PinholeCamera("eye", fx=FOCAL_PX, fy=FOCAL_PX, cx=IMAGE_PX / 2, cy=IMAGE_PX / 2, width=IMAGE_PX,
                        height=IMAGE_PX, R_cw=R_wc.T, t_cw=-R_wc.T @ np.array(START_POSITION_M),
                        noise_px=noise_px, seed=seed)
    return EyeInHandWorld(robot, eye, square_corners(), seed)
