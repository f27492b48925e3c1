"""Feature vectors f built from what the cameras saw (paper §Features of visual servoing).

A `Features` value keeps, beside the numbers, which entries came from which camera ("group"),
so that convergence can be judged per camera and a feature missing in one camera is reported
instead of being silently zeroed.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Sequence

import numpy as np

from .errors import ServoInputError, as_vector


@dataclass(frozen=True)
class Features:
    """A feature vector f ∈ R^k split into per-camera groups.

    `values` holds NaN for the entries of missing groups; `missing` names those groups.
    """

    values: np.ndarray
    group_sizes: tuple[int, ...]
    group_names: tuple[str, ...]
    missing: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if sum(self.group_sizes) != self.values.shape[0]:
            raise ServoInputError(
                f"group_sizes: sizes {self.group_sizes} do not add up to {self.values.shape[0]} values")
        if len(self.group_names) != len(self.group_sizes):
            raise ServoInputError("group_names: need one name per group")
        # Computed once: the controller asks for per-group errors every tick.
        object.__setattr__(self, "_starts", np.cumsum((0,) + self.group_sizes[:-1]))

    @property
    def size(self) -> int:
        return int(self.values.shape[0])

    @property
    def complete(self) -> bool:
        """True when every camera saw its feature."""
        return not self.missing

    def without_values(self) -> "Features":
        """The same layout with nothing seen (e.g. a frame judged an outlier)."""
        return Features(np.full(self.size, np.nan), self.group_sizes, self.group_names, self.group_names)

    def group_slices(self) -> list[slice]:
        edges = np.cumsum((0,) + self.group_sizes)
        return [slice(int(a), int(b)) for a, b in zip(edges[:-1], edges[1:])]

    def group_norms(self, vector: np.ndarray) -> np.ndarray:
        """Euclidean norm of `vector` (length k) within each group."""
        return np.sqrt(np.add.reduceat(vector * vector, self._starts))

    def group_errors(self, goal: np.ndarray) -> np.ndarray:
        """Euclidean norm of (goal − f) per group, e.g. pixel error per camera."""
        return self.group_norms(np.asarray(goal, dtype=float) - self.values)


def _names(names: Sequence[str] | None, n: int) -> tuple[str, ...]:
    if names is None:
        return tuple(f"camera{i}" for i in range(n))
    if len(names) != n:
        raise ServoInputError(f"names: expected {n} camera names, got {len(names)}")
    return tuple(str(x) for x in names)


def _group(name: str, value, width: int | None) -> np.ndarray | None:
    """One camera's entries, flattened; None if the camera did not see the feature."""
    if value is None:
        return None
    arr = np.asarray(value, dtype=float).ravel()
    if arr.size == 0 or (width is not None and arr.size % width):
        raise ServoInputError(f"{name}: expected a multiple of {width} values, got shape "
                              f"{np.shape(value)}")
    if np.any(np.isinf(arr)):
        raise ServoInputError(f"{name}: infinite values are not a valid observation: {arr}")
    return None if np.any(np.isnan(arr)) else arr


def _assemble(groups: list[np.ndarray | None], sizes: list[int], names: tuple[str, ...]) -> Features:
    values = np.concatenate([g if g is not None else np.full(n, np.nan)
                             for g, n in zip(groups, sizes)])
    missing = tuple(nm for g, nm in zip(groups, names) if g is None)
    return Features(values, tuple(sizes), names, missing)


def point_features(pixels: Sequence, names: Sequence[str] | None = None,
                   points_per_camera: int = 1) -> Features:
    """f = [u1, v1, …, un, vn] (paper eq. for f); `pixels[i]` is camera i's (u, v), or None / NaN
    when that camera did not see the point. Several points per camera are stacked in order."""
    if len(pixels) == 0:
        raise ServoInputError("pixels: need at least one camera")
    names_t = _names(names, len(pixels))
    width = 2 * points_per_camera
    groups = [_group(f"pixels[{i}]", p, width) for i, p in enumerate(pixels)]
    for i, g in enumerate(groups):
        if g is not None and g.size != width:
            raise ServoInputError(f"pixels[{i}]: expected {points_per_camera} point(s) (u, v), "
                                  f"got {g.size} values")
    return _assemble(groups, [width] * len(pixels), names_t)


