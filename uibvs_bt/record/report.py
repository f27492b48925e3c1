"""Human-readable reports of a run folder (`uibvs report`) and the command that repeats a run."""
from __future__ import annotations

import math
import shlex
from pathlib import Path
from typing import Any

from .reader import load_run

__all__ = ["summarize", "reproduce_command", "runs_table"]


def _truth_for(label: str, points: dict) -> tuple[str, dict] | None:
    """Truth for a stored label; ``home#2`` falls back to the truth of ``home``."""
    if label in points:
        return label, points[label]
    base = label.split("#", 1)[0]
    if base in points:
        return base, points[base]
    return None


def _g(x: Any) -> str:
    return "—" if x is None else f"{x:.6g}" if isinstance(x, (int, float)) else str(x)


def reproduce_command(meta: dict) -> str | None:
    """The `uibvs …` command line of a run with its seed made explicit, or None when the run did
    not come from the command line (a study, a test)."""
    argv, seed = list(meta.get("command_line") or []), meta.get("seed")
    if not argv or argv[0] != "uibvs" or seed is None:
        return None
    if argv[1:2] == ["replay"]:              # a replay takes its seed from the recorded run
        return shlex.join(argv)
    kept, skip = [], False
    for arg in argv:
        if skip:
            skip = False
        elif arg == "--seed":
            skip = True
        elif not arg.startswith("--seed="):
            kept.append(arg)
    return shlex.join(kept + ["--seed", str(seed)])


def _truth_lines(values: dict, units: dict, truth_label: str, truth: dict | None,
                 converted: dict | None = None) -> list[str]:
    """A stored result against the simulation's truth, for people: the error per axis grouped by
    unit — lengths as one distance, angles as one angle, never mixed — in the robot's user units
    (counts also in mm when the run converted them), 3 significant digits. Axes whose units
    differ from the truth's are named, not compared."""
    t_vals = (truth or {}).get("values") or {}
    t_units = (truth or {}).get("units") or {}
    conv_vals = (converted or {}).get("values") or {}
    conv_units = (converted or {}).get("units") or {}
    groups: dict[str, list[tuple[str, float]]] = {}
    notes = []
    for k, v in values.items():
        if k not in t_vals:
            continue
        u, tu = units.get(k, ""), t_units.get(k, "")
        if u and tu and u != tu:
            notes.append(f"    {k}: units differ ({u} vs {tu}), not compared")
            continue
        d = float(v) - float(t_vals[k])
        unit = u or tu
        if k in conv_vals and float(v) != 0.0:        # e.g. counts -> mm, by the run's own factor
            groups.setdefault(conv_units.get(k, unit), []).append((k, d * float(conv_vals[k]) / float(v)))
        else:
            groups.setdefault(unit, []).append((k, d))
    parts = []
    for unit, diffs in groups.items():
        norm = math.sqrt(sum(d * d for _, d in diffs))
        what = "angle" if unit in ("deg", "rad") else "distance" if len(diffs) > 1 else "error"
        axes = ", ".join(f"{k} {d:+.3g}" for k, d in diffs)
        parts.append(f"{what} {norm:.3g} {unit} ({axes})".replace("  ", " "))
    lines = [f"    stored - truth[{truth_label}]: " + "; ".join(parts)] if parts else []
    return lines + notes


def _servo_lines(servos: list) -> list[str]:
    """One line per servo leaf run: converged or not, its final error against the task's tolerance
    in the task's units (px, deg), pass or FAIL — aligned, 3 significant digits."""
    if not servos:
        return []
    rows = []
    for s in servos:
        unit = s.get("unit", "")
        err, tol = s.get("error"), s.get("tolerance")
        err_txt = "—" if err is None else f"{err:.3g} {unit}"
        cmp_txt = "≤" if err is not None and tol is not None and err <= tol else ">"
        rows.append((str(s.get("leaf", "?")), str(s.get("status", "?")),
                     f"{err_txt} {cmp_txt} {_g(tol)} {unit}".rstrip() if err is not None else err_txt,
                     "pass" if s.get("passed") else "FAIL"))
    widths = [max(len(r[i]) for r in rows) for i in range(3)]
    lines = ["servos (final error vs the task's tolerance):"]
    lines += [f"  {a:<{widths[0]}}  {b:<{widths[1]}}  {c:<{widths[2]}}  {d}" for a, b, c, d in rows]
    return lines


