"""UR10: DH kinematics, task Jacobian, 5-DoF motion, spin, joint limits; UR10 rig."""
import numpy as np
import pytest

from uibvs_bt.interfaces import Robot
from uibvs_sim.models.camera import angle_between_optical_axes_deg
from uibvs_sim.worlds.projective import UR10_HOME_Q, ur10_setup
from uibvs_sim.models.ur10 import (UR10Arm, angles_from_axis, axis_from_angles, dh_transform, forward_kinematics,
                            geometric_jacobian)

# Independent restatement of the published UR10 DH table (m -> mm).
A = [0.0, -0.612, -0.5723, 0.0, 0.0, 0.0]
D = [0.1273, 0.0, 0.0, 0.163941, 0.1157, 0.0922]
ALPHA = [np.pi / 2, 0.0, 0.0, np.pi / 2, -np.pi / 2, 0.0]


def _rz(t):
    M = np.eye(4)
    M[:2, :2] = [[np.cos(t), -np.sin(t)], [np.sin(t), np.cos(t)]]
    return M


def _rx(t):
    M = np.eye(4)
    M[1:3, 1:3] = [[np.cos(t), -np.sin(t)], [np.sin(t), np.cos(t)]]
    return M


def _trans(x, y, z):
    M = np.eye(4)
    M[:3, 3] = [x, y, z]
    return M


def reference_fk(q, tool_mm=0.0):
    T = np.eye(4)
    for i in range(6):
        T = T @ _rz(q[i]) @ _trans(0, 0, 1000 * D[i]) @ _trans(1000 * A[i], 0, 0) @ _rx(ALPHA[i])
    return T @ _trans(0, 0, tool_mm)


def _rot_rate(T0, T1, h):
    """Angular velocity (rad per unit) from rotations at -h and +h: dR ~ I + [2h w]x."""
    dR = T1[:3, :3] @ T0[:3, :3].T
    return np.array([dR[2, 1] - dR[1, 2], dR[0, 2] - dR[2, 0], dR[1, 0] - dR[0, 1]]) / (4 * h)


def make_arm(**kw):
    q0 = UR10Arm(UR10_HOME_Q).inverse_kinematics([700.0, 0.0, 100.0, 0.0, 0.0], UR10_HOME_Q)
    return UR10Arm(q0, **kw)


def run(arm, seconds, dt=0.01):
    rs, qds, vs = [], [], []
    for _ in range(int(round(seconds / dt))):
        arm.advance(dt)
        rs.append(arm.coordinates())
        qds.append(arm.joint_velocities())
        vs.append(arm.velocity())
    return np.array(rs), np.array(qds), np.array(vs)


def test_dh_transform_single_link():
    T = dh_transform(10.0, np.pi / 2, 5.0, np.pi / 2)
    np.testing.assert_allclose(T, _rz(np.pi / 2) @ _trans(0, 0, 5) @ _trans(10, 0, 0) @ _rx(np.pi / 2), atol=1e-12)


def test_forward_kinematics_known_zero_pose():
    # All joints zero: arm stretched along -x; flange at (a2 + a3, -(d4 + d6), d1 - d5).
    T = forward_kinematics(np.zeros(6))
    np.testing.assert_allclose(T[:3, 3], [-1184.3, -256.141, 11.6], atol=1e-9)


def test_forward_kinematics_matches_independent_product():
    rng = np.random.default_rng(0)
    tool = np.eye(4)
    tool[2, 3] = 150.0
    for _ in range(20):
        q = rng.uniform(-np.pi, np.pi, 6)
        np.testing.assert_allclose(forward_kinematics(q), reference_fk(q), atol=1e-9)
        np.testing.assert_allclose(forward_kinematics(q, tool), reference_fk(q, 150.0), atol=1e-9)


