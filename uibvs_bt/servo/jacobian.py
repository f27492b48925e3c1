"""Image Jacobian J = ∂f/∂r: finite-difference initialisation and online updates.

Initialisation is the paper's central difference (eq. 3) as a step-by-step probe so a behavior
tree can run it one move per tick. Online updates from each observed (Δr, Δf) pair sit behind
one `JacobianEstimator` interface: Broyden rank-1 (closed form), the paper's Levenberg–Marquardt
formulation (scipy), and recursive least squares with forgetting.
"""
from __future__ import annotations

from abc import ABC, abstractmethod

import numpy as np

from .errors import ProbeError, ServoInputError, as_matrix, as_vector, positive


class CentralDifferenceProbe:
    """Paper eq. 3: J0[:, j] = (f(r + h_j e_j) − f(r − h_j e_j)) / (2 h_j), one move at a time.

    Ask `next_target()` for where to move, let the robot settle there, then `record()` the
    measured coordinates and features. After 2m records `jacobian()` is available. Columns use
    the *measured* displacement, so a robot that stopped short (e.g. at a limit) still yields a
    correct slope, and a probe that barely moved the features raises `ProbeError`.

    A probe pose where the features are not seen (the tool hidden behind or inside an object
    next to the goal) is recorded with `record_unseen()`; given the features `f0` at r0, that
    axis then falls back to the one-sided difference from r0 to the pose that was seen.

    An axis whose two poses changed the features by less than `min_feature_change` is probed
    again with its step doubled, up to `max_growth` times the step it was given (1: never), so a
    step chosen too small for the camera's view costs a few moves, not the servo. `steps` holds
    the steps actually used.
    """

    def __init__(self, r0, steps, min_feature_change: float = 1.0, f0=None, max_growth: float = 8.0,
                 noise=None, min_snr: float = 0.0):
        self.r0 = as_vector("r0", r0)
        m = self.r0.shape[0]
        steps_arr = np.broadcast_to(np.asarray(steps, dtype=float), (m,)).copy() \
            if np.ndim(steps) == 0 else as_vector("steps", steps, m)
        if not np.all(np.isfinite(steps_arr)) or np.any(steps_arr <= 0):
            raise ServoInputError(f"steps: every probe step must be finite and > 0, got {steps_arr}")
        self.steps = steps_arr
        self.min_feature_change = positive("min_feature_change", min_feature_change, allow_zero=True)
        self.f0 = None if f0 is None else as_vector("f0", f0)
        self.max_growth = positive("max_growth", max_growth)
        if self.max_growth < 1.0:
            raise ServoInputError(f"max_growth: expected >= 1 (1 = never grow), got {max_growth!r}")
        self._first_steps = self.steps.copy()
        self._targets = [self.r0 + s * h * np.eye(m)[j]
                         for j, h in enumerate(self.steps) for s in (+1.0, -1.0)]
        self._records: list[tuple[np.ndarray, np.ndarray | None]] = []
        self.regrown: list[int] = []         # axes probed again with a larger step, in order
        self.noise, self.min_snr = noise, float(min_snr)     # a FeatureNoise: also k·σ per feature

    @property
    def m(self) -> int:
        return self.r0.shape[0]

    @property
    def done(self) -> bool:
        return len(self._records) == len(self._targets)

    @property
    def moves_total(self) -> int:
        return len(self._targets)

    @property
    def moves_recorded(self) -> int:
        return len(self._records)

    def next_target(self) -> np.ndarray | None:
        """Absolute robot coordinates of the next probe position, or None when all are recorded."""
        return None if self.done else self._targets[len(self._records)].copy()

    def record(self, r_measured, features) -> None:
        """Store the robot coordinates and feature values observed at the last requested target."""
        if self.done:
            raise ServoInputError("record: all probe positions have already been recorded")
        r = as_vector("r_measured", r_measured, self.m)
        f = as_vector("features", features)
        size = next((g.shape for _, g in self._records if g is not None),
                    None if self.f0 is None else self.f0.shape)
        if size is not None and f.shape != size:
            raise ServoInputError(f"features: expected {size[0]} values, got {f.shape[0]}")
        self._records.append((r, f))
        self._grow_if_too_small()

    def can_do_without(self) -> bool:
        """Whether the pose now due may go unseen: the other pose of its axis was seen (or is
        still to come) and the features at r0 are known."""
        if self.done or self.f0 is None:
            return False
        i = len(self._records)
        return i % 2 == 0 or self._records[i - 1][1] is not None

    def record_unseen(self, r_measured) -> None:
        """The features were not seen at the last requested target (see `can_do_without`)."""
        if not self.can_do_without():
            raise ServoInputError("record_unseen: this axis needs the features at this pose")
        self._records.append((as_vector("r_measured", r_measured, self.m), None))
        self._grow_if_too_small()

    def _too_small(self, df: np.ndarray) -> bool:
        """Too small a change: its norm below min_feature_change or, with a noise model, no
        feature changed by min_snr noise units."""
        if float(np.sqrt(df @ df)) < self.min_feature_change:
            return True
        return self.noise is not None and self.min_snr > 0 and float(np.max(self.noise.snr(df))) < self.min_snr

    def _axis_df(self, j: int) -> np.ndarray:
        (_, f_plus), (_, f_minus) = self._records[2 * j], self._records[2 * j + 1]
        return (self.f0 if f_plus is None else f_plus) - (self.f0 if f_minus is None else f_minus)

    def _axis_change(self, j: int) -> tuple[float, float, bool]:
        """(feature change, measured displacement, one-sided) of axis j's recorded pair."""
        (r_plus, f_plus), (r_minus, f_minus) = self._records[2 * j], self._records[2 * j + 1]
        one_sided = f_plus is None or f_minus is None
        if f_plus is None:
            r_plus, f_plus = self.r0, self.f0
        if f_minus is None:
            r_minus, f_minus = self.r0, self.f0
        df = f_plus - f_minus
        return float(np.sqrt(df @ df)), float(r_plus[j] - r_minus[j]), one_sided

    def _grow_if_too_small(self) -> None:
        """After an axis's second pose: too small a change → probe that axis again, step × 2."""
        n = len(self._records)
        if n % 2:
            return
        j = n // 2 - 1
        change, dr, one_sided = self._axis_change(j)
        if not self._too_small(self._axis_df(j)) or abs(dr) < 0.1 * self.steps[j]:
            return                        # fine, or a robot that stopped short: growing won't help
        grown = min(2.0 * self.steps[j], self.max_growth * self._first_steps[j])
        if grown <= self.steps[j]:
            return                        # at the growth limit: jacobian() says why
        self.steps[j] = grown
        e = np.eye(self.m)[j]
        self._targets[2 * j], self._targets[2 * j + 1] = self.r0 + grown * e, self.r0 - grown * e
        del self._records[2 * j:]
        self.regrown.append(j)

    def jacobian(self) -> np.ndarray:
        """The Jacobian (k × m): central differences, one-sided where a pose was unseen;
        ProbeError if an axis moved too little."""
        if not self.done:
            raise ServoInputError(f"jacobian: only {len(self._records)} of {self.moves_total} "
                                  f"probe moves recorded")
        cols = []
        for j in range(self.m):
            change, dr, one_sided = self._axis_change(j)
            if abs(dr) < 0.1 * self.steps[j]:
                requested = (1.0 if one_sided else 2.0) * self.steps[j]
                raise ProbeError(j, change, self.min_feature_change,
                                 f"robot moved only {dr:.4g} of the requested {requested:.4g}")
            if self._too_small(self._axis_df(j)):
                grown = self.steps[j] / self._first_steps[j]
                detail = f"with the step grown {grown:g}x to {self.steps[j]:.4g}" if grown > 1 else ""
                if change >= self.min_feature_change:          # it was the noise test
                    snr = float(np.max(self.noise.snr(self._axis_df(j))))
                    detail = (f"no feature changed by {self.min_snr:g} noise units (best {snr:.3g}); "
                              + detail).rstrip("; ")
                raise ProbeError(j, change, self.min_feature_change, detail)
            (r_plus, f_plus), (r_minus, f_minus) = self._records[2 * j], self._records[2 * j + 1]
            if f_plus is None:
                r_plus, f_plus = self.r0, self.f0
            if f_minus is None:
                r_minus, f_minus = self.r0, self.f0
            cols.append((f_plus - f_minus) / (r_plus[j] - r_minus[j]))
        return np.column_stack(cols)


