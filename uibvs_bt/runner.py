"""The tick loop: tick the tree once per camera frame, record everything, stop safely.

The loop never blocks inside a leaf; it paces itself on the rig's clock (a simulated clock
advances the simulated world instead of sleeping). Ctrl-C (SIGINT) halts the tree — every
running leaf stops the robot — and the run folder is still written. With `record` (--record) a run
also keeps every frame it grabbed and the robot's state each tick, which `uibvs_bt.replay` runs
the task on again. With `dry_run` (--dry-run) the robot reports its real state and sends no motion
(`uibvs_bt.dryrun`); `first_motion` runs a task dry up to its first command, to show it before a
run on hardware.
"""
from __future__ import annotations

import secrets
import signal
import sys
import tempfile
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import TextIO

import numpy as np
from py_trees.common import Status

from . import __version__
from .dryrun import DryRunRobot, dry_run_robot
from .interfaces import RobotFault
from .record import RunRecorder, new_run_dir
from .record.frames import KeyFrames
from .record.layout import KEYFRAMES_DIR, RECORDING_DIR
from .record.recording import RecordingWriter, robot_state
from .registry import Registry
from .rig import RigSpec, build_rig
from .safety import Envelope, EnvelopeRefusal
from .tree.build import build_tree
from .tree.context import RunContext
from .tree.spec import TaskSpec

EXIT_OK, EXIT_FAILED, EXIT_INVALID, EXIT_INTERRUPTED = 0, 1, 2, 130


def _detections_data(detections: dict) -> dict[str, dict[str, dict]]:
    """This tick's detections as plain data for detections.jsonl: camera → role → points (and
    angle) when found, else the detector's reason for not finding it."""
    out: dict[str, dict[str, dict]] = {}
    for cam, by_role in detections.items():
        for role, det in by_role.items():
            if det.found and det.points is not None:
                entry = {"points": np.atleast_2d(det.points).tolist()}
                if det.angle is not None:
                    entry["angle"] = float(det.angle)
            else:
                entry = {"missed": det.reason or "not found"}
            out.setdefault(cam, {})[role] = entry
    return out


@dataclass
class RunResult:
    """What a run ended with; everything else is in the run folder `run_dir`."""

    status: str                    # succeeded | failed | interrupted | error
    reason: str
    run_dir: Path
    ticks: int
    sim_time_s: float
    stored: dict = field(default_factory=dict)
    seed: int | None = None        # the seed the run used (drawn when none was given)

    @property
    def exit_code(self) -> int:
        return {"succeeded": EXIT_OK, "interrupted": EXIT_INTERRUPTED}.get(self.status, EXIT_FAILED)


class _Interrupt:
    """SIGINT → a flag the loop checks each tick (the handler itself does nothing unsafe)."""

    def __init__(self) -> None:
        self.requested = False
        self._old = None

    def __enter__(self):
        if threading.current_thread() is threading.main_thread():
            self._old = signal.signal(signal.SIGINT, self._handle)
        return self

    def _handle(self, signum, frame) -> None:
        self.requested = True

    def __exit__(self, *exc) -> None:
        if self._old is not None:
            signal.signal(signal.SIGINT, self._old)


SEED_RANGE = 1_000_000  # drawn seeds are short enough to type back in


def draw_seed() -> int:
    """A fresh seed for a run that was given none, so that every run can be reproduced."""
    return secrets.randbelow(SEED_RANGE)


def _vec(x) -> list[float] | None:
    return None if x is None else [float(v) for v in np.ravel(x)]


class Progress:
    """Progress of a run for people: on a terminal one live line (rich) with the active leaf, its
    feature error, simulated and elapsed time and the tick rate; piped into a file or a log, a plain
    line every `plain_every_s` seconds (no carriage returns); nothing when `stream` is None."""

    def __init__(self, stream: TextIO | None, every_s: float = 0.25, plain_every_s: float = 10.0):
        self.stream = stream
        self.live = bool(stream is not None and getattr(stream, "isatty", lambda: False)())
        self.every_s = every_s if self.live else plain_every_s
        self._last = 0.0
        self._t0 = time.monotonic()
        self._live = None

    def update(self, tick: int, sim_t: float, leaf: str, error_px, error_deg=None) -> None:
        now = time.monotonic()
        if self.stream is None or now - self._last < self.every_s:
            return
        self._last = now
        elapsed = now - self._t0
        err = (f"{error_px:.2f} px" if error_px is not None else
               f"{error_deg:.3f} deg" if error_deg is not None else "-")
        text = (f"tick {tick}  sim {sim_t:.2f} s  elapsed {elapsed:.0f} s  {tick / max(elapsed, 1e-9):.0f} ticks/s"
                f"  {leaf[:40]}  error {err}")
        if not self.live:
            self.stream.write(text + "\n")
            self.stream.flush()
            return
        if self._live is None:
            from rich.console import Console
            from rich.live import Live
            self._live = Live(console=Console(file=self.stream, highlight=False), auto_refresh=False,
                              transient=False)
            self._live.start()
        self._live.update(text, refresh=True)

    def close(self) -> None:
        if self._live is not None:
            self._live.stop()
            self._live = None


