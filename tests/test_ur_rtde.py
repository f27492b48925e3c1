"""The `ur_rtde` robot backend at its API boundary, against the test double of the ur_rtde library
(tests/ur_rtde_double.py; the real ur-rtde need not be installed). Time is a fake clock: nothing
sleeps, and a controller "tick" is `clock.advance(1/30)`."""
from __future__ import annotations

import math
import subprocess
import sys

from types import SimpleNamespace

import numpy as np
import pytest
from py_trees.common import Status
from pydantic import ValidationError
from scipy.spatial.transform import Rotation

from uibvs_bt.interfaces import Robot, RobotFault, Spinner
from uibvs_bt.registry import Registry
from uibvs_bt.rig import validate_rig
from uibvs_bt.safety import Envelope, EnvelopeRefusal, EnvelopeSpec, guard_robot
from uibvs_bt.tree.leaves import TurnScrew
from uibvs_bt.tree.source import InvalidFile
from uibvs_plugins.robots.ur_rtde import URRtde
from uibvs_sim.models.ur10 import angles_from_axis, axis_from_angles
from ur_rtde_double import FakeClock, URControllerDouble

HOST = "10.0.0.2"
TICK = 1 / 30


@pytest.fixture
def clock():
    return FakeClock()


@pytest.fixture
def ctrl(clock, monkeypatch):
    c = URControllerDouble(clock, host=HOST)
    c.install(monkeypatch)
    return c


def make(clock, **params) -> URRtde:
    return URRtde({"host": HOST, **params}, clock=clock)


def run(robot, clock, ticks: int, until=None) -> list[np.ndarray]:
    """Tick the fake clock, reading the coordinates as the runner does each tick."""
    out = []
    for _ in range(ticks):
        clock.advance(TICK)
        out.append(robot.coordinates())
        if until is not None and until():
            break
    return out


def pose_with_axis(position_m, alpha, beta, spin_deg=0.0) -> list[float]:
    """A UR pose whose TCP z axis is the sim's tool axis for (alpha, beta), turned spin_deg about it."""
    a = axis_from_angles(alpha, beta)
    down = Rotation.from_rotvec([math.pi, 0, 0])                     # TCP z along -z
    cross = np.cross([0, 0, -1], a)
    tilt = Rotation.from_rotvec(cross / np.linalg.norm(cross) * math.acos(np.clip(-a[2], -1, 1))
                                if np.linalg.norm(cross) > 1e-12 else [0, 0, 0])
    rot = Rotation.from_rotvec(a * math.radians(spin_deg)) * tilt * down
    return [*position_m, *rot.as_rotvec()]


# -- coordinates ----------------------------------------------------------------------------------
def test_a_tool_pointing_straight_down_is_alpha_beta_zero_in_mm(ctrl, clock):
    robot = make(clock)
    assert isinstance(robot, Robot) and isinstance(robot, Spinner)
    assert robot.coordinate_names == ("x", "y", "z", "alpha", "beta")
    assert robot.coordinate_units == ("mm", "mm", "mm", "deg", "deg")
    np.testing.assert_allclose(robot.coordinates(), [600.0, 100.0, 300.0, 0.0, 0.0], atol=1e-9)


@pytest.mark.parametrize("alpha, beta, spin", [(10.0, 0.0, 0.0), (0.0, -15.0, 40.0), (25.0, 30.0, -120.0),
                                               (-40.0, 12.0, 200.0)])
def test_alpha_beta_mean_what_they_mean_in_the_simulated_ur10(ctrl, clock, alpha, beta, spin):
    ctrl.pos = np.array([0.5, -0.2, 0.25])
    ctrl.rot = Rotation.from_rotvec(pose_with_axis([0, 0, 0], alpha, beta, spin)[3:])
    r = make(clock).coordinates()
    np.testing.assert_allclose(r[:3], [500.0, -200.0, 250.0], atol=1e-9)
    np.testing.assert_allclose(r[3:], [alpha, beta], atol=1e-9)                    # spin does not matter
    np.testing.assert_allclose(r[3:], angles_from_axis(ctrl.tool_axis()), atol=1e-9)


