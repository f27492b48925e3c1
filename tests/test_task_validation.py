"""Validation before anything moves: every problem in a task or rig file is reported at once, each
at the file, line and column where it was written, with what was expected and what was found
(and a "did you mean" for misspelt names)."""
import json
import textwrap
from pathlib import Path

import pytest
import yaml

from uibvs_bt import cli
from uibvs_bt.registry import default_registry
from uibvs_bt.rig import load_rig
from uibvs_bt.tree.source import Diagnostic, InvalidFile
from uibvs_bt.tree.spec import load_task

ROOT = Path(__file__).resolve().parents[1]
TASKS = sorted((ROOT / "tasks").glob("*.yaml"))
STAGE_RIG = ROOT / "rigs" / "projective_stage.yaml"


@pytest.fixture(scope="module")
def reg():
    return default_registry()


@pytest.fixture(scope="module")
def roles(reg):
    return load_rig(STAGE_RIG, reg).roles()


def write(folder: Path, name: str, text: str) -> Path:
    path = folder / name
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(textwrap.dedent(text).lstrip("\n"))
    return path


def line_of(path: Path, snippet: str, nth: int | None = None) -> int:
    """1-based number of the line containing `snippet` (which must be unique unless `nth`, the
    0-based index among the lines containing it, is given)."""
    hits = [i for i, line in enumerate(path.read_text().splitlines(), 1) if snippet in line]
    assert hits, f"{snippet!r} not in {path}"
    if nth is None:
        assert len(hits) == 1, f"{snippet!r} is on several lines of {path}: {hits}"
        nth = 0
    return hits[nth]


def column_of(path: Path, line: int, snippet: str) -> int:
    return path.read_text().splitlines()[line - 1].index(snippet) + 1


def task_errors(path, reg, roles=None, **kw) -> list[Diagnostic]:
    with pytest.raises(InvalidFile) as info:
        load_task(path, reg, roles, **kw)
    assert info.value.diagnostics, "InvalidFile without diagnostics"
    return info.value.diagnostics


def rig_errors(path, reg) -> list[Diagnostic]:
    with pytest.raises(InvalidFile) as info:
        load_rig(path, reg)
    return info.value.diagnostics


def one(diags: list[Diagnostic], *words: str) -> Diagnostic:
    """The single diagnostic whose message contains every word (and fail listing all if not)."""
    hits = [d for d in diags if all(w in d.message for w in words)]
    assert len(hits) == 1, f"expected one diagnostic with {words}, got:\n" + "\n".join(map(str, diags))
    return hits[0]


def assert_at(d: Diagnostic, path: Path, line: int, column: int | None = None) -> None:
    assert d.mark is not None, str(d)
    assert Path(d.mark.file).name == path.name, str(d)
    assert Path(d.mark.file).resolve() == path.resolve(), str(d)
    assert d.mark.line == line, str(d)
    if column is not None:
        assert d.mark.column == column, str(d)


GOOD_LEAVES = """\
      - detect: {detector: cone_vertex, output: "{goal}"}
      - point_servo: {tool: forceps_tip, goal: "{goal}"}
"""


# -- one test per class of bad input -------------------------------------------------------------
def test_yaml_syntax_error(tmp_path, reg):
    f = write(tmp_path, "broken.yaml", """
        task: broken
        tree:
          sequence:
            children: [
              - wait: {seconds: 1}
        """)
    d, = task_errors(f, reg)
    assert "YAML syntax error" in d.message
    assert_at(d, f, line_of(f, "- wait"))


def test_yaml_error_in_an_included_file_names_that_file(tmp_path, reg):
    lib = write(tmp_path, "lib.yaml", """
        subtrees:
          pause:
            tree: {wait: {seconds: 1}
        """)
    f = write(tmp_path, "main.yaml", """
        task: main
        include: [lib.yaml]
        tree: {wait: {seconds: 1}}
        """)
    d = one(task_errors(f, reg), "YAML syntax error")
    assert Path(d.mark.file).name == "lib.yaml"
    assert "started at" in d.hint and f"lib.yaml:{line_of(lib, 'tree:')}" in d.hint


