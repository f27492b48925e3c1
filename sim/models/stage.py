"""3-DoF Cartesian micro stage (the mosquito-dissection robot), steered in encoder counts.

Each axis runs its own time-optimal trapezoidal profile, so multi-axis moves curve as in the
paper's trajectories. Motion is integrated in closed form per profile phase (not by Euler steps),
so the stage arrives exactly, never oscillates, and a new command blends from the current
velocity.
"""
from __future__ import annotations

import numpy as np

_EPS_X = 1e-9  # counts: closer than this (and at rest) counts as "at target"
_EPS_V = 1e-9  # counts/s


def _per_axis(value, name: str, n: int = 3) -> np.ndarray:
    """Scalar or per-axis positive finite values, as an (n,) array, or ValueError naming the argument."""
    arr = np.asarray(value, dtype=float)
    if arr.ndim == 0:
        arr = np.full(n, float(arr))
    if arr.shape != (n,):
        raise ValueError(f"{name}: expected a scalar or shape ({n},), got {arr.shape}")
    if not np.all(np.isfinite(arr)) or np.any(arr <= 0):
        raise ValueError(f"{name}: must be finite and > 0, got {arr}")
    return arr


def _advance_axis(x: float, v: float, target: float, vmax: float, amax: float, dt: float):
    """Exact time-optimal motion of one axis towards target for dt seconds -> (x, v).

    Phases: brake (moving away, or too fast to stop in time) -> accelerate -> cruise -> decelerate.
    The final deceleration uses a = v²/(2·distance) (equal to amax up to rounding) so the axis lands
    exactly on the target with zero velocity.
    """
    t = dt
    for _ in range(64):
        if t <= 0.0:
            break
        e = target - x
        if abs(e) <= _EPS_X and abs(v) <= _EPS_V:
            return target, 0.0
        if e != 0.0:
            s = 1.0 if e > 0 else -1.0
        else:
            s = 1.0 if v > 0 else -1.0
        w = v * s  # speed towards the target
        p = abs(e)
        if w < 0.0 or w * w > 2.0 * amax * p * (1.0 + 1e-9):
            # Brake to rest (overshoot only happens after a preempting command; it is physics).
            dur = abs(v) / amax
            tau = min(t, dur)
            a = -np.copysign(amax, v)
            x += v * tau + 0.5 * a * tau * tau
            v = 0.0 if tau >= dur else v + a * tau
            t -= tau
            continue
        if w > vmax * (1.0 + 1e-12):
            # Faster than allowed (limit lowered mid-move): slow to vmax at amax.
            dur = (w - vmax) / amax
            tau = min(t, dur)
            x += s * (w * tau - 0.5 * amax * tau * tau)
            v = s * vmax if tau >= dur else s * (w - amax * tau)
            t -= tau
            continue
        d_stop = w * w / (2.0 * amax)
        if d_stop >= p - _EPS_X:
            if w <= 0.0 or p <= 0.0:
                return target, 0.0
            a = w * w / (2.0 * p)
            dur = 2.0 * p / w
            if t >= dur:
                x, v = target, 0.0
                t -= dur
                continue
            x += s * (w * t - 0.5 * a * t * t)
            v = s * (w - a * t)
            break
        v_peak = min(vmax, np.sqrt(amax * p + 0.5 * w * w))
        if w < v_peak * (1.0 - 1e-12):
            dur = (v_peak - w) / amax
            tau = min(t, dur)
            x += s * (w * tau + 0.5 * amax * tau * tau)
            v = s * v_peak if tau >= dur else s * (w + amax * tau)
            t -= tau
            continue
        # Cruise until the braking point.
        dur = (p - d_stop) / w
        tau = min(t, dur)
        x = target - s * d_stop if tau >= dur else x + s * w * tau
        t -= tau
    return x, v


