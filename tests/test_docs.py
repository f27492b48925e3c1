"""Every command and file path that README.md and docs/*.md quote is valid.

- every relative markdown link points at a file that exists (and at a heading of it, for `#anchor`);
- every repository path quoted in code (`tasks/….yaml`, `rigs/….yaml`, `results/…`, `benchmarks/….py`,
  `docs/….md`, `tests/….py::test_name`, …) exists;
- every quoted `uibvs SUBCOMMAND …` names a real subcommand and its options parse with the CLI's own
  argparse parser; `uibvs study NAME …` names a registered study and its arguments parse with that
  study's parser; `python -m MODULE …` names an importable module, and `python -m MODULE` or
  `python benchmarks/X.py` arguments parse with the program's parser;
- README.md keeps the test command that `.ci/run` reads after the `<!-- test-command -->` marker.

Nothing is run: a program's parser is captured when its `main` reaches `parse_args`.
A quoted command with placeholders (`TASK`, `[--rig RIG]`, `…`) is a synopsis: only its
subcommand and option names are checked.
"""
from __future__ import annotations

import argparse
import functools
import importlib
import importlib.util
import pathlib
import re
import shlex
import unicodedata
from unittest import mock

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
PAGES = [ROOT / "README.md"] + sorted((ROOT / "docs").glob("*.md"))

# Top-level folders whose quoted paths must exist (`runs/` holds run outputs and is not checked).
REPO_DIRS = ("tasks", "rigs", "results", "benchmarks", "docs", "tests", "learned", "sim", "plugins",
             "experiments", "uibvs_bt", ".ci")
PATH_RE = re.compile(r"(?<![\w./-])((?:%s)/[\w./:-]*)" % "|".join(re.escape(d) for d in REPO_DIRS))
LINK_RE = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)\)")
FENCE_RE = re.compile(r"^```[^\n]*\n(.*?)^```[ \t]*$", re.S | re.M)


# ---------------------------------------------------------------------------------------------
# reading the pages

def _rel(page: pathlib.Path) -> str:
    return str(page.relative_to(ROOT))


@functools.lru_cache(maxsize=None)
def _parts(page: pathlib.Path) -> tuple[str, list[str], list[str]]:
    """(prose without code blocks, code blocks, inline code spans) of a page."""
    text = page.read_text()
    blocks = FENCE_RE.findall(text)
    prose = FENCE_RE.sub("", text)
    indented, kept, run = [], [], []
    previous_blank = True
    for line in prose.split("\n"):           # indented code blocks: 4 spaces after a blank line
        if line.startswith("    ") and (run or previous_blank):
            run.append(line[4:])
        else:
            if run:
                indented.append("\n".join(run))
                run = []
            kept.append(line)
        previous_blank = not line.strip()
    if run:
        indented.append("\n".join(run))
    prose = "\n".join(kept)
    spans = [re.sub(r"\s+", " ", s.replace("\\|", "|")).strip()
             for s in re.findall(r"`([^`]+)`", prose)]
    return prose, blocks + indented, spans


def _block_commands(block: str) -> list[str]:
    """The lines of a code block, with backslash continuations joined."""
    return [line.strip() for line in block.replace("\\\n", " ").split("\n") if line.strip()]


def _quoted_commands() -> list[tuple[str, str]]:
    out = []
    for page in PAGES:
        _, blocks, spans = _parts(page)
        for text in spans + [c for b in blocks for c in _block_commands(b)]:
            text = re.sub(r"^\$\s+", "", text)
            if re.match(r"(uibvs|python3?) ", text):
                out.append((_rel(page), text))
    return out


def _slug(heading: str) -> str:
    """GitHub's anchor for a heading."""
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", heading.strip()).lower()
    text = "".join(c for c in text if c in " -_" or unicodedata.category(c)[0] in "LN")
    return text.replace(" ", "-")


@functools.lru_cache(maxsize=None)
def _anchors(page: pathlib.Path) -> frozenset[str]:
    prose = FENCE_RE.sub("", page.read_text())
    seen: dict[str, int] = {}
    anchors = set()
    for heading in re.findall(r"^#{1,6} +(.+?) *#*$", prose, flags=re.M):
        slug = _slug(heading)
        n = seen.get(slug, 0)
        seen[slug] = n + 1
        anchors.add(slug if n == 0 else f"{slug}-{n}")
    return frozenset(anchors)


# ---------------------------------------------------------------------------------------------
# parsers of the programs the pages quote

class _Captured(Exception):
    def __init__(self, parser):
        self.parser = parser


