"""`opencv_capture`: a live camera through `cv2.VideoCapture` — a device index, a video file, a URL
or a GStreamer pipeline — behind the core's grabber thread (`uibvs_bt.capture`), so the tree
always ticks on the newest frame and a slow tick never queues old ones.

Settings (width, height, fps, exposure, autofocus) are requests that a driver may refuse or
round without saying so; a servo tuned for 640×480 at 30 Hz that silently gets 1280×720 at 10 Hz
behaves differently. So every requested setting is read back (`cap.get`) after opening and the
camera logs one line naming what was applied and what was refused (a warning when anything was
refused); the same report is `camera.settings`.

Every frame is checked (uint8, 3 channels, the size read back at the first open) and converted
BGR → RGB. A frame that fails the check raises `BadFrame`, which the grabber treats like a broken
stream: it is reopened up to `max_reopen` times, then the camera raises `CameraLost` with that
reason (a camera whose image size changes mid-run would break every pixel tolerance and window).

A video file plays like a camera: at its own frame rate, resuming where it stopped when it is
reopened; its end is a `CameraLost` ('end of video file … after N frames'). For a frame-exact,
reproducible replay use `video_file` instead.
"""
from __future__ import annotations

import glob
import logging
import math
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

import cv2
import numpy as np
from pydantic import BaseModel, ConfigDict, Field, NonNegativeInt, PositiveFloat, PositiveInt

from uibvs_bt.capture import FrameGrabber, GrabbedCamera
from uibvs_bt.interfaces import RigContext, validate_params

log = logging.getLogger(__name__)

BACKENDS = {"any": cv2.CAP_ANY, "v4l2": cv2.CAP_V4L2, "ffmpeg": cv2.CAP_FFMPEG, "gstreamer": cv2.CAP_GSTREAMER}
SETTINGS = {"width": cv2.CAP_PROP_FRAME_WIDTH, "height": cv2.CAP_PROP_FRAME_HEIGHT, "fps": cv2.CAP_PROP_FPS,
            "exposure": cv2.CAP_PROP_EXPOSURE, "autofocus": cv2.CAP_PROP_AUTOFOCUS}


class BadFrame(ValueError):
    """A frame whose size or type is not the camera's (not uint8 H×W×3, or another size)."""


def describe_image(image) -> str:
    if not isinstance(image, np.ndarray):
        return f"a {type(image).__name__}, not an image"
    h, w = image.shape[:2] if image.ndim >= 2 else (image.size, 1)
    channels = image.shape[2] if image.ndim == 3 else 1
    return f"{w}×{h} px, {channels} channel{'s' * (channels != 1)}, {image.dtype}"


def checked_rgb(bgr, size: tuple[int, int] | None, what: str) -> np.ndarray:
    """The RGB uint8 copy of an OpenCV (BGR) image, or BadFrame naming `what` when it is not
    uint8 with 3 channels or not `size` = (width, height) (None: any size)."""
    ok = (isinstance(bgr, np.ndarray) and bgr.dtype == np.uint8 and bgr.ndim == 3 and bgr.shape[2] == 3
          and (size is None or (bgr.shape[1], bgr.shape[0]) == tuple(size)))
    if not ok:
        want = f"{size[0]}×{size[1]} px" if size else "an image"
        raise BadFrame(f"{what} is {describe_image(bgr)}, expected {want}, 3 channels, uint8")
    return cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)


def video_backends() -> list[str]:
    """The video I/O backends this OpenCV build can use (e.g. ['CV_IMAGES', 'CV_MJPEG', 'FFMPEG', 'V4L2'])."""
    reg = cv2.videoio_registry
    return sorted({reg.getBackendName(b) for b in reg.getBackends() if reg.hasBackend(b)})


@dataclass(frozen=True)
class Setting:
    """One requested setting and what the capture reads back after it was set."""

    requested: float
    read_back: float

    @property
    def applied(self) -> bool:
        return math.isclose(self.read_back, self.requested, rel_tol=1e-3, abs_tol=1e-3)

    def __str__(self) -> str:
        return f"{self.requested:g}" if self.applied else f"{self.requested:g} (reads back {self.read_back:g})"


