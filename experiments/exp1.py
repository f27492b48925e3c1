"""EXP-1 experiment: repeat the dissector self-calibration at several speeds from random starts and
compare the stored joint positions with the simulation's ground truth (the paper's Table I).

    uibvs study exp1 [--runs 10] [--speeds 1 2 3 4] [--rig RIG] [--out DIR] [--bump]
                     [--set [rig.]PATH=VALUE ...]       (or python -m uibvs_experiments.exp1 ...)

Writes into OUT: `table.md` (a header naming task, rig and settings, then the mean and std of the error per point and speed, in mm, signed per
axis and as a distance), `results.yaml` (every run), `scatter_<point>.png` (final positions on the
XY/YZ/XZ planes relative to ground truth), `trajectory.png` and `blade_velocity.png` (from the
first run), and one run folder per run under `runs/`; table and results after every run. `--bump` rotates the side camera by 3°
about its centre in the middle of the blade approach (the paper's robustness claim): about its
optical axis by default (`--bump-axis roll`); at this magnification a 3° pan or tilt moves the
whole view ~135 px and the goal out of the image.
"""
from __future__ import annotations

import argparse
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

from uibvs_bt.record import load_run
from uibvs_bt.registry import default_registry
from uibvs_bt.rig import load_rig
from uibvs_bt.runner import run_task
from uibvs_bt.tree.spec import load_task

from . import REPO_ROOT as ROOT, parsed_overrides, repo_relative

DEFAULT_TASK = ROOT / "tasks" / "dissector_calibration.yaml"
DEFAULT_RIG = ROOT / "rigs" / "dissector_rendered.yaml"
POINTS = ("home", "blade", "tray")
COUNTS_PER_MM = 2000.0


@dataclass
class CalibrationRun:
    seed: int
    speed_mm_s: float
    status: str
    reason: str
    run_dir: str
    wall_s: float
    ticks: int
    errors_mm: dict = field(default_factory=dict)     # point → [dx, dy, dz] (mm, stored − truth)
    bumped: bool = False


BUMP_AXES = {"roll": (0.0, 0.0, 1.0), "pan": (0.0, 1.0, 0.0), "tilt": (1.0, 0.0, 0.0)}   # camera frame


def _bump_hook(camera: str, degrees: float, leaf_name: str, after_ticks: int = 20, axis: str = "roll"):
    """on_tick hook: rotate `camera` about its centre once (about its optical axis for `roll`),
    `after_ticks` into leaf `leaf_name`."""
    state = {"ticks": 0, "done": False}

    def hook(tick, ctx):
        if state["done"] or ctx.telemetry.leaf != leaf_name:
            return
        state["ticks"] += 1
        if state["ticks"] == after_ticks:
            ctx.rig.robot.world.cameras[camera].perturb(degrees, axis_cam=BUMP_AXES[axis])
            state["done"] = True
    hook.state = state
    return hook


def calibrate_once(task_file: Path, rig_file: Path, seed: int, speed_mm_s: float, out: Path,
                   bump: bool = False, extra_rig: dict | None = None, bump_axis: str = "roll",
                   task_params: dict | None = None) -> CalibrationRun:
    reg = default_registry()
    counts_s = speed_mm_s * COUNTS_PER_MM
    rig_over = {"robot.params.speed_counts_s": counts_s, **(extra_rig or {})}
    rig = load_rig(rig_file, reg, rig_over)
    task = load_task(task_file, reg, rig.roles(), {"speed": counts_s, **(task_params or {})},
                     rig_params=rig.task_params)
    hook = _bump_hook("side", 3.0, "servo blade", axis=bump_axis) if bump else None
    t0 = time.perf_counter()
    result = run_task(task, rig, reg, out=out, seed=seed, progress=None, on_tick=hook)
    wall = time.perf_counter() - t0
    run = CalibrationRun(seed, speed_mm_s, result.status, result.reason, str(result.run_dir), wall,
                         result.ticks, bumped=bool(hook and hook.state["done"]))
    truth = yaml.safe_load((result.run_dir / "ground_truth.yaml").read_text())["points"]
    for label in POINTS:
        if label in result.stored and label in truth:
            got, want = result.stored[label]["values"], truth[label]["values"]
            axes = [a for a in "xyz" if a in got]
            err = [(got[a] - want[a]) / COUNTS_PER_MM if a in axes else np.nan for a in "xyz"]
            run.errors_mm[label] = [float(e) for e in err]
    return run


