"""Recordings: every camera frame a run grabbed, losslessly, and the robot state the tree saw each
tick — what `uibvs replay` needs to run a task again on the same inputs (`uibvs_bt.replay`).

Layout of `RUN/recording/` (`uibvs run TASK --record`)::

    robot.yaml               what a replay needs of the robot: coordinate names and units, speed
                             limits, settle_frames, whether it spins, unit conversions, the rig's
                             envelope, the tick period and the cameras
    robot.csv                per tick: tick, time_s (the rig clock at the start of the tick), the
                             robot's state at the start of the tick (coordinates, settled, and
                             spin_angle_deg / spin_refusal for a Spinner) and the same at its end
                             (end_…; empty when the tick ended in an error)
    <camera>.avi             FFV1 video (lossless) of the frames the run grabbed, in grab order
    <camera>.frames.csv      index,time_s,tick: the frame's position in the video, its capture time
                             and the tick that grabbed it (video_file's `index,time_s` + `tick`)
    <camera>.projections.jsonl   per frame that has point projections (simulated cameras: the
                             ground truth, or the whole frame for a projective camera), one line

Why the state at both ends of a tick: within a tick the tree reads the robot before and after
its commands (a probe moves, then asks whether the robot has settled), so a replay answers with
the start state until the tree's first command of the tick and with the end state after it.

Every file is flushed per tick or per frame and the writer is closed in the runner's `finally`,
so a run cut short by an error or Ctrl-C leaves a readable recording up to its last tick. After a
hard kill (SIGKILL, power) the frames still queued for the writer thread (≤ 16) and the last
frame or two of each video are lost; the reader keeps what decodes, and a tick whose frame is
missing gets the latest earlier one. cv2 is imported with the first image, so a projective run
never loads OpenCV.
"""
from __future__ import annotations

import bisect
import csv
import json
import math
import queue
import threading
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

import numpy as np
import yaml

from ..interfaces import Frame, Spinner, UnitConversions
from .layout import RECORDING_DIR, column_name

__all__ = ["RobotState", "RecordingWriter", "Recording", "TickState", "CameraFrames", "load_recording",
           "frame_at", "robot_state", "NoRecording"]

ROBOT_YAML, ROBOT_CSV = "robot.yaml", "robot.csv"
FRAMES_SUFFIX, VIDEO_SUFFIX, PROJECTIONS_SUFFIX = ".frames.csv", ".avi", ".projections.jsonl"
FRAMES_HEADER = ["index", "time_s", "tick"]
QUEUED_FRAMES = 16          # frames waiting for the writer thread before tick() waits for it


class NoRecording(FileNotFoundError):
    """The folder holds no recording (or not a readable one)."""


@dataclass(frozen=True)
class RobotState:
    """What the tree can ask a robot: coordinates, settled, and for a Spinner its angle and refusal."""

    coordinates: tuple[float, ...]
    settled: bool
    spin_angle_deg: float | None = None
    spin_refusal: str | None = None


def robot_state(robot) -> RobotState:
    """Ask the robot everything a replay must answer in its place."""
    spins = isinstance(robot, Spinner)
    return RobotState(tuple(float(v) for v in np.ravel(robot.coordinates())), bool(robot.is_settled()),
                      float(robot.spin_angle_deg()) if spins else None,
                      str(robot.spin_refusal()) if spins else None)


def _state_columns(names: Sequence[str], units: Sequence[str], spinner: bool) -> list[str]:
    cols = [column_name(n, u) for n, u in zip(names, units)] + ["settled"]
    return cols + (["spin_angle_deg", "spin_refusal"] if spinner else [])


def _state_cells(state: RobotState | None, m: int, spinner: bool) -> list[str]:
    if state is None:
        return [""] * (m + 1 + 2 * spinner)
    cells = [repr(v) for v in state.coordinates] + [str(int(state.settled))]
    return cells + ([repr(state.spin_angle_deg), state.spin_refusal] if spinner else [])


