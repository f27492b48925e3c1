"""Protocols and value types that the core expects from plugins (robots, cameras, detectors).

The core never imports a backend; simulation (`uibvs_sim`) and hardware plugins implement these
protocols and are found through the registry (`uibvs_bt.registry`).

A plugin *factory* is what an entry point names: a class (or callable) with a pydantic model
``Params`` describing its parameters and a one-line docstring, called as
``factory(params, context)`` where ``context`` is the `RigContext` of the rig being built.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any, Protocol, Sequence, runtime_checkable

import numpy as np


class RobotFault(RuntimeError):
    """The robot or its controller stopped the motion or lost contact: a protective or emergency
    stop, a controller error code, a dropped connection. Raised by a backend from any `Robot`
    method with the controller's own words; the run stops the robot and fails the active leaf with
    that reason (it never retries)."""


@runtime_checkable
class Robot(Protocol):
    """A robot steered in *tool coordinates* r (m values, e.g. encoder counts or mm/deg).

    Commands are absolute, non-blocking targets: the backend moves towards the latest target
    within its own speed/acceleration limits, and a new command preempts the previous one.
    """

    coordinate_names: tuple[str, ...]
    coordinate_units: tuple[str, ...]

    def coordinates(self) -> np.ndarray:
        """Measured tool coordinates r, shape (m,)."""

    def command(self, target: np.ndarray) -> None:
        """Move towards absolute target r (shape (m,)); raises ValueError on non-finite input."""

    def stop(self) -> None:
        """Decelerate to rest as fast as the limits allow and hold there."""

    def is_settled(self) -> bool:
        """True when the robot is at rest at its last target (or where stop() brought it)."""

    def speed_limits(self) -> np.ndarray:
        """Maximum speed per tool coordinate, in coordinate units per second, shape (m,)."""

    # Optional: `settle_frames: int`, the frames between is_settled() and the first frame that
    # shows the robot there (camera latency, exposure); see `settle_frames()`.


def settle_frames(robot) -> int:
    """Frames a probe waits after the robot reports it has settled, before it reads the features:
    the backend's `settle_frames` if it declares one, else 1 (a real camera's frame usually lags
    the robot by about a frame; a simulator that renders after it moves the robot declares 0)."""
    n = getattr(robot, "settle_frames", 1)
    if not isinstance(n, int) or isinstance(n, bool) or n < 0:
        raise ValueError(f"settle_frames: expected an integer >= 0, got {n!r}")
    return n


class RobotWrapper:
    """Base of a `Robot` that stands in front of another one (the safety guard, a fault injector,
    a monitor): it describes itself as the wrapped robot does — coordinate names, units, settle
    frames — and forwards every call it does not override, so a wrapper states only what it adds."""

    def __init__(self, robot: Robot):
        self.robot = robot
        self.settle_frames = settle_frames(robot)
        self.coordinate_names = tuple(robot.coordinate_names)
        self.coordinate_units = tuple(robot.coordinate_units)

    def coordinates(self) -> np.ndarray:
        return self.robot.coordinates()

    def command(self, target: np.ndarray) -> None:
        self.robot.command(target)

    def stop(self) -> None:
        self.robot.stop()

    def is_settled(self) -> bool:
        return self.robot.is_settled()

    def speed_limits(self) -> np.ndarray:
        return self.robot.speed_limits()

    def close(self) -> None:
        """Close the wrapped robot's connection, if it has one (the run does at its end)."""
        close = getattr(self.robot, "close", None)
        if callable(close):
            close()


class ForwardSpin:
    """Mixin of a `RobotWrapper` whose robot is a `Spinner`: the angle and the refusal are the
    robot's (the subclass says what `spin` does in front of it)."""

    def spin_angle_deg(self) -> float:
        return self.robot.spin_angle_deg()

    def spin_refusal(self) -> str:
        return self.robot.spin_refusal()


class ForwardConversions:
    """Mixin of a `RobotWrapper` whose robot has `UnitConversions`: they are the robot's."""

    def unit_conversions(self) -> dict[str, tuple[str, float]]:
        return self.robot.unit_conversions()


_WRAPPER_CLASSES: dict[tuple, type] = {}


