"""Replay: run a recorded run's task again on its recorded frames and robot states (`uibvs replay`).

A replay rig stands in for the recorded one: cameras that hand out the frame the run grabbed at
the current tick, a robot that reports the state recorded for the current tick and sends nothing
anywhere (its commands are only counted), and a clock that steps through the recorded ticks and
their times. The detectors are real: those of the given rig (by default the run's own), so a
replay shows what another detector — or the same one after a change — finds on exactly the frames
the run saw. The robot follows the recording whatever the tree commands, so once a changed
detector makes the tree decide differently, the rest of the replay is no longer what that tree
would have done on the robot: compare the detections per tick, not the decisions.

The recording's layout is in `uibvs_bt.record.recording`.
"""
from __future__ import annotations

import sys
from pathlib import Path
from typing import TextIO

import numpy as np
import yaml

from .interfaces import Frame, RigContext
from .record.layout import GROUND_TRUTH_FILE, RECORDING_DIR
from .record.recording import Recording, RobotState, frame_at, load_recording
from .record.writer import new_run_dir
from .registry import Registry
from .rig import RigSpec, build_plugin
from .runner import RunResult, TaskRun
from .safety import Envelope, EnvelopeSpec
from .tree.context import Rig
from .tree.spec import TaskSpec, load_task, read_task_file

__all__ = ["ReplayClock", "ReplayRobot", "ReplaySpinner", "ReplayCamera", "RecordingEnded", "replay_rig",
           "replay_roles", "load_replay_task", "replay_run", "ReplayRun"]


class RecordingEnded(RuntimeError):
    """The replay went past the recording's last tick."""


class ReplayClock:
    """Steps through the recorded ticks: `now()` is the recorded time of the current tick (the rig
    clock at its start), `wait_next()` moves to the next tick. `tick` is 1-based, like the runner's."""

    def __init__(self, times: list[float], period_s: float):
        self.times, self.period_s, self.tick = list(times), float(period_s), 1

    def now(self) -> float:
        return float(self.times[self.tick - 1])

    def wait_next(self) -> None:
        if self.tick >= len(self.times):
            raise RecordingEnded(f"the recording ends after {len(self.times)} ticks")
        self.tick += 1


class ReplayRobot:
    """Reports the recorded state of the current tick and moves nothing. Until the tree's first
    command (or stop, or the guard's step) in a tick it reports the state at the start of that
    tick, after it the state at its end (`uibvs_bt.record.recording` says why)."""

    def __init__(self, recording: Recording, clock: ReplayClock):
        info = recording.robot
        self.coordinate_names = tuple(info["coordinate_names"])
        self.coordinate_units = tuple(info["coordinate_units"])
        self.settle_frames = int(info.get("settle_frames", 1))
        self._speed = np.array(info["speed_limits"], float)
        self._conversions = {k: (str(u), float(f)) for k, (u, f) in (info.get("unit_conversions") or {}).items()}
        self._ticks, self._clock = recording.ticks, clock
        self._moved_in = 0                          # the tick of the latest command
        self.counts = {"commands": 0, "stops": 0, "spins": 0}
        self.last_target: list[float] | None = None

    def state(self) -> RobotState:
        tick = self._ticks[self._clock.tick - 1]
        return tick.end if self._moved_in == self._clock.tick and tick.end is not None else tick.start

    def coordinates(self) -> np.ndarray:
        return np.array(self.state().coordinates, float)

    def is_settled(self) -> bool:
        return self.state().settled

    def command(self, target) -> None:
        target = np.asarray(target, float)
        if target.shape != (len(self.coordinate_names),) or not np.all(np.isfinite(target)):
            raise ValueError(f"target: expected {len(self.coordinate_names)} finite values, got {target!r}")
        self.counts["commands"] += 1
        self.last_target = target.tolist()
        self._moved_in = self._clock.tick

    def stop(self) -> None:
        self.counts["stops"] += 1
        self._moved_in = self._clock.tick

    def speed_limits(self) -> np.ndarray:
        return self._speed.copy()

    def unit_conversions(self) -> dict[str, tuple[str, float]]:
        return dict(self._conversions)


class ReplaySpinner(ReplayRobot):
    """A replayed robot that could turn its tool: it reports the recorded angle and refusal."""

    def spin(self, rate_deg_s: float) -> None:
        self.counts["spins"] += 1
        self._moved_in = self._clock.tick

    def spin_angle_deg(self) -> float:
        return float(self.state().spin_angle_deg)

    def spin_refusal(self) -> str:
        return self.state().spin_refusal or ""


class ReplayCamera:
    """The frame the run grabbed at the current tick; a tick at which the run did not grab this
    camera gets the latest earlier frame, which the stale-frame watchdog refuses when the replay
    has already seen it."""

    def __init__(self, name: str, recording: Recording, clock: ReplayClock):
        self.name, self._frames, self._clock = name, recording.cameras[name], clock

    def grab(self) -> Frame:
        return frame_at(self._frames, self._clock.tick)

    def close(self) -> None:
        self._frames.close()


