"""Ready-made projective servo recipes measured against ground truth.

Shared by the tests and `benchmarks/`: a point servo on the micro stage, and the UR10's
orientation and position servos, each wired from the servo core to the projective simulation
the way a behavior-tree leaf will wire it to a rig.
"""
from __future__ import annotations

import numpy as np

from uibvs_bt.servo import (BroydenEstimator, ControllerConfig, ServoLoop, make_estimator, max_step_from_speed,
                            orientation_features, point_features)

from .driver import run_servo
from uibvs_sim.worlds.projective import stage_setup

DT = 1 / 30                     # one camera frame
STAGE_SPEED = 8000.0            # counts/s = 4 mm/s, the fastest speed of the paper's Table I


def detect_goal(cameras, point_w, frames=10):
    """Goal pixels per camera, averaged over `frames` noisy frames as a static detector would."""
    pts = np.atleast_2d(point_w)
    return np.concatenate([np.mean([c.project(pts)[0][0] for _ in range(frames)], axis=0)
                           for c in cameras])


def tip_observer(cameras, tip_fn):
    names = [c.name for c in cameras]
    return lambda: point_features([c.project(np.atleast_2d(tip_fn()))[0][0] for c in cameras],
                                  names=names)


def stage_point_servo(seed, noise_px, estimator: str = "broyden"):
    s = stage_setup(seed=seed, noise_px=noise_px)
    stage = s.stage
    stage.max_speed_counts_s = np.full(3, STAGE_SPEED)
    goal = detect_goal(s.cameras, s.goal_w)
    cfg = ControllerConfig(max_step=max_step_from_speed(stage.speed_limits(), DT),
                           tolerance=0.1 if noise_px == 0 else 0.5, gain=0.5,
                           settle_ticks=3 if noise_px == 0 else 6)
    loop = ServoLoop(goal, make_estimator(estimator, min_feature_step=max(1.0, 5 * noise_px)), cfg,
                     probe_steps=400.0, min_feature_change=2.0)
    run = run_servo(stage, loop, tip_observer(s.cameras, stage.tip_world), DT)
    tip, goal_w = stage.tip_world(), s.goal_w
    px = [float(np.linalg.norm(c.project_ideal(tip[None])[0][0] - c.project_ideal(goal_w[None])[0][0]))
          for c in s.cameras]
    # the 3D length that 0.5 px spans at the target's depth (smallest over the two cameras)
    span_mm = min(0.5 * c.depth(goal_w) / c.fx for c in s.cameras)
    return run, max(px), float(np.linalg.norm(tip - goal_w)), span_mm


def angle_deg(a, b):
    return float(np.degrees(np.arccos(np.clip(a @ b / np.linalg.norm(a) / np.linalg.norm(b), -1, 1))))


def orientation_servo(s, form):
    arm, cams = s.arm, s.cameras
    gp = s.goal_points()                     # tip and a point up the goal axis
    goal_angles = [[c.image_angle(gp[1], gp[0])] for c in cams]

    def observe():
        tp = s.tool_points()
        return orientation_features([[c.image_angle(tp[1], tp[0])] for c in cams], goal_angles,
                                    form=form)
    tol_rad = np.radians(0.05)
    tol = tol_rad if form == "signed" else 1 - np.cos(tol_rad)
    cfg = ControllerConfig(max_step=max_step_from_speed(arm.speed_limits()[3:], DT),
                           tolerance=tol, gain=0.5)
    loop = ServoLoop(np.zeros(2), BroydenEstimator(), cfg, probe_steps=1.0,
                     min_feature_change=1e-3 if form == "signed" else 1e-7)
    return run_servo(arm, loop, observe, DT, axes=[3, 4])


def position_servo(s, on_tick=None, goal_fn=None):
    arm, cams = s.arm, s.cameras
    goal = detect_goal(cams, s.goal_tip_w, frames=1)
    cfg = ControllerConfig(max_step=max_step_from_speed(arm.speed_limits()[:3], DT),
                           tolerance=0.1, gain=0.5)
    loop = ServoLoop(goal, BroydenEstimator(min_feature_step=0.5), cfg, probe_steps=5.0,
                     min_feature_change=1.0)
    tick_hook = (lambda n: on_tick(n, loop)) if on_tick else None
    return run_servo(arm, loop, tip_observer(cams, arm.tip_world), DT, axes=[0, 1, 2],
                     on_tick=tick_hook)
