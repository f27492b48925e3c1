"""Robustness study (issue #15): the default task of a rendered scene on N generated installations
of that scene (`uibvs_sim.variants`: cameras, light, objects moved; unsolvable draws rejected), one
run each, against each variant's ground truth.

    uibvs study variants --scene dissector|screwcell [--n 5] [--seed 0] [--rig RIG] [--out DIR]
                         [--size W H] [--max-ticks N] [--set [rig.]PATH=VALUE ...]
                         [--workers N] [--address ADDR] [--grid ...]

Task: `tasks/dissector_calibration.yaml` or `tasks/screwdriving.yaml`. Rig: `--rig`, by default
the scene's OpenCV rendered rig (`rigs/dissector_rendered.yaml`, `rigs/screwcell_rendered.yaml`);
the learned rigs (`rigs/*_learned.yaml`) and the ground-truth ones (`rigs/*_rendered_truth.yaml`)
work the same way. Each run gets its variant's scene file (`robot.params.scene`) and the variant's
seed (which places the tool's start, as the generator checked it). The variants are drawn before
anything runs, so too many rejected draws stop the study at once.

The screw cell's detectors are told which screw is which by a rough image position per camera
(`near`). With the cameras and screws moved, these are recomputed from the variant's known geometry
(`screw_image_positions` of its scene file, as `uibvs study exp2` does per camera angle) and set on
the rig, and the robot's `camera_angle_deg` is the variant's: an operator would click each screw
once. Nothing else of the rig or task is adapted to the variant.

A study folder OUT (default results/variants_<scene>; `experiments/study.py`):
`scenes/variant_<seed>.yaml` (every accepted variant's scene file; rejected draws as
`scenes/rejected_<seed>.yaml`), `runs/variant_<seed>/` (one run folder per variant, with its
`scene.yaml`), `results.csv` (one row per variant: seed, status, reason, what the detectors missed
on the last tick, failure group, errors, every drawn parameter), `rejected.csv` (the rejected draws
and why) and `table.md` (success %, accuracy of the successful runs — mean / p95 3-D error per
stored point vs ground truth in mm, and for the screw cell the tool axis vs screw axis in degrees
as exp2 measures it — failures grouped by reason, rejections grouped by reason, and every
variant). The same command resumes an interrupted study; a larger `--n` adds variants.
"""
from __future__ import annotations

import argparse
import csv
import json
import re
import shutil
import sys
import tempfile
from pathlib import Path

import numpy as np
import yaml

from uibvs_bt.registry import default_registry
from uibvs_bt.rig import load_rig, parse_overrides
from uibvs_bt.runner import run_task
from uibvs_bt.tree.spec import load_task
from uibvs_sim.variants import RANGES, SCENES, Variant, draw_variants

from . import REPO_ROOT as ROOT, parsed_overrides, repo_path, repo_relative
from .study import Run, Study, add_runner_options, grid_items, run_from_args

TASKS = {"dissector": ROOT / "tasks" / "dissector_calibration.yaml", "screwcell": ROOT / "tasks" / "screwdriving.yaml"}
RIGS = {"dissector": ROOT / "rigs" / "dissector_rendered.yaml", "screwcell": ROOT / "rigs" / "screwcell_rendered.yaml"}
POINTS = {"dissector": ("home", "blade", "tray"), "screwcell": ("screw1", "screw2", "screw3")}


def near_hints(rig_file: Path, scene_file: Path) -> dict[str, list]:
    """Rig overrides giving every detector with a `near` parameter its screw's image position in
    the variant (detector names start with the screw's name), from the variant's ground truth."""
    from uibvs_sim.worlds.screwcell import screw_image_positions
    detectors = (yaml.safe_load(Path(rig_file).read_text()) or {}).get("detectors") or {}
    where = screw_image_positions(str(scene_file))
    return {f"detectors.{name}.params.near": where[name.split("_")[0]] for name, b in detectors.items()
            if isinstance(b, dict) and "near" in (b.get("params") or {}) and name.split("_")[0] in where}


def failure_group(reason: str) -> str:
    """A failure reason with its numbers as N, so runs that failed the same way group together
    ("servo blade: lost: feature not seen by forceps_tip@side for N ticks"); names keep their digits."""
    return re.sub(r"(?<![\w.])[-+]?\d+(?:\.\d+)?", "N", reason)