class CartesianStage:
    """Simulated 3-axis stage with encoder-count tool coordinates and a simulated clock.

    Tip position in world (mm): origin_mm + axes_world @ (counts / counts_per_mm); the columns of
    axes_world are the world directions of the stage axes. Satisfies `uibvs_bt.interfaces.Robot`.
    """

    coordinate_names = ("x", "y", "z")
    coordinate_units = ("counts", "counts", "counts")

    def __init__(self, counts_per_mm: float = 2000.0, limits_counts=((0, 100000),) * 3,
                 max_speed_counts_s=2000.0, max_accel_counts_s2=20000.0, initial_counts=(50000,) * 3,
                 origin_mm=(0.0, 0.0, 0.0), axes_world=np.eye(3), name: str = "stage"):
        self.name = str(name)
        cpm = np.asarray(counts_per_mm, dtype=float)
        if cpm.ndim != 0 or not np.isfinite(cpm) or cpm <= 0:
            raise ValueError(f"counts_per_mm: must be a finite scalar > 0, got {counts_per_mm!r}")
        self.counts_per_mm = float(cpm)
        lim = np.asarray(limits_counts, dtype=float)
        if lim.shape != (3, 2) or not np.all(np.isfinite(lim)) or np.any(lim[:, 0] >= lim[:, 1]):
            raise ValueError("limits_counts: expected 3 finite (low, high) pairs with low < high, "
                             f"got {limits_counts!r}")
        self.limits_counts = lim
        self.max_speed_counts_s = _per_axis(max_speed_counts_s, "max_speed_counts_s")
        self.max_accel_counts_s2 = _per_axis(max_accel_counts_s2, "max_accel_counts_s2")
        x0 = np.asarray(initial_counts, dtype=float)
        if x0.shape != (3,) or not np.all(np.isfinite(x0)):
            raise ValueError(f"initial_counts: expected 3 finite values, got {initial_counts!r}")
        if np.any(x0 < lim[:, 0]) or np.any(x0 > lim[:, 1]):
            raise ValueError(f"initial_counts: {x0} outside limits_counts {lim.tolist()}")
        origin = np.asarray(origin_mm, dtype=float)
        if origin.shape != (3,) or not np.all(np.isfinite(origin)):
            raise ValueError(f"origin_mm: expected 3 finite values, got {origin_mm!r}")
        self.origin_mm = origin
        A = np.asarray(axes_world, dtype=float)
        if A.shape != (3, 3) or not np.all(np.isfinite(A)) or not np.allclose(A.T @ A, np.eye(3), atol=1e-6):
            raise ValueError("axes_world: expected an orthonormal 3x3 matrix (columns = world axis directions)")
        self.axes_world = A
        self._x = x0.copy()
        self._v = np.zeros(3)
        self._target = x0.copy()
        self.last_command_clipped = False
        self.time_s = 0.0

    # -- Robot protocol ------------------------------------------------------------------------
    def coordinates(self) -> np.ndarray:
        """Encoder counts of the three axes, shape (3,)."""
        return self._x.copy()

    def velocity(self) -> np.ndarray:
        """Axis velocities in counts/s, shape (3,)."""
        return self._v.copy()

    def speed_limits(self) -> np.ndarray:
        """Maximum speed per axis in counts/s."""
        return self.max_speed_counts_s.copy()

    def target(self) -> np.ndarray:
        """The target the axes are currently moving to (counts)."""
        return self._target.copy()

    def command(self, target_counts) -> None:
        """Move (non-blocking) to absolute target counts; out-of-range targets are clipped to the limits."""
        tgt = np.asarray(target_counts, dtype=float)
        if tgt.shape != (3,):
            raise ValueError(f"target_counts: expected shape (3,), got {tgt.shape}")
        if not np.all(np.isfinite(tgt)):
            raise ValueError(f"target_counts: must be finite, got {tgt}")
        clipped = np.clip(tgt, self.limits_counts[:, 0], self.limits_counts[:, 1])
        self.last_command_clipped = bool(np.any(clipped != tgt))
        self._target = clipped

    def teleport(self, counts) -> None:
        """Put the axes at `counts`, at rest, without simulating the motion (static studies and
        benchmarks that need frames at chosen poses; a task never calls this)."""
        x = np.asarray(counts, dtype=float)
        if x.shape != (3,) or not np.all(np.isfinite(x)):
            raise ValueError(f"counts: expected 3 finite values, got {counts!r}")
        if np.any(x < self.limits_counts[:, 0]) or np.any(x > self.limits_counts[:, 1]):
            raise ValueError(f"counts: {x} outside limits_counts {self.limits_counts.tolist()}")
        self._x, self._target, self._v = x.copy(), x.copy(), np.zeros(3)

    def stop(self) -> None:
        """Decelerate every axis at its max acceleration to rest and hold there."""
        stop_dist = np.sign(self._v) * self._v ** 2 / (2.0 * self.max_accel_counts_s2)
        self._target = np.clip(self._x + stop_dist, self.limits_counts[:, 0], self.limits_counts[:, 1])

    def is_settled(self, tol_counts: float = 0.5) -> bool:
        """At rest and within tol_counts of the last target on every axis."""
        return bool(np.all(np.abs(self._v) <= 1e-6) and np.all(np.abs(self._x - self._target) <= tol_counts))

    def advance(self, dt_s: float) -> None:
        """Advance the simulated clock by dt_s seconds (exact per-axis profile integration)."""
        dt = float(dt_s)
        if not np.isfinite(dt) or dt < 0:
            raise ValueError(f"dt_s: must be finite and >= 0, got {dt_s!r}")
        for i in range(3):
            self._x[i], self._v[i] = _advance_axis(self._x[i], self._v[i], self._target[i],
                                                   self.max_speed_counts_s[i], self.max_accel_counts_s2[i], dt)
        self.time_s += dt

    # -- geometry ------------------------------------------------------------------------------
    def counts_to_mm(self, counts):
        """Encoder counts -> mm of stage travel (scalar or array)."""
        return np.asarray(counts, dtype=float) / self.counts_per_mm

    def mm_to_counts(self, mm):
        """mm of stage travel -> encoder counts (scalar or array)."""
        return np.asarray(mm, dtype=float) * self.counts_per_mm

    def tip_world(self, counts=None) -> np.ndarray:
        """World position (mm) of the tool tip at the current (or given) counts."""
        c = self._x if counts is None else np.asarray(counts, dtype=float)
        return self.origin_mm + self.axes_world @ (c / self.counts_per_mm)

    def counts_for_tip_world(self, point_w) -> np.ndarray:
        """Counts that put the tip at world point_w (mm); ground truth for checking servo accuracy."""
        p = np.asarray(point_w, dtype=float)
        return self.axes_world.T @ (p - self.origin_mm) * self.counts_per_mm

    def __repr__(self) -> str:
        return f"CartesianStage({self.name!r}, counts={np.round(self._x, 3).tolist()}, t={self.time_s:.3f}s)"
