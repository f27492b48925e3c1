"""Protocols that the core expects from robot backends.

The core never imports a backend; simulation (`uibvs_sim`) and hardware plugins implement
these protocols and are found through the registry.
"""
from __future__ import annotations

from typing import Protocol, runtime_checkable

import numpy as np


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
