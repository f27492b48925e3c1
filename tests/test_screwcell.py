"""Rendered EXP-2 screwdriving cell: the scene file validates, screws and tool are in both views at
30-150 degrees, rendered band and tip pixels lie where the ground truth projects them, the screw
model engages only on an aligned bit and drives the screw by pitch x turns, and a behavior tree
aligns the screwdriver and drives a screw on the rendered rig."""
from pathlib import Path

import cv2
import numpy as np
import pytest
import yaml

from uibvs_bt.interfaces import Robot, Spinner
from uibvs_bt.registry import default_registry
from uibvs_bt.rig import load_rig
from uibvs_bt.runner import run_task
from uibvs_bt.tree.spec import load_task
from uibvs_sim.models.camera import angle_between_optical_axes_deg, rotation_about_axis
from uibvs_sim.models.ur10 import angles_from_axis, axis_from_angles
from uibvs_sim.models.ur10_urdf import BAND_LINK, TIP_CONE_LINK
from uibvs_sim.plugins import RenderedUR10Robot
from uibvs_sim.worlds.screwcell import screwcell_world
from uibvs_sim.worlds.screws import DEFAULT_SCENE, ScrewModel, load_scene, screwdriving_world

ROOT = Path(__file__).resolve().parents[1]
RIG = ROOT / "rigs" / "screwcell_rendered_truth.yaml"
DT = 1 / 30


def settle(world, max_s=30.0):
    for _ in range(int(max_s / DT)):
        if world.is_settled():
            return
        world.advance(DT)
    raise AssertionError("arm did not settle")


def move_to(world, r):
    world.robot.command(np.asarray(r, dtype=float))
    settle(world)


def spin_for(world, rate, seconds):
    world.spin(rate)
    for _ in range(int(round(seconds / DT))):
        world.advance(DT)
    world.spin(0.0)
    settle(world)


def perpendicular(v):
    p = np.cross(v, [1.0, 0.0, 0.0])
    return p / np.linalg.norm(p)


def scene_dict():
    return yaml.safe_load(DEFAULT_SCENE.read_text())


# -- the scene file -----------------------------------------------------------------------------------
def test_scene_file_holds_the_cell_as_data():
    spec, source = load_scene(None)
    assert source == str(DEFAULT_SCENE)
    assert set(spec.screws) == {"screw1", "screw2", "screw3"}
    xy = np.array([s.position_xy_mm for s in spec.screws.values()])
    assert min(np.linalg.norm(a - b) for i, a in enumerate(xy) for b in xy[i + 1:]) > 50.0
    tilts = sorted(s.tilt_deg for s in spec.screws.values())
    assert tilts[-1] >= 15.0 and len(set(tilts)) == 3
    m = spec.screw_model
    assert (m.engage_position_tolerance_mm, m.engage_angle_tolerance_deg) == (0.5, 1.0)
    assert m.drive_depth_mm / m.pitch_mm == pytest.approx(3.0)
    assert spec.cameras.angle_deg == 90.0 and spec.screwdriver.band_rgb[2] > 200


@pytest.mark.parametrize("edit, message", [
    (lambda d: d["cameras"].update(angle_deg=170), "cameras.angle_deg"),
    (lambda d: d["screw_model"].update(drive_depth_mm=20.0), "screws.screw1: screw_model.drive_depth_mm 20.0"),
    (lambda d: d["platform"].update(colour=[1, 2, 3]), "platform.colour: Extra inputs"),
    (lambda d: d["screws"]["screw2"].update(position_xy_mm=[2000.0, 0.0]), "screw2.position_xy_mm"),
    (lambda d: d["screwdriver"].update(band_from_tip_mm=[70.0, 400.0]), "band_from_tip_mm"),
    (lambda d: d["screws"]["screw3"].update(tilt_deg=55.0), "screws.screw3.tilt_deg"),
    (lambda d: d.pop("light"), "light: Field required"),
])
def test_bad_scene_values_are_refused_with_the_key_and_the_reason(edit, message):
    data = scene_dict()
    edit(data)
    with pytest.raises(ValueError, match="invalid screwcell scene") as err:
        load_scene(data)
    assert message in str(err.value), str(err.value)


def test_missing_scene_file_and_bad_plugin_parameters_are_refused():
    with pytest.raises(ValueError, match="no file 'nope.yaml'.*screwcell"):
        load_scene("nope.yaml")
    with pytest.raises(ValueError, match="camera_angle_deg"):
        RenderedUR10Robot.Params.model_validate({"camera_angle_deg": 20})
    with pytest.raises(ValueError, match="extra"):
        RenderedUR10Robot.Params.model_validate({"noise_px": 1.0})
    assert all(f.description for f in RenderedUR10Robot.Params.model_fields.values())


