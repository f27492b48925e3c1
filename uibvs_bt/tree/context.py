"""What leaves share during one run: the rig's services, a per-run blackboard, telemetry.

The blackboard belongs to the run (not the process), so two runs in one process — or two
trees in one test — never see each other's keys.

Two context objects exist on purpose, one per phase: `uibvs_bt.interfaces.RigContext` is what
plugins see while the rig is being built (seed, shared world, clock); `RunContext` is what leaves
see while a task runs (the built `Rig`, blackboard, stored results, per-tick caches). `Rig` itself
is not a context but the bundle of built services both the runner and the leaves use.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np

from ..interfaces import Camera, Clock, Detection, Detector, Frame, Robot
from ..safety import Envelope, GuardedRobot, guard_robot
from ..tracking import TrackingWindows


@dataclass
class Goal:
    """A goal as `detect` saw it: image points (P, 2) and image angle per camera, averaged, and
    the spread of the points over those frames (px; None when unknown, e.g. a given goal)."""

    points: dict[str, np.ndarray]
    angles: dict[str, float | None]
    frames: int
    noise_px: dict[str, float | None] = field(default_factory=dict)


@dataclass
class JacobianEstimate:
    """An image Jacobian with what it relates: feature kind, cameras and robot axes."""

    J: np.ndarray
    feature: str
    cameras: tuple[str, ...]
    axes: tuple[str, ...]


@dataclass
class Coordinates:
    """Robot coordinates by axis name with their units, as store_joints keeps them."""

    values: dict[str, float]
    units: dict[str, str]


BLACKBOARD_TYPES: dict[str, type] = {"goal": Goal, "jacobian": JacobianEstimate,
                                     "coordinates": Coordinates}


class Blackboard:
    """Per-run key/value store with the value types the validator checked statically."""

    def __init__(self) -> None:
        self._data: dict[str, Any] = {}

    def set(self, key: str, value: Any) -> None:
        self._data[key] = value

    def get(self, key: str) -> Any:
        if key not in self._data:
            raise KeyError(f"blackboard key {{{key}}} has not been written yet")
        return self._data[key]

    def has(self, key: str) -> bool:
        return key in self._data

    def snapshot(self) -> dict[str, Any]:
        return dict(self._data)


@dataclass
class Rig:
    """The services a task runs on, built from a rig file."""

    name: str
    robot: Robot
    cameras: dict[str, Camera]
    detectors: dict[str, Detector]
    clock: Clock
    ground_truth: Callable[[], dict | None] = lambda: None
    envelope: Envelope | None = None       # None: only the default limits (see uibvs_bt.safety)


@dataclass
class Telemetry:
    """What the active leaf reports for the per-tick table (None = not applicable)."""

    leaf: str = ""
    features: np.ndarray | None = None
    goal: np.ndarray | None = None
    error_px: float | None = None       # point / distance servos: worst camera, px
    error_deg: float | None = None      # orientation servos: worst camera, degrees
    condition: float | None = None
    target: np.ndarray | None = None


class RunContext:
    """Handed to every leaf: rig, blackboard, result store, and per-tick frame/detection caches.

    Leaves reach the robot as `robot`, a `GuardedRobot` that enforces the rig's safety envelope.
    Frames whose timestamp is not newer than the camera's previous one (stale) and detections
    with non-finite values count as not found. Detectors that report their support are tracked
    in windows (`windows`, see `uibvs_bt.tracking`). `event(time_s, node, status, message)` records
    what the guard and the frame watchdog did."""

    def __init__(self, rig: Rig, store: Callable[[str, dict, dict, dict], None] | None = None,
                 event: Callable[[float, str, str, str], None] | None = None,
                 outcome: Callable[[dict], None] | None = None):
        self.rig = rig
        self.blackboard = Blackboard()
        self._store = store
        self._event = event or (lambda time_s, node, status, message: None)
        self._outcome = outcome
        self.stored: dict[str, Coordinates] = {}
        self.servo_outcomes: list[dict] = []
        self.tick = 0
        self.telemetry = Telemetry()
        self._frames: dict[str, Frame] = {}
        self._stale: dict[str, str] = {}                 # camera → why this tick's frame is stale
        self._last_time: dict[str, float] = {}           # camera → timestamp of its last fresh frame
        self._detections: dict[tuple[str, tuple[str, ...]], list[Detection]] = {}
        self._steering_seen: bool | None = None
        self.windows = TrackingWindows()                 # where each detector role last found its feature
        envelope = rig.envelope or Envelope.resolve(None, rig.robot.coordinate_names, rig.clock.period_s)
        self.robot: GuardedRobot = guard_robot(rig.robot, envelope, rig.clock.period_s,
                                               observation=lambda: self._steering_seen,
                                               event=lambda status, message: self.event("envelope", status, message))

    def event(self, node: str, status: str, message: str) -> None:
        """An events.jsonl line at the rig clock's time."""
        self._event(self.rig.clock.now(), node, status, message)

    def begin_tick(self, tick: int) -> None:
        """Called by the runner before each tree tick: frames are grabbed at most once a tick."""
        self.tick = tick
        self._frames.clear()
        self._stale.clear()
        self._detections.clear()
        self._steering_seen = None
        self.telemetry = Telemetry()
        self.robot.begin_tick()

    def steering_features(self, complete: bool) -> None:
        """A leaf reports whether the features it steers the robot by were all seen this tick;
        the guard bounds motion commanded while they were not (see `uibvs_bt.safety`)."""
        self._steering_seen = bool(complete) and self._steering_seen is not False

    def frames(self, cameras: tuple[str, ...]) -> list[Frame]:
        out = []
        for name in cameras:
            if name not in self._frames:
                frame = self.rig.cameras[name].grab()
                self._frames[name] = frame
                self._watch(name, frame)
            out.append(self._frames[name])
        return out

    def _watch(self, camera: str, frame: Frame) -> None:
        """The stale-frame watchdog: a frame no newer than the camera's last one is not news."""
        last = self._last_time.get(camera)
        t = float(frame.time_s)
        if not np.isfinite(t) or (last is not None and t <= last):
            self._stale[camera] = (f"stale frame from camera {camera}: timestamp {t:.6g} s is not newer "
                                   f"than the last one ({last:.6g} s)" if last is not None else
                                   f"camera {camera} gave a frame without a finite timestamp")
            self.event(camera, "STALE", self._stale[camera])
            return
        self._last_time[camera] = t

    def detect(self, detector: str, cameras: tuple[str, ...]) -> list[Detection]:
        """Detections of one detector role in the given cameras, computed once per tick; a stale
        frame or a non-finite result is a detection that found nothing."""
        key = (detector, cameras)
        if key not in self._detections:
            frames = self.frames(cameras)
            found = self.windows.detect(detector, self.rig.detectors[detector], frames)
            self._detections[key] = [self._checked(detector, f.camera, d) for f, d in zip(frames, found)]
        return self._detections[key]

    def _checked(self, role: str, camera: str, det: Detection) -> Detection:
        if camera in self._stale:
            return Detection.not_found(self._stale[camera])
        if det.found and ((det.points is not None and not np.all(np.isfinite(det.points)))
                          or (det.angle is not None and not np.isfinite(det.angle))):
            return Detection.not_found(f"{role} returned non-finite values in camera {camera}")
        return det

    def tick_frames(self) -> dict[str, Frame]:
        """Frames grabbed this tick, by camera."""
        return dict(self._frames)

    def tick_detections(self) -> dict[str, dict[str, Detection]]:
        """This tick's detections by camera, then by detector role."""
        out: dict[str, dict[str, Detection]] = {}
        for (role, cams), dets in self._detections.items():
            for cam, det in zip(cams, dets):
                out.setdefault(cam, {})[role] = det
        return out

    def servo_outcome(self, entry: dict) -> None:
        """A servo leaf ended: its final error against the task's tolerance (see `ServoDrive.finish`)."""
        self.servo_outcomes.append(entry)
        if self._outcome is not None:
            self._outcome(entry)

    def store(self, label: str, values: dict[str, float], units: dict[str, str],
              extra: dict | None = None) -> str:
        """Keep a result (e.g. calibrated joint positions); returns the label actually used."""
        final = label
        n = 2
        while final in self.stored:
            final = f"{label}#{n}"
            n += 1
        self.stored[final] = Coordinates(dict(values), dict(units))
        if self._store is not None:
            self._store(label, values, units, extra or {})
        return final
