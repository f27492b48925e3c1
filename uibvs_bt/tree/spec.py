"""Task files: load, resolve includes and subtrees, validate — every error at once, with position.

A task file::

    task: calibrate                  # name (required)
    description: ...
    rig: ../rigs/stage.yaml          # default rig, relative to this file
    include: [common.yaml]           # files whose `subtrees` become usable here
    params: {speed: 8000}            # task parameters, used as ${speed}; `--set speed=...` overrides
    subtrees:
      servo_to:                      # a named, parameterised subtree
        params: {detector: null, label: null}     # null = required, else the default
        tree: {sequence: {children: [...]}}
    tree:                            # the root node
      sequence:
        children:
          - subtree: {use: servo_to, with: {detector: cone_vertex, label: home}}

A node is a one-key mapping ``{type: {params}}``. Composites take ``children: [...]``,
decorators ``child: {...}``; every node may have a display ``name``.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from ..registry import Registry, did_you_mean
from .ports import KEY_PATTERN, ports_of, roles_of, key_name
from .source import (Diagnostic, InvalidFile, LDict, LList, Mark, gc_paused, key_mark_of,
                     load_yaml_file, mark_of, plain, type_label)


# -- composites and decorators -------------------------------------------------------------------
class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid")


class SequenceParams(_Strict):
    """Run children in order; fail as soon as one fails."""
    memory: bool = Field(True, description="resume at the running child instead of restarting")


class SelectorParams(_Strict):
    """Try children in order until one succeeds (fallback)."""
    memory: bool = Field(True, description="resume at the running child instead of restarting")


class ParallelParams(_Strict):
    """Tick all children every tick."""
    policy: Literal["success_on_all", "success_on_one"] = Field(
        "success_on_all", description="when the parallel succeeds")


class RetryParams(_Strict):
    """Re-run the child after a failure, up to `attempts` times in all."""
    attempts: int = Field(2, ge=1, description="total attempts")


class TimeoutParams(_Strict):
    """Fail (and halt the child) if it runs longer than `seconds` on the rig's clock."""
    seconds: float = Field(gt=0, description="time limit")


class RepeatParams(_Strict):
    """Run the child `count` times; fail on its first failure."""
    count: int = Field(ge=1, description="number of successful runs")


class InvertParams(_Strict):
    """Success ↔ failure."""


class ForceSuccessParams(_Strict):
    """Report success whether the child succeeded or failed."""


class ForceFailureParams(_Strict):
    """Report failure whether the child succeeded or failed."""


COMPOSITES: dict[str, type[BaseModel]] = {"sequence": SequenceParams, "selector": SelectorParams,
                                          "parallel": ParallelParams}
DECORATORS: dict[str, type[BaseModel]] = {"retry": RetryParams, "timeout": TimeoutParams,
                                          "repeat": RepeatParams, "invert": InvertParams,
                                          "force_success": ForceSuccessParams,
                                          "force_failure": ForceFailureParams}
TASK_KEYS = ("task", "description", "rig", "include", "params", "subtrees", "tree")


@dataclass
class NodeSpec:
    """One validated node of the tree."""

    type: str
    kind: str                      # "leaf", "composite" or "decorator"
    name: str
    mark: Mark
    params: BaseModel | None
    children: list["NodeSpec"] = field(default_factory=list)
    # where each parameter's value was written (for data-flow diagnostics)
    marks: dict = field(default_factory=dict, repr=False, compare=False)

    def walk(self):
        yield self
        for c in self.children:
            yield from c.walk()

    def as_data(self) -> dict:
        """The node as plain data (for the resolved task written into run records)."""
        body = {"name": self.name}
        if self.params is not None:
            body.update(self.params.model_dump(exclude_defaults=True, mode="json"))
        if self.kind == "composite":
            body["children"] = [c.as_data() for c in self.children]
        elif self.kind == "decorator":
            body["child"] = self.children[0].as_data()
        return {self.type: body}