# -- the rendered views -------------------------------------------------------------------------------
@pytest.mark.parametrize("angle", [30.0, 90.0, 150.0])
def test_every_screw_and_the_tool_are_visible_in_both_views(angle):
    w = screwcell_world(image_size=(320, 240), camera_angle_deg=angle)
    try:
        cams = list(w.cameras.values())
        assert angle_between_optical_axes_deg(*cams) == pytest.approx(angle, abs=1e-9)
        assert w.visibility_problems() == []
        for name in w.camera_names:
            w.render(name)
            proj = w.project(name)
            for screw in w.screw_states:
                head = w.body_mask(name, f"{screw}_head")
                assert head.sum() >= 15, (name, screw, int(head.sum()))        # not hidden by anything
                assert w.body_mask(name, f"{screw}_shank").sum() >= 4, (name, screw)
                v, u = np.nonzero(head)
                assert np.min(np.hypot(u - proj[f"{screw}_head"][0], v - proj[f"{screw}_head"][1])) < 1.5
            assert w.body_mask(name, "ur10", [BAND_LINK]).sum() >= 60, name
            assert w.body_mask(name, "ur10", [TIP_CONE_LINK]).sum() >= 3, name
    finally:
        w.close()


def blue(img):
    h = cv2.cvtColor(img, cv2.COLOR_RGB2HSV).astype(int)
    return (h[..., 0] >= 100) & (h[..., 0] <= 130) & (h[..., 1] > 120) & (h[..., 2] > 40)


def test_rendered_band_and_tip_lie_at_the_projected_ground_truth():
    """The blue band's pixel centroid is where tool_band projects, its long axis along the projected
    tool axis, and the tool's last pixels end at tool_tip. (A cylinder seen from above shows its
    near bottom rim below the axis end, so the band's centroid sits ~1 px towards the tip.)"""
    w = screwcell_world(image_size=(320, 240), seed=1)
    try:
        for pose in range(3):
            if pose:   # move the tool somewhere else in the start region, tilted differently
                r = w.arm.coordinates() + [25.0 * (-1) ** pose, -20.0, 10.0, 6.0 * (-1) ** pose, -5.0]
                move_to(w, r)
            for name in w.camera_names:
                img, proj = w.render(name), w.project(name)
                v, u = np.nonzero(blue(img))
                pts = np.column_stack([u, v]).astype(float)
                assert len(pts) > 100
                centroid = pts.mean(axis=0)
                assert np.linalg.norm(centroid - proj["tool_band"]) < 2.0, (pose, name, centroid - proj["tool_band"])
                axis = proj["tool_tip"] - proj["tool_shaft"]
                axis /= np.linalg.norm(axis)
                evals, evecs = np.linalg.eigh(np.cov((pts - centroid).T))
                assert np.degrees(np.arccos(abs(evecs[:, -1] @ axis))) < 3.0
                # the tool's pixels (shaft + tip) end at the projected tip, on its axis
                tool = w.body_mask(name, "ur10", ["screwdriver", TIP_CONE_LINK])
                tv, tu = np.nonzero(tool)
                rel = np.column_stack([tu, tv]) - proj["tool_tip"]
                end = np.argmax(rel @ axis)
                along, across = rel[end] @ axis, rel[end] @ np.array([-axis[1], axis[0]])
                assert -2.0 < along < 0.5 and abs(across) < 1.5, (pose, name, along, across)
    finally:
        w.close()


# -- the screw model ----------------------------------------------------------------------------------
@pytest.fixture(params=["bit", "wrist"])
def cell(request):
    """The rendered cell's world, without rendering (the screw model needs no images)."""
    data = scene_dict()
    data["screwdriver"]["spin_drive"] = request.param
    w = screwcell_world(data, image_size=(160, 120))
    yield w
    w.close()


