"""Run records: a run folder must be complete after a normal run and readable after an
interrupted one, and must never overwrite or drop a result."""
import csv
import json
import math

import numpy as np
import pytest
import yaml

from uibvs_bt.record import RunRecorder, load_run, new_run_dir, summarize
from uibvs_bt.record.plots import make_plots

NAMES = ["x", "y", "z"]
UNITS = ["counts", "counts", "counts"]


def _rows(path):
    with open(path, newline="") as f:
        return list(csv.reader(f))


def _synthetic_ticks(rec, n, leaf_switch=None, t0=0.0):
    """A helix towards (100, 50, 20) with shrinking error; two leaves."""
    for i in range(n):
        s = i / max(n - 1, 1)
        r = [100 * s, 50 * math.sin(3 * s), 20 * s * s]
        leaf = "point_servo" if leaf_switch is None or i < leaf_switch else "shadow_servo"
        rec.tick(t0 + 0.1 * i, i, leaf, r, [100.0, 0.0, 20.0], [1.0 + i, 2.0, 3.0, 4.0],
                 [0.0, 0.0, 0.0, 0.0], 50.0 * math.exp(-5 * s), 10.0 + i)


def test_full_synthetic_run(tmp_path):
    run_dir = new_run_dir(tmp_path, "stage calibration", clock=lambda: 0.0)
    with RunRecorder(run_dir, NAMES, UNITS, flush_every=7) as rec:
        rec.write_inputs({"tree": {"sequence": ["a", "b"]}}, {"robot": "sim_stage"},
                         {"seed": np.int64(3), "command_line": ["uibvs", "run", "t.yaml"]})
        rec.event(0.0, "root", "RUNNING")
        _synthetic_ticks(rec, 40, leaf_switch=25)
        rec.store("home", {"x": 100.0, "y": 7.0, "z": 20.0}, {k: "counts" for k in NAMES},
                  extra={"leaf": "store_joints"})
        rec.event(2.5, "point_servo", "SUCCESS", "converged")
        rec.store("corner", {"x": 10.0, "y": 1.0, "z": 2.0}, {k: "counts" for k in NAMES})
        rec.set_ground_truth({"points": {
            "home": {"values": {"x": 98.5, "y": 7.0, "z": 24.0}, "units": {"x": "counts"}},
            "elsewhere": {"values": {"x": 0.0}}}})
        rec.finish("succeeded", summary={"converged": True})

    for name in ("task.yaml", "rig.yaml", "meta.yaml", "ticks.csv", "events.jsonl",
                 "result.yaml", "ground_truth.yaml"):
        assert (run_dir / name).is_file(), name
    meta = yaml.safe_load((run_dir / "meta.yaml").read_text())
    assert meta["seed"] == 3 and meta["command_line"][0] == "uibvs"
    assert "start_time" in meta and "python" in meta["versions"]

    rows = _rows(run_dir / "ticks.csv")
    assert rows[0] == ["time_s", "tick", "leaf", "x_counts", "y_counts", "z_counts",
                       "target_x_counts", "target_y_counts", "target_z_counts",
                       "error_px", "error_deg", "condition", "features", "goal"]
    assert len(rows) == 41
    assert rows[1][rows[0].index("features")] == "1.0 2.0 3.0 4.0"

    events = [json.loads(line) for line in (run_dir / "events.jsonl").read_text().splitlines()]
    assert events[1] == {"time_s": 2.5, "node": "point_servo", "status": "SUCCESS",
                         "message": "converged"}

    result = yaml.safe_load((run_dir / "result.yaml").read_text())
    assert result["status"] == "succeeded" and result["reason"] == ""
    assert list(result["stored"]) == ["home", "corner"]
    home = result["stored"]["home"]
    assert home["values"] == {"x": 100.0, "y": 7.0, "z": 20.0}
    assert home["units"]["z"] == "counts"
    assert home["leaf"] == "store_joints"
    assert home["time_s"] == pytest.approx(3.9)   # time of the latest tick
    assert result["summary"]["ticks"] == 40 and result["summary"]["converged"] is True
    assert result["summary"]["duration_s"] >= 0
    assert "plot_error" not in result["summary"]

    for png in ("trajectory.png", "velocity.png", "error.png"):
        p = run_dir / "plots" / png
        assert p.is_file() and p.stat().st_size > 1000, png
        assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert sorted(result["summary"]["plots"]) == ["plots/error.png", "plots/trajectory.png",
                                                  "plots/velocity.png"]

    run = load_run(run_dir)
    assert run.n_ticks == 40 and run.ticks["tick"].dtype.kind == "i"
    np.testing.assert_allclose(run.ticks["x_counts"][-1], 100.0)
    assert run.ticks["leaf"][24:26] == ["point_servo", "shadow_servo"]
    assert run.coordinates == dict(zip(NAMES, UNITS))

    text = summarize(run_dir)
    assert "status:   succeeded" in text and "ticks:    40" in text
    assert "home: x=100 counts, y=7 counts, z=20 counts" in text
    # stored - truth: dx = +1.5, dy = 0, dz = -4, norm = sqrt(1.5^2 + 16), 3 significant digits
    assert f"stored - truth[home]: distance {math.hypot(1.5, 4.0):.3g} counts (x +1.5, y +0, z -4)" in text
    assert text.count("stored - truth") == 1   # "corner" has no truth, and the summary says so
    assert "no ground truth for: corner (truth is matched by the stored label" in text