@dataclass
class TaskSpec:
    """A validated task file: the tree, its parameters as resolved, and where it came from."""

    name: str
    file: Path
    root: NodeSpec
    description: str = ""
    rig: Path | None = None
    params: dict = field(default_factory=dict)
    params_from_rig: dict = field(default_factory=dict)   # the rig's task_params this task took

    def as_data(self) -> dict:
        data = {"task": self.name, "description": self.description, "params": self.params}
        if self.params_from_rig:
            data["params_from_rig"] = self.params_from_rig
        return {**data, "tree": self.root.as_data()}


@dataclass
class _Subtree:
    name: str
    params: dict            # name → default (None = required)
    tree: Any
    mark: Mark
    file: Path
    param_marks: dict = field(default_factory=dict)     # name → where its default was written


# -- parameter errors ------------------------------------------------------------------------
def _locate(body: Any, loc: tuple) -> tuple[tuple, Mark | None]:
    """The part of `loc` that exists in the written data and where its value was written
    (pydantic adds union members such as 'float' to `loc`; those are not in the file)."""
    path, mark, cur = [], None, body
    for part in loc:
        if isinstance(cur, dict) and part in cur:
            mark, cur = mark_of(cur, part, mark), cur[part]
        elif isinstance(cur, list) and isinstance(part, int) and 0 <= part < len(cur):
            mark, cur = mark_of(cur, part, mark), cur[part]
        else:
            break
        path.append(part)
    return tuple(path), mark


def pydantic_diagnostics(exc: ValidationError, model: type[BaseModel], body: Any, node_mark: Mark | None,
                         what: str) -> tuple[list[Diagnostic], set[str]]:
    """One diagnostic per wrong parameter (unknown, missing, wrong type or value), each with what
    was expected and what was found; also the names of the top-level fields in error."""
    fields = list(model.model_fields)
    diags: list[Diagnostic] = []
    bad: set[str] = set()
    grouped: dict[tuple, list[dict]] = {}
    # a misspelt required parameter is one mistake: "unknown 'secnds', did you mean 'seconds'?"
    # without a second "missing required parameter 'seconds'"
    meant = {did_you_mean(str(e["loc"][0]), fields) for e in exc.errors()
             if e["type"] == "extra_forbidden" and e["loc"]}
    for e in exc.errors():
        loc = tuple(e["loc"])
        top = loc[0] if loc else None
        if top is not None:
            bad.add(str(top))
        if e["type"] == "extra_forbidden":
            hint = did_you_mean(str(top), fields)
            diags.append(Diagnostic(key_mark_of(body, top) or node_mark, f"unknown parameter {top!r} for {what}",
                                    expected=", ".join(fields) or "no parameters", found=repr(top),
                                    hint=f"did you mean {hint!r}?" if hint else None))
        elif e["type"] == "missing" and len(loc) == 1:
            if top in meant:
                continue
            f = model.model_fields.get(top)
            desc = f.description if f is not None else ""
            diags.append(Diagnostic(node_mark, f"missing required parameter {top!r} for {what}",
                                    expected=f"{top}: <{desc or 'value'}>", found="nothing"))
        else:
            grouped.setdefault(_locate(body, loc)[0] or loc[:1], []).append(e)
    for path, errs in grouped.items():
        top = path[0] if path else None
        mark = _locate(body, path)[1] or mark_of(body, top, node_mark)
        msgs = list(dict.fromkeys(e["msg"] for e in errs))
        f = model.model_fields.get(top) if isinstance(top, str) else None
        type_error = all(e["type"].endswith(("_type", "_parsing")) for e in errs)
        if f is not None and (len(errs) > 1 or (type_error and len(path) == 1)):
            expected = type_label(f)             # e.g. "int", "float | list[float] | None"
        elif msgs[0].startswith("Input should be "):
            expected = msgs[0][len("Input should be "):].split(", unable to")[0]   # "greater than 0"
        else:
            expected = type_label(f) if f is not None else None
        where = ".".join(str(x) for x in path) or "(all)"
        diags.append(Diagnostic(mark, f"parameter {where!r} of {what}: {'; '.join(msgs)}",
                                expected=expected, found=repr(errs[0].get("input"))))
    return diags, bad