def test_aligned_bit_engages_and_turning_drives_the_screw_home(cell):
    w, m = cell, cell.model
    start_head = w.screw_states["screw2"].head_mm.copy()
    axis = w.screw_states["screw2"].axis.copy()
    move_to(w, w.screw_r("screw2"))
    assert w.engaged_screw() == "screw2" and w.spin_refusal() == ""
    before = w.spin_angle_deg()
    spin_for(w, 180.0, 2.0)                     # 360 deg of command, plus run-up and run-down
    turned = w.spin_angle_deg() - before
    s = w.screw_states["screw2"]
    assert turned > 300.0
    assert s.depth_mm == pytest.approx(m.pitch_mm * turned / 360.0, rel=1e-9)
    np.testing.assert_allclose(s.head_mm, start_head - s.depth_mm * axis, atol=1e-9)   # along its own axis
    np.testing.assert_allclose(w.project("side")["screw2_head"], w.cameras["side"].project_ideal(s.head_mm)[0])
    assert w.engaged_screw() == "screw2"        # the arm followed the head
    assert w.engagement("screw2")[0] < 0.05
    gt = w.ground_truth()
    assert gt["screws"]["screw2"]["turns"] == pytest.approx(turned / 360.0)
    assert gt["screws"]["screw2"]["driven_home"] is False and gt["engaged_screw"] == "screw2"
    assert gt["screws"]["screw1"]["depth_mm"] == 0.0 and gt["screws"]["screw3"]["depth_mm"] == 0.0
    if w.spin_drive == "wrist":
        # wrist 3 turns within +-360 deg (the start leaves ~690 deg for tightening): it halts at
        # its limit before the screw is home, and says so
        w.spin(360.0)
        for _ in range(int(3.0 / DT)):
            w.advance(DT)
        assert w.arm.at_joint_limit and w.spin_refusal().startswith("wrist_3_joint at its joint limit")
        assert 0 < w.screw_states["screw2"].depth_mm < m.drive_depth_mm
        assert w.engagement("screw2")[0] < 0.05        # halted where it was, still seated
        return
    spin_for(w, 360.0, 2.0)                     # past home: the screw stops there
    s = w.screw_states["screw2"]
    assert s.depth_mm == pytest.approx(m.drive_depth_mm)
    assert w.ground_truth()["screws"]["screw2"]["driven_home"] is True
    assert w.ground_truth()["screws"]["screw2"]["turns"] == pytest.approx(m.turns_to_home)


def test_misaligned_tool_is_refused_with_the_reason_and_the_screw_stays(cell):
    w = cell
    s = w.screw_states["screw2"]
    head, axis = s.head_mm.copy(), s.axis.copy()
    side = perpendicular(axis)
    move_to(w, np.concatenate([head + 2.3 * side, angles_from_axis(-axis)]))
    assert w.spin_refusal() == "tip 2.3 mm from screw2 head (tolerance 0.5 mm)"
    tilted = rotation_about_axis(side, np.deg2rad(4.1)) @ -axis
    move_to(w, np.concatenate([head, angles_from_axis(tilted)]))
    assert w.spin_refusal() == "axis 4.1° off screw2 (tolerance 1°)"
    move_to(w, np.concatenate([head + 0.52 * side, angles_from_axis(-axis)]))    # just outside
    assert w.spin_refusal() == "tip 0.52 mm from screw2 head (tolerance 0.5 mm)"
    spin_for(w, 360.0, 1.0)                     # turning anyway does not drive it
    assert w.screw_states["screw2"].depth_mm == 0.0
    np.testing.assert_allclose(w.screw_states["screw2"].head_mm, head)
    move_to(w, np.concatenate([head + 0.4 * side, angles_from_axis(rotation_about_axis(side, np.deg2rad(0.8))
                                                                   @ -axis)]))       # inside both
    assert w.spin_refusal() == "" and w.engaged_screw() == "screw2"


def test_a_tool_passing_through_the_engagement_zone_without_turning_leaves_the_screw_exactly(cell):
    """Rounding noise in the spin reading (the wrist's spin angle integrates J q-dot) must not
    drive a screw that the tool only passes over: only a turn drives a screw."""
    w = cell
    s = w.screw_states["screw2"]
    head, axis = s.head_mm.copy(), s.axis.copy()
    side = perpendicular(axis)
    move_to(w, np.concatenate([head + 2.3 * side, angles_from_axis(-axis)]))
    ticks = iter(range(1, 10**6))
    w.spin_angle_deg = lambda: next(ticks) * 1e-15          # a reading that drifts by rounding noise
    tilted = rotation_about_axis(side, np.deg2rad(4.1)) @ -axis
    w.robot.command(np.concatenate([head, angles_from_axis(tilted)]))  # position arrives before the tilt
    passed_through = False
    for _ in range(int(30.0 / DT)):
        passed_through |= w.engaged_screw() == "screw2"
        w.advance(DT)
        if w.is_settled():
            break
    assert passed_through, "the move did not cross the engagement zone: the test checks nothing"
    assert s.depth_mm == 0.0
    np.testing.assert_array_equal(s.head_mm, head)


