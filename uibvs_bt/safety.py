"""The safety envelope: every robot command of a run passes through it, whatever leaf sent it.

A rig file declares the envelope (`envelope:`, see `EnvelopeSpec`); the run context puts a
`GuardedRobot` between the leaves and the robot, so no leaf — built in or from a plugin — can
send a command outside it:

- a non-finite target, or a command while the robot reports non-finite coordinates, is refused;
- a target outside the workspace is clipped onto it;
- a step longer than `max_step` (or than `max_speed` allows in one frame period) is shortened
  along its own direction, and the rest of the way is pursued one bounded step a tick;
- motion without a fresh detection ("blind": a detector the leaf asked this tick found nothing,
  or only in a stale or non-finite frame) is allowed for at most `max_blind_ticks` commands and
  within `max_blind_distance` of where the features were last seen, then refused.

A refusal stops the robot and raises `EnvelopeRefusal`; the leaf that commanded fails with its
reason. Every clip and refusal is an event in the run's events.jsonl (node `envelope`).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Annotated, Callable, Optional

import numpy as np
from pydantic import AfterValidator, BaseModel, ConfigDict, Field

from .interfaces import ForwardSpin, Robot, RobotWrapper, wrapper_class
from .numbers import Finite, Positive


class EnvelopeRefusal(RuntimeError):
    """A command was refused by the safety envelope; the robot has been stopped."""


def _ordered(limits: tuple[float, float]) -> tuple[float, float]:
    if not limits[0] < limits[1]:
        raise ValueError(f"min must be < max, got [{limits[0]}, {limits[1]}]")
    return limits


Limits = Annotated[tuple[Finite, Finite], AfterValidator(_ordered)]


class EnvelopeSpec(BaseModel):
    """The `envelope:` section of a rig file; per-axis values are keyed by robot axis name.

    Example::

        envelope:
          workspace: {x: [0, 40000], y: [0, 40000], z: [0, 20000]}   # [min, max] per axis
          max_step: {x: 2000, y: 2000, z: 2000}       # per command, from the measured position
          max_speed: {x: 8000, y: 8000, z: 8000}      # units/s; also caps the servo speed
          max_blind_ticks: 3                          # blind commands in a row
          max_blind_distance: {x: 800, y: 800, z: 800}    # from where the features were last seen
    """

    model_config = ConfigDict(extra="forbid")

    workspace: dict[str, Limits] = Field(
        default_factory=dict, description="[min, max] per axis name, robot units (default: unbounded)")
    max_step: dict[str, Positive] = Field(
        default_factory=dict, description="largest distance of a target from the measured position per "
                                          "axis, robot units (default: unbounded)")
    max_speed: dict[str, Positive] = Field(
        default_factory=dict, description="largest speed per axis, robot units/s; caps the robot's "
                                          "speed limits and one tick's step (default: the robot's limits)")
    max_blind_ticks: int = Field(3, ge=0, strict=True, description="commands in a row without a fresh detection")
    max_blind_distance: dict[str, Positive] = Field(
        default_factory=dict, description="how far a blind command may reach from where the features "
                                          "were last seen, per axis (default: max_blind_ticks + 1 frame "
                                          "periods of travel at the speed limit)")

    def axes_named(self) -> set[str]:
        """Every axis name the envelope mentions."""
        return set(self.workspace) | set(self.max_step) | set(self.max_speed) | set(self.max_blind_distance)


@dataclass
class Envelope:
    """An `EnvelopeSpec` resolved on a robot's axes: one array entry per axis (inf = unbounded)."""

    names: tuple[str, ...]
    lower: np.ndarray
    upper: np.ndarray
    max_step: np.ndarray
    max_speed: np.ndarray
    max_blind_ticks: int
    max_blind_distance: np.ndarray | None     # None: derived from the speed limits and the period

    @classmethod
    def resolve(cls, spec: EnvelopeSpec | None, names, period_s: float) -> "Envelope":
        """Per-axis arrays for `names`; ValueError naming any axis the robot does not have."""
        spec = spec or EnvelopeSpec()
        names = tuple(names)
        unknown = sorted(spec.axes_named() - set(names))
        if unknown:
            raise ValueError(f"envelope names axis {unknown[0]!r}, which the robot does not have "
                             f"(axes: {', '.join(names)})")
        m = len(names)

        def per_axis(values: dict[str, float], default: float) -> np.ndarray:
            return np.array([float(values.get(n, default)) for n in names]) if m else np.zeros(0)
        lower = np.array([spec.workspace[n][0] if n in spec.workspace else -np.inf for n in names])
        upper = np.array([spec.workspace[n][1] if n in spec.workspace else np.inf for n in names])
        step = per_axis(spec.max_step, np.inf)
        speed = per_axis(spec.max_speed, np.inf)
        step = np.minimum(step, speed * float(period_s))       # one frame period at max_speed
        blind = per_axis(spec.max_blind_distance, np.nan) if spec.max_blind_distance else None
        if blind is not None:
            blind = np.where(np.isnan(blind), np.inf, blind)
        return cls(names, lower, upper, step, speed, spec.max_blind_ticks, blind)


