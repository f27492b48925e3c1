"""Tasks run end to end on the projective rigs through the CLI/runner, checked against ground truth;
Ctrl-C stops the robot and keeps the records; the run folder is readable after a failure."""
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml

from uibvs_bt import cli
from uibvs_bt.registry import default_registry
from uibvs_bt.rig import load_rig
from uibvs_bt.runner import run_task
from uibvs_bt.tree.spec import load_task

ROOT = Path(__file__).resolve().parents[1]
TASKS, RIGS = ROOT / "tasks", ROOT / "rigs"


def run(task, rig=None, seed=0, tmp=None, sets=(), **kw):
    reg = default_registry()
    rig_spec = load_rig(rig or RIGS / "projective_stage.yaml", reg,
                        {k[4:]: v for k, v in sets if k.startswith("rig.")})
    spec = load_task(task, reg, rig_spec.roles(), {k: v for k, v in sets if not k.startswith("rig.")})
    seen = {}

    def grab(tick, ctx):
        seen.setdefault("world", ctx.rig.robot.world)
    result = run_task(spec, rig_spec, reg, out=tmp, seed=seed, progress=None, on_tick=grab, **kw)
    return result, seen["world"]


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_calibration_task_matches_ground_truth(tmp_path, seed):
    result, world = run(TASKS / "calibrate_points.yaml", seed=seed, tmp=tmp_path)
    assert result.status == "succeeded", result.reason
    stored = yaml.safe_load((result.run_dir / "result.yaml").read_text())["stored"]
    truth = yaml.safe_load((result.run_dir / "ground_truth.yaml").read_text())["points"]
    assert set(stored) == {"home", "blade", "tray"}
    stage = world.robot
    for label in stored:
        got = np.array([stored[label]["values"][a] for a in "xyz"])
        want = np.array([truth[label]["values"][a] for a in "xyz"])
        assert stored[label]["units"] == {"x": "counts", "y": "counts", "z": "counts"}
        err_mm = np.linalg.norm(stage.tip_world(got) - stage.tip_world(want))
        # the 3D length that the servo tolerance (0.5 px per camera) spans at the goal's depth
        goal_w = np.array(truth[label]["world_mm"])
        span_mm = max(0.5 * c.depth(goal_w) / c.fx for c in world.cameras.values())
        assert err_mm < 2 * span_mm, (label, err_mm, span_mm)


def test_orientation_then_position_task_on_ur10(tmp_path):
    result, world = run(TASKS / "align_screwdriver.yaml", RIGS / "projective_ur10.yaml", tmp=tmp_path)
    assert result.status == "succeeded", result.reason
    truth = world.ground_truth()["screws"]["screw1"]
    arm = world.robot
    tip_err = np.linalg.norm(arm.tip_world() - np.array(truth["head_mm"]))
    axis_err = np.degrees(np.arccos(np.clip(-arm.tool_axis_world() @ np.array(truth["axis"]), -1, 1)))
    assert tip_err < 0.5 and axis_err < 0.5, (tip_err, axis_err)


def test_run_folder_contents_and_plots(tmp_path):
    result, _ = run(TASKS / "calibrate_points.yaml", tmp=tmp_path)
    d = result.run_dir
    for name in ("task.yaml", "rig.yaml", "meta.yaml", "result.yaml", "ticks.csv", "events.jsonl",
                 "ground_truth.yaml", "plots/trajectory.png", "plots/velocity.png", "plots/error.png"):
        assert (d / name).is_file() and (d / name).stat().st_size > 0, name
    header = (d / "ticks.csv").read_text().splitlines()[0].split(",")
    for col in ("time_s", "x_counts", "target_x_counts", "error_px", "condition", "features", "goal", "leaf"):
        assert col in header
    rows = (d / "ticks.csv").read_text().splitlines()
    assert len(rows) == result.ticks + 1
    task = yaml.safe_load((d / "task.yaml").read_text())
    assert task["task"] == "calibrate_points" and "sequence" in task["tree"]