def test_screw_model_on_the_projective_ur10_world_and_the_wrist_limit():
    w = screwdriving_world(seed=0, model=ScrewModel(pitch_mm=1.0, drive_depth_mm=3.0))
    assert "mm from screw" in w.spin_refusal()
    move_to(w, w.screw_r("screw1"))
    assert w.spin_refusal() == ""
    spin_for(w, 120.0, 3.0)
    assert w.screw_states["screw1"].depth_mm == pytest.approx(w.spin_angle_deg() / 360.0, rel=1e-6)
    # wrist 3 has +-360 deg: keep turning and the arm halts at the limit, with the reason
    w.spin(180.0)
    for _ in range(int(12.0 / DT)):
        w.advance(DT)
        if w.arm.at_joint_limit:
            break
    assert w.arm.at_joint_limit
    assert w.spin_refusal().startswith("wrist_3_joint at its joint limit")


def test_rendered_robot_plugin_is_a_robot_that_spins():
    robot = RenderedUR10Robot({"image_size": [160, 120], "camera_angle_deg": 60})
    try:
        assert isinstance(robot, Robot) and isinstance(robot, Spinner)
        assert robot.coordinate_names == ("x", "y", "z", "alpha", "beta")
        assert robot.world.camera_angle_deg == 60.0
        assert "mm from screw" in robot.spin_refusal()
        robot.spin(90.0)
        robot.world.advance(0.5)
        assert robot.spin_angle_deg() > 0 and not robot.is_settled()
        robot.stop()
        for _ in range(30):
            robot.world.advance(DT)
        assert robot.is_settled()
    finally:
        robot.world.close()


# -- a behavior tree on the rendered rig --------------------------------------------------------------
TASK = """
task: drive_screw2
rig: {rig}
tree:
  sequence:
    children:
      - detect: {{detector: screw2_axis, output: "{{axis}}", frames: 1}}
      - orientation_servo: {{tool: tool_axis, goal: "{{axis}}", axes: [alpha, beta], tolerance_deg: 0.05}}
      - detect: {{detector: screw2_head, output: "{{head}}", frames: 1}}
      - point_servo: {{tool: tool_tip, goal: "{{head}}", axes: [x, y, z], tolerance_px: 0.05}}
      - orientation_servo: {{tool: tool_axis, goal: "{{axis}}", axes: [alpha, beta], tolerance_deg: 0.05}}
      - store_joints: {{label: screw2}}
      - turn_screw: {{angle_deg: 360, rate_deg_s: 180}}
"""


def test_tree_aligns_the_screwdriver_and_drives_a_screw_on_rendered_frames(tmp_path):
    task_file = tmp_path / "drive_screw2.yaml"
    task_file.write_text(TASK.format(rig=RIG))
    reg = default_registry()
    rig = load_rig(RIG, reg, {"robot.params.image_size": [160, 120]})
    spec = load_task(task_file, reg, rig.roles())
    seen = {}
    result = run_task(spec, rig, reg, out=tmp_path, seed=0, progress=None, max_ticks=1500,
                      on_tick=lambda tick, ctx: seen.setdefault("world", ctx.rig.robot.world))
    assert result.status == "succeeded", result.reason
    w = seen["world"]
    assert w.renders > 500                                     # it really ran on images
    truth = yaml.safe_load((result.run_dir / "ground_truth.yaml").read_text())["screws"]["screw2"]
    stored = result.stored["screw2"]["values"]
    tip = np.array([stored[k] for k in "xyz"])
    tool_axis = -np.array(truth["axis"])
    stored_axis = axis_from_angles(stored["alpha"], stored["beta"])
    assert np.linalg.norm(tip - np.array(truth["head_mm"])) < 0.3          # engage tolerance is 0.5 mm
    assert np.degrees(np.arccos(np.clip(stored_axis @ tool_axis, -1, 1))) < 0.2
    s = w.ground_truth()["screws"]["screw2"]
    assert 1.0 <= s["turns"] <= 1.1 and not s["driven_home"]   # one turn (+ the bit's run-down)
    np.testing.assert_allclose(s["head_mm"], np.array(truth["head_mm"]) - s["depth_mm"] * np.array(truth["axis"]),
                               atol=1e-9)