def table_markdown(runs: list[CalibrationRun], speeds: list[float]) -> str:
    """Table I: mean ± std of the signed error per axis and of the distance, per point and speed."""
    lines = ["| point | speed (mm/s) | runs ok | dx mean | dx std | dy mean | dy std | dz mean | dz std "
             "| distance mean | distance std |", "|" + "---|" * 11]
    for label in POINTS:
        for v in speeds:
            errs = np.array([r.errors_mm[label] for r in runs
                             if r.speed_mm_s == v and r.status == "succeeded" and label in r.errors_mm])
            n_all = sum(r.speed_mm_s == v for r in runs)
            if errs.size == 0:
                lines.append(f"| {label} | {v:g} | 0/{n_all} |" + " – |" * 8)
                continue
            dist = np.sqrt(np.nansum(errs ** 2, axis=1))
            cells = []
            for k in range(3):
                col = errs[:, k]
                cells += ["–", "–"] if np.all(np.isnan(col)) else [f"{np.nanmean(col):+.4f}", f"{np.nanstd(col):.4f}"]
            lines.append(f"| {label} | {v:g} | {len(errs)}/{n_all} | " + " | ".join(cells)
                         + f" | {dist.mean():.4f} | {dist.std():.4f} |")
    return "\n".join(lines) + "\n"


def scatter_plots(runs: list[CalibrationRun], out: Path) -> list[Path]:
    import matplotlib
    matplotlib.use("Agg")
    from matplotlib.figure import Figure
    paths = []
    for label in POINTS:
        fig = Figure(figsize=(11, 3.6), dpi=100)
        planes = (("x", "y"), ("y", "z"), ("x", "z"))
        for i, (a, b) in enumerate(planes):
            ax = fig.add_subplot(1, 3, i + 1)
            for v in sorted({r.speed_mm_s for r in runs}):
                e = np.array([r.errors_mm[label] for r in runs if r.speed_mm_s == v and label in r.errors_mm
                              and r.status == "succeeded"])
                if e.size:
                    ia, ib = "xyz".index(a), "xyz".index(b)
                    ax.scatter(e[:, ia], np.nan_to_num(e[:, ib]), s=14, label=f"{v:g} mm/s")
            ax.scatter([0], [0], marker="+", s=120, color="black", label="ground truth")
            ax.set_xlabel(f"{a} error [mm]")
            ax.set_ylabel(f"{b} error [mm]")
            ax.set_title(f"{a}{b} plane")
            ax.grid(True, alpha=0.3)
            ax.set_aspect("equal", adjustable="datalim")
        fig.axes[0].legend(fontsize=7)
        fig.suptitle(f"EXP-1 final positions at {label} relative to ground truth")
        fig.tight_layout()
        path = out / f"scatter_{label}.png"
        fig.savefig(path)
        paths.append(path)
    return paths


def trajectory_and_velocity(run_dir: Path, out: Path) -> list[Path]:
    import matplotlib
    matplotlib.use("Agg")
    from matplotlib.figure import Figure
    data = load_run(run_dir)
    t = data.ticks["time_s"]
    r = np.column_stack([data.ticks[c] for c in data.coordinate_columns[:3]]) / COUNTS_PER_MM
    fig = Figure(figsize=(11, 3.6), dpi=100)
    for i, (a, b) in enumerate(((0, 1), (1, 2), (0, 2))):
        ax = fig.add_subplot(1, 3, i + 1)
        ax.plot(r[:, a], r[:, b], lw=1)
        ax.set_xlabel(f"{'xyz'[a]} [mm]")
        ax.set_ylabel(f"{'xyz'[b]} [mm]")
        ax.grid(True, alpha=0.3)
    fig.suptitle("robot trajectory during a full calibration")
    fig.tight_layout()
    p1 = out / "trajectory.png"
    fig.savefig(p1)
    leaves = np.array(data.ticks["leaf"])
    sel = leaves == "servo blade"
    fig = Figure(figsize=(11, 3.2), dpi=100)
    if sel.any():
        tt = t[sel]
        v = np.gradient(r[sel], tt, axis=0)
        for k in range(3):
            ax = fig.add_subplot(1, 3, k + 1)
            ax.plot(tt - tt[0], v[:, k], lw=1)
            ax.set_xlabel("time [s]")
            ax.set_ylabel(f"v{'xyz'[k]} [mm/s]")
            ax.grid(True, alpha=0.3)
    fig.suptitle("velocity per axis while servoing to the blade centre")
    fig.tight_layout()
    p2 = out / "blade_velocity.png"
    fig.savefig(p2)
    return [p1, p2]


