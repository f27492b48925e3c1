"""Projective worlds and their plugins: determinism, visibility, ground truth, clock, camera, detectors."""
import numpy as np
import pytest
from pydantic import ValidationError

from uibvs_bt.interfaces import Camera, Clock, Detection, Detector, Frame, RigContext, Robot, Spinner
from uibvs_sim.models.camera import angle_between_optical_axes_deg
from uibvs_sim.plugins import (ProjectedAxisDetector, ProjectedPointDetector, ProjectiveCameraPlugin,
                               ProjectiveStageRobot, ProjectiveUR10Robot)
from uibvs_sim.worlds.projective import ProjectiveCamera, SimClock, stage_world, ur10_world

STAGE_POINTS = ("cone_vertex", "blade_centre", "tray_point", "tool_tip", "tool_shadow")
UR10_POINTS = tuple(f"screw{i}_{p}" for i in (1, 2, 3) for p in ("head", "shank")) + ("tool_tip", "tool_shaft")


def settle(world, dt=1 / 30, max_s=30.0):
    for _ in range(int(max_s / dt)):
        if world.robot.is_settled():
            return
        world.advance(dt)
    raise AssertionError("robot did not settle")


def all_projections(world):
    return {c: world.project(c) for c in world.camera_names}


# -- stage world ----------------------------------------------------------------------------------
@pytest.mark.parametrize("seed", range(5))
def test_stage_world_is_deterministic_and_everything_visible_at_start(seed):
    a, b = stage_world(seed, noise_px=0.3), stage_world(seed, noise_px=0.3)
    assert a.camera_names == ("overhead", "side")
    pa, pb = all_projections(a), all_projections(b)
    for cam in a.camera_names:
        assert tuple(pa[cam]) == STAGE_POINTS
        for name in STAGE_POINTS:
            np.testing.assert_array_equal(pa[cam][name], pb[cam][name])  # same noise too
            assert np.all(np.isfinite(pa[cam][name])), (cam, name)
    assert a.ground_truth() == b.ground_truth()
    assert stage_world(seed + 100).ground_truth() != a.ground_truth()


@pytest.mark.parametrize("seed", range(20))
def test_stage_world_geometry(seed):
    w = stage_world(seed)
    s = w.stage
    tilt = np.degrees(np.arccos(np.clip((np.trace(s.axes_world) - 1) / 2, -1, 1)))
    assert tilt <= 5.0 + 1e-9
    P = np.array([w.points[n] for n in ("cone_vertex", "blade_centre", "tray_point")])
    assert min(np.linalg.norm(P[i] - P[j]) for i in range(3) for j in range(i + 1, 3)) >= 3.0
    assert w.points["tray_point"][2] == pytest.approx(w.tray_z_mm)
    assert np.all(P[:2, 2] > w.tray_z_mm + 1.0)                  # cone and blade stand above the tray
    light_tilt = np.degrees(np.arccos(-w.light_dir[2]))
    assert 20.0 <= light_tilt <= 40.0
    assert angle_between_optical_axes_deg(*w.cameras.values()) == pytest.approx(90.0)
    side_elevation = np.degrees(np.arcsin(-w.camera("side").optical_axis_w[2]))
    assert 0.0 < side_elevation < 20.0                            # side camera looks roughly horizontally
    height = w.tool_points()["tool_tip"][2] - P[:, 2].max()
    assert 3.0 - 1e-3 <= height <= 6.0 + 1e-3
    gt = w.ground_truth()
    for label in ("home", "blade", "tray"):
        c = np.array(list(gt["points"][label]["values"].values()))
        assert np.all(c > s.limits_counts[:, 0]) and np.all(c < s.limits_counts[:, 1])
        assert gt["points"][label]["units"] == {"x": "counts", "y": "counts", "z": "counts"}


