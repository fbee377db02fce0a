"""The compiled WBOSC core: one tick at the cost of its arithmetic (issue 14).

``naowbc._core`` (``cpp/core.cpp``, C++ on Pinocchio's headers, bound with nanobind)
computes exactly what the Python modules compute, which stay the reference and state the
equations: the rigid-body quantities (:func:`~naowbc.control.robot_state.compute_robot_state`),
the contact model with held joints (:func:`~naowbc.control.contact.contact_dynamics`,
:func:`~naowbc.control.contact.hold_joints`), the built-in tasks' terms
(:mod:`naowbc.control.tasks`), the whitened prioritized recursion
(:func:`~naowbc.control.wbosc.wbosc_torque`) and the controller's held-set loop.

Its Pinocchio model is rebuilt in C++ from the Python ``pin.Model``'s arrays (joint types,
parents, placements, inertias, armature, gravity, the sole frames): the two bindings share no
binary. The tasks with a compiled counterpart are :data:`COMPILED_TASKS`; any other object
meeting the :class:`~naowbc.control.tasks.Task` Protocol (a task written in Python, or the
flywheel CAM task) is evaluated by its own ``evaluate`` on the :class:`RobotState` the core
computed, at Python speed, and its terms (J, J̇v, u) enter the compiled recursion at their
priority.
"""

from __future__ import annotations

import enum
import functools
import os
from collections.abc import Sequence
from typing import Any

import numpy as np

import naowbc._core as _core
from naowbc.control.contact import ContactDynamics
from naowbc.control.robot_state import FrameState, RobotState
from naowbc.control.tasks import (
    CamTask,
    CapturePointTask,
    ComHeightTask,
    FootPoseTask,
    PostureTask,
    Task,
    TaskTerms,
    joint_selection,
)
from naowbc.model import FOOT_FRAMES, NaoModel

CORES = ("compiled", "python")
CORE_ENV = "NAOWBC_CORE"  # compiled (default) | python: the default of WboscController(core=)


def default_core() -> str:
    """The core a controller uses when not told: ``$NAOWBC_CORE``, else ``compiled``."""
    core = os.environ.get(CORE_ENV, "compiled")
    if core not in CORES:
        raise ValueError(f"{CORE_ENV}={core!r}: allowed are {', '.join(CORES)}")
    return core


class TaskKind(enum.IntEnum):
    """A level's kind in ``_core`` (``enum Kind`` in cpp/core.cpp)."""

    COM_HEIGHT = 0
    CAPTURE_POINT = 1
    CAM = 2
    FOOT_POSE = 3
    POSTURE = 4
    EXTERNAL = 5  # terms computed in Python


FEET = tuple(FOOT_FRAMES)  # the core's foot order: left, right
COMPILED_TASKS = (ComHeightTask, CapturePointTask, CamTask, FootPoseTask, PostureTask)


def _level(task: Task, target: Any) -> tuple[int, np.ndarray] | None:
    """The core's parameters of ``task`` on ``target`` (layouts in cpp/core.cpp ``evaluate``).

    None for a task without a compiled counterpart; exact types only, since a subclass may
    evaluate differently.
    """
    if type(task) not in COMPILED_TASKS:
        return None
    if isinstance(task, ComHeightTask):
        return TaskKind.COM_HEIGHT, np.array(
            [task.kp, task.kd, target.height_m, target.velocity_mps, target.acceleration_mps2]
        )
    if isinstance(task, CapturePointTask):
        xy = target.position_xy
        return TaskKind.CAPTURE_POINT, np.array(
            [task.k, task.gravity_mps2, xy[0], xy[1], target.ground_height_m]
        )
    if isinstance(task, CamTask):
        return TaskKind.CAM, _constant(task.kd)
    if isinstance(task, FootPoseTask):
        head = [float(FEET.index(task.foot)), task.kp, task.kd, float(task.yaw), float(task.roll)]
        return TaskKind.FOOT_POSE, np.concatenate((
            head, target.position_world, np.ravel(target.rotation_world),
            target.velocity_world, target.acceleration_world,
        ))  # fmt: skip
    if isinstance(task, PostureTask):
        velocities = target.velocities
        has = velocities is not None
        return TaskKind.POSTURE, np.concatenate((
            _constant(task.kp, task.kd, float(has)), target.positions,
            velocities if has else _constant(),
        ))  # fmt: skip
    return None


