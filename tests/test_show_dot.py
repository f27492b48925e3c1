"""`uibvs show TASK -o FILE` draws the tree with Graphviz; `--dot` alone still prints dot text.

The rendering tests need Graphviz's `dot` program and are skipped without it; the tests of what
happens when `dot` is missing, fails or is given a wrong suffix run everywhere (`dot` is faked).
"""
from __future__ import annotations

import pathlib
import shutil
import stat
import sys
import xml.etree.ElementTree as ET

import pytest

from uibvs_bt import cli
from uibvs_bt.registry import default_registry
from uibvs_bt.tree.build import render_dot
from uibvs_bt.tree.spec import load_task

ROOT = pathlib.Path(__file__).resolve().parents[1]
TASK = ROOT / "tasks" / "dissector_calibration.yaml"
needs_dot = pytest.mark.skipif(shutil.which("dot") is None,
                               reason="Graphviz's dot program is not installed (apt-get install graphviz)")


def _node_names(task_file: pathlib.Path) -> set[str]:
    task = load_task(task_file, default_registry())
    names, todo = set(), [task.root]
    while todo:
        n = todo.pop()
        names.add(n.name)
        todo += n.children
    return names


def _fake_dot(tmp_path: pathlib.Path, body: str) -> str:
    """A stand-in `dot` program (a Python script) that runs `body`."""
    path = tmp_path / "fake_dot"
    path.write_text(f"#!{sys.executable}\nimport sys\n{body}\n")
    path.chmod(path.stat().st_mode | stat.S_IXUSR)
    return str(path)


def test_dot_alone_prints_dot_text(capsys):
    assert cli.main(["show", str(TASK), "--dot"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("digraph task {") and out.rstrip().endswith("}")
    assert out.strip() == render_dot(load_task(TASK, default_registry()).root)


@needs_dot
def test_svg_parses_and_names_every_node(tmp_path, capsys):
    out = tmp_path / "tree.svg"
    assert cli.main(["show", str(TASK), "-o", str(out)]) == 0
    assert capsys.readouterr().out.strip() == str(out)
    root = ET.parse(out).getroot()
    assert root.tag.endswith("svg")
    text = " ".join(t for el in root.iter() for t in [el.text] if t)
    names = _node_names(TASK)
    assert {"calibration", "servo home", "store blade"} <= names
    missing = [n for n in names if n not in text]
    assert not missing, missing


@needs_dot
@pytest.mark.parametrize("suffix, magic", [(".png", b"\x89PNG\r\n\x1a\n"), (".PDF", b"%PDF")])
def test_png_and_pdf(tmp_path, capsys, suffix, magic):
    out = tmp_path / f"tree{suffix}"
    assert cli.main(["show", str(TASK), "--output", str(out)]) == 0
    assert out.read_bytes().startswith(magic)
    assert capsys.readouterr().out.strip() == str(out)


@needs_dot
def test_names_with_quotes_and_backslashes_render(tmp_path):
    task = tmp_path / "odd.yaml"
    task.write_text('task: odd\ntree:\n  sequence:\n    name: \'say "hi" \\ there\'\n'
                    '    children:\n      - store_joints: {label: a}\n')
    out = tmp_path / "odd.svg"
    assert cli.main(["show", str(task), "-o", str(out)]) == 0
    text = " ".join(t for el in ET.parse(out).getroot().iter() for t in [el.text] if t)
    assert 'say "hi" \\ there' in text


def test_missing_dot_says_what_to_install(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(cli.shutil, "which", lambda name, *a, **k: None)
    out = tmp_path / "tree.svg"
    assert cli.main(["show", str(TASK), "-o", str(out)]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    err = captured.err.strip()
    assert len(err.splitlines()) == 1, err
    for needed in ("not installed", "apt-get install graphviz", "brew install graphviz",
                   "conda install graphviz", "--dot"):
        assert needed in err, (needed, err)
    assert not out.exists()


def test_missing_dot_on_path(tmp_path, capsys, monkeypatch):
    """The same with the real shutil.which and a PATH that holds no dot."""
    monkeypatch.setenv("PATH", str(tmp_path))
    assert cli.main(["show", str(TASK), "-o", str(tmp_path / "tree.png")]) == 2
    assert "apt-get install graphviz" in capsys.readouterr().err


@pytest.mark.parametrize("name", ["tree.jpg", "tree", "tree.dot"])
def test_unknown_suffix_names_the_supported_ones(tmp_path, capsys, name):
    assert cli.main(["show", str(TASK), "-o", str(tmp_path / name)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1, err
    assert ".svg, .png, .pdf" in err
    assert not (tmp_path / name).exists()


def test_dot_failing_shows_its_stderr(tmp_path, capsys, monkeypatch):
    fake = _fake_dot(tmp_path, 'sys.stdin.read()\nsys.stderr.write("Error: syntax error in line 3\\n")\n'
                               'sys.exit(1)')
    monkeypatch.setattr(cli.shutil, "which", lambda name, *a, **k: fake)
    out = tmp_path / "tree.svg"
    assert cli.main(["show", str(TASK), "-o", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1, err
    assert "failed" in err and "syntax error in line 3" in err
    assert not out.exists()


def test_dot_gets_the_dot_text_and_the_format(tmp_path, capsys, monkeypatch):
    seen = tmp_path / "seen.txt"
    fake = _fake_dot(tmp_path, f'open({str(seen)!r}, "w").write(" ".join(sys.argv[1:]) + "\\n" + sys.stdin.read())\n'
                               'sys.stdout.write("<svg/>")')
    monkeypatch.setattr(cli.shutil, "which", lambda name, *a, **k: fake)
    out = tmp_path / "tree.svg"
    assert cli.main(["show", str(TASK), "-o", str(out)]) == 0
    assert out.read_text() == "<svg/>"
    args, _, stdin = seen.read_text().partition("\n")
    assert args == "-Tsvg"
    assert stdin == render_dot(load_task(TASK, default_registry()).root)


def test_invalid_task_is_reported_before_drawing(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("task: bad\ntree:\n  sequence:\n    children:\n      - no_such_leaf: {}\n")
    assert cli.main(["show", str(bad), "-o", str(tmp_path / "tree.svg")]) == 2
    assert "error" in capsys.readouterr().err
    assert not (tmp_path / "tree.svg").exists()


def test_task_before_or_after_the_options_parses():
    ap = cli.build_parser()
    for argv in (["show", "T.yaml", "--dot"], ["show", "--dot", "T.yaml"], ["show", "-o", "x.svg", "T.yaml"]):
        args = ap.parse_args(argv)
        assert args.task == "T.yaml", argv
