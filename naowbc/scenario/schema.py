"""The scenario schema (docs/design.md §2).

The scenario schema: the controller, initial state, pushes, ball, kick, and the
:class:`Scenario` that holds them with the backend (docs/design.md §2).

Field types and their messages are in :mod:`naowbc.scenario.fields`, the task specs in
:mod:`naowbc.scenario.tasks`, the backend in :mod:`naowbc.scenario.backend`. The checks
that need several keys (controller.dt against the robot's cycle and the physics step, a
kick's support and swing-foot task, pushes inside the run, locked joints inside their
limits) are :meth:`Scenario._consistent`'s.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Annotated, Any, TypeVar

from pydantic import (
    BeforeValidator,
    Field,
    ValidationInfo,
    field_validator,
    model_validator,
)

from naowbc.control.nao_loop import ESTIMATORS, FEEDBACKS
from naowbc.control.stance import NOMINAL_POSTURE_RAD
from naowbc.errors import ModelError
from naowbc.paths import models_dir
from naowbc.scenario import tasks as task_registry
from naowbc.scenario.backend import BackendSpec, check_cycle, profile_for
from naowbc.scenario.fields import (
    BASE_VARIANT,
    DEFAULT_MODEL,
    Angle,
    Bool,
    JointName,
    LinkName,
    Name,
    Seed,
    Spec,
    check_int,
    choice,
    context_names,
    err,
    fmt,
    model_label,
    number,
    resolve_model_path,
    vector,
)
from naowbc.scenario.tasks import FootPoseSpec, TaskSpec, TaskSpecBase, check_task_list, task_types
from naowbc.scenario.yaml_io import dump_yaml
from naowbc.urdf import model_names

#: Joints held fixed by default (the reduced model); only those present in the model.
DEFAULT_LOCKED_JOINTS: tuple[str, ...] = ("LWristYaw", "RWristYaw", "LHand", "RHand")
#: Relative tolerance for "controller.dt is an integer multiple of backend.physics_dt".
_DT_MULTIPLE_RTOL = 1e-9
_T = TypeVar("_T", bound=TaskSpecBase)


def _tasks_description() -> str:
    return "ordered task list, highest priority first; each a mapping with type: " + ", ".join(
        task_types()
    )


def _check_task_list(value: Any) -> Any:
    if not isinstance(value, (list, tuple)) or not value:
        raise err(
            "a non-empty list of tasks, highest priority first, each a mapping with "
            "type: " + ", ".join(task_types())
        )
    return value


class VirtualModelSpec(Spec):
    """The virtual robot model between WBOSC and NAO's position servos (Sec. VII-B/C)."""

    substeps: Annotated[int, Field(ge=1, le=10000), BeforeValidator(check_int)] = Field(
        70, description="integration substeps per control tick (paper: 70 per 10 ms)"
    )
    frozen_dynamics: Bool = Field(
        True,
        description="hold the mass matrix and contact Jacobians over a tick (true) or "
        "re-evaluate them at every substep (false, ~30x slower)",
    )


class ControllerSpec(Spec):
    """The whole-body controller: control period and the prioritized task stack."""

    dt: number(gt=0, unit="s") = Field(
        0.001, description="control period in s (> 0), an integer multiple of backend.physics_dt"
    )
    gravity_compensation: Bool = Field(
        True,
        description="include h = b + g in the WBOSC (true) or drop it (false; with a virtual "
        "model it is dropped from both, as in the paper, Sec. VII-C)",
    )
    estimator: choice(*ESTIMATORS) = Field(
        "ekf",
        description="position-controlled robots: torso orientation from the EKF (Sec. V) or "
        "the robot's own AngleX/AngleY",
    )
    feedback: choice(*FEEDBACKS) = Field(
        "virtual_model",
        description="position-controlled robots: WBOSC fed by the virtual model's clean "
        "state or by the measured joints and their finite-difference rates",
    )
    stiffness: number(ge=0, le=1) = Field(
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
        description="the controller's belief of the robot (cycle, latency, servo fits, "
        "sensors) where it deliberately differs from the plant: profile parameters of "
        "backend.profile to override, as backend.profile_overrides (which changes only the "
        "plant), e.g. {latency_cycles: 2} (see naowbc.robot_description)",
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
        description=_tasks_description(),
    )

    @model_validator(mode="before")
    @classmethod
    def _default_locked_joints(cls, data: Any, info: ValidationInfo) -> Any:
        names, _ = context_names(info)
        if isinstance(data, Mapping) and "locked_joints" not in data and names is not None:
            data = dict(data)
            data["locked_joints"] = [j for j in DEFAULT_LOCKED_JOINTS if j in names.joints]
        return data

    @field_validator("locked_joints")
    @classmethod
    def _no_repeated_joint(cls, joints: tuple[str, ...]) -> tuple[str, ...]:
        for i, joint in enumerate(joints):
            if joint in joints[:i]:
                raise err("each joint at most once", at=(i,), value=joint)
        return joints

    @field_validator("tasks")
    @classmethod
    def _task_list(cls, tasks: tuple[TaskSpecBase, ...]) -> tuple[TaskSpecBase, ...]:
        return check_task_list(tasks)


