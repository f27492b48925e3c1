"""EXP-2 experiment: drive the three screws of the UR10 cell from random starts at several camera
angles and compare the aligned screwdriver poses with the simulation's ground truth (the paper's
Table II), for the signed orientation feature, the paper's energy, or both.

    uibvs study exp2 [--runs 10] [--angles 30 60 90 120 150] [--rig RIG]
                     [--form signed|energy|both] [--image-size W H] [--out DIR] [--quick]
                     [--set KEY=VALUE ...] [--workers N] [--address ADDR] [--grid ...] [--replot]

Rig: `--rig`, by default the task's own (`rigs/screwcell_rendered.yaml`: rendered cell,
image-processing detectors, 640×480, about 7 minutes a run on one core, nearly all of it
rendering). `rigs/screwcell_rendered_truth.yaml` is the same cell with detectors that report the
ground-truth projections of the same points. Any rig with the roles of `tasks/screwdriving.yaml`
and a `camera_angle_deg`/`image_size` robot parameter works, e.g. `rigs/projective_ur10.yaml` (no
images, ~10 s a run). Detectors that report ground truth never look at the images, so `--set
rig.cameras.overhead.plugin=projective --set rig.cameras.side.plugin=projective` runs the
rendered cell without rendering: the same numbers, about 8× less CPU time.

The screw detectors of the image rig are told which screw is which by a rough image position per
camera (`near`); at each camera angle the experiment gives them the scene's (the operator pointing
at each screw once, `screw_image_positions`), so no rig edit is needed per angle.

Errors, per screw, at the aligned pose stored before driving (`store_joints` label screwN):
position = |tool tip − screw head| (mm), angle = ∠(tool axis, screw axis) (deg); a screw counts as
driven when the world says it went home. Also per screw: the axis error after the first (far)
alignment, where the stand-off is (distance from the screw axis) and how far the approach path
leaves the axis. Runs are paired: run i uses seed `--seed` + i at every angle and with both
forms.

A study folder OUT (`experiments/study.py`): `results.csv` (one row per run: status, screws
driven, per-screw position/angle errors, and every per-screw figure as JSON in `screws`),
`table.md` (Table II: error mean/std per angle, screws driven, failures with their reasons,
signed-vs-energy comparison), `trajectory.png` (tip path projections of the first successful run,
by phase), `approach.png` (the stand-off → head approach of each screw), `scatter.png` (final tip
positions relative to each head, per angle) and each run's folder under `runs/` (plus
`final_state.yaml`: the world's ground truth after the run — screw depths, driven home or not).
The same command resumes an interrupted study; other seeds or angles on the same OUT add runs to
it (`--replot` remakes the table and plots from results.csv). The wall and CPU time per run are
printed at the end, not tabled (they depend on the machine and its load).
`--quick` is a smoke run: 1 run at 90°.
"""
from __future__ import annotations

import argparse
import sys
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
import yaml

from uibvs_bt.record import load_run
from uibvs_bt.registry import default_registry
from uibvs_bt.rig import load_rig
from uibvs_bt.runner import run_task
from uibvs_bt.tree.spec import load_task, task_rig_file
from uibvs_sim.models.ur10 import axis_from_angles

from uibvs_bt.rig import parse_overrides

from . import REPO_ROOT as ROOT, parsed_overrides, repo_path, repo_relative
from .study import Run, Study, add_runner_options, grid_items, run_from_args

DEFAULT_TASK = ROOT / "tasks" / "screwdriving.yaml"
IMAGE_RIG = ROOT / "rigs" / "screwcell_rendered.yaml"
TRUTH_RIG = ROOT / "rigs" / "screwcell_rendered_truth.yaml"
SCREWS = ("screw1", "screw2", "screw3")
ANGLES = (30.0, 60.0, 90.0, 120.0, 150.0)
FORMS = ("signed", "energy")
# Phases of the task by leaf-name prefix (tasks/screwdriving.yaml names its leaves "<phase> <screw> ...").
PHASES = ("align", "locate", "back off", "approach", "turn", "retract")