def wrapper_class(base: type, robot, spin: type) -> type:
    """`base` (a RobotWrapper subclass) with the optional capabilities `robot` has and no others —
    `spin` (a ForwardSpin subclass saying what `spin()` does) when it is a Spinner, its unit
    conversions when it has them — so `isinstance(wrapper, Spinner)` answers as for the robot."""
    mixins = tuple(m for m, has in ((spin, isinstance(robot, Spinner)),
                                    (ForwardConversions, isinstance(robot, UnitConversions))) if has)
    if not mixins:
        return base
    key = (base, mixins)
    if key not in _WRAPPER_CLASSES:
        _WRAPPER_CLASSES[key] = type(base.__name__, (*mixins, base), {"__doc__": base.__doc__})
    return _WRAPPER_CLASSES[key]


@runtime_checkable
class IncrementalRobot(Protocol):
    """A robot that knows how far it moved, not where it is (e.g. a velocity-controlled arm
    steered in its tool frame, or a free camera). The rig wraps it in `DeadReckoning`, which
    gives the `Robot` protocol on the sum of its increments, so leaves and the servo see
    coordinates relative to where the run started."""

    coordinate_names: tuple[str, ...]
    coordinate_units: tuple[str, ...]

    def move_by(self, delta: np.ndarray) -> None:
        """Move by `delta` (shape (m,)) from where it is now, preempting the previous move."""

    def moved(self) -> np.ndarray:
        """The measured displacement since the last call, shape (m,)."""

    def stop(self) -> None: ...

    def is_settled(self) -> bool: ...

    def speed_limits(self) -> np.ndarray: ...


class DeadReckoning:
    """The `Robot` protocol over an `IncrementalRobot`: coordinates are the sum of the measured
    increments since the start (zeros), and an absolute target becomes the move by its
    difference from there. Any coordinates that are consistent between ticks serve the servo:
    the image Jacobian is estimated against them, never assumed."""

    def __init__(self, robot: IncrementalRobot):
        self.incremental = robot
        self.settle_frames = settle_frames(robot)
        self.coordinate_names = tuple(robot.coordinate_names)
        self.coordinate_units = tuple(robot.coordinate_units)
        self._r = np.zeros(len(self.coordinate_names))

    def coordinates(self) -> np.ndarray:
        self._r = self._r + np.asarray(self.incremental.moved(), dtype=float)
        return self._r.copy()

    def command(self, target: np.ndarray) -> None:
        target = np.asarray(target, dtype=float)
        if target.shape != self._r.shape or not np.all(np.isfinite(target)):
            raise ValueError(f"target: expected {self._r.size} finite values, got {target!r}")
        self.incremental.move_by(target - self.coordinates())

    def stop(self) -> None:
        self.incremental.stop()

    def is_settled(self) -> bool:
        return self.incremental.is_settled()

    def speed_limits(self) -> np.ndarray:
        return np.asarray(self.incremental.speed_limits(), dtype=float)


@runtime_checkable
class UnitConversions(Protocol):
    """Optional robot capability: other units to report stored results in (e.g. counts → mm)."""

    def unit_conversions(self) -> dict[str, tuple[str, float]]:
        """axis name → (unit, factor): value_in_unit = factor × coordinate."""


@runtime_checkable
class Spinner(Protocol):
    """Optional robot capability: rotate the tool about its own axis (e.g. to drive a screw)."""

    def spin(self, rate_deg_s: float) -> None:
        """Turn about the tool axis at rate_deg_s (positive tightens) until told otherwise."""

    def spin_angle_deg(self) -> float:
        """Accumulated rotation about the tool axis (deg)."""

    def spin_refusal(self) -> str:
        """Why turning now would not do its job (e.g. the bit is not seated), or "" when it would."""


@dataclass
class Frame:
    """One camera frame. Rendered/real cameras fill `image`; projective simulations have no
    pixels and fill `projections` (name → (u, v), NaN when not visible) instead."""

    camera: str
    index: int
    time_s: float
    image: np.ndarray | None = None
    projections: dict[str, np.ndarray] = field(default_factory=dict)
    origin: tuple[int, int] = (0, 0)           # (x, y) of image[0, 0] in the camera's full image
    full_size: tuple[int, int] | None = None   # (width, height) of the full image; None: this image's

    def crop(self, box: tuple[int, int, int, int]) -> "Frame":
        """The part x0 ≤ x < x1, y0 ≤ y < y1 of this frame (a view, not a copy), knowing where it lies.

        A detector run on a crop reports pixels of the crop; a detector that needs absolute image
        positions (e.g. a screw's expected place) adds `origin` and reads `full_size`."""
        x0, y0, x1, y1 = box
        h, w = self.image.shape[:2]
        shift = np.array([x0, y0], float)
        projections = {k: np.asarray(v, float) - shift for k, v in self.projections.items()}
        return Frame(self.camera, self.index, self.time_s, self.image[y0:y1, x0:x1], projections,
                     (self.origin[0] + x0, self.origin[1] + y0), self.full_size or (w, h))