# -- loading with includes -------------------------------------------------------------------
PARAM_REF = re.compile(r"\$\{([A-Za-z_][A-Za-z0-9_]*)\}")


def search_path(extra: list[Path] | None = None) -> list[Path]:
    """Where includes are looked for after the including file's folder: `extra`, then the
    folders in $UIBVS_TASK_PATH."""
    import os
    dirs = list(extra or [])
    dirs += [Path(p) for p in os.environ.get("UIBVS_TASK_PATH", "").split(os.pathsep) if p]
    return dirs


class TaskLoader:
    """Loads one task file and validates it against the registry (and a rig's roles, if given)."""

    def __init__(self, registry: Registry, rig_roles: dict[str, set[str]] | None = None,
                 include_path: list[Path] | None = None):
        self.registry = registry
        self.rig_roles = rig_roles
        self.include_path = search_path(include_path)
        self.diags: list[Diagnostic] = []
        self._unresolved: set[Mark] = set()       # where an unknown ${param} was reported
        self.subtrees: dict[str, _Subtree] = {}
        self._task_env: dict = {}
        self._task_marks: dict = {}     # task parameter → where its value was written
        self._loaded: set[Path] = set()  # files whose subtrees are collected (diamond includes)

    # public --------------------------------------------------------------------------------
    def load(self, path: Path | str, overrides: dict[str, Any] | None = None,
             rig_params: dict[str, Any] | None = None) -> TaskSpec:
        """Return the validated task or raise InvalidFile with every problem found."""
        path, read = _pre_read(path)
        doc = self._read(path, read)
        if doc is None:
            raise InvalidFile(self.diags)
        self._loaded.add(path.resolve())
        self._collect_subtrees(doc, path, [path.resolve()])
        declared = doc.get("params") if isinstance(doc.get("params"), dict) else {}
        from_rig = {k: v for k, v in (rig_params or {}).items() if k in declared and k not in (overrides or {})}
        params = self._task_params(doc, path, {**from_rig, **(overrides or {})})
        self._task_env = params
        raw_params = doc.get("params")
        self._task_marks = {k: mark_of(raw_params, k) for k in params
                            if isinstance(raw_params, LDict) and k in raw_params.value_marks
                            and k not in (overrides or {}) and k not in from_rig}
        name = doc.get("task")
        if not isinstance(name, str) or not name:
            self._err(mark_of(doc, "task") if "task" in doc else doc.mark,
                      "missing task name" if "task" not in doc else "task name must be a string",
                      expected="task: <name>", found=None if "task" not in doc else repr(name))
            name = path.stem
        root = None
        if "tree" not in doc:
            self._err(doc.mark, "missing 'tree'", expected="tree: <root node>")
        else:
            root = self._node(self._subst(doc["tree"], params, mark_of(doc, "tree"), self._task_marks),
                              mark_of(doc, "tree"), stack=())
        if root is not None:
            self._check_dataflow(root)
        if self.diags:
            raise InvalidFile(self._unique(self.diags))
        rig = doc.get("rig")
        return TaskSpec(name, path, root, str(doc.get("description", "") or ""),
                        (path.parent / rig) if isinstance(rig, str) else None, plain(params), plain(from_rig))

    # helpers ----------------------------------------------------------------------------------
    def _err(self, mark, message, expected=None, found=None, hint=None) -> None:
        self.diags.append(Diagnostic(mark, message, expected, found, hint))

    @staticmethod
    def _unique(diags: list[Diagnostic]) -> list[Diagnostic]:
        """Drop repeats (a subtree used several times reports a problem in its body once)."""
        seen, out = set(), []
        for d in diags:
            k = (d.mark, d.message, d.expected, d.found, d.hint)
            if k not in seen:
                seen.add(k)
                out.append(d)
        return out

    def _read(self, path: Path, read: TaskFile | None = None) -> LDict | None:
        doc, diags = (read.doc, read.diags) if read is not None else load_yaml_file(path)
        self.diags.extend(diags)
        if doc is None:
            return None
        if not isinstance(doc, LDict):
            self._err(getattr(doc, "mark", Mark(str(path), 1, 1)), "a task file must be a mapping",
                      expected="task:, tree:, …", found=_kind_of(doc))
            return None
        for key in doc:
            if key not in TASK_KEYS:
                hint = did_you_mean(str(key), TASK_KEYS)
                self._err(key_mark_of(doc, key), f"unknown top-level key {key!r}",
                          expected=", ".join(TASK_KEYS), found=repr(key), hint=f"did you mean {hint!r}?" if hint else None)
        return doc

    def _resolve_include(self, name: str, base: Path) -> Path | None:
        for folder in [base.parent, *self.include_path]:
            cand = folder / name
            try:
                if cand.is_file():
                    return cand
            except (OSError, ValueError):     # a name the file system cannot hold: not there
                continue
        return None

    def _collect_subtrees(self, doc: LDict, path: Path, chain: list[Path]) -> None:
        includes = doc.get("include") or []
        if isinstance(includes, str):
            includes = LList([includes])
            includes.mark, includes.item_marks = mark_of(doc, "include"), [mark_of(doc, "include")]
        if not isinstance(includes, list):
            self._err(mark_of(doc, "include"), "include must be a list of file names",
                      found=type(includes).__name__)
            includes = []
        for i, inc in enumerate(includes):
            mark = mark_of(includes, i)
            if not isinstance(inc, str):
                self._err(mark, "include entries must be file names", found=repr(inc))
                continue
            target = self._resolve_include(inc, path)
            if target is None:
                searched = ", ".join(str(d) for d in [path.parent, *self.include_path])
                self._err(mark, f"include not found: {inc!r}", expected="an existing task file",
                          found=repr(inc), hint=f"searched {searched}")
                continue
            if target.resolve() in chain:
                cycle = " → ".join(p.name for p in chain[chain.index(target.resolve()):] + [target])
                self._err(mark, f"include cycle: {cycle}")
                continue
            if target.resolve() in self._loaded:      # already included through another file
                continue
            self._loaded.add(target.resolve())
            sub = self._read(target)
            if sub is not None:
                self._collect_subtrees(sub, target, chain + [target.resolve()])
        subtrees = doc.get("subtrees") or {}
        if not isinstance(subtrees, dict):
            self._err(mark_of(doc, "subtrees"), "subtrees must be a mapping of name → definition",
                      found=type(subtrees).__name__)
            return
        for name, body in subtrees.items():
            mark = key_mark_of(subtrees, name)
            if name in self.subtrees:
                prev = self.subtrees[name]
                self._err(mark, f"duplicate subtree name {name!r}", hint=f"already defined at {prev.mark}")
                continue
            if not isinstance(body, LDict) or "tree" not in body:
                self._err(mark, f"subtree {name!r} needs a 'tree'", expected="{params: {...}, tree: <node>}")
                continue
            extra = [k for k in body if k not in ("params", "tree", "description")]
            for k in extra:
                self._err(key_mark_of(body, k), f"unknown key {k!r} in subtree {name!r}",
                          expected="params, tree, description")
            params = body.get("params") or {}
            if isinstance(params, list):
                params = {p: None for p in params}
            if not isinstance(params, dict):
                self._err(mark_of(body, "params"), "subtree params must be a mapping name → default",
                          found=type(params).__name__)
                params = {}
            pmarks = {k: mark_of(params, k) for k in params} if isinstance(params, LDict) else {}
            self.subtrees[name] = _Subtree(name, dict(params), body["tree"], mark, path, pmarks)

    def _task_params(self, doc: LDict, path: Path, overrides: dict) -> dict:
        params = doc.get("params") or {}
        if not isinstance(params, dict):
            self._err(mark_of(doc, "params"), "params must be a mapping", found=type(params).__name__)
            params = {}
        merged = dict(params)
        for k, v in overrides.items():
            if k not in params:
                hint = did_you_mean(k, params)
                where = key_mark_of(doc, "params") if "params" in doc else Mark(str(path), 1, 1)
                self._err(where, f"--set {k}: the task has no parameter {k!r}",
                          expected=", ".join(params) or "no parameters", found=repr(k),
                          hint=f"did you mean {hint!r}?" if hint else None)
                continue
            merged[k] = v
        return merged

    def _subst(self, value, env: dict, mark: Mark | None, marks: dict | None = None):
        """Replace ${name} by parameter values, keeping positions (a whole-string reference
        keeps the parameter's type, e.g. a number or a list). A value that is one whole
        reference takes the position where the parameter's value was written (`marks`), so
        an error in it points at e.g. the subtree call's `with:` rather than the template."""
        marks = marks or {}

        def source(v, default):
            m = PARAM_REF.fullmatch(v) if isinstance(v, str) else None
            return marks.get(m.group(1), default) if m and m.group(1) in env else default

        if isinstance(value, LDict):
            out = LDict()
            out.mark, out.key_marks = value.mark, value.key_marks
            out.value_marks = dict(value.value_marks)
            for k, v in value.items():
                out[k] = self._subst(v, env, mark_of(value, k), marks)
                if k in out.value_marks:
                    out.value_marks[k] = source(v, out.value_marks[k])
            return out
        if isinstance(value, LList):
            out = LList(self._subst(v, env, mark_of(value, i), marks) for i, v in enumerate(value))
            out.mark = value.mark
            out.item_marks = [source(v, m) for v, m in zip(value, value.item_marks)]
            return out
        if isinstance(value, str) and "${" in value:
            whole = PARAM_REF.fullmatch(value)
            unknown = [ref for ref in dict.fromkeys(PARAM_REF.findall(value)) if ref not in env]
            for ref in unknown:
                hint = did_you_mean(ref, env)
                self._err(mark, f"unknown parameter ${{{ref}}}", expected=", ".join(env) or "no parameters",
                          found=f"${{{ref}}}", hint=f"did you mean ${{{hint}}}?" if hint else None)
            if unknown:
                self._unresolved.add(mark)         # reported once: not again as a bad value
                return value
            if whole:
                return env[whole.group(1)]
            return PARAM_REF.sub(lambda m: str(env[m.group(1)]), value)
        return value

    # nodes -------------------------------------------------------------------------------------
    # After an error a node is still returned when possible (with unvalidated, partial params),
    # so its children, rig roles and blackboard keys are checked too; such a tree never leaves
    # `load`, which raises when any diagnostic was reported.
    def _node(self, raw, mark: Mark | None, stack: tuple[str, ...]) -> NodeSpec | None:
        if not isinstance(raw, LDict) or len(raw) != 1:
            found = f"{len(raw)} keys ({', '.join(map(str, raw))})" if isinstance(raw, dict) else repr(raw)
            self._err(getattr(raw, "mark", mark), "a node must be a mapping with exactly one key, its type",
                      expected="{sequence: {...}} or {point_servo: {...}}", found=found)
            return None
        (ntype, body), = raw.items()
        nmark = key_mark_of(raw, ntype)
        if body is None:
            body = LDict()
            body.mark, body.key_marks, body.value_marks = nmark, {}, {}
        if not isinstance(body, LDict):
            self._err(mark_of(raw, ntype), f"the parameters of {ntype!r} must be a mapping",
                      expected="a mapping", found=repr(plain(body)))
            return None
        if ntype == "subtree":
            return self._subtree(body, nmark, stack)
        if ntype in COMPOSITES or ntype in DECORATORS:
            return self._control(ntype, body, nmark, stack)
        leaves = self.registry.plugins["leaves"]
        if ntype not in leaves:
            known = list(leaves) + list(COMPOSITES) + list(DECORATORS) + ["subtree"]
            hint = did_you_mean(str(ntype), known)
            self._err(nmark, f"unknown node type {ntype!r}",
                      expected="a leaf, composite, decorator or subtree", found=repr(ntype),
                      hint=f"did you mean {hint!r}?" if hint else f"known leaves: {', '.join(sorted(leaves))}")
            return None
        model = leaves[ntype].params_model
        name, params = self._params(model, body, nmark, ntype)
        self._check_roles(model, params, body, ntype)
        return NodeSpec(ntype, "leaf", name or ntype, nmark, params, marks=dict(body.value_marks))

    def _params(self, model: type[BaseModel], body: LDict, nmark: Mark, ntype: str,
                skip: tuple[str, ...] = ()):
        """(name, params); on errors the params are built unvalidated from the fields that are
        fine, for the checks that follow."""
        data = {k: plain(v) for k, v in body.items() if k not in ("name",) + skip}
        name = body.get("name")
        if name is not None and not isinstance(name, str):
            self._err(mark_of(body, "name"), "name must be a string", expected="a string", found=repr(name))
            name = None
        try:
            return name, model.model_validate(data)
        except ValidationError as exc:
            diags, bad = pydantic_diagnostics(exc, model, body, nmark, ntype)
            self.diags.extend(d for d in diags if d.mark not in self._unresolved)
            ok = {k: v for k, v in data.items() if k in model.model_fields and k not in bad}
            return name, model.model_construct(**ok)

    def _check_roles(self, model, params: BaseModel, body: LDict, what: str) -> None:
        if self.rig_roles is None:
            return
        for fname, ref in roles_of(model).items():
            value = getattr(params, fname, None)
            if value is None or ref.kind not in self.rig_roles:      # e.g. axes the rig cannot tell
                continue
            known = self.rig_roles[ref.kind]
            values = list(value) if isinstance(value, (list, dict)) else [value]    # a dict: by its keys
            raw = body.get(fname)
            for i, v in enumerate(values):
                if v not in known:
                    hint = did_you_mean(str(v), known)
                    where = (mark_of(raw, i) if isinstance(raw, LList) else
                             key_mark_of(raw, v) if isinstance(raw, LDict) else mark_of(body, fname))
                    self._err(where, f"{what}.{fname}: the rig has no {ROLE_NOUN[ref.kind]} {v!r}",
                              expected=", ".join(sorted(known)) or f"no {ref.kind}", found=repr(v),
                              hint=f"did you mean {hint!r}?" if hint else None)

    def _control(self, ntype, body: LDict, nmark: Mark, stack) -> NodeSpec | None:
        is_comp = ntype in COMPOSITES
        model = COMPOSITES.get(ntype) or DECORATORS[ntype]
        want, other = ("children", "child") if is_comp else ("child", "children")
        name, params = self._params(model, body, nmark, ntype, skip=("children", "child"))
        children: list[NodeSpec] = []

        def add(items, marks_of) -> None:
            for i, c in enumerate(items):
                spec = self._node(c, marks_of(i), stack)
                if spec is not None:
                    children.append(spec)

        if other in body:
            self._err(key_mark_of(body, other), f"{ntype} takes '{want}', not '{other}'",
                      expected="a list of nodes" if is_comp else "exactly one node",
                      found=f"'{other}'")
        if want not in body:
            if other in body:         # reported above; still check what was written there
                alt = body[other]
                if isinstance(alt, list):
                    add(alt, lambda i: mark_of(alt, i))
                elif alt is not None:
                    add([alt], lambda i: mark_of(body, other))
            else:
                self._err(nmark, f"wrong child count for {ntype}",
                          expected=f"'{want}:' with " + ("at least 1 child" if is_comp else "exactly 1 child"),
                          found="no children")
        else:
            raw = body[want]
            if is_comp:
                if isinstance(raw, list) and raw:
                    add(raw, lambda i: mark_of(raw, i))
                elif isinstance(raw, list) or raw is None:
                    self._err(key_mark_of(body, want), f"wrong child count for {ntype}",
                              expected="at least 1 child", found="0 children")
                else:
                    self._err(key_mark_of(body, want), f"the children of {ntype} must be a list",
                              expected="a list of nodes", found=type(raw).__name__,
                              hint="write each child as an item: '- point_servo: {...}'")
                    if isinstance(raw, dict):
                        add([raw], lambda i: mark_of(body, want))
            else:
                if raw is None:
                    self._err(key_mark_of(body, want), f"wrong child count for {ntype}",
                              expected="exactly 1 child", found="0 children")
                elif isinstance(raw, list):
                    self._err(key_mark_of(body, want), f"wrong child count for {ntype}", expected="exactly 1 child",
                              found=f"a list of {len(raw)}", hint="wrap several nodes in a sequence")
                    add(raw, lambda i: mark_of(raw, i))
                else:
                    add([raw], lambda i: mark_of(body, want))
        return NodeSpec(ntype, "composite" if is_comp else "decorator", name or ntype, nmark, params,
                        children)

    def _subtree(self, body: LDict, nmark: Mark, stack) -> NodeSpec | None:
        extra = [k for k in body if k not in ("use", "with", "name")]
        for k in extra:
            hint = did_you_mean(str(k), ("use", "with", "name"))
            self._err(key_mark_of(body, k), f"unknown key {k!r} in subtree call", expected="use, with, name",
                      found=repr(k), hint=f"did you mean {hint!r}?" if hint else None)
        use = body.get("use")
        if not isinstance(use, str):
            self._err(mark_of(body, "use", nmark) if "use" in body else nmark,
                      "subtree call needs 'use: <subtree name>'", expected="use: <subtree name>",
                      found=repr(use) if "use" in body else "no 'use'")
            return None
        sub = self.subtrees.get(use)
        if sub is None:
            hint = did_you_mean(use, self.subtrees)
            self._err(mark_of(body, "use"), f"unknown subtree {use!r}",
                      expected=", ".join(sorted(self.subtrees)) or "no subtrees defined", found=repr(use),
                      hint=f"did you mean {hint!r}?" if hint else None)
            return None
        if use in stack:
            self._err(mark_of(body, "use"), f"subtree recursion: {' → '.join(stack + (use,))}")
            return None
        args = body.get("with") or {}
        if not isinstance(args, dict):
            self._err(mark_of(body, "with"), "'with' must be a mapping of parameter values",
                      expected="a mapping", found=repr(plain(args)))
            return None
        env = dict(self._task_env)          # task parameters are visible in subtrees too
        marks = dict(self._task_marks)
        for k, v in args.items():
            if k not in sub.params:
                hint = did_you_mean(str(k), sub.params)
                self._err(key_mark_of(args, k), f"subtree {use!r} has no parameter {k!r}",
                          expected=", ".join(sub.params) or "no parameters", found=repr(k),
                          hint=f"did you mean {hint!r}?" if hint else None)
            else:
                env[k] = v
                marks[k] = mark_of(args, k)
        missing = False
        for k, default in sub.params.items():
            if k not in args:
                if default is None:
                    missing = True
                    self._err(nmark, f"subtree {use!r} needs parameter {k!r}", expected=f"with: {{{k}: ...}}",
                              found="no value")
                else:
                    env[k] = default
                    if k in sub.param_marks:
                        marks[k] = sub.param_marks[k]
                    else:
                        marks.pop(k, None)
        before = len(self.diags)
        node = self._node(self._subst(sub.tree, env, sub.mark, marks), sub.mark, stack + (use,))
        if missing:
            # the body cannot be checked without the missing values: keep its structure (for the
            # data flow) but not the errors that follow from the missing parameter
            del self.diags[before:]
        if node is not None and isinstance(body.get("name"), str):
            node.name = body["name"]
        return node

    # data flow -----------------------------------------------------------------------------------
    def _check_dataflow(self, root: NodeSpec) -> None:
        """Keys must be written (by an earlier leaf in tick order) before they are read, and keep
        one type."""
        written: dict[str, tuple[str, Mark]] = {}
        for node in root.walk():
            if node.kind != "leaf" or node.params is None:
                continue
            model = type(node.params)
            for fname, port in ports_of(model).items():
                value = getattr(node.params, fname, None)
                if not isinstance(value, str) or not KEY_PATTERN.match(value):
                    continue
                key = key_name(value)
                where = node.marks.get(fname, node.mark)
                if key in written and written[key][0] != port.type_name:
                    t, m = written[key]
                    self._err(where, f"type clash on blackboard key {value}: {node.type}.{fname} "
                              f"uses it as {port.type_name}", expected=t, found=port.type_name,
                              hint=f"written as {t} at {m}")
                    continue
                if port.direction == "in" and key not in written:
                    self._err(where, f"blackboard key {value} is read by {node.type}.{fname} but no "
                              f"earlier leaf writes it", expected=f"a leaf writing {value} before this one",
                              found="none",
                              hint=("written keys so far: " + ", ".join("{%s}" % k for k in written))
                              if written else "no key has been written before this leaf")
                elif port.direction in ("out", "inout") and key not in written:
                    written[key] = (port.type_name, where)