def settings_line(camera: str, source: str, settings: dict[str, Setting]) -> str:
    """'camera side (video device 0, V4L2): applied width=640; refused fps=60 (reads back 30)'."""
    applied = [f"{k}={s}" for k, s in settings.items() if s.applied]
    refused = [f"{k}={s}" for k, s in settings.items() if not s.applied]
    parts = ([f"applied {', '.join(applied)}"] if applied else []) + \
            ([f"refused {', '.join(refused)}"] if refused else [])
    return f"camera {camera} ({source}): {'; '.join(parts) or 'no settings requested'}"


class OpenCVCapture(GrabbedCamera):
    """Live camera through cv2.VideoCapture (device, video file, URL or GStreamer pipeline) on a grabber thread."""

    class Params(BaseModel):
        model_config = ConfigDict(extra="forbid")

        source: int | str = Field(..., description="device index (0 = /dev/video0) or path, video file, URL "
                                                   "(rtsp://…, http://…) or GStreamer pipeline ('… ! appsink')")
        backend: Literal["any", "v4l2", "ffmpeg", "gstreamer"] = Field(
            "any", description="OpenCV video backend; any lets OpenCV choose (gstreamer for a pipeline)")
        width: PositiveInt | None = Field(None, description="requested image width (px); None keeps the device's")
        height: PositiveInt | None = Field(None, description="requested image height (px); None keeps the device's")
        fps: PositiveFloat | None = Field(None, description="requested frame rate (Hz); None keeps the device's")
        exposure: float | None = Field(None, description="requested CAP_PROP_EXPOSURE, in the backend's units "
                                                         "(V4L2: 100 µs steps)")
        autofocus: bool | None = Field(None, description="switch autofocus on or off; None leaves it as it is")
        max_reopen: NonNegativeInt = Field(3, description="reopen attempts in a row before the camera is lost")
        reopen_delay_s: float = Field(0.5, ge=0.0, description="pause between reopen attempts (s)")
        first_frame_s: PositiveFloat = Field(5.0, description="how long the first grab waits for a first frame (s)")

    def __init__(self, params=None, context: RigContext | None = None):
        p = validate_params(type(self), params)
        context = RigContext() if context is None else context
        self.params, self.name = p, context.role or "camera"
        source = p.source
        if isinstance(source, str) and source.strip().isdigit():
            source = int(source)                   # "0" in a rig file means the device, not a file "0"
        self.source = source
        self.kind = ("device" if isinstance(source, int) or source.startswith("/dev/") else
                     "pipeline" if "!" in source else "url" if "://" in source else "file")
        api = BACKENDS[p.backend]
        if api == cv2.CAP_ANY and self.kind == "pipeline":
            api = cv2.CAP_GSTREAMER
        self._api = api
        self._rig_rate_hz = float(context.shared.get("frame_rate_hz", 30.0))
        self._lock = threading.Lock()               # cap.read() on the thread vs release() in close()
        self._cap = None
        self._size: tuple[int, int] | None = None   # (width, height) every frame must have
        self._position = 0                          # frames read so far (a reopened file resumes here)
        self.settings: dict[str, Setting] = {}
        self._reported = False
        first = [self._open_capture()]              # here, so a missing device fails the rig at once

        def open_stream():
            return self._reader(first.pop() if first else self._open_capture())
        grabber = FrameGrabber(self.name, open_stream, p.max_reopen, p.reopen_delay_s).start()
        super().__init__(self.name, grabber, epoch=getattr(context.clock, "epoch", None),
                         first_frame_s=p.first_frame_s)

    # -- opening ------------------------------------------------------------------------------------
    def describe_source(self) -> str:
        what = {"device": "video device", "file": "video file", "url": "stream", "pipeline": "pipeline"}[self.kind]
        return f"{what} {self.source}"

    def _cannot_open(self) -> str:
        backend = self.params.backend if self._api != cv2.CAP_GSTREAMER else "gstreamer"
        where = f"camera {self.name}: cannot open {self.describe_source()} (backend {backend})"
        if self._api != cv2.CAP_ANY and not cv2.videoio_registry.hasBackend(self._api):
            return (f"{where}: this OpenCV build has no {backend} backend (it has "
                    f"{', '.join(video_backends())}; see cv2.getBuildInformation())")
        if self.kind == "file" and not Path(self.source).is_file():
            return f"{where}: no such file"
        if self.kind == "device":
            found = sorted(glob.glob("/dev/video*"))
            return (f"{where}: not present, busy or not a capture device (video devices here: "
                    f"{', '.join(found) or 'none'})")
        return f"{where}: unreachable, refused, or in a format this OpenCV build cannot decode"

    def _open_capture(self):
        if self._api != cv2.CAP_ANY and not cv2.videoio_registry.hasBackend(self._api):
            raise OSError(self._cannot_open())
        cap = cv2.VideoCapture(self.source, self._api)
        if not cap.isOpened():
            cap.release()
            raise OSError(self._cannot_open())
        self._report(self._apply_settings(cap), cap)
        if self._size is None:
            w, h = int(cap.get(cv2.CAP_PROP_FRAME_WIDTH)), int(cap.get(cv2.CAP_PROP_FRAME_HEIGHT))
            self._size = (w, h) if w > 0 and h > 0 else None      # else: the first frame's size
        if self.kind == "file" and self._position:
            cap.set(cv2.CAP_PROP_POS_FRAMES, self._position)      # a reopened file resumes, not restarts
        with self._lock:
            self._cap = cap
        return cap

    def _apply_settings(self, cap) -> dict[str, Setting]:
        """Set every requested setting, then read them all back (a later one may undo an earlier
        one, e.g. a size change resets the frame rate)."""
        p = self.params
        wanted = {k: float(v) for k, v in (("width", p.width), ("height", p.height), ("fps", p.fps),
                                            ("exposure", p.exposure), ("autofocus", p.autofocus))
                  if v is not None}
        for k, v in wanted.items():
            cap.set(SETTINGS[k], v)
        return {k: Setting(v, float(cap.get(SETTINGS[k]))) for k, v in wanted.items()}

    def _report(self, settings: dict[str, Setting], cap) -> None:
        """Log the settings once, and again only when a reopen brought different ones."""
        if settings == self.settings and self._reported:
            return
        self.settings, self._reported = settings, True
        backend = cap.getBackendName() if hasattr(cap, "getBackendName") else self.params.backend
        line = settings_line(self.name, f"{self.describe_source()}, {backend}", settings)
        log.log(logging.WARNING if any(not s.applied for s in settings.values()) else logging.INFO, line)

    # -- reading (on the grabber's thread) ------------------------------------------------------------
    def _reader(self, cap):
        """The grabber's read(): the next frame as (RGB image, capture time), None when the stream broke."""
        period = None
        if self.kind == "file":                      # a file is decoded faster than real time: pace it
            fps = cap.get(cv2.CAP_PROP_FPS)
            period = 1.0 / (fps if fps > 0 else self._rig_rate_hz)
        frames = int(cap.get(cv2.CAP_PROP_FRAME_COUNT)) if self.kind == "file" else 0
        next_t = time.monotonic()

        def read():
            nonlocal next_t
            if period is not None:
                time.sleep(max(0.0, next_t - time.monotonic()))
                next_t += period
            with self._lock:
                ok, bgr = cap.read() if self._cap is cap else (False, None)
            t = time.monotonic()
            if not ok:
                self._release(cap)
                if self.kind == "file":
                    if frames <= 0 or self._position >= frames:
                        raise EOFError(f"end of {self.describe_source()} after {self._position} frames")
                    raise OSError(f"could not decode frame {self._position} of {self.describe_source()}")
                return None
            image = checked_rgb(bgr, self._size, f"frame {self._position} of {self.describe_source()}")
            if self._size is None:
                self._size = (image.shape[1], image.shape[0])
            self._position += 1
            return image, t
        return read

    def _release(self, cap) -> None:
        with self._lock:
            cap.release()
            if self._cap is cap:
                self._cap = None

    def close(self) -> None:
        """Stop the grabber thread, then release the device (not while the thread may still read it)."""
        super().close()
        if self._lock.acquire(timeout=1.0):
            try:
                if self._cap is not None:
                    self._cap.release()
                    self._cap = None
            finally:
                self._lock.release()
