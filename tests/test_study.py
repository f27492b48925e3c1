"""The study runner (experiments/study.py): the results store, resuming an interrupted study
without re-running what finished, one folder one study, grids and study files, progress lines, and
on Ray (the `cluster` extra): the same table with 2 workers as with 1, and a worker that dies is
retried, then stored as an infrastructure failure that the next resume runs again."""
import csv
import io
import json
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

import study_doubles
from uibvs_bt.cli import study_file_argv
from uibvs_experiments.study import (Progress, Run, Store, StudyError, execute_run, parse_grid, run_study, safe_key,
                                     unpack, with_grid)

ROOT = Path(__file__).resolve().parents[1]
TESTS = Path(__file__).resolve().parent


def calls(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.glob("*-*")) if folder.is_dir() else []


def rows(out: Path) -> list[dict]:
    return list(csv.DictReader((out / "results.csv").open()))


def test_store_round_trips_values_and_drops_a_row_cut_short(tmp_path):
    store = Store(tmp_path / "results.csv", ["key", "x", "nan", "none", "flag", "items", "text"])
    row = {"key": "a", "x": 0.1 + 0.2, "nan": math.nan, "none": None, "flag": True, "items": {"p": [1, 2.5]},
           "text": 'with, comma "and" quotes'}
    back = store.append(row)
    assert back["x"] == 0.1 + 0.2 and math.isnan(back["nan"]) and back["none"] is None and back["flag"] is True
    assert back["items"] == {"p": [1, 2.5]} and back["text"] == row["text"]
    with (tmp_path / "results.csv").open("a") as f:
        f.write("b,1.0,2.0")                       # killed half-way through a row
    loaded = store.load()
    assert list(loaded) == ["a"] and {k: v for k, v in loaded["a"].items() if k != "nan"} == \
        {k: v for k, v in back.items() if k != "nan"} and math.isnan(loaded["a"]["nan"])
    assert (tmp_path / "results.csv").read_text().endswith("\n")      # the torn row is gone
    with pytest.raises(StudyError, match="another version of the study"):
        Store(tmp_path / "results.csv", ["key", "y"]).load()


def test_an_interrupted_study_resumes_without_running_what_finished(tmp_path):
    out, c = tmp_path / "study", tmp_path / "calls"
    study = study_doubles.make(c, range(5), {3: "interrupt"})
    assert run_study(study, out, workers=1, live=False) == 130
    assert [r["key"] for r in rows(out)] == ["seed000", "seed001", "seed002"]     # seed 3 left no row
    assert calls(c) == ["0-0", "1-0", "2-0", "3-0"]
    assert "| 2 | succeeded | 0.2 |" in (out / "table.md").read_text()          # tables of what finished
    assert run_study(study_doubles.make(c, range(5)), out, workers=1, live=False) == 0
    assert calls(c) == ["0-0", "1-0", "2-0", "3-0", "3-1", "4-0"]                # only 3 and 4 ran again
    assert [r["key"] for r in rows(out)] == [f"seed00{i}" for i in range(5)]
    assert (out / "runs" / "seed003" / "result.yaml").is_file()
    # the same study in one go gives the same table
    fresh = tmp_path / "fresh"
    assert run_study(study_doubles.make(tmp_path / "calls2", range(5)), fresh, workers=1, live=False) == 0
    assert (fresh / "table.md").read_text() == (out / "table.md").read_text()
    # asking again runs nothing; asking for more seeds runs only the new ones
    assert run_study(study_doubles.make(c, range(7)), out, workers=1, live=False) == 0
    assert calls(c)[-2:] == ["5-0", "6-0"] and len(calls(c)) == 8


def test_a_folder_holds_one_study(tmp_path):
    out = tmp_path / "study"
    assert run_study(study_doubles.make(tmp_path / "c", range(1)), out, workers=1, live=False) == 0
    other = study_doubles.make(tmp_path / "other_calls", range(1))
    with pytest.raises(StudyError, match="holds another study .*calls"):
        run_study(other, out, workers=1, live=False)
    with pytest.raises(StudyError, match="holds another study"):
        run_study(study_doubles.make(tmp_path / "c", range(1), name="other"), out, workers=1, live=False)