class InitialSpec(Spec):
    """The robot's state at t = 0."""

    support: choice("left", "right", "double") = Field(description="stance: left | right | double")
    posture: dict[JointName, Angle] = Field(
        default_factory=dict,
        description="joint name -> angle in rad (finite); overrides the default standing posture",
    )


class PushSpec(Spec):
    """A constant external force on one body during [start, start + duration)."""

    body: LinkName = Field(description="a link of the model, e.g. torso")
    force: vector(3, "x, y, z in N, world frame") = Field(
        description="force [x, y, z] in N, world frame"
    )
    point: vector(3, "x, y, z in m, the body's frame", or_null="the body's centre of mass") = Field(
        None,
        description="point of application [x, y, z] in m in the body's (link) frame, or "
        "null for the body's centre of mass",
    )
    start: number(ge=0, unit="s") = Field(description="start time in s, >= 0")
    duration: number(gt=0, unit="s") = Field(description="how long in s, > 0")


class BallSpec(Spec):
    """A ball on the ground (for kicks).

    Rolling resistance: DART contacts have none, so the ball is damped like Webots' SPLBall
    PROTO (R2022b: linearDamping 0.17, angularDamping 0.7, the fractions c of linear and
    angular velocity lost per second; docs/nao-hardware.md §9): F = −k_lin m v, τ = −k_ang I ω with
    the continuous rates k = −ln(1 − c) (:func:`naowbc.backends.dart.damping_rate`).
    """

    mass: number(gt=0, unit="kg") = Field(description="mass in kg, > 0")
    radius: number(gt=0, unit="m") = Field(description="radius in m, > 0")
    position: vector(2, "x, y in m, world frame") = Field(
        description="initial position [x, y] in m, world frame (it rests on the ground)"
    )
    linear_damping: number(ge=0, lt=1, unit="fraction per s") = Field(
        0.17,
        description="fraction of linear velocity lost per second, 0 <= c < 1 "
        "(Webots SPLBall: 0.17)",
    )
    angular_damping: number(ge=0, lt=1, unit="fraction per s") = Field(
        0.7,
        description="fraction of angular velocity lost per second, 0 <= c < 1 "
        "(Webots SPLBall: 0.7)",
    )


class ShiftSpec(Spec):
    """The phases a kick and a one-foot stand share: the shift onto the stance foot, the lift.

    Double support → shift (the CP target moves to the stance-foot centre along a
    sinusoid) → settle (still double support, CP target held, so the CP catches up: the
    paper's law has no feed-forward) → switch (torques blend from the double- to the
    single-support controller) → lift (the free sole up by ``lift_height``): the phases a
    kick and a one-foot stand share.
    """

    stance: choice("left", "right") = Field(
        "left", description="stance foot; the other foot lifts (and kicks, in a kick)"
    )
    shift_start: number(ge=0, unit="s") = Field(0.5, description="start of the CP shift, s")
    shift_duration: number(gt=0, unit="s") = Field(1.0, description="CP shift duration, s")
    settle_duration: number(ge=0, unit="s") = Field(
        0.5, description="double support with the CP target on the stance foot, s"
    )
    switch_duration: number(gt=0, unit="s") = Field(
        0.05, description="torque blend from double to single support, s"
    )
    lift_duration: number(gt=0, unit="s") = Field(0.4, description="free-foot lift, s")
    lift_height: number(gt=0, unit="m") = Field(0.03, description="free-sole lift, m")


class KickSpec(ShiftSpec):
    """The dynamic kick (paper Sec. VI-B, VII-D).

    The dynamic kick (paper Sec. VI-B, VII-D): the shift onto the stance foot
    (:class:`ShiftSpec`), then windup (swing sole back) → swing (forward by swing_distance
    in swing_duration) → recover (back above its start) → hold. Every swing-foot segment is
    a sinusoidal (1 − cos) profile: position and velocity are continuous at each boundary.
    """

    windup_duration: number(gt=0, unit="s") = Field(0.4, description="wind-up duration, s")
    windup_back: number(ge=0, unit="m") = Field(
        0.10, description="how far the swing sole moves back (−x) to wind up, m"
    )
    swing_distance: number(gt=0, unit="m") = Field(
        0.27, description="forward swing of the sole, m (paper: 27 cm)"
    )
    swing_duration: number(gt=0, unit="s") = Field(
        0.1, description="duration of the forward swing, s (paper: 0.1 s)"
    )
    recover_duration: number(gt=0, unit="s") = Field(
        0.6, description="swing sole back above its start, s"
    )


class OneFootSpec(ShiftSpec):
    """Stand, shift onto one foot and hold it (the start of a kick without the kick).

    Stand, shift onto one foot and hold it (the start of a kick without the kick): the
    shift onto the stance foot (:class:`ShiftSpec`), then hold on one foot to the end of the
    run.
    """


