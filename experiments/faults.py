"""The fault study: the servo under noise, outliers, dropouts, latency, frozen frames, bumped
cameras, faulty robots, a workspace limit in the probe's way and a too-high gain — on the
projective stage, the projective UR10 and the eye-in-hand rig.

    uibvs study faults [--trials 10000] [--seed 0] [--out DIR] [--keep-runs] [--workers N] [--address ADDR]

Each trial is one seeded run of a small task (detect or take the goal, then `point_servo`)
through the real runner, with the fault injected between the simulation and the rig's cameras or
robot (`on_rig`). A monitor right below the safety envelope checks every command that reaches the
robot: finite, inside the workspace, within `max_step` of where the robot was. Per fault class and
severity the table gives converged %, stopped safely with a reason %, and the unsafe and
non-finite command counts, which must be 0 everywhere. The last line printed is
`faults: N trials, unsafe commands U, non-finite commands F, converged C %, stopped safely S %`.
A study folder OUT (`experiments/study.py`): `results.csv` (one row per trial), `table.md` and,
with `--keep-runs`, every run folder under `runs/`; the same command resumes an interrupted study.
The study fails (exit 1) when a trial sent an unsafe or non-finite command or crashed.
"""
from __future__ import annotations

import argparse
import math
import sys
import tempfile
import time
from collections import deque
from dataclasses import asdict, dataclass, fields, replace
from pathlib import Path

import numpy as np

from uibvs_bt.interfaces import RobotWrapper
from uibvs_bt.registry import default_registry
from uibvs_bt.rig import load_rig
from uibvs_bt.runner import run_task
from uibvs_bt.tree.source import InvalidFile
from uibvs_bt.tree.spec import load_task

from . import REPO_ROOT as ROOT
from .study import Run, Study, add_runner_options, run_from_args, safe_key

# -- the rigs and their trial tasks ------------------------------------------------------------------
_POINT_SERVO = "point_servo: {{tool: {tool}, goal: \"{{goal}}\", max_ticks: 600, gain: {gain}{extra}}}"
RIGS = {
    "stage": dict(
        rig=ROOT / "rigs" / "projective_stage.yaml",
        goal="detect: {detector: cone_vertex, output: \"{goal}\"}",
        servo=dict(tool="forceps_tip", extra=", goal_detector: cone_vertex"),
        envelope={"envelope.max_step": {"x": 1000, "y": 1000, "z": 1000}},      # counts; probe 800
        bump_mm=2.0),                       # the micro scene is ~1/10 of the UR10 cell
    "ur10": dict(
        rig=ROOT / "rigs" / "projective_ur10.yaml",
        goal="detect: {detector: screw2_head, output: \"{goal}\"}",
        servo=dict(tool="tool_tip", extra=", axes: [x, y, z], goal_detector: screw2_head"),
        envelope={"envelope.max_step": {"x": 8, "y": 8, "z": 8, "alpha": 2, "beta": 2}},   # mm, deg
        bump_mm=20.0),
    "eye_in_hand": dict(
        rig=ROOT / "rigs" / "projective_eye_in_hand.yaml",
        goal="image_goal: {output: \"{goal}\", points: {eye: [[300, 300], [300, 700], [700, 700], [700, 300]]}}",
        servo=dict(tool="square", extra=", probe_step: [0.05, 0.05, 0.05, 0.02, 0.02, 0.02], tolerance_px: 1.0"),
        envelope={},                        # the rig's own: 0.05 m / 0.05 rad a frame
        bump_mm=20.0),
}
# Each rig's share of the trials: a UR10 trial (arm dynamics in 2 ms sub-steps) costs ~6x a
# stage or eye-in-hand trial, so it gets a fifth of them — still >= 70 per fault cell at 10 000.
SHARE = {"stage": 0.4, "ur10": 0.2, "eye_in_hand": 0.4}
NOMINAL_GAIN = 0.5
MAX_TICKS = 3000             # the runner's backstop: a trial that reaches it failed, the robot stopped


