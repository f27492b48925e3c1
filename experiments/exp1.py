"""EXP-1 experiment: repeat the dissector self-calibration at several speeds from random starts and
compare the stored joint positions with the simulation's ground truth (the paper's Table I).

    uibvs study exp1 [--runs 10] [--speeds 1 2 3 4] [--rig RIG] [--out DIR] [--bump]
                     [--set [rig.]PATH=VALUE ...] [--workers N] [--address ADDR] [--grid ...]

Run i at speed v uses seed 1000·round(10·v) + i. A study folder OUT (`experiments/study.py`):
`results.csv` (one row per run: status, reason, signed error per point and axis in mm), `table.md`
(a header naming task, rig and settings, then the mean and std of the error per point and speed,
signed per axis and as a distance), `scatter_<point>.png` (final positions on the XY/YZ/XZ planes
relative to ground truth), `trajectory.png` and `blade_velocity.png` (from the first successful
run), and each run's folder under `runs/`. The same command resumes an interrupted study; more
runs or speeds add to it. `--bump` rotates the side camera by 3° about its centre in the middle of
the blade approach (the paper's robustness claim): about its optical axis by default
(`--bump-axis roll`); at this magnification a 3° pan or tilt moves the whole view ~135 px and the
goal out of the image.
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
from uibvs_bt.rig import parse_overrides
from uibvs_bt.tree.spec import load_task

from . import REPO_ROOT as ROOT, parsed_overrides, repo_path, repo_relative
from .study import Run, Study, add_runner_options, grid_items, run_from_args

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


def calibrate_once(task_file: Path, rig_file: Path, seed: int, speed_mm_s: float, out: Path | None = None,
                   bump: bool = False, extra_rig: dict | None = None, bump_axis: str = "roll",
                   task_params: dict | None = None, run_dir: Path | None = None) -> CalibrationRun:
    """One calibration run (into `run_dir`, or a new folder under `out`), its errors vs ground truth."""
    reg = default_registry()
    counts_s = speed_mm_s * COUNTS_PER_MM
    rig_over = {"robot.params.speed_counts_s": counts_s, **(extra_rig or {})}
    rig = load_rig(rig_file, reg, rig_over)
    task = load_task(task_file, reg, rig.roles(), {"speed": counts_s, **(task_params or {})},
                     rig_params=rig.task_params)
    hook = _bump_hook("side", 3.0, "servo blade", axis=bump_axis) if bump else None
    t0 = time.perf_counter()
    result = run_task(task, rig, reg, out=out, run_dir=run_dir, seed=seed, progress=None, on_tick=hook)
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


# -- the study --------------------------------------------------------------------------------------------
def execute(settings: dict, params: dict, run_dir: Path) -> dict:
    """One run of the study (in this process or a worker): its row of results.csv."""
    task_params, extra = parse_overrides(list(settings["set"]) + grid_items(params))
    run = calibrate_once(repo_path(settings["task"]), repo_path(settings["rig"]), params["seed"], params["speed_mm_s"],
                         bump=settings["bump"], extra_rig=extra, bump_axis=settings["bump_axis"],
                         task_params=task_params, run_dir=run_dir)
    row = {"speed_mm_s": run.speed_mm_s, "seed": run.seed, "status": run.status, "reason": run.reason,
           "ticks": run.ticks, "bumped": run.bumped}
    for label in POINTS:
        for k, axis in enumerate("xyz"):
            row[f"{label}_d{axis}_mm"] = run.errors_mm[label][k] if label in run.errors_mm else None
    return row


def check(settings: dict, runs: list[Run]) -> None:
    """Load the task and rig as the first run will (an invalid one raises, located)."""
    task_params, extra = parse_overrides(list(settings["set"]) + grid_items(runs[0].params))
    reg = default_registry()
    counts_s = runs[0].params["speed_mm_s"] * COUNTS_PER_MM
    rig = load_rig(repo_path(settings["rig"]), reg, {"robot.params.speed_counts_s": counts_s, **extra})
    load_task(repo_path(settings["task"]), reg, rig.roles(), {"speed": counts_s, **task_params},
              rig_params=rig.task_params)


COLUMNS = ["speed_mm_s", "seed", "status", "reason", "ticks", "bumped",
           *(f"{p}_d{a}_mm" for p in POINTS for a in "xyz")]


def runs_from_rows(rows: list[dict]) -> list[CalibrationRun]:
    """The store's rows as `CalibrationRun`s (the tables' and plots' input)."""
    runs = []
    for r in rows:
        errors = {p: [float(r[f"{p}_d{a}_mm"]) for a in "xyz"] for p in POINTS if r.get(f"{p}_dx_mm") is not None}
        runs.append(CalibrationRun(r["seed"], float(r["speed_mm_s"]), r["status"] or "error",
                                   r["reason"] or r.get("error") or "", r.get("run_dir") or "", r["wall_s"] or 0.0,
                                   r["ticks"] or 0, errors, bool(r["bumped"])))
    return runs


def tables(rows: list[dict], settings: dict) -> str:
    sets = [s for s in settings["set"]]
    header = (f"EXP-1: task `{settings['task']}`, rig `{settings['rig']}`" + "".join(f", {s}" for s in sets)
              + (f", side camera bumped 3° ({settings['bump_axis']})" if settings["bump"] else "") + "\n\n")
    runs = runs_from_rows(rows)
    return header + table_markdown(runs, sorted({r.speed_mm_s for r in runs}))


def finish(rows: list[dict], settings: dict, out: Path) -> None:
    runs = runs_from_rows(rows)
    if runs:
        scatter_plots(runs, out)
    first_ok = next((r for r in runs if r.status == "succeeded" and r.run_dir), None)
    if first_ok and (out / first_ok.run_dir).is_dir():
        trajectory_and_velocity(out / first_ok.run_dir, out)


def describe(row: dict) -> str:
    errs = [np.sqrt(np.nansum([row[f"{p}_d{a}_mm"] ** 2 for a in "xyz"])) for p in POINTS
            if row.get(f"{p}_dx_mm") is not None]
    return (row["status"] + (f", worst point error {max(errs):.4f} mm" if errs else "")
            + (" (camera bumped)" if row["bumped"] else "")
            + ("" if row["status"] == "succeeded" else f" — {row['reason']}"))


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
    add_runner_options(ap)
    args = ap.parse_args(argv)
    if args.runs < 1:
        ap.error("--runs must be >= 1")
    parsed_overrides(ap, args.set)
    settings = {"task": repo_relative(args.task), "rig": repo_relative(args.rig), "set": list(args.set),
                "bump": bool(args.bump), "bump_axis": args.bump_axis}
    runs = [Run(f"speed{v:g}-seed{1000 * int(round(v * 10)) + i}",
                {"speed_mm_s": float(v), "seed": 1000 * int(round(v * 10)) + i})
            for v in args.speeds for i in range(args.runs)]
    study = Study("exp1", settings, runs, execute, COLUMNS, tables, describe, finish, check=check)
    return run_from_args(ap, args, study, args.out)


if __name__ == "__main__":
    sys.exit(main())
