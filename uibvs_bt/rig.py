"""Rig files: which plugins play the roles a task names (robot, cameras, detectors).

A rig file::

    rig: projective_stage                 # name
    description: ...
    frame_rate_hz: 30                     # pace of the tick loop (a simulation may bring its clock)
    robot:     {plugin: projective_stage, params: {noise_px: 0.0}}
    cameras:   {overhead: {plugin: projective}, side: {plugin: projective}}
    detectors: {forceps_tip: {plugin: projected_point, params: {points: [tool_tip]}}}
    envelope:  {workspace: {x: [0, 100000]}, max_step: {x: 2000}}   # see uibvs_bt.safety

The same task runs on any rig that binds its roles. Plugins are built in file order — robot,
cameras, detectors — so a simulated world made by the robot plugin can serve the cameras.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml
from pydantic import BaseModel, ValidationError

from .interfaces import DeadReckoning, IncrementalRobot, RigContext, Robot, WallClock
from .registry import PluginError, Registry, did_you_mean
from .safety import Envelope, EnvelopeSpec
from .tree.context import Rig
from .tree.spec import pydantic_diagnostics
from .tree.source import (Diagnostic, InvalidFile, LDict, Mark, key_mark_of, load_yaml_file,
                          mark_of, plain)

RIG_KEYS = ("rig", "description", "frame_rate_hz", "robot", "cameras", "detectors", "envelope", "task_params")
SECTION_KIND = {"robot": "robots", "cameras": "cameras", "detectors": "detectors"}


@dataclass
class PluginBinding:
    """One rig role bound to a plugin with its validated params (and where it was written)."""

    role: str
    kind: str
    plugin: str
    params: BaseModel
    mark: Mark


@dataclass
class RigSpec:
    """A validated rig file: which plugin plays each role. Built into a `Rig` by `build_rig`."""

    name: str
    file: Path | None
    frame_rate_hz: float
    robot: PluginBinding
    cameras: dict[str, PluginBinding]
    detectors: dict[str, PluginBinding]
    data: dict = field(default_factory=dict)        # resolved plain data, for run records
    # Values for task parameters that depend on this rig (e.g. a servo tolerance matched to its
    # detectors' noise): they replace the task file's values, `--set` replaces both; names a task
    # does not declare are not used by it (a rig serves several tasks).
    task_params: dict = field(default_factory=dict)
    envelope: EnvelopeSpec = field(default_factory=EnvelopeSpec)    # the safety envelope
    envelope_mark: Mark | None = None
    envelope_axis_marks: dict[str, Mark] = field(default_factory=dict)   # axis → where first named
    # The robot's axis names when its plugin class declares `coordinate_names` (known before it is
    # built, so `validate` checks the axes a task names); None when only the built robot knows.
    robot_axes: tuple[str, ...] | None = None

    def roles(self) -> dict[str, set[str]]:
        """What a task may name: cameras, detectors and, when known, the robot's axes."""
        roles = {"cameras": set(self.cameras), "detectors": set(self.detectors)}
        if self.robot_axes is not None:
            roles["axes"] = set(self.robot_axes)
        return roles


def set_path(data: dict, dotted: str, value: Any) -> None:
    """Override `a.b.c` in nested mappings (creating missing levels), for `--set rig.…=…`."""
    parts = dotted.split(".")
    cur = data
    for p in parts[:-1]:
        if not isinstance(cur.get(p), dict):
            cur[p] = {}
        cur = cur[p]
    cur[parts[-1]] = value


def parse_overrides(items: list[str]) -> tuple[dict, dict]:
    """--set KEY=VALUE items: (task parameters, rig overrides); a key `rig.<path>` is a rig value
    (its path goes to `load_rig`). VALUE is YAML; InvalidFile for an item without '='."""
    task, rig = {}, {}
    for item in items:
        if "=" not in item:
            raise InvalidFile([Diagnostic(None, f"--set {item!r}: expected KEY=VALUE")])
        key, value = item.split("=", 1)
        try:
            parsed = yaml.safe_load(value) if value else ""
        except yaml.YAMLError as exc:       # malformed, or a tag such as !!python/object
            problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
            raise InvalidFile([Diagnostic(None, f"--set {item!r}: the value is not plain YAML ({problem})",
                                          hint="quote strings; lists as [1, 2]; no !!tags")]) from None
        if key.startswith("rig."):
            rig[key[4:]] = parsed
        else:
            task[key] = parsed
    return task, rig


def load_rig(path: Path | str, registry: Registry, overrides: dict[str, Any] | None = None) -> RigSpec:
    """Load and validate a rig file; raises InvalidFile listing every problem."""
    path = Path(path)
    doc, diags = load_yaml_file(path)
    if doc is None:
        raise InvalidFile(diags)
    if not isinstance(doc, LDict):
        raise InvalidFile([Diagnostic(getattr(doc, "mark", Mark(str(path), 1, 1)), "a rig file must be a mapping",
                                      expected="rig:, robot:, cameras:, …",
                                      found="a list" if isinstance(doc, list) else f"a single value ({doc!r})")])
    for dotted, value in (overrides or {}).items():
        set_path(doc, dotted, value)
    return validate_rig(doc, registry, path, diags)