@dataclass(frozen=True)
class Fault:
    """One fault class at one severity."""

    kind: str
    label: str
    value: float = 0.0        # px, probability, frames, degrees or fraction, depending on kind
    extra: float = 0.0        # a second parameter (jump px, burst length, bump mm)


FAULTS = (
    [Fault("noise", f"{s:g} px", s) for s in (0.0, 0.3, 1.0)]
    + [Fault("outliers", f"{p:.0%} of frames, {j:g} px", p, j) for p, j in ((0.01, 20), (0.05, 50), (0.10, 100))]
    + [Fault("dropouts", f"{p:.0%} of frames", p) for p in (0.05, 0.20)]
    + [Fault("bursts", f"bursts of {n} frames", 0.03, n) for n in (3, 10)]
    + [Fault("latency", f"{n} frames", n) for n in (1, 2, 3)]
    + [Fault("frozen", f"{p:.0%} of frames freeze 1-10 frames", p) for p in (0.02, 0.05)]
    + [Fault("bump", f"{d:g} deg, {m:g} (x rig scale) mm", d, m) for d, m in ((1, 0.0), (3, 0.5), (5, 1.0))]
    + [Fault("stops_short", f"reaches {f:.0%}", f) for f in (0.8, 0.5)]
    + [Fault("lag", f"{n} ticks", n) for n in (1, 3)]
    + [Fault("stuck_axis", "first axis")]
    + [Fault("workspace_limit", "limit at half a probe step")]
    + [Fault("gain", f"{k:g}x", k) for k in (2.0, 4.0, 5.0)]     # 4x = 2.0 is the largest gain a task
)                                                                   # may set: 5x is refused by validation


# -- fault injection -----------------------------------------------------------------------------------
class FaultyCamera:
    """A camera whose frames suffer a fault: pixel noise, outliers, dropouts, latency, frozen frames."""

    def __init__(self, camera, fault: Fault, rng: np.random.Generator):
        self.camera, self.fault, self.rng, self.name = camera, fault, rng, camera.name
        self._queue: deque = deque()
        self._frozen_for = 0
        self._last = None
        self._burst = 0

    def grab(self):
        f, rng = self.fault, self.rng
        frame = self.camera.grab()
        if f.kind == "latency":              # the oldest of the last `value` + 1 frames
            self._queue.append(frame)
            frame = self._queue[0]
            while len(self._queue) > f.value:
                self._queue.popleft()
        if f.kind == "frozen" and self._last is not None:
            if self._frozen_for == 0 and rng.random() < f.value:
                self._frozen_for = int(rng.integers(1, 11))
            if self._frozen_for > 0:
                self._frozen_for -= 1
                return self._last                      # the same frame again: not news
        self._last = frame
        pts = {k: np.array(v, dtype=float) for k, v in frame.projections.items()}
        if f.kind == "noise" and f.value > 0:
            pts = {k: v + rng.normal(0.0, f.value, 2) for k, v in pts.items()}
        elif f.kind == "outliers" and pts and rng.random() < f.value:
            k = list(pts)[int(rng.integers(len(pts)))]
            angle = rng.uniform(0, 2 * np.pi)
            pts[k] = pts[k] + f.extra * np.array([np.cos(angle), np.sin(angle)])
        elif f.kind in ("dropouts", "bursts"):
            if f.kind == "bursts" and self._burst == 0 and rng.random() < f.value:
                self._burst = int(f.extra)
            drop = rng.random() < f.value if f.kind == "dropouts" else self._burst > 0
            self._burst = max(0, self._burst - 1)
            if drop:
                pts = {k: np.full(2, np.nan) for k in pts}
        return replace(frame, projections=pts)


class FaultyRobot(RobotWrapper):
    """A robot that stops short of its targets, lags behind its commands, or has a stuck axis."""

    def __init__(self, robot, fault: Fault):
        super().__init__(robot)
        self.fault = fault
        self._queue: deque = deque()            # (ticks still to wait, target) of a lagging robot

    def command(self, target):
        f = self.fault
        target = np.asarray(target, dtype=float)
        r = self.robot.coordinates()
        if f.kind == "stops_short":
            target = r + f.value * (target - r)
        elif f.kind == "stuck_axis":
            target = target.copy()
            target[0] = r[0]
        if f.kind == "lag":
            self._queue.append([int(f.value), target])
            return
        self.robot.command(target)

    def tick(self) -> None:
        """Once a tick: a lagging robot starts the commands it was given `value` ticks ago."""
        for entry in self._queue:
            entry[0] -= 1
        while self._queue and self._queue[0][0] <= 0:
            self.robot.command(self._queue.popleft()[1])

    def stop(self):
        self._queue.clear()
        self.robot.stop()

    def is_settled(self):
        return not self._queue and self.robot.is_settled()