def test_geometric_jacobian_matches_finite_differences():
    rng = np.random.default_rng(1)
    tool = np.eye(4)
    tool[2, 3] = 200.0
    h = 1e-6
    for _ in range(5):
        q = rng.uniform(-np.pi, np.pi, 6)
        J = geometric_jacobian(q, tool)
        for j, e in enumerate(np.eye(6)):
            Tp, Tm = forward_kinematics(q + h * e, tool), forward_kinematics(q - h * e, tool)
            np.testing.assert_allclose(J[:3, j], (Tp[:3, 3] - Tm[:3, 3]) / (2 * h), atol=1e-5)
            np.testing.assert_allclose(J[3:, j], _rot_rate(Tm, Tp, h), atol=1e-6)


def test_axis_parameterisation():
    np.testing.assert_allclose(axis_from_angles(0.0, 0.0), [0, 0, -1])
    rng = np.random.default_rng(2)
    for _ in range(20):
        al, be = rng.uniform(-80, 80, 2)
        ra, rb = np.radians([al, be])
        Rx = np.array([[1, 0, 0], [0, np.cos(ra), -np.sin(ra)], [0, np.sin(ra), np.cos(ra)]])
        Ry = np.array([[np.cos(rb), 0, np.sin(rb)], [0, 1, 0], [-np.sin(rb), 0, np.cos(rb)]])
        np.testing.assert_allclose(axis_from_angles(al, be), Rx @ Ry @ [0, 0, -1], atol=1e-12)
        np.testing.assert_allclose(angles_from_axis(axis_from_angles(al, be)), [al, be], atol=1e-9)


def test_task_jacobian_matches_finite_differences():
    arm = make_arm()
    rng = np.random.default_rng(3)
    h = 1e-6
    for _ in range(5):
        q = arm.joint_positions() + rng.uniform(-0.4, 0.4, 6)
        J = arm.task_jacobian(q)
        fd = np.column_stack([(arm.tool_coordinates(q + h * e) - arm.tool_coordinates(q - h * e)) / (2 * h)
                              for e in np.eye(6)])
        np.testing.assert_allclose(J[:5], fd, atol=1e-5 * np.abs(J).max())
        # Spin row: rotation rate about the tool axis, deg per rad.
        a = arm.tool_pose(q)[:3, 2]
        spin = [np.degrees(_rot_rate(arm.tool_pose(q - h * e), arm.tool_pose(q + h * e), h) @ a) for e in np.eye(6)]
        np.testing.assert_allclose(J[5], spin, atol=1e-5)


def test_satisfies_robot_protocol_and_tool_coordinates():
    arm = make_arm()
    assert isinstance(arm, Robot)
    assert arm.coordinate_names == ("x", "y", "z", "alpha", "beta")
    assert arm.coordinate_units == ("mm", "mm", "mm", "deg", "deg")
    np.testing.assert_allclose(arm.coordinates(), [700, 0, 100, 0, 0], atol=1e-6)
    np.testing.assert_allclose(arm.tool_axis_world(), [0, 0, -1], atol=1e-9)
    T = reference_fk(arm.joint_positions(), 200.0)
    np.testing.assert_allclose(arm.tip_world(), T[:3, 3], atol=1e-9)
    np.testing.assert_allclose(arm.speed_limits(), [50, 50, 50, 10, 10])
    assert arm.is_settled()


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_reaches_random_targets_within_limits_and_settles(seed):
    arm = make_arm()
    rng = np.random.default_rng(seed)
    start = arm.coordinates()
    target = start + np.concatenate([rng.uniform(-60, 60, 3), rng.uniform(-15, 15, 2)])
    arm.command(target)
    rs, qds, vs = run(arm, 3.0)
    assert arm.is_settled()
    err = arm.coordinates() - target
    assert np.all(np.abs(err[:3]) < 0.01) and np.all(np.abs(err[3:]) < 0.01)
    assert np.all(np.abs(qds) <= arm.joint_speed_limits_rad_s * (1 + 1e-9))
    assert np.all(np.abs(vs) <= arm.tool_speed_limits * 1.01)
    acc = np.abs(np.diff(np.vstack([np.zeros(5), vs]), axis=0)) / 0.01
    assert np.all(acc <= arm.tool_accel_limits * 1.02)
    # Each coordinate approaches monotonically: no overshoot, no oscillation (up to 0.1 um of
    # second-order kinematic coupling that the loop removes in the next sub-step).
    progress = (rs - start) * np.sign(target - start)
    assert np.all(progress <= np.abs(target - start) + 1e-4)
    assert np.all(np.diff(progress, axis=0) >= -1e-4)
    # It stays settled.
    run(arm, 0.5)
    assert arm.is_settled(tol_mm=1e-4, tol_deg=1e-4)


