"""Cartesian micro stage: exact arrival, speed/accel limits, preemption, stop, clipping; stage rig."""
import numpy as np
import pytest

from uibvs_bt.interfaces import Robot
from uibvs_sim.models.camera import angle_between_optical_axes_deg
from uibvs_sim.worlds.projective import stage_setup
from uibvs_sim.models.stage import CartesianStage

DT = 0.001  # s, trajectory sampling


def run(stage, seconds, dt=DT):
    xs, vs = [], []
    for _ in range(int(round(seconds / dt))):
        stage.advance(dt)
        xs.append(stage.coordinates())
        vs.append(stage.velocity())
    return np.array(xs), np.array(vs)


def test_satisfies_robot_protocol():
    s = CartesianStage()
    assert isinstance(s, Robot)
    assert s.coordinate_names == ("x", "y", "z") and s.coordinate_units == ("counts",) * 3


def test_reaches_target_exactly_in_trapezoid_time():
    s = CartesianStage(max_speed_counts_s=2000.0, max_accel_counts_s2=20000.0)
    s.command([60000.0, 50000.0, 49990.0])
    xs, _ = run(s, 5.2)
    np.testing.assert_allclose(s.coordinates(), [60000.0, 50000.0, 49990.0], atol=1e-9)
    assert s.is_settled(tol_counts=0.0)
    # 10000 counts at 2000 counts/s with 0.1 s ramps: 5.0 + 0.1 s.
    t_arrive = (np.argmax(np.abs(xs[:, 0] - 60000.0) < 1e-9) + 1) * DT
    assert t_arrive == pytest.approx(5.1, abs=2 * DT)
    # A short move (triangle profile): 10 counts needs 2*sqrt(10/20000) s.
    t_short = (np.argmax(np.abs(xs[:, 2] - 49990.0) < 1e-9) + 1) * DT
    assert t_short == pytest.approx(2 * np.sqrt(10 / 20000.0), abs=2 * DT)


def test_respects_speed_and_accel_limits_per_axis_and_never_overshoots():
    vmax = np.array([2000.0, 1000.0, 500.0])
    amax = np.array([20000.0, 5000.0, 3000.0])
    s = CartesianStage(max_speed_counts_s=vmax, max_accel_counts_s2=amax)
    target = np.array([56000.0, 43000.0, 50700.0])
    s.command(target)
    xs, vs = run(s, 8.0)
    assert np.all(np.abs(vs) <= vmax * (1 + 1e-9))
    acc = np.abs(np.diff(np.vstack([np.zeros(3), vs]), axis=0)) / DT
    assert np.all(acc <= amax * (1 + 1e-6))
    np.testing.assert_array_equal(s.coordinates(), target)
    # Monotone approach from rest: no overshoot beyond 1e-6 counts, no oscillation.
    start = np.full(3, 50000.0)
    progress = (xs - start) * np.sign(target - start)
    assert np.all(progress <= np.abs(target - start) + 1e-6)
    assert np.all(np.diff(progress, axis=0) >= -1e-9)
    assert np.max(np.abs(vs), axis=0) == pytest.approx(vmax)  # it does use the full speed


def test_multi_axis_moves_curve():
    s = CartesianStage()
    s.command([60000.0, 52000.0, 50000.0])
    xs, _ = run(s, 5.5)
    # Axes are independent: y finishes long before x, so the path leaves the straight line.
    d = np.array([10000.0, 2000.0])
    rel = xs[:, :2] - 50000.0
    off_line = np.abs(rel[:, 0] * d[1] - rel[:, 1] * d[0]) / np.linalg.norm(d)
    assert off_line.max() > 1000.0


def test_preemption_blends_from_current_velocity_and_arrives():
    s = CartesianStage()
    s.command([70000.0, 50000.0, 50000.0])
    run(s, 1.0)  # cruising at +2000 counts/s
    x_pre, v_pre = s.coordinates()[0], s.velocity()[0]
    assert v_pre == pytest.approx(2000.0)
    s.command([50000.0, 50000.0, 50000.0])
    xs, vs = run(s, 3.0)
    # Velocity is continuous through the new command and accel stays within limits.
    assert abs(vs[0, 0] - v_pre) <= 20000.0 * DT * (1 + 1e-9)
    acc = np.abs(np.diff(vs[:, 0])) / DT
    assert np.all(acc <= 20000.0 * (1 + 1e-6))
    # The unavoidable overshoot equals the braking distance v^2 / 2a.
    assert xs[:, 0].max() == pytest.approx(x_pre + v_pre ** 2 / (2 * 20000.0), abs=1e-6)
    assert s.coordinates()[0] == 50000.0 and s.is_settled(0.0)


