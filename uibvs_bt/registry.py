"""Plugin registries: leaves, robots, cameras and detectors found through entry points, and the
studies (experiment programs run by `uibvs study NAME ...`; a study entry point names a
`main(argv) -> int` function).

Built-in plugins register exactly like third-party ones (entry points in pyproject.toml). A
plugin that fails to import is reported by name with its error and the rest still load; two
plugins with the same name are an error naming both.
"""
from __future__ import annotations

import difflib
import inspect
from dataclasses import dataclass, field
from importlib import metadata
from typing import Any, Callable, Iterable

from pydantic import BaseModel

from .tree.source import type_label

KINDS = ("leaves", "robots", "cameras", "detectors")     # the kinds tasks and rigs are made of
STUDIES = "studies"                                       # experiment programs: main(argv) -> int
SINGULAR = {"leaves": "leaf", "robots": "robot", "cameras": "camera", "detectors": "detector", STUDIES: "study"}
GROUP_PREFIX = "uibvs_bt."


class PluginError(Exception):
    """A plugin is unknown, failed to load, or is registered twice."""


@dataclass
class PluginInfo:
    kind: str
    name: str
    factory: Any
    source: str                 # "distribution (module:attr)"

    @property
    def params_model(self) -> type[BaseModel] | None:
        model = getattr(self.factory, "Params", None)
        return model if isinstance(model, type) and issubclass(model, BaseModel) else None

    @property
    def description(self) -> str:
        doc = inspect.getdoc(self.factory) or ""
        return doc.strip().splitlines()[0] if doc.strip() else "(no description)"

    def parameters(self) -> list[dict]:
        """Parameter table: name, type, default, required, description."""
        model = self.params_model
        if model is None:
            return []
        rows = []
        for name, f in model.model_fields.items():
            if name.startswith("_"):
                continue
            type_name = type_label(f)
            rows.append({"name": name, "type": type_name, "required": f.is_required(),
                         "default": None if f.is_required() else _jsonable(f.get_default(call_default_factory=True)),
                         "description": f.description or ""})
        return rows


def _jsonable(value):
    if isinstance(value, (str, int, float, bool)) or value is None:
        return value
    if isinstance(value, (list, tuple)):
        return [_jsonable(v) for v in value]
    if isinstance(value, dict):
        return {str(k): _jsonable(v) for k, v in value.items()}
    return str(value)


@dataclass
class LoadFailure:
    kind: str
    name: str
    source: str
    error: str


def did_you_mean(word: str, candidates: Iterable[str]) -> str | None:
    """Closest candidate to a misspelt name, or None."""
    match = difflib.get_close_matches(word, list(candidates), n=1, cutoff=0.6)
    return match[0] if match else None


@dataclass
class Registry:
    """All plugins by kind. Build with `Registry.discover()` or programmatically with `add()`."""

    plugins: dict[str, dict[str, PluginInfo]] = field(default_factory=lambda: {k: {} for k in KINDS + (STUDIES,)})
    failures: list[LoadFailure] = field(default_factory=list)
    duplicates: dict[tuple[str, str], list[str]] = field(default_factory=dict)

    @classmethod
    def discover(cls, entry_points: Callable[..., Iterable] | None = None) -> "Registry":
        """Load every entry point of the `uibvs_bt.<kind>` groups."""
        eps = entry_points or metadata.entry_points
        reg = cls()
        for kind in KINDS + (STUDIES,):
            seen: set[tuple[str, str]] = set()
            for ep in eps(group=GROUP_PREFIX + kind):
                dist = getattr(getattr(ep, "dist", None), "name", None) or "?"
                source = f"{dist} ({ep.value})"
                if (ep.name, ep.value) in seen:          # same package visible twice on the path
                    continue
                seen.add((ep.name, ep.value))
                try:
                    factory = ep.load()
                except Exception as exc:                  # report, keep loading the others
                    reg.failures.append(LoadFailure(kind, ep.name, source, f"{type(exc).__name__}: {exc}"))
                    continue
                reg.add(kind, ep.name, factory, source)
        return reg

    def add(self, kind: str, name: str, factory: Any, source: str = "<code>") -> None:
        if kind not in self.plugins:
            raise PluginError(f"kind: expected one of {', '.join(self.plugins)}, got {kind!r}")
        existing = self.plugins[kind].get(name)
        if existing is not None and existing.factory is not factory:
            self.duplicates.setdefault((kind, name), [existing.source]).append(source)
            return
        self.plugins[kind][name] = PluginInfo(kind, name, factory, source)

    def names(self, kind: str) -> list[str]:
        return sorted(self.plugins[kind])

    def get(self, kind: str, name: str) -> PluginInfo:
        """The plugin, or PluginError saying why not (unknown + did-you-mean, failed, duplicate)."""
        if (kind, name) in self.duplicates:
            raise PluginError(f"{SINGULAR[kind]} plugin {name!r} is registered twice: "
                              f"{' and '.join(self.duplicates[(kind, name)])}")
        info = self.plugins[kind].get(name)
        if info is not None:
            return info
        for f in self.failures:
            if f.kind == kind and f.name == name:
                raise PluginError(f"{SINGULAR[kind]} plugin {name!r} from {f.source} failed to load: {f.error}")
        hint = did_you_mean(name, self.plugins[kind])
        known = ", ".join(self.names(kind)) or "none"
        raise PluginError(f"unknown {SINGULAR[kind]} plugin {name!r}"
                          + (f"; did you mean {hint!r}?" if hint else "") + f" (known: {known})")

    def problems(self) -> list[str]:
        """Human-readable load failures and duplicates."""
        out = [f"{SINGULAR[f.kind]} plugin {f.name!r} from {f.source} failed to load: {f.error}"
               for f in self.failures]
        out += [f"{SINGULAR[k]} plugin {n!r} is registered twice: {' and '.join(srcs)}"
                for (k, n), srcs in self.duplicates.items()]
        return out


_default: Registry | None = None


def default_registry(refresh: bool = False) -> Registry:
    """The process-wide registry of installed plugins (discovered once)."""
    global _default
    if _default is None or refresh:
        _default = Registry.discover()
    return _default
