"""Resolved-rate control law Δr = K·J⁺·(f* − f) (paper eqs. 5–6) with explicit stop rules."""
from __future__ import annotations

import enum
from collections import deque
from dataclasses import dataclass

import numpy as np

from .errors import ServoInputError, as_matrix, as_vector, positive
from .features import Features


class Outcome(enum.Enum):
    """What a servo step concluded. Everything but RUNNING ends the servo."""

    RUNNING = "running"
    CONVERGED = "converged"            # every group within tolerance for `settle_ticks` ticks
    STALLED = "stalled"                # error stopped shrinking
    DIVERGED = "diverged"              # error grew well beyond the best seen
    LOST = "lost"                      # a feature was missing in some camera for too long
    BUDGET_EXCEEDED = "budget_exceeded"  # tick budget used up

    @property
    def finished(self) -> bool:
        return self is not Outcome.RUNNING


def _damped_inverse_values(s: np.ndarray, damping: float, shape: tuple[int, int]) -> np.ndarray:
    """1/σ (plain, rank-truncated) or σ/(σ² + λ²) with λ = damping·σ_max, computed on σ/σ_max
    so that λ² cannot underflow; raises if the result is not finite."""
    if s.size == 0 or s[0] == 0.0:
        raise ServoInputError("J: the Jacobian is zero; no direction reduces the feature error")
    sn = s / s[0]
    if damping == 0.0:
        keep = sn > max(shape) * np.finfo(float).eps
        inv_n = np.where(keep, 1.0 / np.where(keep, sn, 1.0), 0.0)
    else:
        inv_n = sn / (sn * sn + damping * damping)
    with np.errstate(over="ignore", invalid="ignore"):
        inv = inv_n / s[0]
    if not np.all(np.isfinite(inv)):
        raise ServoInputError(f"J: singular values too small to invert (largest {s[0]:.3g})")
    return inv


def damped_pinv(J, damping: float = 0.0) -> np.ndarray:
    """Pseudo-inverse with Tikhonov damping λ = `damping`·σ_max: σ/(σ² + λ²) instead of 1/σ.

    Relative damping keeps it unit-free (pixels per count or per degree alike) and bounded for a
    rank-deficient J, where a plain pseudo-inverse would emit huge steps."""
    J = as_matrix("J", J)
    damping = positive("damping", damping, allow_zero=True)
    U, s, Vt = np.linalg.svd(J, full_matrices=False)
    return (Vt.T * _damped_inverse_values(s, damping, J.shape)) @ U.T


def damped_solve(J: np.ndarray, e: np.ndarray, damping: float) -> tuple[np.ndarray, float]:
    """J⁺·e with the damping of `damped_pinv`, without forming J⁺; also returns cond(J)."""
    U, s, Vt = np.linalg.svd(J, full_matrices=False)
    inv = _damped_inverse_values(s, damping, J.shape)
    cond = float(s[0] / s[-1]) if s[-1] > 0 else np.inf
    return Vt.T @ (inv * (U.T @ e)), cond


def max_step_from_speed(speed_limits, tick_period_s: float) -> np.ndarray:
    """Per-axis step limit for one tick: how far each axis may go at its speed limit."""
    v = as_vector("speed_limits", speed_limits)
    if np.any(v <= 0):
        raise ServoInputError(f"speed_limits: every axis needs a speed limit > 0, got {v}")
    return v * positive("tick_period_s", tick_period_s)


@dataclass
class AdaptiveGain:
    """Gain that grows as the error shrinks: K(e) = (K0 − K∞)·exp(−s·‖e‖/(K0 − K∞)) + K∞.

    Large errors move cautiously (K∞), small ones converge fast (K0); `slope` is dK/d‖e‖ at 0."""

    at_zero: float = 1.0
    at_infinity: float = 0.3
    slope: float = 0.05

    def __post_init__(self) -> None:
        positive("at_zero", self.at_zero)
        positive("at_infinity", self.at_infinity)
        positive("slope", self.slope)
        if self.at_infinity > self.at_zero:
            raise ServoInputError("at_infinity: must not exceed at_zero")

    def __call__(self, error_norm: float) -> float:
        span = self.at_zero - self.at_infinity
        if span == 0.0:
            return self.at_zero
        return span * np.exp(-self.slope * error_norm / span) + self.at_infinity


