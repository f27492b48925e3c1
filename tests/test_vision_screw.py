"""EXP-2 image-processing detectors on rendered screwdriving-cell frames (pybullet, 320x240 unless
said): screwdriver tip and shaft axis, screw head and screw axis against the projected ground
truth at camera angles 60/90/120 degrees, at start poses and with the tool aligned a few mm above
a screw (tip next to the head, shaft in front of it); not-found cases say why; bad parameters are
refused with the field and the reason; the image-detector rig matches the ground-truth rig."""
from pathlib import Path

import numpy as np
import pytest
from pydantic import ValidationError

from uibvs_bt.interfaces import Detection, Frame
from uibvs_bt.registry import default_registry
from uibvs_bt.rig import build_rig, load_rig
from uibvs_plugins.detectors.screw import ScrewAxis, ScrewHead
from uibvs_plugins.detectors.screwdriver import ScrewdriverTip, ShaftAxis
from uibvs_sim.worlds.screwcell import screwcell_world
from uibvs_sim.models.ur10 import angles_from_axis

ROOT = Path(__file__).resolve().parents[1]
DT = 1 / 30
SCREWS = ("screw1", "screw2", "screw3")


def settle(world, max_s=30.0):
    for _ in range(int(max_s / DT)):
        if world.is_settled():
            return
        world.advance(DT)
    raise AssertionError("arm did not settle")


def align_over(world, screw, height_mm, rng=None, tilt_deg=0.0):
    """Tool tip height_mm above the screw's head along its axis, the tool along the axis (± tilt)."""
    s = world.screw_states[screw]
    r = np.concatenate([s.head_mm + height_mm * s.axis, angles_from_axis(-s.axis)])
    if rng is not None:
        r = r + np.r_[rng.normal(0.0, 0.3, 3), rng.uniform(-tilt_deg, tilt_deg, 2)]
    world.robot.command(r)
    settle(world)


def frames(world):
    return {cam: Frame(cam, world.frame_index, world.time_s, world.render(cam), world.project(cam))
            for cam in world.camera_names}


def wrap_deg(a):
    return float(np.degrees((a + np.pi) % (2 * np.pi) - np.pi))


def truth_angle(proj, a, b):
    d = proj[b] - proj[a]
    return float(np.arctan2(d[1], d[0]))


def near_of(frame, screw, shift=(0.0, 0.0)):
    """`near` for one camera: the head's true position as image fractions, shifted by `shift` px."""
    h, w = frame.image.shape[:2]
    u, v = frame.projections[f"{screw}_head"] + np.asarray(shift)
    return {frame.camera: [float(u / (w - 1)), float(v / (h - 1))]}


def stats(errors):
    e = np.asarray(errors, float)
    return float(np.median(e)), float(np.max(e))


@pytest.fixture(scope="module")
def cells():
    """Rendered worlds by camera angle (seed = angle index), the tool at its start pose."""
    worlds = {ang: screwcell_world(image_size=(320, 240), seed=i, camera_angle_deg=ang)
              for i, ang in enumerate((60, 90, 120))}
    yield worlds
    for w in worlds.values():
        w.close()


# -- screwdriver -------------------------------------------------------------------------------------