def test_low_joint_speed_limits_scale_motion_and_still_arrive():
    arm = make_arm(joint_speed_limits_deg_s=2.0)
    target = arm.coordinates() + [50.0, -40.0, 30.0, 10.0, -5.0]
    arm.command(target)
    _, qds, _ = run(arm, 8.0)
    assert np.max(np.abs(np.degrees(qds))) == pytest.approx(2.0, rel=1e-6)  # the limit binds
    assert np.all(np.abs(np.degrees(qds)) <= 2.0 * (1 + 1e-9))
    assert arm.is_settled()
    np.testing.assert_allclose(arm.coordinates(), target, atol=0.01)


def test_preemption_and_stop():
    arm = make_arm()
    start = arm.coordinates()
    arm.command(start + [100.0, 0, 0, 0, 0])
    run(arm, 1.0)
    v = arm.velocity()[0]
    assert v == pytest.approx(50.0, rel=1e-3)
    x_at_stop = arm.coordinates()[0]
    arm.stop()
    _, _, vs = run(arm, 1.0)
    assert arm.is_settled()
    # Braking at 200 mm/s^2 from 50 mm/s covers ~6.25 mm and does not move back.
    assert arm.coordinates()[0] - x_at_stop == pytest.approx(50.0 ** 2 / 400.0, abs=0.3)
    assert np.all(vs[:, 0] >= -1e-6)
    assert np.all(np.abs(np.diff(vs[:, 0])) / 0.01 <= 200.0 * 1.02)
    held = arm.coordinates()
    run(arm, 0.5)
    np.testing.assert_allclose(arm.coordinates(), held, atol=1e-3)
    # A new command after stop works and reverses smoothly.
    arm.command(start)
    run(arm, 4.0)
    np.testing.assert_allclose(arm.coordinates(), start, atol=0.01)


def test_spin_turns_about_tool_axis_without_moving_tip():
    arm = make_arm()
    tip, axis, q_before = arm.tip_world(), arm.tool_axis_world(), arm.joint_positions()
    arm.spin(30.0)
    assert not arm.is_settled()
    run(arm, 2.0)
    # 2 s at 30 deg/s, minus the short ramp-up at the joint acceleration limit.
    assert 57.0 < arm.spin_angle_deg() <= 60.0
    np.testing.assert_allclose(arm.tip_world(), tip, atol=1e-6)
    np.testing.assert_allclose(arm.tool_axis_world(), axis, atol=1e-9)
    dq = arm.joint_positions() - q_before
    assert np.degrees(abs(dq[5])) == pytest.approx(arm.spin_angle_deg(), rel=1e-6)
    arm.spin(0.0)
    run(arm, 0.5)
    assert arm.is_settled()
    angle = arm.spin_angle_deg()
    run(arm, 0.5)
    assert arm.spin_angle_deg() == pytest.approx(angle, abs=1e-6)


