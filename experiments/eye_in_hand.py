"""The 6-DoF eye-in-hand problem (Corke §15.2.2) over seeds: does the shipped task converge with
pixel noise, how far does the camera stray from the straight path, and how large is its largest
step per frame?

    uibvs study eye_in_hand [--seeds 20] [--first-seed 0] [--noise 0.3] [--out DIR]
                            [--set [rig.]PATH=VALUE ...] [--workers N] [--address ADDR] [--grid ...]

Runs `tasks/eye_in_hand.yaml` on `rigs/projective_eye_in_hand.yaml` once per seed (the seed draws
the pixel noise) into a study folder OUT (`experiments/study.py`): `results.csv` (one row per
seed), `table.md` (one row per seed, then the summary) and each run's folder under `runs/`; the
same command resumes an interrupted study. The summary's last line reads
`eye_in_hand: converged K/N, worst path deviation D m, largest step S m / A rad, steps above the envelope E`.
"""
from __future__ import annotations

import argparse
import sys
from dataclasses import asdict, dataclass, fields
from pathlib import Path

import numpy as np

from uibvs_bt.registry import default_registry
from uibvs_bt.rig import load_rig, parse_overrides
from uibvs_bt.runner import run_task
from uibvs_bt.tree.spec import load_task

from . import REPO_ROOT as ROOT, parsed_overrides, repo_path, repo_relative
from .study import Run, Study, add_runner_options, grid_items, run_from_args

TASK = ROOT / "tasks" / "eye_in_hand.yaml"
RIG = ROOT / "rigs" / "projective_eye_in_hand.yaml"


@dataclass
class EyeInHandRun:
    seed: int
    status: str
    reason: str
    ticks: int
    final_error_px: float        # largest goal-pixel error of the last frame (noise-free projection)
    path_deviation_m: float      # farthest the camera centre got from the straight start → goal line
    max_step_m: float            # largest camera translation between two frames
    max_step_rad: float          # largest camera rotation between two frames
    steps_above_envelope: int    # frames whose move exceeded the rig envelope's max_step
    final_distance_m: float      # camera centre to the goal pose at the end


def run_once(seed: int, noise_px: float, out: Path | None = None, rig_overrides: dict | None = None,
             task_params: dict | None = None, task_file: Path = TASK, run_dir: Path | None = None) -> EyeInHandRun:
    """One run of the task (into `run_dir`, or a new folder under `out`), measured against the world."""
    reg = default_registry()
    spec = load_rig(RIG, reg, {"robot.params.noise_px": noise_px, **(rig_overrides or {})})
    task = load_task(task_file, reg, spec.roles(), task_params or {})
    seen = {}
    poses: list[tuple[np.ndarray, np.ndarray]] = []

    def watch(tick, ctx):
        world = seen.setdefault("world", ctx.rig.robot.incremental.world)
        poses.append((world.robot.p_wc.copy(), world.robot.R_wc.copy()))
    result = run_task(task, spec, reg, out=out, run_dir=run_dir, seed=seed, progress=None, on_tick=watch)
    world = seen["world"]
    env = spec.envelope.max_step
    limit_m = min(env.get(a, np.inf) for a in ("x", "y", "z"))
    limit_rad = min(env.get(a, np.inf) for a in ("rx", "ry", "rz"))
    steps_m, steps_rad, above = [], [], 0
    for (p0, R0), (p1, R1) in zip(poses, poses[1:]):
        dp = R0.T @ (p1 - p0)                  # in the camera frame, as the envelope is
        dR = R0.T @ R1
        angle = float(np.arccos(np.clip((np.trace(dR) - 1) / 2, -1, 1)))
        steps_m.append(float(np.max(np.abs(dp))))
        steps_rad.append(angle)
        above += bool(np.max(np.abs(dp)) > limit_m * (1 + 1e-9) or angle > np.sqrt(3) * limit_rad * (1 + 1e-9))
    cam = world.cameras["eye"]
    px, _ = cam.project_ideal(np.array(list(world.points.values())))
    goal = np.array(world.ground_truth()["goal_pixels"])
    return EyeInHandRun(seed, result.status, result.reason, result.ticks,
                        float(np.max(np.linalg.norm(px - goal, axis=1))), world.path_deviation_m(),
                        max(steps_m, default=0.0), max(steps_rad, default=0.0), above,
                        float(np.linalg.norm(world.robot.p_wc - world.goal_position)))