def last_misses(run_dir: Path) -> str:
    """What the detectors missed on the run's last recorded tick ("forceps_tip in overhead: <the
    detector's reason>"): the servo's reason names the camera, this names the feature and why."""
    path = Path(run_dir) / "detections.jsonl"
    lines = path.read_text().splitlines() if path.is_file() else []
    if not lines:
        return ""
    cams = json.loads(lines[-1]).get("cameras", {})
    return "; ".join(f"{role} in {cam}: {d['missed']}" for cam, roles in cams.items() for role, d in roles.items()
                     if isinstance(d, dict) and "missed" in d)


def _dissector_errors(run_dir: Path, stored: dict, counts_per_mm: float) -> dict[str, float]:
    """3-D error (mm) per stored point vs ground truth (the tray: its z only, as the task stores)."""
    truth = yaml.safe_load((run_dir / "ground_truth.yaml").read_text())["points"]
    out = {}
    for label in POINTS["dissector"]:
        if label in stored and label in truth:
            got, want = stored[label]["values"], truth[label]["values"]
            out[f"{label}_mm"] = float(np.sqrt(sum(((got[a] - want[a]) / counts_per_mm) ** 2 for a in got if a in want)))
    return out


def _screwcell_errors(run_dir: Path, world) -> dict[str, float]:
    """Per screw at its aligned pose: tip to head (mm) and tool axis to screw axis (deg), as exp2."""
    from .exp2 import evaluate_run
    final = world.ground_truth() if world is not None else None
    out: dict[str, float] = {}
    screws = evaluate_run(run_dir, final)
    for name, s in screws.items():
        if s.aligned:
            out[f"{name}_mm"], out[f"{name}_deg"] = s.position_mm, s.angle_deg
    out["screws_driven"] = float(sum(s.driven for s in screws.values()))
    return out


def run_variant(v: Variant, scene_file: Path, task_file: Path, rig_file: Path, run_dir: Path, size=None,
                max_ticks: int | None = None, task_params: dict | None = None, extra_rig: dict | None = None) -> dict:
    """One run of the task on one variant; its row of results.csv (without the drawn parameters)."""
    reg = default_registry()
    over = {"robot.params.scene": str(scene_file.resolve())}
    if size is not None:
        over["robot.params.image_size"] = [int(size[0]), int(size[1])]
    if v.scene == "screwcell":
        over["robot.params.camera_angle_deg"] = float(v.data["cameras"]["angle_deg"])
        over.update(near_hints(rig_file, scene_file))
    over.update(extra_rig or {})
    rig = load_rig(rig_file, reg, over)
    task = load_task(task_file, reg, rig.roles(), dict(task_params or {}), rig_params=rig.task_params)
    seen = {}

    def grab(tick, ctx):
        seen.setdefault("world", ctx.rig.robot.world)

    result = run_task(task, rig, reg, run_dir=run_dir, seed=v.seed, progress=None, max_ticks=max_ticks, on_tick=grab)
    failed = result.status != "succeeded"
    missed = last_misses(result.run_dir) if failed else ""
    row = {"seed": v.seed, "status": result.status, "reason": result.reason, "missed": missed,
           "failure": failure_group(result.reason + (f" — {missed}" if missed else "")) if failed else "",
           "ticks": result.ticks}
    world = seen.get("world")
    try:
        if v.scene == "dissector":
            row.update(_dissector_errors(result.run_dir, result.stored, float(v.data["stage"]["counts_per_mm"])))
        else:
            row.update(_screwcell_errors(result.run_dir, world))
    finally:
        if world is not None and callable(getattr(world, "close", None)):
            world.close()                   # release the renderer now, not at garbage collection
    return row


# -- outputs ------------------------------------------------------------------------------------------
def _error_columns(scene: str) -> list[str]:
    if scene == "dissector":
        return [f"{p}_mm" for p in POINTS[scene]]
    return [f"{s}_{u}" for s in POINTS[scene] for u in ("mm", "deg")] + ["screws_driven"]


def write_csv(path: Path, rows: list[dict], columns: list[str]) -> None:
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=columns, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{r[k]:.4f}" if isinstance(r.get(k), float) and k.endswith(("_mm", "_deg")) else r.get(k, ""))
                        for k in columns})


def _cell(values, fmt="{:.4f}") -> list[str]:
    v = np.asarray([x for x in values if x is not None and np.isfinite(x)], dtype=float)
    if not v.size:
        return ["–", "–", "–"]
    return [fmt.format(v.mean()), fmt.format(np.percentile(v, 95)), fmt.format(v.max())]


