"""One servo, stepped one tick at a time: probe J, then update J and control on every frame.

This is what a behavior-tree leaf calls each tick. It never blocks and never talks to a robot:
it takes the measured robot coordinates and the features of this frame, and returns the
absolute target to command next (or None to hold).
"""
from __future__ import annotations

import enum
from dataclasses import dataclass

import numpy as np

from .controller import ControlStep, ControllerConfig, Outcome, ServoController
from .errors import ServoInputError, as_vector
from .features import Features
from .jacobian import JacobianEstimator
from .probe import ProbeStep, ProbeStepper


class Phase(enum.Enum):
    """Where the loop is: probing J, servoing with it, or finished."""

    PROBING = "probing"      # central-difference moves to (re-)initialise J
    SERVOING = "servoing"
    DONE = "done"


@dataclass
class LoopTick:
    """What the loop decided this tick."""

    outcome: Outcome
    phase: Phase
    target: np.ndarray | None          # absolute robot target to command, None = hold
    group_errors: np.ndarray | None    # per-group error (e.g. px per camera), None while probing
    reinits: int
    reason: str = ""
    control: ControlStep | None = None


class ServoLoop:
    """Estimator + controller + re-initialisation policy for one servo goal.

    `goal` is f*; `probe_steps` the central-difference step per axis. On STALLED or DIVERGED the
    loop probes J again from where the robot is, up to `max_reinits` times, before giving up.
    Probes (a `ProbeStepper`) wait until the robot reports it has settled, plus
    `probe_settle_ticks` frames (for camera latency), before reading the features. With `coast_when_lost`, a tick whose features
    are incomplete (at most the controller's `lost_ticks` in a row) repeats the last servo step
    instead of stopping: a feature that vanishes while passing an occluder's edge comes back,
    whereas a robot frozen where a camera cannot see the feature stays blind.
    """

    def __init__(self, goal, estimator: JacobianEstimator, config: ControllerConfig,
                 probe_steps, min_feature_change: float = 1.0, max_reinits: int = 2,
                 J0=None, probe_settle_ticks: int = 1, coast_when_lost: bool = False):
        self.goal = as_vector("goal", goal)
        self.estimator = estimator
        self.controller = ServoController(config)
        m = config.max_step.shape[0]
        self.probe_steps = np.broadcast_to(np.asarray(probe_steps, dtype=float), (m,)).copy()
        if not np.all(np.isfinite(self.probe_steps)) or np.any(self.probe_steps <= 0):
            raise ServoInputError(f"probe_steps: expected finite steps > 0, got {probe_steps!r}")
        self.min_feature_change = float(min_feature_change)
        if not isinstance(max_reinits, int) or max_reinits < 0:
            raise ServoInputError(f"max_reinits: expected an integer >= 0, got {max_reinits!r}")
        if not isinstance(probe_settle_ticks, int) or probe_settle_ticks < 0:
            raise ServoInputError(f"probe_settle_ticks: expected an integer >= 0, got {probe_settle_ticks!r}")
        self.max_reinits = max_reinits
        self.probe_settle_ticks = probe_settle_ticks
        self.reinits = 0
        self._m = m
        self._probe: ProbeStepper | None = None
        self._return_to: np.ndarray | None = None    # after a probe that ended unseen: its centre
        self._prev: tuple[np.ndarray, np.ndarray] | None = None
        self.coast_when_lost = bool(coast_when_lost)
        self._last_step: np.ndarray | None = None
        if J0 is not None:
            self.estimator.reset(J0, self.probe_steps)
            self.phase = Phase.SERVOING
        else:
            self.phase = Phase.PROBING
        self.last: LoopTick | None = None

    @property
    def J(self) -> np.ndarray:
        return self.estimator.J

    def set_goal(self, goal) -> None:
        """Replace f* (e.g. the goal was re-detected after a camera moved)."""
        self.goal = as_vector("goal", goal, self.goal.shape[0])

    def _finish(self, tick: LoopTick) -> LoopTick:
        if tick.outcome.finished:
            self.phase = Phase.DONE
        self.last = tick
        return tick

    def tick(self, r, features: Features, settled: bool = True) -> LoopTick:
        """Advance one frame. `r` are the measured robot coordinates at this frame's time."""
        if self.phase is Phase.DONE:
            raise ServoInputError("tick: this servo has finished; build a new ServoLoop")
        r = as_vector("r", r, self._m)
        if features.size != self.goal.shape[0]:
            raise ServoInputError(f"features: expected {self.goal.shape[0]} values to match the "
                                  f"goal, got {features.size}")
        if self.phase is Phase.PROBING:
            return self._finish(self._probe_tick(r, features, settled))
        return self._finish(self._servo_tick(r, features))

    # -- probing ---------------------------------------------------------------------------
    def _probe_tick(self, r: np.ndarray, features: Features, settled: bool) -> LoopTick:
        if self._probe is None:
            f0 = features.values if features.complete else None
            self._probe = ProbeStepper(r, self.probe_steps, self.min_feature_change,
                                       self.probe_settle_ticks, self.controller.config.lost_ticks, f0)
            self._return_to = None
            return self._probing("probe move 1", self._probe.next_target())
        if self._probe.wait(settled) is not None:
            return self._probing("settling")
        if self._return_to is not None:          # back where the features were seen: servo on
            return self._start_servoing(r, features)
        n = self._probe.moves_recorded + 1
        step = self._probe.record(r, features)
        if step in (ProbeStep.WAITING, ProbeStep.LOST):
            why = f"feature not seen during probe move {n} by {', '.join(features.missing)}"
            if step is ProbeStep.WAITING:
                return self._probing(why + " (waiting)")
            return LoopTick(Outcome.LOST, Phase.PROBING, None, None, self.reinits, why)
        if step is ProbeStep.NEXT:
            return self._probing(f"probe move {n + 1}", self._probe.next_target())
        J0 = self._probe.jacobian()      # ProbeError propagates: the caller must know why
        self.estimator.reset(J0, self._probe.steps)
        self.controller.reset()
        if not features.complete:
            self._return_to = self._probe.r0
            return self._probing("probe done: back to where the features were seen", self._return_to.copy())
        return self._start_servoing(r, features)

    def _probing(self, reason: str, target: np.ndarray | None = None) -> LoopTick:
        return LoopTick(Outcome.RUNNING, Phase.PROBING, target, None, self.reinits, reason)

    def _start_servoing(self, r: np.ndarray, features: Features) -> LoopTick:
        self._probe = None
        self._return_to = None
        self._prev = None
        self.phase = Phase.SERVOING
        return self._servo_tick(r, features)

    # -- servoing --------------------------------------------------------------------------
    def _servo_tick(self, r: np.ndarray, features: Features) -> LoopTick:
        if features.complete:
            if self._prev is not None:              # (across a gap of lost ticks too: still a secant)
                self.estimator.update(r - self._prev[0], features.values - self._prev[1])
            self._prev = (r, features.values)
        step = self.controller.step(features, self.goal, self.estimator.J)
        outcome = step.outcome
        if outcome in (Outcome.STALLED, Outcome.DIVERGED) and self.reinits < self.max_reinits:
            self.reinits += 1
            self.phase = Phase.PROBING
            tick = self._probe_tick(r, features, settled=True)
            tick.reason = f"{outcome.value}: re-initialising J ({self.reinits}/{self.max_reinits})"
            tick.group_errors = step.group_errors
            return tick
        target = None
        if outcome is Outcome.RUNNING and features.complete:
            target = r + step.step
            self._last_step = step.step
        elif outcome is Outcome.RUNNING and self.coast_when_lost and self._last_step is not None:
            target = r + self._last_step
        reason = "" if outcome is Outcome.RUNNING else outcome.value
        if not features.complete:
            reason = f"feature not seen by {', '.join(features.missing)}"
            if target is not None:
                reason += " (coasting)"
        return LoopTick(outcome, Phase.SERVOING, target, step.group_errors, self.reinits,
                        reason, step)