def test_failed_run_still_leaves_readable_folder(tmp_path):
    # a tick budget far too small: the tree is halted half-way and the folder is still complete
    result, _ = run(TASKS / "calibrate_points.yaml", tmp=tmp_path, max_ticks=60)
    assert result.status == "failed" and "tick budget" in result.reason
    res = yaml.safe_load((result.run_dir / "result.yaml").read_text())
    assert res["status"] == "failed"
    events = [json.loads(x) for x in (result.run_dir / "events.jsonl").read_text().splitlines()]
    assert any(e["node"] == "robot" and e["status"] == "STOP" for e in events)


def test_same_task_runs_on_another_rig_configuration(tmp_path):
    result, _ = run(TASKS / "calibrate_points.yaml", tmp=tmp_path, seed=5,
                    sets=[("rig.robot.params.noise_px", 0.3), ("rig.robot.params.camera_angle_deg", 60)])
    assert result.status == "succeeded", result.reason


def test_cli_run_exit_codes(tmp_path, capsys):
    assert cli.main(["run", str(TASKS / "calibrate_points.yaml"), "--out", str(tmp_path), "--quiet",
                     "--seed", "0"]) == 0
    out = capsys.readouterr().out
    assert "succeeded" in out and "stored - truth[home]" in out
    assert cli.main(["run", str(TASKS / "calibrate_points.yaml"), "--out", str(tmp_path), "--quiet",
                     "--seed", "0", "--max-ticks", "30"]) == 1
    assert cli.main(["run", str(TASKS / "calibrate_points.yaml"), "--out", str(tmp_path), "--quiet",
                     "--set", "tolerance_pxx=1"]) == 2
    assert "did you mean 'tolerance_px'" in capsys.readouterr().err


def test_cli_report(tmp_path, capsys):
    result, _ = run(TASKS / "calibrate_points.yaml", tmp=tmp_path)
    capsys.readouterr()
    assert cli.main(["report", str(result.run_dir)]) == 0
    assert "home" in capsys.readouterr().out
    assert cli.main(["report", str(tmp_path / "nope")]) == 2


def test_sigint_stops_robot_and_keeps_records(tmp_path):
    """Ctrl-C during a servo: robot stop issued, records written, exit code 130."""
    cmd = [sys.executable, "-m", "uibvs_bt.cli", "run", str(TASKS / "calibrate_points.yaml"),
           "--out", str(tmp_path), "--quiet", "--set", "rig.robot.params.realtime_factor=1.0"]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    events = None
    while time.monotonic() < deadline:          # wait until the point servo is running
        found = list(tmp_path.glob("*/events.jsonl"))
        if found and '"node": "point_servo", "status": "RUNNING"' in found[0].read_text():
            events = found[0]
            break
        time.sleep(0.05)
    assert events is not None, "the servo never started"
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, (out, err)
    run_dir = events.parent
    res = yaml.safe_load((run_dir / "result.yaml").read_text())
    assert res["status"] == "interrupted"
    lines = [json.loads(x) for x in events.read_text().splitlines()]
    assert any(e["node"] == "robot" and e["status"] == "STOP" for e in lines)
    # the halted servo leaf was invalidated (py_trees stop → terminate → robot.stop)
    assert any(e["node"] == "point_servo" and e["status"] == "INVALID" for e in lines)
    assert len((run_dir / "ticks.csv").read_text().splitlines()) > 10


def _tray_task(tmp_path, servo: str):
    from uibvs_sim.worlds.projective import stage_world
    truth = stage_world(seed=4).ground_truth()
    above = truth["tray_above_counts"]["values"]
    task = tmp_path / "tray.yaml"
    task.write_text(f"""
task: tray_surface
tree:
  sequence:
    children:
      - move_to: {{target: {{x: {above['x']}, y: {above['y']}, z: {above['z']}}}}}
      - shadow_servo: {{tool: forceps_tip, shadow: tip_shadow, camera: side, axis: z, {servo}}}
      - store_joints: {{label: tray, axes: [z]}}
""")
    return task, truth