class JacobianEstimator(ABC):
    """Keeps J up to date from observed (Δr, Δf) pairs.

    Moves too small to carry information are skipped: ‖Δr‖ below `min_step` (robot units), or
    a predicted feature change ‖JΔr‖ below `min_feature_step` (feature units, e.g. a few times
    the pixel noise) — such moves show mostly detector noise and would drag J off.
    `max_residual` (optional) skips updates whose prediction error ‖Δf − JΔr‖ exceeds it, e.g.
    a camera bumped between two frames.
    """

    def __init__(self, min_step: float = 0.0, min_feature_step: float = 0.0,
                 max_residual: float | None = None):
        self.min_step = positive("min_step", min_step, allow_zero=True)
        self.min_feature_step = positive("min_feature_step", min_feature_step, allow_zero=True)
        self.max_residual = None if max_residual is None else positive("max_residual", max_residual)
        self._J: np.ndarray | None = None
        self.updates_applied = 0
        self.updates_skipped = 0

    @property
    def J(self) -> np.ndarray:
        if self._J is None:
            raise ServoInputError("J: the estimator has no Jacobian yet; call reset(J0) first")
        return self._J

    @property
    def initialised(self) -> bool:
        return self._J is not None

    def reset(self, J0, step_scale=None) -> None:
        """Start from J0 (k × m), e.g. a fresh central-difference estimate.

        `step_scale` (m,) is the typical move per axis (the probe steps); estimators that keep a
        covariance use it to stay unit-free."""
        J0 = as_matrix("J0", J0)
        k, m = J0.shape
        if k < m:
            raise ServoInputError(f"J0: need at least as many features as robot axes, got {k}×{m}")
        if not np.any(J0):
            raise ServoInputError("J0: an all-zero Jacobian cannot steer the robot")
        self._J = J0.copy()
        self._step_scale = np.ones(m) if step_scale is None else as_vector("step_scale", step_scale, m)
        self._on_reset()

    def _on_reset(self) -> None:
        pass

    def update(self, dr, df) -> bool:
        """Apply one observation; returns False when it was skipped (too small or an outlier)."""
        J = self.J
        k, m = J.shape
        dr = as_vector("dr", dr, m)
        df = as_vector("df", df, k)
        norm_dr = np.sqrt(dr @ dr)
        if norm_dr == 0.0 or norm_dr < self.min_step:
            self.updates_skipped += 1
            return False
        predicted = J @ dr
        if self.min_feature_step and np.sqrt(predicted @ predicted) < self.min_feature_step:
            self.updates_skipped += 1
            return False
        residual = df - predicted
        if self.max_residual is not None and np.sqrt(residual @ residual) > self.max_residual:
            self.updates_skipped += 1
            return False
        J_new = self._update(J, dr, df, residual)
        if not np.all(np.isfinite(J_new)):
            self.updates_skipped += 1
            return False
        self._J = J_new
        self.updates_applied += 1
        return True

    @abstractmethod
    def _update(self, J: np.ndarray, dr: np.ndarray, df: np.ndarray, residual: np.ndarray) -> np.ndarray:
        """Return the new J; `residual` = Δf − JΔr."""


