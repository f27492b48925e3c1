"""EXP-2 screwdriving: the task's per-screw subtree aligns and drives a screw on rendered frames
(checked against ground truth), a misaligned bit is refused with the reason and drives nothing, the
task validates against its rigs, and the experiment command writes its table and results.

The truth-rig run (rigs/screwcell_rendered_truth.yaml without rendering: its detectors report the
ground-truth projections) measures task, servo and scene; the image-rig run measures all of it
with every feature found by image processing on rendered frames."""
import csv
import json
import re
from pathlib import Path

import numpy as np
import pytest
import yaml

from uibvs_bt import cli
from uibvs_bt.record import load_run
from uibvs_experiments import exp2
from uibvs_experiments.exp2 import (DEFAULT_TASK, IMAGE_RIG, ROOT, TRUTH_RIG, ScrewdrivingRun, ScrewResult, drive_once,
                            table_markdown)

PROJECTIVE_RIG = ROOT / "rigs" / "projective_ur10.yaml"


def one_screw_task(tmp_path: Path, screw: str, rig: Path) -> Path:
    """tasks/screwdriving.yaml with the tree cut down to its subtree for one screw."""
    doc = yaml.safe_load(DEFAULT_TASK.read_text())
    doc["task"] = f"screwdriving_{screw}"
    doc["rig"] = str(rig)
    doc["tree"] = {"subtree": {"use": "drive_screw", "with": {"screw": screw}}}
    path = tmp_path / f"drive_{screw}.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


def _distance_to_line(p, point_on_line, direction) -> float:
    d = np.asarray(p) - np.asarray(point_on_line)
    u = np.asarray(direction) / np.linalg.norm(direction)
    return float(np.linalg.norm(d - (d @ u) * u))


NO_RENDERING = {"cameras.overhead.plugin": "projective", "cameras.side.plugin": "projective"}


def test_screw_is_aligned_from_a_stand_off_on_its_axis_and_driven_home(tmp_path):
    """screw2 (tilted 20°) in the rendered cell with ground-truth detectors (not rendered: they do
    not look at images), 640×480, the task's tolerances: the aligned pose is within 1 mm / 1° of
    the ground truth (in fact well inside the screw model's 0.5 mm / 1° engagement), the stand-off
    lies on the screw axis 70 mm above the head (the band's lower end), and the screw goes home."""
    task = one_screw_task(tmp_path, "screw2", TRUTH_RIG)
    run = drive_once(task, TRUTH_RIG, seed=1, angle_deg=90, form="signed", out=tmp_path, extra_rig=NO_RENDERING)
    assert run.status == "succeeded", run.reason
    s = run.screws["screw2"]
    print(f"\nscrew2: tip {s.position_mm:.3f} mm, axis {s.angle_deg:.3f}° (after the far pass {s.far_angle_deg:.2f}°), "
          f"{run.ticks} ticks, {run.wall_s:.1f} s wall")
    assert s.aligned and s.position_mm <= 1.0 and s.angle_deg <= 1.0
    assert s.position_mm < 0.3
    assert s.far_angle_deg > 1.0 > 0.2 > s.angle_deg     # the pass with the tip on the head removes the far error
    assert s.driven and s.depth_mm == pytest.approx(4.5)
    assert not run.screws["screw1"].aligned and not run.screws["screw1"].driven
    # the run folder: both poses stored, the final state says screw2 went home
    stored = yaml.safe_load((Path(run.run_dir) / "result.yaml").read_text())["stored"]
    assert set(stored) == {"screw2", "screw2_driven"}
    truth = yaml.safe_load((Path(run.run_dir) / "ground_truth.yaml").read_text())["screws"]["screw2"]
    final = yaml.safe_load((Path(run.run_dir) / "final_state.yaml").read_text())["screws"]
    assert final["screw2"]["driven_home"] and final["screw1"]["depth_mm"] == 0.0
    drop = np.array([stored["screw2"]["values"][k] - stored["screw2_driven"]["values"][k] for k in "xyz"])
    np.testing.assert_allclose(drop, 4.5 * np.array(truth["axis"]), atol=0.05)   # fed along the screw axis
    # the stand-off (end of "back off") is on the screw axis, ~70 mm above the head (and the
    # experiment's metric says the same as the run folder)
    assert s.standoff_off_axis_mm < 1.0 and 65.0 < s.standoff_height_mm < 75.0
    # the approach is a point servo (straight in the images); the simulated arm brakes each tool
    # coordinate on its own, so a tilted screw's approach bows off the axis, but it comes in on it
    assert s.approach_off_axis_mm < 12.0 and s.approach_last5_off_axis_mm < 2.5
    data = load_run(run.run_dir)
    leaves = list(data.ticks["leaf"])
    i = max(k for k, leaf in enumerate(leaves) if leaf == "back off screw2")
    standoff = np.array([data.ticks[c][i] for c in ("x_mm", "y_mm", "z_mm")])
    head, axis = np.array(truth["head_mm"]), np.array(truth["axis"])
    assert _distance_to_line(standoff, head, axis) == pytest.approx(s.standoff_off_axis_mm)