@functools.cache
def _constant(*values: float) -> np.ndarray:
    """A read-only array of ``values``, made once: a level's parameters that are the task's."""
    out = np.array(values, dtype=float)
    out.flags.writeable = False
    return out


class CompiledCore:
    """The compiled core on ``nao``'s model."""

    def __init__(self, nao: NaoModel) -> None:
        model = nao.model
        joints = list(model.joints)[1:]
        kinds = [j.shortname() for j in joints]
        axes = np.zeros((len(joints), 3))
        for i, (joint, kind) in enumerate(zip(joints, kinds, strict=True)):
            if kind == "JointModelRevoluteUnaligned":
                axes[i] = joint.extract().axis
        placements = np.array([_se3_row(model.jointPlacements[i]) for i in range(1, model.njoints)])
        inertias = np.array([
            np.concatenate(([y.mass], y.lever, np.ravel(y.inertia)))
            for y in list(model.inertias)[1:]
        ])  # fmt: skip
        feet = [model.frames[nao.frame_id(FOOT_FRAMES[f])] for f in FEET]
        self.nao = nao
        self._core = _core.Core(
            kinds,
            [int(model.parents[i]) for i in range(1, model.njoints)],
            placements,
            inertias,
            axes,
            np.asarray(model.armature, dtype=float),
            np.asarray(model.gravity.vector, dtype=float),
            [int(f.parentJoint) for f in feet],
            np.array([_se3_row(f.placement) for f in feet]),
            nao.total_mass_kg,
        )

    def robot_state(self, q: np.ndarray, v: np.ndarray, include_bias: bool = True) -> RobotState:
        """:func:`~naowbc.control.robot_state.compute_robot_state`, compiled.

        The arrays are the core's, viewed read-only on first access (:class:`_CompiledState`).
        """
        state = object.__new__(_CompiledState)
        fields = state.__dict__  # frozen: filled directly, as dataclasses.replace would
        fields["nao"] = self.nao
        fields["q"] = q
        fields["v"] = v
        fields["mass_kg"] = self.nao.total_mass_kg
        fields["compiled"] = self._core.robot_state(q, v, include_bias)
        return state

    def sync(
        self, q: np.ndarray, v: np.ndarray, base_rotation: np.ndarray, stance: str, anchor: Any
    ) -> tuple[np.ndarray, np.ndarray]:
        """:meth:`~naowbc.control.virtual_model.VirtualRobot.sync`'s new ``(q, v)``, compiled.

        ``anchor`` is the stance sole's ``pin.SE3``.
        """
        return self._core.sync(
            q, v, base_rotation, FEET.index(stance), anchor.rotation, anchor.translation
        )

    def sole_rotation_in_base(self, joints: np.ndarray, stance: str) -> np.ndarray:
        """The rotation base ← ``stance`` sole at the joint positions ``joints``, compiled."""
        return self._core.sole_rotation_in_base(joints, FEET.index(stance))

    def tick(
        self,
        state: RobotState,
        feet: tuple[str, ...],
        tasks: Sequence[Task],
        targets: Sequence[Any],
        hold: bool,
        lower: np.ndarray,
        upper: np.ndarray,
        speed_limits: np.ndarray,
    ) -> tuple[np.ndarray, ContactDynamics, tuple[TaskTerms, ...]]:
        """One tick's torque, contact model and task terms (``WboscController.tick``).

        ``state`` must come from :meth:`robot_state`; ``targets[k]`` is ``tasks[k]``'s. The
        contact model's and the compiled terms' arrays are the core's, viewed read-only on
        first access (:class:`_CompiledContact`, :class:`_CompiledTerms`).
        """
        levels: list[tuple[Any, ...]] = []
        external: dict[int, TaskTerms] = {}
        for k, (task, target) in enumerate(zip(tasks, targets, strict=True)):
            level = _level(task, target)
            if level is None:
                terms = task.evaluate(state, target)
                external[k] = terms
                flag = np.array([float(terms.joint_space)])
                levels.append((TaskKind.EXTERNAL, flag, terms.jacobian, terms.drift,
                               terms.desired_acceleration))  # fmt: skip
            else:
                levels.append(level)
        torque, held, result = state.compiled.tick(
            [FEET.index(f) for f in feet], levels, hold, lower, upper, speed_limits
        )
        contact = object.__new__(_CompiledContact)
        fields = contact.__dict__
        fields["feet"] = tuple(feet)
        fields["held_joints"] = tuple(held)
        fields["_result"] = result
        terms_out = []
        for k, (task, level) in enumerate(zip(tasks, levels, strict=True)):
            if k in external:
                terms_out.append(external[k])
                continue
            out = object.__new__(_CompiledTerms)
            fields = out.__dict__
            fields["name"] = task.name
            fields["joint_space"] = level[0] == TaskKind.POSTURE
            fields["_result"] = result
            fields["_level"] = k
            fields["_nv"] = state.nv
            terms_out.append(out)
        return torque, contact, tuple(terms_out)