class _CameraTrack:
    """One camera's recording: the FFV1 video (opened with the first image, which fixes its size),
    the frames sidecar and, when frames carry them, the projections."""

    def __init__(self, folder: Path, camera: str, fps: float):
        self.folder, self.camera, self.fps = folder, camera, fps
        self.frames = 0
        self._video = None
        self._size: tuple[int, int] | None = None
        # The first frame decides whether the camera gives images: every sidecar row is then a
        # frame of the video, row i frame i (as video_file reads them).
        self._images: bool | None = None
        self._projections = None
        self._sidecar = open(folder / f"{camera}{FRAMES_SUFFIX}", "w", newline="", encoding="utf-8")
        self._csv = csv.writer(self._sidecar)
        self._csv.writerow(FRAMES_HEADER)
        self._sidecar.flush()

    def write(self, frame: Frame, tick: int) -> None:
        image = frame.image
        has_image = image is not None
        if self._images is None:
            self._images = has_image
        elif has_image != self._images:
            raise ValueError(f"recording camera {self.camera}: frame {self.frames} "
                             f"{'has an image' if has_image else 'has no image'}, the earlier ones "
                             f"{'had images' if self._images else 'had none'}")
        if has_image:
            self._write_image(np.asarray(image))
        if frame.projections:
            if self._projections is None:
                self._projections = open(self.folder / f"{self.camera}{PROJECTIONS_SUFFIX}", "w", encoding="utf-8")
            points = {k: np.asarray(v, float).tolist() for k, v in frame.projections.items()}
            self._projections.write(json.dumps({"index": self.frames, "projections": points}) + "\n")
            self._projections.flush()
        self._csv.writerow([self.frames, repr(float(frame.time_s)), int(tick)])
        self._sidecar.flush()
        self.frames += 1

    def _write_image(self, image: np.ndarray) -> None:
        import cv2
        if image.ndim != 3 or image.shape[2] != 3 or image.dtype != np.uint8:
            raise ValueError(f"recording camera {self.camera}: frame {self.frames} is {image.dtype} "
                             f"{image.shape}, expected RGB uint8 H×W×3")
        size = (image.shape[1], image.shape[0])
        if self._video is None:
            path = self.folder / f"{self.camera}{VIDEO_SUFFIX}"
            self._video = cv2.VideoWriter(str(path), cv2.CAP_FFMPEG, cv2.VideoWriter_fourcc(*"FFV1"),
                                          self.fps, size)
            if not self._video.isOpened():
                raise OSError(f"recording camera {self.camera}: this OpenCV build cannot write FFV1 to {path}")
            self._size = size
        elif size != self._size:
            raise ValueError(f"recording camera {self.camera}: frame {self.frames} is {size[0]}×{size[1]} px, "
                             f"the first was {self._size[0]}×{self._size[1]}")
        self._video.write(cv2.cvtColor(image, cv2.COLOR_RGB2BGR))

    def close(self) -> None:
        if self._video is not None:
            self._video.release()
            self._video = None
        for f in (self._sidecar, self._projections):
            if f is not None and not f.closed:
                f.close()


class RecordingWriter:
    """Writes `recording/` during a run (layout in the module docstring). The runner calls
    `tick()` once per tick, after it, and `close()` in its `finally`.

    Frames are encoded on a writer thread (OpenCV releases the GIL while it encodes), so the tick
    loop pays for a queue entry, not for the encoding (~2 ms a 320×240 frame, ~7 ms at 640×480):
    on a real rig that would come out of the frame period. The queue is bounded, so a writer that
    falls behind slows the loop rather than dropping frames; a frame it cannot write (another
    size, a full disk) ends the run at the next tick with the reason."""

    def __init__(self, folder: Path | str, robot, cameras: Sequence[str], period_s: float,
                 envelope: dict | None = None):
        self.folder = Path(folder)
        self.folder.mkdir(parents=True, exist_ok=False)
        self.names = tuple(str(n) for n in robot.coordinate_names)
        self.units = tuple(str(u) for u in robot.coordinate_units)
        self.spinner = isinstance(robot, Spinner)
        conversions = robot.unit_conversions() if isinstance(robot, UnitConversions) else {}
        info = {"coordinate_names": list(self.names), "coordinate_units": list(self.units),
                "speed_limits": [float(v) for v in np.ravel(robot.speed_limits())],
                "settle_frames": int(getattr(robot, "settle_frames", 1)),
                "spinner": self.spinner,
                "unit_conversions": {str(k): [str(u), float(f)] for k, (u, f) in conversions.items()},
                "envelope": envelope or {}, "period_s": float(period_s), "cameras": list(cameras)}
        (self.folder / ROBOT_YAML).write_text(yaml.safe_dump(info, sort_keys=False), encoding="utf-8")
        self._robot = open(self.folder / ROBOT_CSV, "w", newline="", encoding="utf-8")
        self._csv = csv.writer(self._robot)
        cols = _state_columns(self.names, self.units, self.spinner)
        self._csv.writerow(["tick", "time_s"] + cols + ["end_" + c for c in cols])
        self._robot.flush()
        self.fps = 1.0 / float(period_s)           # the video's nominal rate (a replay uses the times)
        self.tracks = {c: _CameraTrack(self.folder, c, self.fps) for c in cameras}
        self.ticks = 0
        self._queue: queue.Queue = queue.Queue(maxsize=QUEUED_FRAMES)
        self._error: BaseException | None = None
        self._thread = threading.Thread(target=self._write_frames, name="recording", daemon=True)
        self._thread.start()

    def tick(self, tick: int, time_s: float, start: RobotState, end: RobotState | None,
             frames: dict[str, Frame]) -> None:
        """One tick: its frames (by camera) to the writer thread, the robot row to robot.csv (flushed)."""
        self._check()
        for camera, frame in frames.items():
            if camera not in self.tracks:           # a camera the rig did not list at the start
                self.tracks[camera] = _CameraTrack(self.folder, camera, self.fps)
            self._queue.put((self.tracks[camera], frame, int(tick)))
        m = len(self.names)
        self._csv.writerow([int(tick), repr(float(time_s))] + _state_cells(start, m, self.spinner)
                           + _state_cells(end, m, self.spinner))
        self._robot.flush()
        self.ticks += 1

    def _write_frames(self) -> None:
        while True:
            item = self._queue.get()
            if item is None:
                return
            if self._error is None:                 # after an error: drain, write nothing more
                track, frame, tick = item
                try:
                    track.write(frame, tick)
                except BaseException as exc:
                    self._error = exc

    def _check(self) -> None:
        if self._error is not None:
            raise RuntimeError(f"recording: {type(self._error).__name__}: {self._error}") from self._error

    def summary(self) -> dict:
        """For result.yaml: ticks and frames recorded per camera (and why it stopped, if it failed)."""
        out = {"ticks": self.ticks, "frames": {c: t.frames for c, t in self.tracks.items()}}
        if self._error is not None:
            out["error"] = f"{type(self._error).__name__}: {self._error}"
        return out

    def close(self) -> None:
        """Write what is queued and close every file; a second call does nothing."""
        if self._thread.is_alive():
            self._queue.put(None)
            self._thread.join()
        for track in self.tracks.values():
            track.close()
        if not self._robot.closed:
            self._robot.close()