def screw_hints(rig_file: Path, angle_deg: float) -> dict[str, list]:
    """Rig overrides giving every screw detector with a `near` parameter the scene's image
    positions of its screw at this camera angle (detector names start with the screw's name)."""
    from uibvs_sim.worlds.screwcell import screw_image_positions
    doc = yaml.safe_load(Path(rig_file).read_text()) or {}
    detectors = doc.get("detectors") or {}
    wanted = {name: b for name, b in detectors.items()
              if isinstance(b, dict) and "near" in (b.get("params") or {})}
    if not wanted:
        return {}
    scene = ((doc.get("robot") or {}).get("params") or {}).get("scene")
    where = screw_image_positions(scene, angle_deg)
    return {f"detectors.{name}.params.near": where[name.split("_")[0]] for name in wanted
            if name.split("_")[0] in where}


@dataclass
class ScrewResult:
    aligned: bool = False                 # the aligned pose was stored
    position_mm: float = float("nan")     # |tip − head| at the aligned pose
    angle_deg: float = float("nan")       # ∠(tool axis, screw axis) at the aligned pose
    error_xyz_mm: list = field(default_factory=lambda: [float("nan")] * 3)   # tip − head
    far_angle_deg: float = float("nan")   # axis error after the first (far) alignment
    standoff_off_axis_mm: float = float("nan")   # stand-off tip's distance from the screw axis line
    standoff_height_mm: float = float("nan")     # ... and how far up the axis from the head
    approach_off_axis_mm: float = float("nan")   # farthest the tip left the axis line while approaching
    approach_last5_off_axis_mm: float = float("nan")   # ... within the last 5 mm above the head
    driven: bool = False                  # driven home (world's ground truth at the end)
    depth_mm: float = 0.0
    ticks: dict = field(default_factory=dict)    # phase → ticks (orientation: "align far", "align near")


@dataclass
class ScrewdrivingRun:
    seed: int
    angle_deg: float
    form: str
    status: str
    reason: str
    run_dir: str
    wall_s: float
    cpu_s: float                                 # process CPU time (the machine may be shared)
    ticks: int
    sim_time_s: float
    image_size: list
    screws: dict = field(default_factory=dict)   # screw → ScrewResult

    @property
    def driven(self) -> int:
        return sum(s.driven for s in self.screws.values())


def _axis_error_deg(alpha_deg: float, beta_deg: float, screw_axis) -> float:
    """Angle between the tool axis at (alpha, beta) and the direction into the screw (−axis)."""
    a = axis_from_angles(alpha_deg, beta_deg)
    return float(np.degrees(np.arccos(np.clip(-a @ np.asarray(screw_axis, dtype=float), -1.0, 1.0))))


def _leaf_ticks(leaves: list[str], screw: str) -> dict[str, int]:
    """Ticks spent in each phase of one screw (from ticks.csv's leaf column)."""
    out: dict[str, int] = {}
    for leaf in leaves:
        words = leaf.split(" ")
        if screw not in words:
            continue
        key = leaf.split(f" {screw}")[0]
        if key == "align":
            key = f"align {words[-1]}"            # align far / align near
        out[key] = out.get(key, 0) + 1
    return out


