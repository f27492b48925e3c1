"""Plots of a run folder: trajectory, per-axis velocity, feature error.

Figures are built with the object API on an Agg canvas, so plotting works headless and
never touches a GUI backend someone else chose (e.g. in a notebook).
"""
from __future__ import annotations

import sys
from pathlib import Path

import matplotlib

if "matplotlib.pyplot" not in sys.modules:  # do not switch a backend already in use
    matplotlib.use("Agg")

import numpy as np  # noqa: E402
from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from .reader import RunData, load_run  # noqa: E402

__all__ = ["make_plots"]

DPI = 100


def _figure(w: float, h: float) -> Figure:
    fig = Figure(figsize=(w, h), dpi=DPI)
    FigureCanvasAgg(fig)
    return fig


def _save(fig: Figure, path: Path) -> Path:
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    return path


def _label(name: str, unit: str) -> str:
    return f"{name} [{unit}]" if unit else name


def _stored_points(run: RunData) -> list[tuple[str, dict, float | None]]:
    stored = (run.result or {}).get("stored") or {}
    return [(label, entry.get("values") or {}, entry.get("time_s"))
            for label, entry in stored.items()]


def _trajectory(run: RunData, out: Path) -> Path:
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
            for n, (label, values, _) in enumerate(stored):
                if names[i] in values and names[j] in values:
                    ax.plot([values[names[i]]], [values[names[j]]], "*", ms=12,
                            color=f"C{(n % 9) + 1}", label=label)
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
            for n, (label, values, ts) in enumerate(stored):
                if name in values and ts is not None:
                    ax.plot([ts], [values[name]], "*", ms=12, color=f"C{(n % 9) + 1}",
                            label=label)
            ax.set_ylabel(_label(name, unit))
            ax.grid(True, alpha=0.3)
            if stored:
                ax.legend(fontsize=7, loc="best")
        fig.axes[-1].set_xlabel("time [s]")
    fig.suptitle("robot trajectory")
    return _save(fig, out / "trajectory.png")


def _velocity(run: RunData, out: Path) -> Path:
    names = list(run.coordinates)
    units = list(run.coordinates.values())
    cols = run.coordinate_columns
    t = run.ticks["time_s"]
    fig = _figure(8, 2 * max(1, len(names)))
    dt = np.diff(t)
    with np.errstate(divide="ignore", invalid="ignore"):
        for i, (name, unit) in enumerate(zip(names, units)):
            ax = fig.add_subplot(len(names), 1, i + 1)
            v = np.diff(run.ticks[cols[i]]) / dt
            v[~(dt > 0)] = np.nan  # repeated time stamps carry no velocity
            ax.plot(t[1:], v, "-", lw=1)
            _steady_ylim(ax, v)
            ax.set_ylabel(_label(f"d{name}/dt", f"{unit}/s" if unit else "1/s"), fontsize=8)
            ax.grid(True, alpha=0.3)
            if len(t) < 2:
                ax.text(0.5, 0.5, "fewer than 2 ticks: no velocity", ha="center",
                        va="center", transform=ax.transAxes)
    if fig.axes:
        fig.axes[-1].set_xlabel("time [s]")
    fig.suptitle("velocity per axis")
    return _save(fig, out / "velocity.png")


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


def _leaf_segments(leaves: list[str]) -> list[tuple[int, int, str]]:
    """Contiguous runs of the same leaf as (first index, last index, leaf)."""
    segs = []
    start = 0
    for i in range(1, len(leaves) + 1):
        if i == len(leaves) or leaves[i] != leaves[start]:
            segs.append((start, i - 1, leaves[start]))
            start = i
    return segs


def _error(run: RunData, out: Path) -> Path:
    t = run.ticks["time_s"]
    e = run.ticks["error_px"]
    leaves = run.ticks.get("leaf", [])
    fig = _figure(8, 3.5)
    ax = fig.add_subplot(1, 1, 1)
    colors: dict[str, str] = {}
    for a, b, leaf in _leaf_segments(list(leaves)):
        first = leaf not in colors
        color = colors.setdefault(leaf, f"C{len(colors) % 10}")
        # A segment spans until the next segment starts, so one-tick leaves stay visible.
        t_end = t[b + 1] if b + 1 < len(t) else t[b]
        ax.axvspan(t[a], t_end, color=color, alpha=0.15, lw=0,
                   label=(leaf or "(no leaf)") if first else None)
        if a > 0:
            ax.axvline(t[a], color=color, lw=0.8, alpha=0.6)
    ax.plot(t, e, "-", lw=1, color="black", label="point error [px]")
    finite = e[np.isfinite(e)]
    if finite.size and np.any(finite > 0):
        ax.set_yscale("log")
    e_deg = run.ticks.get("error_deg")
    deg_finite = e_deg[np.isfinite(e_deg)] if e_deg is not None else np.array([])
    if deg_finite.size:
        ax2 = ax.twinx()
        ax2.plot(t, e_deg, "-", lw=1, color="tab:red", label="angle error [deg]")
        if np.any(deg_finite > 0):
            ax2.set_yscale("log")
        ax2.set_ylabel("angle error [deg]", color="tab:red")
    if not finite.size and not deg_finite.size:
        ax.text(0.5, 0.5, "no feature error recorded", ha="center", va="center",
                transform=ax.transAxes)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("feature error [px]")
    ax.grid(True, alpha=0.3, which="both")
    ax.legend(fontsize=7, loc="best")
    ax.set_title("feature error (shaded: active leaf)")
    return _save(fig, out / "error.png")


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
