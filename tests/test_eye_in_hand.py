"""The 6-DoF eye-in-hand case (Corke §15.2.2): a robot that reports only increments, a goal
given in pixels, the per-point stop rule, and the shipped task converging under pixel noise."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from uibvs_bt.interfaces import DeadReckoning, IncrementalRobot, Robot
from uibvs_bt.registry import default_registry
from uibvs_bt.rig import build_rig, load_rig
from uibvs_bt.servo import ControllerConfig, Outcome, ServoController, point_features
from uibvs_bt.tree.source import InvalidFile
from uibvs_bt.tree.spec import load_task
from uibvs_experiments.eye_in_hand import run_once, summary_line
from uibvs_sim.models.free_camera import FreeCamera
from uibvs_sim.worlds.eye_in_hand import GOAL_PIXELS, eye_in_hand_world

ROOT = Path(__file__).resolve().parents[1]


def test_the_world_is_the_textbook_one_the_goal_pose_images_the_goal_pixels():
    world = eye_in_hand_world()
    world.robot.R_wc, world.robot.p_wc = np.eye(3), np.array([0.0, 0.0, -1.0])
    px = world.project("eye")
    assert np.allclose([px[n] for n in ("p1", "p2", "p3", "p4")], GOAL_PIXELS)


def test_a_free_camera_moves_in_its_own_frame_and_reports_only_increments():
    cam = FreeCamera(np.eye(3), [0, 0, 0], speed=[1.0] * 6)
    assert isinstance(cam, IncrementalRobot) and not isinstance(cam, Robot)
    cam.move_by([0.1, 0, 0, 0, 0, 0.5])
    for _ in range(49):
        cam.advance(0.01)
    assert not cam.is_settled()               # 0.5 rad at 1 rad/s: 50 steps of 0.01 s
    cam.advance(0.01)
    assert cam.is_settled()
    assert np.allclose(cam.moved(), [0.1, 0, 0, 0, 0, 0.5]) and np.allclose(cam.moved(), 0)


def test_dead_reckoning_gives_coordinates_from_the_start_and_absolute_targets():
    cam = FreeCamera(np.eye(3), [5, 5, 5], speed=[10.0] * 6)
    robot = DeadReckoning(cam)
    assert isinstance(robot, Robot)
    assert robot.coordinates().tolist() == [0.0] * 6           # where the run started
    robot.command([0.2, 0, 0, 0, 0, 0])
    cam.advance(1.0)
    robot.command([0.3, 0, 0, 0, 0, 0])                         # absolute: 0.1 more
    cam.advance(1.0)
    assert np.allclose(robot.coordinates(), [0.3, 0, 0, 0, 0, 0])
    assert np.allclose(cam.p_wc, [5.3, 5, 5])
    with pytest.raises(ValueError):
        robot.command([np.nan] * 6)


def test_the_rig_wraps_an_incremental_robot_so_leaves_see_the_robot_protocol():
    reg = default_registry()
    rig, _ = build_rig(load_rig(ROOT / "rigs" / "projective_eye_in_hand.yaml", reg), reg, seed=0)
    assert isinstance(rig.robot, DeadReckoning) and isinstance(rig.robot, Robot)
    assert rig.robot.coordinate_names == ("x", "y", "z", "rx", "ry", "rz")


def test_every_point_within_x_px_is_a_stop_rule_of_its_own():
    """Camera norm 2.0 px ≤ 3 px, but one point is 2 px off: with point_tolerance 1 px the servo
    has not converged."""
    config = ControllerConfig(max_step=np.ones(2), tolerance=3.0, settle_ticks=1, point_tolerance=1.0)
    goal = np.zeros(4)
    f = point_features([np.array([[2.0, 0.0], [0.0, 0.0]])], names=("eye",), points_per_camera=2)
    assert ServoController(config).step(f, goal, np.eye(4, 2)).outcome is Outcome.RUNNING
    loose = ControllerConfig(max_step=np.ones(2), tolerance=3.0, settle_ticks=1)
    assert ServoController(loose).step(f, goal, np.eye(4, 2)).outcome is Outcome.CONVERGED


def test_an_image_goal_naming_a_camera_the_rig_lacks_is_refused_before_anything_moves(tmp_path):
    task = tmp_path / "t.yaml"
    task.write_text((ROOT / "tasks" / "eye_in_hand.yaml").read_text().replace("{eye: [[", "{nose: [["))
    reg = default_registry()
    spec = load_rig(ROOT / "rigs" / "projective_eye_in_hand.yaml", reg)
    from uibvs_bt.runner import run_task
    with pytest.raises(InvalidFile, match="no camera 'nose'"):
        run_task(load_task(task, reg, spec.roles()), spec, reg, out=tmp_path, seed=0, progress=None)


@pytest.mark.parametrize("seed", [0, 3])
def test_the_shipped_task_converges_with_pixel_noise_near_the_straight_path(tmp_path, seed):
    """Seed 3 is the 0.3 px seed of seeds 0-19 whose camera strayed farthest (0.310 m)."""
    run = run_once(seed, 0.3, tmp_path)
    assert run.status == "succeeded", run.reason
    assert run.final_error_px < 1.5 and run.final_distance_m < 0.02
    assert run.path_deviation_m < 1.0
    assert run.steps_above_envelope == 0 and run.max_step_m <= 0.05 + 1e-9
    assert summary_line([run]).startswith("eye_in_hand: converged 1/1")


def test_the_servo_driver_drives_any_robot_given_what_moves_time_on():
    """The core's ServoLoop on the dead-reckoned free camera, stepped by the world's clock."""
    from uibvs_bt.servo import BroydenEstimator, ServoLoop
    from uibvs_experiments.driver import run_servo
    world = eye_in_hand_world(noise_px=0.0)
    robot = DeadReckoning(world.robot)

    def observe():
        px = world.project("eye")
        return point_features([np.array([px[n] for n in ("p1", "p2", "p3", "p4")])], names=("eye",),
                              points_per_camera=4)
    loop = ServoLoop(np.array(GOAL_PIXELS).ravel(), BroydenEstimator(),
                     ControllerConfig(max_step=np.full(6, 1 / 30), tolerance=1.0),
                     probe_steps=[0.05] * 3 + [0.02] * 3)
    with pytest.raises(TypeError, match="pass advance="):
        run_servo(robot, loop, observe)
    run = run_servo(robot, loop, observe, advance=world.advance, max_ticks=600)
    assert run.converged and np.linalg.norm(world.robot.p_wc - world.goal_position) < 0.01