def bind_plugin(role: str, kind: str, body: Any, mark: Mark | None, registry: Registry,
                diags: list[Diagnostic]) -> PluginBinding | None:
    """One role's `{plugin: ..., params: ...}` checked against the registry: the binding, or None
    with the problems appended to `diags` (so every role's problems are reported together)."""
    if not isinstance(body, dict) or "plugin" not in body:
        diags.append(Diagnostic(mark, f"{role}: expected {{plugin: <name>, params: {{...}}}}",
                                found=repr(plain(body))))
        return None
    for k in body:
        if k not in ("plugin", "params"):
            hint = did_you_mean(str(k), ("plugin", "params"))
            diags.append(Diagnostic(key_mark_of(body, k), f"{role}: unknown key {k!r}",
                                    expected="plugin, params", found=repr(k),
                                    hint=f"did you mean {hint!r}?" if hint else None))
    try:
        info = registry.get(kind, str(body["plugin"]))
    except PluginError as exc:
        diags.append(Diagnostic(mark_of(body, "plugin", mark), str(exc)))
        return None
    model = info.params_model
    params_raw = body.get("params") or {}
    if model is None:
        diags.append(Diagnostic(mark, f"plugin {info.name!r} declares no Params model"))
        return None
    try:
        params = model.model_validate(plain(params_raw))
    except ValidationError as exc:
        found, _ = pydantic_diagnostics(exc, model, params_raw, mark_of(body, "params", mark),
                                        f"plugin {info.name!r}")
        diags.extend(found)
        return None
    return PluginBinding(role, kind, info.name, params, mark)


def validate_rig(doc: dict, registry: Registry, path: Path | None, diags=None) -> RigSpec:
    """Check a rig document against the registry; raises InvalidFile listing every problem, so
    one run of `uibvs validate` shows them all."""
    diags = list(diags or [])
    fname = str(path) if path else "<rig>"
    top = getattr(doc, "mark", Mark(fname, 1, 1))
    for key in doc:
        if key not in RIG_KEYS:
            hint = did_you_mean(str(key), RIG_KEYS)
            diags.append(Diagnostic(key_mark_of(doc, key), f"unknown rig key {key!r}",
                                    expected=", ".join(RIG_KEYS), found=repr(key),
                                    hint=f"did you mean {hint!r}?" if hint else None))
    rate = doc.get("frame_rate_hz", 30.0)
    if not isinstance(rate, (int, float)) or isinstance(rate, bool) or rate <= 0:
        diags.append(Diagnostic(mark_of(doc, "frame_rate_hz", top), "frame_rate_hz must be a positive number",
                                found=repr(rate)))
        rate = 30.0

    robot = None
    if "robot" not in doc:
        diags.append(Diagnostic(top, "missing 'robot'", expected="robot: {plugin: <name>, params: {...}}"))
    else:
        robot = bind_plugin("robot", "robots", doc["robot"], mark_of(doc, "robot", top), registry, diags)
    sections: dict[str, dict[str, PluginBinding]] = {"cameras": {}, "detectors": {}}
    for section in ("cameras", "detectors"):
        body = doc.get(section) or {}
        if not isinstance(body, dict):
            diags.append(Diagnostic(mark_of(doc, section, top), f"{section} must be a mapping role → plugin",
                                    found=type(body).__name__))
            continue
        for role, b in body.items():
            bound = bind_plugin(role, section, b, mark_of(body, role, top), registry, diags)
            if bound is not None:
                sections[section][role] = bound
    if "cameras" not in doc:
        diags.append(Diagnostic(top, "missing 'cameras'", expected="cameras: {<role>: {plugin: ...}}"))
    task_params = doc.get("task_params") or {}
    if not isinstance(task_params, dict) or not all(isinstance(k, str) and k for k in task_params):
        diags.append(Diagnostic(mark_of(doc, "task_params", top), "task_params must be a mapping "
                                "parameter name → value", expected="task_params: {tolerance_px: 0.5}",
                                found=repr(plain(task_params))))
        task_params = {}
    envelope = _envelope(doc, top, robot, registry, diags)
    if diags:
        raise InvalidFile(diags)
    name = doc.get("rig") or (path.stem if path else "rig")
    axis_marks = {}
    for section in (doc.get("envelope") or {}).values():
        for axis in section if isinstance(section, dict) else ():
            axis_marks.setdefault(str(axis), key_mark_of(section, axis))
    declared = getattr(registry.get("robots", robot.plugin).factory, "coordinate_names", None)
    axes = tuple(str(a) for a in declared) if isinstance(declared, (tuple, list)) else None
    return RigSpec(str(name), path, float(rate), robot, sections["cameras"], sections["detectors"],
                   plain(doc), plain(task_params), envelope, mark_of(doc, "envelope", top), axis_marks,
                   axes)


