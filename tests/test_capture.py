"""Live cameras: the grabber thread keeps the newest frame and counts what the loop never took;
a broken stream is reopened a bounded number of times, then the camera is lost with the reason;
a wall clock counts late ticks; a run reports both in result.yaml."""
from __future__ import annotations

import threading
import time
from pathlib import Path

import numpy as np
import pytest

from uibvs_bt.capture import CameraLost, FrameGrabber, GrabbedCamera
from uibvs_bt.interfaces import WallClock
from uibvs_bt.record import load_run
from uibvs_bt.registry import default_registry
from uibvs_bt.rig import load_rig
from uibvs_bt.runner import run_task
from uibvs_bt.tree.spec import load_task

ROOT = Path(__file__).resolve().parents[1]


class ThreadedTestCamera:
    """A test double of a camera device: delivers numbered frames at `rate_hz` on the grabber's
    thread; each image carries its own number in pixel (0, 0) so a test can tell frames apart."""

    def __init__(self, rate_hz: float, frames: int | None = None, fail_opens: int = 0):
        self.period = 1.0 / rate_hz
        self.frames, self.fail_opens = frames, fail_opens
        self.opens = 0
        self.delivered = 0

    def open(self):
        self.opens += 1
        if self.opens <= self.fail_opens:
            raise OSError("device busy")
        next_t = time.monotonic()

        def read():
            nonlocal next_t
            if self.frames is not None and self.delivered >= self.frames:
                return None                                   # the stream ends
            next_t += self.period
            time.sleep(max(0.0, next_t - time.monotonic()))
            img = np.zeros((4, 4, 3), np.uint8)
            img[0, 0] = self.delivered % 256
            self.delivered += 1
            return img, time.monotonic()
        return read


def test_grabber_keeps_the_newest_frame_and_counts_the_dropped_ones():
    cam = ThreadedTestCamera(rate_hz=200)
    grabber = FrameGrabber("test", cam.open).start()
    try:
        live = GrabbedCamera("test", grabber)
        clock = WallClock(1 / 30)
        seen = []
        for _ in range(20):
            f = live.grab()
            assert f.image is not None
            seen.append((f.index, f.time_s))
            # newest: the frame was captured within a few source periods of now
            assert time.monotonic() - (live.epoch + f.time_s) < 0.2
            clock.wait_next()
    finally:
        grabber.stop()
    indices = [i for i, _ in seen]
    assert all(b > a for a, b in zip(indices, indices[1:]))       # always newer: 200 Hz vs 30 Hz
    c = grabber.counts()
    assert c.used == 20
    # every captured frame was either used, dropped, or is the newest one not yet taken
    assert c.captured - 1 <= c.used + c.dropped <= c.captured
    assert c.dropped > c.used                                    # ~6 frames arrive per tick


def test_the_same_frame_twice_keeps_its_timestamp_so_the_watchdog_sees_it_is_stale():
    cam = ThreadedTestCamera(rate_hz=5)
    grabber = FrameGrabber("slow", cam.open).start()
    try:
        live = GrabbedCamera("slow", grabber)
        a = live.grab()
        b = live.grab()                     # at once: no new frame from a 5 Hz camera
        assert (a.index, a.time_s) == (b.index, b.time_s)
        assert grabber.counts().used == 1   # a frame counts as used once
    finally:
        grabber.stop()


def test_a_broken_stream_is_reopened_then_given_up_with_the_reason():
    cam = ThreadedTestCamera(rate_hz=100, frames=3, fail_opens=0)
    grabber = FrameGrabber("flaky", cam.open, max_reopen=2, reopen_delay_s=0.01).start()
    live = GrabbedCamera("flaky", grabber)
    live.grab()
    deadline = time.monotonic() + 5
    with pytest.raises(CameraLost, match="camera flaky: the stream ended; gave up after 2 reopen attempts"):
        while time.monotonic() < deadline:
            live.grab()
            time.sleep(0.01)
    assert cam.opens == 3 and grabber.counts().reconnects == 2


def test_a_device_that_fails_to_open_then_works_is_reconnected():
    cam = ThreadedTestCamera(rate_hz=100, fail_opens=2)
    grabber = FrameGrabber("busy", cam.open, max_reopen=3, reopen_delay_s=0.01).start()
    try:
        f = GrabbedCamera("busy", grabber, first_frame_s=5).grab()
        assert f.image is not None and grabber.counts().reconnects == 2
    finally:
        grabber.stop()


def test_no_frame_yet_is_a_frame_without_a_timestamp_not_a_hang():
    never = threading.Event()

    def open_silent():
        return lambda: (never.wait(10), None)[1]
    grabber = FrameGrabber("silent", open_silent).start()
    t0 = time.monotonic()
    f = GrabbedCamera("silent", grabber, first_frame_s=0.2).grab()
    assert f.image is None and np.isnan(f.time_s) and time.monotonic() - t0 < 2
    never.set()
    grabber.stop()


def test_wall_clock_counts_late_ticks():
    clock = WallClock(0.05)
    clock.wait_next()
    time.sleep(0.15)                        # a tick three periods long
    clock.wait_next()
    clock.wait_next()
    assert clock.late_ticks == 1


def test_a_run_reports_late_ticks_and_frame_counts_in_result_yaml(tmp_path):
    """A rig whose clock and camera are live (doubles over the projective rig: a wall clock's
    late-tick count and a grabber's frame counts) has them in result.yaml's summary."""
    reg = default_registry()
    rig = load_rig(ROOT / "rigs/projective_stage.yaml", reg)
    task = load_task(ROOT / "tasks/calibrate_points.yaml", reg, rig.roles())
    grabbers = []

    def on_rig(r):
        r.clock.late_ticks = 0              # the simulated clock never runs late; a live one counts
        cam = next(iter(r.cameras.values()))
        grabber = FrameGrabber("extra", ThreadedTestCamera(rate_hz=100).open).start()
        grabbers.append(grabber)
        cam.frame_counts = grabber.counts
        cam.close = grabber.stop
    result = run_task(task, rig, reg, run_dir=tmp_path / "run", seed=1, progress=None, max_ticks=20,
                      on_rig=on_rig, plots=False)
    summary = load_run(result.run_dir).result["summary"]
    assert summary["late_ticks"] == 0
    (name, counts), = summary["frames"].items()
    assert set(counts) == {"captured", "used", "dropped", "reconnects"} and counts["captured"] > 0
    assert not grabbers[0]._thread.is_alive()           # the run closed the live camera
