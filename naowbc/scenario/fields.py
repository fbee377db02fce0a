"""Field types and validators of the scenario schema, and the validation context.

Each field type is an ``Annotated`` pydantic type whose error says exactly what is
allowed (docs/design.md §2): :func:`err` makes such an error, the loader turns it into a
:class:`naowbc.errors.ScenarioError`. Joint and link names are checked against the robot
model, whose names reach the validators through pydantic's validation ``context``
(:func:`scenario_context`).
"""

from __future__ import annotations

import difflib
import math
import re
from collections.abc import Mapping
from pathlib import Path
from typing import Annotated, Any, Literal, Union

from pydantic import (
    AfterValidator,
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Field,
    ValidationInfo,
)
from pydantic_core import PydanticCustomError

from naowbc.errors import ModelError
from naowbc.paths import models_dir
from naowbc.urdf import ModelNames, model_names

NAME_PATTERN = r"^[a-z0-9_+-]+$"
NAME_RE = re.compile(NAME_PATTERN)
DEFAULT_MODEL = "nao_h25_v50"
BASE_VARIANT = "base"


class Spec(BaseModel):
    """Base of every schema class: frozen, unknown keys are errors."""

    model_config = ConfigDict(frozen=True, extra="forbid")


# ------------------------------------------------------------------------ model context


def resolve_model_path(model: str, base_dir: str | Path | None = None) -> Path:
    """Path of the URDF a scenario's ``model`` key names.

    ``NAME`` means ``<repo>/models/NAME.urdf``; a value ending ``.urdf`` is a path,
    relative to ``base_dir`` (the scenario file's folder; default the current folder).
    Raises a pydantic custom error (converted to ScenarioError by the loader).
    """
    if model.endswith(".urdf"):
        path = Path(model).expanduser()
        if not path.is_absolute():
            path = Path(base_dir or ".") / path
        path = path.resolve()
        if not path.is_file():
            raise err(f"an existing URDF file (no file at {path})")
        return path
    path = models_dir() / f"{model}.urdf"
    if not NAME_RE.match(model) or not path.is_file():
        known = sorted(p.stem for p in models_dir().glob("*.urdf"))
        listed = ", ".join(known) if known else f"none found in {models_dir()}"
        raise err(f"a model in models/ ({listed}) or a path ending .urdf")
    return path


def model_label(model: str) -> str:
    """How a model is named in messages: a URDF's file name, else the model's name."""
    return Path(model).name if model.endswith(".urdf") else model


def scenario_context(data: Mapping[str, Any], base_dir: str | Path | None = None) -> dict:
    """The pydantic validation context for scenario data: the model's names and folder.

    Use it to validate a mapping directly:
    ``Scenario.model_validate(data, context=scenario_context(data, folder))``.
    Without a context, joint and body names are not checked.
    """
    model = data.get("model", DEFAULT_MODEL) if isinstance(data, Mapping) else DEFAULT_MODEL
    names = None
    label = DEFAULT_MODEL
    if isinstance(model, str):
        label = model_label(model)
        try:
            names = model_names(resolve_model_path(model, base_dir))
        except (PydanticCustomError, ModelError):
            names = None  # the `model` field's validator reports it
    return {"names": names, "model_label": label, "base_dir": Path(base_dir or ".")}


# ------------------------------------------------------------------- value validators


def err(allowed: str, **ctx: Any) -> PydanticCustomError:
    """A validation error whose ``allowed`` text is shown as-is.

    ``at``: key-path segments appended to the error's location; ``value``: the value to
    show instead of the validator's input.
    """
    return PydanticCustomError("naowbc", "{allowed}", {"allowed": allowed, **ctx})


def fmt(x: float) -> str:
    """A number as messages print it (``%g``)."""
    return f"{x:g}"


