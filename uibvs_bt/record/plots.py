"""Plots of a run folder: trajectory, per-axis velocity, feature error.

Figures are built with the object API on an Agg canvas, so plotting works headless and
never touches a GUI backend someone else chose (e.g. in a notebook). Each plot has a
``_*_figure(run)`` builder returning the Figure, so tests can inspect it before saving.
"""
from __future__ import annotations

import math
import re
import sys
from pathlib import Path

import matplotlib

if "matplotlib.pyplot" not in sys.modules:  # do not switch a backend already in use
    matplotlib.use("Agg")

import numpy as np  # noqa: E402
from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

from .reader import RunData, leaf_segments, load_run  # noqa: E402

__all__ = ["make_plots"]

DPI = 100
MAX_LEAF_ENTRIES = 12        # beyond this many distinct leaves, numbered families share an entry
TOLERANCE_LABEL = "tolerance"


def _figure(w: float, h: float, layout: str | None = None) -> Figure:
    fig = Figure(figsize=(w, h), dpi=DPI, layout=layout)
    FigureCanvasAgg(fig)
    return fig


def _save(fig: Figure, path: Path) -> Path:
    if fig.get_layout_engine() is None:
        fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    return path


def _label(name: str, unit: str) -> str:
    return f"{name} [{unit}]" if unit else name


# ---------------------------------------------------------------------- leaf shading
_DIGITS = re.compile(r"\d+")


def _number_set(values: list[str]) -> str:
    """'1', '2', '3' -> '1–3'; otherwise a comma list: short, and still exact."""
    uniq = sorted(set(values), key=lambda v: (int(v), v))
    ints = [int(v) for v in uniq]
    if len(ints) > 2 and ints == list(range(ints[0], ints[-1] + 1)):
        return f"{uniq[0]}–{uniq[-1]}"
    return ",".join(uniq)


def _leaf_groups(leaves: list[str]) -> dict[str, str]:
    """Leaf -> legend entry. Many leaves (EXP-2: 'approach screw1' ... 'screw3') would make a
    legend longer than the plot, so past MAX_LEAF_ENTRIES names differing only in their
    numbers share one entry, e.g. 'approach screw1–3'."""
    names = list(dict.fromkeys(leaf or "(no leaf)" for leaf in leaves))
    if len(names) <= MAX_LEAF_ENTRIES:
        return {n: n for n in names}
    families: dict[str, list[str]] = {}
    for n in names:
        families.setdefault(_DIGITS.sub("#", n), []).append(n)
    group = {}
    for pattern, members in families.items():
        if len(members) == 1:
            group[members[0]] = members[0]
            continue
        runs = list(zip(*(_DIGITS.findall(m) for m in members)))
        parts = pattern.split("#")
        label = parts[0] + "".join(_number_set(list(r)) + p for r, p in zip(runs, parts[1:]))
        for m in members:
            group[m] = label
    return group


def _leaf_colors(groups: dict[str, str]) -> dict[str, tuple]:
    """Legend entry -> colour; tab20 once tab10 would repeat."""
    labels = list(dict.fromkeys(groups.values()))
    cmap = matplotlib.colormaps["tab10" if len(labels) <= 10 else "tab20"]
    return {lab: cmap(k % cmap.N) for k, lab in enumerate(labels)}


def _shade_leaves(ax, t: np.ndarray, leaves: list[str], alpha: float = 0.15,
                  boundaries: bool = True) -> dict[str, object]:
    """Shade each leaf's time span (same colours in every plot of the run); returns one
    legend handle per entry."""
    groups = _leaf_groups(leaves)
    colors = _leaf_colors(groups)
    handles: dict[str, object] = {}
    for a, b, leaf in leaf_segments(list(leaves)):
        entry = groups[leaf or "(no leaf)"]
        color = colors[entry]
        # A segment spans until the next segment starts, so one-tick leaves stay visible.
        t_end = t[b + 1] if b + 1 < len(t) else t[b]
        span = ax.axvspan(t[a], t_end, color=color, alpha=alpha, lw=0)
        handles.setdefault(entry, span)
        if boundaries and a > 0:
            ax.axvline(t[a], color=color, lw=0.8, alpha=0.6)
    return handles


