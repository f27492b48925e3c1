"""The probe phase, stepped one frame at a time: the one implementation behind `ServoLoop`'s
(re-)initialisation and the `init_jacobian` leaf.

A `CentralDifferenceProbe` knows where to move and how to turn records into J; this stepper adds
what a frame-by-frame caller needs around it: wait until the robot has settled (plus some frames
for camera latency), then take this pose's features — or wait out a pose where they are not seen
and, if the probe can do without it, go on. It never talks to a robot; the caller commands
`next_target()` and reports back what it measured.
"""
from __future__ import annotations

import enum

import numpy as np

from .errors import ProbeError
from .features import Features
from .jacobian import CentralDifferenceProbe


class ProbeTimeout(ProbeError):
    """The robot did not come to rest at a probe pose in time (stuck, lagging, or never settling)."""

    def __init__(self, frames: int):
        RuntimeError.__init__(self, f"the robot did not settle at probe pose within {frames} frames; "
                                    f"check that it can reach the pose and reports is_settled()")
        self.axis, self.feature_change, self.required = -1, float("nan"), float("nan")


class ProbeWait(enum.Enum):
    """Why the stepper is not ready to read this frame's features."""

    MOVING = "moving"        # the robot has not settled at the probe pose yet
    SETTLING = "settling"    # settled, waiting `settle_ticks` frames for the camera


class ProbeStep(enum.Enum):
    """What `ProbeStepper.record` made of this frame's features."""

    NEXT = "next"            # recorded: command `next_target()`
    DONE = "done"            # all poses recorded: `jacobian()` is available
    WAITING = "waiting"      # features not seen here: waiting (at most `lost_ticks` frames)
    LOST = "lost"            # features not seen here, and this pose cannot be done without


class ProbeStepper:
    """Runs a central-difference probe (paper eq. 3) from `r0`, one frame per call.

    Each frame: `wait(settled)`; when it returns None, `record(r, features)`. `f0` (the features
    seen at r0, optional) lets a pose where the features are not seen be done without (the
    one-sided difference from r0), after waiting `lost_ticks` frames for them to come back.
    """

    def __init__(self, r0, steps, min_feature_change: float = 1.0, settle_ticks: int = 1,
                 lost_ticks: int = 0, f0=None, max_growth: float = 8.0, max_wait: int = 300,
                 noise=None, min_snr: float = 0.0):
        self.probe = CentralDifferenceProbe(r0, steps, min_feature_change, f0, max_growth, noise, min_snr)
        self.settle_ticks = settle_ticks
        self.max_wait = max_wait         # frames a probe move may take before ProbeTimeout
        self._moving = 0
        self.lost_ticks = lost_ticks
        self._wait = 0
        self._missed = 0                 # frames the features were missing at this pose

    @property
    def r0(self) -> np.ndarray:
        return self.probe.r0

    @property
    def steps(self) -> np.ndarray:
        """The probe steps in use (grown where a step moved the features too little)."""
        return self.probe.steps

    @property
    def moves_recorded(self) -> int:
        return self.probe.moves_recorded

    def next_target(self) -> np.ndarray | None:
        return self.probe.next_target()

    def wait(self, settled: bool) -> ProbeWait | None:
        """None when this frame's features should be recorded, else why not yet; raises
        ProbeTimeout after `max_wait` frames at one pose without settling."""
        if not settled:
            self._wait = 0
            self._moving += 1
            if self._moving > self.max_wait:
                raise ProbeTimeout(self.max_wait)
            return ProbeWait.MOVING
        if self._wait < self.settle_ticks:
            self._wait += 1
            return ProbeWait.SETTLING
        return None

    def record(self, r, features: Features) -> ProbeStep:
        """Take the features measured at coordinates `r` for the pose now due."""
        if features.complete:
            self.probe.record(r, features.values)
        else:
            # A pose next to an object may hide the tool: wait a few frames (a dropout comes
            # back), then do without that pose if its axis still has a seen one and r0.
            self._missed += 1
            if self._missed <= self.lost_ticks:
                return ProbeStep.WAITING
            if not self.probe.can_do_without():
                return ProbeStep.LOST
            self.probe.record_unseen(r)
        self._wait = self._missed = self._moving = 0
        return ProbeStep.DONE if self.probe.done else ProbeStep.NEXT

    def jacobian(self) -> np.ndarray:
        """J from the recorded poses; raises ProbeError when an axis moved too little."""
        return self.probe.jacobian()
