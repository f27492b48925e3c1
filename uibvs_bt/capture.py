"""Live cameras: a grabber thread per camera keeps only the newest frame, with its capture time.

A real camera delivers frames on its own clock. If the tick loop read them itself it would either
wait for the camera (and fall behind when a tick is slow) or servo on a frame queued long ago. A
`FrameGrabber` reads the camera as fast as it delivers, keeps the newest frame and counts the
frames nobody took (dropped); `GrabbedCamera` is the `Camera` a rig plugin hands out, so the tree
always ticks on the newest frame of each camera. A stream that fails is reopened a bounded number
of times, then the camera raises `CameraLost` with the reason (the run ends, the robot stopped).

A camera plugin supplies two callables: `open()` returns a `read()` that blocks until the next
frame and returns `(image RGB uint8 H×W×3, capture time on time.monotonic())`, or None when the
stream ended or broke.
"""
from __future__ import annotations

import threading
import time
from dataclasses import dataclass
from typing import Callable, Optional

import numpy as np

from .interfaces import Frame

__all__ = ["FrameGrabber", "GrabbedCamera", "CameraLost", "FrameCounts"]

Reader = Callable[[], Optional[tuple[np.ndarray, float]]]


class CameraLost(RuntimeError):
    """The camera's stream broke and could not be reopened."""


@dataclass(frozen=True)
class FrameCounts:
    """What a grabber saw: frames captured, frames handed to the loop, frames overwritten unseen."""

    captured: int
    used: int
    dropped: int
    reconnects: int


class FrameGrabber:
    """Reads one camera on a daemon thread and keeps its newest frame (see the module docstring).

    `open()` is called on the thread (again after a failure, up to `max_reopen` times in a row,
    `reopen_delay_s` apart); a frame that arrives resets the count."""

    def __init__(self, name: str, open: Callable[[], Reader], max_reopen: int = 3,
                 reopen_delay_s: float = 0.5):
        if max_reopen < 0:
            raise ValueError(f"max_reopen: expected >= 0, got {max_reopen}")
        self.name = name
        self._open, self._max_reopen, self._delay = open, int(max_reopen), float(reopen_delay_s)
        self._cond = threading.Condition()
        self._newest: tuple[int, float, np.ndarray] | None = None    # (index, time, image)
        self._taken_index = -1
        self._captured = self._used = self._dropped = self._reconnects = 0
        self._error: str | None = None
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name=f"grab-{name}", daemon=True)

    # -- the loop's side ------------------------------------------------------------------
    def start(self) -> "FrameGrabber":
        self._thread.start()
        return self

    def stop(self, timeout_s: float = 2.0) -> None:
        self._stop.set()
        self._thread.join(timeout_s)

    def newest(self, wait_s: float = 0.0) -> tuple[int, float, np.ndarray] | None:
        """The newest frame (index, capture time, image), waiting up to `wait_s` for a first one;
        None when there is none yet. Raises CameraLost once the stream is given up."""
        with self._cond:
            if self._newest is None and self._error is None and wait_s > 0:
                self._cond.wait_for(lambda: self._newest is not None or self._error is not None, wait_s)
            if self._error is not None:
                raise CameraLost(f"camera {self.name}: {self._error}")
            if self._newest is not None and self._newest[0] != self._taken_index:
                self._taken_index = self._newest[0]
                self._used += 1
            return self._newest

    def counts(self) -> FrameCounts:
        with self._cond:
            return FrameCounts(self._captured, self._used, self._dropped, self._reconnects)

    # -- the thread -------------------------------------------------------------------------
    def _run(self) -> None:
        failures = 0
        while not self._stop.is_set():
            try:
                read = self._open()
            except Exception as exc:               # a device that is not there, a bad URL
                read, why = None, f"{type(exc).__name__}: {exc}"
            else:
                why = "the stream ended"
            while read is not None and not self._stop.is_set():
                try:
                    got = read()
                except Exception as exc:
                    got, why = None, f"{type(exc).__name__}: {exc}"
                if got is None:
                    break
                failures = 0
                self._keep(*got)
            if self._stop.is_set():
                return
            failures += 1
            if failures > self._max_reopen:
                with self._cond:
                    self._error = f"{why}; gave up after {self._max_reopen} reopen attempts"
                    self._cond.notify_all()
                return
            with self._cond:
                self._reconnects += 1
            self._stop.wait(self._delay)

    def _keep(self, image: np.ndarray, t: float) -> None:
        with self._cond:
            if self._newest is not None and self._newest[0] != self._taken_index:
                self._dropped += 1                 # overwritten before the loop took it
            self._newest = (self._captured, float(t), image)
            self._captured += 1
            self._cond.notify_all()


class GrabbedCamera:
    """The `Camera` of a live stream: `grab()` returns the newest frame at once (waiting at most
    `first_frame_s` for the very first one). The same frame grabbed twice keeps its timestamp, so
    the run's stale-frame watchdog sees that nothing new arrived. Frame times are seconds since
    `epoch` (a time.monotonic() value; the rig clock's start)."""

    def __init__(self, name: str, grabber: FrameGrabber, epoch: float | None = None,
                 first_frame_s: float = 5.0):
        self.name, self.grabber = name, grabber
        self.epoch = time.monotonic() if epoch is None else float(epoch)
        self._first_wait = float(first_frame_s)

    def grab(self) -> Frame:
        got = self.grabber.newest(wait_s=self._first_wait)
        self._first_wait = 0.0
        if got is None:
            return Frame(self.name, -1, float("nan"), None)         # the watchdog: not found
        index, t, image = got
        return Frame(self.name, index, t - self.epoch, image)

    def frame_counts(self) -> FrameCounts:
        return self.grabber.counts()

    def close(self) -> None:
        self.grabber.stop()