def test_bad_yaml_value_is_a_diagnostic_not_a_crash(tmp_path, reg):
    f = write(tmp_path, "tagged.yaml", """
        task: tagged
        tree:
          sequence:
            children:
              - wait: {seconds: !!int abc}
              - wait: {seconds: !custom 3}
        """)
    diags = [d for d in task_errors(f, reg) if "invalid YAML value" in d.message]
    assert [d.mark.line for d in diags] == [line_of(f, "abc"), line_of(f, "!custom")]
    assert "'abc'" in diags[0].found


def test_unknown_leaf_type(tmp_path, reg):
    f = write(tmp_path, "t.yaml", """
        task: t
        tree:
          sequence:
            children:
              - detect: {detector: cone_vertex, output: "{goal}"}
              - pont_servo: {tool: forceps_tip, goal: "{goal}"}
        """)
    d = one(task_errors(f, reg), "unknown node type")
    line = line_of(f, "pont_servo")
    assert_at(d, f, line, column_of(f, line, "pont_servo"))
    assert "'pont_servo'" in d.message and d.found == "'pont_servo'"
    assert "did you mean 'point_servo'" in d.hint
    assert "did you mean 'point_servo'" in str(d)


def test_misspelt_parameter(tmp_path, reg):
    f = write(tmp_path, "t.yaml", """
        task: t
        tree:
          sequence:
            children:
              - detect: {detector: cone_vertex, output: "{goal}"}
              - point_servo:
                  tool: forceps_tip
                  goal: "{goal}"
                  tolerence_px: 0.2
        """)
    d, = task_errors(f, reg)
    line = line_of(f, "tolerence_px")
    assert_at(d, f, line, column_of(f, line, "tolerence_px"))
    assert "unknown parameter 'tolerence_px'" in d.message and "point_servo" in d.message
    assert "tolerance_px" in d.expected and d.found == "'tolerence_px'"
    assert d.hint == "did you mean 'tolerance_px'?"


def test_wrong_parameter_type(tmp_path, reg):
    f = write(tmp_path, "t.yaml", """
        task: t
        tree:
          sequence:
            children:
              - detect:
                  detector: cone_vertex
                  output: "{goal}"
                  frames: many
              - point_servo: {tool: forceps_tip, goal: "{goal}", speed: fast, axes: [x, 7]}
        """)
    diags = task_errors(f, reg)
    assert len(diags) == 3, "\n".join(map(str, diags))
    frames = one(diags, "'frames'")
    assert_at(frames, f, line_of(f, "frames: many"), column_of(f, line_of(f, "frames"), "many"))
    assert "detect" in frames.message
    assert frames.expected == "int" and frames.found == "'many'"
    # a union type (float | list[float]) gives one diagnostic, not one per member
    speed = one(diags, "'speed'")
    assert_at(speed, f, line_of(f, "speed: fast"))
    assert "float" in speed.expected and speed.found == "'fast'"
    # a wrong list item points at the item
    axes = one(diags, "'axes.1'")
    line = line_of(f, "axes: [x, 7]")
    assert_at(axes, f, line, column_of(f, line, "7]"))
    assert axes.found == "7" and "string" in axes.expected


def test_missing_required_parameter(tmp_path, reg):
    f = write(tmp_path, "t.yaml", """
        task: t
        tree:
          sequence:
            children:
              - detect:
                  output: "{goal}"
              - point_servo: {tool: forceps_tip, goal: "{goal}"}
        """)
    d, = task_errors(f, reg)       # the output is still known: no "read before written" after it
    assert_at(d, f, line_of(f, "- detect:"))
    assert "missing required parameter 'detector'" in d.message and "detect" in d.message
    assert d.expected.startswith("detector:")


def test_unknown_rig_role(tmp_path, reg, roles):
    f = write(tmp_path, "t.yaml", """
        task: t
        tree:
          sequence:
            children:
              - detect: {detector: cone_vertx, output: "{goal}", cameras: [overhead, sied]}
              - point_servo: {tool: forceps_tip, goal: "{goal}"}
        """)
    diags = task_errors(f, reg, roles)
    line = line_of(f, "cone_vertx")
    det = one(diags, "no detector 'cone_vertx'")
    assert_at(det, f, line, column_of(f, line, "cone_vertx"))
    assert "cone_vertex" in det.expected and det.found == "'cone_vertx'"
    assert det.hint == "did you mean 'cone_vertex'?"
    cam = one(diags, "no camera 'sied'")
    assert_at(cam, f, line, column_of(f, line, "sied"))
    assert cam.expected == "overhead, side" and cam.hint == "did you mean 'side'?"
    # without a rig, roles are not checked
    load_task(f, reg)