class Scenario(Spec):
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
    duration: number(gt=0, unit="s") = Field(description="run length in s; a finite number > 0")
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
    one_foot: OneFootSpec | None = Field(
        None,
        description="optional: shift onto one foot, lift the other and hold (no kick); "
        "phase timings and lift height",
    )

    @field_validator("model")
    @classmethod
    def _model_exists(cls, model: str, info: ValidationInfo) -> str:
        ctx = info.context if isinstance(info.context, Mapping) else {}
        path = resolve_model_path(model, ctx.get("base_dir"))
        try:
            model_names(path)
        except ModelError as exc:
            raise err(f"a readable URDF file ({exc})") from None
        # Path models are stored absolute so a resolved scenario loads from anywhere.
        return str(path) if model.endswith(".urdf") else model

    @model_validator(mode="after")
    def _consistent(self, info: ValidationInfo) -> Scenario:
        dt, physics_dt = self.controller.dt, self.backend.physics_dt
        check_cycle(self.backend, dt)
        profile_for(
            self.backend.profile, self.controller.robot_overrides, ("controller", "robot_overrides")
        )
        ratio = dt / physics_dt
        n = round(ratio)
        if n < 1 or abs(ratio - n) > _DT_MULTIPLE_RTOL * ratio:
            raise err(
                f"an integer multiple of backend.physics_dt = {fmt(physics_dt)} s "
                f"(e.g. {fmt(physics_dt)}, {fmt(2 * physics_dt)}, {fmt(10 * physics_dt)})",
                at=("controller", "dt"),
                value=dt,
            )
        if self.kick is not None and self.one_foot is not None:
            raise err(
                "one of kick or one_foot: both move the swing foot",
                at=("one_foot",),
                value="given with kick",
            )
        for key, what in (("kick", "a kick"), ("one_foot", "one_foot")):
            spec = getattr(self, key)
            if spec is None:
                continue
            if self.initial.support != "double":
                raise err(
                    f"double: {what} starts in double support and shifts onto {key}.stance",
                    at=("initial", "support"),
                    value=self.initial.support,
                )
            swing = "right" if spec.stance == "left" else "left"
            if not any(
                isinstance(t, FootPoseSpec) and t.foot == swing for t in self.controller.tasks
            ):
                raise err(
                    f"a task list with a foot_pose task for the swing foot ({swing}), e.g. "
                    f"{{type: foot_pose, foot: {swing}, kp: 400, kd: 40}}",
                    at=("controller", "tasks"),
                    value=[t.type for t in self.controller.tasks],
                )
        for i, push in enumerate(self.pushes):
            if push.start >= self.duration:
                raise err(
                    f"a start time before the run ends (duration = {fmt(self.duration)} s): "
                    "this push starts after the run ends",
                    at=("pushes", i, "start"),
                    value=push.start,
                )
        self._check_locked_angles(info)
        return self

    def _check_locked_angles(self, info: ValidationInfo) -> None:
        """Check the initial and locked angles against the joint limits.

        Every ``initial.posture`` angle must be within its joint's limits (the robot
        cannot start outside them); a locked joint is held at :attr:`locked_angles`, which
        must be too (the reduced model cannot be built otherwise). Needs the model's
        names.
        """
        names, label = context_names(info)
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
                raise err(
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
            raise err(
                f"a joint that can be held at its default angle: {joint} would be locked at "
                f"{angle!r} rad, outside its limits {limits} in {label}; set "
                f"initial.posture.{joint} within the limits or do not lock it",
                at=("controller", "locked_joints", i),
                value=joint,
            )

    @property
    def locked_angles(self) -> dict[str, float]:
        """The angle each locked joint is held at, in rad.

        The angle each locked joint is held at, in rad: its initial angle (the nominal
        standing posture unless ``initial.posture`` says otherwise, 0 for joints the
        nominal posture does not name), so locking never changes the stance.
        """
        posture = {**NOMINAL_POSTURE_RAD, **self.initial.posture}
        return {j: float(posture.get(j, 0.0)) for j in self.controller.locked_joints}

    def task_spec(self, spec_class: type[_T]) -> _T | None:
        """The first task of ``spec_class`` in the task list, or None.

        The first task of ``spec_class`` in the task list (e.g.
        ``scenario.task_spec(CapturePointSpec)``), or None.
        """
        return next((t for t in self.controller.tasks if isinstance(t, spec_class)), None)

    @property
    def urdf_path(self) -> Path:
        """The model's URDF file."""
        if self.model.endswith(".urdf"):
            return Path(self.model)
        return models_dir() / f"{self.model}.urdf"

    @property
    def model_label(self) -> str:
        """Short model name for tables: ``nao_h25_v50`` or the URDF's file name."""
        return model_label(self.model)

    def to_yaml(self) -> str:
        """The resolved scenario as YAML (variant merged, defaults filled); loads back."""
        header = (
            f"# naowbc resolved scenario: {self.name}, variant {self.variant} "
            "(variant merged, defaults filled)\n"
        )
        body = dump_yaml(self.model_dump(mode="json"))
        return header + body


def _refresh_on_registry_change() -> None:
    """A task type was registered or removed: the task list's schema and description."""
    ControllerSpec.model_fields["tasks"].description = _tasks_description()
    ControllerSpec.model_rebuild(force=True)
    Scenario.model_rebuild(force=True)


task_registry.on_change(_refresh_on_registry_change)