def table_markdown(runs: list[EyeInHandRun], noise_px: float, task_file: Path = TASK) -> str:
    lines = [f"Eye-in-hand (Corke §15.2.2), `{repo_relative(task_file)}` on `{repo_relative(RIG)}`, "
             f"{noise_px:g} px pixel noise", "",
             "| seed | status | ticks | final error px | path deviation m | largest step m | largest step rad "
             "| end to goal m | reason |", "|---|---|---|---|---|---|---|---|---|"]
    for r in runs:
        reason = r.reason.replace("|", "/")[:90]
        lines.append(f"| {r.seed} | {r.status} | {r.ticks} | {r.final_error_px:.2f} | {r.path_deviation_m:.3f} "
                     f"| {r.max_step_m:.4f} | {r.max_step_rad:.4f} | {r.final_distance_m:.4f} | {reason} |")
    lines += ["", summary_line(runs)]
    return "\n".join(lines) + "\n"


def summary_line(runs: list[EyeInHandRun]) -> str:
    ok = sum(r.status == "succeeded" for r in runs)
    return (f"eye_in_hand: converged {ok}/{len(runs)}, worst path deviation "
            f"{max(r.path_deviation_m for r in runs):.3f} m, largest step {max(r.max_step_m for r in runs):.4f} m / "
            f"{max(r.max_step_rad for r in runs):.4f} rad, steps above the envelope "
            f"{sum(r.steps_above_envelope for r in runs)}")


# -- the study -----------------------------------------------------------------------------------------
COLUMNS = [f.name for f in fields(EyeInHandRun)]


def execute(settings: dict, params: dict, run_dir: Path) -> dict:
    """One seed (in this process or a worker): its row of results.csv."""
    task_params, rig_overrides = parse_overrides(list(settings["set"]) + grid_items(params))
    return asdict(run_once(params["seed"], settings["noise_px"], rig_overrides=rig_overrides,
                           task_params=task_params, task_file=repo_path(settings["task"]), run_dir=run_dir))


def runs_from_rows(rows: list[dict]) -> list[EyeInHandRun]:
    """The store's rows as `EyeInHandRun`s (a run whose code raised: status "error", figures NaN)."""
    runs = []
    for r in rows:
        v = {c: r.get(c) if r.get(c) is not None else float("nan") for c in COLUMNS}
        v.update(status=r["status"] or "error", reason=r["reason"] or r.get("error") or "", ticks=r["ticks"] or 0,
                 steps_above_envelope=r["steps_above_envelope"] or 0)
        runs.append(EyeInHandRun(**v))
    return runs


def main(argv: list[str] | None = None) -> int:
    """The eye-in-hand task over seeds with pixel noise (convergence, path, step sizes)."""
    ap = argparse.ArgumentParser(prog="uibvs study eye_in_hand", description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=20, help="number of seeds (runs)")
    ap.add_argument("--first-seed", type=int, default=0)
    ap.add_argument("--noise", type=float, default=0.3, help="pixel noise std (px)")
    ap.add_argument("--out", type=Path, default=Path("results/eye_in_hand"))
    ap.add_argument("--task", type=Path, default=TASK, help="task file (default: tasks/eye_in_hand.yaml; "
                                                            "its rig is always the eye-in-hand rig)")
    ap.add_argument("--set", action="append", default=[], metavar="[rig.]PATH=VALUE",
                    help="task parameter or rig value (rig.envelope.max_step.x=0.02)")
    add_runner_options(ap)
    args = ap.parse_args(argv)
    parsed_overrides(ap, args.set)
    settings = {"task": repo_relative(args.task), "noise_px": args.noise, "set": list(args.set)}
    runs = [Run(f"seed{seed:04d}", {"seed": seed}) for seed in range(args.first_seed, args.first_seed + args.seeds)]

    def tables(rows: list[dict], settings: dict) -> str:
        return table_markdown(runs_from_rows(rows), settings["noise_px"], repo_path(settings["task"]))

    def describe(row: dict) -> str:
        return (f"{row['status']} in {row['ticks']} ticks, path deviation {row['path_deviation_m']:.3f} m"
                + ("" if row["status"] == "succeeded" else f" — {row['reason']}"))

    study = Study("eye_in_hand", settings, runs, execute, COLUMNS, tables, describe)
    code = run_from_args(ap, args, study, args.out)
    return 0 if code == 1 else code         # a seed that does not converge is a finding, not a failure


if __name__ == "__main__":
    sys.exit(main())
