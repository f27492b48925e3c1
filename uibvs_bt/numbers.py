"""Number types for parameter models (rig envelopes, leaf parameters): finite, positive where a
limit or a step must be, and never a YAML boolean — YAML reads `yes` as True, which pydantic would
otherwise take for 1.0. Strings PyYAML leaves unparsed, such as "1e5", are still read as numbers."""
from __future__ import annotations

from typing import Annotated

from pydantic import AfterValidator, BeforeValidator, Field


def _not_bool(value):
    if isinstance(value, bool):
        raise ValueError(f"expected a number, got {value!r}")
    return value


def _positive(value: float) -> float:
    if not value > 0:
        raise ValueError(f"must be > 0, got {value}")
    return value


Finite = Annotated[float, BeforeValidator(_not_bool), Field(allow_inf_nan=False)]
Positive = Annotated[Finite, AfterValidator(_positive)]