def test_base_axes_rename_the_base_frame(ctrl, clock):
    """World = base turned 180° about z: x and y change sign, and so does a tilt's alpha and beta."""
    ctrl.rot = Rotation.from_rotvec(pose_with_axis([0, 0, 0], 10.0, 5.0)[3:])
    r = make(clock, base_axes=["-x", "-y", "z"]).coordinates()
    np.testing.assert_allclose(r, [-600.0, -100.0, 300.0, -10.0, -5.0], atol=1e-6)


def test_a_commanded_target_is_reached_with_the_coordinates_round_tripping(ctrl, clock):
    robot = make(clock)
    target = np.array([612.0, 95.0, 290.0, 3.0, -2.0])
    robot.command(target)
    run(robot, clock, 120, until=robot.is_settled)
    assert robot.is_settled()
    np.testing.assert_allclose(robot.coordinates(), target, atol=1e-6)
    pose = ctrl.sent("servoL")[-1][0]                       # what reached the controller, m + rotvec
    np.testing.assert_allclose(pose[:3], target[:3] / 1000.0, atol=1e-9)
    np.testing.assert_allclose(angles_from_axis(Rotation.from_rotvec(pose[3:]).as_matrix()[:, 2]), target[3:],
                               atol=1e-6)


# -- motion ---------------------------------------------------------------------------------------
def test_a_command_moves_towards_the_target_within_the_speed_limit_every_step(ctrl, clock):
    robot = make(clock, speed_mm_s=20.0, speed_deg_s=5.0)
    start = robot.coordinates()
    target = start + [40.0, -10.0, 5.0, 4.0, 0.0]
    robot.command(target)
    path = [start] + run(robot, clock, 150, until=robot.is_settled)
    steps = np.abs(np.diff(np.array(path), axis=0))
    limit = np.array([20.0, 20.0, 20.0, 5.0, 5.0]) * TICK
    assert np.all(steps <= limit * (1 + 1e-9)), steps.max(axis=0)
    error = np.abs(np.array(path) - target)
    assert np.all(np.diff(error, axis=0) <= 1e-9)                  # never away from the target
    assert robot.is_settled() and len(path) < 100                   # 40 mm at 20 mm/s: ~2.2 s with ramps
    sent = np.array([args[0][:3] for args in ctrl.sent("servoL")]) * 1000.0
    assert np.all(np.abs(np.diff(sent, axis=0)) <= 20.0 * TICK * (1 + 1e-9))
    assert all(args[3] <= 0.1 for args in ctrl.sent("servoL"))       # each step's time, <= max_step_s


def test_a_late_loop_holds_the_arm_at_the_last_bounded_step(ctrl, clock):
    """servoL's reason for being the default: when the calls stop, so does the arm."""
    robot = make(clock)
    robot.command(robot.coordinates() + [100.0, 0, 0, 0, 0])
    run(robot, clock, 30)
    before = robot.coordinates()[0]
    clock.advance(2.0)                                    # nobody calls for 2 s
    held = ctrl.pose()[0] * 1000.0
    assert 0 < held - before <= 20.0 * TICK + 1e-9        # at most the step already sent, then still
    clock.advance(1.0)
    assert ctrl.pose()[0] * 1000.0 == held
    after = robot.coordinates()[0]                        # it starts again from rest, as after a stop
    run(robot, clock, 1)
    assert 0 < robot.coordinates()[0] - after <= 100.0 * 0.1 * 0.1 + 1e-9     # accel × max_step_s × max_step_s