def test_key_read_before_written(tmp_path, reg):
    f = write(tmp_path, "t.yaml", """
        task: t
        tree:
          sequence:
            children:
              - point_servo:
                  tool: forceps_tip
                  goal: "{goal}"
              - detect: {detector: cone_vertex, output: "{goal}"}
        """)
    d, = task_errors(f, reg)
    line = line_of(f, 'goal: "{goal}"')
    assert_at(d, f, line, column_of(f, line, '"{goal}"'))
    assert "{goal}" in d.message and "point_servo.goal" in d.message and "no earlier leaf writes it" in d.message


def test_type_clash_on_a_key(tmp_path, reg):
    f = write(tmp_path, "t.yaml", """
        task: t
        tree:
          sequence:
            children:
              - detect: {detector: cone_vertex, output: "{p}"}
              - store_joints:
                  label: here
                  output: "{p}"
        """)
    d, = task_errors(f, reg)
    assert_at(d, f, line_of(f, 'output: "{p}"', nth=1))
    assert "type clash" in d.message and "{p}" in d.message
    assert d.expected == "goal" and d.found == "coordinates"
    assert f"t.yaml:{line_of(f, 'detect:')}:" in d.hint


def test_include_cycle(tmp_path, reg):
    write(tmp_path, "a.yaml", """
        task: a
        include: [b.yaml]
        tree: {wait: {seconds: 1}}
        """)
    b = write(tmp_path, "b.yaml", """
        include:
          - a.yaml
        subtrees:
          pause: {tree: {wait: {seconds: 1}}}
        """)
    d, = task_errors(tmp_path / "a.yaml", reg)
    assert_at(d, b, line_of(b, "- a.yaml"))
    assert "include cycle" in d.message and "a.yaml → b.yaml → a.yaml" in d.message


def test_self_include(tmp_path, reg):
    f = write(tmp_path, "a.yaml", """
        task: a
        include: [a.yaml]
        tree: {wait: {seconds: 1}}
        """)
    d, = task_errors(f, reg)
    assert_at(d, f, line_of(f, "include:"))
    assert "include cycle" in d.message


def test_missing_include(tmp_path, reg):
    f = write(tmp_path, "t.yaml", """
        task: t
        include:
          - common.yaml
          - nowhere.yaml
        tree: {wait: {seconds: 1}}
        """)
    write(tmp_path, "common.yaml", "subtrees: {}\n")
    d, = task_errors(f, reg)
    line = line_of(f, "nowhere.yaml")
    assert_at(d, f, line, column_of(f, line, "nowhere.yaml"))
    assert "include not found" in d.message and "nowhere.yaml" in d.message
    assert d.found == "'nowhere.yaml'" and str(tmp_path) in d.hint


def test_duplicate_subtree_name_in_one_file(tmp_path, reg):
    f = write(tmp_path, "t.yaml", """
        task: t
        subtrees:
          pause:
            tree: {wait: {seconds: 1}}
          pause:
            tree: {wait: {seconds: 2}}
        tree: {subtree: {use: pause}}
        """)
    d, = task_errors(f, reg)
    assert_at(d, f, line_of(f, "pause:", nth=1))
    assert "duplicate" in d.message and "pause" in d.message
    assert f"t.yaml:{line_of(f, 'pause:', nth=0)}:" in d.hint


def test_duplicate_subtree_name_across_files(tmp_path, reg):
    lib = write(tmp_path, "lib.yaml", """
        subtrees:
          pause:
            tree: {wait: {seconds: 1}}
        """)
    f = write(tmp_path, "main.yaml", """
        task: main
        include: [lib.yaml]
        subtrees:
          pause:
            tree: {wait: {seconds: 2}}
        tree: {subtree: {use: pause}}
        """)
    d, = task_errors(f, reg)
    assert_at(d, f, line_of(f, "pause:"))
    assert "duplicate subtree name 'pause'" in d.message
    assert f"lib.yaml:{line_of(lib, 'pause:')}:" in d.hint       # names the other place too