# ---------------------------------------------------------------------- trajectory
def _stored_points(run: RunData) -> list[tuple[str, dict, float | None, set]]:
    """(label, values, time_s, filled axes). Axes a stored point lacks (EXP-1's `tray` stores
    only z) are taken from the robot at the nearest tick, so the point shows in every panel."""
    stored = (run.result or {}).get("stored") or {}
    t = run.ticks.get("time_s", np.array([]))
    names = list(run.coordinates)
    points = []
    for label, entry in stored.items():
        if not isinstance(entry, dict):
            continue
        values = dict(entry.get("values") or {})
        ts = entry.get("time_s")
        filled = set()
        missing = [n for n in names if n not in values]
        if missing and isinstance(ts, (int, float)) and math.isfinite(ts) and len(t):
            i = int(np.nanargmin(np.abs(t - float(ts)))) if np.any(np.isfinite(t)) else -1
            if i >= 0:
                for n, col in zip(names, run.coordinate_columns):
                    if n in missing and math.isfinite(run.ticks[col][i]):
                        values[n] = float(run.ticks[col][i])
                        filled.add(n)
        points.append((str(label), values, ts, filled))
    return points


def _stored_label(label: str, values: dict, filled: set) -> str:
    if not filled:
        return f"stored: {label}"
    kept = ",".join(n for n in values if n not in filled)
    return f"stored: {label} (only {kept}; rest: robot)"


def _trajectory_figure(run: RunData) -> Figure:
    names = list(run.coordinates)
    units = list(run.coordinates.values())
    cols = run.coordinate_columns
    t = run.ticks["time_s"]
    stored = _stored_points(run)
    if len(names) >= 3:
        fig = _figure(12, 4)
        planes = [(0, 1), (1, 2), (0, 2)]
        for k, (i, j) in enumerate(planes):
            ax = fig.add_subplot(1, 3, k + 1)
            x, y = run.ticks[cols[i]], run.ticks[cols[j]]
            ax.plot(x, y, "-", lw=1, color="C0", label="trajectory")
            ax.plot(x[:1], y[:1], "o", color="green", label="start")
            ax.plot(x[-1:], y[-1:], "s", color="black", label="end")
            for n, (label, values, _, filled) in enumerate(stored):
                if names[i] in values and names[j] in values:
                    color = f"C{(n % 9) + 1}"
                    # hollow where a coordinate came from the robot, not the stored result
                    face = "none" if {names[i], names[j]} & filled else color
                    ax.plot([values[names[i]]], [values[names[j]]], "*", ms=12, color=color,
                            mfc=face, label=_stored_label(label, values, filled))
            # Counts of ~50000 with default ticks run together in a 4 in panel.
            ax.xaxis.set_major_locator(MaxNLocator(4))
            ax.yaxis.set_major_locator(MaxNLocator(4))
            ax.ticklabel_format(style="sci", scilimits=(-3, 4), useMathText=True)
            ax.set_xlabel(_label(names[i], units[i]))
            ax.set_ylabel(_label(names[j], units[j]))
            ax.set_title(f"{names[i]}{names[j]} plane")
            ax.grid(True, alpha=0.3)
            if k == 0:
                ax.legend(fontsize=7, loc="best")
    else:
        fig = _figure(8, 2.5 * max(1, len(names)))
        for i, (name, unit) in enumerate(zip(names, units)):
            ax = fig.add_subplot(len(names), 1, i + 1)
            ax.plot(t, run.ticks[cols[i]], "-", lw=1, color="C0")
            for n, (label, values, ts, filled) in enumerate(stored):
                if name in values and name not in filled and ts is not None:
                    ax.plot([ts], [values[name]], "*", ms=12, color=f"C{(n % 9) + 1}",
                            label=f"stored: {label}")
            ax.yaxis.set_major_locator(MaxNLocator(5))
            ax.set_ylabel(_label(name, unit))
            ax.grid(True, alpha=0.3)
            if ax.get_legend_handles_labels()[0]:
                ax.legend(fontsize=7, loc="best")
        fig.axes[-1].set_xlabel("time [s]")
    fig.suptitle("robot trajectory")
    return fig