def test_stop_stops_and_the_arm_settles_where_it_stopped(ctrl, clock):
    robot = make(clock)
    robot.command(robot.coordinates() + [50.0, 0, 0, 0, 0])
    run(robot, clock, 20)
    assert not robot.is_settled()
    servo_calls = ctrl.count("servoL")
    robot.stop()
    assert ctrl.sent("servoStop") == [(1.0,)]             # stop_decel_mm_s2 = 1000 → 1 m/s²
    where = robot.coordinates()
    run(robot, clock, 10)
    np.testing.assert_allclose(robot.coordinates(), where, atol=1e-12)
    assert ctrl.count("servoL") == servo_calls            # nothing streamed after the stop
    assert robot.is_settled()


def test_spin_turns_the_wrist_about_the_tool_axis(ctrl, clock):
    robot = make(clock, spin_speed_deg_s=90.0, spin_accel_deg_s2=180.0)
    start = robot.coordinates()
    robot.spin(90.0)
    angles = []
    for _ in range(60):
        run(robot, clock, 1)
        angles.append(robot.spin_angle_deg())
    assert np.all(np.diff(angles) > 0) and robot.spin_refusal() == ""
    assert 130.0 < angles[-1] < 158.0                      # 2 s at 90 deg/s less the 0.5 s ramp
    assert math.isclose(angles[-1], math.degrees(ctrl.q[5]), rel_tol=1e-9)       # wrist 3 started at 0
    np.testing.assert_allclose(robot.coordinates(), start, atol=1e-6)         # the axis stays put
    assert not robot.is_settled()
    robot.spin(0.0)
    run(robot, clock, 30)
    assert robot.is_settled()


def test_the_turn_screw_leaf_drives_it_through_the_envelope(ctrl, clock):
    robot = make(clock)
    spec = EnvelopeSpec(workspace={a: [-1000, 1000] for a in robot.coordinate_names},
                        max_step={a: 1 for a in robot.coordinate_names})
    guarded = guard_robot(robot, Envelope.resolve(spec, robot.coordinate_names, TICK), TICK)
    leaf = TurnScrew("turn screw", TurnScrew.Params(angle_deg=180.0, rate_deg_s=90.0), SimpleNamespace(robot=guarded))
    for _ in range(120):
        leaf.tick_once()
        if leaf.status == Status.SUCCESS:
            break
        run(robot, clock, 1)
    assert leaf.status == Status.SUCCESS, leaf.feedback_message
    assert 180.0 <= robot.spin_angle_deg() < 186.0          # stopped within a tick of the goal
    run(robot, clock, 30)                                   # spin(0) runs down at spin_accel_deg_s2:
    assert robot.is_settled() and robot.spin_angle_deg() < 180.0 + 90.0 ** 2 / (2 * 180.0) + 3.0 + 1.0


def test_spinning_is_refused_next_to_the_wrist_limit(ctrl, clock):
    ctrl.q[5] = math.radians(357.0)
    robot = make(clock)
    robot.spin(45.0)
    assert "wrist 3 is at 357°" in robot.spin_refusal()
    robot.spin(-45.0)
    assert robot.spin_refusal() == ""


# -- faults ---------------------------------------------------------------------------------------
def test_a_protective_stop_mid_servo_is_a_robot_fault_and_later_commands_are_refused(ctrl, clock):
    robot = make(clock)
    target = robot.coordinates() + [50.0, 0, 0, 0, 0]
    robot.command(target)
    run(robot, clock, 10)
    ctrl.protective_stop()
    clock.advance(TICK)
    with pytest.raises(RobotFault, match=rf"UR at {HOST}: PROTECTIVE_STOP \(safety mode 3\)"):
        robot.coordinates()
    accepted = ctrl.count("servoL")
    for call in (lambda: robot.command(target), robot.coordinates, robot.is_settled, lambda: robot.spin(10)):
        with pytest.raises(RobotFault, match="PROTECTIVE_STOP"):
            call()
    assert ctrl.count("servoL") == accepted               # refused before it reached the controller
    assert ctrl.count("servoStop") == 1                   # stopped once, where it could be; not retried
    robot.stop()                                          # the run's stop: the arm is halted already


