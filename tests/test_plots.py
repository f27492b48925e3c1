"""Run-folder plots: keys must stay inside the saved figure, tolerances and stored points must
be drawn where a reader looks for them, and older run folders must still plot."""
import math

import numpy as np
import pytest
import yaml

from uibvs_bt.record import RunRecorder, load_run
from uibvs_bt.record import plots
from uibvs_bt.record.plots import make_plots

NAMES = ["x", "y", "z"]
UNITS = ["counts", "counts", "counts"]
EXP2_STEPS = ["detect {} axis", "align {} far", "detect {} head", "locate {} head",
              "align {} near", "back off {}", "approach {}", "turn {}", "store {} driven",
              "retract {}"]


def _record(run_dir, leaves, ticks_per_leaf=6, names=NAMES, units=UNITS, deg=True,
            stored=()):
    """A run through `leaves` in order; each leaf's error decays from 50 px / 10 deg."""
    rec = RunRecorder(run_dir, names, units, flush_every=50)
    i = 0
    for leaf in leaves:
        for k in range(ticks_per_leaf):
            s = i / (len(leaves) * ticks_per_leaf)
            r = [40000 + 20000 * s, 60000 - 20000 * s, 40000 + 20000 * s * s][:len(names)]
            decay = math.exp(-k)
            rec.tick(0.1 * i, i, leaf, r, None, None, None, 50.0 * decay, 10.0,
                     error_deg=10.0 * decay if deg else None)
            i += 1
    for label, values, time_s in stored:
        rec.store(label, values, {k: "counts" for k in values}, time_s=time_s)
    rec.finish("succeeded")
    return run_dir


def _add_servos(run_dir, servos):
    """result.yaml's `servos` list as the runner writes it; re-plot with it."""
    path = run_dir / "result.yaml"
    result = yaml.safe_load(path.read_text())
    result["servos"] = servos
    path.write_text(yaml.safe_dump(result, sort_keys=False))
    return make_plots(run_dir)


def _inside(inner, outer, slack=1.0):
    return (inner.x0 >= outer.x0 - slack and inner.y0 >= outer.y0 - slack
            and inner.x1 <= outer.x1 + slack and inner.y1 <= outer.y1 + slack)


def _saved(fig, tmp_path):
    """Save as make_plots does, so the layout the test measures is the one written."""
    plots._save(fig, tmp_path / "check.png")
    return fig.canvas.get_renderer()


@pytest.mark.parametrize("style", ["exp2", "distinct"])
def test_thirty_leaves_key_stays_inside_the_figure(tmp_path, style):
    if style == "exp2":
        leaves = [step.format(f"screw{n}") for n in (1, 2, 3) for step in EXP2_STEPS]
    else:   # nothing to group: all 30 names need their own entry
        leaves = [f"leaf {chr(97 + k % 26)}{'x' * (k // 26)} with a longish name"
                  for k in range(30)]
    assert len(set(leaves)) == 30
    run_dir = _record(tmp_path / "run", leaves, ticks_per_leaf=3)
    assert "plot_error" not in load_run(run_dir).result["summary"]

    fig = plots._error_figure(load_run(run_dir))
    renderer = _saved(fig, tmp_path)
    assert len(fig.legends) == 1
    leaf_key = fig.legends[0]
    entries = [t.get_text() for t in leaf_key.get_texts()]
    assert len(entries) == (10 if style == "exp2" else 30)
    if style == "exp2":
        assert "approach screw1–3" in entries and "store screw1–3 driven" in entries
    assert _inside(leaf_key.get_window_extent(renderer), fig.bbox)
    assert fig.get_size_inches()[1] > 3.5          # grown to make room for the key

    # the curve key: one small legend inside the axes, naming both curves with units
    curve_keys = [ax.get_legend() for ax in fig.axes if ax.get_legend() is not None]
    assert len(curve_keys) == 1
    texts = [t.get_text() for t in curve_keys[0].get_texts()]
    assert texts == ["point error [px]", "angle error [deg]"]
    main_ax = fig.axes[0]
    assert _inside(curve_keys[0].get_window_extent(renderer),
                   main_ax.get_window_extent(renderer))


def _tolerance_lines(fig):
    return {ax: [ln for ln in ax.get_lines() if ln.get_label() == plots.TOLERANCE_LABEL]
            for ax in fig.axes}


def test_tolerance_lines_from_servos(tmp_path):
    leaves = ["detect home", "servo home", "align tool", "store home"]
    run_dir = _record(tmp_path / "run", leaves, ticks_per_leaf=10)
    servos = [
        {"leaf": "servo home", "status": "converged", "error": 0.12, "tolerance": 0.2,
         "unit": "px", "passed": True, "start_s": 1.0, "end_s": 1.9},
        {"leaf": "align tool", "status": "failed", "error": 3.0, "tolerance": 0.5,
         "unit": "deg", "passed": False, "start_s": 2.0, "end_s": 2.9},
        {"leaf": "broken", "unit": "px", "tolerance": None},      # skipped, not fatal
        "not a mapping",
    ]
    made = _add_servos(run_dir, servos)
    assert [p.name for p in made] == ["trajectory.png", "velocity.png", "error.png"]

    fig = plots._error_figure(load_run(run_dir))
    px_ax, deg_ax = fig.axes[0], fig.axes[1]
    lines = _tolerance_lines(fig)
    assert len(lines[px_ax]) == 1 and len(lines[deg_ax]) == 1
    for ln, (tol, start, end) in ((lines[px_ax][0], (0.2, 1.0, 1.9)),
                                  (lines[deg_ax][0], (0.5, 2.0, 2.9))):
        assert ln.get_linestyle() == "--"
        np.testing.assert_allclose(ln.get_ydata(), [tol, tol])
        np.testing.assert_allclose(ln.get_xdata(), [start, end])
    texts = [t.get_text() for t in deg_ax.get_legend().get_texts()]
    assert texts.count("tolerance") == 1 and "point error [px]" in texts


