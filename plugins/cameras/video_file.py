"""`video_file`: replay a recorded video frame by frame, and the base both replay cameras share.

A replay is for reproducing a run on recorded frames, so it must give the same frames with the
same timestamps every time: no thread and no wall clock — each `grab()` returns the next frame of
the recording (one per tick that looks at the camera). A frame's time comes from the recording's
sidecar timestamps file when there is one, else from the rig's frame rate (frame i at
i / frame_rate_hz); the container's own frame rate is not used, because a replay runs at the
rig's tick rate, not the recording's.

The sidecar timestamps file is a CSV with the header `index,time_s` and one row per frame, in
order: `index` = 0, 1, 2, …; `time_s` = the frame's capture time in seconds (any origin, strictly
increasing). `video_file` looks for `<video stem>.frames.csv` beside the video (run.avi →
run.frames.csv), `image_folder` for `frames.csv` in the folder; the `timestamps` parameter names
another file.

At the end of the recording the camera raises `CameraLost('camera side: recording ended after N
frames (…)')`: the run ends with that reason and the robot is stopped, as for a live camera that
is lost. With `loop: true` it starts again, its times continuing past the last frame. Every frame
must have the first one's size and be 3-channel uint8, else `BadFrame` names the frame.
"""
from __future__ import annotations

import csv
import math
from pathlib import Path

import cv2
import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from uibvs_bt.capture import CameraLost, FrameCounts
from uibvs_bt.interfaces import Frame, RigContext, validate_params

from .opencv_capture import checked_rgb

HEADER = ["index", "time_s"]


def read_timestamps(path: Path) -> np.ndarray:
    """The `time_s` column of a sidecar timestamps file, checked (see the module docstring); further
    columns (a run's recording adds `tick`) are ignored."""
    times = []
    with open(path, newline="") as f:
        rows = csv.reader(f)
        header = [c.strip() for c in next(rows, [])]
        if header[:2] != HEADER:
            raise ValueError(f"{path}:1: expected the header 'index,time_s', found {','.join(header)!r}")
        for line, row in enumerate(rows, start=2):
            if not row:
                continue
            try:
                index, t = int(row[0]), float(row[1])
            except (ValueError, IndexError):
                raise ValueError(f"{path}:{line}: expected 'index,time_s' numbers, found {','.join(row)!r}") from None
            if index != len(times):
                raise ValueError(f"{path}:{line}: expected index {len(times)}, found {index} (one row per "
                                 f"frame, in order)")
            if not math.isfinite(t) or (times and t <= times[-1]):
                raise ValueError(f"{path}:{line}: time_s {t!r} must be finite and later than the previous "
                                 f"row's {times[-1] if times else ''}")
            times.append(t)
    if not times:
        raise ValueError(f"{path}: no frames listed (expected rows 'index,time_s' after the header)")
    return np.array(times)


class ReplayCamera:
    """Base of the replay cameras: one recorded frame per `grab()`, in order, with the recording's
    times (see the module docstring). A subclass opens its recording and supplies `_read()` (the
    next BGR image, or None at the end), `_rewind()` and `_label(i)` (what frame i is, for errors)."""

    def _start(self, context: RigContext, source: str, sidecar: Path | None, frames: int | None,
               loop: bool) -> None:
        self.name, self.source, self.loop = context.role or "camera", source, loop
        period = getattr(context.clock, "period_s", None)         # the rig's tick period, else its rate
        self.period_s = float(period) if period else 1.0 / float(context.shared.get("frame_rate_hz", 30.0))
        self.times = read_timestamps(sidecar) if sidecar is not None else None
        if self.times is not None and frames is not None and len(self.times) != frames:
            raise ValueError(f"{sidecar}: {len(self.times)} timestamps for {frames} frames in {source}")
        self._size: tuple[int, int] | None = None     # (width, height) of the first frame
        self._delivered = 0                           # frames handed out, over all laps
        self._position = 0                            # index in the recording
        self._lap = 0

    def grab(self) -> Frame:
        bgr = self._read()
        if bgr is None:
            n = self._position
            if self.times is not None and n != len(self.times):
                raise ValueError(f"camera {self.name}: {self.source} ended after {n} frames but its "
                                 f"timestamps list {len(self.times)}")
            if not self.loop or n == 0:
                raise CameraLost(f"camera {self.name}: recording ended after {n} frames ({self.source})")
            self._rewind()
            self._position, self._lap = 0, self._lap + 1
            bgr = self._read()
        i = self._position
        if self.times is not None and i >= len(self.times):
            raise ValueError(f"camera {self.name}: {self._label(i)} has no timestamp (the timestamps list "
                             f"{len(self.times)} frames)")
        image = checked_rgb(bgr, self._size, f"camera {self.name}: {self._label(i)}")
        self._size = self._size or (image.shape[1], image.shape[0])
        frame = Frame(self.name, self._delivered, self._time(i), image)
        self._position += 1
        self._delivered += 1
        return frame

    def _time(self, i: int) -> float:
        if self.times is None:
            return self._delivered * self.period_s
        t = self.times
        step = (t[-1] - t[0]) / (len(t) - 1) if len(t) > 1 else self.period_s
        return float(t[i] + self._lap * (t[-1] - t[0] + step))    # a loop continues a step after the end

    def frame_counts(self) -> FrameCounts:
        """Every frame replayed is used, none dropped (for the run's result.yaml)."""
        return FrameCounts(self._delivered, self._delivered, 0, 0)

    def _read(self):
        raise NotImplementedError

    def _rewind(self) -> None:
        raise NotImplementedError

    def _label(self, i: int) -> str:
        return f"frame {i} of {self.source}"


class VideoFileCamera(ReplayCamera):
    """Replay a video file frame by frame: the next frame at each grab, times from a sidecar or the rig rate."""

    class Params(BaseModel):
        model_config = ConfigDict(extra="forbid")

        path: str = Field(..., description="the video file (any format this OpenCV build decodes, e.g. FFV1 .avi)")
        timestamps: str | None = Field(None, description="sidecar CSV 'index,time_s'; None: <video stem>.frames.csv "
                                                         "beside the video when it exists, else the rig's frame rate")
        loop: bool = Field(False, description="start again at the end (else the camera is lost: the run ends)")

    def __init__(self, params=None, context: RigContext | None = None):
        p = validate_params(type(self), params)
        context = RigContext() if context is None else context
        self.path = Path(p.path)
        if not self.path.is_file():
            raise FileNotFoundError(f"camera {context.role or 'camera'}: no such video file {self.path}")
        self._cap = self._open()
        frames = int(self._cap.get(cv2.CAP_PROP_FRAME_COUNT))
        default = self.path.with_suffix(".frames.csv")
        sidecar = Path(p.timestamps) if p.timestamps else (default if default.is_file() else None)
        self._start(context, str(self.path), sidecar, frames if frames > 0 else None, p.loop)

    def _open(self):
        cap = cv2.VideoCapture(str(self.path))
        if not cap.isOpened():
            raise OSError(f"cannot decode video file {self.path} with this OpenCV build")
        return cap

    def _read(self):
        ok, bgr = self._cap.read()
        return bgr if ok else None

    def _rewind(self) -> None:
        self._cap.release()
        self._cap = self._open()          # decode from the start again: exact, unlike a seek

    def close(self) -> None:
        self._cap.release()