def table_markdown(scene: str, rows: list[dict], rejected: list[Variant], header: str) -> str:
    ok = [r for r in rows if r["status"] == "succeeded"]
    n = len(rows)
    summary = f"{n} variant(s) run, {len(ok)} succeeded ({100.0 * len(ok) / n:.0f} %)" if n else "no variant run yet"
    summary += f"; {len(rejected)} draw(s) rejected as unsolvable (not counted)." if rejected else "."
    lines = [header, "", summary, ""]
    unit = {"mm": "3-D error, mm" if scene == "dissector" else "tip vs head, mm", "deg": "tool axis vs screw axis, deg"}
    note = "the tray: z only, as stored" if scene == "dissector" else "at the aligned pose stored before driving"
    lines += [f"Accuracy of the successful runs (stored − ground truth; {note}):", "",
              "| point | error | runs | mean | p95 | max |", "|---|---|---|---|---|---|"]
    for col in _error_columns(scene):
        if col == "screws_driven":
            continue
        point, u = col.rsplit("_", 1)
        vals = [r.get(col) for r in ok]
        got = sum(x is not None for x in vals)
        lines.append(f"| {point} | {unit[u]} | {got}/{len(ok)} | " + " | ".join(_cell(vals)) + " |")
    lines += ["", "Failures by reason, with what the detectors missed on the last tick (numbers as N):"
              if len(ok) < n else "Failures: none", ""]
    groups: dict[str, list[int]] = {}
    for r in rows:
        if r["status"] != "succeeded":
            groups.setdefault(r["failure"] or r["status"], []).append(r["seed"])
    if groups:
        lines += ["| reason | runs | seeds |", "|---|---|---|"]
        for why, seeds in sorted(groups.items(), key=lambda kv: -len(kv[1])):
            lines.append(f"| {_md(why)} | {len(seeds)} | {', '.join(map(str, seeds))} |")
        lines.append("")
    if rejected:
        counts: dict[str, int] = {}
        for v in rejected:
            for p in v.problems:
                counts[p] = counts.get(p, 0) + 1
        lines += ["Rejected draws by reason (a draw may have several):", "", "| reason | draws |", "|---|---|"]
        lines += [f"| {_md(p)} | {c} |" for p, c in sorted(counts.items(), key=lambda kv: (-kv[1], kv[0]))]
        lines.append("")
    cols = _error_columns(scene)
    lines += ["Every variant:", "", "| seed | status | " + " | ".join(cols) + " | reason |",
              "|---|---|" + "---|" * len(cols) + "---|"]
    for r in rows:
        cells = [(f"{r[c]:.4f}" if c != "screws_driven" else f"{r[c]:.0f}") if r.get(c) is not None else "–"
                 for c in cols]
        why = (r["reason"] or "") + (f" — missed: {r['missed']}" if r.get("missed") else "")
        lines.append(f"| {r['seed']} | {r['status']} | " + " | ".join(cells) + f" | {_md(why)} |")
    return "\n".join(lines) + "\n"


def _md(text: str) -> str:
    return str(text).replace("|", "/").replace("\n", " ")


# -- the study -----------------------------------------------------------------------------------------
def columns(scene: str) -> list[str]:
    return ["seed", "status", "reason", "missed", "failure", *_error_columns(scene), "ticks", *RANGES[scene]]


def execute(settings: dict, params: dict, run_dir: Path) -> dict:
    """One variant (in this process or a worker): its row of results.csv. The scene file travels
    in `params` (a worker on another machine has no study folder); the run folder keeps a copy."""
    task_params, extra = parse_overrides(list(settings["set"]) + grid_items(params))
    v = Variant(settings["scene"], params["seed"], params["scene_data"], params["drawn"])
    with tempfile.TemporaryDirectory(prefix="uibvs_variant_") as tmp:
        scene_file = v.write(Path(tmp) / f"variant_{v.seed}.yaml")
        row = run_variant(v, scene_file, repo_path(settings["task"]), repo_path(settings["rig"]), run_dir,
                          settings["size"], settings["max_ticks"], task_params, extra)
        if run_dir.is_dir():
            shutil.copy(scene_file, run_dir / "scene.yaml")
    return {**row, **v.params}


