"""What one tick of the real loop costs, per stage, on every shipped rendered rig and image size.

Runs a task on a rig through the product's own loop (`uibvs_bt.runner.TaskRun`) for a servo-like
stretch (detect the goal, probe the Jacobian, servo) and times each stage of every tick:

- product: `detect:<role>` (each detector, both cameras), `tree+servo` (the tree tick without
  the frame grabs and detections inside it), `record` (the tick row, detections, events, key frames);
- simulation: `render` (a camera's grab: pybullet renders the frame), `physics` (the clock's
  wait: the simulated world advances one frame period).

On a real rig the grab is a copy of the newest frame a grabber thread holds, so it is left out of
the product; rendering and physics are the cost of studies, not of the product.

    python benchmarks/loop_budget.py [--ticks 150] [--only dissector|screwcell] [--sizes 320x240 640x480]

Statistics are over the ticks that looked at the cameras (see `camera_ticks`). Prints a table per
rig and size (median and p99 per tick of each stage, ms), then exactly one last
line: `loop budget: worst product median X ms, p99 Y ms per tick (frame period 33.3 ms)`.
"""
from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from uibvs_bt.registry import default_registry
from uibvs_bt.rig import load_rig
from uibvs_bt.runner import TaskRun
from uibvs_bt.tree.spec import load_task

ROOT = Path(__file__).resolve().parents[1]

# (rig, task) of every shipped rendered rig; the truth rigs read features from the simulation.
RIGS = [("dissector_rendered", "dissector_calibration"), ("dissector_learned", "dissector_calibration"),
        ("screwcell_rendered", "screwdriving"), ("screwcell_learned", "screwdriving")]


class StageClock:
    """Seconds spent per stage during the current tick, and the per-tick history."""

    def __init__(self) -> None:
        self.now: dict[str, float] = {}
        self.ticks: list[dict[str, float]] = []

    def add(self, stage: str, seconds: float) -> None:
        self.now[stage] = self.now.get(stage, 0.0) + seconds

    def wrap(self, stage: str, fn):
        def timed(*args, **kwargs):
            t0 = time.perf_counter()
            try:
                return fn(*args, **kwargs)
            finally:
                self.add(stage, time.perf_counter() - t0)
        return timed

    def end_tick(self) -> None:
        self.ticks.append(self.now)
        self.now = {}


def _instrument_rig(clock: StageClock):
    def on_rig(rig) -> None:
        for cam in rig.cameras.values():
            cam.grab = clock.wrap("render", cam.grab)
        for role, det in rig.detectors.items():
            det.detect = clock.wrap(f"detect:{role}", det.detect)
            if hasattr(det, "detect_batch"):
                det.detect_batch = clock.wrap(f"detect:{role}", det.detect_batch)
        rig.clock.wait_next = clock.wrap("physics", rig.clock.wait_next)
    return on_rig


def measure(rig_name: str, task_name: str, size: tuple[int, int], ticks: int, seed: int) -> list[dict]:
    """Per-tick stage times (s) of `ticks` ticks of the task on the rig at `size`."""
    reg = default_registry()
    rig = load_rig(ROOT / "rigs" / f"{rig_name}.yaml", reg, {"robot.params.image_size": list(size)})
    task = load_task(ROOT / "tasks" / f"{task_name}.yaml", reg, rig.roles(), rig_params=rig.task_params)
    clock = StageClock()
    with tempfile.TemporaryDirectory() as tmp:
        run = TaskRun(task, rig, reg, out=None, seed=seed, progress=None, max_ticks=ticks,
                      command_line=None, run_dir=Path(tmp) / "run", on_tick=None, save_frames=False,
                      on_rig=_instrument_rig(clock), plots=False)
        tree_tick = run.root.tick_once

        def timed_tree_tick():
            t0 = time.perf_counter()
            try:
                tree_tick()
            finally:
                inside = sum(v for k, v in clock.now.items() if k == "render" or k.startswith("detect:"))
                clock.add("tree+servo", time.perf_counter() - t0 - inside)
        run.root.tick_once = timed_tree_tick
        for name in ("tick", "detections", "event", "servo_outcome"):
            setattr(run.recorder, name, clock.wrap("record", getattr(run.recorder, name)))
        run.record_events = clock.wrap("record", run.record_events)
        step = run.step

        def timed_step():
            try:
                return step()
            finally:
                clock.end_tick()
        run.step = timed_step
        result = run.run()
    print(f"  ({result.ticks} ticks, {result.status}: {result.reason or 'done'})", file=sys.stderr)
    return clock.ticks


PRODUCT = ("tree+servo", "record")       # plus every detect:<role>


def camera_ticks(ticks: list[dict]) -> list[dict]:
    """The ticks that looked at the cameras. The others (a probe waiting for the robot to settle,
    a move) cost almost nothing and would make every median look small; the budget is about the
    ticks that must process a new frame pair within a frame period."""
    return [t for t in ticks if "render" in t or any(k.startswith("detect:") for k in t)]


def summarise(ticks: list[dict]) -> tuple[list[tuple[str, float, float]], float, float]:
    """Rows (stage, median ms, p99 ms) over the ticks, and the product total's median and p99."""
    stages = sorted({k for t in ticks for k in t}, key=lambda k: (not k.startswith("detect:"), k))
    rows = []
    for s in stages:
        v = np.array([t.get(s, 0.0) for t in ticks]) * 1e3
        rows.append((s, float(np.median(v)), float(np.percentile(v, 99))))
    product = np.array([sum(v for k, v in t.items() if k in PRODUCT or k.startswith("detect:"))
                        for t in ticks]) * 1e3
    return rows, float(np.median(product)), float(np.percentile(product, 99))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--ticks", type=int, default=150, help="ticks per rig and size (a servo-like stretch)")
    ap.add_argument("--sizes", nargs="+", default=["320x240", "640x480"], help="image sizes WxH")
    ap.add_argument("--only", choices=("dissector", "screwcell"), help="only this scene's rigs")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    sizes = [tuple(int(x) for x in s.lower().split("x")) for s in args.sizes]
    worst_median = worst_p99 = 0.0
    for rig_name, task_name in RIGS:
        if args.only and not rig_name.startswith(args.only):
            continue
        for w, h in sizes:
            print(f"{rig_name} {w}x{h}, {task_name}", file=sys.stderr)
            every = measure(rig_name, task_name, (w, h), args.ticks, args.seed)
            ticks = camera_ticks(every)
            rows, med, p99 = summarise(ticks)
            print(f"\n### {rig_name} at {w}x{h} ({len(ticks)} camera ticks of {len(every)} ticks of "
                  f"{task_name})\n")
            print("| stage | kind | median ms | p99 ms |\n|---|---|---|---|")
            for s, m, p in rows:
                kind = "product" if s in PRODUCT or s.startswith("detect:") else "simulation"
                print(f"| {s} | {kind} | {m:.2f} | {p:.2f} |")
            print(f"| **product per tick** | | **{med:.2f}** | **{p99:.2f}** |")
            worst_median, worst_p99 = max(worst_median, med), max(worst_p99, p99)
    print(f"\nloop budget: worst product median {worst_median:.1f} ms, p99 {worst_p99:.1f} ms per tick "
          f"(frame period 33.3 ms)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
