"""Wall time of one full rendered EXP-1 calibration (tasks/dissector_calibration.yaml) at each
image size, with the simulated time it covers, how it splits into ticks and each point's error.
The task's pixel distances scale with the image: `shadow_stop_px` is 8 px per 240 px of height.

    python benchmarks/exp1_wall_time.py [--rig RIG] [--sizes 320x240 640x480] [--seed N]
"""
from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import yaml

from uibvs_experiments.exp1 import DEFAULT_RIG, DEFAULT_TASK, calibrate_once


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rig", type=Path, default=DEFAULT_RIG)
    ap.add_argument("--sizes", nargs="+", default=["320x240", "640x480"])
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--speed", type=float, default=2.0, help="mm/s")
    args = ap.parse_args()
    print(f"{'size':>9} {'status':>10} {'wall_s':>8} {'sim_s':>7} {'ticks':>6} {'ms/tick':>8}  3-D error per point (mm)")
    with tempfile.TemporaryDirectory() as tmp:
        for size in args.sizes:
            w, h = (int(v) for v in size.split("x"))
            run = calibrate_once(DEFAULT_TASK, args.rig, args.seed, args.speed, Path(tmp),
                                 extra_rig={"robot.params.image_size": [w, h]},
                                 task_params={"shadow_stop_px": 8.0 * h / 240.0})
            errs = ", ".join(f"{name} {sum(e * e for e in err if e == e) ** 0.5:.4f}"
                             for name, err in run.errors_mm.items())
            sim_s = yaml.safe_load((Path(run.run_dir) / "result.yaml").read_text())["summary"]["sim_time_s"]
            print(f"{size:>9} {run.status:>10} {run.wall_s:>8.1f} {sim_s:>7.1f} {run.ticks:>6} "
                  f"{1000 * run.wall_s / run.ticks:>8.1f}  {errs}" + (f"  ({run.reason})" if run.reason else ""))


if __name__ == "__main__":
    main()
