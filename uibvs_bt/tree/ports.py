"""Parameter annotations that make a leaf's data flow checkable before anything moves.

A leaf's pydantic ``Params`` marks blackboard ports with `In`, `Out` or `InOut` (value written
``"{key}"`` in the task file) and references to rig roles with `Role`. The validator reads
these marks to check that every key is written before it is read, that a key keeps one type,
and that every role exists in the rig.
"""
import re
from dataclasses import dataclass
from typing import Annotated, Optional

from pydantic import AfterValidator, BaseModel, ConfigDict

KEY_PATTERN = re.compile(r"^\{([A-Za-z_][A-Za-z0-9_.]*)\}$")


@dataclass(frozen=True)
class Port:
    """Marks a parameter as a blackboard key the leaf reads ("in"), writes ("out") or both."""

    direction: str      # "in", "out" or "inout"
    type_name: str      # blackboard value type, e.g. "goal", "jacobian", "coordinates"


@dataclass(frozen=True)
class RoleRef:
    """Marks a parameter as naming a rig role, so the validator can check the rig has it."""

    kind: str           # rig section: "detectors" or "cameras"


def _check_key(value):
    if value is None:
        return None
    if not isinstance(value, str) or not KEY_PATTERN.match(value):
        raise ValueError(f"expected a blackboard key written as '{{name}}', got {value!r}")
    return value


def key_name(value: str) -> str:
    """'{goal}' → 'goal'."""
    return KEY_PATTERN.match(value).group(1)


def In(type_name: str):
    return Annotated[str, Port("in", type_name), AfterValidator(_check_key)]


def Out(type_name: str):
    return Annotated[str, Port("out", type_name), AfterValidator(_check_key)]


def OptionalIn(type_name: str):
    return Annotated[Optional[str], Port("in", type_name), AfterValidator(_check_key)]


def OptionalOut(type_name: str):
    return Annotated[Optional[str], Port("out", type_name), AfterValidator(_check_key)]


def OptionalInOut(type_name: str):
    return Annotated[Optional[str], Port("inout", type_name), AfterValidator(_check_key)]


def Role(kind: str):
    return Annotated[str, RoleRef(kind)]


def OptionalRole(kind: str):
    return Annotated[Optional[str], RoleRef(kind)]


def OptionalRoles(kind: str):
    return Annotated[Optional[list[str]], RoleRef(kind)]


# Values by robot axis name, e.g. {z: -2000}: the names are checked against the rig's axes.
AxisValues = Annotated[dict[str, float], RoleRef("axes")]
OptionalAxisValues = Annotated[Optional[dict[str, float]], RoleRef("axes")]


class LeafParams(BaseModel):
    """Base of every leaf's parameters: unknown parameters are errors, not silently ignored, and
    no number may be infinite or NaN (`.inf`, `1e309`): a tolerance or a step must be a value."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)


def ports_of(model: type[BaseModel]) -> dict[str, Port]:
    """A Params model's blackboard ports by field name (what the data-flow check reads)."""
    return {name: m for name, f in model.model_fields.items() for m in f.metadata if isinstance(m, Port)}


def roles_of(model: type[BaseModel]) -> dict[str, RoleRef]:
    """A Params model's rig-role references by field name (what the role check reads)."""
    return {name: m for name, f in model.model_fields.items() for m in f.metadata if isinstance(m, RoleRef)}
