"""YAML with positions: every mapping and list remembers where its keys and items were written,
so errors can point at `file:line:column`. Also the `Diagnostic` type all validation reports use.
"""
from __future__ import annotations

import contextlib
import gc
from dataclasses import dataclass
from pathlib import Path
import types
import typing
from typing import Any, NamedTuple

import yaml


class Mark(NamedTuple):
    """A position in a source file, printed as `file:line:column` so editors can jump to it.
    (A named tuple: a large task has one per YAML node, and tuples are cheap to make.)"""

    file: str
    line: int      # 1-based
    column: int    # 1-based

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.column}"


@dataclass
class Diagnostic:
    """One problem in a task or rig file, with what was expected and what was found."""

    mark: Mark | None
    message: str
    expected: str | None = None
    found: str | None = None
    hint: str | None = None

    def __str__(self) -> str:
        where = f"{self.mark}: " if self.mark else ""
        text = f"{where}error: {self.message}"
        if self.expected is not None:
            text += f" (expected {self.expected}"
            text += f", found {self.found})" if self.found is not None else ")"
        elif self.found is not None:
            text += f" (found {self.found})"
        if self.hint:
            text += f"; {self.hint}"
        return text

    def as_dict(self) -> dict:
        d = {"message": self.message, "expected": self.expected, "found": self.found, "hint": self.hint}
        if self.mark:
            d.update(file=self.mark.file, line=self.mark.line, column=self.mark.column)
        return d


class InvalidFile(Exception):
    """Raised with every diagnostic found, so the user can fix them all at once."""

    def __init__(self, diagnostics: list[Diagnostic]):
        self.diagnostics = list(diagnostics)
        super().__init__("\n".join(str(d) for d in self.diagnostics))


class LDict(dict):
    """A dict that knows where it, its keys and its values were written."""

    mark: Mark
    key_marks: dict
    value_marks: dict


class LList(list):
    """A YAML list that remembers where it and each item were written."""

    mark: Mark
    item_marks: list


def _mark(file: str, m) -> Mark:
    return Mark(file, m.line + 1, m.column + 1)


# Limits on what a task or rig file may be: far above any real one, low enough that a hostile or
# broken file (an alias bomb, /dev/zero, 10 000 nested lists) is an error, not a hang.
MAX_FILE_BYTES = 8 * 1024 * 1024
MAX_NODES = 1_000_000          # YAML nodes in all
MAX_ALIAS_NODES = 10_000       # nodes reached again through aliases (`*name`)
MAX_DEPTH = 200                # nesting of mappings and lists


class _TooLarge(Exception):
    pass


class _Budget:
    """Counts nodes as they are converted, so an alias bomb stops at MAX_NODES, not at memory."""

    def __init__(self) -> None:
        self.nodes = 0
        self.seen: set[int] = set()
        self.aliased = 0

    def take(self, node: yaml.Node, depth: int) -> None:
        self.nodes += 1
        if not isinstance(node, yaml.ScalarNode):    # bombs are built of collections: track those
            if id(node) in self.seen:
                self.aliased += 1
                if self.aliased > MAX_ALIAS_NODES:
                    raise _TooLarge(f"aliases expand to more than {MAX_ALIAS_NODES} nodes (an alias bomb?)")
            else:
                self.seen.add(id(node))
        if self.nodes > MAX_NODES:
            raise _TooLarge(f"more than {MAX_NODES} YAML nodes, far more than any task")
        if depth > MAX_DEPTH:
            raise _TooLarge(f"nested more than {MAX_DEPTH} levels deep")


_STR_TAG = "tag:yaml.org,2002:str"
_new_mark = tuple.__new__            # Mark(...) without the named tuple's Python-level __new__