class BroydenEstimator(JacobianEstimator):
    """Broyden's rank-1 update J ← J + α (Δf − JΔr) Δrᵀ / (ΔrᵀΔr).

    With α = 1 it is the J nearest (Frobenius) to the previous one that explains the last move
    exactly — the closed-form answer to the paper's LM problem."""

    def __init__(self, alpha: float = 1.0, **kw):
        super().__init__(**kw)
        self.alpha = positive("alpha", alpha)
        if self.alpha > 1.0:
            raise ServoInputError(f"alpha: expected 0 < alpha <= 1, got {alpha}")

    def _update(self, J, dr, df, residual):
        return J + np.outer(residual * (self.alpha / (dr @ dr)), dr)


class LevenbergMarquardtEstimator(JacobianEstimator):
    """The paper's update: minimise ‖JΔr − Δf‖ with Levenberg–Marquardt starting from J_t.

    Alone that problem is under-determined (k equations, k·m unknowns) and MINPACK's LM needs at
    least as many residuals as unknowns, so a proximal term √μ·(J − J_t) is appended; with the
    default tiny relative weight μ = `proximal_weight`·ΔrᵀΔr it only selects, among the exact
    solutions, the one nearest J_t (which is what starting from J_t intends). Larger weights give
    the "regularization term" the paper mentions."""

    def __init__(self, proximal_weight: float = 1e-12, **kw):
        super().__init__(**kw)
        self.proximal_weight = positive("proximal_weight", proximal_weight)

    def _update(self, J, dr, df, residual):
        k, m = J.shape
        sqrt_mu = np.sqrt(self.proximal_weight * (dr @ dr))
        # Unknowns: the correction D = J − J_t, started at 0 (i.e. at J_t). MINPACK sizes its
        # first trust region from ‖x0‖, which for J_t itself could be arbitrarily small.
        # d(DΔr − residual)/dvec(D) = I_k ⊗ Δrᵀ ; d(√μ·D)/dvec(D) = √μ·I
        jac = np.vstack([np.kron(np.eye(k), dr), sqrt_mu * np.eye(k * m)])

        def fun(x):
            return np.concatenate([x.reshape(k, m) @ dr - residual, sqrt_mu * x])

        from scipy.optimize import least_squares     # here: scipy.optimize costs 0.7 s to import
        sol = least_squares(fun, np.zeros(k * m), jac=lambda x: jac, method="lm", x_scale=1.0,
                            xtol=1e-15, ftol=1e-15, gtol=1e-15)
        return J + sol.x.reshape(k, m)