@dataclass
class ControllerConfig:
    """Settings of the control law and its stop rules; validated on construction.

    `tolerance` is per feature group (e.g. pixels per camera), a scalar or one per group.
    `point_tolerance` (optional, point features) also requires every image point — each
    consecutive (u, v) pair — to be within it: "every point within X px".
    `max_step` (robot units per tick, per axis) usually comes from `max_step_from_speed`; an
    axis may be unlimited (`inf`) where something else bounds the motion, e.g. the rig's safety
    envelope (`uibvs_bt.safety`).
    A feature missing for more than `lost_ticks` ticks in a row is LOST; `hold_ticks` more may
    pass first, with the robot held still, for a camera that comes back (a dropout, a frozen
    stream).
    """

    max_step: np.ndarray
    tolerance: float | list = 0.5
    gain: float = 0.5
    adaptive_gain: AdaptiveGain | None = None
    damping: float = 1e-3
    settle_ticks: int = 3
    stall_window: int = 30
    stall_ratio: float = 0.98
    divergence_ratio: float = 4.0
    max_ticks: int = 3000
    lost_ticks: int = 3
    hold_ticks: int = 0
    point_tolerance: float | None = None

    def __post_init__(self) -> None:
        limits = np.atleast_1d(np.asarray(self.max_step, dtype=float))
        if limits.ndim != 1 or limits.size == 0 or np.any(np.isnan(limits)) or np.any(limits <= 0):
            raise ServoInputError(f"max_step: every axis needs a step limit > 0 (inf: unlimited), "
                                  f"got {self.max_step!r}")
        self.max_step = limits
        tol = np.atleast_1d(np.asarray(self.tolerance, dtype=float))
        if tol.ndim != 1 or not np.all(np.isfinite(tol)) or np.any(tol <= 0):
            raise ServoInputError(f"tolerance: expected positive value(s), got {self.tolerance!r}")
        if self.point_tolerance is not None:
            positive("point_tolerance", self.point_tolerance)
        positive("gain", self.gain)
        positive("damping", self.damping, allow_zero=True)
        for name in ("settle_ticks", "stall_window", "max_ticks"):
            v = getattr(self, name)
            if not isinstance(v, (int, np.integer)) or v < 1:
                raise ServoInputError(f"{name}: expected an integer >= 1, got {v!r}")
        for name in ("lost_ticks", "hold_ticks"):
            v = getattr(self, name)
            if not isinstance(v, (int, np.integer)) or v < 0:
                raise ServoInputError(f"{name}: expected an integer >= 0, got {v!r}")
        if not 0 < self.stall_ratio <= 1:
            raise ServoInputError(f"stall_ratio: expected 0 < stall_ratio <= 1, got {self.stall_ratio}")
        if self.divergence_ratio <= 1:
            raise ServoInputError(f"divergence_ratio: expected > 1, got {self.divergence_ratio}")


@dataclass
class ControlStep:
    """One controller decision: the outcome, the step to take (zeros unless RUNNING) and errors."""

    outcome: Outcome
    step: np.ndarray
    group_errors: np.ndarray
    error_norm: float
    gain: float = 0.0
    clamped: bool = False
    condition: float = np.nan          # cond(J) used for this step
    settled_error: float = np.nan      # CONVERGED: worst group of the error averaged over settle_ticks