def _viewed(cls: type, names: Sequence[str], view: Any) -> None:
    """Give ``cls`` one cached property per name: ``view(self, i)`` for the i-th name.

    A frozen dataclass's fields live in the instance ``__dict__``; these properties fill it
    on first access, so a value, once read, is a plain attribute as on the parent class.
    """
    for i, name in enumerate(names):

        def get(self: Any, i: int = i) -> Any:
            return view(self, i)

        prop = functools.cached_property(get)
        prop.__set_name__(cls, name)
        setattr(cls, name, prop)


class _CompiledState(RobotState):
    """A :class:`RobotState` computed by the core, its arrays viewed on first access.

    ``compiled`` (a ``_core.State``) holds the arrays; ``dataclasses.replace`` gives a copy
    with every value set and ``compiled`` None, as for any RobotState.
    """


class _CompiledContact(ContactDynamics):
    """A :class:`ContactDynamics` whose arrays are a ``_core.TickResult``'s, viewed when read."""


class _CompiledTerms(TaskTerms):
    """A compiled level's :class:`TaskTerms`, its arrays viewed on first access.

    The arrays are a ``_core.TickResult``'s; a joint-space task's J and drift are
    :func:`joint_selection`'s.
    """


def _state_view(state: Any, i: int) -> Any:
    return state.compiled.array(i)


def _feet(state: Any) -> dict[str, FrameState]:
    view = state.compiled.array
    return {
        side: FrameState(view(9 + 4 * f), view(10 + 4 * f), view(11 + 4 * f), view(12 + 4 * f),
                         state.v)
        for f, side in enumerate(FEET)
    }  # fmt: skip


def _term_view(terms: Any, i: int) -> Any:
    if terms.joint_space and i < 2:
        return joint_selection(terms._nv)[i]
    return terms._result.term(terms._level, i)


_viewed(_CompiledState, (
    "mass_matrix_inv", "bias", "com_world", "com_velocity_world", "centroidal_map",
    "centroidal_map_dot_v", "centroidal_inertia", "centroidal_inertia_dot_ang",
    "torso_rotation_world",
), _state_view)  # fmt: skip
_viewed(_CompiledState, ("feet",), lambda state, i: _feet(state))
_viewed(_CompiledContact, (
    "jacobian", "drift", "inertia", "jacobian_dyn_inv", "projected_inv_mass",
    "free_acceleration", "phi", "phi_factor", "phi_factor_pinv", "whitening",
), lambda contact, i: contact._result.contact(i))  # fmt: skip
_viewed(_CompiledTerms, ("jacobian", "drift", "desired_acceleration", "actual", "desired",
                         "error"), _term_view)  # fmt: skip


def _se3_row(placement: Any) -> np.ndarray:
    """[R (row-major), p] of a ``pin.SE3``, the core's placement layout."""
    return np.concatenate((np.ravel(placement.rotation), placement.translation))
