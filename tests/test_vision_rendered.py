"""OpenCV EXP-1 detectors (uibvs_plugins.detectors) on rendered dissector frames (pybullet TinyRenderer),
against the scene's projected ground truth.

The renderer samples each pixel at its centre (no anti-aliasing) and shades the cone, blade and
forceps (one side lit, one dark); shadows on the tray are exact planar projections, half as
bright as the lit tray. Noise and blur are on, so these frames are harder than the synthetic
ones of test_vision_detectors.py. Bounds
carry a margin over what benchmarks/detectors.py measures (see its output in the detector docs).
"""
from __future__ import annotations

import numpy as np
import pytest

from uibvs_bt.interfaces import Frame
from uibvs_plugins.detectors.blade_centre import BladeCentre
from uibvs_plugins.detectors.cone_vertex import ConeVertex
from uibvs_plugins.detectors.taper_tip import TaperTip
from uibvs_sim.worlds.dissector import dissector_world

SIZE = (320, 240)
# (goal, tip offset from the goal in mm): up to ~1 mm around/above the goals, where the servo ends
# its approach; over the tray 1.5–2.5 mm up (the shadow servo's start)
TIPS = [("cone_vertex", (0.6, -0.4, 0.8)), ("cone_vertex", (-0.5, 0.7, 0.4)),
        ("blade_centre", (-0.5, 0.6, 0.5)), ("blade_centre", (0.4, 0.3, 1.0)),
        ("tray_point", (0.3, -0.4, 1.5)), ("tray_point", (-0.5, 0.2, 2.5))]


def _move(world, p):
    world.robot.command(np.round(world.stage.counts_for_tip_world(p)))
    for _ in range(200):
        world.advance(0.25)
        if world.robot.is_settled():
            return


@pytest.fixture(scope="module")
def frames():
    """Both cameras' frames (with ground truth) for each tip position, noise 2 and blur 0.7."""
    world = dissector_world(seed=3, image_size=SIZE, noise_std=2.0, blur_sigma=0.7)
    out = []
    for goal, off in TIPS:
        _move(world, world.points[goal] + np.asarray(off))
        for cam in world.camera_names:
            out.append((goal, Frame(cam, 0, 0.0, world.render(cam), world.project(cam))))
    world.close()
    return out


def _errors(frames, det, key, views=("overhead", "side"), goals=None):
    errs = []
    for goal, fr in frames:
        if fr.camera not in views or (goals and goal not in goals):
            continue
        d = det.detect(fr)
        assert d.found, (key, fr.camera, goal, d.reason)
        assert d.points.shape == (1, 2)
        errs.append(float(np.linalg.norm(d.points[0] - fr.projections[key])))
    e = np.array(errs)
    print(f"\n{key}: {len(e)} frames, median {np.median(e):.3f} px, max {e.max():.3f} px")
    return e


def test_cone_vertex_on_rendered_frames(frames):
    e = _errors(frames, ConeVertex({}), "cone_vertex")
    assert np.median(e) < 0.4 and e.max() < 1.0


def test_forceps_tip_on_rendered_frames(frames):
    """Both views at the cone and the blade; over the tray only the side view (the shadow servo's
    camera: overhead, the tip stands in the blade's shadow there)."""
    e = np.concatenate([_errors(frames, TaperTip({}), "tool_tip", goals=("cone_vertex", "blade_centre")),
                        _errors(frames, TaperTip({}), "tool_tip", views=("side",), goals=("tray_point",))])
    assert np.median(e) < 0.45 and e.max() < 1.3


def test_blade_top_edge_middle_on_rendered_frames(frames):
    e = _errors(frames, BladeCentre({}), "blade_centre", goals=("blade_centre", "tray_point"))
    assert np.median(e) < 0.4 and e.max() < 1.0