def _capture_parser(main) -> argparse.ArgumentParser:
    """The argparse parser `main` builds, taken at its parse_args call (nothing after it runs)."""
    def grab(self, args=None, namespace=None):
        raise _Captured(self)
    with mock.patch.object(argparse.ArgumentParser, "parse_args", grab):
        try:
            main([])
        except _Captured as got:
            return got.parser
        except TypeError:                    # main() without an argv parameter
            try:
                main()
            except _Captured as got:
                return got.parser
    raise AssertionError(f"{main.__module__}.main never reached parse_args")


def _option_strings(parser: argparse.ArgumentParser) -> set[str]:
    names = set()
    for action in parser._actions:
        names.update(action.option_strings)
        if isinstance(action, argparse._SubParsersAction):
            for sub in action.choices.values():
                names |= _option_strings(sub)
    return names


def _parses(parser: argparse.ArgumentParser, argv: list[str]) -> str | None:
    """None if argv parses, else argparse's message."""
    messages = []
    with mock.patch.object(argparse.ArgumentParser, "error",
                           lambda self, message: (messages.append(message), (_ for _ in ()).throw(SystemExit(2)))):
        try:
            parser.parse_args(argv)
        except SystemExit:
            return messages[0] if messages else "exit"
    return None


@functools.lru_cache(maxsize=None)
def _cli_subparsers() -> dict[str, argparse.ArgumentParser]:
    from uibvs_bt.cli import build_parser
    ap = build_parser()
    action = next(a for a in ap._actions if isinstance(a, argparse._SubParsersAction))
    return dict(action.choices)


@functools.lru_cache(maxsize=None)
def _study_parser(name: str) -> argparse.ArgumentParser | None:
    from uibvs_bt.registry import STUDIES, PluginError, default_registry
    try:
        study = default_registry().get(STUDIES, name)
    except PluginError:
        return None
    return _capture_parser(study.factory)


@functools.lru_cache(maxsize=None)
def _module_parser(module: str) -> argparse.ArgumentParser | None:
    mod = importlib.import_module(module)
    return _capture_parser(mod.main) if callable(getattr(mod, "main", None)) else None