@dataclass
class TaskFile:
    """A task file read (located YAML) but not yet validated: enough to find its default rig,
    whose roles are needed to validate the task; `load_task` then validates this same read, so
    a run or a validate parses the file once."""

    path: Path
    doc: Any                       # LDict, or None when it could not be read
    diags: list                    # why it could not be read

    def rig_file(self) -> Path | None:
        """The default rig it names (`rig:`, relative to the file), or None. A rig file that does
        not exist is an InvalidFile at the task's `rig:` line."""
        doc = self.doc
        rig = doc.get("rig") if isinstance(doc, dict) else None
        if not isinstance(rig, str):
            return None
        path = self.path.parent / rig
        try:
            found = path.is_file()
        except (OSError, ValueError):         # a name the file system cannot hold (too long, NUL)
            found = False
        if not found:
            raise InvalidFile([Diagnostic(mark_of(doc, "rig"), f"rig file {rig[:200]!r} not found (resolved to "
                                          f"{str(path.absolute())[:300]}; a task's rig: is relative to the task "
                                          "file's folder)", hint="pass --rig FILE, or fix the path in the task")])
        return path


def read_task_file(path) -> TaskFile:
    """Read a task file with the same bounded, checked read validation uses."""
    path = Path(path)
    doc, diags = load_yaml_file(path)
    return TaskFile(path, doc, diags)


def task_rig_file(task_file) -> Path | None:
    """The default rig a task file names (see `TaskFile.rig_file`)."""
    return read_task_file(task_file).rig_file()


def _kind_of(value) -> str:
    """What a YAML value is, in a user's words."""
    if isinstance(value, list):
        return "a list"
    if isinstance(value, dict):
        return "a mapping"
    return f"a single value ({value!r})"


ROLE_NOUN = {"cameras": "camera", "detectors": "detector", "axes": "robot axis"}


def load_task(path, registry: Registry, rig_roles=None, overrides=None, include_path=None,
              rig_params=None) -> TaskSpec:
    """Load and validate a task file — a path, or a `TaskFile` already read — (raises
    InvalidFile listing every problem).

    Parameter values: the task file's, replaced by the rig's `task_params` that the task declares
    (`rig_params`), replaced by `overrides` (e.g. `--set`), which must all be declared."""
    with gc_paused():
        return TaskLoader(registry, rig_roles, include_path).load(path, overrides, rig_params)


def _pre_read(path) -> tuple[Path, TaskFile | None]:
    return (path.path, path) if isinstance(path, TaskFile) else (Path(path), None)
