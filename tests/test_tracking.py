"""Tracking windows (uibvs_bt.tracking): after a first full-frame detection a detector looks in a
window around its last result; a miss or a cut result is redone on the full frame in the same
tick; a window never reports a feature outside itself (and so never outside the image)."""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from uibvs_bt.interfaces import Detection, Frame
from uibvs_bt.tracking import TrackingWindow, TrackingWindows, clip_box, support_fits

W, H = 160, 120


def blob_image(x: int, y: int, size: int = 6) -> np.ndarray:
    """A black image with one white square whose top-left pixel is (x, y) (clipped to the image)."""
    img = np.zeros((H, W, 3), np.uint8)
    img[max(y, 0):max(y + size, 0), max(x, 0):max(x + size, 0)] = 255
    return img


class BlobDetector:
    """Test double: the centroid of the white pixels, its support their box grown by 2 px.

    `offset_px` moves the reported point (a detector that extrapolates past what it saw);
    `calls` records the size of every image it was given."""

    def __init__(self, offset_px: float = 0.0, support: bool = True):
        self.offset_px, self.with_support = offset_px, support
        self.calls: list[tuple[int, int]] = []

    def detect(self, frame: Frame) -> Detection:
        img = frame.image
        self.calls.append((img.shape[1], img.shape[0]))
        ys, xs = np.nonzero(img[..., 0] > 128)
        if len(xs) == 0:
            return Detection.not_found("no white pixels")
        p = np.array([[xs.mean() + self.offset_px, ys.mean()]])
        h, w = img.shape[:2]
        support = (max(int(xs.min()) - 2, 0), max(int(ys.min()) - 2, 0),
                   min(int(xs.max()) + 3, w), min(int(ys.max()) + 3, h))
        return Detection(True, p, support=support if self.with_support else None)


def frame(img: np.ndarray, index: int = 0, camera: str = "cam") -> Frame:
    return Frame(camera, index, index / 30.0, img)


def test_a_tracked_blob_is_found_in_a_window_with_the_full_frame_result():
    det, windows = BlobDetector(), TrackingWindows(margin_px=8)
    for k in range(12):
        x, y = 20 + 3 * k, 30 + 2 * k
        f = frame(blob_image(x, y), k)
        got = windows.detect("blob", det, [f])[0]
        full = det.detect(f)
        assert got.found
        np.testing.assert_allclose(got.points, full.points, atol=1e-9)
        assert got.support == full.support
    counts = windows.summary()["blob"]
    assert counts == {"windowed": 11, "recovered": 0, "full": 1}
    # the windowed calls looked at crops, far smaller than the image
    window_calls = det.calls[2::2]                       # every other call is the test's full frame
    assert all(w * h < 0.2 * W * H for w, h in window_calls)


def test_a_target_that_leaves_the_window_is_recovered_from_the_full_frame_in_the_same_tick():
    det, windows = BlobDetector(), TrackingWindows(margin_px=8)
    windows.detect("blob", det, [frame(blob_image(20, 20), 0)])
    windows.detect("blob", det, [frame(blob_image(21, 20), 1)])
    jumped = windows.detect("blob", det, [frame(blob_image(120, 90), 2)])[0]   # far outside the window
    assert jumped.found
    np.testing.assert_allclose(jumped.points, [[122.5, 92.5]], atol=1e-9)
    assert windows.summary()["blob"] == {"windowed": 1, "recovered": 1, "full": 1}
    # and the next frame is windowed around the new place
    again = windows.detect("blob", det, [frame(blob_image(121, 90), 3)])[0]
    np.testing.assert_allclose(again.points, [[123.5, 92.5]], atol=1e-9)
    assert windows.summary()["blob"]["windowed"] == 2