def test_an_emergency_stop_names_the_controllers_reason(ctrl, clock):
    robot = make(clock)
    robot.command(robot.coordinates() + [5.0, 0, 0, 0, 0])
    ctrl.emergency_stop()
    clock.advance(TICK)
    with pytest.raises(RobotFault, match=rf"UR at {HOST}: ROBOT_EMERGENCY_STOP \(safety mode 7\)"):
        robot.coordinates()


def test_a_control_script_that_stopped_running_is_a_robot_fault(ctrl, clock):
    robot = make(clock)
    ctrl.stop_program()
    target = np.array([600.0, 100.0, 300.0, 0.0, 0.0])
    with pytest.raises(RobotFault, match=rf"UR at {HOST}: the control script is not running .*robot mode RUNNING"):
        robot.command(target)
    with pytest.raises(RobotFault, match="not running"):
        robot.command(target)


def test_a_command_the_controller_refuses_without_a_reason_is_a_robot_fault(ctrl, clock, monkeypatch):
    robot = make(clock)
    monkeypatch.setattr(ctrl, "accepts_motion", lambda: False)
    with pytest.raises(RobotFault, match=r"servoL was refused \(returned False\)"):
        robot.command(np.array([601.0, 100.0, 300.0, 0.0, 0.0]))


def test_a_lost_connection_is_a_robot_fault_and_the_stop_says_it_could_not_be_sent(ctrl, clock):
    robot = make(clock)
    robot.command(robot.coordinates() + [50.0, 0, 0, 0, 0])
    run(robot, clock, 5)
    ctrl.drop_connection()
    clock.advance(TICK)
    with pytest.raises(RobotFault, match=rf"UR at {HOST}: connection lost"):
        robot.coordinates()
    with pytest.raises(RobotFault, match=rf"UR at {HOST}: the stop could not be sent \(connection lost\)"):
        robot.stop()
    assert ctrl.count("reconnect") == 0                   # never retried


def test_a_robot_state_that_stopped_updating_is_a_lost_connection(ctrl, clock):
    robot = make(clock, state_timeout_s=0.5)
    robot.command(robot.coordinates() + [50.0, 0, 0, 0, 0])
    ctrl.freeze_state()
    run(robot, clock, 14)                                  # 0.47 s: still within the timeout
    with pytest.raises(RobotFault, match=rf"UR at {HOST}: no new robot state for 0\.5\d s"):
        run(robot, clock, 3)


def test_a_library_exception_becomes_a_robot_fault(ctrl, clock, monkeypatch):
    robot = make(clock)
    monkeypatch.setattr(ctrl, "accepts_motion", lambda: (_ for _ in ()).throw(RuntimeError("socket closed")))
    clock.advance(TICK)
    with pytest.raises(RobotFault, match=r"servoL failed: RuntimeError: socket closed"):
        robot.command(np.array([601.0, 100.0, 300.0, 0.0, 0.0]))


def test_an_unreachable_host_fails_the_build_with_a_hint(ctrl, clock):
    ctrl.reachable = False
    with pytest.raises(RobotFault, match=r"could not connect over RTDE .*remote control"):
        make(clock)


# -- the other servo mode -------------------------------------------------------------------------
def test_speedl_mode_moves_within_the_speed_limit_and_its_watchdog_stops_a_silent_loop(ctrl, clock):
    robot = make(clock, mode="speedL", watchdog_min_hz=10.0)
    assert ctrl.sent("setWatchdog") == [(10.0,)]
    start = robot.coordinates()
    target = start + [20.0, 0, 0, 0, 0]
    robot.command(target)
    path = [start] + run(robot, clock, 150, until=robot.is_settled)
    assert robot.is_settled()
    np.testing.assert_allclose(robot.coordinates(), target, atol=0.2)
    assert np.all(np.abs(np.diff(np.array(path)[:, 0])) <= 20.0 * TICK * (1 + 1e-9))
    assert all(np.all(np.abs(args[0][:3]) <= 0.02 + 1e-12) for args in ctrl.sent("speedL"))
    robot.command(target + [30.0, 0, 0, 0, 0])
    run(robot, clock, 10)
    clock.advance(1.0)                                     # the loop falls silent mid-move
    with pytest.raises(RobotFault, match="control script is not running"):
        robot.coordinates()
    assert ctrl.pose()[0] * 1000.0 < target[0] + 30.0 - 5.0     # stopped by the watchdog, short of the target