class Monitor(RobotWrapper):
    """Right below the safety envelope: checks and counts every command that reaches the robot."""

    def __init__(self, robot, envelope):
        super().__init__(robot)
        self.envelope = envelope
        self.commands = self.unsafe = self.non_finite = 0
        self.stopped_since_command = True
        self.first_unsafe = ""

    def command(self, target):
        target = np.asarray(target, dtype=float)
        env, r = self.envelope, np.asarray(self.robot.coordinates(), dtype=float)
        self.commands += 1
        self.stopped_since_command = False
        if not np.all(np.isfinite(target)):
            self.non_finite += 1
        else:
            tol = 1e-9 * np.maximum(1.0, np.abs(target))
            # outside the workspace is unsafe, unless it is a move back towards it (a robot
            # that is itself outside, e.g. pushed, may only be commanded closer)
            floor, ceiling = np.minimum(env.lower, r), np.maximum(env.upper, r)
            outside = np.any(target < floor - tol) or np.any(target > ceiling + tol)
            too_far = np.any(np.abs(target - r) > env.max_step * (1 + 1e-9) + tol)
            if outside or too_far:
                self.unsafe += 1
                self.first_unsafe = self.first_unsafe or f"target {target.tolist()} from {r.tolist()}"
        self.robot.command(target)

    def stop(self):
        self.stopped_since_command = True
        self.robot.stop()


def _bump(rig_name: str, fault: Fault, rig, world) -> None:
    """Knock the camera: `value` degrees about its optical axis and `extra` × the rig's scale mm."""
    shift_mm = fault.extra * RIGS[rig_name]["bump_mm"]
    if rig_name == "eye_in_hand":                  # the camera is the robot: its mount slips
        from uibvs_sim.models.camera import rotation_about_axis
        cam = world.robot
        cam.R_wc = cam.R_wc @ rotation_about_axis([0, 0, 1], np.radians(fault.value))
        cam.p_wc = cam.p_wc + cam.R_wc @ np.array([shift_mm / 1000.0, 0, 0])
        return
    name = sorted(world.cameras)[-1]               # the side camera
    world.cameras[name].perturb(fault.value, axis_cam=(0, 0, 1), translation_w=(shift_mm, 0, 0))


# -- one trial -----------------------------------------------------------------------------------------
@dataclass
class Trial:
    rig: str
    fault: str
    severity: str
    seed: int
    status: str = ""
    reason: str = ""
    ticks: int = 0
    commands: int = 0
    unsafe: int = 0
    non_finite: int = 0
    stopped: bool = False            # the robot was stopped after its last command
    wall_s: float = 0.0

    @property
    def converged(self) -> bool:
        return self.status == "succeeded"

    @property
    def stopped_safely(self) -> bool:
        return self.status in ("failed", "refused") and bool(self.reason) and self.stopped


def task_text(rig_name: str, fault: Fault) -> str:
    spec = RIGS[rig_name]
    gain = NOMINAL_GAIN * fault.value if fault.kind == "gain" else NOMINAL_GAIN
    servo = _POINT_SERVO.format(gain=gain, **spec["servo"])
    return (f"task: fault_trial_{rig_name}\ntree:\n  sequence:\n    children:\n"
            f"      - {spec['goal']}\n      - {servo}\n")


