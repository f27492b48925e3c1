"""What leaves share during one run: the rig's services, a per-run blackboard, telemetry.

The blackboard belongs to the run (not the process), so two runs in one process — or two
trees in one test — never see each other's keys.

Two context objects exist on purpose, one per phase: `uibvs_bt.interfaces.RigContext` is what
plugins see while the rig is being built (seed, shared world, clock); `RunContext` is what leaves
see while a task runs (the built `Rig`, blackboard, stored results, per-tick caches). `Rig` itself
is not a context but the bundle of built services both the runner and the leaves use.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable

import numpy as np

from ..interfaces import Camera, Clock, Detection, Detector, Frame, Robot, detect_all


@dataclass
class Goal:
    """A goal as `detect` saw it: image points (P, 2) and image angle per camera, averaged."""

    points: dict[str, np.ndarray]
    angles: dict[str, float | None]
    frames: int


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
    """Handed to every leaf: rig, blackboard, result store, and per-tick frame/detection caches."""

    def __init__(self, rig: Rig, store: Callable[[str, dict, dict, dict], None] | None = None):
        self.rig = rig
        self.blackboard = Blackboard()
        self._store = store
        self.stored: dict[str, Coordinates] = {}
        self.tick = 0
        self.telemetry = Telemetry()
        self._frames: dict[str, Frame] = {}
        self._detections: dict[tuple[str, tuple[str, ...]], list[Detection]] = {}

    @property
    def robot(self) -> Robot:
        return self.rig.robot

    def begin_tick(self, tick: int) -> None:
        """Called by the runner before each tree tick: frames are grabbed at most once a tick."""
        self.tick = tick
        self._frames.clear()
        self._detections.clear()
        self.telemetry = Telemetry()

    def frames(self, cameras: tuple[str, ...]) -> list[Frame]:
        out = []
        for name in cameras:
            if name not in self._frames:
                self._frames[name] = self.rig.cameras[name].grab()
            out.append(self._frames[name])
        return out

    def detect(self, detector: str, cameras: tuple[str, ...]) -> list[Detection]:
        """Detections of one detector role in the given cameras, computed once per tick."""
        key = (detector, cameras)
        if key not in self._detections:
            self._detections[key] = detect_all(self.rig.detectors[detector], self.frames(cameras))
        return self._detections[key]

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