def test_spinning_into_joint_limit_halts_there_without_jumping():
    arm = make_arm()
    q6_start = arm.joint_positions()[5]
    arm.spin(180.0)
    sign = np.sign(arm.task_jacobian(arm.joint_positions())[5, 5])  # spin direction of joint 6
    limit = 2 * np.pi * sign
    t_needed = abs(limit - q6_start) / np.pi
    qs = []
    for _ in range(int((t_needed + 1.0) / 0.01)):
        arm.advance(0.01)
        qs.append(arm.joint_positions())
    qs = np.array(qs)
    assert arm.at_joint_limit and arm.joints_at_limit == (5,)
    assert arm.joint_positions()[5] == pytest.approx(limit, abs=1e-12)
    assert np.all(np.abs(np.diff(qs, axis=0)) <= np.radians(180.0) * 0.01 + 1e-12)  # never jumps
    assert np.all(np.abs(arm.joint_velocities()) == 0) and arm.is_settled()
    # Spinning further into the limit halts again at once ...
    arm.spin(30.0)
    arm.advance(0.01)
    assert arm.at_joint_limit and arm.joint_positions()[5] == pytest.approx(limit, abs=1e-12)
    # ... while spinning back clears the flag and moves away from the limit.
    arm.spin(-30.0)
    assert not arm.at_joint_limit
    run(arm, 0.5)
    assert not arm.at_joint_limit and abs(arm.joint_positions()[5]) < abs(limit)
    arm.spin(0.0)
    arm.command(arm.coordinates() + [10.0, 0, 0, 0, 0])
    run(arm, 1.5)
    assert not arm.at_joint_limit and arm.is_settled()


def test_target_beyond_narrow_joint_limit_stops_at_limit():
    q0 = make_arm().joint_positions()
    lim = np.degrees(np.column_stack([q0 - 2 * np.pi, q0 + 2 * np.pi]))
    lim[0] = np.degrees([q0[0] - 0.02, q0[0] + 0.02])  # base joint nearly locked
    arm = UR10Arm(q0, joint_limits_deg=lim)
    arm.command(arm.coordinates() + [0.0, 100.0, 0.0, 0.0, 0.0])  # needs base rotation
    tips = []
    for _ in range(300):
        arm.advance(0.01)
        tips.append(arm.tip_world())
    assert arm.at_joint_limit and arm.joints_at_limit == (0,)
    assert abs(arm.joint_positions()[0] - q0[0]) == pytest.approx(0.02, abs=1e-12)
    assert np.max(np.linalg.norm(np.diff(tips, axis=0), axis=1)) < 50.0 * 0.01 * 1.05
    assert arm.is_settled()


def test_bad_inputs_raise_naming_argument():
    arm = make_arm()
    for bad in ([np.nan, 0, 0, 0, 0], [1, 2, 3], [700, 0, 100, 0, 95.0]):
        with pytest.raises(ValueError, match="target_r"):
            arm.command(bad)
    with pytest.raises(ValueError, match="rate_deg_s"):
        arm.spin(np.inf)
    with pytest.raises(ValueError, match="dt_s"):
        arm.advance(np.nan)
    with pytest.raises(ValueError, match="q0"):
        UR10Arm(np.zeros(5))
    with pytest.raises(ValueError, match="q0"):
        UR10Arm(np.full(6, 7.0))  # beyond +-360 deg
    with pytest.raises(ValueError, match="tool_speed_limits"):
        UR10Arm(UR10_HOME_Q, tool_speed_limits=(50, 50, 50, 10, 0))
    with pytest.raises(ValueError, match="joint_limits_deg"):
        UR10Arm(UR10_HOME_Q, joint_limits_deg=((10, -10),) * 6)
    with pytest.raises(ValueError, match="tool_length_mm"):
        UR10Arm(UR10_HOME_Q, tool_length_mm=-1)
    with pytest.raises(ValueError, match="q"):
        arm.tool_coordinates([0.0] * 5)