def _trajectory(run: RunData, out: Path) -> Path:
    return _save(_trajectory_figure(run), out / "trajectory.png")


# ---------------------------------------------------------------------- velocity
def _velocity_figure(run: RunData) -> Figure:
    names = list(run.coordinates)
    units = list(run.coordinates.values())
    cols = run.coordinate_columns
    t = run.ticks["time_s"]
    leaves = list(run.ticks.get("leaf", []))
    fig = _figure(8, 2 * max(1, len(names)))
    dt = np.diff(t)
    with np.errstate(divide="ignore", invalid="ignore"):
        for i, (name, unit) in enumerate(zip(names, units)):
            ax = fig.add_subplot(len(names), 1, i + 1)
            if len(leaves) == len(t):
                _shade_leaves(ax, t, leaves, alpha=0.1, boundaries=False)
            v = np.diff(run.ticks[cols[i]]) / dt
            v[~(dt > 0)] = np.nan  # repeated time stamps carry no velocity
            ax.plot(t[1:], v, "-", lw=1, color="C0")
            _steady_ylim(ax, v)
            ax.set_ylabel(_label(f"d{name}/dt", f"{unit}/s" if unit else "1/s"), fontsize=8)
            ax.grid(True, alpha=0.3)
            if len(t) < 2:
                ax.text(0.5, 0.5, "fewer than 2 ticks: no velocity", ha="center",
                        va="center", transform=ax.transAxes)
    if fig.axes:
        fig.axes[-1].set_xlabel("time [s]")
    fig.suptitle("velocity per axis (shaded: active leaf, key in error.png)")
    return fig


def _velocity(run: RunData, out: Path) -> Path:
    return _save(_velocity_figure(run), out / "velocity.png")


def _steady_ylim(ax, v: np.ndarray) -> None:
    """A constant velocity should look flat, not like float round-off magnified 1e12 times."""
    finite = v[np.isfinite(v)]
    if not finite.size:
        return
    lo, hi = float(finite.min()), float(finite.max())
    scale = max(abs(lo), abs(hi))
    if scale > 0 and hi - lo < 1e-6 * scale:
        ax.set_ylim(lo - 0.1 * scale, hi + 0.1 * scale)
    ax.ticklabel_format(axis="y", useOffset=False)


# ---------------------------------------------------------------------- error
def _number(x) -> float | None:
    try:
        x = float(x)
    except (TypeError, ValueError):
        return None
    return x if math.isfinite(x) else None


def _tolerances(run: RunData) -> list[tuple[str, float, float, float]]:
    """(unit, tolerance, start_s, end_s) per servo leaf in result.yaml's `servos`; entries
    that are malformed (or absent, in older run folders) are skipped, never fatal."""
    servos = (run.result or {}).get("servos")
    if not isinstance(servos, list):
        return []
    t = run.ticks.get("time_s", np.array([]))
    leaves = list(run.ticks.get("leaf", []))
    out = []
    for s in servos:
        if not isinstance(s, dict):
            continue
        unit = str(s.get("unit", "")).strip().lower()
        tol = _number(s.get("tolerance"))
        if unit not in ("px", "deg") or tol is None:
            continue
        start, end = _number(s.get("start_s")), _number(s.get("end_s"))
        if (start is None or end is None) and len(leaves) == len(t):
            # no times recorded: fall back to the span of the leaf's ticks
            ts = [t[i] for i, leaf in enumerate(leaves) if leaf == s.get("leaf")]
            if ts:
                start = min(ts) if start is None else start
                end = max(ts) if end is None else end
        if start is None or end is None:
            continue
        out.append((unit, tol, start, end))
    return out