def test_keyboard_interrupt_mid_run_keeps_everything(tmp_path):
    run_dir = tmp_path / "run"
    with pytest.raises(KeyboardInterrupt):
        with RunRecorder(run_dir, NAMES, UNITS, flush_every=1000) as rec:
            _synthetic_ticks(rec, 30)
            rec.store("home", {"x": 1.0, "y": 2.0, "z": 3.0}, dict(zip(NAMES, UNITS)))
            _synthetic_ticks(rec, 12, t0=3.0)
            rec.store("tip", {"x": 4.0, "y": 5.0, "z": 6.0}, dict(zip(NAMES, UNITS)))
            rec.tick(9.9, 99, "point_servo", [1, 2, 3], None, None, None, None, None)
            raise KeyboardInterrupt
    result = yaml.safe_load((run_dir / "result.yaml").read_text())
    assert result["status"] == "interrupted"
    assert result["reason"] == "KeyboardInterrupt()"
    assert list(result["stored"]) == ["home", "tip"]
    assert result["stored"]["tip"]["values"] == {"x": 4.0, "y": 5.0, "z": 6.0}
    assert len(_rows(run_dir / "ticks.csv")) == 1 + 30 + 12 + 1
    assert result["summary"]["ticks"] == 43


def test_results_are_on_disk_before_the_run_ends(tmp_path):
    """A process killed without any cleanup still leaves stored results and flushed ticks."""
    rec = RunRecorder(tmp_path / "run", NAMES, UNITS, flush_every=5)
    assert yaml.safe_load((tmp_path / "run" / "result.yaml").read_text())["status"] == "running"
    _synthetic_ticks(rec, 12)
    rec.store("home", {"x": 1.0}, {"x": "counts"})
    rec.event(1.0, "root", "RUNNING")
    run = load_run(tmp_path / "run")   # read while the recorder is still open
    assert run.result["status"] == "running"
    assert list(run.result["stored"]) == ["home"]
    assert run.n_ticks == 10            # two full buffers flushed, two rows still buffered
    assert len(run.events) == 1
    rec.close()
    run = load_run(tmp_path / "run")
    assert run.n_ticks == 12
    assert run.result["status"] == "interrupted"
    assert run.result["reason"] == "closed before the run finished"
    assert not (tmp_path / "run" / "plots").exists()


def test_error_inside_context_is_recorded_and_propagates(tmp_path):
    with pytest.raises(ZeroDivisionError):
        with RunRecorder(tmp_path / "run", ["q"], ["rad"]) as rec:
            rec.tick(0.0, 0, "servo", [0.1], None, None, None, None, None)
            1 / 0
    result = yaml.safe_load((tmp_path / "run" / "result.yaml").read_text())
    assert result["status"] == "error" and "ZeroDivisionError" in result["reason"]


def test_refuses_non_empty_folder(tmp_path):
    run_dir = tmp_path / "old"
    run_dir.mkdir()
    (run_dir / "result.yaml").write_text("status: succeeded\n")
    with pytest.raises(FileExistsError, match="old"):
        RunRecorder(run_dir, NAMES, UNITS)
    assert (run_dir / "result.yaml").read_text() == "status: succeeded\n"
    RunRecorder(tmp_path / "empty" / "nested", NAMES, UNITS).close()   # parents are created


def test_duplicate_store_labels_are_kept(tmp_path):
    rec = RunRecorder(tmp_path / "run", NAMES, UNITS)
    labels = [rec.store("home", {"x": float(i)}, {"x": "counts"}, time_s=i) for i in range(3)]
    assert labels == ["home", "home#2", "home#3"]
    rec.finish("succeeded", plots=False)
    stored = load_run(tmp_path / "run").result["stored"]
    assert {k: v["values"]["x"] for k, v in stored.items()} == {"home": 0.0, "home#2": 1.0,
                                                                 "home#3": 2.0}
    assert stored["home#3"]["time_s"] == 2.0


def test_finish_is_idempotent(tmp_path):
    rec = RunRecorder(tmp_path / "run", NAMES, UNITS)
    rec.tick(0.0, 0, "servo", [0, 0, 0], None, None, None, None, None)
    rec.finish("failed", "stalled", plots=False)
    rec.finish("succeeded", "second call", plots=False)
    rec.close()
    assert rec.result["status"] == "failed" and rec.result["reason"] == "stalled"
    assert load_run(tmp_path / "run").result["reason"] == "stalled"
    with pytest.raises(RuntimeError):
        rec.tick(1.0, 1, "servo", [0, 0, 0], None, None, None, None, None)
    with pytest.raises(ValueError):
        RunRecorder(tmp_path / "other", NAMES, UNITS).finish("done")