def test_image_detectors_align_and_drive_a_screw_on_rendered_frames(tmp_path):
    """rigs/screwcell_rendered.yaml as the task runs it, every feature measured on rendered 640×480
    frames (tip, shaft axis, screw head and axis): the per-screw subtree aligns screw2 (tilted
    20°) within 1 mm / 1° of the ground truth, so the screw model engages and the screw goes home.
    (At 320×240 the screw axis is only good to ~1°, about the engagement tolerance.) ~2 minutes."""
    task = one_screw_task(tmp_path, "screw2", IMAGE_RIG)
    run = drive_once(task, IMAGE_RIG, seed=0, angle_deg=90, form="signed", out=tmp_path)
    s = run.screws["screw2"]
    print(f"\nimage rig screw2: tip {s.position_mm:.3f} mm, axis {s.angle_deg:.3f}°, {run.ticks} ticks, "
          f"{run.wall_s:.1f} s wall")
    assert run.status == "succeeded", run.reason
    assert run.image_size == [640, 480]
    assert s.aligned and s.position_mm <= 1.0 and s.angle_deg <= 1.0
    assert s.driven and s.depth_mm == pytest.approx(4.5)
    assert s.standoff_off_axis_mm < 2.0 and 60.0 < s.standoff_height_mm < 80.0


@pytest.mark.parametrize("offset, reason, low, high", [      # 3° of alpha tilt the axis by 3°·cos(beta)
    ({"alpha": 3.0}, r"turn screw1: axis (\d+\.\d+)° off screw1 \(tolerance 1°\)", 2.5, 3.1),
    ({"x": 2.0}, r"turn screw1: tip (\d+\.\d+) mm from screw1 head \(tolerance 0\.5 mm\)", 1.9, 2.1),
])
def test_misaligned_bit_is_refused_with_the_reason_and_drives_nothing(tmp_path, offset, reason, low, high):
    """Projective UR10 (screw model): aligned, then knocked off beyond the engagement tolerance."""
    doc = yaml.safe_load(DEFAULT_TASK.read_text())
    sub = doc["subtrees"]["drive_screw"]["tree"]["sequence"]["children"]
    turn = next(i for i, c in enumerate(sub) if "turn_screw" in c)
    sub.insert(turn, {"move_relative": {"name": "knock ${screw}", "offset": offset}})
    doc.update(task="misaligned", rig=str(PROJECTIVE_RIG),
               tree={"subtree": {"use": "drive_screw", "with": {"screw": "screw1"}}})
    task = tmp_path / "misaligned.yaml"
    task.write_text(yaml.safe_dump(doc, sort_keys=False))
    run = drive_once(task, PROJECTIVE_RIG, seed=0, angle_deg=90, form="signed", out=tmp_path)
    assert run.status == "failed"
    match = re.fullmatch(reason, run.reason)
    assert match and low <= float(match.group(1)) <= high, run.reason
    s = run.screws["screw1"]
    assert s.aligned and s.position_mm < 0.3 and s.angle_deg < 0.2     # it was aligned before the knock
    assert not s.driven and s.depth_mm == 0.0
    stored = yaml.safe_load((Path(run.run_dir) / "result.yaml").read_text())["stored"]
    assert "screw1" in stored and "screw1_driven" not in stored


