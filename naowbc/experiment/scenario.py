"""Scenario files: YAML -> frozen, typed, validated values (docs/design.md §2).

A scenario file holds a *base* scenario and optional named ``variants`` (partial
overrides). ``load_scenario_file`` reads the file and validates the base and every
variant; ``ScenarioFile.resolve`` merges one variant into the base, applies command-line
overrides and returns a :class:`Scenario`.

Every problem is a :class:`naowbc.errors.ScenarioError` naming the file, the key path
(``controller.tasks[2].kp``; inside a variant ``variants.cp: controller.tasks[1].k``),
the bad value and what is allowed. When a file has several problems the error's message
lists them one per line (the first line is complete on its own) and ``error.errors``
holds them all.

Joint and link names are checked against the robot model. The URDF is read with
``xml.etree`` (no Pinocchio here) and the names reach the validators through pydantic's
validation ``context`` (see :func:`scenario_context`).
"""

from __future__ import annotations

import copy
import dataclasses
import difflib
import functools
import math
import re
import xml.etree.ElementTree as ET
from collections.abc import Mapping
from pathlib import Path
from types import MappingProxyType
from typing import Annotated, Any, Literal, Union, get_args

import yaml
from pydantic import (
    AfterValidator,
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Field,
    ValidationError,
    ValidationInfo,
    field_validator,
    model_validator,
)
from pydantic_core import PydanticCustomError

from naowbc.errors import ModelError, ScenarioError
from naowbc.paths import models_dir

__all__ = [
    "DEFAULT_LOCKED_JOINTS",
    "DEFAULT_MODEL",
    "MISSING",
    "NAME_PATTERN",
    "TASK_TYPES",
    "BackendSpec",
    "BallSpec",
    "CamSpec",
    "CapturePointSpec",
    "ComHeightSpec",
    "ControllerSpec",
    "FootPoseSpec",
    "InitialSpec",
    "ModelNames",
    "PostureSpec",
    "PushSpec",
    "Scenario",
    "ScenarioErrorList",
    "ScenarioFile",
    "TaskSpec",
    "load_scenario",
    "load_scenario_file",
    "merge_overrides",
    "model_names",
    "resolve_model_path",
    "scenario_context",
    "scenario_json_schema",
]

NAME_PATTERN = r"^[a-z0-9_+-]+$"
_NAME_RE = re.compile(NAME_PATTERN)
DEFAULT_MODEL = "nao_h25_v50"
#: Joints held fixed by default (the reduced model); only those present in the model.
DEFAULT_LOCKED_JOINTS: tuple[str, ...] = ("LWristYaw", "RWristYaw", "LHand", "RHand")
TASK_TYPES: tuple[str, ...] = ("com_height", "capture_point", "cam", "foot_pose", "posture")
BASE_VARIANT = "base"
_BASE_KEY = "\0base"  # cache key of the base in ScenarioFile (no variant name collides)
#: Relative tolerance for "controller.dt is an integer multiple of backend.physics_dt".
_DT_MULTIPLE_RTOL = 1e-9
_MAX_LISTED_ERRORS = 20


class _Missing:
    """The value of a required key that is absent."""

    def __repr__(self) -> str:
        return "<missing>"


MISSING: Any = _Missing()


# --------------------------------------------------------------------------- model names


@dataclasses.dataclass(frozen=True)
class ModelNames:
    """Names in a robot model: all links, and the movable (non-fixed) joints.

    ``link_order`` and ``joint_order`` keep the URDF's order for messages. ``limits`` maps
    a joint to its URDF position limits ``(lower, upper)`` (revolute and prismatic joints
    with a ``<limit>`` element; a missing bound is 0, as the URDF parser of Pinocchio
    reads it).
    """

    links: frozenset[str]
    joints: frozenset[str]
    link_order: tuple[str, ...] = dataclasses.field(default=(), compare=False)
    joint_order: tuple[str, ...] = dataclasses.field(default=(), compare=False)
    limits: Mapping[str, tuple[float, float]] = dataclasses.field(
        default_factory=dict, compare=False
    )

    def listed_links(self) -> tuple[str, ...]:
        return self.link_order or tuple(sorted(self.links))

    def listed_joints(self) -> tuple[str, ...]:
        return self.joint_order or tuple(sorted(self.joints))


def model_names(urdf_path: str | Path) -> ModelNames:
    """Link names and non-fixed joint names of a URDF file (read with ``xml.etree``).

    Raises :class:`naowbc.errors.ModelError` when the file cannot be read or parsed.
    """
    path = Path(urdf_path).resolve()
    try:
        stat = path.stat()
    except OSError as exc:
        raise ModelError(f"{urdf_path}: cannot read the model ({exc.strerror})") from None
    return _model_names_cached(str(path), stat.st_mtime_ns, stat.st_size)


@functools.lru_cache(maxsize=32)
def _model_names_cached(path: str, _mtime_ns: int, _size: int) -> ModelNames:
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as exc:
        raise ModelError(f"{path}: not a readable URDF file ({exc})") from None
    if root.tag != "robot":
        raise ModelError(f"{path}: not a URDF file (top element <{root.tag}>, expected <robot>)")
    links = tuple(el.get("name", "") for el in root.findall("link") if el.get("name"))
    movable = [
        el for el in root.findall("joint") if el.get("name") and el.get("type", "fixed") != "fixed"
    ]
    joints = tuple(el.get("name", "") for el in movable)
    limits: dict[str, tuple[float, float]] = {}
    for el in movable:
        limit = el.find("limit")
        if el.get("type") in ("revolute", "prismatic") and limit is not None:
            try:
                limits[el.get("name", "")] = (
                    float(limit.get("lower", "0")),
                    float(limit.get("upper", "0")),
                )
            except ValueError:
                raise ModelError(
                    f"{path}: joint {el.get('name')!r} has a non-numeric limit "
                    f"(lower={limit.get('lower')!r}, upper={limit.get('upper')!r})"
                ) from None
    return ModelNames(frozenset(links), frozenset(joints), links, joints, MappingProxyType(limits))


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
            raise _err(f"an existing URDF file (no file at {path})")
        return path
    path = models_dir() / f"{model}.urdf"
    if not _NAME_RE.match(model) or not path.is_file():
        known = sorted(p.stem for p in models_dir().glob("*.urdf"))
        listed = ", ".join(known) if known else f"none found in {models_dir()}"
        raise _err(f"a model in models/ ({listed}) or a path ending .urdf")
    return path