def test_a_lost_target_forgets_the_window_and_is_looked_for_in_the_full_frame():
    det, windows = BlobDetector(), TrackingWindows()
    windows.detect("blob", det, [frame(blob_image(40, 40), 0)])
    gone = windows.detect("blob", det, [frame(np.zeros((H, W, 3), np.uint8), 1)])[0]
    assert not gone.found and gone.reason == "no white pixels"
    assert windows.window("blob", "cam").box(W, H) is None          # forgotten
    back = windows.detect("blob", det, [frame(blob_image(100, 10), 2)])[0]
    np.testing.assert_allclose(back.points, [[102.5, 12.5]], atol=1e-9)
    assert windows.summary()["blob"] == {"windowed": 0, "recovered": 1, "full": 2}


def test_a_result_cut_by_the_window_edge_is_redone_on_the_full_frame():
    """A long bar: the window around its first end cannot hold the whole bar once it grows."""
    det, windows = BlobDetector(), TrackingWindows(margin_px=4)
    img = np.zeros((H, W, 3), np.uint8)
    img[50:54, 30:36] = 255
    windows.detect("bar", det, [frame(img, 0)])
    img2 = img.copy()
    img2[50:54, 30:110] = 255                           # now 80 px long: cut by the window
    got = windows.detect("bar", det, [frame(img2, 1)])[0]
    np.testing.assert_allclose(got.points, det.detect(frame(img2)).points, atol=1e-9)
    assert windows.summary()["bar"]["recovered"] == 1


def test_a_windowed_point_outside_the_window_is_not_reported():
    """A detector that extrapolates its point 40 px past what it saw: from a window that point
    is refused and the full frame's own answer is returned instead."""
    det, windows = BlobDetector(offset_px=40.0), TrackingWindows(margin_px=8)
    windows.detect("blob", det, [frame(blob_image(60, 60), 0)])
    got = windows.detect("blob", det, [frame(blob_image(61, 60), 1)])[0]
    assert windows.summary()["blob"]["recovered"] == 1
    np.testing.assert_allclose(got.points, [[61 + 2.5 + 40.0, 62.5]], atol=1e-9)


def test_a_detector_without_support_always_runs_on_the_full_frame():
    det, windows = BlobDetector(support=False), TrackingWindows()
    for k in range(3):
        windows.detect("blob", det, [frame(blob_image(30 + k, 30), k)])
    assert det.calls == [(W, H)] * 3
    assert windows.summary()["blob"] == {"windowed": 0, "recovered": 0, "full": 3}


def test_windows_are_per_camera():
    det, windows = BlobDetector(), TrackingWindows(margin_px=8)
    a = frame(blob_image(10, 10), 0, "left")
    b = frame(blob_image(130, 100), 0, "right")
    windows.detect("blob", det, [a, b])
    got = windows.detect("blob", det, [frame(blob_image(11, 10), 1, "left"),
                                       frame(blob_image(131, 100), 1, "right")])
    np.testing.assert_allclose(got[0].points, [[13.5, 12.5]], atol=1e-9)
    np.testing.assert_allclose(got[1].points, [[133.5, 102.5]], atol=1e-9)
    assert windows.summary()["blob"] == {"windowed": 2, "recovered": 0, "full": 2}


def test_disabled_windows_never_crop():
    det, windows = BlobDetector(), TrackingWindows(enabled=False)
    for k in range(3):
        windows.detect("blob", det, [frame(blob_image(30 + k, 30), k)])
    assert det.calls == [(W, H)] * 3


def test_a_crop_knows_where_it_lies():
    img = np.arange(H * W * 3, dtype=np.uint8).reshape(H, W, 3)
    f = Frame("cam", 4, 0.5, img, {"tip": np.array([50.0, 40.0])})
    c = f.crop((30, 20, 90, 70))
    assert c.image.shape == (50, 60, 3) and c.origin == (30, 20) and c.full_size == (W, H)
    assert np.shares_memory(c.image, img)                              # a view, not a copy
    np.testing.assert_array_equal(c.image, img[20:70, 30:90])
    np.testing.assert_allclose(c.projections["tip"], [20.0, 20.0])     # in the crop's pixels
    cc = c.crop((5, 5, 20, 20))
    assert cc.origin == (35, 25) and cc.full_size == (W, H)