class RLSEstimator(JacobianEstimator):
    """Recursive least squares with exponential forgetting λ, row-wise with a shared covariance.

    Unlike Broyden it remembers the directions it has seen recently, so a run of near-collinear
    moves does not wipe out what earlier moves taught it. The covariance is capped to avoid
    wind-up while the robot stands still (forgetting with no excitation)."""

    def __init__(self, forgetting: float = 0.95, initial_covariance: float = 10.0,
                 max_covariance: float = 1e4, **kw):
        super().__init__(**kw)
        self.forgetting = positive("forgetting", forgetting)
        if self.forgetting > 1.0:
            raise ServoInputError(f"forgetting: expected 0 < forgetting <= 1, got {forgetting}")
        self.initial_covariance = positive("initial_covariance", initial_covariance)
        self.max_covariance = positive("max_covariance", max_covariance)

    def _on_reset(self) -> None:
        # Work in coordinates scaled by the typical step so the covariance is unit-free.
        self._P = np.eye(self._J.shape[1]) * self.initial_covariance

    @property
    def covariance(self) -> np.ndarray:
        return self._P.copy()

    def _update(self, J, dr, df, residual):
        s = self._step_scale
        x = dr / s                        # scaled regressor
        Px = self._P @ x
        denom = self.forgetting + x @ Px
        gain = Px / denom
        P = (self._P - np.outer(gain, Px)) / self.forgetting
        P = 0.5 * (P + P.T)
        tr = np.trace(P)
        if tr > self.max_covariance * P.shape[0]:
            P *= self.max_covariance * P.shape[0] / tr
        self._P = P
        # J_scaled = J·diag(s); update it and map back.
        return J + np.outer(residual, gain / s)


ESTIMATORS: dict[str, type[JacobianEstimator]] = {
    "broyden": BroydenEstimator,
    "lm": LevenbergMarquardtEstimator,
    "rls": RLSEstimator,
}


def make_estimator(name: str, **params) -> JacobianEstimator:
    """Build an estimator by name ("broyden", "lm", "rls")."""
    try:
        cls = ESTIMATORS[name]
    except KeyError:
        raise ServoInputError(f"estimator: expected one of {sorted(ESTIMATORS)}, got {name!r}") from None
    return cls(**params)