def test_diamond_include_is_not_a_duplicate(tmp_path, reg):
    write(tmp_path, "common.yaml", "subtrees:\n  pause: {tree: {wait: {seconds: 1}}}\n")
    write(tmp_path, "b.yaml", "include: [common.yaml]\n")
    write(tmp_path, "c.yaml", "include: [common.yaml]\n")
    f = write(tmp_path, "main.yaml", """
        task: main
        include: [b.yaml, c.yaml]
        tree: {subtree: {use: pause}}
        """)
    assert load_task(f, reg).root.type == "wait"


def test_wrong_child_count(tmp_path, reg):
    f = write(tmp_path, "t.yaml", """
        task: t
        tree:
          sequence:
            children:
              - selector:
                  children: []
              - retry:
                  attempts: 3
              - parallel: {}
        """)
    diags = task_errors(f, reg)
    assert len(diags) == 3, "\n".join(map(str, diags))
    sel, retry, par = sorted(diags, key=lambda d: d.mark.line)
    assert_at(sel, f, line_of(f, "children: []"))
    assert "wrong child count for selector" in sel.message
    assert sel.expected == "at least 1 child" and sel.found == "0 children"
    assert_at(retry, f, line_of(f, "- retry:"))
    assert "wrong child count for retry" in retry.message and "exactly 1 child" in retry.expected
    assert_at(par, f, line_of(f, "- parallel"))
    assert "wrong child count for parallel" in par.message


def test_decorator_given_a_list_of_children(tmp_path, reg):
    f = write(tmp_path, "t.yaml", """
        task: t
        tree:
          sequence:
            children:
              - retry:
                  child:
                    - wait: {seconds: 1}
                    - wiat: {seconds: 2}
              - invert:
                  children:
                    - wait: {seconds: 1}
        """)
    diags = task_errors(f, reg)
    assert len(diags) == 3, "\n".join(map(str, diags))
    retry = one(diags, "wrong child count for retry")
    assert_at(retry, f, line_of(f, "child:"))
    assert retry.expected == "exactly 1 child" and retry.found == "a list of 2"
    assert "sequence" in retry.hint
    # the listed nodes are still checked
    assert_at(one(diags, "unknown node type 'wiat'"), f, line_of(f, "wiat"))
    # `children:` on a decorator: one error at the key, not a second "0 children" one
    inv = one(diags, "invert takes 'child'")
    assert_at(inv, f, line_of(f, "children:", nth=1))


def test_unknown_robot_plugin(tmp_path, reg):
    f = write(tmp_path, "rig.yaml", """
        rig: r
        robot: {plugin: projective_stag}
        cameras:
          overhead:
            plugin: projectiv
        """)
    diags = rig_errors(f, reg)
    assert len(diags) == 2
    robot = one(diags, "unknown robot plugin 'projective_stag'")
    assert_at(robot, f, 2, column_of(f, 2, "projective_stag"))
    assert "did you mean 'projective_stage'" in robot.message
    cam = one(diags, "unknown camera plugin 'projectiv'")
    assert_at(cam, f, 5, column_of(f, 5, "projectiv"))
    assert "did you mean 'projective'" in cam.message


def test_unknown_plugin_in_the_registry_entry_points(reg):
    from uibvs_bt.registry import PluginError, Registry
    r = Registry()
    with pytest.raises(PluginError, match="unknown leave plugin 'x'|unknown leaf plugin 'x'"):
        r.get("leaves", "x")


# -- more cases -----------------------------------------------------------------------------------
def test_several_errors_are_all_reported_at_once(tmp_path, reg, roles):
    f = write(tmp_path, "t.yaml", """
        task: t
        tree:
          sequence:
            memori: false
            children:
              - detect: {detector: cone_vertx, output: "{goal}", frams: 3}
              - pont_servo: {tool: forceps_tip, goal: "{goal}"}
              - point_servo: {tool: forceps_tip, goal: "{gaol}"}
        """)
    diags = task_errors(f, reg, roles)
    lines = {
        "unknown parameter 'memori'": line_of(f, "memori"),
        "unknown parameter 'frams'": line_of(f, "frams"),
        "no detector 'cone_vertx'": line_of(f, "cone_vertx"),
        "unknown node type 'pont_servo'": line_of(f, "pont_servo"),
        "{gaol}": line_of(f, "{gaol}"),
    }
    assert len(diags) == len(lines), "\n".join(map(str, diags))
    for words, line in lines.items():
        assert_at(one(diags, words), f, line)
    assert str(InvalidFile(diags)).count("error:") == len(lines)