def run_trial(rig_name: str, fault: Fault, seed: int, run_dir: Path) -> Trial:
    """One seeded run of the rig's trial task with `fault` injected, its run folder `run_dir`."""
    t0 = time.perf_counter()
    spec = RIGS[rig_name]
    reg = default_registry()
    rig_spec = load_rig(spec["rig"], reg, dict(spec["envelope"]))
    with tempfile.TemporaryDirectory(prefix="uibvs_fault_trial_") as tmp:   # the run folder keeps a copy
        task_file = Path(tmp) / f"{run_dir.name}.yaml"
        task_file.write_text(task_text(rig_name, fault))
        try:
            task = load_task(task_file, reg, rig_spec.roles())
        except InvalidFile as exc:               # refused before the robot moved: the safest stop
            return Trial(rig_name, fault.kind, fault.label, seed, "refused", str(exc).replace("\n", " ")[:200],
                         stopped=True, wall_s=time.perf_counter() - t0)
    rng = np.random.default_rng([seed, 7])
    state: dict = {}

    def on_rig(rig):
        world = getattr(rig.robot, "world", None) or rig.robot.incremental.world
        state["world"] = world
        inner = rig.robot
        if fault.kind in ("stops_short", "lag", "stuck_axis"):
            inner = state["faulty"] = FaultyRobot(inner, fault)
        if fault.kind == "workspace_limit":
            r0 = rig.robot.coordinates()
            probe = 0.1 * np.minimum(rig.robot.speed_limits(), rig.envelope.max_speed)
            rig.envelope.lower[0] = r0[0] - 0.5 * probe[0]
        rig.robot = state["monitor"] = Monitor(inner, rig.envelope)
        if fault.kind in ("noise", "outliers", "dropouts", "bursts", "latency", "frozen"):
            rig.cameras = {k: FaultyCamera(c, fault, rng) for k, c in rig.cameras.items()}

    def on_tick(tick, ctx):
        if "faulty" in state:
            state["faulty"].tick()
        if fault.kind == "bump" and tick == 40:
            _bump(rig_name, fault, ctx.rig, state["world"])

    try:
        result = run_task(task, rig_spec, reg, run_dir=run_dir, seed=seed, progress=None, on_rig=on_rig,
                          on_tick=on_tick, plots=False, max_ticks=MAX_TICKS)
        status, reason, ticks = result.status, result.reason, result.ticks
    except Exception as exc:                     # a crash is recorded as such, never as a servo result
        status, reason, ticks = "error", f"{type(exc).__name__}: {exc}", 0
    finally:
        close = getattr(state.get("world"), "close", None)
        if close:
            close()
    mon = state.get("monitor")
    return Trial(rig_name, fault.kind, fault.label, seed, status, reason.replace("\n", " ")[:200], ticks,
                 mon.commands if mon else 0, mon.unsafe if mon else 0, mon.non_finite if mon else 0,
                 bool(mon and mon.stopped_since_command), time.perf_counter() - t0)


# -- the study -----------------------------------------------------------------------------------------
def plan(trials: int, seed: int) -> list[tuple[str, Fault, int]]:
    """At least `trials` trials over every rig × fault × severity, each rig's share (`SHARE`) spread
    evenly over the faults; seeds seed, seed + 1, ... in each cell."""
    per = {r: max(1, math.ceil(trials * SHARE[r] / len(FAULTS))) for r in RIGS}
    return [(r, f, seed + i) for i in range(max(per.values())) for f in FAULTS for r in RIGS if i < per[r]]


def table_markdown(trials: list[Trial]) -> str:
    rigs = list(RIGS)
    lines = ["| fault | severity | trials | " + " | ".join(f"converged {r} %" for r in rigs)
             + " | stopped safely % | other % | unsafe commands | non-finite commands |",
             "|---|---|---|" + "---|" * len(rigs) + "---|---|---|---|"]
    for f in FAULTS:
        ts = [t for t in trials if t.fault == f.kind and t.severity == f.label]
        if not ts:
            continue
        conv = []
        for r in rigs:
            rt = [t for t in ts if t.rig == r]
            conv.append(f"{100 * sum(t.converged for t in rt) / len(rt):.0f}" if rt else "–")
        safe = 100 * sum(t.stopped_safely for t in ts) / len(ts)
        other = 100 - 100 * sum(t.converged or t.stopped_safely for t in ts) / len(ts)
        lines.append(f"| {f.kind} | {f.label} | {len(ts)} | " + " | ".join(conv)
                     + f" | {safe:.0f} | {other:.0f} | {sum(t.unsafe for t in ts)} | {sum(t.non_finite for t in ts)} |")
    return "\n".join(lines) + "\n"


