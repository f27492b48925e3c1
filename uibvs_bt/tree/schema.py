"""JSON Schema of the task format, generated from the registry (never hand-written), and the
Markdown reference of leaves and plugins that docs/plugins.md embeds."""
from __future__ import annotations

import copy
from typing import Any

from ..registry import KINDS, Registry
from .spec import COMPOSITES, DECORATORS, TASK_KEYS


def _model_schema(model, defs: dict) -> dict:
    schema = copy.deepcopy(model.model_json_schema(ref_template="#/$defs/{model}"))
    defs.update(schema.pop("$defs", {}))
    schema.pop("title", None)
    return schema


PARAM_REF = {"type": "string", "pattern": r"^\$\{[A-Za-z_][A-Za-z0-9_]*\}$",
             "description": "a task or subtree parameter, substituted before validation"}


def _allow_param_refs(body: dict) -> dict:
    """Any parameter value may be written as ${name} in a file (substituted at load)."""
    for name, prop in list(body.get("properties", {}).items()):
        if name != "name":
            body["properties"][name] = {"anyOf": [prop, {"$ref": "#/$defs/param_ref"}]}
    return body


def _node_variant(name: str, body: dict) -> dict:
    return {"type": "object", "properties": {name: body}, "required": [name],
            "additionalProperties": False}


def task_schema(registry: Registry) -> dict[str, Any]:
    """JSON Schema (draft 2020-12) of a task file for editor completion and checking."""
    defs: dict[str, Any] = {}
    node_ref = {"$ref": "#/$defs/node"}
    variants = []
    for name, info in sorted(registry.plugins["leaves"].items()):
        body = _model_schema(info.params_model, defs)
        body.setdefault("properties", {})["name"] = {"type": "string", "description": "display name"}
        body["description"] = info.description
        variants.append(_node_variant(name, _allow_param_refs(body)))
    for name, model in COMPOSITES.items():
        body = _allow_param_refs(_model_schema(model, defs))
        body.setdefault("properties", {}).update(
            name={"type": "string"}, children={"type": "array", "items": node_ref, "minItems": 1})
        body["required"] = sorted(set(body.get("required", [])) | {"children"})
        variants.append(_node_variant(name, body))
    for name, model in DECORATORS.items():
        body = _allow_param_refs(_model_schema(model, defs))
        body.setdefault("properties", {}).update(name={"type": "string"}, child=node_ref)
        body["required"] = sorted(set(body.get("required", [])) | {"child"})
        variants.append(_node_variant(name, body))
    variants.append(_node_variant("subtree", {
        "type": "object", "description": "use a named subtree with parameter values",
        "properties": {"use": {"type": "string"}, "with": {"type": "object"}, "name": {"type": "string"}},
        "required": ["use"], "additionalProperties": False}))
    defs["node"] = {"oneOf": variants}
    defs["param_ref"] = PARAM_REF
    props = {
        "task": {"type": "string", "description": "task name"},
        "description": {"type": "string"},
        "rig": {"type": "string", "description": "default rig file, relative to this file"},
        "include": {"type": "array", "items": {"type": "string"}},
        "params": {"type": "object", "description": "task parameters, used as ${name}"},
        "subtrees": {"type": "object", "additionalProperties": {
            "type": "object", "properties": {"params": {"type": ["object", "array", "null"]},
                                             "description": {"type": "string"}, "tree": node_ref},
            "required": ["tree"], "additionalProperties": False}},
        "tree": node_ref,
    }
    assert set(props) == set(TASK_KEYS)
    return {"$schema": "https://json-schema.org/draft/2020-12/schema",
            "title": "uibvs_bt task file", "type": "object", "properties": props,
            "required": ["task", "tree"], "additionalProperties": False, "$defs": defs}


def _cell(text: Any) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def plugins_markdown(registry: Registry, kinds: tuple[str, ...] = KINDS) -> str:
    """Reference tables of every registered plugin with its parameters."""
    out = []
    for kind in kinds:
        out.append(f"### {kind.capitalize()}\n")
        for name in registry.names(kind):
            info = registry.plugins[kind][name]
            out.append(f"**`{name}`** — {_cell(info.description)}\n")
            rows = info.parameters()
            if rows:
                out.append("| parameter | type | default | description |")
                out.append("|---|---|---|---|")
                for r in rows:
                    default = "*required*" if r["required"] else f"`{r['default']}`"
                    out.append(f"| `{r['name']}` | {_cell(r['type'])} | {_cell(default)} | "
                               f"{_cell(r['description'])} |")
            out.append("")
    return "\n".join(out).rstrip() + "\n"