def evaluate_run(run_dir: Path, final_truth: dict | None) -> dict[str, ScrewResult]:
    """Per-screw errors of a run folder against its ground truth (start) and final world state."""
    data = load_run(run_dir)
    truth = (data.ground_truth or {}).get("screws", {})
    stored = (data.result or {}).get("stored", {}) or {}
    leaves = list(data.ticks.get("leaf", []))
    alpha, beta = data.ticks.get("alpha_deg"), data.ticks.get("beta_deg")
    out = {}
    for screw in SCREWS:
        if screw not in truth:
            continue
        t = truth[screw]
        res = ScrewResult(ticks=_leaf_ticks(leaves, screw))
        far = [i for i, leaf in enumerate(leaves) if leaf == f"align {screw} far"]
        if far and alpha is not None:
            res.far_angle_deg = _axis_error_deg(alpha[far[-1]], beta[far[-1]], t["axis"])
        if "x_mm" in data.ticks:
            tips = np.column_stack([data.ticks[c] for c in ("x_mm", "y_mm", "z_mm")])
            u = np.asarray(t["axis"], dtype=float)
            v = tips - np.array(t.get("start_head_mm", t["head_mm"]))
            height = v @ u
            off = np.linalg.norm(v - np.outer(height, u), axis=1)
            back = [i for i, leaf in enumerate(leaves) if leaf == f"back off {screw}"]
            if back:
                res.standoff_height_mm, res.standoff_off_axis_mm = float(height[back[-1]]), float(off[back[-1]])
            near = np.array([leaf == f"approach {screw}" for leaf in leaves])
            if near.any():
                res.approach_off_axis_mm = float(off[near].max())
                last = near & (height < 5.0)
                if last.any():
                    res.approach_last5_off_axis_mm = float(off[last].max())
        if screw in stored:
            v = stored[screw]["values"]
            # Before this screw is driven its head is where the run started (truth at the start).
            err = np.array([v[k] for k in "xyz"]) - np.array(t.get("start_head_mm", t["head_mm"]))
            res.aligned = True
            res.error_xyz_mm = [float(e) for e in err]
            res.position_mm = float(np.linalg.norm(err))
            res.angle_deg = _axis_error_deg(v["alpha"], v["beta"], t["axis"])
        if final_truth is not None:
            s = final_truth.get("screws", {}).get(screw, {})
            res.driven = bool(s.get("driven_home", False))
            res.depth_mm = float(s.get("depth_mm", 0.0))
        out[screw] = res
    return out


def drive_once(task_file: Path, rig_file: Path, seed: int, angle_deg: float, form: str, out: Path | None = None,
               image_size=None, task_params: dict | None = None, extra_rig: dict | None = None,
               max_ticks: int | None = None, run_dir: Path | None = None) -> ScrewdrivingRun:
    """One full screwdriving run through the runner (at the rig's image size unless `image_size`);
    errors from its run folder."""
    reg = default_registry()
    over = {"robot.params.camera_angle_deg": float(angle_deg), **screw_hints(rig_file, angle_deg)}
    if image_size is not None:
        over["robot.params.image_size"] = [int(image_size[0]), int(image_size[1])]
    over.update(extra_rig or {})
    rig = load_rig(rig_file, reg, over)
    size = getattr(rig.robot.params, "image_size", None)
    task = load_task(task_file, reg, rig.roles(), {"form": form, **(task_params or {})},
                     rig_params=rig.task_params)
    seen = {}

    def grab(tick, ctx):
        seen.setdefault("world", ctx.rig.robot.world)

    t0, c0 = time.perf_counter(), time.process_time()
    result = run_task(task, rig, reg, out=out, run_dir=run_dir, seed=seed, progress=None, on_tick=grab,
                      max_ticks=max_ticks)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    world = seen.get("world")
    final = world.ground_truth() if world is not None else None
    if final is not None:
        (result.run_dir / "final_state.yaml").write_text(yaml.safe_dump(_plain_data(final), sort_keys=False))
    if world is not None and callable(getattr(world, "close", None)):
        world.close()                         # release the renderer now, not at garbage collection
    run = ScrewdrivingRun(seed, float(angle_deg), form, result.status, result.reason, str(result.run_dir), wall,
                          cpu, result.ticks, result.sim_time_s, [int(v) for v in size] if size else None)
    run.screws = evaluate_run(result.run_dir, final)
    return run


