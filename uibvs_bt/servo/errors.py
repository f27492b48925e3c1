"""Typed errors of the servo core, so callers can tell bad input from a failed probe."""
from __future__ import annotations

import numpy as np


class ServoInputError(ValueError):
    """An argument has the wrong shape, a non-finite value or an out-of-range setting."""


class ProbeError(RuntimeError):
    """A finite-difference probe moved the features too little to be trusted (paper eq. 3)."""

    def __init__(self, axis: int, feature_change: float, required: float, detail: str = ""):
        self.axis = axis
        self.feature_change = feature_change
        self.required = required
        msg = (f"probe along robot axis {axis} changed the features by {feature_change:.4g} "
               f"(< {required:.4g} required); increase the probe step for this axis or check "
               f"that the tool is visible and the axis actually moves")
        super().__init__(msg + (f" ({detail})" if detail else ""))


def as_vector(name: str, value, size: int | None = None) -> np.ndarray:
    """Return `value` as a finite 1-D float array, or raise ServoInputError naming `name`."""
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ServoInputError(f"{name}: expected a numeric vector, got {value!r}") from exc
    if arr.ndim == 0:
        arr = arr.reshape(1)
    if arr.ndim != 1:
        raise ServoInputError(f"{name}: expected a 1-D vector, got shape {arr.shape}")
    if size is not None and arr.shape[0] != size:
        raise ServoInputError(f"{name}: expected {size} values, got {arr.shape[0]}")
    if not np.all(np.isfinite(arr)):
        raise ServoInputError(f"{name}: contains NaN or infinite values: {arr}")
    return arr


def as_matrix(name: str, value, shape: tuple[int | None, int | None] = (None, None)) -> np.ndarray:
    """Return `value` as a finite 2-D float array of the given shape (None = any)."""
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ServoInputError(f"{name}: expected a numeric matrix, got {value!r}") from exc
    if arr.ndim != 2:
        raise ServoInputError(f"{name}: expected a 2-D matrix, got shape {arr.shape}")
    for axis, want in enumerate(shape):
        if want is not None and arr.shape[axis] != want:
            raise ServoInputError(f"{name}: expected shape {shape}, got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ServoInputError(f"{name}: contains NaN or infinite values")
    return arr


def positive(name: str, value: float, allow_zero: bool = False) -> float:
    """Validate a positive (or non-negative) finite scalar."""
    try:
        v = float(value)
    except (TypeError, ValueError) as exc:
        raise ServoInputError(f"{name}: expected a number, got {value!r}") from exc
    if not np.isfinite(v) or v < 0 or (v == 0 and not allow_zero):
        bound = ">= 0" if allow_zero else "> 0"
        raise ServoInputError(f"{name}: expected a finite number {bound}, got {value!r}")
    return v