class TaskRun:
    """One run of a task on a rig, from building the rig to the finished run folder.

    A class rather than one long function so that each part of a tick (stop the robot, record
    status changes, save frames) is a method with a name, sharing the run's state as attributes
    instead of closures. `run_task` is the public entry; build one with it. A replay
    (`uibvs_bt.replay.ReplayRun`) is a subclass that builds its rig from a recording."""

    def __init__(self, task: TaskSpec, rig_spec: RigSpec, registry: Registry, out: Path | str | None,
                 seed: int | None, progress: TextIO | None, max_ticks: int | None,
                 command_line: list[str] | None, run_dir: Path | None, on_tick, save_frames: bool,
                 on_rig=None, plots: bool = True, record: bool = False, dry_run: bool = False):
        self.plots = plots
        seed_source = "given" if seed is not None else "drawn"
        self.seed = int(seed) if seed is not None else draw_seed()
        self.rig = self.build_rig(rig_spec, registry)
        if on_rig is not None:
            on_rig(self.rig)             # e.g. a study wrapping cameras, detectors or the robot
        # --dry-run: right below the guard, so what it logs is what the guard would have sent
        self.dry: DryRunRobot | None = dry_run_robot(self.rig.robot) if dry_run else None
        if self.dry is not None:
            self.rig.robot = self.dry
        self.robot = robot = self.rig.robot
        self.run_dir = Path(run_dir) if run_dir else new_run_dir(Path(out or "runs"), task.name)
        self.recorder = RunRecorder(self.run_dir, robot.coordinate_names, robot.coordinate_units)
        self.recorder.write_inputs(task.as_data(), rig_spec.data,
                                   {"seed": self.seed, "seed_source": seed_source,
                                    "command_line": command_line or sys.argv,
                                    "uibvs_bt": __version__, "task_file": str(task.file),
                                    "rig_file": str(rig_spec.file) if rig_spec.file else None,
                                    **({"dry_run": True} if dry_run else {}), **self.extra_meta()})
        truth = self.rig.ground_truth()
        if truth:
            self.recorder.set_ground_truth(truth)
        self.ctx = RunContext(self.rig, store=self.recorder.store, event=self.recorder.event,
                              outcome=self.recorder.servo_outcome)
        if self.dry is not None:
            self.dry.event = lambda status, message: self.ctx.event("dry-run", status, message)
        self.root = build_tree(task, registry, self.ctx)
        self.nodes = list(self.root.iterate())
        self._last_status = {id(n): Status.INVALID for n in self.nodes}
        self.bar = Progress(progress)
        self.max_ticks, self.on_tick, self.save_frames = max_ticks, on_tick, save_frames
        self.key_frames = KeyFrames(self.run_dir / KEYFRAMES_DIR)
        self._latest_view: dict[int, tuple] = {}     # key-frame leaf → its latest (tick, t, frames, detections)
        self.tick = 0
        self.failure_reason = ""        # the first failing leaf's reason, for the run's reason
        # --record: every frame grabbed and the robot's state each tick, for `uibvs replay`
        self.recording = (RecordingWriter(self.run_dir / RECORDING_DIR, robot, tuple(self.rig.cameras),
                                          self.rig.clock.period_s,
                                          rig_spec.envelope.model_dump(mode="json", exclude_defaults=True))
                          if record else None)

    def build_rig(self, rig_spec: RigSpec, registry: Registry):
        """The rig to run on, from the rig file (a replay overrides this to build it from a recording)."""
        return build_rig(rig_spec, registry, self.seed)[0]

    def extra_meta(self) -> dict:
        """More for meta.yaml (a replay: which run it replays)."""
        return {}

    def extra_summary(self) -> dict:
        """More for result.yaml's summary (a replay: the commands its robot took and did not send)."""
        return {}

    def dry_run_reason(self, reason: str) -> str:
        """A dry run's reason says so first: its outcome is what the tree did on a robot that
        never moved (a probe that sees nothing change fails), not what it would do on the rig."""
        n = self.dry.counts["commands"] + self.dry.counts["spins"]
        head = f"dry run: no motion sent ({n} motion command{'' if n == 1 else 's'} logged as DRY-RUN events)"
        return f"{head}; {reason}" if reason else head

    def budget_reason(self) -> str:
        """Why the run stopped when --max-ticks ran out."""
        return f"tick budget of {self.max_ticks} ticks used up"

    def stop_robot(self, why: str) -> None:
        """Halt the tree (running leaves stop the robot) and stop the robot ourselves too. A robot
        that cannot take the stop (its connection is gone) is recorded as such, not raised."""
        try:
            self.root.stop(Status.INVALID)
        except RobotFault:
            pass                            # the stop below says what the controller answered
        finally:
            try:
                self.ctx.robot.stop()
                self.recorder.event(self.rig.clock.now(), "robot", "STOP", f"stop issued: {why}")
            except RobotFault as exc:
                self.recorder.event(self.rig.clock.now(), "robot", "STOP",
                                    f"stop could not be sent ({exc}): {why}")

    def snapshot(self, leaf_name: str) -> None:
        """Frames of every camera with every rig detector's result drawn (--save-frames)."""
        from .record.frames import save_frames as write      # cv2 only when frames are saved
        cams = tuple(self.rig.cameras)
        for role in self.rig.detectors:
            self.ctx.detect(role, cams)
        stem = f"{self.tick:05d}_{leaf_name.replace(' ', '_').replace('/', '_')}"
        write(self.run_dir / "frames", stem, self.ctx.tick_frames(), self.ctx.tick_detections())

    def keep_key_frames(self, node, status: Status, changed: bool, t: float) -> None:
        """A servo leaf's first frame when it starts and its last one when it ends (it may end on
        a tick without frames, e.g. after settling: then its latest frames are the last)."""
        frames = self.ctx.tick_frames()
        if frames:
            dets = self.ctx.tick_detections()
            self._latest_view[id(node)] = (self.tick, t, frames, dets)
            if changed and status == Status.RUNNING:
                self.key_frames.save(self.tick, t, node.name, "first", frames, dets)
        if changed and status != Status.RUNNING:
            latest = self._latest_view.pop(id(node), None)
            if latest is not None:
                tick, time_s, last_frames, dets = latest
                self.key_frames.save(tick, time_s, node.name, "last", last_frames, dets)

    def record_events(self, t: float) -> None:
        """An event for every node whose status changed since the last call; key frames."""
        for n in self.nodes:
            s = n.status
            changed = s != self._last_status[id(n)]
            if getattr(n, "key_frames", False):
                if changed or s == Status.RUNNING:
                    self.keep_key_frames(n, s, changed, t)
            if changed:
                self._last_status[id(n)] = s
                msg = getattr(n, "reason", "") if s == Status.FAILURE else n.feedback_message
                if s == Status.FAILURE and getattr(n, "reason", ""):
                    self.failure_reason = f"{n.name}: {n.reason}"
                self.recorder.event(t, n.name, s.value, msg or "")
                if self.save_frames and s in (Status.SUCCESS, Status.FAILURE) and not n.children:
                    self.snapshot(n.name)

    def step(self) -> tuple[str, str] | None:
        """Tick the tree once, record it and wait for the next frame period; (status, reason)
        when the run is over, else None. With --record, the robot's state before and after the
        tick (before the clock moves on) and the tick's frames are recorded whatever the tick
        ended in (also an exception), so a cut-short run keeps them."""
        self.tick += 1
        start = self.recorded_state() if self.recording is not None else None
        time_s = self.rig.clock.now()
        try:
            ended = self._step(self.tick)
        finally:
            if start is not None:
                self.recording.tick(self.tick, time_s, start, self.recorded_state(), self.ctx.tick_frames())
        if ended is None:
            self.rig.clock.wait_next()
        return ended

    def recorded_state(self):
        """The robot's state for the recording, or None when the robot cannot answer: then the
        tick goes unrecorded (at its start) or ends without an end state, and the tree meets the
        fault as it would without --record — recording never changes how a run ends."""
        try:
            return robot_state(self.robot)
        except Exception:
            return None

    def _step(self, tick: int) -> tuple[str, str] | None:
        """One tree tick and its records; (status, reason) when the run is over, else None. A
        robot fault wherever the robot was asked (the guard at the tick's start, a leaf, the
        tick's record) fails the leaf that was running."""
        root, ctx = self.root, self.ctx
        try:
            ctx.begin_tick(tick)
            root.tick_once()
            r = self.robot.coordinates()
        except EnvelopeRefusal as exc:      # a leaf that does not handle a refusal itself
            self.stop_robot(f"safety envelope: {exc}")
            self.record_events(self.rig.clock.now())
            return "failed", f"safety envelope: {exc}"
        except RobotFault as exc:           # the controller stopped or lost the robot
            tip = root.tip()
            leaf = f"{tip.name}: " if tip is not None else ""
            reason = f"{leaf}robot fault: {exc}"
            self.recorder.event(self.rig.clock.now(), tip.name if tip is not None else "robot", "FAILURE", reason)
            self.stop_robot(reason)
            self.record_events(self.rig.clock.now())
            return "failed", reason
        t = self.rig.clock.now()
        tel = ctx.telemetry
        tip = root.tip()
        leaf = tip.name if tip is not None else ""
        tel.leaf = leaf
        self.recorder.tick(t, tick, leaf, r, _vec(tel.target), _vec(tel.features),
                           _vec(tel.goal), tel.error_px, tel.condition, tel.error_deg)
        self.recorder.detections(t, tick, _detections_data(ctx.tick_detections()))
        self.record_events(t)
        self.bar.update(tick, t, leaf, tel.error_px, tel.error_deg)
        if self.on_tick is not None:
            self.on_tick(tick, ctx)
        if root.status == Status.SUCCESS:
            return "succeeded", ""
        if root.status == Status.FAILURE:
            return "failed", self.failure_reason or root.feedback_message or "the tree failed"
        if self.max_ticks is not None and tick >= self.max_ticks:
            self.stop_robot(self.budget_reason())
            self.record_events(self.rig.clock.now())
            return "failed", self.budget_reason()
        return None

    def timing(self) -> dict:
        """Real-time figures when the rig has them: ticks that overran their frame period (a
        wall clock's `late_ticks`), per live camera frames captured, used and dropped, and per
        detector role how its detections were made (in a tracking window, recovered on the full
        frame after a window missed, or full frame)."""
        out: dict = {}
        late = getattr(self.rig.clock, "late_ticks", None)
        if late is not None:
            out["late_ticks"] = int(late)
        frames = {name: vars(cam.frame_counts()) for name, cam in self.rig.cameras.items()
                  if callable(getattr(cam, "frame_counts", None))}
        if frames:
            out["frames"] = frames
        windows = self.ctx.windows.summary()
        if windows:
            out["windows"] = windows
        return out

    def close_devices(self) -> None:
        """Stop live cameras' grabber threads and close robot connections (simulated devices
        have nothing to close); a device that fails to close never costs the run its records."""
        for dev in [*self.rig.cameras.values(), self.rig.robot]:
            close = getattr(dev, "close", None)
            if callable(close):
                try:
                    close()
                except Exception:
                    pass

    def _loop(self) -> tuple[str, str]:
        with _Interrupt() as interrupt:
            while True:
                if interrupt.requested:
                    self.stop_robot("interrupted (SIGINT)")
                    self.record_events(self.rig.clock.now())
                    return "interrupted", "interrupted by SIGINT; robot stopped"
                ended = self.step()
                if ended is not None:
                    return ended

    def run(self) -> RunResult:
        """Tick until the tree finishes, fails, is interrupted or errs; the run folder is always
        finished, whatever happened."""
        status, reason = "error", ""
        try:
            status, reason = self._loop()
        except Exception as exc:
            status, reason = "error", f"{type(exc).__name__}: {exc}"
            try:
                self.stop_robot(f"error: {reason}")
            except Exception:
                self.robot.stop()
        finally:
            self.bar.close()
            self.key_frames.close()
            summary = {"ticks": self.tick, "sim_time_s": float(self.rig.clock.now())}
            summary.update(self.timing())
            summary.update(self.extra_summary())
            if self.dry is not None:
                summary["dry_run"] = dict(self.dry.counts)
                reason = self.dry_run_reason(reason)
            self.close_devices()
            if self.recording is not None:
                self.recording.close()
                summary["recording"] = self.recording.summary()
            self.recorder.finish(status, reason, summary, plots=self.plots)
        stored = {k: {"values": v.values, "units": v.units} for k, v in self.ctx.stored.items()}
        return RunResult(status, reason, self.run_dir, self.tick, float(self.rig.clock.now()), stored,
                         self.seed)