def test_a_run_that_raises_is_stored_as_an_error_and_fails_the_study(tmp_path):
    out = tmp_path / "study"
    study = study_doubles.make(tmp_path / "c", range(3), {1: "raise", 2: "fail"})
    assert run_study(study, out, workers=1, live=False) == 1
    r = {x["key"]: x for x in rows(out)}
    assert r["seed001"]["runner"] == "error" and "ValueError: a bug in the study" in r["seed001"]["error"]
    assert r["seed001"]["seed"] == "1"                   # the run's parameters are kept
    assert r["seed002"]["runner"] == "ok" and r["seed002"]["status"] == "failed"
    assert r["seed000"]["status"] == "succeeded" and float(r["seed000"]["wall_s"]) >= 0


def test_grid_points_multiply_the_runs_and_get_a_section_each(tmp_path):
    assert parse_grid(["scale=1,2", "rig.robot.params.noise_std=0.5"]) == {
        "scale": [1, 2], "rig.robot.params.noise_std": [0.5]}
    with pytest.raises(StudyError):
        parse_grid(["scale"])
    runs = with_grid([Run("seed000", {"seed": 0}), Run("seed001", {"seed": 1})], {"scale": [1, 2]})
    assert [r.key for r in runs] == ["scale=1_seed000", "scale=1_seed001", "scale=2_seed000", "scale=2_seed001"]
    assert runs[2].params == {"seed": 0, "grid": {"scale": 2}}
    assert safe_key("a b/c[1]") == "a_b_c_1"
    study = study_doubles.make(tmp_path / "c", range(2))
    study.runs = runs
    assert run_study(study, tmp_path / "study", workers=1, live=False) == 0
    table = (tmp_path / "study" / "table.md").read_text()
    assert "## `scale=1`" in table and "## `scale=2`" in table and "| 1 | succeeded | 0.2 |" in table
    assert json.loads(rows(tmp_path / "study")[3]["grid"]) == {"scale": 2}


def test_a_study_file_is_the_command_line(tmp_path):
    f = tmp_path / "sweep.yaml"
    f.write_text("study: exp1\nruns: 3\nspeeds: [1, 2]\nbump: true\nworkers: 2\n"
                 "set: [tolerance_px=0.5]\ngrid: {rig.robot.params.noise_std: [0, 1.5]}\n")
    name, argv = study_file_argv(f)
    assert name == "exp1"
    assert argv == ["--runs", "3", "--speeds", "1", "2", "--bump", "--workers", "2", "--set", "tolerance_px=0.5",
                    "--grid", "rig.robot.params.noise_std=0,1.5"]
    (tmp_path / "bad.yaml").write_text("runs: 3\n")
    with pytest.raises(ValueError, match="study: NAME"):
        study_file_argv(tmp_path / "bad.yaml")


def test_progress_lines_when_piped_say_done_total_failures_and_eta():
    stream = io.StringIO()
    p = Progress(total=4, done=1, live=False, every_s=3600, stream=stream)
    p.update("seed001: succeeded", failed=False, lost=False)       # first line: printed
    p.update("seed002: succeeded", failed=False, lost=False)       # within every_s: quiet
    p.update("seed003: failed — goal not seen", failed=True, lost=False)    # failures always, and the last
    lines = stream.getvalue().splitlines()
    assert len(lines) == 2
    assert lines[0].startswith("[2/4 runs, 0 failed, ETA ") and lines[0].endswith("seed001: succeeded")
    assert lines[1].startswith("[4/4 runs, 1 failed") and "goal not seen" in lines[1]