def main(argv: list[str] | None = None) -> int:
    """EXP-1: dissector self-calibration at several speeds vs ground truth (Table I)."""
    ap = argparse.ArgumentParser(prog="uibvs study exp1", description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=10, help="runs per speed")
    ap.add_argument("--speeds", type=float, nargs="+", default=[1, 2, 3, 4], help="mm/s")
    ap.add_argument("--task", type=Path, default=DEFAULT_TASK)
    ap.add_argument("--rig", type=Path, default=DEFAULT_RIG)
    ap.add_argument("--out", type=Path, default=Path("results/exp1"))
    ap.add_argument("--bump", action="store_true", help="rotate the side camera 3° during the blade approach")
    ap.add_argument("--bump-axis", choices=sorted(BUMP_AXES), default="roll",
                    help="camera axis of the bump: roll (optical axis, default), pan or tilt; at the "
                         "scene's magnification a 3° pan or tilt moves the image ~135 px, out of view")
    ap.add_argument("--set", action="append", default=[], metavar="[rig.]PATH=VALUE",
                    help="task parameter (e.g. tolerance_px=0.5) or rig value "
                         "(e.g. rig.robot.params.image_size=[640,480])")
    args = ap.parse_args(argv)
    task_params, extra = parsed_overrides(ap, args.set)
    args.out.mkdir(parents=True, exist_ok=True)
    header = (f"EXP-1: task `{repo_relative(args.task)}`, rig `{repo_relative(args.rig)}`"
              + "".join(f", {k}={v}" for k, v in {**task_params, **{f"rig.{k}": v for k, v in extra.items()}}.items())
              + (f", side camera bumped 3° ({args.bump_axis})" if args.bump else "") + "\n\n")
    runs: list[CalibrationRun] = []
    for v in args.speeds:
        for i in range(args.runs):
            seed = 1000 * int(round(v * 10)) + i
            run = calibrate_once(args.task, args.rig, seed, v, args.out / "runs", args.bump, extra, args.bump_axis,
                                 task_params)
            runs.append(run)
            worst = max((np.sqrt(np.nansum(np.square(e))) for e in run.errors_mm.values()), default=np.nan)
            print(f"speed {v:g} mm/s run {i + 1}/{args.runs}: {run.status} in {run.wall_s:.1f} s wall, "
                  f"worst point error {worst:.4f} mm" + (" (camera bumped)" if run.bumped else "")
                  + ("" if run.status == "succeeded" else f" — {run.reason}"), file=sys.stderr)
            # after every run, so an interrupted study keeps what it measured
            table = header + table_markdown(runs, args.speeds)
            (args.out / "table.md").write_text(table)
            (args.out / "results.yaml").write_text(yaml.safe_dump([r.__dict__ for r in runs], sort_keys=False))
    scatter_plots(runs, args.out)
    first_ok = next((r for r in runs if r.status == "succeeded"), None)
    if first_ok:
        trajectory_and_velocity(Path(first_ok.run_dir), args.out)
    print(table)
    ok = sum(r.status == "succeeded" for r in runs)
    print(f"{ok}/{len(runs)} runs succeeded; mean wall time per run "
          f"{np.mean([r.wall_s for r in runs]):.1f} s; results in {args.out}")
    return 0 if ok == len(runs) else 1


if __name__ == "__main__":
    sys.exit(main())