def test_projective_ur10_plugin_has_the_screw_model_like_the_rendered_cell():
    from uibvs_bt.interfaces import RigContext, Robot, Spinner
    from uibvs_sim.plugins import ProjectiveUR10Robot
    from uibvs_sim.worlds.screws import ScrewDrivingWorld
    ctx = RigContext(seed=0)
    robot = ProjectiveUR10Robot({}, ctx)
    w = robot.world
    assert isinstance(w, ScrewDrivingWorld) and w.spin_drive == "bit"
    assert isinstance(robot, Robot) and isinstance(robot, Spinner)
    assert "mm from screw" in robot.spin_refusal()
    robot.spin(180.0)
    for _ in range(10):
        ctx.clock.wait_next()
    assert robot.spin_angle_deg() > 30.0 and not robot.is_settled()      # the bit turns, so not settled
    robot.stop()                                                           # stops the bit too
    for _ in range(15):
        ctx.clock.wait_next()
    assert robot.is_settled() and w.screw_states["screw1"].depth_mm == 0.0
    robot.command(w.screw_r("screw1"))
    for _ in range(300):
        ctx.clock.wait_next()
        if robot.is_settled():
            break
    assert robot.spin_refusal() == ""
    assert ProjectiveUR10Robot({"spin_drive": "wrist"}, RigContext(seed=0)).world.spin_drive == "wrist"


def test_screwdriving_task_validates_against_its_rigs(capsys):
    assert cli.main(["validate", str(DEFAULT_TASK)]) == 0
    assert cli.main(["validate", str(DEFAULT_TASK), "--rig", str(PROJECTIVE_RIG)]) == 0
    out = capsys.readouterr().out
    assert out.count(": ok") == 2 and "screwcell_rendered" in out
    # a rig without the screw detectors is refused, naming the missing role
    assert cli.main(["validate", str(DEFAULT_TASK), "--rig", str(ROOT / "rigs" / "projective_stage.yaml")]) == 2
    problems = capsys.readouterr()
    assert "the rig has no detector 'screw1_axis'" in problems.out + problems.err


def test_screw_detectors_are_told_each_screw_at_every_camera_angle():
    """The experiment's default rig is the task's (image detectors); at each camera angle its screw
    detectors get the scene's image position of their screw (90°: the rig file's own values)."""
    from uibvs_bt.tree.spec import task_rig_file
    assert task_rig_file(DEFAULT_TASK).resolve() == IMAGE_RIG
    rig_doc = yaml.safe_load(IMAGE_RIG.read_text())["detectors"]
    at90 = exp2.screw_hints(IMAGE_RIG, 90.0)
    assert set(at90) == {f"detectors.{n}.params.near" for n in rig_doc if n.startswith("screw")}
    for key, near in at90.items():
        given = rig_doc[key.split(".")[1]]["params"]["near"]
        for cam in ("overhead", "side"):
            assert np.allclose(near[cam], given[cam], atol=0.011), (key, cam)
    at30 = exp2.screw_hints(IMAGE_RIG, 30.0)
    assert at30["detectors.screw1_head.params.near"] == at30["detectors.screw1_axis.params.near"]
    assert at30["detectors.screw1_head.params.near"] != at90["detectors.screw1_head.params.near"]
    assert exp2.screw_hints(TRUTH_RIG, 30.0) == {}          # no `near` parameters: nothing to tell