def _error_figure(run: RunData) -> Figure:
    t = run.ticks["time_s"]
    e = run.ticks["error_px"]
    leaves = list(run.ticks.get("leaf", []))
    tolerances = _tolerances(run)
    fig = _figure(8, 3.5, layout="constrained")
    ax = fig.add_subplot(1, 1, 1)
    leaf_handles = _shade_leaves(ax, t, leaves) if len(leaves) == len(t) else {}
    curves = ax.plot(t, e, "-", lw=1, color="black", label="point error [px]")
    finite = e[np.isfinite(e)]
    if finite.size and np.any(finite > 0):
        ax.set_yscale("log")
    e_deg = run.ticks.get("error_deg")
    deg_finite = e_deg[np.isfinite(e_deg)] if e_deg is not None else np.array([])
    ax2 = None
    if deg_finite.size or any(u == "deg" for u, *_ in tolerances):
        ax2 = ax.twinx()
        if deg_finite.size:
            curves += ax2.plot(t, e_deg, "-", lw=1, color="tab:red", label="angle error [deg]")
            if np.any(deg_finite > 0):
                ax2.set_yscale("log")
        ax2.set_ylabel("angle error [deg]", color="tab:red")
    for unit, tol, start, end in tolerances:
        on, color = (ax2, "tab:red") if unit == "deg" else (ax, "black")
        on.plot([start, end], [tol, tol], ls="--", lw=1.2, color=color, alpha=0.8,
                label=TOLERANCE_LABEL)
    if not finite.size and not deg_finite.size:
        ax.text(0.5, 0.5, "no feature error recorded", ha="center", va="center",
                transform=ax.transAxes)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("point error [px]")
    ax.grid(True, alpha=0.3, which="both")
    # One small key for the curves, on the top axes so the red curve does not cover it.
    handles = list(curves)
    if tolerances:
        # grey key: each line takes the colour of the axis it is drawn on
        handles.append(Line2D([], [], ls="--", lw=1.2, color="0.35", label=TOLERANCE_LABEL))
    (ax2 or ax).legend(handles=handles, fontsize=7, loc="upper right", framealpha=0.85)
    ax.set_title("feature error (shaded: active leaf)")
    if leaf_handles:
        _leaf_legend(fig, leaf_handles)
    return fig


def _leaf_legend(fig: Figure, handles: dict[str, object]) -> None:
    """Leaf key below the axes, in as many columns as fit the width; the figure grows by the
    key's measured height, so the key never spills off the saved image."""
    w, h = fig.get_size_inches()
    labels = [lab if len(lab) <= 60 else lab[:59] + "…" for lab in handles]
    ncol = min(len(handles), 6)
    while True:
        leg = fig.legend(list(handles.values()), labels, loc="outside lower center",
                         ncol=ncol, fontsize=7, title="active leaf", title_fontsize=7,
                         frameon=False, handlelength=1.5, columnspacing=1.0)
        box = leg.get_window_extent(fig.canvas.get_renderer())  # size only; no full draw
        if box.width <= 0.97 * w * fig.dpi or ncol == 1:
            break
        leg.remove()
        ncol -= 1
    fig.set_size_inches(w, h + box.height / fig.dpi + 0.1)


def _error(run: RunData, out: Path) -> Path:
    return _save(_error_figure(run), out / "error.png")


def make_plots(run_dir: Path | str) -> list[Path]:
    """Write plots/trajectory.png, velocity.png, error.png; returns the files written.

    Each plot is attempted even if another fails; failures are raised together at the end.
    With no ticks, writes only a short note and returns [].
    """
    run_dir = Path(run_dir)
    run = load_run(run_dir)
    out = run_dir / "plots"
    out.mkdir(exist_ok=True)
    if run.n_ticks == 0 or not run.coordinates:
        (out / "NO_PLOTS.txt").write_text("no ticks were recorded in this run; nothing to plot\n")
        return []
    made, errors = [], []
    for make in (_trajectory, _velocity, _error):
        try:
            made.append(make(run, out))
        except Exception as exc:  # keep the other plots
            errors.append(f"{make.__name__.lstrip('_')}: {type(exc).__name__}: {exc}")
    if errors:
        raise RuntimeError("; ".join(errors))
    return made
