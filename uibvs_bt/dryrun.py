"""Dry runs and the first motion on hardware (`uibvs run --dry-run`, the question before a run).

Bringing up a rig, the first question is what the tree would make the robot do. A
`DryRunRobot` answers it without moving anything: it reports the real robot's state —
coordinates, `is_settled`, speed limits, unit conversions, spin angle — and logs every motion
command (a target, a spin) instead of sending it. `stop()` is forwarded: stopping is always safe,
and a run ends by stopping the robot. The runner puts it right below the safety guard
(`uibvs_bt.safety`), so what it logs is what the guard would have sent: clipped to the
workspace, shortened to `max_step`.

The robot never reaches a target, so a dry run shows the first commands of a leaf (a probe's
first poses, a servo's first step), not a whole task: a probe that finds the robot has not moved
fails, and the tree ends there.

A robot plugin that moves real hardware says so with `REQUIRES_ENVELOPE = True` on its class (the
rig then needs an envelope, `uibvs_bt.rig`); `moves_real_hardware` reads that flag, and `uibvs
run` asks before such a robot's first motion (`uibvs_bt.cli`).
"""
from __future__ import annotations

from typing import Callable

import numpy as np

from .interfaces import ForwardSpin, Robot, RobotWrapper, wrapper_class
from .safety import Envelope

Event = Callable[[str, str], None]          # (status, message) → an events.jsonl line

DRY_RUN_STATUS = "DRY-RUN"                 # the status of the events a dry run logs


def moves_real_hardware(rig_spec, registry) -> bool:
    """Whether the rig's robot plugin moves real hardware (its class sets `REQUIRES_ENVELOPE`):
    the same flag that makes the rig declare an envelope; the simulated robots do not set it."""
    factory = registry.get("robots", rig_spec.robot.plugin).factory
    return bool(getattr(factory, "REQUIRES_ENVELOPE", False))


def _values(names, units, values, sign: bool = False) -> str:
    """`x=20500, y=20000, z=5000 counts`, or with a unit per value when the axes' units differ."""
    fmt = "{:+.6g}" if sign else "{:.6g}"
    same = len(set(units)) == 1
    text = ", ".join(f"{n}={fmt.format(float(v))}" + ("" if same else f" {u}")
                     for n, u, v in zip(names, units, values))
    return f"{text} {units[0]}" if same and units else text


def describe_move(names, units, target, now) -> str:
    """`x=20500, y=20000, z=5000 counts (Δ from now x=+500, y=+0, z=+0 counts)`."""
    target, now = np.asarray(target, float), np.asarray(now, float)
    return f"{_values(names, units, target)} (Δ from now {_values(names, units, target - now, sign=True)})"


def describe_envelope(envelope: Envelope, units) -> list[str]:
    """The envelope as lines for people, one per axis, then the blind-motion limit."""
    def g(x: float, unit: str = "") -> str:
        return "unbounded" if not np.isfinite(x) else f"{x:.6g}{' ' + unit if unit else ''}"
    lines = []
    for i, (name, unit) in enumerate(zip(envelope.names, units)):
        lo, hi = envelope.lower[i], envelope.upper[i]
        space = "unbounded" if not (np.isfinite(lo) or np.isfinite(hi)) else f"[{lo:.6g}, {hi:.6g}] {unit}"
        lines.append(f"{name}: workspace {space}, max_step {g(envelope.max_step[i], unit)} a tick, "
                     f"max_speed {g(envelope.max_speed[i], unit + '/s')}")
    blind = envelope.max_blind_distance
    reach = ("" if blind is None else
             ", each within " + _values(envelope.names, units, blind) + " of where the features were last seen")
    lines.append(f"at most {envelope.max_blind_ticks} commands in a row without a fresh detection{reach}")
    return lines


class DryRunRobot(RobotWrapper):
    """A robot that reports the wrapped robot's real state and sends it no motion: each command
    is counted and logged (`event("DRY-RUN", "would command …")`), `stop()` is forwarded. Build it
    with `dry_run_robot`, which keeps the optional capabilities of the wrapped robot."""

    def __init__(self, robot: Robot, event: Event | None = None):
        super().__init__(robot)
        self.event: Event = event or (lambda status, message: None)
        self.counts = {"commands": 0, "spins": 0, "stops": 0}
        self.first: str | None = None                   # what the first motion would have been
        self.first_target: np.ndarray | None = None     # the first command's target

    def command(self, target) -> None:
        """Log what would be sent; checked as a backend would, so a bad target fails as it would."""
        target = np.asarray(target, dtype=float)
        m = len(self.coordinate_names)
        if target.shape != (m,) or not np.all(np.isfinite(target)):
            raise ValueError(f"target: expected {m} finite values, got {target!r}")
        now = np.asarray(self.robot.coordinates(), dtype=float)
        self.counts["commands"] += 1
        if self.first_target is None:
            self.first_target = target.copy()
        self._log("command " + describe_move(self.coordinate_names, self.coordinate_units, target, now))

    def _log(self, motion: str) -> None:
        self.first = self.first or motion
        self.event(DRY_RUN_STATUS, "would " + motion)

    def stop(self) -> None:
        self.counts["stops"] += 1
        self.robot.stop()


class _DrySpin(ForwardSpin):
    """What a dry run does with a spin: counted and logged, not sent."""

    def spin(self, rate_deg_s: float) -> None:
        self.counts["spins"] += 1
        self._log(f"spin the tool at {float(rate_deg_s):.6g} deg/s")


def dry_run_robot(robot: Robot, event: Event | None = None) -> DryRunRobot:
    """`robot` in a dry run, keeping the optional capabilities it has (and no others, so
    `isinstance(dry, Spinner)` answers as it would for the robot)."""
    return wrapper_class(DryRunRobot, robot, _DrySpin)(robot, event)