def _model_label(model: str) -> str:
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
        label = _model_label(model)
        try:
            names = model_names(resolve_model_path(model, base_dir))
        except (PydanticCustomError, ModelError):
            names = None  # the `model` field's validator reports it
    return {"names": names, "model_label": label, "base_dir": Path(base_dir or ".")}


# ------------------------------------------------------------------- value validators


def _err(allowed: str, **ctx: Any) -> PydanticCustomError:
    """A validation error whose ``allowed`` text is shown as-is.

    ``at``: key-path segments appended to the error's location; ``value``: the value to
    show instead of the validator's input.
    """
    return PydanticCustomError("naowbc", "{allowed}", {"allowed": allowed, **ctx})


def _fmt(x: float) -> str:
    return f"{x:g}"


def _number(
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
        bounds.append(f"> {_fmt(gt)}")
    if ge is not None:
        bounds.append(f">= {_fmt(ge)}")
    if lt is not None:
        bounds.append(f"< {_fmt(lt)}")
    if le is not None:
        bounds.append(f"<= {_fmt(le)}")
    allowed = "a finite number" + (" " + " and ".join(bounds) if bounds else "")
    if unit:
        allowed += f" ({unit})"
    if or_null:
        allowed += f", or null ({or_null})"

    def check(value: Any) -> Any:
        if value is None and or_null:
            return None
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise _err(allowed)
        try:
            x = float(value)
        except OverflowError:
            raise _err(allowed) from None
        if (
            not math.isfinite(x)
            or (gt is not None and not x > gt)
            or (ge is not None and not x >= ge)
            or (lt is not None and not x < lt)
            or (le is not None and not x <= le)
        ):
            raise _err(allowed)
        return x

    inner = Annotated[float, Field(gt=gt, ge=ge, lt=lt, le=le)]
    if or_null:
        return Annotated[Union[inner, None], BeforeValidator(check)]  # noqa: UP007
    return Annotated[inner, BeforeValidator(check)]


def _check_int(value: Any) -> Any:
    if isinstance(value, bool) or not isinstance(value, int) or value < 0:
        raise _err("an integer >= 0")
    return value


def _check_bool(value: Any) -> Any:
    if not isinstance(value, bool):
        raise _err("true or false")
    return value


def _choice(*options: str) -> Any:
    allowed = "one of: " + ", ".join(options)

    def check(value: Any) -> Any:
        if not isinstance(value, str) or value not in options:
            raise _err(allowed)
        return value

    return Annotated[Literal[options], BeforeValidator(check)]  # type: ignore[valid-type]


def _check_name(value: Any) -> Any:
    if not isinstance(value, str) or not _NAME_RE.match(value):
        raise _err("a name of lower-case letters, digits and _ + - (regex ^[a-z0-9_+-]+$)")
    return value


def _vector(n: int, what: str, *, or_null: str | None = None) -> Any:
    allowed = f"a list of {n} finite numbers ({what})"
    if or_null:
        allowed += f", or null ({or_null})"

    def check(value: Any) -> Any:
        if value is None and or_null:
            return None
        if not isinstance(value, (list, tuple)) or len(value) != n:
            raise _err(allowed)
        return value

    inner = tuple[(_number(),) * n]  # type: ignore[misc]
    if or_null:
        return Annotated[Union[inner, None], BeforeValidator(check)]  # noqa: UP007
    return Annotated[inner, BeforeValidator(check)]


def _names(info: ValidationInfo) -> tuple[ModelNames | None, str]:
    ctx = info.context if isinstance(info.context, Mapping) else {}
    return ctx.get("names"), ctx.get("model_label", DEFAULT_MODEL)


def _did_you_mean(value: str, options: tuple[str, ...]) -> str:
    close = difflib.get_close_matches(value, options, n=1, cutoff=0.6)
    return f" (did you mean {close[0]!r}?)" if close else ""


def _check_joint(value: str, info: ValidationInfo) -> str:
    names, label = _names(info)
    if names is not None and value not in names.joints:
        options = names.listed_joints()
        raise _err(f"a joint of {label}{_did_you_mean(value, options)}: {', '.join(options)}")
    return value


def _check_link(value: str, info: ValidationInfo) -> str:
    names, label = _names(info)
    if names is not None and value not in names.links:
        options = names.listed_links()
        raise _err(f"a link of {label}{_did_you_mean(value, options)}: {', '.join(options)}")
    return value


Name = Annotated[str, Field(pattern=NAME_PATTERN), BeforeValidator(_check_name)]
Seed = Annotated[int, Field(ge=0), BeforeValidator(_check_int)]
Bool = Annotated[bool, BeforeValidator(_check_bool)]
Gain = _number(ge=0)
PositiveGain = _number(gt=0)
Angle = _number(unit="rad")
JointName = Annotated[str, AfterValidator(_check_joint)]
LinkName = Annotated[str, AfterValidator(_check_link)]


# ------------------------------------------------------------------------------ models


class _Spec(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")


class ComHeightSpec(_Spec):
    """CoM height task: z row of the CoM Jacobian, PD on the height."""

    type: Literal["com_height"] = "com_height"
    kp: Gain = Field(description="stiffness, 1/s^2; a finite number >= 0")
    kd: Gain = Field(description="damping, 1/s; a finite number >= 0")
    height: _number(gt=0, unit="m", or_null="the initial CoM height") = Field(
        None, description="desired CoM height in m (> 0), or null for the initial CoM height"
    )


class CapturePointSpec(_Spec):
    """Capture point task (paper eq. 24-28): x, y rows of the CoM Jacobian."""

    type: Literal["capture_point"] = "capture_point"
    k: PositiveGain = Field(description="capture point gain K, 1/s; a finite number > 0")
    target: _vector(2, "x, y in m, world frame", or_null="the stance-foot centre") = Field(
        None, description="capture point target [x, y] in m (world), or null: stance-foot centre"
    )


# The flywheel mode's parameters and their defaults (naowbc.control.flywheel): a 2 N·m cap
# moves the CMP up to 3.8 cm (m g = 52 N) beyond the CoP, about the sole's half-width;
# 0.3 kg·m²/s is what that moment brakes within ~10° of body rotation (k² / (2 I τ) with
# I_G ≈ 0.13 kg·m² on one leg); 3 mm keeps the CoP off the sole's very edge.
_FLYWHEEL_DEFAULTS = {"max_moment": 2.0, "max_momentum": 0.3, "cop_margin": 0.003}


class CamSpec(_Spec):
    """Centroidal angular momentum task (paper eq. 7-13). ``damping`` (the paper's) damps it
    towards zero; ``flywheel`` uses it to keep the CoP in the support when the CP law's
    CMP leaves it, then returns it to zero (naowbc.control.flywheel)."""

    type: Literal["cam"] = "cam"
    kd: Gain = Field(description="damping (flywheel: return rate of the momentum), 1/s; >= 0")
    mode: _choice("damping", "flywheel") = Field(
        "damping",
        description="damping: drive the average angular velocity to zero (the paper's); "
        "flywheel: produce the part of the CP law's CMP outside the support as a centroidal "
        "moment, with the CoP held at the support's edge (needs a capture_point task)",
    )
    max_moment: _number(gt=0, unit="N·m", or_null="damping mode") = Field(
        None, description="flywheel: cap on the horizontal centroidal moment, N·m (> 0; 2)"
    )
    max_momentum: _number(gt=0, unit="kg·m²/s", or_null="damping mode") = Field(
        None,
        description="flywheel: horizontal angular momentum beyond which no more is stored "
        "(> 0; 0.3)",
    )
    cop_margin: _number(ge=0, le=0.04, unit="m", or_null="damping mode") = Field(
        None, description="flywheel: the CoP is kept this far inside the sole edges, m (0.003)"
    )

    @model_validator(mode="before")
    @classmethod
    def _flywheel_defaults(cls, data: Any) -> Any:
        if isinstance(data, Mapping) and data.get("mode") == "flywheel":
            data = {**_FLYWHEEL_DEFAULTS, **{k: v for k, v in data.items() if v is not None}}
        return data

    @model_validator(mode="after")
    def _flywheel_keys_need_flywheel(self) -> CamSpec:
        if self.mode == "damping" and any(getattr(self, k) is not None for k in _FLYWHEEL_DEFAULTS):
            raise _err(
                "mode: flywheel (max_moment, max_momentum and cop_margin tune the flywheel "
                "mode; damping takes only kd)",
                at=("mode",),
                value=self.mode,
            )
        return self


class FootPoseSpec(_Spec):
    """6-D sole-frame pose task with PD on the SE(3) error."""

    type: Literal["foot_pose"] = "foot_pose"
    foot: _choice("left", "right") = Field(description="which sole: left or right")
    kp: Gain = Field(description="stiffness, 1/s^2; a finite number >= 0")
    kd: Gain = Field(description="damping, 1/s; a finite number >= 0")
    yaw: Bool = Field(
        True,
        description="control the sole's rotation about the vertical; false for 5-joint legs "
        "(hip yaw-pitch locked), where it cannot be controlled",
    )
    roll: Bool = Field(
        True,
        description="control the sole's rotation about the world x axis (its roll); false "
        "leaves the swing sole's roll to the posture task",
    )


class PostureSpec(_Spec):
    """Joint-space PD towards the initial posture, lowest priority."""

    type: Literal["posture"] = "posture"
    kp: Gain = Field(description="stiffness, 1/s^2; a finite number >= 0")
    kd: Gain = Field(description="damping, 1/s; a finite number >= 0")


TaskSpec = Annotated[
    Union[ComHeightSpec, CapturePointSpec, CamSpec, FootPoseSpec, PostureSpec],  # noqa: UP007
    Field(discriminator="type"),
]
_TASK_CLASSES: dict[str, type[_Spec]] = {
    "com_height": ComHeightSpec,
    "capture_point": CapturePointSpec,
    "cam": CamSpec,
    "foot_pose": FootPoseSpec,
    "posture": PostureSpec,
}
assert tuple(_TASK_CLASSES) == TASK_TYPES


def _check_task_list(value: Any) -> Any:
    if not isinstance(value, (list, tuple)) or not value:
        raise _err(
            "a non-empty list of tasks, highest priority first, each a mapping with "
            "type: " + ", ".join(TASK_TYPES)
        )
    return value


class PlantErrorSpec(_Spec):
    """Emulated backend: how far the plant differs from the controller's nominal model. Each
    link's mass and CoM and each joint's encoder offset are drawn uniformly within these
    bounds from the run's seed; the controller keeps the nominal model."""

    mass_fraction: _number(ge=0, lt=1) = Field(
        0.0, description="each link's mass is scaled by 1 + u, |u| <= this; 0 <= x < 1"
    )
    com_offset_m: _number(ge=0, le=0.05, unit="m") = Field(
        0.0, description="each link's CoM moves by up to this along each axis, m; 0..0.05"
    )
    encoder_offset_rad: _number(ge=0, le=0.1, unit="rad") = Field(
        0.0, description="each encoder reads its joint plus a constant offset up to this, rad"
    )


class BackendSpec(_Spec):
    """Which world or robot the controller runs on."""

    type: _choice("dart", "emulated", "lola", "naoqi") = Field(
        "dart", description="dart | emulated | lola | naoqi"
    )
    physics_dt: _number(gt=0, le=0.01, unit="s") = Field(
        0.001, description="simulation step in s; 0 < physics_dt <= 0.01"
    )
    ground_friction: _number(gt=0) = Field(
        0.7, description="Coulomb friction coefficient of the ground; a finite number > 0"
    )
    profile: _choice("v4", "v5", "v6") = Field(
        "v5",
        description="NAO version: v4 | v5 (10 ms cycle) | v6 (12 ms cycle); its motors on "
        "every backend, its cycle, servos and sensors on the emulated one",
    )
    actuators: _choice("motor", "ideal") = Field(
        "motor",
        description="dart backend: motor (each joint inside its DC motor's torque-speed "
        "envelope, with gearbox friction) | ideal (stall torque only: the paper's Sec. VI "
        "fully torque-controllable robot)",
    )
    plant_error: PlantErrorSpec = Field(
        default_factory=PlantErrorSpec,
        description="emulated backend: the plant's masses, CoMs and encoder offsets "
        "perturbed from the seed (mass_fraction, com_offset_m, encoder_offset_rad)",
    )
    profile_overrides: dict[str, Any] = Field(
        default_factory=dict,
        description="emulated backend: profile parameters to override, e.g. "
        "{gyro_noise: 0.004, latency_cycles: 2} (see naowbc.robot_description)",
    )


class VirtualModelSpec(_Spec):
    """The virtual robot model between WBOSC and NAO's position servos (Sec. VII-B/C)."""

    substeps: Annotated[int, Field(ge=1, le=10000), BeforeValidator(_check_int)] = Field(
        70, description="integration substeps per control tick (paper: 70 per 10 ms)"
    )
    frozen_dynamics: Bool = Field(
        True,
        description="hold the mass matrix and contact Jacobians over a tick (true) or "
        "re-evaluate them at every substep (false, ~30x slower)",
    )


class ControllerSpec(_Spec):
    """The whole-body controller: control period and the prioritized task stack."""

    dt: _number(gt=0, unit="s") = Field(
        0.001, description="control period in s (> 0), an integer multiple of backend.physics_dt"
    )
    gravity_compensation: Bool = Field(
        True,
        description="include h = b + g in the WBOSC (true) or drop it (false; with a virtual "
        "model it is dropped from both, as in the paper, Sec. VII-C)",
    )
    estimator: _choice("ekf", "onboard_angles") = Field(
        "ekf",
        description="position-controlled robots: torso orientation from the EKF (Sec. V) or "
        "the robot's own AngleX/AngleY",
    )
    feedback: _choice("virtual_model", "measured_state") = Field(
        "virtual_model",
        description="position-controlled robots: WBOSC fed by the virtual model's clean "
        "state or by the measured joints and their finite-difference rates",
    )
    stiffness: _number(ge=0, le=1) = Field(
        1.0, description="servo stiffness sent with every joint command, in [0, 1]"
    )
    hold_joint_limits: Bool = Field(
        True,
        description="hold a joint that the tasks would drive through its position limit as "
        "a constraint and solve the tasks without it (Sentis); false leaves limits to the "
        "robot (DART's end stops, the virtual model's clipping)",
    )
    servo_delay_compensation: Bool = Field(
        False,
        description="position-controlled robots: send each joint the virtual model's "
        "position extrapolated by that joint's servo delay (command latency + the 2 D T "
        "ramp lag of its PT2 fit), so the real joints move in step with the virtual model; "
        "false sends the virtual model's positions, as the paper does",
    )
    virtual_model: VirtualModelSpec = Field(
        default_factory=VirtualModelSpec, description="virtual robot model settings"
    )
    robot_overrides: dict[str, Any] = Field(
        default_factory=dict,
        description="the robot description the controller assumes (cycle, latency, servo "
        "fits, has_yaw_gyro), keyed as backend.profile_overrides, which changes the robot only",
    )
    locked_joints: tuple[JointName, ...] = Field(
        DEFAULT_LOCKED_JOINTS,
        description="joints held fixed (reduced model); a list of joint names of the model, "
        "each held at its initial angle (initial.posture, else the nominal standing posture, "
        "else 0), which must be within the joint's limits. Default: "
        + ", ".join(DEFAULT_LOCKED_JOINTS)
        + " (those the model has)",
    )
    tasks: Annotated[
        tuple[TaskSpec, ...],
        Field(json_schema_extra={"minItems": 1}),
        BeforeValidator(_check_task_list),
    ] = Field(
        description="ordered task list, highest priority first; each a mapping with type: "
        + ", ".join(TASK_TYPES),
    )

    @model_validator(mode="before")
    @classmethod
    def _default_locked_joints(cls, data: Any, info: ValidationInfo) -> Any:
        names, _ = _names(info)
        if isinstance(data, Mapping) and "locked_joints" not in data and names is not None:
            data = dict(data)
            data["locked_joints"] = [j for j in DEFAULT_LOCKED_JOINTS if j in names.joints]
        return data

    @field_validator("locked_joints")
    @classmethod
    def _no_repeated_joint(cls, joints: tuple[str, ...]) -> tuple[str, ...]:
        for i, joint in enumerate(joints):
            if joint in joints[:i]:
                raise _err("each joint at most once", at=(i,), value=joint)
        return joints

    @field_validator("tasks")
    @classmethod
    def _no_repeated_task(cls, tasks: tuple[Any, ...]) -> tuple[Any, ...]:
        seen: dict[tuple[str, str], int] = {}
        for i, task in enumerate(tasks):
            key = (task.type, getattr(task, "foot", ""))
            if key in seen:
                j = seen[key]
                if task.type == "foot_pose":
                    raise _err(
                        f"one foot_pose task per foot (tasks[{j}] is already the {task.foot} foot)",
                        at=(i, "foot"),
                        value=task.foot,
                    )
                raise _err(
                    f"each task type at most once, only foot_pose may repeat (once per foot); "
                    f"tasks[{j}] is already {task.type}",
                    at=(i, "type"),
                    value=task.type,
                )
            seen[key] = i
        types = [t.type for t in tasks]
        for i, task in enumerate(tasks):
            if task.type == "cam" and task.mode == "flywheel" and "capture_point" not in types:
                raise _err(
                    "a task list with a capture_point task: the flywheel completes the CMP "
                    "of its CP law (eq. 25)",
                    at=(i, "mode"),
                    value=task.mode,
                )
        return tasks


class InitialSpec(_Spec):
    """The robot's state at t = 0."""

    support: _choice("left", "right", "double") = Field(description="stance: left | right | double")
    posture: dict[JointName, Angle] = Field(
        default_factory=dict,
        description="joint name -> angle in rad (finite); overrides the default standing posture",
    )


class PushSpec(_Spec):
    """A constant external force on one body during [start, start + duration)."""

    body: LinkName = Field(description="a link of the model, e.g. torso")
    force: _vector(3, "x, y, z in N, world frame") = Field(
        description="force [x, y, z] in N, world frame"
    )
    point: _vector(3, "x, y, z in m, the body's frame", or_null="the body's centre of mass") = (
        Field(
            None,
            description="point of application [x, y, z] in m in the body's (link) frame, or "
            "null for the body's centre of mass",
        )
    )
    start: _number(ge=0, unit="s") = Field(description="start time in s, >= 0")
    duration: _number(gt=0, unit="s") = Field(description="how long in s, > 0")


class BallSpec(_Spec):
    """A ball on the ground (for kicks).

    Rolling resistance: DART contacts have none, so the ball is damped like Webots' SPLBall
    PROTO (R2022b: linearDamping 0.17, angularDamping 0.7, the fractions c of linear and
    angular velocity lost per second; docs/nao-hardware.md §9): F = −k_lin m v, τ = −k_ang I ω with
    the continuous rates k = −ln(1 − c) (:func:`naowbc.backends.dart.damping_rate`).
    """

    mass: _number(gt=0, unit="kg") = Field(description="mass in kg, > 0")
    radius: _number(gt=0, unit="m") = Field(description="radius in m, > 0")
    position: _vector(2, "x, y in m, world frame") = Field(
        description="initial position [x, y] in m, world frame (it rests on the ground)"
    )
    linear_damping: _number(ge=0, lt=1, unit="fraction per s") = Field(
        0.17,
        description="fraction of linear velocity lost per second, 0 <= c < 1 "
        "(Webots SPLBall: 0.17)",
    )
    angular_damping: _number(ge=0, lt=1, unit="fraction per s") = Field(
        0.7,
        description="fraction of angular velocity lost per second, 0 <= c < 1 "
        "(Webots SPLBall: 0.7)",
    )


class KickSpec(_Spec):
    """The dynamic kick (paper Sec. VI-B, VII-D): phases run one after the other.

    balance (double support) → shift (CP target moves to the stance-foot centre along a
    sinusoid) → settle (still double support, CP target held, so the CP catches up: the
    paper's law has no feed-forward) → switch (torques blend from the double- to the
    single-support controller) →
    lift (swing sole up) → windup (swing sole back) → swing (forward by swing_distance in
    swing_duration) → recover (back above its start) → hold. Every swing-foot segment is a
    sinusoidal (1 − cos) profile: position and velocity are continuous at each boundary.
    """

    stance: _choice("left", "right") = Field(
        "left", description="stance foot; the other foot kicks"
    )
    shift_start: _number(ge=0, unit="s") = Field(0.5, description="start of the CP shift, s")
    shift_duration: _number(gt=0, unit="s") = Field(1.0, description="CP shift duration, s")
    settle_duration: _number(ge=0, unit="s") = Field(
        0.5, description="double support with the CP target on the stance foot, s"
    )
    switch_duration: _number(gt=0, unit="s") = Field(
        0.05, description="torque blend from double to single support, s"
    )
    lift_duration: _number(gt=0, unit="s") = Field(0.4, description="swing-foot lift, s")
    lift_height: _number(gt=0, unit="m") = Field(0.03, description="swing-sole lift, m")
    windup_duration: _number(gt=0, unit="s") = Field(0.4, description="wind-up duration, s")
    windup_back: _number(ge=0, unit="m") = Field(
        0.10, description="how far the swing sole moves back (−x) to wind up, m"
    )
    swing_distance: _number(gt=0, unit="m") = Field(
        0.27, description="forward swing of the sole, m (paper: 27 cm)"
    )
    swing_duration: _number(gt=0, unit="s") = Field(
        0.1, description="duration of the forward swing, s (paper: 0.1 s)"
    )
    recover_duration: _number(gt=0, unit="s") = Field(
        0.6, description="swing sole back above its start, s"
    )


class Scenario(_Spec):
    """A resolved scenario: one variant merged into the base, defaults filled, validated.

    Build it with :func:`load_scenario_file` (and ``.resolve``) or :func:`load_scenario`.
    """

    name: Name = Field(description="scenario name: lower-case letters, digits, _ + -")
    variant: Name = Field(
        BASE_VARIANT,
        description="the variant this resolved scenario was made from ('base' for none); "
        "set by naowbc in resolved files",
    )
    description: str = Field("", description="free text")
    model: str = Field(
        DEFAULT_MODEL,
        description="robot model: NAME for models/NAME.urdf, or a path ending .urdf "
        "(relative to the scenario file)",
    )
    duration: _number(gt=0, unit="s") = Field(description="run length in s; a finite number > 0")
    seed: Seed = Field(0, description="random seed; an integer >= 0")
    backend: BackendSpec = Field(default_factory=BackendSpec, description="world or robot")
    controller: ControllerSpec = Field(description="control period and task stack")
    initial: InitialSpec = Field(description="initial support and posture")
    pushes: tuple[PushSpec, ...] = Field(
        (), description="external pushes: a list of {body, force, start, duration, point}"
    )
    ball: BallSpec | None = Field(None, description="optional ball: {mass, radius, position}")
    kick: KickSpec | None = Field(
        None, description="optional dynamic kick: phase timings and swing-foot geometry"
    )

    @field_validator("model")
    @classmethod
    def _model_exists(cls, model: str, info: ValidationInfo) -> str:
        ctx = info.context if isinstance(info.context, Mapping) else {}
        path = resolve_model_path(model, ctx.get("base_dir"))
        try:
            model_names(path)
        except ModelError as exc:
            raise _err(f"a readable URDF file ({exc})") from None
        # Path models are stored absolute so a resolved scenario loads from anywhere.
        return str(path) if model.endswith(".urdf") else model

    @model_validator(mode="after")
    def _consistent(self, info: ValidationInfo) -> Scenario:
        dt, physics_dt = self.controller.dt, self.backend.physics_dt
        if self.backend.type == "emulated":
            from naowbc.robot_description import ProfileError, profile_with_overrides

            try:
                profile = profile_with_overrides(
                    self.backend.profile, self.backend.profile_overrides
                )
            except ProfileError as exc:
                raise _err(
                    exc.allowed, at=("backend", "profile_overrides", *exc.key_path.split(".")),
                    value=exc.value,
                ) from None  # fmt: skip
            try:
                profile_with_overrides(self.backend.profile, self.controller.robot_overrides)
            except ProfileError as exc:
                raise _err(
                    exc.allowed, at=("controller", "robot_overrides", *exc.key_path.split(".")),
                    value=exc.value,
                ) from None  # fmt: skip
            if abs(dt - profile.cycle_s) > 1e-9:
                raise _err(
                    f"the {self.backend.profile} cycle, {_fmt(profile.cycle_s)} s: an "
                    "emulated NAO takes one command per low-level cycle",
                    at=("controller", "dt"),
                    value=dt,
                )
        ratio = dt / physics_dt
        n = round(ratio)
        if n < 1 or abs(ratio - n) > _DT_MULTIPLE_RTOL * ratio:
            raise _err(
                f"an integer multiple of backend.physics_dt = {_fmt(physics_dt)} s "
                f"(e.g. {_fmt(physics_dt)}, {_fmt(2 * physics_dt)}, {_fmt(10 * physics_dt)})",
                at=("controller", "dt"),
                value=dt,
            )
        if self.kick is not None:
            if self.initial.support != "double":
                raise _err(
                    "double: a kick starts in double support and shifts onto kick.stance",
                    at=("initial", "support"),
                    value=self.initial.support,
                )
            swing = "right" if self.kick.stance == "left" else "left"
            if not any(t.type == "foot_pose" and t.foot == swing for t in self.controller.tasks):
                raise _err(
                    f"a task list with a foot_pose task for the swing foot ({swing}), e.g. "
                    f"{{type: foot_pose, foot: {swing}, kp: 400, kd: 40}}",
                    at=("controller", "tasks"),
                    value=[t.type for t in self.controller.tasks],
                )
        for i, push in enumerate(self.pushes):
            if push.start >= self.duration:
                raise _err(
                    f"a start time before the run ends (duration = {_fmt(self.duration)} s): "
                    "this push starts after the run ends",
                    at=("pushes", i, "start"),
                    value=push.start,
                )
        self._check_locked_angles(info)
        return self

    def _check_locked_angles(self, info: ValidationInfo) -> None:
        """Every ``initial.posture`` angle must be within its joint's limits (the robot
        cannot start outside them); a locked joint is held at :attr:`locked_angles`, which
        must be too (the reduced model cannot be built otherwise). Needs the model's
        names."""
        names, label = _names(info)
        if names is None:
            return
        for joint, angle in self.initial.posture.items():
            if joint not in names.limits:
                continue
            lo, hi = names.limits[joint]
            if not lo <= angle <= hi:
                held = (
                    f": {joint} is in controller.locked_joints, so it is held at this angle"
                    if joint in self.controller.locked_joints
                    else ""
                )
                raise _err(
                    f"an angle within the limits of {joint} in {label}, [{lo!r}, {hi!r}] rad{held}",
                    at=("initial", "posture", joint),
                    value=angle,
                )
        for i, (joint, angle) in enumerate(self.locked_angles.items()):
            if joint not in names.limits:
                continue
            lo, hi = names.limits[joint]
            if lo <= angle <= hi:
                continue
            limits = f"[{lo!r}, {hi!r}] rad"  # repr: every digit that decides it
            raise _err(
                f"a joint that can be held at its default angle: {joint} would be locked at "
                f"{angle!r} rad, outside its limits {limits} in {label}; set "
                f"initial.posture.{joint} within the limits or do not lock it",
                at=("controller", "locked_joints", i),
                value=joint,
            )

    @property
    def locked_angles(self) -> dict[str, float]:
        """The angle each locked joint is held at, in rad: its initial angle (the nominal
        standing posture unless ``initial.posture`` says otherwise, 0 for joints the
        nominal posture does not name). Same rule as
        :func:`naowbc.experiment.runner.locked_positions`."""
        from naowbc.control.stance import NOMINAL_POSTURE_RAD

        posture = {**NOMINAL_POSTURE_RAD, **self.initial.posture}
        return {j: float(posture.get(j, 0.0)) for j in self.controller.locked_joints}

    @property
    def urdf_path(self) -> Path:
        """The model's URDF file."""
        if self.model.endswith(".urdf"):
            return Path(self.model)
        return models_dir() / f"{self.model}.urdf"

    @property
    def model_label(self) -> str:
        """Short model name for tables: ``nao_h25_v50`` or the URDF's file name."""
        return _model_label(self.model)

    def to_yaml(self) -> str:
        """The resolved scenario as YAML (variant merged, defaults filled); loads back."""
        header = (
            f"# naowbc resolved scenario: {self.name}, variant {self.variant} "
            "(variant merged, defaults filled)\n"
        )
        body = yaml.dump(
            self.model_dump(mode="json"),
            Dumper=_Dumper,
            sort_keys=False,
            allow_unicode=True,
            width=100,
        )
        return header + body


# ---------------------------------------------------------------------------- YAML I/O


class _Loader(yaml.SafeLoader):
    """SafeLoader that reads ``1e-3`` as a float (YAML 1.2) and rejects duplicate keys."""

    def construct_mapping(self, node: yaml.Node, deep: bool = False) -> dict:
        if isinstance(node, yaml.MappingNode):
            seen: set[Any] = set()
            for key_node, _ in node.value:
                key = self.construct_object(key_node, deep=deep)
                try:
                    duplicate = key in seen
                except TypeError:
                    continue  # unhashable key: the base class reports it
                if duplicate and key != "<<":
                    raise yaml.constructor.ConstructorError(
                        "while constructing a mapping",
                        node.start_mark,
                        f"found duplicate key {key!r}",
                        key_node.start_mark,
                    )
                seen.add(key)
        return super().construct_mapping(node, deep=deep)


_Loader.yaml_implicit_resolvers = {
    first: [(tag, rx) for tag, rx in resolvers if tag != "tag:yaml.org,2002:float"]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(
        r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
        |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
        |\.[0-9_]+(?:[eE][-+]?[0-9]+)?
        |[-+]?\.(?:inf|Inf|INF)
        |\.(?:nan|NaN|NAN))$""",
        re.X,
    ),
    list("-+0123456789."),
)


class _Dumper(yaml.SafeDumper):
    """Block style, except short lists of scalars (vectors) in flow style."""


def _represent_list(dumper: yaml.SafeDumper, data: list) -> yaml.Node:
    flow = all(isinstance(x, (int, float, str, bool)) or x is None for x in data)
    return dumper.represent_sequence("tag:yaml.org,2002:seq", data, flow_style=flow)


_Dumper.add_representer(list, _represent_list)


def _read_yaml(path: Path, file: str) -> dict[str, Any]:
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ScenarioError(
            file, "", str(path), "an existing scenario file (no such file)"
        ) from None
    except IsADirectoryError:
        raise ScenarioError(file, "", str(path), "a scenario file, not a folder") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise ScenarioError(file, "", str(path), f"a readable UTF-8 YAML file ({exc})") from None
    try:
        data = yaml.load(text, Loader=_Loader)  # a SafeLoader subclass: no arbitrary objects
    except yaml.MarkedYAMLError as exc:
        problem = ": ".join(str(p) for p in (exc.context, exc.problem) if p)
        lines = text.splitlines()

        def line_at(mark: Any) -> str:
            return lines[mark.line].strip() if mark and mark.line < len(lines) else ""

        mark = exc.problem_mark or exc.context_mark
        if not line_at(mark) and line_at(exc.context_mark):
            mark = exc.context_mark  # e.g. an unclosed bracket: show where it opened
        if mark is None:
            raise ScenarioError(file, "", None, f"valid YAML ({problem})") from None
        line = line_at(mark)
        raise ScenarioError(
            file,
            f"line {mark.line + 1}, column {mark.column + 1}",
            line,
            f"valid YAML ({problem})",
        ) from None
    except yaml.YAMLError as exc:
        raise ScenarioError(file, "", None, f"valid YAML ({exc})") from None
    if not isinstance(data, dict):
        raise ScenarioError(
            file, "", data, "a mapping of scenario keys (name, duration, controller, initial, ...)"
        )
    return data


# -------------------------------------------------------------------------- conversion


class ScenarioErrorList(ScenarioError):
    """Several problems in one file. Acts as the first one; the message lists them all."""

    def __init__(self, errors: list[ScenarioError] | tuple[ScenarioError, ...]):
        first = errors[0]
        super().__init__(first.file, first.key_path, first.value, first.allowed)
        self.errors: tuple[ScenarioError, ...] = tuple(errors)
        lines = [str(e) for e in self.errors[:_MAX_LISTED_ERRORS]]
        if len(self.errors) > _MAX_LISTED_ERRORS:
            lines.append(f"... and {len(self.errors) - _MAX_LISTED_ERRORS} more problems")
        self.args = ("\n".join(lines),)


def _raise_all(errors: list[ScenarioError]) -> None:
    if len(errors) == 1:
        raise errors[0]
    if errors:
        raise ScenarioErrorList(errors)


_UNION = object()  # _model_at result for "a task, type not known yet"


def _models_in(annotation: Any) -> list[type[BaseModel]]:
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
        if isinstance(seg, str) and (cls is _UNION or cls is None) and seg in _TASK_CLASSES:
            cls = _TASK_CLASSES[seg]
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
    for type_name, task_cls in _TASK_CLASSES.items():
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
            seg in _TASK_CLASSES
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


def _convert(exc: ValidationError, file: str, prefix: str) -> list[ScenarioError]:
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
            allowed = "not a known key" + _did_you_mean(key, tuple(keys))
            allowed += f"; {_label(cls)} has: {', '.join(keys)}"
        elif kind in ("union_tag_invalid", "union_tag_not_found"):
            loc += ("type",)
            value = value.get("type", MISSING) if isinstance(value, Mapping) else value
            task_type = value if isinstance(value, str) else ""
            allowed = "a task type" + _did_you_mean(task_type, TASK_TYPES)
            allowed += ": one of: " + ", ".join(TASK_TYPES)
        elif kind in ("model_type", "model_attributes_type"):
            cls = _model_at(loc)
            if cls is _UNION:
                allowed = "a task: a mapping with type: " + ", ".join(TASK_TYPES)
            else:
                allowed = "a mapping with keys: " + ", ".join(_keys_of(cls) if cls else [])
        else:
            allowed = _description(loc) or _GENERIC.get(kind) or e["msg"]
        out.append(ScenarioError(file, prefix + _key_path(loc), value, allowed))
    return out


def _validate(
    data: dict[str, Any], file: str, base_dir: Path, prefix: str = ""
) -> tuple[Scenario | None, list[ScenarioError]]:
    try:
        scenario = Scenario.model_validate(data, context=scenario_context(data, base_dir))
    except ValidationError as exc:
        return None, _convert(exc, file, prefix)
    return scenario, []


# ------------------------------------------------------------------------ merge, files


def merge_overrides(base: Mapping[str, Any], override: Mapping[str, Any]) -> dict[str, Any]:
    """Merge rule for variants: mappings merge key by key, lists and scalars replace.

    Returns a new dict; neither input is modified.
    """
    out = copy.deepcopy(dict(base))
    for key, value in override.items():
        if isinstance(value, Mapping) and isinstance(out.get(key), Mapping):
            out[key] = merge_overrides(out[key], value)
        else:
            out[key] = copy.deepcopy(value)
    return out


def _error_key(e: ScenarioError) -> tuple[str, str, str]:
    return (e.key_path, repr(e.value), e.allowed)


@dataclasses.dataclass(frozen=True)
class ScenarioFile:
    """A loaded, validated scenario file: the base and its variants (raw mappings).

    ``base`` has no ``variants`` key; ``variants`` maps each variant name to its override
    mapping, in file order. Treat both as read-only.
    """

    path: Path
    base: dict[str, Any]
    variants: dict[str, dict[str, Any]]
    display: str = ""
    _resolved: dict[str, Scenario] = dataclasses.field(
        default_factory=dict, repr=False, compare=False
    )

    @property
    def variant_names(self) -> tuple[str, ...]:
        return tuple(self.variants)

    @property
    def file(self) -> str:
        """The path as the user gave it (for messages)."""
        return self.display or str(self.path)

    def resolve(
        self,
        variant: str | None = None,
        *,
        seed: int | None = None,
        duration: float | None = None,
    ) -> Scenario:
        """The scenario for ``variant`` (None or 'base': the base), with overrides applied.

        Raises ScenarioError for an unknown variant or a bad override value.
        """
        if variant is None or variant == BASE_VARIANT:
            data = copy.deepcopy(self.base)
            if variant == BASE_VARIANT:
                data["variant"] = BASE_VARIANT
            key = _BASE_KEY
        elif variant in self.variants:
            data = self._merged(variant)
            key = variant
        else:
            names = ", ".join(self.variant_names)
            allowed = (
                f"one of this file's variants: {names} (or {BASE_VARIANT!r} for none)"
                if names
                else f"{BASE_VARIANT!r}: this file defines no variants"
            )
            raise ScenarioError(self.file, "variants", variant, allowed)
        if seed is None and duration is None and key in self._resolved:
            return self._resolved[key]
        if seed is not None:
            data["seed"] = seed
        if duration is not None:
            data["duration"] = duration
        scenario, errors = _validate(data, self.file, self.path.parent)
        for e in errors:
            if e.key_path in ("seed", "duration"):
                e.allowed += " (value from the command line)"
        _raise_all(errors)
        assert scenario is not None
        return scenario

    def _merged(self, variant: str) -> dict[str, Any]:
        data = merge_overrides(self.base, self.variants[variant])
        data["variant"] = variant
        return data


def load_scenario_file(path: str | Path) -> ScenarioFile:
    """Read and validate a scenario file: the base and every variant.

    Raises ScenarioError (every problem found, the first one complete on its own).
    """
    file = str(path)
    path = Path(path)
    raw = _read_yaml(path, file)
    base_dir = path.resolve().parent
    errors: list[ScenarioError] = []  # problems of the variants mapping itself

    raw_variants = raw.pop("variants", None)
    variants: dict[str, dict[str, Any]] = {}
    if raw_variants is None:
        pass
    elif not isinstance(raw_variants, dict):
        errors.append(
            ScenarioError(file, "variants", raw_variants, "a mapping: variant name -> overrides")
        )
    else:
        for name, override in raw_variants.items():
            if not isinstance(name, str) or not _NAME_RE.match(name) or name == BASE_VARIANT:
                errors.append(
                    ScenarioError(
                        file,
                        f"variants.{name}" if isinstance(name, str) else "variants",
                        name,
                        "a variant name of lower-case letters, digits and _ + - "
                        f"(regex {NAME_PATTERN}), not {BASE_VARIANT!r}",
                    )
                )
            elif not isinstance(override, dict):
                errors.append(
                    ScenarioError(
                        file,
                        f"variants.{name}",
                        override,
                        "a mapping of overrides merged into the base, e.g. "
                        "{controller: {tasks: [...]}}",
                    )
                )
            elif "variants" in override:
                errors.append(
                    ScenarioError(
                        file,
                        f"variants.{name}.variants",
                        override["variants"],
                        "no nested variants: a variant overrides base keys only",
                    )
                )
            else:
                variants[name] = override

    scenario_file = ScenarioFile(path=path, base=raw, variants=variants, display=file)
    base, base_errors = _validate(copy.deepcopy(raw), file, base_dir)
    errors = base_errors + errors
    if base is not None:
        scenario_file._resolved[_BASE_KEY] = base
    known = {_error_key(e) for e in base_errors}
    for name in variants:
        scenario, variant_errors = _validate(
            scenario_file._merged(name), file, base_dir, prefix=f"variants.{name}: "
        )
        for e in variant_errors:
            # A problem of the base shows up in every variant: report it once.
            bare = ScenarioError(file, e.key_path.split(": ", 1)[1], e.value, e.allowed)
            if _error_key(bare) not in known:
                errors.append(e)
        if scenario is not None:
            scenario_file._resolved[name] = scenario
    _raise_all(errors)
    return scenario_file


def load_scenario(
    path: str | Path,
    variant: str | None = None,
    *,
    seed: int | None = None,
    duration: float | None = None,
) -> Scenario:
    """Shortcut: ``load_scenario_file(path).resolve(variant, seed=..., duration=...)``."""
    return load_scenario_file(path).resolve(variant, seed=seed, duration=duration)


# ------------------------------------------------------------------------- JSON schema

_PARTIAL = ("BackendSpec", "ControllerSpec", "InitialSpec", "BallSpec")


def scenario_json_schema() -> dict[str, Any]:
    """JSON Schema (draft 2020-12) of the scenario file format, including ``variants``.

    A variant is a partial scenario: its mappings need no required keys (they merge into
    the base), but list items (tasks, pushes) are complete since lists replace.
    """
    schema = Scenario.model_json_schema(mode="validation")
    defs = schema.setdefault("$defs", {})
    for name in _PARTIAL:
        if name in defs:
            partial = copy.deepcopy(defs[name])
            partial.pop("required", None)
            partial["title"] = f"Partial{name}"
            defs[f"Partial{name}"] = partial

    def to_partial(node: Any) -> Any:
        if isinstance(node, dict):
            ref = node.get("$ref", "")
            name = ref.rsplit("/", 1)[-1]
            if name in _PARTIAL:
                return {**node, "$ref": f"#/$defs/Partial{name}"}
            return {k: to_partial(v) for k, v in node.items()}
        if isinstance(node, list):
            return [to_partial(v) for v in node]
        return node

    override_props = {k: to_partial(v) for k, v in schema["properties"].items() if k != "variant"}
    defs["Variant"] = {
        "title": "Variant",
        "description": "Partial scenario merged into the base: mappings merge key by key, "
        "lists and scalars replace.",
        "type": "object",
        "additionalProperties": False,
        "properties": override_props,
    }
    schema["properties"]["variants"] = {
        "title": "Variants",
        "description": "named overrides merged into the base (run one with --variant NAME)",
        "type": "object",
        "propertyNames": {"pattern": NAME_PATTERN, "not": {"const": BASE_VARIANT}},
        "additionalProperties": {"$ref": "#/$defs/Variant"},
        "default": {},
    }
    schema["title"] = "naowbc scenario"
    schema["description"] = (
        "A naowbc scenario file (see docs/design.md §2). Validate with: naowbc validate FILE"
    )
    return {"$schema": "https://json-schema.org/draft/2020-12/schema", **schema}