def test_shadow_servo_finds_the_tray_surface(tmp_path):
    """1-DoF servo on the tip-to-shadow distance in the side view stops at the tray (projective)."""
    task, truth = _tray_task(tmp_path, "tolerance_px: 0.2")
    result, world = run(task, seed=4, tmp=tmp_path)
    assert result.status == "succeeded", result.reason
    z = result.stored["tray"]["values"]["z"]
    assert result.stored["tray"]["units"] == {"z": "counts"}
    # 0.2 px in the side view at ~150 mm ≈ 10 µm ≈ 20 counts
    assert abs(z - truth["tray_z_counts"]) < 40, (z, truth["tray_z_counts"])


def test_shadow_servo_stops_short_and_extrapolates_to_the_tray(tmp_path):
    """stop_px: servo down to 8 px, then one move to where the line fitted to the descent's
    distances reaches zero; ends as close to the tray as servoing all the way."""
    task, truth = _tray_task(tmp_path, "tolerance_px: 0.2, stop_px: 8")
    result, world = run(task, seed=4, tmp=tmp_path)
    assert result.status == "succeeded", result.reason
    assert abs(result.stored["tray"]["values"]["z"] - truth["tray_z_counts"]) < 40


def test_shadow_servo_refuses_a_final_move_beyond_its_limit(tmp_path):
    task, truth = _tray_task(tmp_path, "tolerance_px: 0.2, stop_px: 8, max_final_move: 10")
    result, world = run(task, seed=4, tmp=tmp_path)
    assert result.status == "failed"
    assert "exceeds max_final_move=10" in result.reason
    assert "tray" not in result.stored


def test_timeout_halts_the_servo_and_stops_the_robot(tmp_path):
    """A timeout decorator (rig clock) halts a running servo; the halted leaf stops the robot."""
    task = tmp_path / "timeout.yaml"
    task.write_text("""
task: timeout
tree:
  sequence:
    children:
      - detect: {detector: cone_vertex, output: "{goal}"}
      - timeout:
          seconds: 1.0
          child: {point_servo: {tool: forceps_tip, goal: "{goal}", speed: 500}}
""")
    reg = default_registry()
    rig_spec = load_rig(RIGS / "projective_stage.yaml", reg)
    stops = []

    def spy(tick, ctx):                 # count the robot stops the leaves issue
        robot = ctx.rig.robot
        if not hasattr(robot, "_spied"):
            real = robot.stop
            robot._spied = True
            robot.stop = lambda: (stops.append(tick), real())[1]
    result = run_task(load_task(task, reg, rig_spec.roles()), rig_spec, reg, out=tmp_path,
                      progress=None, on_tick=spy, seed=0)
    assert result.status == "failed"
    events = [json.loads(x) for x in (result.run_dir / "events.jsonl").read_text().splitlines()]
    assert any(e["node"] == "timeout" and e["status"] == "FAILURE" for e in events)
    assert any(e["node"] == "point_servo" and e["status"] == "INVALID" for e in events)
    assert stops, "the halted servo did not stop the robot"
    assert 1.0 < result.sim_time_s < 2.0


def test_progress_piped_into_a_log_is_plain_periodic_lines_and_quiet_is_silent():
    """No carriage returns in a log: one plain line per period; a terminal gets rich's live line."""
    import io
    from uibvs_bt.runner import Progress
    log = io.StringIO()
    bar = Progress(log, plain_every_s=0.0)
    for tick in range(1, 4):
        bar.update(tick, tick / 30, "servo home", 3.2 / tick)
    bar.close()
    lines = log.getvalue().splitlines()
    assert "\r" not in log.getvalue() and len(lines) == 3
    assert lines[0].startswith("tick 1  sim 0.03 s") and "servo home  error 3.20 px" in lines[0]
    slow = io.StringIO()
    bar = Progress(slow)                      # piped, default period: the first update only
    for tick in range(1, 50):
        bar.update(tick, tick / 30, "servo home", None)
    assert len(slow.getvalue().splitlines()) == 1 and "error -" in slow.getvalue()
    Progress(None).update(1, 0.0, "x", 1.0)  # --quiet: nothing, no error

    class Terminal(io.StringIO):
        def isatty(self):
            return True
    tty = Terminal()
    bar = Progress(tty, every_s=0.0)
    bar.update(1, 0.0, "servo home", 1.5)
    bar.close()
    assert "servo home" in tty.getvalue() and "error 1.50 px" in tty.getvalue()
