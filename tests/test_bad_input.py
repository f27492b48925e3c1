"""Bad command lines and parameter values answered up front (exit 2, a located message), never
with a traceback or only once the robot is moving."""
from __future__ import annotations

from pathlib import Path

import pytest

from uibvs_bt.cli import main
from uibvs_bt.tree.source import InvalidFile

ROOT = Path(__file__).resolve().parents[1]
TASK = str(ROOT / "tasks" / "calibrate_points.yaml")


@pytest.mark.parametrize("args, message", [
    (["--set", "speed=[8000"], "--set 'speed=[8000': the value is not plain YAML"),
    (["--set", "x=!!python/object/apply:os.system ['true']"], "the value is not plain YAML"),
    (["--set", "speed=-8000"], "must be > 0, got -8000"),
    (["--set", "speed=yes"], "expected a number, got True"),
    (["--set", "tolerance_px=.inf"], "finite number"),
    (["--set", "tolerance_px=1e309"], "finite number"),
])
def test_bad_values_are_refused_before_anything_moves(capsys, tmp_path, args, message):
    assert main(["run", TASK, "--quiet", "--out", str(tmp_path), *args]) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err
    assert not any(tmp_path.iterdir())                  # no run folder: nothing ran


@pytest.mark.parametrize("ticks", ["-5", "0", "x"])
def test_a_tick_budget_must_be_a_positive_whole_number(capsys, ticks):
    with pytest.raises(SystemExit) as exc:
        main(["run", TASK, "--max-ticks", ticks])
    assert exc.value.code == 2 and "expected a whole number >= 1" in capsys.readouterr().err


def test_out_naming_an_existing_file_is_refused(capsys, tmp_path):
    f = tmp_path / "a_file"
    f.write_text("x")
    assert main(["run", TASK, "--quiet", "--out", str(f)]) == 2
    assert "exists and is not a folder" in capsys.readouterr().err


LAUGHS = "task: x\nparams:\n  a: &a [lol, lol, lol, lol, lol, lol, lol, lol, lol]\n" + "".join(
    f"  {c}: &{c} [{', '.join(['*' + p] * 9)}]\n" for p, c in zip("abcdefg", "bcdefgh")) + \
    "tree: {wait: {seconds: 1}}\n"


@pytest.mark.parametrize("content, message", [
    (b"task: x\ntree: {wait: {seconds: 1}}\n# caf\xe9\n", ":3:1: error: the file is not UTF-8 text"),
    (b"task: x\x00\n", "this is a binary file"),
    (("task: x\ntree: " + "[" * 10000 + "]" * 10000 + "\n").encode(), "nest"),   # too deep, at 2:col
    (LAUGHS.encode(), "aliases expand to more than 10000 nodes"),
])
def test_files_that_are_no_task_are_located_errors_not_tracebacks(capsys, tmp_path, content, message):
    task = tmp_path / "task.yaml"
    task.write_bytes(content)
    for command in (["validate", str(task), "--rig", str(ROOT / "rigs" / "projective_stage.yaml")],
                    ["run", str(task), "--quiet", "--out", str(tmp_path / "runs")]):
        assert main(command) == 2
        err = capsys.readouterr()
        assert message in err.out + err.err and "Traceback" not in err.err


def test_an_endless_file_is_not_read_to_the_end(capsys):
    assert main(["run", "/dev/zero", "--quiet"]) == 2
    assert "larger than 8 MB" in capsys.readouterr().err


def test_version_is_printed(capsys):
    from uibvs_bt import __version__
    with pytest.raises(SystemExit) as exit_:
        main(["--version"])
    assert exit_.value.code == 0 and capsys.readouterr().out.strip() == f"uibvs_bt {__version__}"