class ServoController:
    """Stateful control law: computes Δr and decides when to stop.

    Convergence uses the error averaged over the last `settle_ticks` ticks (per group), so pixel
    noise neither blocks nor fakes convergence. Stall: over the last `stall_window` ticks, the
    mean worst-group error of the newer half is not below `stall_ratio` × that of the older
    half (halves, not single ticks, so noise does not look like a stall). Divergence: the error
    exceeds `divergence_ratio` × the best seen (and the tolerance)."""

    def __init__(self, config: ControllerConfig):
        self.config = config
        self.reset()

    def reset(self) -> None:
        c = self.config
        self.ticks = 0
        self._recent: deque = deque()
        self._recent_sum = None
        self._history = deque(maxlen=c.stall_window + 1)
        self._best = np.inf
        self._lost_run = 0

    @property
    def lost_run(self) -> int:
        """Ticks in a row (up to this one) whose features were incomplete."""
        return self._lost_run

    def _tolerance(self, groups: int) -> np.ndarray:
        tol = np.atleast_1d(np.asarray(self.config.tolerance, dtype=float))
        if tol.size == 1:
            return np.full(groups, tol[0])
        if tol.size != groups:
            raise ServoInputError(f"tolerance: {tol.size} values given for {groups} feature groups")
        return tol

    def _settled_error(self, error: np.ndarray) -> np.ndarray | None:
        """Running mean of the error vector over the last `settle_ticks` ticks (None until full)."""
        n = self.config.settle_ticks
        self._recent.append(error)
        self._recent_sum = error.copy() if self._recent_sum is None else self._recent_sum + error
        if len(self._recent) > n:
            self._recent_sum -= self._recent.popleft()
        return self._recent_sum / n if len(self._recent) == n else None

    def step(self, features: Features, goal, J) -> ControlStep:
        """Decide the next move from the current features, the goal f* and the Jacobian."""
        c = self.config
        m = c.max_step.shape[0]
        k = features.size
        J = np.asarray(J, dtype=float)
        if J.shape != (k, m) or not np.all(np.isfinite(J)):
            as_matrix("J", J, (k, m))                     # raises with the precise reason
            raise ServoInputError(f"J: expected finite values of shape {(k, m)}")
        goal = as_vector("goal", goal, k)
        zero = np.zeros(m)
        self.ticks += 1
        n_groups = len(features.group_sizes)
        if not features.complete:
            self._lost_run += 1
            self._recent.clear()
            self._recent_sum = None
            outcome = Outcome.LOST if self._lost_run > c.lost_ticks + c.hold_ticks else self._budget()
            return ControlStep(outcome, zero, np.full(n_groups, np.nan), np.nan)
        self._lost_run = 0
        error = goal - features.values
        group_err = features.group_norms(error)
        worst = float(group_err.max())
        self._history.append(worst)
        self._best = min(self._best, worst)
        tol = self._tolerance(n_groups)

        settled = self._settled_error(error)
        if settled is not None and np.all(features.group_norms(settled) <= tol) and self._points_within(settled):
            return ControlStep(Outcome.CONVERGED, zero, group_err, worst,
                               settled_error=float(features.group_norms(settled).max()))
        if worst > c.divergence_ratio * self._best and worst > tol.max():
            return ControlStep(Outcome.DIVERGED, zero, group_err, worst)
        if len(self._history) > c.stall_window and self._stalled() and np.any(group_err > tol):
            return ControlStep(Outcome.STALLED, zero, group_err, worst)
        if self.ticks > c.max_ticks:
            return ControlStep(Outcome.BUDGET_EXCEEDED, zero, group_err, worst)

        gain = c.adaptive_gain(float(np.sqrt(error @ error))) if c.adaptive_gain else c.gain
        dr, cond = damped_solve(J, error, c.damping)
        dr *= gain
        # Scale the whole step (not each axis) so its direction is kept.
        ratio = float(np.max(np.abs(dr) / c.max_step))
        clamped = ratio > 1.0
        if clamped:
            dr /= ratio
        if not np.all(np.isfinite(dr)):
            raise ServoInputError("J: the control law produced a non-finite step; check the Jacobian")
        return ControlStep(Outcome.RUNNING, dr, group_err, worst, gain, clamped, cond)

    def _points_within(self, error: np.ndarray) -> bool:
        """Every (u, v) pair of the error within `point_tolerance` (True when it is not set)."""
        tol = self.config.point_tolerance
        if tol is None:
            return True
        if error.size % 2:
            raise ServoInputError(f"point_tolerance: needs point features ((u, v) pairs), got {error.size} values")
        return bool(np.all(np.hypot(error[0::2], error[1::2]) <= tol))

    def _stalled(self) -> bool:
        h = np.fromiter(self._history, float)
        half = h.size // 2
        return h[-half:].mean() > self.config.stall_ratio * h[:half].mean()

    def _budget(self) -> Outcome:
        return Outcome.BUDGET_EXCEEDED if self.ticks > self.config.max_ticks else Outcome.RUNNING