@pytest.mark.parametrize("angle", [60, 90, 120])
def test_tip_and_shaft_axis_match_the_ground_truth(angle):
    """Start poses of 3 seeds and an aligned pose over each screw, both views: tip within 0.3 px
    (median) / 0.8 px (max), shaft angle within 0.1° / 0.5° of tool_tip → tool_shaft."""
    tip_err, ang_err = [], []
    tip, axis = ScrewdriverTip(), ShaftAxis()
    for seed in range(3):
        w = screwcell_world(image_size=(320, 240), seed=10 * angle + seed, camera_angle_deg=angle)
        try:
            for pose in ("start", SCREWS[seed]):
                if pose != "start":
                    align_over(w, pose, 3.0, np.random.default_rng(seed), tilt_deg=2.0)
                for cam, f in frames(w).items():
                    dt, da = tip.detect(f), axis.detect(f)
                    assert dt.found, (seed, pose, cam, dt.reason)
                    assert da.found, (seed, pose, cam, da.reason)
                    assert dt.points.shape == (1, 2) and da.points.shape == (2, 2)
                    tip_err.append(np.linalg.norm(dt.points[0] - f.projections["tool_tip"]))
                    ang_err.append(abs(wrap_deg(da.angle - truth_angle(f.projections, "tool_tip", "tool_shaft"))))
                    # points[0] is the band's tip-side end, and the angle is that of points[0] -> points[1]
                    d = da.points[1] - da.points[0]
                    assert abs(wrap_deg(np.arctan2(d[1], d[0]) - da.angle)) < 1e-6
                    assert np.linalg.norm(da.points[0] - f.projections["tool_band_lower"]) < 2.5
                    assert np.linalg.norm(da.points[1] - f.projections["tool_band_upper"]) < 2.5
                    assert 0.0 < dt.confidence <= 1.0 and 0.0 < da.confidence <= 1.0
        finally:
            w.close()
    (tm, tx), (am, ax) = stats(tip_err), stats(ang_err)
    print(f"\n{angle}°: tool tip {len(tip_err)} frames: median {tm:.3f} px, max {tx:.3f} px; "
          f"shaft angle median {am:.3f}°, max {ax:.3f}°")
    assert tm <= 0.3 and tx <= 0.8
    assert am <= 0.1 and ax <= 0.5


def test_aligned_tip_is_not_confused_with_the_head(cells):
    """Tool 1.5–5 mm above each screw head (tip right next to the head, shaft in front of the
    head): the tip is found at the tool's tip, nearer it than the head point, in both views."""
    w = cells[90]
    det, rng = ScrewdriverTip(), np.random.default_rng(5)
    worst = 0.0
    for screw in SCREWS:
        for height in (1.5, 5.0):
            align_over(w, screw, height, rng, tilt_deg=1.0)
            for cam, f in frames(w).items():
                d = det.detect(f)
                assert d.found, (screw, height, cam, d.reason)
                err = np.linalg.norm(d.points[0] - f.projections["tool_tip"])
                gap = np.linalg.norm(f.projections["tool_tip"] - f.projections[f"{screw}_head"])
                assert err < 0.8 and err < 0.5 * gap + 0.3, (screw, height, cam, err, gap)
                worst = max(worst, err)
    print(f"\naligned tip: max error {worst:.3f} px")


def test_tip_side_rule_and_explicit_tip_side(cells):
    """`auto` finds the tip at the end where the shaft stops after ~1.4 band lengths; `down`
    says so directly (the tip is lower in these views), `up` picks the flange side and finds no tip."""
    f = frames(cells[90])["side"]
    auto = ShaftAxis().fit(f)
    assert auto.tip_side_rule == "shaft end"
    down = ShaftAxis({"tip_side": "down"}).fit(f)
    np.testing.assert_allclose(down.tip, auto.tip)
    up = ScrewdriverTip({"tip_side": "up"}).detect(f)
    assert not up.found and "band lengths" in up.reason


# -- screws ------------------------------------------------------------------------------------------


@pytest.mark.parametrize("angle", [60, 90, 120])
def test_screw_head_and_axis_match_the_ground_truth(cells, angle):
    """All three screws in both views, the tool away and aligned over each screw (2.5 mm above,
    in front of the head): head point within 0.25 px (median) / 0.8 px (max), shank point 0.4 /
    1.0 px, screw angle (shank → head) 1.5° / 4° — at 320x240 a shank is 4 px wide and ~8 px
    long, which bounds the angle (see test_screw_axis_is_sharper_at_640x480)."""
    w = cells[angle]
    head_err, shank_err, ang_err = [], [], []
    for pose in ("start",) + SCREWS:
        if pose != "start":
            align_over(w, pose, 2.5)
        for cam, f in frames(w).items():
            for screw in SCREWS:
                near = near_of(f, screw, shift=(3.0, -2.0))          # an approximate position is enough
                dh, da = ScrewHead({"near": near}).detect(f), ScrewAxis({"near": near}).detect(f)
                assert dh.found, (pose, cam, screw, dh.reason)
                assert da.found, (pose, cam, screw, da.reason)
                np.testing.assert_allclose(da.points[1], dh.points[0])   # [shank, head]
                head_err.append(np.linalg.norm(dh.points[0] - f.projections[f"{screw}_head"]))
                shank_err.append(np.linalg.norm(da.points[0] - f.projections[f"{screw}_shank"]))
                ang_err.append(abs(wrap_deg(da.angle - truth_angle(f.projections, f"{screw}_shank",
                                                                   f"{screw}_head"))))
                d = da.points[1] - da.points[0]
                assert abs(wrap_deg(np.arctan2(d[1], d[0]) - da.angle)) < 1e-6
    (hm, hx), (sm, sx), (am, ax) = stats(head_err), stats(shank_err), stats(ang_err)
    print(f"\n{angle}°: {len(head_err)} screw views: head median {hm:.3f} / max {hx:.3f} px, shank "
          f"{sm:.3f} / {sx:.3f} px, axis angle {am:.2f} / {ax:.2f}°")
    assert hm <= 0.25 and hx <= 0.8
    assert sm <= 0.4 and sx <= 1.0
    assert am <= 1.5 and ax <= 4.0


