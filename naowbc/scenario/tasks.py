"""Task specs and the task registry: each spec validates one task's keys and builds it.

Adding a task type takes one spec class (a :class:`TaskSpecBase` subclass with a
``type: Literal["name"] = "name"`` field, its keys, and :meth:`~TaskSpecBase.build`) and
one line in :data:`TASK_SPECS`. The discriminated union of ``controller.tasks``, the task
types listed in messages and the JSON Schema all derive from the registry
(:func:`task_types`, :func:`task_spec_classes`). :func:`register_task` adds a type at run
time (plugins, tests) and :func:`unregister_task` removes it.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from types import MappingProxyType
from typing import TYPE_CHECKING, Annotated, Any, ClassVar, Literal, Union

from pydantic import Field, GetCoreSchemaHandler, model_validator
from pydantic_core import CoreSchema

from naowbc.control.tasks import (
    CamTask,
    CapturePointTask,
    ComHeightTask,
    FlywheelCamTask,
    FootPoseTask,
    PostureTask,
    Task,
)
from naowbc.scenario.fields import Bool, Gain, PositiveGain, Spec, choice, err, number, vector

if TYPE_CHECKING:
    from naowbc.scenario.schema import Scenario


class TaskSpecBase(Spec):
    """A task spec.

    Subclasses declare ``type: Literal["name"] = "name"`` (the tag of the discriminated union) and
    their keys, and build their task.
    """

    #: For a type that may appear more than once: the key that tells its tasks apart
    #: (one task per value); None: at most once per task list.
    repeat_per: ClassVar[str | None] = None

    if TYPE_CHECKING:  # declared by each subclass as its Literal tag (a pydantic field there)
        type: str

    def build(self, scenario: Scenario) -> Task:
        """The control task this spec describes (``scenario``: for keys of other tasks)."""
        raise NotImplementedError(f"{type(self).__name__}.build")

    def check_in_stack(self, tasks: tuple[TaskSpecBase, ...], index: int) -> None:
        """Raise a validation error if this task cannot run in the task list.

        Raise a validation error (:func:`naowbc.scenario.fields.err`, ``at`` relative
        to the task list: ``(index, key)``) if this task, ``tasks[index]``, cannot run in
        the task list ``tasks``.
        """


class ComHeightSpec(TaskSpecBase):
    """CoM height task: z row of the CoM Jacobian, PD on the height."""

    type: Literal["com_height"] = "com_height"
    kp: Gain = Field(description="stiffness, 1/s^2; a finite number >= 0")
    kd: Gain = Field(description="damping, 1/s; a finite number >= 0")
    height: number(gt=0, unit="m", or_null="the initial CoM height") = Field(
        None, description="desired CoM height in m (> 0), or null for the initial CoM height"
    )

    def build(self, scenario: Scenario) -> Task:
        """The CoM height task."""
        return ComHeightTask(self.kp, self.kd)


class CapturePointSpec(TaskSpecBase):
    """Capture point task (paper eq. 24-28): x, y rows of the CoM Jacobian."""

    type: Literal["capture_point"] = "capture_point"
    k: PositiveGain = Field(description="capture point gain K, 1/s; a finite number > 0")
    target: vector(2, "x, y in m, world frame", or_null="the stance-foot centre") = Field(
        None, description="capture point target [x, y] in m (world), or null: stance-foot centre"
    )

    def build(self, scenario: Scenario) -> Task:
        """The capture point task."""
        return CapturePointTask(self.k)


# The flywheel mode's parameters and their defaults (naowbc.control.flywheel): a 2 N·m cap
# moves the CMP up to 3.8 cm (m g = 52 N) beyond the CoP, about the sole's half-width;
# 0.3 kg·m²/s is what that moment brakes within ~10° of body rotation (k² / (2 I τ) with
# I_G ≈ 0.13 kg·m² on one leg); 3 mm keeps the CoP off the sole's very edge.
_FLYWHEEL_DEFAULTS = {"max_moment": 2.0, "max_momentum": 0.3, "cop_margin": 0.003}


class CamSpec(TaskSpecBase):
    """Centroidal angular momentum task (paper eq. 7-13).

    ``damping`` (the paper's) damps it towards zero; ``flywheel`` uses it to keep the CoP in the
    support when the CP law's CMP leaves it, then returns it to zero (naowbc.control.flywheel).
    """

    type: Literal["cam"] = "cam"
    kd: Gain = Field(description="damping (flywheel: return rate of the momentum), 1/s; >= 0")
    mode: choice("damping", "flywheel") = Field(
        "damping",
        description="damping: drive the average angular velocity to zero (the paper's); "
        "flywheel: produce the part of the CP law's CMP outside the support as a centroidal "
        "moment, with the CoP held at the support's edge (needs a capture_point task)",
    )
    max_moment: number(gt=0, unit="N·m", or_null="damping mode") = Field(
        None, description="flywheel: cap on the horizontal centroidal moment, N·m (> 0; 2)"
    )
    max_momentum: number(gt=0, unit="kg·m²/s", or_null="damping mode") = Field(
        None,
        description="flywheel: horizontal angular momentum beyond which no more is stored "
        "(> 0; 0.3)",
    )
    cop_margin: number(ge=0, le=0.04, unit="m", or_null="damping mode") = Field(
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
            raise err(
                "mode: flywheel (max_moment, max_momentum and cop_margin tune the flywheel "
                "mode; damping takes only kd)",
                at=("mode",),
                value=self.mode,
            )
        return self

    def check_in_stack(self, tasks: tuple[TaskSpecBase, ...], index: int) -> None:
        """Refuse the flywheel mode without a capture_point task."""
        if self.mode == "flywheel" and not any(isinstance(t, CapturePointSpec) for t in tasks):
            raise err(
                "a task list with a capture_point task: the flywheel completes the CMP "
                "of its CP law (eq. 25)",
                at=(index, "mode"),
                value=self.mode,
            )

    def build(self, scenario: Scenario) -> Task:
        """The CAM task: damping, or the flywheel on the capture point task's gain."""
        if self.mode == "damping":
            return CamTask(self.kd)
        capture_point = scenario.task_spec(CapturePointSpec)
        assert capture_point is not None  # check_in_stack
        return FlywheelCamTask(
            capture_point.k, self.kd, self.max_moment, self.max_momentum, self.cop_margin
        )


class FootPoseSpec(TaskSpecBase):
    """6-D sole-frame pose task with PD on the SE(3) error."""

    type: Literal["foot_pose"] = "foot_pose"
    repeat_per: ClassVar[str | None] = "foot"
    foot: choice("left", "right") = Field(description="which sole: left or right")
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

    def build(self, scenario: Scenario) -> Task:
        """The foot pose task."""
        return FootPoseTask(self.foot, self.kp, self.kd, self.yaw, self.roll)


class PostureSpec(TaskSpecBase):
    """Joint-space PD towards the initial posture, lowest priority."""

    type: Literal["posture"] = "posture"
    kp: Gain = Field(description="stiffness, 1/s^2; a finite number >= 0")
    kd: Gain = Field(description="damping, 1/s; a finite number >= 0")

    def build(self, scenario: Scenario) -> Task:
        """The posture task."""
        return PostureTask(self.kp, self.kd)


#: The task types, in the order messages list them. One line per type.
TASK_SPECS: tuple[type[TaskSpecBase], ...] = (
    ComHeightSpec,
    CapturePointSpec,
    CamSpec,
    FootPoseSpec,
    PostureSpec,
)


def _type_name(cls: type[TaskSpecBase]) -> str:
    field = cls.model_fields.get("type")
    if field is None or not isinstance(field.default, str):
        raise TypeError(f"{cls.__name__}: a task spec needs a field type: Literal[...] = NAME")
    return field.default


_registry: dict[str, type[TaskSpecBase]] = {_type_name(cls): cls for cls in TASK_SPECS}
_callbacks: list[Callable[[], None]] = []


def task_spec_classes() -> Mapping[str, type[TaskSpecBase]]:
    """Task type -> spec class, in registration order (read-only view)."""
    return MappingProxyType(_registry)


def task_types() -> tuple[str, ...]:
    """The task types, in registration order."""
    return tuple(_registry)


def register_task(cls: type[TaskSpecBase]) -> type[TaskSpecBase]:
    """Add a task type at run time (usable as a class decorator); returns ``cls``."""
    name = _type_name(cls)
    if _registry.get(name, cls) is not cls:
        raise ValueError(f"task type {name!r} is already registered ({_registry[name]})")
    _registry[name] = cls
    _rebuild()
    return cls


def unregister_task(cls: type[TaskSpecBase]) -> None:
    """Remove a task type added with :func:`register_task`."""
    name = _type_name(cls)
    if _registry.get(name) is cls:
        del _registry[name]
        _rebuild()


def on_change(callback: Callable[[], None]) -> None:
    """Call ``callback`` whenever the registry changes.

    Call ``callback`` whenever the registry changes (the models that hold the task
    union rebuild their schemas).
    """
    _callbacks.append(callback)


def _rebuild() -> None:
    for callback in _callbacks:
        callback()


class _RegisteredTask:
    """Marker of :data:`TaskSpec`: the registry's classes as a tagged union.

    Marker of :data:`TaskSpec`: the registry's classes as a union tagged by ``type``,
    evaluated whenever a model's schema is built.
    """

    @classmethod
    def __get_pydantic_core_schema__(cls, source: Any, handler: GetCoreSchemaHandler) -> CoreSchema:
        union = Union[tuple(_registry.values())]  # noqa: UP007
        return handler(Annotated[union, Field(discriminator="type")])


#: A task of any registered type (the union tagged by ``type``).
TaskSpec = Annotated[Any, _RegisteredTask]


def check_task_list(tasks: tuple[TaskSpecBase, ...]) -> tuple[TaskSpecBase, ...]:
    """Check the task list: each type at most once, then each task's own check.

    Each type at most once (a type with ``repeat_per``: once per value of that key),
    then each task's own :meth:`~TaskSpecBase.check_in_stack`.
    """
    seen: dict[tuple[str, Any], int] = {}
    for i, task in enumerate(tasks):
        per = task.repeat_per
        key = (task.type, getattr(task, per) if per else "")
        if key in seen:
            j = seen[key]
            if per:
                value = getattr(task, per)
                raise err(
                    f"one {task.type} task per {per} (tasks[{j}] is already the {value} {per})",
                    at=(i, per),
                    value=value,
                )
            repeatable = " and ".join(
                f"{name} may repeat (once per {cls.repeat_per})"
                for name, cls in _registry.items()
                if cls.repeat_per
            )
            raise err(
                f"each task type at most once, only {repeatable}; "
                f"tasks[{j}] is already {task.type}",
                at=(i, "type"),
                value=task.type,
            )
        seen[key] = i
    for i, task in enumerate(tasks):
        task.check_in_stack(tasks, i)
    return tasks
