"""A fuzzer for task and rig files: hypothesis mutates the shipped tasks and rigs (lines dropped,
doubled, re-indented or cut short; values replaced by bad ones — negative, infinite, NaN, `yes`,
tags, unknown references, wrong shapes) and `uibvs validate` must answer every mutant with
exit 0 or exit 2 and messages located at file:line:column — never a traceback, never slowly,
and never by executing anything."""
from __future__ import annotations

import re
import time
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from uibvs_bt.cli import main

ROOT = Path(__file__).resolve().parents[1]
TASKS = sorted((ROOT / "tasks").glob("*.yaml"))
RIGS = sorted((ROOT / "rigs").glob("*.yaml"))
LOCATED = re.compile(r"^\S.*:\d+:\d+: (error|warning): ")
BAD_VALUES = ["-1", "0", "-8000", ".inf", "-.inf", ".nan", "1e309", "1e308", "yes", "no", "null", "''",
              "[]", "{}", "[1, [2, [3]]]", "\"${nope}\"", "\"${speed\"", "!!python/object/apply:os.system ['touch "
              "/tmp/uibvs_fuzz_executed']", "!custom 5", "*undefined_alias", "&a [1, *a]", "\"\\x00\"",
              "[-1, -2, -3]", "{x: -1}", "\"" + "x" * 5000 + "\"", "2026-12-18", "0x1F", "~", "\"\u202e\"",
              "{<<: 5}"]
MARKER = Path("/tmp/uibvs_fuzz_executed")


def _lines(path: Path) -> list[str]:
    return path.read_text().splitlines()


@st.composite
def mutants(draw, files):
    path = draw(st.sampled_from(files))
    lines = _lines(path)
    for _ in range(draw(st.integers(1, 3))):
        if not lines:
            break
        i = draw(st.integers(0, len(lines) - 1))
        op = draw(st.sampled_from(["value", "value", "value", "drop", "double", "indent", "dedent", "cut",
                                   "key", "chars"]))
        line = lines[i]
        if op == "value" and ":" in line:
            head = line.split(":", 1)[0]
            lines[i] = f"{head}: {draw(st.sampled_from(BAD_VALUES))}"
        elif op == "drop":
            del lines[i]
        elif op == "double":
            lines.insert(i, line)
        elif op == "indent":
            lines[i] = "  " + line
        elif op == "dedent":
            lines[i] = line[2:] if line.startswith("  ") else line
        elif op == "cut":
            lines = lines[:i] + [line[:draw(st.integers(0, len(line)))]]
        elif op == "key" and ":" in line:
            head, rest = line.split(":", 1)
            lines[i] = f"{head}{draw(st.sampled_from(['x', '_', 's', '2']))}:{rest}"
        elif op == "chars":
            pos = draw(st.integers(0, len(line)))
            junk = draw(st.text(alphabet=st.sampled_from("{}[],:&*!|>-?%@`'\"#\t\\ é€\u2028"), min_size=1,
                                max_size=4))
            lines[i] = line[:pos] + junk + line[pos:]
    return path, "\n".join(lines) + "\n"


def _validate(capsys, argv) -> tuple[int, list[str], float]:
    t0 = time.perf_counter()
    rc = main(argv)
    dt = time.perf_counter() - t0
    captured = capsys.readouterr()
    return rc, (captured.out + captured.err).splitlines(), dt


def _check(rc, lines, dt, mutant_file):
    assert rc in (0, 2), f"exit {rc}"
    assert dt < 10.0, f"validation took {dt:.1f} s"
    assert not MARKER.exists(), "a tag in the file executed something"
    if rc == 2:
        errors = [x for x in lines if ": error: " in x or x.startswith("error")]
        assert errors, f"exit 2 without an error message: {lines}"
        for x in errors:
            assert LOCATED.match(x), f"not located at file:line:column: {x}"


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(mutants(TASKS))
def test_mutated_shipped_tasks_are_answered_with_located_errors(capsys, tmp_path, mutant):
    source, text = mutant
    task = tmp_path / source.name                  # beside a copy of the rigs, so `rig:` resolves
    (tmp_path / "rigs").mkdir(exist_ok=True)
    task.write_text(text.replace("../rigs/", str(ROOT / "rigs") + "/"))
    _check(*_validate(capsys, ["validate", str(task)]), task)


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(mutants(RIGS))
def test_mutated_shipped_rigs_are_answered_with_located_errors(capsys, tmp_path, mutant):
    source, text = mutant
    rig = tmp_path / source.name
    rig.write_text(text)
    task = ROOT / "tasks" / "calibrate_points.yaml"
    _check(*_validate(capsys, ["validate", str(task), "--rig", str(rig)]), rig)


def test_the_fuzzer_finds_located_errors_in_a_known_mutant(capsys, tmp_path):
    """The check itself can fail: a shipped task with a negative speed is exit 2, located."""
    task = tmp_path / "t.yaml"
    text = (ROOT / "tasks" / "dissector_calibration.yaml").read_text()
    task.write_text(re.sub(r"(\n  speed:) [^\n#]+", r"\1 -5", text, count=1).replace("../rigs/", str(ROOT / "rigs") + "/"))
    rc, lines, dt = _validate(capsys, ["validate", str(task)])
    assert rc == 2 and any(LOCATED.match(x) for x in lines)
    _check(rc, lines, dt, task)