def test_three_errors_three_lines(tmp_path, reg):
    f = write(tmp_path, "t.yaml", """
        task: t
        tree:
          sequence:
            children:
              - wiat: {seconds: 1}
              - wait: {secnds: 1}
              - wait: {seconds: -1}
        """)
    diags = task_errors(f, reg)
    assert len(diags) == 3
    assert sorted(d.mark.line for d in diags) == [5, 6, 7]
    assert {Path(d.mark.file).name for d in diags} == {"t.yaml"}


def test_did_you_mean_for_leaf_type_and_parameter(tmp_path, reg):
    f = write(tmp_path, "t.yaml", """
        task: t
        tree:
          sequence:
            children:
              - store_joint: {label: a}
              - store_joints: {lable: a}
        """)
    text = str(InvalidFile(task_errors(f, reg)))
    assert "did you mean 'store_joints'?" in text
    assert "did you mean 'label'?" in text


def test_unknown_task_key(tmp_path, reg):
    f = write(tmp_path, "t.yaml", """
        task: t
        subtree: {}
        tree: {wait: {seconds: 1}}
        """)
    d, = task_errors(f, reg)
    assert_at(d, f, 2, 1)
    assert "unknown top-level key 'subtree'" in d.message and d.hint == "did you mean 'subtrees'?"


def test_unknown_param_reference(tmp_path, reg):
    f = write(tmp_path, "t.yaml", """
        task: t
        params: {tolerance: 0.5}
        tree:
          point_servo:
            tool: forceps_tip
            goal: "{goal}"
            tolerance_px: ${tolerence}
        """)
    diags = task_errors(f, reg)
    d = one(diags, "unknown parameter ${tolerence}")
    line = line_of(f, "${tolerence}")
    assert_at(d, f, line, column_of(f, line, "${tolerence}"))
    assert d.expected == "tolerance" and d.found == "${tolerence}"
    assert d.hint == "did you mean ${tolerance}?"


def test_set_of_an_unknown_task_parameter(tmp_path, reg):
    f = write(tmp_path, "t.yaml", """
        task: t
        description: overrides
        params:
          speed: 8000
        tree: {wait: {seconds: 1}}
        """)
    d, = task_errors(f, reg, overrides={"sped": 100})
    assert_at(d, f, line_of(f, "params:"))
    assert "--set sped" in d.message and d.expected == "speed" and d.hint == "did you mean 'speed'?"
    assert load_task(f, reg, overrides={"speed": 100}).params == {"speed": 100}


def test_rig_task_params_replace_the_task_files_values_and_set_replaces_both(tmp_path, reg):
    """A rig supplies values for parameters that depend on it (e.g. a tolerance matched to its
    detectors); the task's own names only, so one rig serves tasks with other parameters."""
    f = write(tmp_path, "t.yaml", """
        task: t
        params: {secs: 1, label: a}
        tree: {wait: {seconds: "${secs}"}}
        """)
    rig_params = {"secs": 2, "tolerance_px": 0.5}          # tolerance_px: not a parameter of this task
    task = load_task(f, reg, rig_params=rig_params)
    assert task.params == {"secs": 2, "label": "a"} and task.params_from_rig == {"secs": 2}
    assert task.as_data()["params_from_rig"] == {"secs": 2}
    assert task.root.params.seconds == 2
    over = load_task(f, reg, overrides={"secs": 3}, rig_params=rig_params)
    assert over.params["secs"] == 3 and over.params_from_rig == {}
    assert "params_from_rig" not in load_task(f, reg).as_data()
    # a value from the rig is checked like a written one
    with pytest.raises(InvalidFile):
        load_task(f, reg, rig_params={"secs": "soon"})


