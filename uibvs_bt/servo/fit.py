"""A straight line through measured samples, and where it reaches zero.

Used to finish a servo open-loop where its feature can no longer be measured (the shadow servo:
the tip hides its own shadow in the last pixels). A line fitted over the whole approach averages
out detector noise that a Jacobian from a few small steps keeps.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class LineFit:
    """y ≈ slope · x + offset, with the root-mean-square residual of the fit (y units)."""

    slope: float
    offset: float
    rms: float

    @property
    def zero(self) -> float:
        """The x where the line reaches y = 0."""
        return -self.offset / self.slope


def fit_line(x, y) -> LineFit:
    """Least-squares line through the samples (x[i], y[i])."""
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    slope, offset = np.polyfit(x, y, 1)
    rms = float(np.sqrt(np.mean((np.polyval([slope, offset], x) - y) ** 2)))
    return LineFit(slope, offset, rms)