def _detectors(rig_spec: RigSpec, registry: Registry, context: RigContext) -> dict:
    """The rig's detectors alone (its robot and cameras are not built: the recording replaces them)."""
    out = {role: build_plugin(b, registry, context) for role, b in rig_spec.detectors.items()}
    context.role = None
    return out


def replay_rig(recording: Recording, rig_spec: RigSpec, registry: Registry, seed: int | None,
               ground_truth: dict | None = None) -> Rig:
    """A rig of the recording's robot, cameras and clock, and `rig_spec`'s detectors."""
    info = recording.robot
    clock = ReplayClock([t.time_s for t in recording.ticks], info["period_s"])
    robot = (ReplaySpinner if info.get("spinner") else ReplayRobot)(recording, clock)
    cameras = {name: ReplayCamera(name, recording, clock) for name in recording.cameras}
    context = RigContext(seed=seed, clock=clock, shared={"frame_rate_hz": 1.0 / clock.period_s})
    detectors = _detectors(rig_spec, registry, context)
    envelope = Envelope.resolve(EnvelopeSpec.model_validate(info.get("envelope") or {}),
                                robot.coordinate_names, clock.period_s)
    return Rig(f"replay of {rig_spec.name}", robot, cameras, detectors, clock,
               lambda: ground_truth, envelope)


def replay_roles(recording: Recording, rig_spec: RigSpec) -> dict[str, set[str]]:
    """What the replayed task may name: the recorded cameras and axes, the rig's detectors."""
    return {"cameras": set(recording.cameras), "detectors": set(rig_spec.detectors),
            "axes": set(recording.coordinate_names)}


def load_replay_task(run_dir: Path, registry: Registry, roles) -> TaskSpec:
    """The run's resolved task (RUN/task.yaml), validated against the replay's roles. Its
    `params_from_rig` only records where values came from (they are in `params` already)."""
    read = read_task_file(run_dir / "task.yaml")
    if isinstance(read.doc, dict):
        read.doc.pop("params_from_rig", None)
    return load_task(read, registry, roles)


class ReplayRun(TaskRun):
    """A `TaskRun` on a replay rig; meta.yaml and result.yaml say which run it replays."""

    def __init__(self, of: Path, recording: Recording, task: TaskSpec, rig_spec: RigSpec,
                 registry: Registry, out: Path | str | None, seed: int | None, progress: TextIO | None,
                 max_ticks: int | None, command_line: list[str] | None, plots: bool = True):
        self.of, self.source = of, recording
        gt = of / GROUND_TRUTH_FILE
        self.truth = yaml.safe_load(gt.read_text(encoding="utf-8")) if gt.is_file() else None
        n = len(recording.ticks)
        self.ticks_recorded = n
        run_dir = new_run_dir(Path(out or "runs"), f"{task.name}-replay")
        super().__init__(task, rig_spec, registry, out, seed, progress, min(max_ticks or n, n),
                         command_line, run_dir, None, False, plots=plots)

    def build_rig(self, rig_spec: RigSpec, registry: Registry) -> Rig:
        return replay_rig(self.source, rig_spec, registry, self.seed, self.truth)

    def extra_meta(self) -> dict:
        return {"replay_of": str(self.of)}

    def extra_summary(self) -> dict:
        robot = self.rig.robot
        return {"replay": {"of": str(self.of), "ticks_recorded": self.ticks_recorded,
                           "robot_commands": dict(robot.counts)}}

    def budget_reason(self) -> str:
        if self.max_ticks == self.ticks_recorded:
            return f"the recording ends after {self.ticks_recorded} ticks"
        return super().budget_reason()


def replay_run(run_dir: Path | str, registry: Registry, rig_spec: RigSpec | None = None,
               out: Path | str | None = None, max_ticks: int | None = None,
               progress: TextIO | None = sys.stderr, command_line: list[str] | None = None,
               plots: bool = True) -> RunResult:
    """Replay the recorded run in `run_dir` with `rig_spec`'s detectors (default: the run's own
    rig.yaml) into a new run folder under `out` (default ./runs). NoRecording when `run_dir` has
    none; InvalidFile when its task or the rig do not fit the recording."""
    from .rig import load_rig
    run_dir = Path(run_dir)
    recording = load_recording(run_dir / RECORDING_DIR)
    try:
        if rig_spec is None:
            rig_spec = load_rig(run_dir / "rig.yaml", registry)
        task = load_replay_task(run_dir, registry, replay_roles(recording, rig_spec))
        meta = yaml.safe_load((run_dir / "meta.yaml").read_text(encoding="utf-8")) if (run_dir / "meta.yaml").is_file() else {}
        return ReplayRun(run_dir, recording, task, rig_spec, registry, out, (meta or {}).get("seed"),
                         progress, max_ticks, command_line, plots).run()
    finally:
        recording.close()