def test_screw_axis_is_sharper_at_640x480():
    """Twice the resolution: the screw angle within 0.6° (median) / 1.5° (max), the head 0.2 px."""
    w = screwcell_world(image_size=(640, 480), seed=0, camera_angle_deg=90)
    try:
        ang_err, head_err = [], []
        for cam, f in frames(w).items():
            for screw in SCREWS:
                da = ScrewAxis({"near": near_of(f, screw)}).detect(f)
                assert da.found, (cam, screw, da.reason)
                ang_err.append(abs(wrap_deg(da.angle - truth_angle(f.projections, f"{screw}_shank",
                                                                   f"{screw}_head"))))
                head_err.append(np.linalg.norm(da.points[1] - f.projections[f"{screw}_head"]))
        (am, ax), (hm, _) = stats(ang_err), stats(head_err)
        print(f"\n640x480, 90°: screw axis angle median {am:.2f}°, max {ax:.2f}°; head median {hm:.3f} px")
        assert am <= 0.6 and ax <= 1.5 and hm <= 0.2
    finally:
        w.close()


def test_screws_are_told_apart_by_position_or_order(cells):
    """`near` picks the head nearest an approximate position; `index` + `order` the n-th head; both
    name the same screw; a `near` far from every head is not found, naming the distance."""
    f = frames(cells[90])["overhead"]
    heads = {s: f.projections[f"{s}_head"] for s in SCREWS}
    left_to_right = sorted(SCREWS, key=lambda s: heads[s][0])
    for i, screw in enumerate(left_to_right, start=1):
        by_index = ScrewHead({"index": i, "order": "left_to_right"}).detect(f)
        by_near = ScrewHead({"near": near_of(f, screw, shift=(-6.0, 5.0))}).detect(f)
        assert by_index.found and by_near.found
        np.testing.assert_allclose(by_index.points, by_near.points)
        assert np.linalg.norm(by_near.points[0] - heads[screw]) < 0.8
    top_to_bottom = sorted(SCREWS, key=lambda s: heads[s][1])
    last = ScrewHead({"index": 3, "order": "top_to_bottom"}).detect(f)
    assert np.linalg.norm(last.points[0] - heads[top_to_bottom[2]]) < 0.8
    far = ScrewHead({"near": {"overhead": [0.95, 0.05]}}).detect(f)
    assert not far.found and "no screw head within" in far.reason and "near.overhead" in far.reason
    other = ScrewHead({"near": {"side": [0.3, 0.7]}}).detect(f)
    assert not other.found and "no `near` position for camera 'overhead'" in other.reason
    many = ScrewHead({"index": 4}).detect(f)
    assert not many.found and "only 3 screw heads" in many.reason


# -- not found ---------------------------------------------------------------------------------------


def test_screwdriver_out_of_view_is_not_found_with_the_reason():
    w = screwcell_world(image_size=(320, 240), seed=0, camera_angle_deg=90)
    try:
        w.robot.command(w.arm.coordinates() + [0.0, 0.0, 150.0, 0.0, 0.0])   # band above the images
        settle(w)
        for cam, f in frames(w).items():
            for det in (ScrewdriverTip(), ShaftAxis()):
                d = det.detect(f)
                assert not d.found and d.points is None and d.angle is None
                assert "no marker-band pixels" in d.reason, d.reason
            # the screws are still found without the tool in view
            assert ScrewAxis({"near": near_of(f, "screw2")}).detect(f).found
    finally:
        w.close()