def _convert(node: yaml.Node, file: str, diags: list[Diagnostic], budget: _Budget | None = None,
             depth: int = 0) -> Any:
    budget = budget or _Budget()
    budget.take(node, depth)
    if isinstance(node, yaml.MappingNode):
        out = LDict()
        m = node.start_mark
        out.mark = _new_mark(Mark, (file, m.line + 1, m.column + 1))
        out.key_marks, out.value_marks = key_marks, value_marks = {}, {}
        merged: list[LDict] = []
        for key_node, value_node in node.value:
            if key_node.tag == MERGE_TAG:          # `<<: *anchor` (or a list of them)
                merged += _merge_sources(value_node, key_node, file, diags, budget, depth)
                continue
            if key_node.tag == _STR_TAG and type(key_node) is yaml.ScalarNode:
                key = key_node.value               # the common case, without the constructor
                budget.nodes += 1
            else:
                key = _convert(key_node, file, diags, budget, depth + 1)
            km = key_node.start_mark
            if not isinstance(key, (str, int, float, bool)) or key is None:
                diags.append(Diagnostic(_mark(file, km), "mapping keys must be plain scalars", found=repr(key)))
                continue
            if key in out:
                diags.append(Diagnostic(_mark(file, km), f"duplicate key {key!r}",
                                        hint=f"first written at {key_marks[key]}"))
                continue
            out[key] = _convert(value_node, file, diags, budget, depth + 1)
            vm = value_node.start_mark
            key_marks[key] = _new_mark(Mark, (file, km.line + 1, km.column + 1))
            value_marks[key] = _new_mark(Mark, (file, vm.line + 1, vm.column + 1))
        for source in merged:                       # keys written here win; earlier merges win
            for key, value in source.items():
                if key not in out:
                    out[key] = value
                    key_marks[key] = source.key_marks[key]
                    value_marks[key] = source.value_marks[key]
        return out
    if isinstance(node, yaml.SequenceNode):
        out = LList(_convert(n, file, diags, budget, depth + 1) for n in node.value)
        out.mark = _mark(file, node.start_mark)
        out.item_marks = [_new_mark(Mark, (file, n.start_mark.line + 1, n.start_mark.column + 1))
                          for n in node.value]
        return out
    if node.tag == _STR_TAG:
        return node.value
    # other scalars resolve exactly as yaml.safe_load would (int, float, bool, null)
    try:
        construct = _SCALARS.yaml_constructors.get(node.tag) or _SCALARS.yaml_constructors[None]
        return construct(_SCALARS, node)           # no memo: nothing kept from one file to the next
    except Exception as exc:      # e.g. `!!int abc` (ValueError) or an unknown `!tag`
        problem = getattr(exc, "problem", None) or f"{type(exc).__name__}: {exc}"
        diags.append(Diagnostic(_mark(file, node.start_mark), f"invalid YAML value: {problem}",
                                expected="a plain value (string, number, true/false, null)",
                                found=f"{node.tag} {node.value!r}" if isinstance(node, yaml.ScalarNode)
                                else node.tag))
        return None


_SCALARS = yaml.constructor.SafeConstructor()
# libyaml's parser when PyYAML has it (the wheels do): ~15x faster on a large task, same nodes
# and marks; the pure-Python one otherwise.
_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
MERGE_TAG = "tag:yaml.org,2002:merge"


def _merge_sources(value_node: yaml.Node, key_node: yaml.Node, file: str, diags: list[Diagnostic],
                   budget: _Budget, depth: int) -> list:
    """The mappings a merge key `<<` names: one mapping, or a list of them (YAML 1.1 merge)."""
    nodes = value_node.value if isinstance(value_node, yaml.SequenceNode) else [value_node]
    sources = []
    for n in nodes:
        if not isinstance(n, yaml.MappingNode):
            diags.append(Diagnostic(_mark(file, n.start_mark), "a merge key '<<' takes a mapping or a list of "
                                    "mappings", expected="<<: *anchor", found=n.tag.rsplit(":", 1)[-1]))
            continue
        sources.append(_convert(n, file, diags, budget, depth + 1))
    return sources


def parse_yaml(text: str, file: str) -> tuple[Any, list[Diagnostic]]:
    """Parse YAML text into LDict/LList/scalars; syntax errors and duplicate keys as diagnostics."""
    diags: list[Diagnostic] = []
    try:
        node = yaml.compose(text, Loader=_LOADER)
    except RecursionError:
        return None, [Diagnostic(Mark(file, 1, 1), f"the file is nested too deeply to read "
                                                   f"(more than {MAX_DEPTH} levels is never a task)")]
    except yaml.MarkedYAMLError as exc:
        m = exc.problem_mark or exc.context_mark
        mark = _mark(file, m) if m else Mark(file, 1, 1)
        hint = exc.context or None
        if hint and exc.context_mark is not None and _mark(file, exc.context_mark) != mark:
            hint += f" started at {_mark(file, exc.context_mark)}"
        return None, [Diagnostic(mark, f"YAML syntax error: {exc.problem or exc}", hint=hint)]
    except yaml.YAMLError as exc:
        return None, [Diagnostic(Mark(file, 1, 1), f"YAML error: {exc}")]
    if node is None:
        return None, [Diagnostic(Mark(file, 1, 1), "the file is empty", expected="a mapping")]
    try:
        return _convert(node, file, diags), diags
    except _TooLarge as exc:
        return None, [Diagnostic(Mark(file, 1, 1), f"the file is too large to be a task or rig: {exc}")]