def test_exp2_quick_run_writes_table_results_and_plots(tmp_path, capsys):
    out = tmp_path / "exp2"
    code = exp2.main(["--quick", "--rig", str(PROJECTIVE_RIG), "--form", "signed", "--out", str(out), "--workers", "1"])
    assert code == 0
    table = (out / "table.md").read_text()
    assert "| position (mm) |" in table and "| angle (deg) |" in table and "3/3 driven" in table
    assert "Failures: none" in table and "| 90° | signed | 1/1 |" in table
    doc = yaml.safe_load((out / "study.yaml").read_text())
    assert doc["settings"]["rig"] == "rigs/projective_ur10.yaml" and doc["settings"]["rig_choice"] == "given with --rig"
    (run,) = list(csv.DictReader((out / "results.csv").open()))
    assert run["key"] == "angle90-signed-seed0" and run["runner"] == "ok" and run["run_dir"] == "runs/angle90-signed-seed0"
    assert run["status"] == "succeeded" and run["screws_driven"] == "3" and json.loads(run["image_size"]) == [640, 480]
    screws = json.loads(run["screws"])
    for name in exp2.SCREWS:
        s = screws[name]
        assert s["aligned"] and s["driven"] and s["position_mm"] < 0.5 and s["angle_deg"] < 0.5
        assert float(run[f"{name}_position_mm"]) == s["position_mm"]
        assert s["ticks"]["align far"] > 0 and s["ticks"]["align near"] > 0
    for png in ("trajectory.png", "approach.png", "scatter.png"):
        assert (out / png).stat().st_size > 10_000, png
    assert (out / run["run_dir"] / "final_state.yaml").is_file()
    # --replot rebuilds the same table from results.csv without running
    (out / "table.md").unlink()
    assert exp2.main(["--replot", "--out", str(out)]) == 0
    assert (out / "table.md").read_text() == table
    # another seed on the same folder adds a run; other task settings are another study
    args = ["--quick", "--rig", str(PROJECTIVE_RIG), "--form", "signed", "--out", str(out), "--workers", "1"]
    assert exp2.main(args + ["--seed", "1", "--set", "tolerance_px=0.5"]) == 2
    assert "holds another study" in capsys.readouterr().err
    assert exp2.main(args + ["--seed", "1"]) == 0
    rows = list(csv.DictReader((out / "results.csv").open()))
    assert [r["seed"] for r in rows] == ["0", "1"] and "| 90° | signed | 2/2 |" in (out / "table.md").read_text()


def test_table_counts_failures_and_averages_only_aligned_screws():
    def screw(p, a, driven=True):
        return ScrewResult(aligned=True, position_mm=p, angle_deg=a, error_xyz_mm=[p, 0.0, 0.0], far_angle_deg=1.0,
                           driven=driven, depth_mm=4.5 if driven else 0.0, ticks={"align far": 100, "align near": 50})
    runs = [ScrewdrivingRun(i, 90.0, "signed", "succeeded", "", "", 1.0, 1.0, 1000, 10.0, [160, 120],
                            {"screw1": screw(0.1 * (i + 1), 0.2), "screw2": screw(0.3, 0.4), "screw3": screw(0.5, 0.6)})
            for i in range(2)]
    runs.append(ScrewdrivingRun(7, 90.0, "signed", "failed", "turn screw2: axis 1.5° off screw2 (tolerance 1°)",
                                "", 1.0, 1.0, 900, 9.0, [160, 120],
                                {"screw1": screw(0.2, 0.2), "screw2": screw(0.9, 1.5, driven=False),
                                 "screw3": ScrewResult()}))
    table = table_markdown(runs, [90.0], ["signed"])
    pos = next(line for line in table.splitlines() if line.startswith("| position (mm)"))
    vals = [0.1, 0.3, 0.5, 0.2, 0.3, 0.5, 0.2, 0.9]          # 8 aligned screws; screw3 of the failed run has none
    assert float(pos.split("|")[2]) == pytest.approx(np.mean(vals), abs=1e-4)
    assert float(pos.split("|")[3]) == pytest.approx(np.std(vals), abs=1e-4)
    assert "| screws | 7/9 driven | 2/3 runs ok |" in table
    assert "90°: 3/3, 3/3, 1/3" in table
    assert "| 90° | signed | 7 | 1/3 | turn screw2: axis 1.5° off screw2 (tolerance 1°) |" in table