def test_retarget_in_same_direction_keeps_moving():
    s = CartesianStage()
    s.command([52000.0, 50000.0, 50000.0])
    run(s, 0.3)
    s.command([55000.0, 50000.0, 50000.0])
    _, vs = run(s, 0.05)
    assert np.all(vs[:, 0] > 0)
    run(s, 3.0)
    assert s.coordinates()[0] == 55000.0


def test_stop_decelerates_at_max_accel_and_holds():
    s = CartesianStage()
    s.command([90000.0, 10000.0, 50000.0])
    run(s, 1.0)
    x0, v0 = s.coordinates(), s.velocity()
    s.stop()
    xs, vs = run(s, 0.5)
    expected = x0 + np.sign(v0) * v0 ** 2 / (2 * 20000.0)
    np.testing.assert_allclose(s.coordinates(), expected, atol=1e-6)
    assert np.all(np.abs(np.diff(vs, axis=0)) / DT <= 20000.0 * (1 + 1e-6))
    assert (np.argmax(np.all(vs == 0, axis=1)) + 1) * DT == pytest.approx(0.1, abs=2 * DT)
    assert s.is_settled()
    run(s, 1.0)
    np.testing.assert_allclose(s.coordinates(), expected, atol=1e-6)


def test_out_of_range_command_is_clipped_and_flagged():
    s = CartesianStage(limits_counts=((0, 100000), (-5000, 5000), (0, 100000)), initial_counts=(50000, 0, 50000))
    s.command([120000.0, -9000.0, 50000.0])
    assert s.last_command_clipped
    np.testing.assert_array_equal(s.target(), [100000.0, -5000.0, 50000.0])
    s.advance(60.0)  # one big step still integrates exactly
    np.testing.assert_array_equal(s.coordinates(), [100000.0, -5000.0, 50000.0])
    s.command([1000.0, 0.0, 0.0])
    assert not s.last_command_clipped


def test_geometry_helpers():
    R = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    s = CartesianStage(counts_per_mm=1000.0, origin_mm=(1.0, 2.0, 3.0), axes_world=R, initial_counts=(2000, 0, 500))
    np.testing.assert_allclose(s.tip_world(), [1.0, 4.0, 3.5])
    np.testing.assert_allclose(s.counts_for_tip_world([1.0, 4.0, 3.5]), [2000.0, 0.0, 500.0], atol=1e-9)
    assert s.counts_to_mm(2500) == pytest.approx(2.5)
    assert s.mm_to_counts(0.25) == pytest.approx(250.0)
    np.testing.assert_allclose(s.speed_limits(), [2000.0] * 3)


@pytest.mark.parametrize("kw, name", [
    (dict(counts_per_mm=0.0), "counts_per_mm"),
    (dict(limits_counts=((0, 10),) * 2), "limits_counts"),
    (dict(limits_counts=((10, 0),) * 3), "limits_counts"),
    (dict(max_speed_counts_s=-1.0), "max_speed_counts_s"),
    (dict(max_speed_counts_s=(1.0, 2.0)), "max_speed_counts_s"),
    (dict(max_accel_counts_s2=np.nan), "max_accel_counts_s2"),
    (dict(initial_counts=(200000, 0, 0)), "initial_counts"),
    (dict(origin_mm=(0, np.inf, 0)), "origin_mm"),
    (dict(axes_world=np.ones((3, 3))), "axes_world"),
])
def test_bad_constructor_arguments_raise_naming_them(kw, name):
    with pytest.raises(ValueError, match=name):
        CartesianStage(**kw)


def test_bad_commands_raise():
    s = CartesianStage()
    with pytest.raises(ValueError, match="target_counts"):
        s.command([np.nan, 0.0, 0.0])
    with pytest.raises(ValueError, match="target_counts"):
        s.command([1.0, 2.0])
    with pytest.raises(ValueError, match="dt_s"):
        s.advance(-0.1)