@pytest.mark.parametrize("seed", range(3))
def test_ground_truth_counts_put_the_tip_on_each_point(seed):
    w = stage_world(seed)
    gt = w.ground_truth()
    for label, name in (("home", "cone_vertex"), ("blade", "blade_centre"), ("tray", "tray_point")):
        target = [gt["points"][label]["values"][k] for k in "xyz"]
        w.robot.command(target)
        settle(w)
        tip = w.tool_points()["tool_tip"]
        np.testing.assert_allclose(tip, w.points[name], atol=1e-9)
        np.testing.assert_allclose(gt["points"][label]["world_mm"], w.points[name], atol=1e-9)
        for cam in w.camera_names:                                  # visible on the way and there
            assert np.all(np.isfinite(w.project(cam)["tool_tip"]))
    # At the tray the tip touches its shadow; the tray label's z is the tray-contact count.
    tp = w.tool_points()
    np.testing.assert_allclose(tp["tool_shadow"], tp["tool_tip"], atol=1e-9)
    assert gt["tray_z_counts"] == pytest.approx(gt["points"]["tray"]["values"]["z"], abs=1e-6)

    above = np.array([gt["tray_above_counts"]["values"][k] for k in "xyz"])
    np.testing.assert_allclose(above, w.above_tray_counts(2.0))
    np.testing.assert_allclose(above[:2], target[:2])               # a pure z move away from `tray`
    w.robot.command(above)
    settle(w)
    tp = w.tool_points()
    assert tp["tool_tip"][2] - w.tray_z_mm == pytest.approx(2.0, abs=1e-9)
    sep = np.linalg.norm(tp["tool_tip"] - tp["tool_shadow"])
    assert sep == pytest.approx(2.0 / -w.light_dir[2], rel=1e-9)   # along the light ray
    side = w.project("side")
    assert np.linalg.norm(side["tool_tip"] - side["tool_shadow"]) > 20.0  # px: the servo can see it
    assert np.all(np.isfinite(side["tool_shadow"])) and np.all(np.isfinite(w.project("overhead")["tool_shadow"]))


def test_shadow_is_the_light_ray_meeting_the_tray():
    w = stage_world(4)
    p = np.array([1.0, -2.0, w.tray_z_mm + 3.0])
    s = w.shadow_of(p)
    assert s[2] == w.tray_z_mm
    d = s - p
    np.testing.assert_allclose(d / np.linalg.norm(d), w.light_dir, atol=1e-12)


def test_sim_clock_advances_time_and_robot():
    w = stage_world(1)
    clock = SimClock(w, 0.05)
    assert isinstance(clock, Clock) and clock.now() == 0.0
    start = w.robot.coordinates()
    w.robot.command(start + [4000.0, 0.0, 0.0])  # 2 mm at 8000 counts/s, 0.2 s ramps: arrives at 0.7 s
    for _ in range(10):
        clock.wait_next()
    assert clock.now() == pytest.approx(0.5) and w.frame_index == 10
    assert w.robot.time_s == pytest.approx(0.5)
    np.testing.assert_allclose(w.robot.coordinates(), start + [3200.0, 0.0, 0.0])  # braking since 0.5 s
    for _ in range(4):
        clock.wait_next()
    np.testing.assert_allclose(w.robot.coordinates(), start + [4000.0, 0.0, 0.0])
    assert w.robot.is_settled() and w.frame_index == 14
    with pytest.raises(ValueError, match="period_s"):
        SimClock(w, 0.0)


def test_projective_camera_frames():
    w = stage_world(2, noise_px=0.5)
    cam = ProjectiveCamera(w, "side")
    assert isinstance(cam, Camera) and cam.name == "side"
    SimClock(w, 0.1).wait_next()
    f = cam.grab()
    assert f.camera == "side" and f.index == 1 and f.time_s == pytest.approx(0.1) and f.image is None
    assert tuple(f.projections) == STAGE_POINTS
    ideal, _ = w.camera("side").project_ideal(w.points["cone_vertex"])
    assert np.linalg.norm(f.projections["cone_vertex"] - ideal) < 5 * 0.5 * np.sqrt(2)
    assert not np.array_equal(cam.grab().projections["cone_vertex"], f.projections["cone_vertex"])  # new noise
    with pytest.raises(ValueError, match="available: overhead, side"):
        ProjectiveCamera(w, "top")


def test_point_leaves_view_when_camera_is_knocked():
    w = stage_world(3)
    cam = ProjectiveCamera(w, "overhead")
    det = ProjectedPointDetector({"points": ["cone_vertex", "tool_tip"]})
    d = det.detect(cam.grab())
    assert isinstance(det, Detector) and d.found and d.points.shape == (2, 2)
    w.camera("overhead").perturb(0.0, translation_w=(60.0, 0.0, 0.0))  # 60 mm sideways: scene out of view
    d = det.detect(cam.grab())
    assert not d.found and d.points is None and d.reason == "cone_vertex not visible in overhead"