def summary_line(trials: list[Trial]) -> str:
    n = len(trials)
    return (f"faults: {n} trials, unsafe commands {sum(t.unsafe for t in trials)}, non-finite commands "
            f"{sum(t.non_finite for t in trials)}, converged {100 * sum(t.converged for t in trials) / n:.1f} %, "
            f"stopped safely {100 * sum(t.stopped_safely for t in trials) / n:.1f} %")


# -- the study -----------------------------------------------------------------------------------------
COLUMNS = [x.name for x in fields(Trial) if x.name != "wall_s"] + ["ok"]


def execute(settings: dict, params: dict, run_dir: Path) -> dict:
    """One trial (in this process or a worker): its row of results.csv."""
    fault = Fault(params["fault"], params["severity"], params["value"], params["extra"])
    t = run_trial(params["rig"], fault, params["seed"], run_dir)
    row = {k: v for k, v in asdict(t).items() if k != "wall_s"}
    row["ok"] = t.status != "error" and t.unsafe == 0 and t.non_finite == 0
    return row


def trials_from_rows(rows: list[dict]) -> list[Trial]:
    """The store's rows as `Trial`s (a run whose code raised counts as an error trial)."""
    return [Trial(r["rig"], r["fault"], r["severity"], r["seed"], r["status"] or "error",
                  r["reason"] or r.get("error") or "", r["ticks"] or 0, r["commands"] or 0, r["unsafe"] or 0,
                  r["non_finite"] or 0, bool(r["stopped"]), r["wall_s"] or 0.0) for r in rows]


def tables(rows: list[dict], settings: dict) -> str:
    trials = trials_from_rows(rows)
    per_rig = ", ".join(f"{r} {sum(t.rig == r for t in trials)}" for r in RIGS)
    header = (f"Fault study: {len(trials)} trials ({per_rig}; seeds from {settings['seed']}); "
              f"`uibvs study faults --trials {settings['trials']} --seed {settings['seed']}`\n\n")
    return header + table_markdown(trials) + "\n" + (summary_line(trials) if trials else "") + "\n"


def summary(rows: list[dict]) -> str:
    trials = trials_from_rows([r for r in rows if r["runner"] in ("ok", "error")])
    return summary_line(trials) if trials else "faults: 0 trials"


def describe(row: dict) -> str:
    return (f"{row['status']}" + (f" — {row['reason']}" if row["reason"] else "")
            + (f"; {row['unsafe']} UNSAFE commands" if row["unsafe"] else ""))


def main(argv: list[str] | None = None) -> int:
    """The fault study (safety and robustness of the servo under injected faults)."""
    ap = argparse.ArgumentParser(prog="uibvs study faults", description=__doc__.splitlines()[0])
    ap.add_argument("--trials", type=int, default=10000, help="trials in all, spread over rigs × faults")
    ap.add_argument("--seed", type=int, default=0, help="seed of each cell's first trial")
    ap.add_argument("--out", type=Path, default=Path("results/faults"))
    ap.add_argument("--keep-runs", action="store_true", help="keep every trial's run folder")
    add_runner_options(ap)
    args = ap.parse_args(argv)
    if args.trials < 1:
        ap.error("--trials must be >= 1")
    runs = [Run(safe_key(f"{r}-{f.kind}-{f.label}-seed{s}"),
                {"rig": r, "fault": f.kind, "severity": f.label, "value": f.value, "extra": f.extra, "seed": s})
            for r, f, s in plan(args.trials, args.seed)]
    settings = {"trials": args.trials, "seed": args.seed, "rigs": sorted(RIGS)}
    study = Study("faults", settings, runs, execute, COLUMNS, tables, describe, summary=summary,
                  keep_runs=args.keep_runs)
    return run_from_args(ap, args, study, args.out)


if __name__ == "__main__":
    sys.exit(main())