def run_task(task: TaskSpec, rig_spec: RigSpec, registry: Registry, out: Path | str | None = None,
             seed: int | None = None, progress: TextIO | None = sys.stderr,
             max_ticks: int | None = None, command_line: list[str] | None = None,
             run_dir: Path | None = None, on_tick=None, save_frames: bool = False,
             on_rig=None, plots: bool = True, record: bool = False, dry_run: bool = False) -> RunResult:
    """Run a validated task on a rig and write the run folder (under `out`, default ./runs).

    With no `seed` one is drawn (`draw_seed`); either way it is recorded in meta.yaml and
    result.yaml, so `--seed` that value reproduces the run.
    `save_frames` writes the camera frames with that tick's detections drawn into frames/ each
    time a leaf that looked at the cameras succeeds (e.g. after every detect and servo).
    `on_rig(rig)` is called once the rig is built, before the tree: a study or a test may wrap
    the rig's cameras, detectors or robot there (fault injection, monitoring); the safety
    envelope then wraps whatever robot it left. `plots=False` skips the plots (`uibvs report
    --plots` makes them later), for studies that run many short runs. `record` writes every frame
    grabbed and the robot's state per tick to RUN/recording/, for `uibvs replay`
    (`uibvs_bt.record.recording`). `dry_run` puts a `uibvs_bt.dryrun.DryRunRobot` below the guard:
    the robot reports its real state, every motion command is an event (`DRY-RUN`) instead of a
    motion, result.yaml's summary counts them (`dry_run:`) and the reason starts `dry run:`."""
    return TaskRun(task, rig_spec, registry, out, seed, progress, max_ticks, command_line, run_dir,
                   on_tick, save_frames, on_rig, plots, record, dry_run).run()