def _stored_values(values: dict, units: dict, converted: dict | None) -> str:
    """`x=43010.2 counts (21.5 mm)`: the robot's units, and the user units a run converted to."""
    conv_vals = (converted or {}).get("values") or {}
    conv_units = (converted or {}).get("units") or {}
    parts = []
    for k, v in values.items():
        text = f"{k}={_g(v)} {units.get(k, '')}".rstrip()
        if k in conv_vals:
            text += f" ({float(conv_vals[k]):.6g} {conv_units.get(k, '')})".replace(" )", ")")
        parts.append(text)
    return ", ".join(parts)


def summarize(run_dir: Path | str) -> str:
    """Human-readable report of a run folder (what `uibvs report RUN_DIR` prints)."""
    run = load_run(run_dir)
    res = run.result
    summ = res.get("summary") or {}
    lines = [f"run:      {run.run_dir}",
             f"status:   {res.get('status', 'unknown')}"]
    if res.get("reason"):
        lines.append(f"reason:   {res['reason']}")
    times = run.ticks.get("time_s")
    span = ""
    if times is not None and len(times):
        span = f" (run clock {times[0]:.6g} .. {times[-1]:.6g} s)"
    lines.append(f"duration: {_g(summ.get('duration_s'))} s wall{span}")
    lines.append(f"ticks:    {run.n_ticks}" + (f" ({run.skipped_rows} damaged rows skipped)"
                                               if run.skipped_rows else ""))
    lines.append(f"events:   {len(run.events)}")
    seed = run.meta.get("seed", res.get("seed"))
    if seed is not None:
        drawn = " (drawn: no --seed was given)" if run.meta.get("seed_source") == "drawn" else ""
        lines.append(f"seed:     {seed}{drawn}")
        again = reproduce_command(run.meta)
        if again:
            lines.append(f"again:    {again}")
    if summ.get("plot_error"):
        lines.append(f"plots:    FAILED: {summ['plot_error']}")

    lines.extend(_servo_lines(res.get("servos") or []))
    stored = res.get("stored") or {}
    points = ((run.ground_truth or {}).get("points") or {}) if isinstance(run.ground_truth, dict) else {}
    if not stored:
        lines.append("stored:   (nothing)")
    else:
        lines.append("stored:")
    for label, entry in stored.items():
        values = entry.get("values") or {}
        units = entry.get("units") or {}
        vals = _stored_values(values, units, entry.get("converted"))
        when = f"  at t={_g(entry.get('time_s'))} s" if entry.get("time_s") is not None else ""
        lines.append(f"  {label}: {vals}{when}")
        found = _truth_for(label, points)
        if found is not None:
            lines.extend(_truth_lines(values, units, *found, converted=entry.get("converted")))
    unmatched = [label for label in stored if _truth_for(label, points) is None]
    if points and unmatched:
        lines.append(f"no ground truth for: {', '.join(unmatched)} (truth is matched by the stored label: "
                     f"this simulation knows {', '.join(points)})")
    return "\n".join(lines)


def runs_table(run_dirs: list[Path], stream) -> None:
    """One row per run folder — when, status, task, rig, what it stored or why it stopped — as a
    rich table (plain text when `stream` is not a terminal)."""
    from rich.console import Console
    from rich.table import Table
    table = Table(box=None, header_style="bold", pad_edge=False)
    for col in ("run", "started", "status", "task", "rig", "result"):
        table.add_column(col, overflow="fold")
    for run_dir in run_dirs:
        run = load_run(run_dir, ticks=False)
        meta, result = run.meta, run.result
        stored = result.get("stored") or {}
        outcome = (f"stored {', '.join(stored)}" if stored else "") if result.get("status") == "succeeded" \
            else str(result.get("reason") or "")
        table.add_row(run_dir.name, str(meta.get("start_time", "?"))[:19].replace("T", " "),
                      str(result.get("status", "?")), Path(str(meta.get("task_file", "?"))).name,
                      Path(str(meta.get("rig_file", "?"))).name, outcome[:80])
    Console(file=stream, highlight=False, width=None if getattr(stream, "isatty", lambda: False)() else 160
            ).print(table)