def test_tip_out_of_the_image_keeps_the_axis_but_not_the_tip(cells):
    """A frame cut off between the band and the tip (a narrower camera): the shaft runs out of
    the image on the tip's side — the axis is still measured, the tip is not found."""
    f = frames(cells[90])["side"]
    v_cut = int(round(0.5 * (f.projections["tool_band_lower"][1] + f.projections["tool_tip"][1])))
    cut = Frame(f.camera, f.index, f.time_s, np.ascontiguousarray(f.image[:v_cut]), f.projections)
    d = ScrewdriverTip().detect(cut)
    assert not d.found and "runs out of the image on the tip side" in d.reason, d.reason
    a = ShaftAxis().detect(cut)
    assert a.found
    assert abs(wrap_deg(a.angle - truth_angle(f.projections, "tool_tip", "tool_shaft"))) < 0.5


def test_screw_hidden_behind_the_holder_is_not_found():
    """The screwdriver's holder put between the side camera and screw1's head: that head is not
    found (the nearest head is another screw, too far from `near`); the other screws still are."""
    w = screwcell_world(image_size=(320, 240), seed=0, camera_angle_deg=90)
    try:
        cam = w.cameras["side"]
        head = w.screw_states["screw1"].head_mm
        ray = (cam.center_w - head) / np.linalg.norm(cam.center_w - head)
        holder = head + 500.0 * ray                       # holder centre ~220 mm above the tip
        w.robot.command(np.r_[holder - [0.0, 0.0, 220.0], 0.0, 0.0])
        settle(w)
        f = frames(w)["side"]
        assert w.body_mask("side", "screw1_head").sum() == 0          # really hidden
        for det in (ScrewHead, ScrewAxis):
            d = det({"near": near_of(f, "screw1")}).detect(f)
            assert not d.found and "no screw head within" in d.reason, d.reason
        for screw in ("screw2", "screw3"):
            assert ScrewAxis({"near": near_of(f, screw)}).detect(f).found
    finally:
        w.close()


def test_hidden_shank_fails_the_axis_but_not_the_head(cells):
    """Shank pixels painted over with the platform's colour (e.g. hidden by a washer): screw_axis
    is not found (no shank), screw_head still is, at the same head point within 0.6 px."""
    f = frames(cells[90])["side"]
    w = cells[90]
    img = f.image.copy()
    shank = w.body_mask("side", "screw2_shank")
    img[shank] = img[np.nonzero(~shank & w.body_mask("side", "platform"))][0]
    painted = Frame(f.camera, f.index, f.time_s, img, f.projections)
    near = near_of(f, "screw2")
    d = ScrewAxis({"near": near}).detect(painted)
    assert not d.found and "shank not visible" in d.reason, d.reason
    h = ScrewHead({"near": near}).detect(painted)
    assert h.found and np.linalg.norm(h.points[0] - f.projections["screw2_head"]) < 0.6


def test_frames_without_an_image_are_not_found_with_the_reason():
    f = Frame("side", 0, 0.0, None, {"tool_tip": np.array([1.0, 2.0])})
    for det in (ScrewdriverTip(), ShaftAxis(), ScrewHead({"index": 1}), ScrewAxis({"index": 1})):
        d = det.detect(f)
        assert isinstance(d, Detection) and not d.found and "needs an image" in d.reason
    grey = Frame("side", 0, 0.0, np.full((120, 160, 3), 200, np.uint8))
    assert "no marker-band pixels" in ShaftAxis().detect(grey).reason
    assert "no screw-head patch" in ScrewHead({"index": 1}).detect(grey).reason


# -- parameters --------------------------------------------------------------------------------------


