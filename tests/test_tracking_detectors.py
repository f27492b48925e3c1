"""The OpenCV detectors that report their support (taper_tip in colour mode, cone_vertex,
blade_centre) mean it: on a crop of the frame that holds their support (grown by the tracking
window's margin) they find exactly what they find on the whole frame — so tracking windows change
the cost of a detection, not its result. (The shadow, the screwdriver and the screws report none:
their masks and fits read the whole frame; they run on the full frame.)"""
from __future__ import annotations

import numpy as np
import pytest

from uibvs_bt.interfaces import Frame
from uibvs_bt.tracking import DEFAULT_MARGIN_PX, TrackingWindows, clip_box, shifted
from uibvs_plugins.detectors.blade_centre import BladeCentre
from uibvs_plugins.detectors.cone_vertex import ConeVertex
from uibvs_plugins.detectors.taper_tip import TaperTip


def _settle(world, max_steps: int = 400) -> None:
    for _ in range(max_steps):
        world.advance(1 / 30)
        if world.robot.is_settled():
            return
    raise RuntimeError("did not settle")


@pytest.fixture(scope="module")
def dissector_frames():
    """Both cameras with the forceps tip near the cone, near the blade and above the tray."""
    from uibvs_sim.worlds.dissector import dissector_world

    world = dissector_world(seed=5, image_size=(320, 240))
    pts = world.points
    out = {}
    try:
        for label, p in (("cone", pts["cone_vertex"] + [0.6, -0.4, 1.2]),
                         ("blade", pts["blade_centre"] + [-0.5, 0.7, 1.0]),
                         ("tray", pts["tray_point"] + [0.3, -0.2, world.tray_z_mm + 1.2 - pts["tray_point"][2]])):
            world.robot.command(np.round(world.stage.counts_for_tip_world(np.asarray(p, float))))
            _settle(world)
            out[label] = [Frame(n, world.frame_index, world.time_s, world.render(n), world.project(n))
                          for n in world.camera_names]
    finally:
        world.close()
    return out


def _same_on_a_crop(det, frame: Frame) -> None:
    full = det.detect(frame)
    assert full.found, full.reason
    assert full.support is not None, f"{type(det).__name__} reports no support"
    h, w = frame.image.shape[:2]
    x0, y0, x1, y1 = full.support
    assert 0 <= x0 < x1 <= w and 0 <= y0 < y1 <= h, full.support
    m = DEFAULT_MARGIN_PX
    box = clip_box((x0 - m, y0 - m, x1 + m, y1 + m), w, h)
    crop = frame.crop(box)
    got = shifted(det.detect(crop), crop.origin)
    assert got.found, got.reason
    np.testing.assert_allclose(got.points, full.points, atol=1e-6)
    if full.angle is not None:
        assert abs(got.angle - full.angle) < 1e-9
    assert got.support == full.support


@pytest.mark.parametrize("name, make, scenes", [
    ("taper_tip", lambda: TaperTip({}), ("cone", "blade", "tray")),
    ("cone_vertex", lambda: ConeVertex({}), ("blade", "tray")),
    ("blade_centre", lambda: BladeCentre({}), ("cone", "tray")),
])
def test_dissector_detectors_find_the_same_on_a_crop_of_their_support(dissector_frames, name, make, scenes):
    det = make()
    for scene in scenes:
        for frame in dissector_frames[scene]:
            _same_on_a_crop(det, frame)


def test_the_shadow_is_always_looked_for_in_the_full_frame(dissector_frames):
    """Its mask compares pixels with the surface brightness over the whole frame: no support."""
    det = TaperTip({"mode": "shadow"})
    side = next(f for f in dissector_frames["tray"] if f.camera == "side")
    d = det.detect(side)
    assert d.found and d.support is None


def test_a_run_of_frames_is_tracked_in_windows(dissector_frames):
    """The same frames twice in a row (the tool at rest): the second look is a window's."""
    windows = TrackingWindows()
    det = TaperTip({})
    frames = dissector_frames["cone"]
    first = windows.detect("forceps_tip", det, frames)
    again = windows.detect("forceps_tip", det, frames)
    for a, b in zip(first, again):
        np.testing.assert_allclose(a.points, b.points, atol=1e-6)
    assert windows.summary()["forceps_tip"] == {"windowed": 2, "recovered": 0, "full": 2}