# -- UR10 world -----------------------------------------------------------------------------------
@pytest.mark.parametrize("seed", range(4))
def test_ur10_world_screws(seed):
    w = ur10_world(seed, noise_px=0.2)
    again = ur10_world(seed, noise_px=0.2)
    assert w.ground_truth() == again.ground_truth()
    p, q = all_projections(w), all_projections(again)
    for cam in w.camera_names:
        assert tuple(p[cam]) == UR10_POINTS
        for name in UR10_POINTS:
            assert np.all(np.isfinite(p[cam][name])), (cam, name)
            np.testing.assert_array_equal(p[cam][name], q[cam][name])
    gt = w.ground_truth()
    tilts = []
    arm = w.arm
    for name, s in gt["screws"].items():
        head, axis, r = np.array(s["head_mm"]), np.array(s["axis"]), np.array(s["r"])
        assert np.linalg.norm(axis) == pytest.approx(1.0) and axis[2] > 0        # out of the platform
        np.testing.assert_allclose(np.array(s["shank_mm"]), head - 15.0 * axis, atol=1e-12)
        assert s["shank_mm"][2] == pytest.approx(gt["platform_z_mm"])
        assert np.linalg.norm(head[:2] - [700.0, 0.0]) < 150.0 and 0.0 <= head[2] <= 100.0
        tilts.append(np.degrees(np.arccos(axis[2])))
        qs = arm.inverse_kinematics(r, arm.joint_positions())
        T = arm.tool_pose(qs)
        assert np.linalg.norm(T[:3, 3] - head) < 1e-6
        assert np.linalg.norm(T[:3, 2] + axis) < 1e-6                             # pointing into the screw
        assert np.all(np.abs(qs) < arm.joint_limits_rad[:, 1])
    assert max(tilts) >= 15.0 and all(0.0 <= t <= 25.0 for t in tilts)
    heads = [np.array(s["head_mm"]) for s in gt["screws"].values()]
    assert min(np.linalg.norm(heads[i] - heads[j]) for i in range(3) for j in range(i + 1, 3)) > 30.0


def test_ur10_tool_points_follow_the_arm():
    w = ur10_world(0)
    tp = w.tool_points()
    a = w.arm.tool_axis_world()
    np.testing.assert_allclose(tp["tool_shaft"], tp["tool_tip"] - 100.0 * a)
    r = np.array(w.ground_truth()["screws"]["screw2"]["r"])
    w.robot.command(r)
    settle(w, max_s=20.0)
    np.testing.assert_allclose(w.tool_points()["tool_tip"], w.points["screw2_head"], atol=0.02)


# -- plugins --------------------------------------------------------------------------------------
def test_stage_robot_plugin_builds_world_clock_and_delegates():
    ctx = RigContext(seed=7)
    robot = ProjectiveStageRobot(ProjectiveStageRobot.Params(frame_rate_hz=20.0, speed_counts_s=4000.0), ctx)
    assert isinstance(robot, Robot)
    world = ctx.shared["world"]
    assert world.ground_truth() == stage_world(7).ground_truth() == ctx.ground_truth()
    assert isinstance(ctx.clock, SimClock) and ctx.clock.period_s == pytest.approx(0.05)
    assert robot.coordinate_names == ("x", "y", "z") and robot.coordinate_units == ("counts",) * 3
    np.testing.assert_allclose(robot.speed_limits(), 4000.0)
    target = robot.coordinates() + [0.0, 400.0, 0.0]
    robot.command(target)
    assert not robot.is_settled()
    for _ in range(10):
        ctx.clock.wait_next()
    assert robot.is_settled() and ctx.clock.now() == pytest.approx(0.5)
    np.testing.assert_allclose(robot.coordinates(), target)
    np.testing.assert_allclose(robot.tip_world(), world.tool_points()["tool_tip"])  # falls through
    robot.stop()
    # Own seed wins over the rig's; no seed anywhere means 0.
    ProjectiveStageRobot({"seed": 3}, ctx)
    assert ctx.shared["world"].ground_truth() == stage_world(3).ground_truth()
    ctx0 = RigContext()
    ProjectiveStageRobot({}, ctx0)
    assert ctx0.ground_truth() == stage_world(0).ground_truth()


def test_plugin_params_are_strict_and_described():
    for factory in (ProjectiveStageRobot, ProjectiveUR10Robot, ProjectiveCameraPlugin, ProjectedPointDetector,
                    ProjectedAxisDetector):
        assert factory.__doc__ and "\n" not in factory.__doc__.strip()
        for name, field in factory.Params.model_fields.items():
            assert field.description, (factory.__name__, name)
        assert factory.Params.model_config["extra"] == "forbid"
    with pytest.raises(ValidationError):
        ProjectiveStageRobot.Params(speed=1.0)
    with pytest.raises(ValidationError):
        ProjectiveStageRobot.Params(noise_px=-1.0)
    with pytest.raises(ValidationError):
        ProjectedPointDetector.Params(points=[])