# -- reading ---------------------------------------------------------------------------------------
@dataclass(frozen=True)
class TickState:
    """One tick of robot.csv: the clock's time and the robot's state at the start and the end."""

    tick: int
    time_s: float
    start: RobotState
    end: RobotState | None


def _parse_state(cells: list[str], m: int, spinner: bool) -> RobotState | None:
    if all(c == "" for c in cells):
        return None
    coords = tuple(float(c) for c in cells[:m])
    settled = bool(int(cells[m]))
    if spinner:
        return RobotState(coords, settled, float(cells[m + 1]), cells[m + 2])
    return RobotState(coords, settled)


def _read_robot_csv(path: Path, m: int, spinner: bool) -> list[TickState]:
    """robot.csv's ticks 1, 2, … in order; a damaged row (a kill mid-write) ends the list."""
    width = m + 1 + 2 * spinner
    out: list[TickState] = []
    with open(path, newline="", encoding="utf-8") as f:
        rows = csv.reader(f)
        next(rows, None)
        for row in rows:
            try:
                if len(row) != 2 + 2 * width or int(row[0]) != len(out) + 1:
                    break
                start = _parse_state(row[2:2 + width], m, spinner)
                if start is None:
                    break
                out.append(TickState(int(row[0]), float(row[1]), start,
                                     _parse_state(row[2 + width:], m, spinner)))
            except ValueError:
                break
    return out