def test_rig_task_params_must_be_a_mapping(tmp_path, reg):
    text = STAGE_RIG.read_text() + "\ntask_params: [tolerance_px, 0.5]\n"
    bad = tmp_path / "rig.yaml"
    bad.write_text(text)
    with pytest.raises(InvalidFile) as exc:
        load_rig(bad, reg)
    assert any("task_params must be a mapping" in d.message for d in exc.value.diagnostics)
    good = tmp_path / "good.yaml"
    good.write_text(STAGE_RIG.read_text() + "\ntask_params: {tolerance_px: 0.5}\n")
    assert load_rig(good, reg).task_params == {"tolerance_px": 0.5}


def test_set_value_is_checked_like_a_written_one(tmp_path, reg):
    f = write(tmp_path, "t.yaml", """
        task: t
        params: {secs: 1}
        tree:
          wait:
            seconds: ${secs}
        """)
    d, = task_errors(f, reg, overrides={"secs": "long"})
    assert_at(d, f, line_of(f, "${secs}"))       # from the command line: the place it is used
    assert "'seconds'" in d.message and d.found == "'long'"


SUBTREE_LIB = """
    task: t
    params: {speed: 8000}
    subtrees:
      go_to:
        params: {target: null, label: null, frames: 3}
        tree:
          sequence:
            name: go to ${label}
            children:
              - detect: {detector: "${target}", output: "{goal}", frames: "${frames}"}
              - point_servo: {tool: forceps_tip, goal: "{goal}", speed: "${speed}"}
              - store_joints: {label: "${label}"}
"""


def test_subtree_call_missing_a_required_parameter(tmp_path, reg, roles):
    f = write(tmp_path, "t.yaml", SUBTREE_LIB + """
    tree:
      sequence:
        children:
          - subtree: {use: go_to, with: {target: cone_vertex}}
          - point_servo: {tool: forceps_tip, goal: "{goal}"}
    """)
    d, = task_errors(f, reg, roles)     # no follow-on errors from the subtree's ${label}
    line = line_of(f, "- subtree:")
    assert_at(d, f, line, column_of(f, line, "subtree"))
    assert "subtree 'go_to' needs parameter 'label'" in d.message and "label" in d.expected


def test_subtree_call_with_an_unknown_parameter(tmp_path, reg):
    f = write(tmp_path, "t.yaml", SUBTREE_LIB + """
    tree:
      subtree:
        use: go_to
        with:
          target: cone_vertex
          label: home
          frame: 5
    """)
    d, = task_errors(f, reg)
    line = line_of(f, "frame: 5")
    assert_at(d, f, line, column_of(f, line, "frame"))
    assert "subtree 'go_to' has no parameter 'frame'" in d.message
    assert d.hint == "did you mean 'frames'?" and "target" in d.expected


def test_unknown_subtree(tmp_path, reg):
    f = write(tmp_path, "t.yaml", SUBTREE_LIB + """
    tree:
      subtree: {use: goto, with: {target: cone_vertex, label: home}}
    """)
    d, = task_errors(f, reg)
    assert_at(d, f, line_of(f, "use: goto"))
    assert "unknown subtree 'goto'" in d.message and d.hint == "did you mean 'go_to'?"


def test_error_from_a_subtree_argument_points_at_the_call(tmp_path, reg, roles):
    f = write(tmp_path, "t.yaml", SUBTREE_LIB + """
    tree:
      sequence:
        children:
          - subtree: {use: go_to, with: {target: cone_vertex, label: home}}
          - subtree: {use: go_to, with: {target: blade_centr, label: blade}}
          - subtree: {use: go_to, with: {target: tray_mark, label: tray, frames: zero}}
    """)
    diags = task_errors(f, reg, roles)
    assert len(diags) == 2, "\n".join(map(str, diags))
    role = one(diags, "no detector 'blade_centr'")
    line = line_of(f, "blade_centr")
    assert_at(role, f, line, column_of(f, line, "blade_centr"))
    frames = one(diags, "'frames'")
    assert_at(frames, f, line_of(f, "zero"))
    assert frames.found == "'zero'"


def test_error_in_a_subtree_body_is_reported_once(tmp_path, reg):
    f = write(tmp_path, "t.yaml", """
        task: t
        subtrees:
          pause:
            tree: {wait: {second: 1}}
        tree:
          sequence:
            children:
              - subtree: {use: pause}
              - subtree: {use: pause}
        """)
    d, = task_errors(f, reg)
    assert_at(d, f, line_of(f, "second:"))
    assert "unknown parameter 'second'" in d.message