def number(
    *,
    gt: float | None = None,
    ge: float | None = None,
    lt: float | None = None,
    le: float | None = None,
    unit: str | None = None,
    or_null: str | None = None,
) -> Any:
    """A finite float type with bounds; its error says exactly what is allowed."""
    bounds = []
    if gt is not None:
        bounds.append(f"> {fmt(gt)}")
    if ge is not None:
        bounds.append(f">= {fmt(ge)}")
    if lt is not None:
        bounds.append(f"< {fmt(lt)}")
    if le is not None:
        bounds.append(f"<= {fmt(le)}")
    allowed = "a finite number" + (" " + " and ".join(bounds) if bounds else "")
    if unit:
        allowed += f" ({unit})"
    if or_null:
        allowed += f", or null ({or_null})"

    def check(value: Any) -> Any:
        if value is None and or_null:
            return None
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise err(allowed)
        try:
            x = float(value)
        except OverflowError:
            raise err(allowed) from None
        if (
            not math.isfinite(x)
            or (gt is not None and not x > gt)
            or (ge is not None and not x >= ge)
            or (lt is not None and not x < lt)
            or (le is not None and not x <= le)
        ):
            raise err(allowed)
        return x

    inner = Annotated[float, Field(gt=gt, ge=ge, lt=lt, le=le)]
    if or_null:
        return Annotated[Union[inner, None], BeforeValidator(check)]  # noqa: UP007
    return Annotated[inner, BeforeValidator(check)]


def check_int(value: Any) -> Any:
    """A before-validator: the value is an integer >= 0 (not a bool)."""
    if isinstance(value, bool) or not isinstance(value, int) or value < 0:
        raise err("an integer >= 0")
    return value


def _check_bool(value: Any) -> Any:
    if not isinstance(value, bool):
        raise err("true or false")
    return value


def choice(*options: str) -> Any:
    """A string field that must be one of ``options``."""
    allowed = "one of: " + ", ".join(options)

    def check(value: Any) -> Any:
        if not isinstance(value, str) or value not in options:
            raise err(allowed)
        return value

    return Annotated[Literal[options], BeforeValidator(check)]  # type: ignore[valid-type]


def _check_name(value: Any) -> Any:
    if not isinstance(value, str) or not NAME_RE.match(value):
        raise err("a name of lower-case letters, digits and _ + - (regex ^[a-z0-9_+-]+$)")
    return value


def vector(n: int, what: str, *, or_null: str | None = None) -> Any:
    """A field of ``n`` finite numbers (``what``: what they are), or null if ``or_null`` says."""
    allowed = f"a list of {n} finite numbers ({what})"
    if or_null:
        allowed += f", or null ({or_null})"

    def check(value: Any) -> Any:
        if value is None and or_null:
            return None
        if not isinstance(value, (list, tuple)) or len(value) != n:
            raise err(allowed)
        return value

    inner = tuple[(number(),) * n]  # type: ignore[misc]
    if or_null:
        return Annotated[Union[inner, None], BeforeValidator(check)]  # noqa: UP007
    return Annotated[inner, BeforeValidator(check)]


def context_names(info: ValidationInfo) -> tuple[ModelNames | None, str]:
    """The model's names and label from the validation context (None without names)."""
    ctx = info.context if isinstance(info.context, Mapping) else {}
    return ctx.get("names"), ctx.get("model_label", DEFAULT_MODEL)


def did_you_mean(value: str, options: tuple[str, ...]) -> str:
    """A " (did you mean ...?)" hint for ``value``, or ""."""
    close = difflib.get_close_matches(value, options, n=1, cutoff=0.6)
    return f" (did you mean {close[0]!r}?)" if close else ""


def _in_model(kind: str) -> Any:
    """An after-validator: the value names a joint or link of the model.

    An after-validator: the value is a ``kind`` (``joint`` or ``link``) of the model the
    validation context names (not checked without a context).
    """

    def check(value: str, info: ValidationInfo) -> str:
        names, label = context_names(info)
        if names is not None and value not in getattr(names, f"{kind}s"):
            options = getattr(names, f"listed_{kind}s")()
            raise err(f"a {kind} of {label}{did_you_mean(value, options)}: {', '.join(options)}")
        return value

    return check


Name = Annotated[str, Field(pattern=NAME_PATTERN), BeforeValidator(_check_name)]
Seed = Annotated[int, Field(ge=0), BeforeValidator(check_int)]
Bool = Annotated[bool, BeforeValidator(_check_bool)]
Gain = number(ge=0)
PositiveGain = number(gt=0)
Angle = number(unit="rad")
JointName = Annotated[str, AfterValidator(_in_model("joint"))]
LinkName = Annotated[str, AfterValidator(_in_model("link"))]