# -- UR10 rig ---------------------------------------------------------------------------------
@pytest.mark.parametrize("seed", [0, 1, 2])
@pytest.mark.parametrize("angle", [30.0, 90.0])
def test_ur10_setup_geometry(seed, angle):
    su = ur10_setup(seed=seed, camera_angle_deg=angle)
    assert angle_between_optical_axes_deg(*su.cameras) == pytest.approx(angle, abs=0.5)
    for cam in su.cameras:
        assert np.linalg.norm(cam.center_w - su.workspace_center_w) == pytest.approx(1500.0, rel=0.05)
        assert np.all(cam.project(su.goal_points())[1]) and np.all(cam.project(su.tool_points())[1])
    assert np.linalg.norm(su.workspace_center_w - [700.0, 0.0, 100.0]) < 50.0
    tilt = np.degrees(np.arccos(-su.goal_axis_w[2]))
    assert 0.0 <= tilt <= 25.0 and np.linalg.norm(su.goal_axis_w) == pytest.approx(1.0)
    np.testing.assert_allclose(su.arm.coordinates(), su.start_r, atol=1e-6)
    assert np.linalg.norm(su.arm.tip_world() - su.goal_tip_w) <= 60.0 + 1e-6
    start_goal_deg = np.degrees(np.arccos(np.clip(su.arm.tool_axis_world() @ su.goal_axis_w, -1, 1)))
    assert start_goal_deg <= 15.0 + 1e-6
    # Tool points: tip and 100 mm up the shaft.
    pts = su.tool_points()
    np.testing.assert_allclose(pts[1], pts[0] - 100.0 * su.arm.tool_axis_world())
    np.testing.assert_allclose(su.goal_r[:3], su.goal_tip_w)
    np.testing.assert_allclose(axis_from_angles(*su.goal_r[3:]), su.goal_axis_w, atol=1e-12)


def test_ur10_setup_start_is_elbow_up_and_well_conditioned():
    su = ur10_setup(seed=4)
    q = su.arm.joint_positions()
    # Elbow (frame 3 origin) above the shoulder-wrist line.
    T = np.eye(4)
    origins = [T[:3, 3]]
    for i in range(6):
        T = T @ dh_transform(1000 * A[i], ALPHA[i], 1000 * D[i], q[i])
        origins.append(T[:3, 3])
    shoulder, elbow, wrist = origins[1], origins[2], origins[4]
    frac = np.linalg.norm(elbow[:2] - shoulder[:2]) / np.linalg.norm(wrist[:2] - shoulder[:2])
    assert elbow[2] > shoulder[2] + frac * (wrist[2] - shoulder[2]) + 100.0
    assert np.linalg.cond(su.arm.task_jacobian(q)) < 200.0


def test_ur10_setup_is_seeded_and_targets_sample_reachable_poses():
    a, b = ur10_setup(seed=7, noise_px=0.3), ur10_setup(seed=7, noise_px=0.3)
    np.testing.assert_array_equal(a.goal_tip_w, b.goal_tip_w)
    np.testing.assert_array_equal(a.cameras[0].project(a.tool_points())[0], b.cameras[0].project(b.tool_points())[0])
    np.testing.assert_array_equal(a.sample_target_r(), b.sample_target_r())
    t1, t2 = a.sample_target_r(11), a.sample_target_r(11)
    np.testing.assert_array_equal(t1, t2)
    tilt = np.degrees(np.arccos(-axis_from_angles(*t1[3:])[2]))
    assert tilt <= 25.0
    assert np.all(np.abs(t1[:3] - a.workspace_center_w) <= a.workspace_half_size_mm)
    # The arm can drive to the rig's goal.
    a.arm.command(a.goal_r)
    run(a.arm, 4.0, dt=0.02)
    assert a.arm.is_settled()
    np.testing.assert_allclose(a.tool_points(), a.goal_points(), atol=0.02)


def test_ur10_setup_bad_arguments():
    with pytest.raises(ValueError, match="camera_angle_deg"):
        ur10_setup(camera_angle_deg=200.0)
    with pytest.raises(ValueError, match="image_size"):
        ur10_setup(image_size=(0, 480))


def test_teleport_puts_the_arm_at_rest_at_those_joints():
    arm = UR10Arm(UR10_HOME_Q)
    r = arm.coordinates()
    arm.command(r + np.array([20.0, 0, 0, 0, 0]))
    arm.advance(0.1)
    q = np.asarray(UR10_HOME_Q, float) + np.radians([5, -3, 4, 2, -2, 10])
    arm.teleport(q)
    assert np.allclose(arm.joint_positions(), q) and arm.is_settled()
    assert np.allclose(arm.coordinates(), arm.tool_coordinates(q))
    with pytest.raises(ValueError):
        arm.teleport(np.full(6, 100.0))
