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
from .noise import FeatureNoise, NoiseAware, OutlierGate
from .probe import ProbeStep, ProbeStepper, ProbeTimeout


class Phase(enum.Enum):
    """Where the loop is: probing J, servoing with it, or finished."""

    RESTING = "resting"      # noise-aware: the features at rest, to measure their noise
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
    hold: bool = False                 # features lost past the coasting ticks: stop the robot


class ServoLoop:
    """Estimator + controller + re-initialisation policy for one servo goal.

    `goal` is f*; `probe_steps` the central-difference step per axis. On STALLED or DIVERGED the
    loop probes J again from where the robot is, up to `max_reinits` times, before giving up.
    Probes (a `ProbeStepper`) wait until the robot reports it has settled, plus
    `probe_settle_ticks` frames (for camera latency), before reading the features. With
    `coast_when_lost`, a tick whose features are incomplete (at most `coast_ticks` in a row,
    default and at most the controller's `lost_ticks`; the leaves pass the safety envelope's
    blind-command limit) repeats the last servo step instead of stopping: a feature that vanishes
    while passing an occluder's edge comes back, whereas a robot frozen where a camera cannot see
    the feature stays blind. Past that the loop asks for the robot to be held still (`hold`) and
    waits, up to the controller's `hold_ticks` more, for the features to return.

    With `noise_aware` (a `NoiseAware`), the loop first watches the features at rest for a few
    frames and measures their noise σ per feature; then probe steps must change some feature by
    k·σ (grown until they do), moves predicted to change the features by less than a few σ do not
    update J, and a frame whose prediction error stands out (an outlier jump) is treated as a
    missed frame. `noise` holds the measurement (None without `noise_aware`).
    """

    def __init__(self, goal, estimator: JacobianEstimator, config: ControllerConfig,
                 probe_steps, min_feature_change: float = 1.0, max_reinits: int = 2,
                 J0=None, probe_settle_ticks: int = 1, coast_when_lost: bool = False,
                 noise_aware: NoiseAware | None = None, coast_ticks: int | None = None):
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
        self.coast_ticks = config.lost_ticks if coast_ticks is None else coast_ticks
        if not isinstance(self.coast_ticks, int) or self.coast_ticks < 0:
            raise ServoInputError(f"coast_ticks: expected an integer >= 0, got {coast_ticks!r}")
        self._last_step: np.ndarray | None = None
        self.noise_aware = noise_aware
        self.noise: FeatureNoise | None = None
        self._rest: list[np.ndarray] = []          # feature vectors seen at rest
        self._rest_ticks = self._rest_missed = 0
        self._gate: OutlierGate | None = None
        if J0 is not None:
            self.estimator.reset(J0, self.probe_steps)
            self.phase = Phase.SERVOING
        else:
            self.phase = Phase.PROBING
        if noise_aware is not None:
            self.phase = Phase.RESTING
        self.last: LoopTick | None = None

    @property
    def J(self) -> np.ndarray:
        return self.estimator.J

    @property
    def _blind_ticks(self) -> int:
        """Ticks a still robot (at rest, at a probe point) may wait for a missing feature."""
        c = self.controller.config
        return c.lost_ticks + c.hold_ticks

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
        if self.phase is Phase.RESTING:
            return self._finish(self._rest_tick(r, features, settled))
        if self.phase is Phase.PROBING:
            return self._finish(self._probe_tick(r, features, settled))
        return self._finish(self._servo_tick(r, features))

    # -- resting (noise-aware) ---------------------------------------------------------------
    def _rest_tick(self, r: np.ndarray, features: Features, settled: bool) -> LoopTick:
        cfg = self.noise_aware
        self._rest_ticks += 1
        if self._rest_ticks > cfg.rest_frames + 300:
            raise ProbeTimeout(300)
        if settled and features.complete:
            self._rest.append(features.values.copy())
        elif not features.complete:
            self._rest_missed += 1
            if self._rest_missed > self._blind_ticks:
                return LoopTick(Outcome.LOST, Phase.RESTING, None, None, self.reinits,
                                f"feature not seen at rest by {', '.join(features.missing)}")
        if len(self._rest) < cfg.rest_frames:
            return LoopTick(Outcome.RUNNING, Phase.RESTING, None, None, self.reinits,
                            f"measuring the feature noise ({len(self._rest)}/{cfg.rest_frames})")
        self.noise = FeatureNoise(np.array(self._rest), cfg.floor)
        self._gate = OutlierGate(self.noise, cfg.outlier_snr)
        if self.estimator.initialised:                  # started from a given J: servo on
            self.phase = Phase.SERVOING
            return self._servo_tick(r, features)
        self.phase = Phase.PROBING
        return self._probe_tick(r, features, settled)

    # -- probing ---------------------------------------------------------------------------
    def _probe_tick(self, r: np.ndarray, features: Features, settled: bool) -> LoopTick:
        if self._probe is None:
            f0 = features.values if features.complete else None
            if self.noise is not None and f0 is not None and not self.reinits:
                f0 = self.noise.mean                     # the rest frames' mean: less noisy
            snr = self.noise_aware.probe_snr if self.noise_aware is not None else 0.0
            self._probe = ProbeStepper(r, self.probe_steps, self.min_feature_change,
                                       self.probe_settle_ticks, self._blind_ticks, f0,
                                       noise=self.noise, min_snr=snr)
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

    def _is_outlier(self, r: np.ndarray, features: Features) -> bool:
        """Noise-aware: this frame's features jumped away from what the last move predicts."""
        if self._gate is None or self._prev is None or not self.estimator.initialised:
            return False
        predicted = self.estimator.J @ (r - self._prev[0])
        return self._gate.is_outlier(features.values - self._prev[1] - predicted)

    def _informative(self, dr: np.ndarray) -> bool:
        """Noise-aware: the move is predicted to change some feature by a few σ (else it would
        update J with mostly noise). Always True without a noise model."""
        if self.noise is None or not self.estimator.initialised:
            return True
        return bool(np.max(self.noise.snr(self.estimator.J @ dr)) >= self.noise_aware.update_snr)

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
        outlier = features.complete and self._is_outlier(r, features)
        if outlier:
            features = features.without_values()
        if features.complete:
            if self._prev is not None and self._informative(r - self._prev[0]):
                # (across a gap of lost ticks too: still a secant)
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
        holding = not features.complete and self.controller.lost_run > min(self.coast_ticks,
                                                                          self.controller.config.lost_ticks)
        if (outcome is Outcome.RUNNING and self.coast_when_lost and self._last_step is not None
                and not features.complete and not holding):
            target = r + self._last_step
        reason = "" if outcome is Outcome.RUNNING else outcome.value
        if not features.complete:
            reason = (f"outlier frame (prediction error > {self.noise_aware.outlier_snr:g} σ): treated as missed"
                      if outlier else f"feature not seen by {', '.join(features.missing)}")
            if target is not None:
                reason += " (coasting)"
            elif holding and outcome is Outcome.RUNNING:
                reason += " (holding still, waiting for it)"
        return LoopTick(outcome, Phase.SERVOING, target, step.group_errors, self.reinits,
                        reason, step, hold=holding and outcome is Outcome.RUNNING)