def test_unknown_rig_key(tmp_path, reg):
    f = write(tmp_path, "rig.yaml", """
        rig: r
        framerate_hz: 30
        robot: {plugin: projective_stage}
        cameras: {overhead: {plugin: projective}}
        """)
    d, = rig_errors(f, reg)
    assert_at(d, f, line_of(f, "framerate_hz"), 1)
    assert "unknown rig key 'framerate_hz'" in d.message
    assert "frame_rate_hz" in d.expected and d.hint == "did you mean 'frame_rate_hz'?"


def test_rig_plugin_parameter_misspelt(tmp_path, reg):
    f = write(tmp_path, "rig.yaml", """
        rig: r
        robot:
          plugin: projective_stage
          params:
            noise_pix: 0.1
        cameras: {overhead: {plugin: projective}}
        detectors:
          tip: {plugin: projected_point, params: {points: [tool_tip], smoothing: yes}}
          cone: {plugin: projected_point, pararms: {points: [cone_vertex]}}
        """)
    diags = rig_errors(f, reg)
    d = one(diags, "unknown parameter 'noise_pix'")
    line = line_of(f, "noise_pix")
    assert_at(d, f, line, column_of(f, line, "noise_pix"))
    assert "projective_stage" in d.message and d.hint == "did you mean 'noise_px'?"
    assert "noise_px" in d.expected
    assert_at(one(diags, "unknown parameter 'smoothing'"), f, line_of(f, "smoothing"))
    key = one(diags, "unknown key 'pararms'")
    assert_at(key, f, line_of(f, "pararms"))
    assert key.hint == "did you mean 'params'?"


def test_rig_parameter_of_wrong_type(tmp_path, reg):
    f = write(tmp_path, "rig.yaml", """
        rig: r
        frame_rate_hz: 30
        robot:
          plugin: projective_stage
          params: {noise_px: loud}
        cameras: {overhead: {plugin: projective}}
        """)
    d, = rig_errors(f, reg)
    assert_at(d, f, line_of(f, "loud"))
    assert "'noise_px'" in d.message and d.found == "'loud'" and d.expected


# -- includes --------------------------------------------------------------------------------------
LIB = """
    subtrees:
      pause:
        params: {seconds: 1}
        tree: {wait: {seconds: "${seconds}"}}
"""
MAIN = """
    task: main
    include: [lib.yaml]
    tree:
      sequence:
        children:
          - subtree: {use: pause, with: {seconds: 2}}
          - subtree: {use: pause, name: short pause}
"""


def test_valid_include_with_a_subtree_used_from_the_including_file(tmp_path, reg):
    write(tmp_path, "lib.yaml", LIB)
    f = write(tmp_path, "main.yaml", MAIN)
    task = load_task(f, reg)
    waits = [n for n in task.root.walk() if n.type == "wait"]
    assert [w.params.seconds for w in waits] == [2.0, 1.0]
    assert [w.name for w in waits] == ["wait", "short pause"]
    assert task.as_data()["tree"]["sequence"]["children"][0] == {"wait": {"name": "wait", "seconds": 2.0}}


def test_error_in_an_included_subtree_names_the_included_file(tmp_path, reg):
    lib = write(tmp_path, "lib/lib.yaml", LIB.replace("wait:", "wiat:"))
    f = write(tmp_path, "main.yaml", MAIN.replace("lib.yaml", "lib/lib.yaml"))
    d, = task_errors(f, reg)
    assert_at(d, lib, line_of(lib, "wiat"))
    assert "unknown node type 'wiat'" in d.message


def test_include_found_via_the_search_path(tmp_path, reg, monkeypatch):
    monkeypatch.delenv("UIBVS_TASK_PATH", raising=False)
    write(tmp_path / "library", "lib.yaml", LIB)
    f = write(tmp_path / "tasks", "main.yaml", MAIN)
    d = one(task_errors(f, reg), "include not found")
    assert_at(d, f, line_of(f, "include:"))
    assert load_task(f, reg, include_path=[tmp_path / "library"]).root.type == "sequence"
    monkeypatch.setenv("UIBVS_TASK_PATH", str(tmp_path / "elsewhere") + ":" + str(tmp_path / "library"))
    assert load_task(f, reg).root.type == "sequence"