def _rejected(out: Path) -> list[Variant]:
    """The rejected draws of a study folder (rejected.csv), for the tables."""
    path = out / "rejected.csv"
    if not path.is_file():
        return []
    return [Variant("", int(r["seed"]), {}, {}, r["reason"].split("; ")) for r in csv.DictReader(path.open())]


def main(argv: list[str] | None = None) -> int:
    """Variants: the default task on N generated installations of its scene (issue #15)."""
    ap = argparse.ArgumentParser(prog="uibvs study variants", description=__doc__.splitlines()[0])
    ap.add_argument("--scene", choices=SCENES, required=True, help="which rendered scene to vary")
    ap.add_argument("--n", type=int, default=5, help="accepted variants to run")
    ap.add_argument("--seed", type=int, default=0, help="seed of the first draw; draw k uses seed + k")
    ap.add_argument("--rig", type=Path, default=None, help="rig file (default: the scene's OpenCV rendered rig)")
    ap.add_argument("--out", type=Path, default=None, help="study folder (default: results/variants_<scene>)")
    ap.add_argument("--size", type=int, nargs=2, default=None, metavar=("W", "H"),
                    help="camera image size (default: the rig's)")
    ap.add_argument("--max-ticks", type=int, default=None, help="tick budget per run (default: none)")
    ap.add_argument("--max-draws", type=int, default=None, help="give up after this many draws (default: 10·n + 10)")
    ap.add_argument("--set", action="append", default=[], metavar="[rig.]PATH=VALUE",
                    help="task parameter or rig value for every run (e.g. rig.robot.params.noise_std=2)")
    add_runner_options(ap)
    args = ap.parse_args(argv)
    if args.n < 1:
        ap.error("--n must be >= 1")
    parsed_overrides(ap, args.set)
    task, rig = TASKS[args.scene], args.rig or RIGS[args.scene]
    out = args.out or Path(f"results/variants_{args.scene}")
    settings = {"scene": args.scene, "task": repo_relative(task), "rig": repo_relative(rig), "seed": args.seed,
                "size": list(args.size) if args.size else None, "max_ticks": args.max_ticks, "set": list(args.set)}
    header = (f"Variants of the {args.scene} scene: task `{settings['task']}`, rig `{settings['rig']}`, "
              f"seeds from {args.seed}" + (f", {args.size[0]}x{args.size[1]}" if args.size else "")
              + (f", at most {args.max_ticks} ticks a run" if args.max_ticks else "")
              + "".join(f", `{s}`" for s in args.set) + ".")
    accepted: list[Variant] = []
    if not args.replot:
        kw = {"image_size": tuple(args.size)} if args.size else {}
        try:
            draws = list(draw_variants(args.scene, args.n, args.seed, max_draws=args.max_draws, **kw))
        except RuntimeError as exc:
            print(f"variants: {exc}", file=sys.stderr)
            return 2
        accepted = [v for v in draws if v.accepted]
        rejected = [v for v in draws if not v.accepted]
        (out / "scenes").mkdir(parents=True, exist_ok=True)
        for v in draws:
            v.write(out / "scenes" / f"{'variant' if v.accepted else 'rejected'}_{v.seed}.yaml")
        print(f"{args.scene}: {len(accepted)} variant(s) accepted, {len(rejected)} rejected in {len(draws)} draws; "
              f"rig {repo_relative(rig)}", file=sys.stderr)
        write_csv(out / "rejected.csv", [{"seed": v.seed, "reason": v.reason, **v.params} for v in rejected],
                  ["seed", "reason", *draws[0].params])
    runs = [Run(f"variant_{v.seed}", {"seed": v.seed, "scene_data": v.data, "drawn": v.params}) for v in accepted]

    def tables(rows: list[dict], settings: dict) -> str:
        rows = [{**r, "status": r["status"] or "error", "reason": r["reason"] or r["error"]} for r in rows]
        return table_markdown(args.scene, rows, _rejected(out), header)

    def describe(row: dict) -> str:
        errs = ", ".join(f"{c} {row[c]:.4f}" for c in _error_columns(args.scene) if row.get(c) is not None)
        return row["status"] + (f"; {errs}" if errs else "") + (f" — {row['reason']}" if row["reason"] else "")

    study = Study("variants", settings, runs, execute, columns(args.scene), tables, describe)
    return run_from_args(ap, args, study, out)


if __name__ == "__main__":
    sys.exit(main())