class CameraFrames:
    """One camera's recorded frames, served by tick: the frame the run grabbed at a tick, else
    the latest earlier one. Decodes the video forwards (a replay's ticks only go forwards)."""

    def __init__(self, folder: Path, camera: str):
        self.camera = camera
        self.video = folder / f"{camera}{VIDEO_SUFFIX}"
        self.index: list[int] = []
        self.times: list[float] = []
        self.ticks: list[int] = []
        with open(folder / f"{camera}{FRAMES_SUFFIX}", newline="", encoding="utf-8") as f:
            rows = csv.reader(f)
            header = [c.strip() for c in next(rows, [])]
            if header[:3] != FRAMES_HEADER:
                raise NoRecording(f"{f.name}:1: expected the header {','.join(FRAMES_HEADER)}, "
                                  f"found {','.join(header)!r}")
            for row in rows:
                try:
                    i, t, k = int(row[0]), float(row[1]), int(row[2])
                except (ValueError, IndexError):
                    break                               # a row cut by a kill ends the list
                if i != len(self.index):
                    break
                self.index.append(i)
                self.times.append(t)
                self.ticks.append(k)
        self.projections: dict[int, dict[str, np.ndarray]] = {}
        proj = folder / f"{camera}{PROJECTIONS_SUFFIX}"
        if proj.is_file():
            for line in proj.read_text(encoding="utf-8").splitlines():
                try:
                    entry = json.loads(line)
                except json.JSONDecodeError:
                    break
                self.projections[int(entry["index"])] = {k: np.asarray(v, float)
                                                         for k, v in entry["projections"].items()}
        self._cap = None
        self._next = 0                              # index of the next frame the decoder gives
        self._last: tuple[int, np.ndarray | None] = (-1, None)
        self._ended_at: int | None = None           # the video decodes fewer frames than listed

    def __len__(self) -> int:
        return len(self.index)

    def at_tick(self, tick: int) -> int | None:
        """The index of the frame grabbed at `tick`, else of the latest earlier one; None if none."""
        n = bisect.bisect_right(self.ticks, tick)
        if self._ended_at is not None:
            n = min(n, self._ended_at)
        return n - 1 if n > 0 else None

    def image(self, i: int) -> np.ndarray | None:
        """Frame i's RGB image (None: no video, or it ends before frame i)."""
        if not self.video.is_file():
            return None
        if self._last[0] == i:
            return self._last[1]
        import cv2
        if self._cap is None or i < self._next:
            if self._cap is not None:
                self._cap.release()
            self._cap, self._next = cv2.VideoCapture(str(self.video)), 0     # from the start: exact
        image = None
        while self._next <= i:
            ok, bgr = self._cap.read()
            if not ok:
                self._ended_at = self._next
                return None
            self._next += 1
            if self._next - 1 == i:
                image = cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)
        self._last = (i, image)
        return image

    def close(self) -> None:
        if self._cap is not None:
            self._cap.release()
            self._cap = None


@dataclass
class Recording:
    """A recording read back: the robot's description, its state per tick, the cameras' frames."""

    folder: Path
    robot: dict
    ticks: list[TickState]
    cameras: dict[str, CameraFrames]

    @property
    def coordinate_names(self) -> tuple[str, ...]:
        return tuple(self.robot["coordinate_names"])

    def close(self) -> None:
        for cam in self.cameras.values():
            cam.close()


def load_recording(folder: Path | str) -> Recording:
    """Read `recording/` (the folder itself or the run folder holding it); NoRecording if there
    is none, or no tick in it."""
    folder = Path(folder)
    if not (folder / ROBOT_YAML).is_file() and (folder / RECORDING_DIR / ROBOT_YAML).is_file():
        folder = folder / RECORDING_DIR
    if not (folder / ROBOT_YAML).is_file():
        raise NoRecording(f"{folder}: no recording here (no {ROBOT_YAML}); record a run with "
                          f"`uibvs run TASK --record`")
    robot = yaml.safe_load((folder / ROBOT_YAML).read_text(encoding="utf-8")) or {}
    m = len(robot.get("coordinate_names") or ())
    ticks = _read_robot_csv(folder / ROBOT_CSV, m, bool(robot.get("spinner"))) if (folder / ROBOT_CSV).is_file() else []
    if not ticks:
        raise NoRecording(f"{folder / ROBOT_CSV}: no tick recorded")
    cameras = {}
    for name in robot.get("cameras") or ():
        if (folder / f"{name}{FRAMES_SUFFIX}").is_file():
            cameras[name] = CameraFrames(folder, name)
    for sidecar in sorted(folder.glob(f"*{FRAMES_SUFFIX}")):
        name = sidecar.name[:-len(FRAMES_SUFFIX)]
        cameras.setdefault(name, CameraFrames(folder, name))
    return Recording(folder, robot, ticks, cameras)


def frame_at(frames: CameraFrames, tick: int) -> Frame:
    """The camera's frame for `tick` as the run saw it (see `CameraFrames.at_tick`). Before the
    camera's first recorded frame: its first image with a NaN time, which the stale-frame watchdog
    refuses."""
    i = frames.at_tick(tick)
    if i is None:
        first = frames.image(0) if len(frames) else None
        return Frame(frames.camera, -1, math.nan, first)
    image = frames.image(i)
    if image is None and frames.video.is_file():        # the video ended before frame i (a kill)
        i = frames.at_tick(tick)                         # now limited to what decodes
        if i is None:
            return Frame(frames.camera, -1, math.nan, None)
        image = frames.image(i)
    return Frame(frames.camera, frames.index[i], frames.times[i], image, dict(frames.projections.get(i, {})))