# -- around the backend ---------------------------------------------------------------------------
def test_the_safety_envelope_applies_unchanged_in_front_of_it(ctrl, clock):
    robot = make(clock)
    names = robot.coordinate_names
    spec = EnvelopeSpec(workspace={"x": [590, 620], "y": [90, 110], "z": [280, 320], "alpha": [-5, 5],
                                   "beta": [-5, 5]},
                        max_step={"x": 2, "y": 2, "z": 2, "alpha": 0.5, "beta": 0.5})
    guarded = guard_robot(robot, Envelope.resolve(spec, names, TICK), TICK)
    assert isinstance(guarded, Spinner)
    guarded.command(np.array([700.0, 100.0, 300.0, 0.0, 0.0]))          # outside: clipped to x = 620
    for _ in range(200):
        guarded.begin_tick()
        run(robot, clock, 1)
        if guarded.is_settled():
            break
    assert guarded.counts.clipped_workspace == 1 and guarded.counts.clipped_step >= 10
    np.testing.assert_allclose(robot.coordinates(), [620.0, 100.0, 300.0, 0.0, 0.0], atol=1e-6)
    assert max(args[0][0] for args in ctrl.sent("servoL")) <= 0.620 + 1e-12
    stops = ctrl.count("servoStop")
    with pytest.raises(EnvelopeRefusal):
        guarded.command(np.array([np.nan, 100.0, 300.0, 0.0, 0.0]))
    assert ctrl.count("servoStop") == stops + 1                          # the refusal stopped the arm


def test_a_rig_binding_it_must_declare_an_envelope_for_every_axis(ctrl, clock):
    reg = Registry()
    reg.add("robots", "ur_rtde", URRtde)
    doc = {"robot": {"plugin": "ur_rtde", "params": {"host": HOST}}, "cameras": {}}
    with pytest.raises(InvalidFile, match="moves real hardware"):
        validate_rig(doc, reg, None)
    axes = URRtde.coordinate_names
    doc["envelope"] = {"workspace": {a: [-1000, 1000] for a in axes}, "max_step": {a: 1 for a in axes}}
    assert validate_rig(doc, reg, None).robot_axes == axes


def test_params_reject_a_mirrored_or_repeated_axis_mapping():
    with pytest.raises(ValidationError, match="mirror image"):
        URRtde.Params(host=HOST, base_axes=["x", "y", "-z"])
    with pytest.raises(ValidationError, match="each of x, y, z once"):
        URRtde.Params(host=HOST, base_axes=["x", "x", "z"])
    with pytest.raises(ValidationError):
        URRtde.Params(host=HOST, gain=50)                    # servoL's gain range is [100, 2000]


def test_a_missing_library_is_a_clear_error_and_the_module_loads_without_it(monkeypatch, clock):
    monkeypatch.setitem(sys.modules, "rtde_control", None)          # `import rtde_control` fails
    monkeypatch.setitem(sys.modules, "rtde_receive", None)
    with pytest.raises(ImportError, match=r"ur-rtde package .* not installed: pip install 'uibvs_bt\[ur\]'"):
        make(clock)
    code = ("import sys; sys.modules['rtde_control'] = sys.modules['rtde_receive'] = None\n"
            "from uibvs_plugins.robots.ur_rtde import URRtde; print(URRtde.REQUIRES_ENVELOPE)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0 and out.stdout.strip() == "True", out.stderr