def test_deg_tolerance_without_deg_curve_gets_its_own_axis(tmp_path):
    run_dir = _record(tmp_path / "run", ["servo a"], deg=False)
    _add_servos(run_dir, [{"leaf": "servo a", "tolerance": 1.5, "unit": "deg"}])  # no times
    fig = plots._error_figure(load_run(run_dir))
    assert len(fig.axes) == 2
    (ln,) = _tolerance_lines(fig)[fig.axes[1]]
    t = load_run(run_dir).ticks["time_s"]
    np.testing.assert_allclose(ln.get_xdata(), [t[0], t[-1]])   # the leaf's own span


def test_old_run_without_servos_still_plots(tmp_path):
    run_dir = _record(tmp_path / "run", ["detect", "servo"])
    run = load_run(run_dir)
    assert "servos" not in run.result and "plot_error" not in run.result["summary"]
    assert sorted(p.name for p in (run_dir / "plots").iterdir()) == [
        "error.png", "trajectory.png", "velocity.png"]
    fig = plots._error_figure(run)
    assert not any(_tolerance_lines(fig).values())
    _add_servos(run_dir, None)                       # an explicit null is no list either
    assert not any(_tolerance_lines(plots._error_figure(load_run(run_dir))).values())


def test_velocity_is_shaded_like_the_error_plot(tmp_path):
    leaves = ["detect", "servo", "detect", "servo"]
    run = load_run(_record(tmp_path / "run", leaves))
    vel, err = plots._velocity_figure(run), plots._error_figure(run)
    assert "shaded: active leaf" in vel._suptitle.get_text()
    for ax in vel.axes:
        assert len(ax.patches) == 4                  # one span per contiguous leaf run
    err_colors = [p.get_facecolor()[:3] for p in err.axes[0].patches]
    vel_colors = [p.get_facecolor()[:3] for p in vel.axes[0].patches]
    assert vel_colors == err_colors and vel_colors[0] != vel_colors[1]
    assert max(p.get_alpha() for p in vel.axes[0].patches) <= 0.15


def test_partial_stored_point_is_drawn_in_every_panel(tmp_path):
    leaves = ["servo home", "above tray", "servo tray"]
    run_dir = _record(tmp_path / "run", leaves, ticks_per_leaf=10, stored=[
        ("home", {"x": 41000.0, "y": 59000.0, "z": 40500.0}, 0.9),
        ("tray", {"z": 40022.0}, 2.45)])
    run = load_run(run_dir)
    fig = plots._trajectory_figure(run)
    renderer = _saved(fig, tmp_path)
    i = int(np.argmin(np.abs(run.ticks["time_s"] - 2.45)))     # tick nearest the store
    robot = {n: run.ticks[f"{n}_counts"][i] for n in NAMES}
    panels = [("x", "y"), ("y", "z"), ("x", "z")]
    assert len(fig.axes) == 3
    for ax, (a, b) in zip(fig.axes, panels):
        labels = [ln.get_label() for ln in ax.get_lines()]
        assert "stored: home" in labels
        (tray,) = [ln for ln in ax.get_lines() if ln.get_label().startswith("stored: tray")]
        want = {**robot, "z": 40022.0}
        np.testing.assert_allclose([tray.get_xdata()[0], tray.get_ydata()[0]],
                                   [want[a], want[b]])
        # tick labels of ~50000 counts must not run together
        for axis in (ax.xaxis, ax.yaxis):
            boxes = [t.get_window_extent(renderer) for t in axis.get_ticklabels()
                     if t.get_visible() and t.get_text()]
            assert 2 <= len(boxes) <= 6
            for p, q in zip(boxes, boxes[1:]):
                assert not p.overlaps(q), (ax.get_title(), [t.get_text() for t in
                                                            axis.get_ticklabels()])
    key = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert "stored: home" in key and any(k.startswith("stored: tray") for k in key)


def test_time_plots_label_stored_points(tmp_path):
    run_dir = _record(tmp_path / "run", ["servo"], names=["q1", "q2"], units=["rad", "rad"],
                      stored=[("tip", {"q1": 1.0}, 0.2)])
    fig = plots._trajectory_figure(load_run(run_dir))
    assert [ln.get_label() for ln in fig.axes[0].get_lines()][-1] == "stored: tip"
    assert not any(ln.get_label().startswith("stored") for ln in fig.axes[1].get_lines())