@runtime_checkable
class Camera(Protocol):
    """A source of frames; `name` is the rig role it plays (e.g. "overhead")."""

    name: str

    def grab(self) -> Frame:
        """The latest frame (never blocks longer than one frame period)."""


@dataclass
class Detection:
    """What a detector found in one frame: image points (P, 2) in pixels, or nothing.

    A detector that cannot find its target returns ``found=False`` with a `reason`, never a
    made-up point. `angle` is the image angle (radians, atan2(dv, du)) for detectors of a
    direction (e.g. a shaft, or the axis from points[0] to points[1]). `support`, when a detector
    gives it, is the box of pixels its result depended on (the patch it fitted with the margins
    its filters read): the run then tracks the feature in a window around it (`uibvs_bt.tracking`).
    """

    found: bool
    points: np.ndarray | None = None
    angle: float | None = None
    confidence: float = 1.0
    reason: str = ""
    support: tuple[int, int, int, int] | None = None   # (x0, y0, x1, y1): the pixels the result read

    @classmethod
    def not_found(cls, reason: str) -> "Detection":
        return cls(False, None, None, 0.0, reason)


@runtime_checkable
class Detector(Protocol):
    """Finds one feature (a point, several points, or a direction) in a frame.

    A detector may also offer ``detect_batch(frames) -> list[Detection]`` (one result per frame,
    in order) to look at every camera's frame of a tick at once, e.g. one batched network call;
    `detect_all` uses it when present.
    """

    def detect(self, frame: Frame) -> Detection:
        """The feature in this frame, or ``Detection.not_found(reason)``."""


@runtime_checkable
class BatchDetector(Protocol):
    """Optional detector capability: every camera's frame of a tick in one call."""

    def detect_batch(self, frames: list[Frame]) -> list[Detection]:
        """One result per frame, in order."""


def detect_all(detector: Detector, frames: Sequence[Frame]) -> list[Detection]:
    """Run a detector on several cameras' frames, batched when the detector supports it."""
    if isinstance(detector, BatchDetector):
        return list(detector.detect_batch(list(frames)))
    return [detector.detect(f) for f in frames]


@runtime_checkable
class Clock(Protocol):
    """Paces the tick loop at the camera frame rate. A simulated clock advances the world."""

    period_s: float

    def now(self) -> float: ...

    def wait_next(self) -> None: ...


class WallClock:
    """Real-time clock: `wait_next()` sleeps until the next frame period boundary. A tick that
    ends after that boundary is a late tick (counted in `late_ticks`): the next one starts at once,
    on the newest frames, rather than trying to catch up."""

    def __init__(self, period_s: float):
        if not period_s > 0:
            raise ValueError(f"period_s: expected > 0, got {period_s!r}")
        self.period_s = float(period_s)
        self._t0 = time.monotonic()
        self._next = self._t0 + self.period_s
        self.late_ticks = 0

    @property
    def epoch(self) -> float:
        """time.monotonic() at the clock's zero (for frame timestamps on the same clock)."""
        return self._t0

    def now(self) -> float:
        return time.monotonic() - self._t0

    def wait_next(self) -> None:
        now = time.monotonic()
        if self._next > now:
            time.sleep(self._next - now)
            self._next += self.period_s            # on schedule: no drift from sleep's overshoot
        else:
            self.late_ticks += 1
            self._next = now + self.period_s       # start the next tick now, due a period later


@dataclass
class RigContext:
    """Shared state while a rig is being built and run.

    Plugins built earlier can leave objects in `shared` for later ones (a simulated world that
    provides both the robot and the cameras); a simulation replaces `clock` with its own.
    `ground_truth` is filled by simulations only, for run records and accuracy checks.
    """

    seed: int | None = None
    clock: Any = None
    shared: dict[str, Any] = field(default_factory=dict)
    role: str | None = None        # the rig role of the plugin being built (e.g. "side")

    def ground_truth(self) -> dict[str, Any] | None:
        world = self.shared.get("world")
        fn = getattr(world, "ground_truth", None)
        return fn() if fn else None


def validate_params(factory, params):
    """A factory's `Params` from an instance or a plain mapping (validated), so plugins, tests and
    notebooks can pass either."""
    if isinstance(params, factory.Params):
        return params
    return factory.Params.model_validate({} if params is None else params)
