"""Pydantic validation errors -> :class:`naowbc.errors.ScenarioError` (docs/design.md §1-2).

Every message names the file, the key path (``controller.tasks[2].kp``; inside a variant
``variants.cp: controller.tasks[1].k``), the bad value and what is allowed. The field
types' own errors (:func:`naowbc.scenario.fields.err`) carry their ``allowed`` text;
pydantic's built-in errors (missing and unknown keys, unknown task types, wrong types) are
translated here from the schema classes' keys and field descriptions.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, get_args

from pydantic import BaseModel, ValidationError

from naowbc.errors import ScenarioError
from naowbc.scenario.backend import BackendSpec, PlantErrorSpec
from naowbc.scenario.fields import did_you_mean
from naowbc.scenario.schema import BallSpec, ControllerSpec, InitialSpec, PushSpec, Scenario
from naowbc.scenario.tasks import TaskSpec, task_spec_classes, task_types

_MAX_LISTED_ERRORS = 20


class _Missing:
    """The value of a required key that is absent."""

    def __repr__(self) -> str:
        return "<missing>"


MISSING: Any = _Missing()


class ScenarioErrorList(ScenarioError):
    """Several problems in one file. Acts as the first one; the message lists them all."""

    def __init__(self, errors: list[ScenarioError] | tuple[ScenarioError, ...]) -> None:
        first = errors[0]
        super().__init__(first.file, first.key_path, first.value, first.allowed)
        self.errors: tuple[ScenarioError, ...] = tuple(errors)
        lines = [str(e) for e in self.errors[:_MAX_LISTED_ERRORS]]
        if len(self.errors) > _MAX_LISTED_ERRORS:
            lines.append(f"... and {len(self.errors) - _MAX_LISTED_ERRORS} more problems")
        self.args = ("\n".join(lines),)


def raise_all(errors: list[ScenarioError]) -> None:
    """Raise the one error, or all of them as a ScenarioErrorList; none: return."""
    if len(errors) == 1:
        raise errors[0]
    if errors:
        raise ScenarioErrorList(errors)


_UNION = object()  # _model_at result for "a task, type not known yet"


def _models_in(annotation: Any) -> list[type[BaseModel]]:
    if annotation == TaskSpec:
        return list(task_spec_classes().values())
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return [annotation]
    found: list[type[BaseModel]] = []
    for arg in get_args(annotation):
        for cls in _models_in(arg):
            if cls not in found:
                found.append(cls)
    return found


def _model_at(loc: tuple[Any, ...]) -> Any:
    """The model class at a pydantic error location (``_UNION`` for an untyped task)."""
    cls: Any = Scenario
    for seg in loc:
        if isinstance(seg, int):
            continue
        if isinstance(seg, str) and (cls is _UNION or cls is None) and seg in task_spec_classes():
            cls = task_spec_classes()[seg]
            continue
        if not (isinstance(cls, type) and issubclass(cls, BaseModel)):
            return None
        field = cls.model_fields.get(seg)
        if field is None:
            return None
        models = _models_in(field.annotation)
        cls = models[0] if len(models) == 1 else (_UNION if models else None)
    return cls


def _description(loc: tuple[Any, ...]) -> str | None:
    loc = tuple(s for s in loc if not isinstance(s, int) and s != "[key]")
    if not loc:
        return None
    cls = _model_at(loc[:-1])
    if isinstance(cls, type) and issubclass(cls, BaseModel) and loc[-1] in cls.model_fields:
        return cls.model_fields[loc[-1]].description
    return None


def _keys_of(cls: Any) -> list[str]:
    if cls is _UNION:
        return []
    keys = list(cls.model_fields)
    if cls is Scenario:
        keys.append("variants")
    return keys


def _label(cls: Any) -> str:
    """How a message names the mapping a model class reads."""
    for type_name, task_cls in task_spec_classes().items():
        if cls is task_cls:
            return f"a {type_name} task"
    labels = {
        Scenario: "a scenario",
        BackendSpec: "backend",
        PlantErrorSpec: "plant_error",
        ControllerSpec: "controller",
        InitialSpec: "initial",
        PushSpec: "a push",
        BallSpec: "ball",
    }
    return labels.get(cls, "this mapping")


def _key_path(loc: tuple[Any, ...]) -> str:
    out = ""
    for i, seg in enumerate(loc):
        if seg == "[key]":
            continue
        if isinstance(seg, int):
            out += f"[{seg}]"
        elif (
            seg in task_spec_classes()
            and i >= 2
            and isinstance(loc[i - 1], int)
            and loc[i - 2] == "tasks"
        ):
            continue  # pydantic's discriminated-union tag segment
        else:
            out += f".{seg}" if out else str(seg)
    return out


_GENERIC = {
    "string_type": "a string",
    "bool_type": "true or false",
    "int_type": "an integer",
    "float_type": "a number",
    "dict_type": "a mapping",
    "list_type": "a list",
    "tuple_type": "a list",
}


def convert(exc: ValidationError, file: str, prefix: str) -> list[ScenarioError]:
    """The ScenarioErrors of one validation of ``file`` (key paths after ``prefix``)."""
    out = []
    for e in exc.errors(include_url=False):
        loc = tuple(e["loc"])
        kind = e["type"]
        ctx = e.get("ctx") or {}
        value = e.get("input")
        if kind == "naowbc":
            loc += tuple(ctx.get("at", ()))
            value = ctx.get("value", value)
            allowed = ctx["allowed"]
        elif kind == "missing":
            value = MISSING
            description = _description(loc)
            allowed = "a required key" + (f": {description}" if description else "")
        elif kind == "extra_forbidden":
            cls = _model_at(loc[:-1])
            keys = _keys_of(cls)
            key = str(loc[-1])
            allowed = "not a known key" + did_you_mean(key, tuple(keys))
            allowed += f"; {_label(cls)} has: {', '.join(keys)}"
        elif kind in ("union_tag_invalid", "union_tag_not_found"):
            loc += ("type",)
            value = value.get("type", MISSING) if isinstance(value, Mapping) else value
            task_type = value if isinstance(value, str) else ""
            allowed = "a task type" + did_you_mean(task_type, task_types())
            allowed += ": one of: " + ", ".join(task_types())
        elif kind in ("model_type", "model_attributes_type"):
            cls = _model_at(loc)
            if cls is _UNION:
                allowed = "a task: a mapping with type: " + ", ".join(task_types())
            else:
                allowed = "a mapping with keys: " + ", ".join(_keys_of(cls) if cls else [])
        else:
            allowed = _description(loc) or _GENERIC.get(kind) or e["msg"]
        out.append(ScenarioError(file, prefix + _key_path(loc), value, allowed))
    return out