def test_a_run_on_another_node_sends_its_run_folder_back_packed(tmp_path):
    """What a worker on another node does (no shared file system): the folder travels in the result."""
    study = study_doubles.make(tmp_path / "calls", [7])
    out = tmp_path / "study"
    row, packed = execute_run(study.execute, study.settings, study.runs[0], str(out), True, driver_node="elsewhere")
    assert row["runner"] == "ok" and row["run_dir"] == "runs/seed007" and packed
    assert not (out / "runs").exists()                     # nothing written where the driver's folder is
    unpack(packed, out)
    assert (out / "runs" / "seed007" / "result.yaml").read_text() == "seed: 7\n"
    row, packed = execute_run(study.execute, study.settings, study.runs[0], str(out), False, driver_node="elsewhere")
    assert packed is None and row.get("run_dir") is None   # runs not kept: nothing sent


def test_the_live_bar_counts_runs_and_prints_failures_above_it():
    stream = io.StringIO()
    p = Progress(total=3, done=0, live=True, stream=stream)
    p.update("seed000: succeeded", failed=False, lost=False)
    p.update("seed001: failed — goal not seen by side", failed=True, lost=False)
    p.update("seed002: succeeded", failed=False, lost=False)
    p.close()
    text = stream.getvalue()
    assert "seed001: failed — goal not seen by side" in text and "seed000" not in text
    assert "3/3" in text and "1 failed" in text


# -- on Ray ------------------------------------------------------------------------------------------------
ray = pytest.importorskip("ray", reason="the `cluster` extra (Ray) is not installed")


def _uibvs(*args, timeout=420, env=None):
    """The CLI in its own process (its own local Ray, shut down when it ends), bounded in time."""
    e = {**os.environ, "PYTHONPATH": os.pathsep.join([str(TESTS), os.environ.get("PYTHONPATH", "")]),
         **(env or {})}
    return subprocess.run([sys.executable, "-m", "uibvs_bt.cli", *args], capture_output=True, text=True,
                          timeout=timeout, env=e, cwd=ROOT)


def _doubles(*args, timeout=240):
    e = {**os.environ, "PYTHONPATH": os.pathsep.join([str(TESTS), os.environ.get("PYTHONPATH", "")])}
    return subprocess.run([sys.executable, str(TESTS / "study_doubles.py"), *args], capture_output=True, text=True,
                          timeout=timeout, env=e, cwd=ROOT)


def test_exp2_gives_the_same_table_on_two_ray_workers_as_in_one_process(tmp_path):
    """Projective cameras on the rendered cell with ground-truth detectors: three runs at three angles."""
    common = ["study", "exp2", "--rig", "rigs/screwcell_rendered_truth.yaml", "--angles", "60", "90", "120",
              "--runs", "1", "--form", "signed", "--set", "rig.cameras.overhead.plugin=projective",
              "--set", "rig.cameras.side.plugin=projective"]
    one = _uibvs(*common, "--workers", "1", "--out", str(tmp_path / "one"))
    assert one.returncode == 0, one.stderr[-3000:]
    two = _uibvs(*common, "--workers", "2", "--out", str(tmp_path / "two"))
    assert two.returncode == 0, two.stderr[-3000:]
    assert "on Ray, 2 worker(s) on this machine" in two.stderr
    assert (tmp_path / "two" / "table.md").read_text() == (tmp_path / "one" / "table.md").read_text()
    timing = {"wall_s", "cpu_s"}
    a = [{k: v for k, v in r.items() if k not in timing} for r in rows(tmp_path / "one")]
    b = [{k: v for k, v in r.items() if k not in timing} for r in rows(tmp_path / "two")]
    assert sorted(a, key=lambda r: r["key"]) == sorted(b, key=lambda r: r["key"])
    for r in rows(tmp_path / "two"):                  # each run's own folder, written by the worker
        assert (tmp_path / "two" / r["run_dir"] / "final_state.yaml").is_file()


