"""Per-tick cost of the behavior-tree layer, split into its parts, on the projective stage rig.

Runs tasks/calibrate_points.yaml and times each `root.tick_once()`, with the time spent in
detectors and in the servo math (ServoLoop.tick) measured separately, plus the run recorder's
per-tick row. The tree's own overhead = tick − detection − servo math; target ≤ 1 ms so the loop
stays camera-bound (33 ms a frame).

    python benchmarks/tree_overhead.py [--repeat N]
"""
from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np

from uibvs_bt.record import RunRecorder
from uibvs_bt.registry import default_registry
from uibvs_bt.rig import build_rig, load_rig
from uibvs_bt.servo import ServoLoop
from uibvs_bt.tree.build import build_tree
from uibvs_bt.tree.context import RunContext
from uibvs_bt.tree.spec import load_task

ROOT = Path(__file__).resolve().parents[1]


class Timer:
    def __init__(self):
        self.total = 0.0

    def wrap(self, fn):
        def timed(*a, **kw):
            t0 = time.perf_counter()
            try:
                return fn(*a, **kw)
            finally:
                self.total += time.perf_counter() - t0
        return timed


def one_run(seed: int, recorder_dir: Path) -> dict[str, np.ndarray]:
    reg = default_registry()
    rig_spec = load_rig(ROOT / "rigs" / "projective_stage.yaml", reg)
    task = load_task(ROOT / "tasks" / "calibrate_points.yaml", reg, rig_spec.roles())
    rig, _ = build_rig(rig_spec, reg, seed)
    detect_t, servo_t = Timer(), Timer()
    for det in rig.detectors.values():
        det.detect = detect_t.wrap(det.detect)
    original = ServoLoop.tick
    ServoLoop.tick = servo_t.wrap(original)
    rec = RunRecorder(recorder_dir, rig.robot.coordinate_names, rig.robot.coordinate_units)
    ctx = RunContext(rig)
    root = build_tree(task, reg, ctx)
    rows = {k: [] for k in ("tick", "detect", "servo", "record")}
    try:
        for n in range(1, 5000):
            ctx.begin_tick(n)
            d0, s0 = detect_t.total, servo_t.total
            t0 = time.perf_counter()
            root.tick_once()
            t1 = time.perf_counter()
            tel = ctx.telemetry
            rec.tick(rig.clock.now(), n, root.tip().name if root.tip() else "", rig.robot.coordinates(),
                     tel.target, tel.features, tel.goal, tel.error_px, tel.condition, tel.error_deg)
            t2 = time.perf_counter()
            rows["tick"].append(t1 - t0)
            rows["detect"].append(detect_t.total - d0)
            rows["servo"].append(servo_t.total - s0)
            rows["record"].append(t2 - t1)
            if root.status.value in ("SUCCESS", "FAILURE"):
                break
            rig.clock.wait_next()
    finally:
        ServoLoop.tick = original
        rec.finish("succeeded" if root.status.value == "SUCCESS" else "failed", plots=False)
    assert root.status.value == "SUCCESS", "benchmark task failed"
    return {k: np.array(v) * 1e6 for k, v in rows.items()}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5, help="runs (seeds) to pool")
    args = ap.parse_args()
    pooled = {k: [] for k in ("tick", "detect", "servo", "record")}
    with tempfile.TemporaryDirectory() as tmp:
        for seed in range(args.repeat):
            for k, v in one_run(seed, Path(tmp) / f"run{seed}").items():
                pooled[k].append(v)
    data = {k: np.concatenate(v) for k, v in pooled.items()}
    overhead = data["tick"] - data["detect"] - data["servo"]
    print(f"ticks measured: {data['tick'].size} over {args.repeat} runs of calibrate_points")
    print(f"{'per tick (µs)':<34} {'mean':>8} {'median':>8} {'p99':>8}")
    for label, v in (("tree tick_once (all leaves)", data["tick"]),
                     ("  of which detection (projective)", data["detect"]),
                     ("  of which servo math", data["servo"]),
                     ("tree overhead (tick − both)", overhead),
                     ("run recorder row", data["record"])):
        print(f"{label:<34} {v.mean():>8.1f} {np.median(v):>8.1f} {np.percentile(v, 99):>8.1f}")
    ok = overhead.mean() <= 1000
    print(f"tree overhead per tick: {overhead.mean() / 1000:.3f} ms (target ≤ 1 ms: {'met' if ok else 'MISSED'})")


if __name__ == "__main__":
    main()