@pytest.mark.parametrize("cls, params, message", [
    (ScrewHead, {}, "say which screw"),
    (ScrewAxis, {"near": {"side": [1.2, 0.5]}}, "near.side: expected fractions"),
    (ScrewHead, {"index": 0}, "greater than or equal to 1"),
    (ScrewHead, {"index": 1, "order": "clockwise"}, "left_to_right"),
    (ScrewHead, {"index": 1, "head_hsv_low": [40, 0, 0]}, "head_hsv_low must be ≤ head_hsv_high"),
    (ScrewHead, {"index": 1, "dome_height_mm": 5.0}, "dome_height_mm (5.0) must be below head_height_mm"),
    (ScrewAxis, {"index": 1, "shank_radius_mm": 8.0}, "shank_radius_mm (8.0) must be below head_radius_mm"),
    (ScrewAxis, {"index": 1, "exposed_mm": [20, 10]}, "exposed_mm: expected head_height_mm (4.5) < min < max"),
    (ScrewdriverTip, {"band_hsv_high": [200, 255, 255]}, "hue 200 outside 0–179"),
    (ScrewdriverTip, {"band_from_tip_mm": [120, 70]}, "band_from_tip_mm: expected 0 < low < high"),
    (ScrewdriverTip, {"tip_point_radius_mm": 4.0}, "tip_point_radius_mm (4.0) must be below shaft_radius_mm"),
    (ShaftAxis, {"tip_side": "left"}, "'auto', 'down' or 'up'"),
    (ShaftAxis, {"band_colour": [1, 2, 3]}, "Extra inputs are not permitted"),
])
def test_bad_parameters_are_refused_with_the_field_and_the_reason(cls, params, message):
    with pytest.raises(ValidationError) as err:
        cls(params)
    assert message in str(err.value), str(err.value)


def test_every_parameter_is_described():
    for cls in (ScrewdriverTip, ShaftAxis, ScrewHead, ScrewAxis):
        assert cls.__doc__ and "\n" not in cls.__doc__.strip()
        missing = [k for k, f in cls.Params.model_fields.items() if not f.description]
        assert not missing, (cls.__name__, missing)


# -- the rig -----------------------------------------------------------------------------------------


def test_image_rig_matches_the_ground_truth_rig():
    """rigs/screwcell_rendered.yaml: the truth rig's robot, cameras and detector names; on the same
    rendered frames every detector agrees with its ground-truth twin (points and angles)."""
    reg = default_registry()
    spec = load_rig(ROOT / "rigs" / "screwcell_rendered.yaml", reg)
    truth_spec = load_rig(ROOT / "rigs" / "screwcell_rendered_truth.yaml", reg)
    assert spec.roles() == truth_spec.roles()
    assert spec.data["robot"] == truth_spec.data["robot"] and spec.data["cameras"] == truth_spec.data["cameras"]
    rig, _ = build_rig(spec, reg, seed=0)
    truth = {name: reg.get("detectors", b.plugin).factory(b.params, None) for name, b in truth_spec.detectors.items()}
    try:
        for cam in rig.cameras.values():
            f = cam.grab()
            for name, det in rig.detectors.items():
                got, want = det.detect(f), truth[name].detect(f)
                assert got.found and want.found, (cam.name, name, got.reason)
                if name.endswith("_axis"):
                    limit = 0.5 if name == "tool_axis" else 4.0
                    assert abs(wrap_deg(got.angle - want.angle)) < limit, (cam.name, name)
                else:
                    assert np.linalg.norm(got.points[0] - want.points[0]) < 0.8, (cam.name, name)
    finally:
        rig.robot.world.close()


@pytest.mark.parametrize("off", [-5.0, -3.0, 3.0])
def test_tip_search_moves_when_the_rough_end_was_off(off):
    """The tip fit searches a few px around the rough end the band predicts; when the best fit is
    on the edge of that range (seen in EXP-2, seed 108: the overhead tip lost for 60 frames at the
    start of an approach, "not bracketed"), it moves the search instead of giving up — and finds
    the same tip as from the right start."""
    from uibvs_plugins.detectors.screwdriver import _fit_tip
    yy, xx = np.mgrid[0:100, 0:140]
    p0, t, w, ratio, s_tip = np.array([20.0, 50.3]), np.array([1.0, 0.0]), 4.0, 0.3, 60.4
    s, lat = xx - p0[0], np.abs(yy - p0[1])
    tool = (s <= s_tip) & (s >= -10) & (lat <= np.minimum(w, np.tan(np.radians(30)) * (s_tip - s) + ratio * w))
    right = _fit_tip(tool, p0, t, s_tip, w, ratio)
    assert "not bracketed" in _fit_tip(tool, p0, t, s_tip + off, w, ratio, shifts=0)
    moved = _fit_tip(tool, p0, t, s_tip + off, w, ratio)
    assert abs(moved[0] - right[0]) < 0.05 and abs(right[0] - s_tip) < 0.3