def test_a_dead_worker_is_retried_then_stored_as_infrastructure_and_run_again_on_resume(tmp_path):
    c, out = tmp_path / "calls", tmp_path / "study"
    args = ["--calls", str(c), "--seeds", "3", "--out", str(out), "--workers", "2", "--retries", "1"]
    res = _doubles(*args, "--behaviour", "1=die_once", "2=die")
    assert res.returncode == 1, res.stderr[-3000:]
    r = {x["key"]: x for x in rows(out)}
    assert r["seed000"]["runner"] == "ok" and r["seed000"]["attempts"] == "1"
    assert r["seed001"]["runner"] == "ok" and r["seed001"]["attempts"] == "2"      # died once, retried
    assert r["seed002"]["runner"] == "infrastructure" and r["seed002"]["attempts"] == "2"
    assert "attempt 1 lost" in res.stderr and "retrying" in res.stderr
    table = (out / "table.md").read_text()
    assert "| 2 |" not in table and "lost to infrastructure" in table and "seed002" in table
    assert calls(c) == ["0-0", "1-0", "1-1", "2-0", "2-1"]
    res = _doubles(*args)                               # the same command: only the lost run again
    assert res.returncode == 0, res.stderr[-3000:]
    assert calls(c) == ["0-0", "1-0", "1-1", "2-0", "2-1", "2-2"]
    assert "| 2 | succeeded | 0.2 |" in (out / "table.md").read_text()


def test_ctrl_c_on_a_ray_study_keeps_what_finished_and_the_same_command_resumes(tmp_path):
    c, out = tmp_path / "calls", tmp_path / "study"
    args = ["--calls", str(c), "--seeds", "8", "--out", str(out), "--workers", "2"]
    e = {**os.environ, "PYTHONPATH": os.pathsep.join([str(TESTS), os.environ.get("PYTHONPATH", "")])}
    proc = subprocess.Popen([sys.executable, str(TESTS / "study_doubles.py"), *args, "--behaviour",
                             *(f"{i}=slow" for i in range(8))], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, env=e, cwd=ROOT)
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and (not (out / "results.csv").is_file() or len(rows(out)) < 2):
            time.sleep(0.2)
        proc.send_signal(signal.SIGINT)
        _, err = proc.communicate(timeout=120)
    finally:
        proc.kill()
    assert proc.returncode == 130, err[-3000:]
    assert "interrupted" in err and "the same command runs the rest" in err
    done = {r["key"] for r in rows(out)}
    assert 2 <= len(done) < 8
    res = _doubles(*args)                              # resume: only what has no row runs
    assert res.returncode == 0, res.stderr[-3000:]
    assert {r["key"] for r in rows(out)} == {f"seed{i:03d}" for i in range(8)}
    for key in done:                                    # a finished run was not run again
        seed = int(key[4:])
        assert not (c / f"{seed}-1").exists(), key


def test_a_lost_node_s_run_is_retried_elsewhere_and_run_folders_come_back_from_other_nodes(tmp_path):
    """A cluster of two 1-CPU Ray nodes on this machine (own raylets, a head without CPUs, so every
    run is on a node that is not the driver's): one node is removed after two runs have finished."""
    c, out = tmp_path / "calls", tmp_path / "study"
    res = _doubles("--calls", str(c), "--seeds", "6", "--out", str(out), "--local-cluster", "2",
                   "--lose-node-after", "2", "--behaviour", *(f"{i}=slow" for i in range(6)))
    assert res.returncode == 0, res.stderr[-3000:]
    assert "removing a node" in res.stderr and "attempt 1 lost" in res.stderr
    got = rows(out)
    assert sorted(r["key"] for r in got) == [f"seed{i:03d}" for i in range(6)]
    assert {r["runner"] for r in got} == {"ok"} and any(r["attempts"] == "2" for r in got)
    for r in got:                                       # packed on the worker's node, unpacked here
        assert (out / r["run_dir"] / "result.yaml").read_text() == f"seed: {r['seed']}\n"