@settings(max_examples=300, deadline=None)
@given(x0=st.integers(-50, W + 50), y0=st.integers(-50, H + 50), w=st.integers(0, 200),
       h=st.integers(0, 200), dx=st.floats(-300, 300), dy=st.floats(-300, 300),
       margin=st.floats(0, 50))
def test_a_window_box_always_lies_in_the_image(x0, y0, w, h, dx, dy, margin):
    win = TrackingWindow(margin, (x0, y0, x0 + w, y0 + h), np.zeros(2), np.array([dx, dy]))
    box = win.box(W, H)
    if box is not None:
        bx0, by0, bx1, by1 = box
        assert 0 <= bx0 < bx1 <= W and 0 <= by0 < by1 <= H


@settings(max_examples=200, deadline=None)
@given(x=st.integers(-8, W + 2), y=st.integers(-8, H + 2), steps=st.lists(
    st.tuples(st.integers(-30, 30), st.integers(-30, 30)), min_size=1, max_size=6),
    offset=st.sampled_from([0.0, 5.0, 40.0]))
def test_a_windowed_result_is_inside_its_window_or_is_the_full_frame_result(x, y, steps, offset):
    """Whatever the blob does (touching or leaving the image, jumping), a detection from the
    windows is either the full frame's own result or lies in the window, inside the image."""
    det, windows = BlobDetector(offset_px=offset), TrackingWindows(margin_px=6)
    for k, (sx, sy) in enumerate([(0, 0)] + steps):
        x, y = x + sx, y + sy
        f = frame(blob_image(x, y), k)
        box = windows.window("blob", "cam").box(W, H)
        before = dict(windows.summary().get("blob", {}))
        got = windows.detect("blob", det, [f])[0]
        full = det.detect(f)
        assert got.found == full.found
        if not got.found:
            continue
        windowed = windows.summary()["blob"]["windowed"] > before.get("windowed", 0)
        if windowed:
            bx0, by0, bx1, by1 = box
            p = got.points[0]
            assert bx0 <= p[0] <= bx1 - 1 and by0 <= p[1] <= by1 - 1
            assert 0 <= p[0] <= W - 1 and 0 <= p[1] <= H - 1
            np.testing.assert_allclose(got.points, full.points, atol=1e-9)
        else:
            np.testing.assert_allclose(got.points, full.points, atol=1e-9)


def test_support_fits_allows_the_image_border_only():
    assert support_fits((0, 10, 20, 30), (0, 5, 40, 40), W, H)          # at the image's left edge
    assert not support_fits((5, 10, 20, 30), (5, 5, 40, 40), W, H)      # at the window's inner edge
    assert support_fits((6, 10, 20, 30), (5, 5, 40, 40), W, H)
    assert support_fits((100, 10, W, 30), (90, 5, W, 40), W, H)
    assert clip_box((-5, -5, 10, 10), W, H) == (0, 0, 10, 10)
    assert clip_box((W + 1, 0, W + 5, 10), W, H) is None


@pytest.mark.parametrize("bad", [np.nan, np.inf])
def test_a_non_finite_result_forgets_the_window(bad):
    win = TrackingWindow()
    win.found(Detection(True, np.array([[bad, 3.0]]), support=(0, 0, 10, 10)))
    assert win.box(W, H) is None


def test_two_roles_with_the_same_window_share_one_crop():
    """Detectors that share a fit per image (a tool's tip and axis) are given the same crop object."""
    seen = []

    class Recorder(BlobDetector):
        def detect(self, frame):
            seen.append(frame.image)
            return super().detect(frame)

    windows = TrackingWindows(margin_px=8)
    tip, axis = Recorder(), Recorder()
    f0 = frame(blob_image(50, 50), 0)
    windows.detect("tip", tip, [f0])
    windows.detect("axis", axis, [f0])
    seen.clear()
    f1 = frame(blob_image(50, 50), 1)
    windows.detect("tip", tip, [f1])
    windows.detect("axis", axis, [f1])
    assert len(seen) == 2 and seen[0] is seen[1] and seen[0].shape[0] < H