@dataclass
class GuardCounts:
    """What the guard did during a run (for studies and the run summary)."""

    sent: int = 0
    clipped_workspace: int = 0
    clipped_step: int = 0
    refused: dict[str, int] = field(default_factory=dict)     # reason kind → count

    @property
    def refusals(self) -> int:
        return sum(self.refused.values())


# Observation of this tick, as the run context reports it: True = every detection asked for
# was found in a fresh frame, False = at least one was not, None = no detection was asked for.
Observation = Callable[[], Optional[bool]]
Event = Callable[[str, str], None]          # (status, message) → an events.jsonl line


class GuardedRobot(RobotWrapper):
    """A `Robot` that enforces an `Envelope` on another one (see the module docstring).

    `observation` says whether this tick's detections were complete; `event` records clips and
    refusals. Build it with `guard_robot`, which keeps the optional capabilities of the wrapped
    robot (spinning, unit conversions). Leaves reach the robot only through this guard
    (`RunContext.robot`)."""

    def __init__(self, robot: Robot, envelope: Envelope, period_s: float,
                 observation: Observation = lambda: None, event: Event = lambda status, msg: None):
        super().__init__(robot)
        self.envelope, self.period_s = envelope, float(period_s)
        self.observation, self.event = observation, event
        self.counts = GuardCounts()
        self._pending: np.ndarray | None = None     # a step-clipped target still to be reached
        self._blind_commands = 0
        self._seen_at: np.ndarray | None = None     # measured position when features were last seen
        self._clipping: set[str] = set()            # clip kinds of the last command (one event a streak)

    # -- Robot protocol (coordinates() as the wrapped robot's) -----------------------------
    def speed_limits(self) -> np.ndarray:
        return np.minimum(np.asarray(self.robot.speed_limits(), dtype=float), self.envelope.max_speed)

    def is_settled(self) -> bool:
        """Settled at the target that was asked for, not at a bounded step on the way to it."""
        return self._pending is None and self.robot.is_settled()

    def stop(self) -> None:
        self._pending = None
        self.robot.stop()

    def command(self, target) -> None:
        """Send `target` within the envelope (clipped), or refuse: stop and raise EnvelopeRefusal."""
        target = np.asarray(target, dtype=float)
        m = len(self.coordinate_names)
        if target.shape != (m,):
            self._refuse("shape", f"target has shape {target.shape}, the robot has {m} axes")
        if not np.all(np.isfinite(target)):
            self._refuse("non_finite", f"non-finite target {target.tolist()}")
        r = np.asarray(self.robot.coordinates(), dtype=float)
        if not np.all(np.isfinite(r)):
            self._refuse("non_finite", f"the robot reports non-finite coordinates {r.tolist()}")
        seen = self.observation()
        if seen is False:
            self._check_blind(r, target)
        else:
            self._blind_commands = 0
            self._seen_at = r.copy() if seen else None
        self._send(r, target)

    # -- bookkeeping -----------------------------------------------------------------------
    def begin_tick(self) -> None:
        """Pursue a step-clipped target by one more bounded step (called once a tick, before the
        tree). A pursuit after a blind tick is dropped instead: the leaf decides again."""
        if self._pending is None:
            return
        if self._blind_commands:
            self.stop()
            return
        r = np.asarray(self.robot.coordinates(), dtype=float)
        if np.all(np.isfinite(r)):
            self._send(r, self._pending)

    def _check_blind(self, r: np.ndarray, target: np.ndarray) -> None:
        env = self.envelope
        self._blind_commands += 1
        if self._blind_commands > env.max_blind_ticks:
            self._refuse("blind_ticks", f"{self._blind_commands} commands in a row without a fresh detection "
                                        f"(envelope max_blind_ticks={env.max_blind_ticks}); the tool or goal "
                                        f"is not seen: check the cameras and detectors")
        origin = self._seen_at if self._seen_at is not None else r
        reach = env.max_blind_distance
        if reach is None:        # the blind commands' travel, plus the one sent while still seeing
            reach = (env.max_blind_ticks + 1) * self.period_s * self.speed_limits()
        far = np.abs(target - origin) > reach * (1 + 1e-9)       # exactly at the limit is within
        if np.any(far):
            i = int(np.argmax(far))
            self._refuse("blind_distance",
                         f"a move without a fresh detection would take axis {self.coordinate_names[i]} "
                         f"{abs(target[i] - origin[i]):.6g} from where the features were last seen "
                         f"(limit {reach[i]:.6g}); raise envelope max_blind_distance or keep the "
                         f"features in view")

    def _send(self, r: np.ndarray, target: np.ndarray) -> None:
        env, names = self.envelope, self.coordinate_names
        clips: dict[str, str] = {}
        inside = np.clip(target, env.lower, env.upper)
        if np.any(inside != target):
            self.counts.clipped_workspace += 1
            i = int(np.argmax(inside != target))
            clips["workspace"] = (f"target clipped to the workspace: axis {names[i]} "
                                  f"{target[i]:.6g} → {inside[i]:.6g}")
        step = inside - r
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = np.where(step != 0, np.abs(step) / env.max_step, 0.0)
        worst = float(np.max(ratio)) if ratio.size else 0.0
        sent, self._pending = inside, None
        if worst > 1.0:
            self.counts.clipped_step += 1
            i = int(np.argmax(ratio))
            sent, self._pending = r + step / worst, inside
            clips["step"] = (f"step shortened to max_step: axis {names[i]} {step[i]:.6g} → "
                             f"{sent[i] - r[i]:.6g}; pursuing the target one step a tick")
        for kind, message in clips.items():     # one event per streak; the counts have every clip
            if kind not in self._clipping:
                self.event("CLIP", message)
        self._clipping = set(clips)
        self.counts.sent += 1
        self.robot.command(sent)

    def _refuse(self, kind: str, message: str) -> None:
        self.counts.refused[kind] = self.counts.refused.get(kind, 0) + 1
        self._pending = None
        try:
            self.robot.stop()
        finally:
            self.event("REFUSE", message + "; robot stopped")
        raise EnvelopeRefusal(message)


class _GuardedSpin(ForwardSpin):
    """What a guarded Spinner does with a spin: a non-finite rate is refused, else sent."""

    def spin(self, rate_deg_s: float) -> None:
        if not math.isfinite(rate_deg_s):
            self._refuse("non_finite", f"non-finite spin rate {rate_deg_s!r}")
        self.robot.spin(rate_deg_s)


def guard_robot(robot: Robot, envelope: Envelope, period_s: float, observation: Observation = lambda: None,
                event: Event = lambda status, msg: None) -> GuardedRobot:
    """`robot` behind `envelope`, keeping the optional capabilities it has (and no others, so
    `isinstance(guarded, Spinner)` answers as it would for the robot)."""
    return wrapper_class(GuardedRobot, robot, _GuardedSpin)(robot, envelope, period_s, observation, event)