def test_result_property_is_a_copy(tmp_path):
    rec = RunRecorder(tmp_path / "run", NAMES, UNITS)
    rec.store("home", {"x": 1.0}, {"x": "counts"})
    rec.result["stored"].clear()
    assert "home" in rec.result["stored"]
    rec.close()


def test_new_run_dir_never_reuses_a_folder(tmp_path):
    clock = lambda: 1_700_000_000.0  # noqa: E731 - same second for every call
    dirs = [new_run_dir(tmp_path, "screw/drive", clock=clock) for _ in range(3)]
    assert len(set(dirs)) == 3 and all(d.is_dir() and d.parent == tmp_path for d in dirs)
    assert dirs[0].name.startswith("screw_drive-2023")
    assert dirs[1].name == dirs[0].name + "-2" and dirs[2].name == dirs[0].name + "-3"
    (tmp_path / (dirs[0].name + "-4")).mkdir()      # a folder made by someone else
    assert new_run_dir(tmp_path, "screw/drive", clock=clock).name == dirs[0].name + "-5"


def test_ticks_with_none_values(tmp_path):
    rec = RunRecorder(tmp_path / "run", ["x", "y"], ["mm", ""])
    rec.tick(0.0, 0, "detect_goal", [1.0, 2.0], None, None, None, None, None)
    rec.tick(0.1, 1, "point_servo", [1.5, 2.5], [3.0, 4.0], [10.0, 20.0], [11.0, 21.0], 1.4, 2.0)
    rec.finish("succeeded", plots=False)
    rows = _rows(tmp_path / "run" / "ticks.csv")
    assert rows[0][3:7] == ["x_mm", "y", "target_x_mm", "target_y"]
    assert rows[1][5:] == ["", "", "", "", "", "", ""]
    run = load_run(tmp_path / "run")
    assert np.isnan(run.ticks["target_x_mm"][0]) and run.ticks["target_x_mm"][1] == 3.0
    assert np.isnan(run.ticks["error_px"][0]) and run.ticks["error_px"][1] == 1.4
    assert run.ticks["features"] == ["", "10.0 20.0"]
    # fewer than three coordinates, missing errors: plots still work
    made = make_plots(tmp_path / "run")
    assert [p.name for p in made] == ["trajectory.png", "velocity.png", "error.png"]


def test_empty_run_and_plot_failure_do_not_lose_records(tmp_path, monkeypatch):
    rec = RunRecorder(tmp_path / "empty", NAMES, UNITS)
    assert make_plots(tmp_path / "empty") == []
    rec.finish("failed", "no goal detected")   # plots=True with zero ticks: no crash
    assert load_run(tmp_path / "empty").result["summary"]["plots"] == []
    assert "nothing" in summarize(tmp_path / "empty")

    import uibvs_bt.record.plots as plots

    def boom(run, out):
        raise OSError("disk full")
    monkeypatch.setattr(plots, "_velocity", boom)
    rec = RunRecorder(tmp_path / "broken", NAMES, UNITS)
    _synthetic_ticks(rec, 5)
    rec.store("home", {"x": 1.0}, {"x": "counts"})
    rec.finish("succeeded")
    result = load_run(tmp_path / "broken").result
    assert result["status"] == "succeeded" and "home" in result["stored"]
    assert "disk full" in result["summary"]["plot_error"]
    assert (tmp_path / "broken" / "plots" / "error.png").is_file()   # other plots still made


def test_damaged_last_line_is_skipped(tmp_path):
    rec = RunRecorder(tmp_path / "run", NAMES, UNITS)
    _synthetic_ticks(rec, 3)
    rec.event(0.0, "root", "RUNNING")
    rec.finish("succeeded", plots=False)
    with open(tmp_path / "run" / "ticks.csv", "a") as f:
        f.write("0.4,4,point_servo,1.0")            # a row cut short by a killed process
    with open(tmp_path / "run" / "events.jsonl", "a") as f:
        f.write('{"time_s": 1.0, "no')
    run = load_run(tmp_path / "run")
    assert run.n_ticks == 3 and run.skipped_rows == 1 and len(run.events) == 1


def test_report_on_a_folder_of_runs_lists_them(capsys, tmp_path):
    from pathlib import Path
    from uibvs_bt.cli import main
    task = str(Path(__file__).resolve().parents[1] / "tasks" / "calibrate_points.yaml")
    for seed in (1, 2):
        main(["run", task, "--seed", str(seed), "--out", str(tmp_path), "--quiet", "--max-ticks", "5"])
    capsys.readouterr()
    assert main(["report", str(tmp_path)]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].split() == ["run", "started", "status", "task", "rig", "result"]
    rows = [x for x in lines[1:] if x.strip()]
    assert len(rows) == 2 and all("failed" in r and "calibrate_points.yaml" in r and "tick budget" in r
                                  for r in rows)
    empty = tmp_path / "empty"
    empty.mkdir()
    assert main(["report", str(empty)]) == 2