def _envelope(doc: dict, top: Mark, robot: PluginBinding | None, registry: Registry,
              diags: list[Diagnostic]) -> EnvelopeSpec:
    """The rig's `envelope:` checked; a robot plugin that moves real hardware
    (`REQUIRES_ENVELOPE = True`) needs one with a workspace and a max_step."""
    body = doc.get("envelope")
    mark = mark_of(doc, "envelope", top)
    spec = EnvelopeSpec()
    if body is not None and not isinstance(body, dict):
        diags.append(Diagnostic(mark, "envelope must be a mapping", expected="envelope: {workspace: {...}, "
                                "max_step: {...}}", found=repr(plain(body))))
        return spec
    if body is not None:
        try:
            spec = EnvelopeSpec.model_validate(plain(body))
        except ValidationError as exc:
            diags.extend(pydantic_diagnostics(exc, EnvelopeSpec, body, mark, "the envelope")[0])
            return spec
    needs = robot is not None and getattr(registry.get("robots", robot.plugin).factory, "REQUIRES_ENVELOPE", False)
    if needs and not (spec.workspace and spec.max_step):
        diags.append(Diagnostic(mark if body is not None else robot.mark,
                                f"robot plugin {robot.plugin!r} moves real hardware: the rig needs an envelope "
                                f"with a workspace and a max_step for every axis",
                                expected="envelope: {workspace: {<axis>: [min, max]}, max_step: {<axis>: step}}",
                                found=repr(plain(body)) if body is not None else "no envelope"))
    return spec


def build_plugin(binding: PluginBinding, registry: Registry, ctx: RigContext):
    """One plugin of a validated rig, built with `ctx` (its `role` set to the binding's); a plugin
    that fails to start is an InvalidFile at its line in the rig file."""
    ctx.role = binding.role
    factory = registry.get(binding.kind, binding.plugin).factory
    try:
        return factory(binding.params, ctx)
    except Exception as exc:
        raise InvalidFile([Diagnostic(binding.mark, f"{binding.role}: plugin {binding.plugin!r} failed to "
                                                    f"start: {type(exc).__name__}: {exc}")]) from exc


def build_rig(spec: RigSpec, registry: Registry, seed: int | None = None) -> tuple[Rig, RigContext]:
    """Instantiate the plugins of a validated rig: robot, then cameras, then detectors."""
    ctx = RigContext(seed=seed)
    ctx.shared["frame_rate_hz"] = spec.frame_rate_hz

    def make(b: PluginBinding):
        return build_plugin(b, registry, ctx)

    robot = make(spec.robot)
    if not isinstance(robot, Robot) and isinstance(robot, IncrementalRobot):
        robot = DeadReckoning(robot)          # it reports increments only: sum them
    if spec.robot_axes is not None and tuple(robot.coordinate_names) != spec.robot_axes:
        raise InvalidFile([Diagnostic(spec.robot.mark, f"robot: plugin {spec.robot.plugin!r} declares axes "
                                      f"{list(spec.robot_axes)} but built {list(robot.coordinate_names)}")])
    if ctx.clock is None:                     # a real robot: the loop runs on the wall clock, whose
        ctx.clock = WallClock(1.0 / spec.frame_rate_hz)    # epoch live cameras stamp their frames from
    cameras = {role: make(b) for role, b in spec.cameras.items()}
    detectors = {role: make(b) for role, b in spec.detectors.items()}
    ctx.role = None
    clock = ctx.clock
    envelope = _resolve_envelope(spec, robot, registry, clock.period_s)
    return Rig(spec.name, robot, cameras, detectors, clock, ctx.ground_truth, envelope), ctx


def _resolve_envelope(spec: RigSpec, robot, registry: Registry, period_s: float) -> Envelope:
    """The envelope on the built robot's axes; InvalidFile for an axis it does not have (or, for
    hardware, an axis left without limits)."""
    names = tuple(robot.coordinate_names)
    unknown = sorted(spec.envelope.axes_named() - set(names))
    if unknown:
        hint = did_you_mean(unknown[0], names)
        raise InvalidFile([Diagnostic(spec.envelope_axis_marks.get(unknown[0], spec.envelope_mark),
                                      f"envelope: robot plugin {spec.robot.plugin!r} has no axis {unknown[0]!r}",
                                      expected=", ".join(names), found=repr(unknown[0]),
                                      hint=f"did you mean {hint!r}?" if hint else None)])
    envelope = Envelope.resolve(spec.envelope, names, period_s)
    if getattr(registry.get("robots", spec.robot.plugin).factory, "REQUIRES_ENVELOPE", False):
        bare = [n for n in names if n not in spec.envelope.workspace or n not in spec.envelope.max_step]
        if bare:
            raise InvalidFile([Diagnostic(spec.envelope_mark, f"envelope: axis {bare[0]!r} of robot plugin "
                                          f"{spec.robot.plugin!r} has no workspace or max_step; real "
                                          f"hardware needs both for every axis")])
    return envelope