@contextlib.contextmanager
def gc_paused():
    """Pause Python's cyclic garbage collector while a file is read and validated: the located
    data is ~10 objects per YAML node and holds no cycles, but building 100 000s of them sets
    off full collections that, on a 10 000-leaf task, took 60 % of validation's time."""
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was_enabled:
            gc.enable()


def load_yaml_file(path: Path) -> tuple[Any, list[Diagnostic]]:
    """Parse a file into located data; a file that cannot be read is a diagnostic, not a crash."""
    with gc_paused():
        return _load_yaml_file(path)


def _load_yaml_file(path: Path) -> tuple[Any, list[Diagnostic]]:
    try:
        with open(path, "rb") as f:
            data = f.read(MAX_FILE_BYTES + 1)        # bounded: /dev/zero is not read to the end
    except OSError as exc:
        return None, [Diagnostic(None, f"cannot read {path}: {exc.strerror or exc}")]
    first = Mark(str(path), 1, 1)
    if len(data) > MAX_FILE_BYTES:
        return None, [Diagnostic(first, f"the file is larger than {MAX_FILE_BYTES // (1024 * 1024)} MB; "
                                        f"no task or rig file is")]
    if b"\0" in data:
        return None, [Diagnostic(first, "this is a binary file, not a YAML text file",
                                 found=f"a NUL byte at offset {data.index(bytes(1))}")]
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data[:exc.start].count(b"\n") + 1
        return None, [Diagnostic(Mark(str(path), line, 1), "the file is not UTF-8 text",
                                 found=f"byte 0x{data[exc.start]:02x} at offset {exc.start}",
                                 hint="save it as UTF-8")]
    return parse_yaml(text, str(path))


def plain(value: Any) -> Any:
    """Strip position information: LDict/LList → dict/list (for writing resolved files)."""
    if isinstance(value, dict):
        return {k: plain(v) for k, v in value.items()}
    if isinstance(value, list):
        return [plain(v) for v in value]
    return value


def mark_of(container: Any, key: Any, default: Mark | None = None) -> Mark | None:
    """Where `container[key]` was written (value position), falling back to the container."""
    if isinstance(container, LDict) and key in container.value_marks:
        return container.value_marks[key]
    if isinstance(container, LList) and isinstance(key, int) and key < len(container.item_marks):
        return container.item_marks[key]
    return getattr(container, "mark", default)


def key_mark_of(container: Any, key: Any) -> Mark | None:
    """Where `key` itself was written (for "unknown key" errors), else the container's mark."""
    if isinstance(container, LDict) and key in container.key_marks:
        return container.key_marks[key]
    return getattr(container, "mark", None)


# -- parameter types in messages and tables --------------------------------------------------
def type_label(f) -> str:
    """Readable type of a parameter; blackboard ports and rig roles say what they refer to."""
    for m in f.metadata:
        if hasattr(m, "direction") and hasattr(m, "type_name"):
            return f"key {m.direction}: {m.type_name}"
        if hasattr(m, "kind") and not callable(m):
            if m.kind == "axes":
                return "robot axes" if "list" in str(f.annotation) else "robot axis"
            return f"{m.kind[:-1]} role" + ("s" if "list" in str(f.annotation) else "")
    return annotation_label(f.annotation)


def annotation_label(ann) -> str:
    """A type annotation as users read it, e.g. "float | list[float] | None"."""
    args = typing.get_args(ann)
    origin = typing.get_origin(ann)
    if origin is typing.Annotated:            # e.g. uibvs_bt.numbers.Positive: "float > 0"
        positive = any(getattr(getattr(m, "func", None), "__name__", "") == "_positive" for m in args[1:])
        return annotation_label(args[0]) + (" > 0" if positive else "")
    if origin is typing.Union or isinstance(ann, types.UnionType):
        return " | ".join("None" if a is type(None) else annotation_label(a) for a in args)
    if origin is typing.Literal:
        return "one of " + ", ".join(repr(a) for a in args)
    if origin is not None:
        name = getattr(origin, "__name__", str(origin))
        return f"{name}[{', '.join(annotation_label(a) for a in args)}]"
    return getattr(ann, "__name__", str(ann))