# -- stage rig --------------------------------------------------------------------------------
@pytest.mark.parametrize("seed", [0, 1, 2])
@pytest.mark.parametrize("angle", [30.0, 90.0, 150.0])
def test_stage_setup_geometry(seed, angle):
    su = stage_setup(seed=seed, camera_angle_deg=angle)
    assert [c.name for c in su.cameras] == ["overhead", "side"]
    assert angle_between_optical_axes_deg(*su.cameras) == pytest.approx(angle, abs=0.5)
    for cam in su.cameras:
        assert np.linalg.norm(cam.center_w - su.workspace_center_w) == pytest.approx(150.0, rel=0.05)
        for pts in (su.goal_points(), su.tool_points()):
            assert np.all(cam.project(pts)[1])
    # Goal reachable and away from the limits; start within 4 mm per axis of the goal.
    lim = su.stage.limits_counts
    assert np.all(su.goal_counts - lim[:, 0] >= 10 * 2000) and np.all(lim[:, 1] - su.goal_counts >= 10 * 2000)
    np.testing.assert_allclose(su.stage.tip_world(su.goal_counts), su.goal_w)
    assert np.all(np.abs(su.stage.coordinates() - su.goal_counts) <= 4.0 * su.stage.counts_per_mm)
    assert np.linalg.norm(su.goal_w - su.workspace_center_w) < 1.0


def test_stage_setup_is_seeded_and_not_axis_aligned():
    a, b, c = stage_setup(seed=5), stage_setup(seed=5), stage_setup(seed=6)
    np.testing.assert_array_equal(a.goal_w, b.goal_w)
    np.testing.assert_array_equal(a.cameras[1].R_cw, b.cameras[1].R_cw)
    assert not np.allclose(a.goal_w, c.goal_w)
    assert np.max(np.abs(a.stage.axes_world)) < 0.999  # stage axes are not world axes
    for cam in a.cameras:  # camera axes are not stage axes
        assert np.max(np.abs(cam.R_cw @ a.stage.axes_world)) < 0.999


def test_stage_setup_magnification_and_noise():
    su = stage_setup(seed=0, noise_px=0.5, k1=0.2)
    cam = su.cameras[0]
    # A 12 mm segment across the view at the workspace spans about the image height.
    d = cam.R_cw[1]  # image-vertical direction in world
    (p0, p1), _ = cam.project_ideal(np.vstack([su.workspace_center_w - 6 * d, su.workspace_center_w + 6 * d]))
    assert np.linalg.norm(p1 - p0) == pytest.approx(480.0, rel=0.05)
    assert cam.noise_px == 0.5 and cam.k1 == 0.2
    ideal = cam.project_ideal(su.tool_points())[0]
    assert 0 < np.linalg.norm(cam.project(su.tool_points())[0] - ideal) < 5.0
    a, b = stage_setup(seed=0, noise_px=0.5), stage_setup(seed=0, noise_px=0.5)
    for ca, cb in zip(a.cameras, b.cameras):  # same seed, same noise draws
        np.testing.assert_array_equal(ca.project(a.tool_points())[0], cb.project(b.tool_points())[0])


def test_stage_setup_tool_moves_in_images_and_reaches_goal():
    su = stage_setup(seed=3)
    before = [c.project(su.tool_points())[0] for c in su.cameras]
    su.stage.command(su.goal_counts)
    su.stage.advance(10.0)
    np.testing.assert_allclose(su.tool_points()[0], su.goal_w, atol=1e-9)
    for cam, b in zip(su.cameras, before):
        np.testing.assert_allclose(cam.project(su.tool_points())[0], cam.project(su.goal_points())[0], atol=1e-6)
        assert np.linalg.norm(b - cam.project(su.goal_points())[0]) > 10.0


def test_stage_setup_bad_arguments():
    with pytest.raises(ValueError, match="camera_angle_deg"):
        stage_setup(camera_angle_deg=0.0)
    with pytest.raises(ValueError, match="noise_px"):
        stage_setup(noise_px=-1.0)
    with pytest.raises(ValueError, match="image_size"):
        stage_setup(image_size=(640,))


def test_teleport_puts_the_stage_at_rest_there_and_refuses_bad_counts():
    st = CartesianStage(initial_counts=(50000, 50000, 50000))
    st.command([60000, 50000, 50000])
    st.advance(0.05)
    st.teleport([40000, 41000, 42000])
    assert np.array_equal(st.coordinates(), [40000, 41000, 42000]) and st.is_settled()
    with pytest.raises(ValueError):
        st.teleport([0, 0, 1e9])
    with pytest.raises(ValueError):
        st.teleport([1, 2])