FIRST_MOTION_TICKS = 900        # how long `first_motion` looks: 30 s at 30 Hz


@dataclass
class FirstMotion:
    """The first motion a task commands on a rig, found by running it dry (`first_motion`)."""

    units: tuple[str, ...]          # the robot's coordinate units (the axis names are the envelope's)
    envelope: Envelope
    motion: str | None              # "command x=… (Δ from now …)" or "spin the tool at …"; None: none
    target: np.ndarray | None       # the first command's target (what the guard passed on)
    tick: int                       # the tick that gave it (or the dry run's last tick)
    leaf: str                       # the leaf active then
    status: str                     # how the dry run ended (succeeded when it found one)
    ended: str                      # why it ended without a motion ("" when it found one)


class _FirstMotionRun(TaskRun):
    """A dry run that ends with the tick in which the tree gave its first motion command."""

    def _step(self, tick: int) -> tuple[str, str] | None:
        ended = super()._step(tick)
        if ended is None and self.dry.first is not None:
            self.stop_robot("first motion command found")
            return "succeeded", ""
        return ended


def first_motion(task: TaskSpec, rig_spec: RigSpec, registry: Registry, seed: int | None = None,
                 max_ticks: int = FIRST_MOTION_TICKS) -> FirstMotion:
    """Run `task` dry on a fresh build of the rig until the tree's first motion command (at most
    `max_ticks` ticks), in a scratch run folder that is then deleted; nothing moves (`dry_run`).

    This is what `uibvs run` shows before the first motion of a robot that moves hardware. The
    run itself then builds the rig again and starts from the beginning, so its first command is
    this one up to what the cameras see in between (a probe's first pose depends only on where the
    robot is; a servo's first step on the features too). Asking at the first command inside the
    run instead would hold the tick loop on a person: the wall clock, the stale-frame watchdog and
    the live cameras would go on without it."""
    with tempfile.TemporaryDirectory(prefix="uibvs-first-motion-") as scratch:
        run = _FirstMotionRun(task, rig_spec, registry, scratch, seed, None, max_ticks, None, None, None,
                              False, plots=False, dry_run=True)
        result = run.run()
    dry = run.dry
    found = dry.first is not None and result.status == "succeeded"
    return FirstMotion(dry.coordinate_units, run.ctx.robot.envelope, dry.first,
                       dry.first_target, result.ticks, run.ctx.telemetry.leaf, result.status,
                       "" if found else result.reason)