def _plain_data(obj):
    """numpy scalars/arrays and tuples as plain YAML data."""
    if isinstance(obj, dict):
        return {str(k): _plain_data(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_plain_data(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    if isinstance(obj, np.generic):
        return obj.item()
    return obj


# -- tables -------------------------------------------------------------------------------------------
def _stats(values) -> tuple[str, str]:
    v = np.asarray([x for x in values if np.isfinite(x)], dtype=float)
    if v.size == 0:
        return "–", "–"
    return f"{v.mean():.4f}", f"{v.std():.4f}"


def _sel(runs, angle=None, form=None):
    return [r for r in runs if (angle is None or r.angle_deg == angle) and (form is None or r.form == form)]


def table_markdown(runs: list[ScrewdrivingRun], angles, forms) -> str:
    """Table II (per form): error mean/std per angle over every aligned screw; then per screw,
    screws driven, failures and the forms side by side."""
    lines = []
    for form in forms:
        lines += _form_errors(runs, angles, form) + _form_per_screw(runs, angles, form)
        per_run = [f"{a:g}°: " + ", ".join(f"{r.driven}/3" for r in _sel(runs, a, form)) for a in angles]
        lines += [f"Screws driven per run (`{form}`): " + "; ".join(per_run), ""]
    lines += _failures(runs) + _forms_side_by_side(runs, angles, forms)
    return "\n".join(lines) + "\n"


def _form_errors(runs, angles, form) -> list[str]:
    """Error mean/std per angle over every aligned screw, and screws driven / runs ok."""
    lines = [f"**Form `{form}`**: errors at the aligned pose, before driving (all aligned screws of all runs)",
             "", "| | " + " | ".join(f"{a:g}° mean | {a:g}° std" for a in angles) + " |",
             "|---|" + "---|---|" * len(angles)]
    for label, attr in (("position (mm)", "position_mm"), ("angle (deg)", "angle_deg")):
        cells = []
        for a in angles:
            vals = [getattr(s, attr) for r in _sel(runs, a, form) for s in r.screws.values() if s.aligned]
            cells += list(_stats(vals))
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    cells = []
    for a in angles:
        rs = _sel(runs, a, form)
        cells += [f"{sum(r.driven for r in rs)}/{3 * len(rs)} driven",
                  f"{sum(r.status == 'succeeded' for r in rs)}/{len(rs)} runs ok"]
    return lines + ["| screws | " + " | ".join(cells) + " |", ""]


def _form_per_screw(runs, angles, form) -> list[str]:
    """Per screw and angle: position / angle mean ± std over aligned runs, and screws driven."""
    lines = [f"Per screw (`{form}`): position mm / angle deg, mean ± std; screws driven", "",
             "| screw | " + " | ".join(f"{a:g}°" for a in angles) + " |", "|---|" + "---|" * len(angles)]
    for screw in SCREWS:
        cells = []
        for a in angles:
            ss = [r.screws[screw] for r in _sel(runs, a, form) if screw in r.screws]
            ok = [s for s in ss if s.aligned]
            if not ok:
                cells.append(f"– ({sum(s.driven for s in ss)}/{len(ss)})")
                continue
            p = np.array([s.position_mm for s in ok])
            g = np.array([s.angle_deg for s in ok])
            cells.append(f"{p.mean():.3f} ± {p.std():.3f} / {g.mean():.3f} ± {g.std():.3f} "
                         f"({sum(s.driven for s in ss)}/{len(ss)})")
        lines.append(f"| {screw} | " + " | ".join(cells) + " |")
    return lines + [""]


def _failures(runs) -> list[str]:
    failed = [r for r in runs if r.status != "succeeded"]
    lines = ["Failures:" if failed else "Failures: none", ""]
    if failed:
        lines += ["| angle | form | seed | screws driven | reason |", "|---|---|---|---|---|"]
        for r in failed:
            reason = r.reason.replace("|", "/").replace("\n", " ")
            lines.append(f"| {r.angle_deg:g}° | {r.form} | {r.seed} | {r.driven}/3 | {reason} |")
        lines.append("")
    return lines


def _mean_cell(vals, fmt="{:.4f}") -> str:
    v = np.asarray([x for x in vals if np.isfinite(x)], dtype=float)
    return fmt.format(v.mean()) if v.size else "–"


def _forms_side_by_side(runs, angles, forms) -> list[str]:
    """The signed and energy orientation features compared per angle."""
    lines = ["Orientation feature: signed vs the paper's energy (mean over aligned screws; ticks include "
             "the Jacobian probe; far = first alignment, near = with the tip on the head; stand-off = where the "
             "tip backed off to, its distance from the screw axis; approach = farthest the tip left the axis on the "
             "way from the stand-off to the head, overall / within 5 mm of the head)", "",
             "| angle | form | runs ok | position mm | angle deg | angle after far pass deg | ticks align far "
             "| ticks align near | stand-off off axis mm | approach off axis mm | ticks per run |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    mean = _mean_cell
    for a in angles:
        for form in forms:
            rs = _sel(runs, a, form)
            ss = [s for r in rs for s in r.screws.values()]
            ok = [s for s in ss if s.aligned]
            lines.append(f"| {a:g}° | {form} | {sum(r.status == 'succeeded' for r in rs)}/{len(rs)} "
                         f"| {mean([s.position_mm for s in ok])} | {mean([s.angle_deg for s in ok])} "
                         f"| {mean([s.far_angle_deg for s in ss])} "
                         f"| {mean([s.ticks.get('align far', np.nan) for s in ss], '{:.0f}')} "
                         f"| {mean([s.ticks.get('align near', np.nan) for s in ok], '{:.0f}')} "
                         f"| {mean([s.standoff_off_axis_mm for s in ss], '{:.3f}')} "
                         f"| {mean([s.approach_off_axis_mm for s in ss], '{:.2f}')} / "
                         f"{mean([s.approach_last5_off_axis_mm for s in ss], '{:.2f}')} "
                         f"| {mean([r.ticks for r in rs], '{:.0f}')} |")
    return lines


def _timing(runs) -> str:
    walls, cpus = [r.wall_s for r in runs], [r.cpu_s for r in runs]
    sizes = sorted({tuple(r.image_size) for r in runs if r.image_size})
    return (f"{len(runs)} runs" + (" at " + ", ".join(f"{w}×{h}" for w, h in sizes) if sizes else "")
            + f"; per run: wall time {np.mean(walls):.1f} s mean ({np.min(walls):.1f}–{np.max(walls):.1f} s), "
            f"CPU time {np.mean(cpus):.1f} s mean ({np.min(cpus):.1f}–{np.max(cpus):.1f} s).")


# -- plots --------------------------------------------------------------------------------------------
def _phase(leaf: str) -> str | None:
    return next((p for p in PHASES if leaf.startswith(p + " ")), None)


def _planes_figure(path: Path, title: str, label: str, draw, markerscale: float = 1.0) -> Path:
    """One figure of the XY, YZ and XZ planes: `draw(ax, a, b)` fills each, `label` names the
    axes ("{} [mm]" gets x, y or z)."""
    import matplotlib
    matplotlib.use("Agg")
    from matplotlib.figure import Figure
    fig = Figure(figsize=(12, 4), dpi=100)
    for k, (a, b) in enumerate(((0, 1), (1, 2), (0, 2))):
        ax = fig.add_subplot(1, 3, k + 1)
        draw(ax, a, b)
        ax.set_xlabel(label.format("xyz"[a]))
        ax.set_ylabel(label.format("xyz"[b]))
        ax.grid(True, alpha=0.3)
        ax.set_aspect("equal", adjustable="datalim")
    fig.axes[0].legend(fontsize=7, markerscale=markerscale)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path)
    return path


def trajectory_plots(run_dir: Path, out: Path) -> list[Path]:
    """Tip path of one run on the XY/YZ/XZ planes coloured by phase (trajectory.png), and the
    stand-off → head approach of each screw relative to its head (approach.png)."""
    data = load_run(run_dir)
    leaves = list(data.ticks["leaf"])
    p = np.column_stack([data.ticks[c] for c in ("x_mm", "y_mm", "z_mm")])
    truth = (data.ground_truth or {}).get("screws", {})
    colours = dict(zip(PHASES, ("tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:gray")))
    phases = np.array([_phase(x) or "" for x in leaves])

    def path(ax, a, b):
        ax.plot(p[:, a], p[:, b], lw=0.6, color="lightgray", zorder=1)
        for ph in PHASES:
            sel = phases == ph
            if sel.any():
                ax.scatter(p[sel, a], p[sel, b], s=2, color=colours[ph], label=ph, zorder=2)
        for name, t in truth.items():
            h = t.get("start_head_mm", t["head_mm"])
            ax.scatter([h[a]], [h[b]], marker="x", s=50, color="black", zorder=3)
            ax.annotate(name, (h[a], h[b]), fontsize=7, xytext=(3, 3), textcoords="offset points")

    def approach(ax, a, b):
        for name, t in truth.items():
            sel = np.array([leaf == f"approach {name}" for leaf in leaves])
            if not sel.any():
                continue
            q = p[sel] - np.array(t.get("start_head_mm", t["head_mm"]))
            ax.plot(q[:, a], q[:, b], lw=1, marker=".", ms=3, label=name)
        ax.scatter([0], [0], marker="+", s=120, color="black", label="screw head")

    return [_planes_figure(out / "trajectory.png", "EXP-2 tool tip path (one run, three screws)", "{} [mm]",
                           path, markerscale=4),
            _planes_figure(out / "approach.png", "EXP-2 approach along the screw axis: stand-off → head "
                           "(position servo)", "{} − head [mm]", approach)]


def scatter_plot(runs: list[ScrewdrivingRun], out: Path) -> Path:
    """Final tip positions relative to each screw head, per camera angle, on the XY/YZ/XZ planes."""
    angles = sorted({r.angle_deg for r in runs})

    def errors(ax, a, b):
        for ang in angles:
            e = np.array([s.error_xyz_mm for r in runs if r.angle_deg == ang for s in r.screws.values()
                          if s.aligned])
            if e.size:
                ax.scatter(e[:, a], e[:, b], s=12, label=f"{ang:g}°")
        ax.scatter([0], [0], marker="+", s=120, color="black", label="head")

    return _planes_figure(out / "scatter.png", "EXP-2 aligned tip positions relative to the screw heads (all "
                          "screws, per camera angle)", "{} error [mm]", errors)


# -- the study --------------------------------------------------------------------------------------------
COLUMNS = ["angle_deg", "form", "seed", "status", "reason", "ticks", "sim_time_s", "image_size", "screws_driven",
           *(f"{n}_{k}" for n in SCREWS for k in ("position_mm", "angle_deg", "driven")), "screws"]


def _overrides(settings: dict, params: dict) -> tuple[dict, dict]:
    return parse_overrides(list(settings["set"]) + grid_items(params))


def execute(settings: dict, params: dict, run_dir: Path) -> dict:
    """One run of the study (in this process or a worker): its row of results.csv."""
    task_params, extra = _overrides(settings, params)
    run = drive_once(repo_path(settings["task"]), repo_path(settings["rig"]), params["seed"], params["angle_deg"],
                     params["form"], image_size=settings["image_size"], task_params=task_params, extra_rig=extra,
                     run_dir=run_dir)
    row = {"status": run.status, "reason": run.reason, "ticks": run.ticks, "sim_time_s": run.sim_time_s,
           "image_size": run.image_size, "screws_driven": run.driven,
           "screws": {n: asdict(s) for n, s in run.screws.items()}}
    for n, sc in run.screws.items():
        row.update({f"{n}_position_mm": sc.position_mm if sc.aligned else None,
                    f"{n}_angle_deg": sc.angle_deg if sc.aligned else None, f"{n}_driven": sc.driven})
    return _plain_data(row)


def check(settings: dict, runs: list[Run]) -> None:
    """Load the rig and task as the first run will (an invalid one raises, located)."""
    task_params, extra = _overrides(settings, runs[0].params)
    reg = default_registry()
    rig_file = repo_path(settings["rig"])
    rig = load_rig(rig_file, reg, {"robot.params.camera_angle_deg": float(runs[0].params["angle_deg"]),
                                   **screw_hints(rig_file, runs[0].params["angle_deg"]), **extra})
    load_task(repo_path(settings["task"]), reg, rig.roles(), {"form": runs[0].params["form"], **task_params},
              rig_params=rig.task_params)


def runs_from_rows(rows: list[dict]) -> list[ScrewdrivingRun]:
    """The store's rows as `ScrewdrivingRun`s (the tables' and plots' input)."""
    return [ScrewdrivingRun(r["seed"], float(r["angle_deg"]), r["form"], r["status"] or "error",
                            r["reason"] or r.get("error") or "", r.get("run_dir") or "", r["wall_s"] or 0.0,
                            r["cpu_s"] or 0.0, r["ticks"] or 0, r["sim_time_s"] or 0.0, r["image_size"],
                            {n: ScrewResult(**d) for n, d in (r["screws"] or {}).items()}) for r in rows]


def tables(rows: list[dict], settings: dict) -> str:
    runs = runs_from_rows(rows)
    angles = sorted({r.angle_deg for r in runs})
    forms = [f for f in FORMS if any(r.form == f for r in runs)]
    sets = "; with " + ", ".join(f"`{x}`" for x in settings["set"]) if settings["set"] else ""
    size = f" at {settings['image_size'][0]}×{settings['image_size'][1]}" if settings["image_size"] else ""
    header = (f"EXP-2 screwdriving, rig `{settings['rig']}` ({settings['rig_choice']}), task "
              f"`{settings['task']}`{size}{sets}.\n"
              "Error = stored aligned pose − ground truth (tip vs head in mm, tool axis vs screw axis in deg).\n\n")
    return header + table_markdown(runs, angles, forms)


def finish(rows: list[dict], settings: dict, out: Path) -> None:
    runs = runs_from_rows(rows)
    if runs:
        scatter_plot(runs, out)
    first_ok = next((r for r in runs if r.status == "succeeded" and r.run_dir and (out / r.run_dir).is_dir()), None)
    if first_ok:
        trajectory_plots(out / first_ok.run_dir, out)


def describe(row: dict) -> str:
    errs = [f"{n} {row[f'{n}_position_mm']:.3f} mm {row[f'{n}_angle_deg']:.3f}°" for n in SCREWS
            if row.get(f"{n}_position_mm") is not None]
    return (f"{row['status']}, {row['ticks']} ticks, {row['screws_driven']}/3 driven" + ("; " if errs else "")
            + "; ".join(errs) + (f" — {row['reason']}" if row["reason"] else ""))


def summary(rows: list[dict]) -> str:
    runs = [r for r in runs_from_rows(rows)]
    ok = sum(r.status == "succeeded" for r in runs)
    return (f"{ok}/{len(runs)} runs succeeded; {sum(r.driven for r in runs)}/{3 * len(runs)} screws driven; "
            + (_timing(runs) if runs else ""))


def main(argv: list[str] | None = None) -> int:
    """EXP-2: UR10 screwdriving at several camera angles vs ground truth (Table II)."""
    ap = argparse.ArgumentParser(prog="uibvs study exp2", description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=10, help="runs per angle (and form)")
    ap.add_argument("--angles", type=float, nargs="+", default=list(ANGLES), help="camera angles (deg)")
    ap.add_argument("--rig", type=Path, default=None,
                    help="rig file (default: the task's `rig:`)")
    ap.add_argument("--task", type=Path, default=DEFAULT_TASK)
    ap.add_argument("--form", choices=("signed", "energy", "both"), default="both",
                    help="orientation feature form (both: every run with each)")
    ap.add_argument("--image-size", type=int, nargs=2, default=None, metavar=("W", "H"),
                    help="camera image size (default: the rig's)")
    ap.add_argument("--seed", type=int, default=0, help="seed of the first run; run i uses seed + i")
    ap.add_argument("--out", type=Path, default=Path("results/exp2"))
    ap.add_argument("--quick", action="store_true", help="smoke run: 1 run at 90°")
    ap.add_argument("--set", action="append", default=[], metavar="[rig.]PATH=VALUE",
                    help="task parameter (e.g. tolerance_px=0.1) or rig value (rig.robot.params.noise_std=2)")
    add_runner_options(ap)
    args = ap.parse_args(argv)
    if args.quick:
        args.runs, args.angles = 1, [90.0]
    if args.runs < 1:
        ap.error("--runs must be >= 1")
    parsed_overrides(ap, args.set)
    rig, why = (args.rig, "given with --rig") if args.rig else (task_rig_file(args.task), "the task's rig")
    if rig is None:
        ap.error(f"{args.task} names no rig: pass --rig")
    forms = list(FORMS) if args.form == "both" else [args.form]
    settings = {"task": repo_relative(args.task), "rig": repo_relative(rig), "rig_choice": why, "set": list(args.set),
                "image_size": list(args.image_size) if args.image_size else None}
    runs = [Run(f"angle{a:g}-{form}-seed{args.seed + i}", {"angle_deg": float(a), "form": form, "seed": args.seed + i})
            for a in args.angles for i in range(args.runs) for form in forms]
    study = Study("exp2", settings, runs, execute, COLUMNS, tables, describe, finish, summary=summary, check=check)
    return run_from_args(ap, args, study, args.out)


if __name__ == "__main__":
    sys.exit(main())