@functools.lru_cache(maxsize=None)
def _script_parser(path: str) -> argparse.ArgumentParser | None:
    spec = importlib.util.spec_from_file_location(f"_docs_{pathlib.Path(path).stem}", ROOT / path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return _capture_parser(mod.main) if callable(getattr(mod, "main", None)) else None


def _is_placeholder(token: str) -> bool:
    return (token in {"|", "…", "...", "[", "]"} or "…" in token or "<" in token
            or token.startswith("[") or (token.endswith("]") and "[" not in token)
            or token.endswith("...") or bool(re.fullmatch(r"[A-Z][A-Z_0-9]*(=[A-Z_0-9]+)?", token)))


def _option_names(tokens: list[str]) -> list[str]:
    names = []
    for tok in tokens:
        tok = tok.strip("[]")
        if re.match(r"--?[A-Za-z]", tok):
            names.append(tok.split("=", 1)[0])
    return names


def _no_abbreviations(parser: argparse.ArgumentParser) -> None:
    """Options must be quoted in full: `--speed` for `--speeds` is a mistake, not a shorthand."""
    parser.allow_abbrev = False
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for sub in action.choices.values():
                _no_abbreviations(sub)


def _check_args(parser: argparse.ArgumentParser, args: list[str], what: str) -> list[str]:
    if not args:                                          # the program named, not invoked
        return []
    _no_abbreviations(parser)
    if any(_is_placeholder(t) for t in args):            # a synopsis: option names only
        known = _option_strings(parser)
        return [f"{what}: unknown option {o}" for o in _option_names(args) if o not in known]
    message = _parses(parser, args)
    return [] if message is None else [f"{what}: {message}"]


def _problems_of(command: str) -> list[str]:
    try:
        tokens = shlex.split(command, comments=True)
    except ValueError as exc:
        return [f"cannot split: {exc}"]
    for i, tok in enumerate(tokens):              # a pipe or redirection ends this command
        if tok in ("|", "\\|", ">", ">>", "&&", ";", "2>&1"):
            tokens = tokens[:i]
            break
    if not tokens:
        return []
    if tokens[0] == "uibvs":
        subs = _cli_subparsers()
        if len(tokens) < 2 or tokens[1].startswith("-"):
            return []
        sub = tokens[1]
        if sub not in subs:
            return [f"no subcommand {sub!r} (uibvs has {', '.join(sorted(subs))})"]
        rest = tokens[2:]
        if sub == "study":
            name_at = next((i for i, t in enumerate(rest) if not t.startswith("-")), None)
            if name_at is None or _is_placeholder(rest[name_at]):
                return _check_args(subs[sub], [t for t in rest if t.startswith("-") or _is_placeholder(t)],
                                   "uibvs study")
            name = rest[name_at]
            if name.endswith((".yaml", ".yml")):          # a study file: FILE.yaml is a synopsis
                if pathlib.Path(name).stem.isupper():
                    return []
                from uibvs_bt.cli import study_file_argv
                name, first = study_file_argv(ROOT / name)
                rest = rest[:name_at + 1] + first + rest[name_at + 1:]
            parser = _study_parser(name)
            if parser is None:
                return [f"no study {name!r}"]
            return _check_args(parser, rest[name_at + 1:], f"uibvs study {name}")
        return _check_args(subs[sub], rest, f"uibvs {sub}")
    # python -m MODULE …, python benchmarks/X.py …
    rest = tokens[1:]
    if rest[:1] == ["-m"] and len(rest) > 1:
        module = rest[1]
        if importlib.util.find_spec(module) is None:
            return [f"no module {module!r}"]
        if module == "pytest":
            return []                                     # test paths are checked as paths
        parser = _module_parser(module)
        return [] if parser is None else _check_args(parser, rest[2:], f"python -m {module}")
    if rest and rest[0].endswith(".py"):
        if not (ROOT / rest[0]).is_file():
            return [f"no file {rest[0]}"]
        parser = _script_parser(rest[0])
        return [] if parser is None else _check_args(parser, rest[1:], f"python {rest[0]}")
    return []


# ---------------------------------------------------------------------------------------------
# the tests

def test_pages_exist():
    assert len(PAGES) > 1, "README.md and docs/*.md"


def test_relative_links_resolve():
    problems = []
    for page in PAGES:
        prose, _, _ = _parts(page)
        for target in LINK_RE.findall(prose):
            if re.match(r"[a-z][a-z+.-]*:", target):     # http:, https:, mailto:
                continue
            path, _, anchor = target.partition("#")
            dest = (page.parent / path).resolve() if path else page
            if not dest.exists():
                problems.append(f"{_rel(page)}: link to missing {target}")
            elif anchor and dest.suffix == ".md" and anchor not in _anchors(dest):
                problems.append(f"{_rel(page)}: link to {target}: no heading #{anchor} in {dest.name}")
    assert not problems, "\n".join(problems)


def test_quoted_repo_paths_exist():
    problems = []
    for page in PAGES:
        _, blocks, spans = _parts(page)
        for text in spans + blocks:
            for path in PATH_RE.findall(text):
                path = path.rstrip(".,:;")
                if re.search(r"[A-Z]{2,}|\*", path):        # placeholders: learned/weights/NAME.pt
                    continue
                file, _, test_name = path.partition("::")
                if not (ROOT / file).exists():
                    problems.append(f"{_rel(page)}: quotes missing {path}")
                elif test_name and not re.search(rf"^def {re.escape(test_name)}\(",
                                                 (ROOT / file).read_text(), flags=re.M):
                    problems.append(f"{_rel(page)}: quotes {path}: no such test")
    assert not problems, "\n".join(problems)


def test_quoted_commands_parse():
    commands = _quoted_commands()
    assert any(c.startswith("uibvs run ") for _, c in commands), "no uibvs run command found"
    problems = [f"{page}: `{cmd}`: {p}" for page, cmd in commands for p in _problems_of(cmd)]
    assert not problems, "\n".join(problems)


def test_readme_keeps_the_ci_test_command():
    text = (ROOT / "README.md").read_text()
    assert "<!-- test-command -->\n```bash\npython -m pytest -q\n```" in text


@pytest.mark.parametrize("command, wrong", [
    ("uibvs run tasks/calibrate_points.yaml --seeds 3", True),
    ("uibvs run tasks/calibrate_points.yaml --seed 3", False),
    ("uibvs runn tasks/calibrate_points.yaml", True),
    ("uibvs study exp1 --runs 10 --speed 1", True),
    ("uibvs study exp1 --runs 10 --speeds 1 2", False),
    ("uibvs study exp3 --runs 1", True),
    ("uibvs run TASK [--rig RIG] [--sed N]", True),
    ("python -m uibvs_learned.training.nothere --n 3", True),
])
def test_the_command_check_catches_mistakes(command, wrong):
    assert bool(_problems_of(command)) == wrong, _problems_of(command)
