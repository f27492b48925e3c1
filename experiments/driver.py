"""Drive a `ServoLoop` against a simulated robot on the simulated clock, one camera frame a tick.

This is the projective stand-in for the behavior-tree runner: observe → loop.tick → command →
advance the simulation by one frame period. It drives any `Robot`; what moves time on is
`advance(dt_s)` — the robot's own `advance` when it has one (the simulated models do), else pass
the world's or a clock's. Tests and benchmarks use it to measure the servo core against ground
truth without images.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from uibvs_bt.servo import Features, LoopTick, Outcome, ServoLoop


@dataclass
class ServoRun:
    """What happened in one servo: final outcome, ticks used, and the per-tick trace."""

    outcome: Outcome
    ticks: int
    time_s: float
    reinits: int
    trace_r: np.ndarray = field(repr=False)
    trace_error: list = field(repr=False)
    last: LoopTick | None = field(default=None, repr=False)

    @property
    def converged(self) -> bool:
        return self.outcome is Outcome.CONVERGED


def _advancer(robot, advance: Callable[[float], None] | None) -> Callable[[float], None]:
    if advance is not None:
        return advance
    own = getattr(robot, "advance", None)
    if own is None:
        raise TypeError(f"{type(robot).__name__} has no advance(dt_s): pass advance= (e.g. the world's "
                        f"advance or a clock's step) so the driver can move time on")
    return own


def settle(robot, dt_s: float, max_s: float = 30.0, advance: Callable[[float], None] | None = None) -> None:
    """Advance time until the robot reports it has settled (or `max_s` simulated seconds pass)."""
    step = _advancer(robot, advance)
    t = 0.0
    while not robot.is_settled() and t < max_s:
        step(dt_s)
        t += dt_s


def run_servo(robot, loop: ServoLoop, observe: Callable[[], Features], dt_s: float = 1 / 30,
              max_ticks: int = 5000, on_tick: Callable[[int], None] | None = None,
              axes: np.ndarray | None = None, advance: Callable[[float], None] | None = None) -> ServoRun:
    """Run `loop` to completion; the robot is stopped and settled at the end whatever the outcome.

    `axes` selects which robot coordinates the loop controls (e.g. the 2 rotations of the 5-DoF
    UR10 for the orientation servo); the others are held at their value at the start.
    `advance(dt_s)` moves the simulation on by one frame (default: `robot.advance`).
    """
    step = _advancer(robot, advance)
    full0 = np.asarray(robot.coordinates(), dtype=float).copy()
    sel = np.arange(full0.size) if axes is None else np.asarray(axes)
    rs, errs = [], []
    tick = None
    n = 0
    for n in range(1, max_ticks + 1):
        if on_tick is not None:
            on_tick(n)
        r_full = np.asarray(robot.coordinates(), dtype=float)
        rs.append(r_full.copy())
        tick = loop.tick(r_full[sel], observe(), settled=robot.is_settled())
        errs.append(tick.group_errors)
        if tick.outcome.finished:
            break
        if tick.target is not None:
            target = full0.copy()
            target[sel] = tick.target
            robot.command(target)
        step(dt_s)
    robot.stop()
    settle(robot, dt_s, advance=step)
    outcome = tick.outcome if tick is not None and tick.outcome.finished else Outcome.BUDGET_EXCEEDED
    return ServoRun(outcome, n, n * dt_s, loop.reinits, np.array(rs), errs, tick)