def test_an_axis_the_robot_lacks_is_refused_by_validate_at_its_line(capsys, tmp_path):
    """Robot plugins declare their axes on the class, so validate checks every axis a task names
    (servo axes, stored axes, move targets and offsets) before anything is built or moved."""
    rig = Path(__file__).resolve().parents[1] / "rigs" / "projective_stage.yaml"
    task = tmp_path / "axes.yaml"
    task.write_text(f"task: t\nrig: {rig}\ntree:\n  sequence:\n    children:\n"
                    "      - detect: {detector: cone_vertex, output: '{home}'}\n"
                    "      - point_servo: {tool: forceps_tip, goal: '{home}', axes: [x, q]}\n"
                    "      - move_relative: {offset: {zz: 5}}\n"
                    "      - store_joints: {label: home, axes: [w]}\n")
    assert main(["validate", str(task)]) == 2
    captured = capsys.readouterr()
    err = captured.out + captured.err
    assert f"{task}:7:" in err and "point_servo.axes: the rig has no robot axis 'q'" in err
    assert f"{task}:8:" in err and "robot axis 'zz'" in err and "did you mean 'z'?" in err
    assert f"{task}:9:" in err and "store_joints.axes: the rig has no robot axis 'w'" in err


def test_a_task_copied_away_from_its_rig_says_where_and_what_to_do(capsys, tmp_path):
    src = Path(__file__).resolve().parents[1] / "tasks" / "calibrate_points.yaml"
    copy = tmp_path / "copy.yaml"
    copy.write_text(src.read_text())
    line = next(i for i, x in enumerate(src.read_text().splitlines(), 1) if x.startswith("rig:"))
    for argv in (["validate", str(copy)], ["run", str(copy), "--out", str(tmp_path / "runs")]):
        assert main(argv) == 2
        captured = capsys.readouterr()
        err = captured.out + captured.err
        assert f"{copy}:{line}:" in err and "not found" in err and "--rig" in err


def test_a_top_level_list_is_located_where_it_starts_in_words(capsys, tmp_path):
    bad = tmp_path / "list.yaml"
    bad.write_text("# a comment first\n\n- a\n- b\n")
    assert main(["validate", str(bad)]) == 2
    out = capsys.readouterr().out
    assert f"{bad}:3:1: error: a task file must be a mapping" in out and "found a list" in out
    assert "LList" not in out


def test_an_unknown_parameter_reference_is_reported_once(capsys, tmp_path):
    task = tmp_path / "typo.yaml"
    task.write_text("task: t\nparams:\n  speed: 5\ntree:\n  wait: {seconds: \"${sped}\"}\n")
    assert main(["validate", str(task)]) == 2
    out = capsys.readouterr().out.strip().splitlines()
    assert out == [f"{task}:5:19: error: unknown parameter ${{sped}} (expected speed, found ${{sped}}); "
                   f"did you mean ${{speed}}?"]


def test_yaml_merge_keys_are_supported_and_explicit_keys_win(tmp_path):
    from uibvs_bt.registry import default_registry
    from uibvs_bt.tree.spec import load_task
    task = tmp_path / "merge.yaml"
    task.write_text("task: t\ntree:\n  sequence:\n    children:\n"
                    "      - wait: &w {seconds: 1, name: first}\n"
                    "      - wait: {<<: *w, name: second}\n"
                    "      - wait: {<<: [*w], seconds: 2}\n")
    spec = load_task(task, default_registry())
    waits = spec.root.children
    assert [(w.name, w.params.seconds) for w in waits] == [("first", 1.0), ("second", 1.0), ("first", 2.0)]
    bad = tmp_path / "bad_merge.yaml"
    bad.write_text("task: t\ntree:\n  wait: {<<: 5, seconds: 1}\n")
    with pytest.raises(InvalidFile, match=r"bad_merge.yaml:3:14: error: a merge key '<<' takes a mapping"):
        load_task(bad, default_registry())


def test_show_lists_decorator_parameters_and_says_what_it_leaves_out(capsys, tmp_path):
    task = tmp_path / "dec.yaml"
    task.write_text("task: t\ntree:\n  retry:\n    attempts: 3\n    child:\n      timeout:\n        seconds: 5\n"
                    "        child:\n          wait: {seconds: 1}\n")
    assert main(["show", str(task)]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[:3] == ["retry  attempts=3", "  - timeout  seconds=5.0", "    - wait  seconds=1.0"]
    assert "--defaults" in out[3]
    assert main(["show", str(task), "--defaults"]) == 0
    assert "--defaults" not in capsys.readouterr().out