def wrap_angle(x: np.ndarray, period: float = 2 * np.pi) -> np.ndarray:
    """Map angle differences into [−period/2, period/2)."""
    return (np.asarray(x) + period / 2) % period - period / 2


def energy_form(theta: np.ndarray, goal: np.ndarray, period: float) -> np.ndarray:
    """The paper's orientation energy E = cos(θ* − θ) − 1: even in the error, zero gradient at
    the goal. For undirected lines (period π) the angle is doubled first."""
    scale = 2 * np.pi / period
    return np.cos(scale * (goal - theta)) - 1.0


def signed_form(theta: np.ndarray, goal: np.ndarray, period: float) -> np.ndarray:
    """Signed alternative: the wrapped angle error θ − θ* in radians; its gradient is non-zero at
    the goal, so the Jacobian stays well conditioned where the servo needs it most."""
    return wrap_angle(theta - goal, period)


ORIENTATION_FORMS: dict[str, Callable[[np.ndarray, np.ndarray, float], np.ndarray]] = {
    "energy": energy_form,
    "signed": signed_form,
}


def form_magnitude(angle, form: str):
    """The feature change an angle error of `angle` rad stands for in `form`: the angle itself
    (signed) or 1 − cos(angle) (energy). Tolerances and thresholds are given in degrees; this is
    the one place they become feature units."""
    return angle if form == "signed" else 1 - np.cos(angle)


def form_angle(magnitude, form: str):
    """Inverse of `form_magnitude`: the angle error (rad) a feature magnitude stands for."""
    return magnitude if form == "signed" else np.arccos(np.clip(1.0 - magnitude, -1.0, 1.0))


def orientation_features(angles: Sequence, goal_angles: Sequence, form: str = "signed",
                         names: Sequence[str] | None = None, period: float = 2 * np.pi) -> Features:
    """Orientation features from image angles (radians) per camera; the goal vector is zero.

    `angles[i]` / `goal_angles[i]` are camera i's current and target image angles (one per
    aligned tool axis), or None when not seen. `form` is "signed" (default) or "energy" (paper).
    """
    if form not in ORIENTATION_FORMS:
        raise ServoInputError(f"form: expected one of {sorted(ORIENTATION_FORMS)}, got {form!r}")
    if len(angles) != len(goal_angles) or len(angles) == 0:
        raise ServoInputError(f"angles/goal_angles: need the same non-zero number of cameras, "
                              f"got {len(angles)} and {len(goal_angles)}")
    period = float(period)
    if not np.isfinite(period) or period <= 0:
        raise ServoInputError(f"period: expected a positive angle period, got {period!r}")
    names_t = _names(names, len(angles))
    fn = ORIENTATION_FORMS[form]
    groups, sizes = [], []
    for i, (a, g) in enumerate(zip(angles, goal_angles)):
        if g is None:
            raise ServoInputError(f"goal_angles[{i}]: the goal angle must be known")
        goal = as_vector(f"goal_angles[{i}]", g)
        cur = _group(f"angles[{i}]", a, None)
        if cur is not None and cur.size != goal.size:
            raise ServoInputError(f"angles[{i}]: expected {goal.size} angles, got {cur.size}")
        groups.append(None if cur is None else fn(cur, goal, period))
        sizes.append(goal.size)
    return _assemble(groups, sizes, names_t)


def distance_feature(point_a, point_b, name: str = "camera0") -> Features:
    """Scalar pixel distance ‖a − b‖ (e.g. forceps tip to its shadow in the side view), goal 0.
    Missing when either point was not seen."""
    a = _group("point_a", point_a, 2)
    b = _group("point_b", point_b, 2)
    if a is None or b is None:
        return Features(np.array([np.nan]), (1,), (name,), (name,))
    if a.size != 2 or b.size != 2:
        raise ServoInputError("point_a/point_b: expected one (u, v) point each")
    d = a - b
    return Features(np.array([np.sqrt(d @ d)]), (1,), (name,))


def concatenate(*parts: Features) -> Features:
    """Stack several feature sets (e.g. two points per camera built separately)."""
    if not parts:
        raise ServoInputError("parts: need at least one Features")
    return Features(np.concatenate([p.values for p in parts]),
                    tuple(s for p in parts for s in p.group_sizes),
                    tuple(n for p in parts for n in p.group_names),
                    tuple(m for p in parts for m in p.missing))