def test_blade_top_edge_middle_does_not_drift_with_resolution():
    """At 640×480 (the rig's settings otherwise: no noise, no blur) the blade's top and end faces,
    seen obliquely, are twice as many pixels wide as at 320×240: the outline's rough corners then
    cut them by more than the edge profiles reach, and the lit top face is wider than the profiles
    used to look. The middle of the top edge used to slide along it by ~1 px overhead and ~1.9 px
    in the side view here (the two views disagreed and the blade servo stalled)."""
    world = dissector_world(seed=0, image_size=(640, 480))
    try:
        for cam in world.camera_names:
            fr = Frame(cam, 0, 0.0, world.render(cam), world.project(cam))
            d = BladeCentre({}).detect(fr)
            assert d.found, (cam, d.reason)
            err = float(np.linalg.norm(d.points[0] - fr.projections["blade_centre"]))
            print(f"\nblade_centre at 640x480, {cam}: {err:.3f} px")
            assert err < 0.3, (cam, err)
    finally:
        world.close()


def test_shadow_tip_on_rendered_frames(frames):
    """Side view, tip 1.5–2.5 mm above the tray (planar shadows: the rendered shadow is exact)."""
    e = _errors(frames, TaperTip({"mode": "shadow"}), "tool_shadow", views=("side",), goals=("tray_point",))
    assert np.median(e) < 0.8 and e.max() < 1.5


def test_targets_out_of_view_are_not_found():
    """Turn the overhead camera away from the cone and blade and lift the tip out of the side view:
    nothing is invented."""
    world = dissector_world(seed=1, image_size=SIZE)
    try:
        cam = world.camera("overhead")
        cam.perturb(8.0, axis_cam=(1.0, 0.0, 0.0))          # look ~20 mm further up the tray
        fr = Frame("overhead", 0, 0.0, world.render("overhead"), world.project("overhead"))
        assert np.isnan(fr.projections["cone_vertex"]).any() or not (
            0 <= fr.projections["cone_vertex"][1] < SIZE[1])
        for det in (ConeVertex({}), BladeCentre({})):
            d = det.detect(fr)
            assert not d.found and d.points is None, d.reason
        _move(world, world.robot.tip_world() + [0.0, 0.0, 12.0])   # tip far above the side view
        side = Frame("side", 0, 0.0, world.render("side"), world.project("side"))
        assert not np.all(np.isfinite(side.projections["tool_tip"]))      # projected out of view
        for det in (TaperTip({}), TaperTip({"mode": "shadow"})):
            d = det.detect(side)
            assert not d.found and d.points is None, d.reason
    finally:
        world.close()


def test_blade_hidden_end_is_not_found():
    """Overhead view with the forceps shaft standing in front of one end of the blade: the middle
    of the top edge cannot be told, so it is reported not found rather than guessed from the
    visible part."""
    world = dissector_world(seed=1, image_size=SIZE)
    try:
        cam = world.camera("overhead")
        b = world.spec.blade
        yaw = np.deg2rad(b.yaw_deg)
        end = world.points["blade_centre"] - 0.5 * b.width_mm * np.array([np.cos(yaw), np.sin(yaw), 0.0])
        toward = cam.center_w - end                       # 3 mm from that end towards the camera
        toward[2] = 0.0
        _move(world, end + 3.0 * toward / np.linalg.norm(toward) + [0.0, 0.0, 1.0])
        fr = Frame("overhead", 0, 0.0, world.render("overhead"), world.project("overhead"))
        assert np.all(np.isfinite(fr.projections["blade_centre"]))    # the point itself is in view
        d = BladeCentre({}).detect(fr)
        assert not d.found and d.points is None
        assert "side" in d.reason and "hidden" in d.reason
    finally:
        world.close()


def test_shadow_tip_hidden_under_the_tool_is_not_found():
    """Within ~0.2 mm of contact the forceps hides its shadow's tip in the side view: the shadow
    is reported not found — its far (flat) end must not pass for the tip. Higher up it is found."""
    world = dissector_world(seed=3, image_size=SIZE)
    try:
        tray = world.points["tray_point"]
        det = TaperTip({"mode": "shadow"})
        _move(world, tray + [0.0, 0.0, 0.05])
        fr = Frame("side", 0, 0.0, world.render("side"), world.project("side"))
        d = det.detect(fr)
        assert not d.found and "hidden" in d.reason, (d.points, d.reason)
        _move(world, tray + [0.0, 0.0, 1.0])
        fr = Frame("side", 1, 0.0, world.render("side"), world.project("side"))
        d = det.detect(fr)
        assert d.found and np.linalg.norm(d.points[0] - fr.projections["tool_shadow"]) < 1.0
    finally:
        world.close()