def test_the_including_folder_comes_first(tmp_path, reg):
    write(tmp_path / "tasks", "lib.yaml", LIB)
    write(tmp_path / "library", "lib.yaml", LIB.replace("wait:", "wiat:"))
    f = write(tmp_path / "tasks", "main.yaml", MAIN)
    load_task(f, reg, include_path=[tmp_path / "library"])


# -- the shipped files ---------------------------------------------------------------------------
@pytest.mark.parametrize("task_file", TASKS, ids=lambda p: p.name)
def test_every_task_validates_against_its_rig(task_file, reg):
    rig_name = yaml.safe_load(task_file.read_text())["rig"]
    rig = load_rig(task_file.parent / rig_name, reg)
    task = load_task(task_file, reg, rig.roles())
    assert task.root is not None and task.rig.resolve() == (task_file.parent / rig_name).resolve()


def test_tasks_exist():
    assert len(TASKS) >= 2


# -- command line ---------------------------------------------------------------------------------
BAD = """
    task: bad
    tree:
      sequence:
        children:
          - wiat: {seconds: 1}
          - wait: {secnds: 1}
"""


def test_cli_validate_good_files(capsys):
    assert cli.main(["validate", *map(str, TASKS)]) == 0
    out = capsys.readouterr().out
    assert out.count(": ok") == len(TASKS)


def test_cli_validate_bad_file(tmp_path, capsys):
    f = write(tmp_path, "bad.yaml", BAD)
    assert cli.main(["validate", str(f)]) == 2
    out = capsys.readouterr().out
    assert f"{f}:5:" in out and f"{f}:6:" in out and "did you mean 'wait'" in out


def test_cli_validate_json(tmp_path, capsys):
    f = write(tmp_path, "bad.yaml", BAD)
    assert cli.main(["validate", "--json", str(f), str(TASKS[0])]) == 2
    report = json.loads(capsys.readouterr().out)
    bad, good = report
    assert good["valid"] is True and good["errors"] == []
    assert bad["valid"] is False and bad["file"] == str(f)
    assert [(e["line"], e["column"]) for e in bad["errors"]] == [(5, 9), (6, 16)]   # wiat, secnds
    for e in bad["errors"]:
        assert Path(e["file"]).name == "bad.yaml" and e["message"] and "expected" in e and "found" in e


def test_cli_validate_bad_yaml_json(tmp_path, capsys):
    f = write(tmp_path, "bad.yaml", "task: x\ntree: {wait: {seconds: 1}\n")
    assert cli.main(["validate", "--json", str(f)]) == 2
    err, = json.loads(capsys.readouterr().out)[0]["errors"]
    assert "YAML syntax error" in err["message"] and err["file"] == str(f) and err["line"] == 3


def test_cli_schema(capsys, reg):
    assert cli.main(["schema"]) == 0
    schema = json.loads(capsys.readouterr().out)
    variants = schema["$defs"]["node"]["oneOf"]
    names = {name for v in variants for name in v["required"]}
    assert set(reg.names("leaves")) <= names
    assert {"sequence", "selector", "parallel", "retry", "timeout", "subtree"} <= names
    jsonschema = pytest.importorskip("jsonschema")
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    for task_file in TASKS:
        errors = [e.message for e in validator.iter_errors(yaml.safe_load(task_file.read_text()))]
        assert not errors, (task_file.name, errors)
    assert list(validator.iter_errors(yaml.safe_load(textwrap.dedent(BAD))))


def test_a_rig_or_include_name_the_file_system_cannot_hold_is_a_located_error(tmp_path):
    """Found by the fuzz test: a 5000-character `rig:` made Path.is_file() raise OSError."""
    from uibvs_bt.tree.spec import read_task_file
    name = "x" * 5000 + ".yaml"
    f = tmp_path / "rig.yaml"
    f.write_text(f"task: t\nrig: {name}\ntree: {{wait: {{ticks: 1}}}}\n")
    with pytest.raises(InvalidFile, match="not found"):
        read_task_file(f).rig_file()
    g = tmp_path / "include.yaml"
    g.write_text(f"task: t\ninclude: [{name}]\ntree: {{wait: {{ticks: 1}}}}\n")
    with pytest.raises(InvalidFile):
        load_task(g, default_registry())