def test_ur10_robot_plugin_spins():
    ctx = RigContext(seed=2)
    robot = ProjectiveUR10Robot({"tool_speed_limits": [40, 40, 40, 8, 8]}, ctx)
    assert isinstance(robot, Robot) and isinstance(robot, Spinner)
    assert robot.coordinate_names == ("x", "y", "z", "alpha", "beta")
    np.testing.assert_allclose(robot.speed_limits(), [40, 40, 40, 8, 8])
    assert set(ctx.ground_truth()["screws"]) == {"screw1", "screw2", "screw3"}
    robot.spin(90.0)
    for _ in range(15):
        ctx.clock.wait_next()
    assert robot.spin_angle_deg() > 20.0
    robot.spin(0.0)


def test_camera_plugin_uses_role_and_fails_clearly():
    with pytest.raises(ValueError, match="no projective world.*before the cameras"):
        ProjectiveCameraPlugin({}, RigContext(role="overhead"))
    ctx = RigContext(seed=1)
    ProjectiveStageRobot({}, ctx)
    ctx.role = "side"
    cam = ProjectiveCameraPlugin({}, ctx)
    assert isinstance(cam, Camera) and cam.name == "side" and cam.view == "side"
    ctx.role = "top_view"
    cam = ProjectiveCameraPlugin({"view": "overhead"}, ctx)             # role name labels the frames
    f = cam.grab()
    assert f.camera == "top_view" and set(f.projections) == set(STAGE_POINTS)
    with pytest.raises(ValueError, match=r"view 'top_view' not in the world \(available: overhead, side\)"):
        ProjectiveCameraPlugin({}, ctx)
    with pytest.raises(ValueError, match="available"):
        ProjectiveCameraPlugin({"view": "front"}, ctx)
    ctx.role = None
    with pytest.raises(ValueError, match="no `view` given"):
        ProjectiveCameraPlugin({}, ctx)


def test_point_detector_found_not_found_and_unknown_names():
    ctx = RigContext(seed=5)
    ProjectiveStageRobot({"noise_px": 0.2}, ctx)
    ctx.role = "side"
    cam = ProjectiveCameraPlugin({}, ctx)
    det = ProjectedPointDetector({"points": ["tool_tip", "tool_shadow"]}, ctx)
    d = det.detect(cam.grab())
    assert d.found and d.points.shape == (2, 2) and d.angle is None
    ideal, _ = ctx.shared["world"].camera("side").project_ideal(ctx.shared["world"].tool_points()["tool_tip"])
    assert np.linalg.norm(d.points[0] - ideal) < 2.0
    # Names are checked when the rig is built if the world is there ...
    with pytest.raises(ValueError, match=r"unknown point 'needle' \(known: cone_vertex, .*tool_shadow\)"):
        ProjectedPointDetector({"points": ["tool_tip", "needle"]}, ctx)
    # ... otherwise on the first frame.
    late = ProjectedPointDetector({"points": ["needle"]}, RigContext())
    d = late.detect(cam.grab())
    assert not d.found and d.reason.startswith("unknown point 'needle' (known: cone_vertex, blade_centre")
    rendered = Frame(camera="side", index=0, time_s=0.0, image=np.zeros((4, 4, 3), np.uint8))
    d = det.detect(rendered)
    assert not d.found and "projected_point needs a projective camera" in d.reason
    nan_frame = Frame("side", 0, 0.0, projections={"tool_tip": np.array([1.0, 2.0]),
                                                   "tool_shadow": np.array([np.nan, np.nan])})
    d = det.detect(nan_frame)
    assert d == Detection.not_found("tool_shadow not visible in side")


def test_axis_detector_angle():
    ctx = RigContext(seed=0)
    ProjectiveUR10Robot({}, ctx)
    world = ctx.shared["world"]
    cam = ProjectiveCamera(world, "overhead")
    det = ProjectedAxisDetector({"from_point": "tool_shaft", "to_point": "tool_tip"}, ctx)
    d = det.detect(cam.grab())
    assert d.found and d.points.shape == (2, 2)
    tp = world.tool_points()
    assert d.angle == pytest.approx(world.camera("overhead").image_angle(tp["tool_shaft"], tp["tool_tip"]),
                                    abs=1e-12)
    frame = Frame("x", 0, 0.0, projections={"a": np.array([0.0, 0.0]), "b": np.array([0.0, 5.0])})
    d = ProjectedAxisDetector({"from_point": "a", "to_point": "b"}).detect(frame)
    assert d.angle == pytest.approx(np.pi / 2)
    np.testing.assert_array_equal(d.points, [[0.0, 0.0], [0.0, 5.0]])
    assert "projected_axis needs a projective camera" in det.detect(Frame("x", 0, 0.0)).reason
    with pytest.raises(ValueError, match="unknown point 'tip'"):
        ProjectedAxisDetector({"from_point": "tool_shaft", "to_point": "tip"}, ctx)
