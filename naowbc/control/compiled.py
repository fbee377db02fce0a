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

A controller packs its stack once (:class:`CompiledStack`, ``_core.Stack``: the tasks'
kinds and gains); a tick of compiled tasks only is then one call of the core, which
computes the state, reads the targets' fields, and returns the torque and one object
owning every array, which the results here view read-only on first access.
"""

from __future__ import annotations

import enum
import os
import weakref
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


def resolve_core(core: str | None) -> str:
    """``core`` (``compiled`` or ``python``) checked, or :func:`default_core` for None."""
    core = default_core() if core is None else core
    if core not in CORES:
        raise ValueError(f"core {core!r}: allowed are {', '.join(CORES)}")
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
# A tick's task terms before they are made (CompiledStack.terms): the tick's _core.TickResult,
# its levels (task indices, highest first) and, when it had Python tasks, the levels' targets
# with those tasks' TaskTerms in place (None: every level compiled).
PendingTerms = tuple[Any, Sequence[int], list[Any] | None]
COMPILED_TASKS = (ComHeightTask, CapturePointTask, CamTask, FootPoseTask, PostureTask)


def _packed(task: Task, na: int) -> tuple[int, np.ndarray]:
    """The core's kind and parameters of ``task`` (layouts in cpp/core.cpp ``evaluate``).

    Packed once per controller: the task's own entries (gains, foot, axes) are set, its
    target's are zero here and written by the core each tick (``read_target`` in
    cpp/core.cpp, from the target's fields). EXTERNAL for a task without a compiled
    counterpart; exact types only, since a subclass may evaluate differently.
    """
    if type(task) not in COMPILED_TASKS:
        return TaskKind.EXTERNAL, np.zeros(0)
    if isinstance(task, ComHeightTask):  # [kp, kd, height, velocity, acceleration]
        return TaskKind.COM_HEIGHT, np.array([task.kp, task.kd, 0.0, 0.0, 0.0])
    if isinstance(task, CapturePointTask):  # [k, g, x, y, ground height]
        return TaskKind.CAPTURE_POINT, np.array([task.k, task.gravity_mps2, 0.0, 0.0, 0.0])
    if isinstance(task, CamTask):  # [kd]
        return TaskKind.CAM, np.array([task.kd])
    if isinstance(task, FootPoseTask):  # [foot, kp, kd, yaw, roll, p (3), R (9), v (6), a (6)]
        head = [float(FEET.index(task.foot)), task.kp, task.kd, float(task.yaw), float(task.roll)]
        return TaskKind.FOOT_POSE, np.concatenate((head, np.zeros(24)))
    assert isinstance(task, PostureTask)  # [kp, kd, has velocities, positions, velocities]
    return TaskKind.POSTURE, np.concatenate(([task.kp, task.kd, 0.0], np.zeros(2 * na)))


class CompiledCore:
    """The compiled core on ``nao``'s model.

    :meth:`of` gives every user of one model (a controller, its virtual robot, its loop's
    encoder kinematics) the same instance: each call computes from its arguments alone
    (the core's Pinocchio workspace keeps nothing between calls), so sharing is safe and
    the model is converted once.
    """

    _shared: weakref.WeakKeyDictionary[NaoModel, CompiledCore] = weakref.WeakKeyDictionary()

    @classmethod
    def of(cls, nao: NaoModel) -> CompiledCore:
        """The one compiled core on ``nao``'s model, made on first use."""
        core = cls._shared.get(nao)
        if core is None:
            core = cls._shared[nao] = cls(nao)
        return core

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
        return _compiled_state(self.nao, q, v, self._core.robot_state(q, v, include_bias))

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


class CompiledStack:
    """A controller's task stack on the core, packed once (``_core.Stack``).

    The tasks' kinds and gains go to the core here; a tick passes the targets themselves,
    whose fields the core reads. ``include_bias``, ``hold`` and the limits are
    ``WboscController``'s (joint-limit margins applied).
    """

    def __init__(
        self,
        core: CompiledCore,
        tasks: Sequence[Task],
        include_bias: bool,
        hold: bool,
        lower: np.ndarray,
        upper: np.ndarray,
        speed_limits: np.ndarray,
    ) -> None:
        nao = core.nao
        packed = [_packed(task, nao.na) for task in tasks]
        self.core = core
        self.tasks = tuple(tasks)
        self.include_bias = include_bias
        self._external = frozenset(k for k, (kind, _) in enumerate(packed)
                                   if kind == TaskKind.EXTERNAL)  # fmt: skip
        # one _CompiledTerms subclass per task, whose class attributes are the TaskTerms
        # fields that are the task's, not the tick's: a tick sets only its own two
        self._terms = [
            type(_CompiledTerms.__name__, (_CompiledTerms,), {
                "name": task.name, "joint_space": kind == TaskKind.POSTURE, "_nv": nao.nv,
                "__module__": __name__, "__qualname__": _CompiledTerms.__qualname__,
            })
            for task, (kind, _) in zip(tasks, packed, strict=True)
        ]  # fmt: skip
        self._feet: dict[tuple[str, ...], list[int]] = {}
        self._stack = _core.Stack(
            core._core, [int(kind) for kind, _ in packed], [p for _, p in packed],
            include_bias, hold, lower, upper, speed_limits,
        )  # fmt: skip

    def tick(
        self,
        q: np.ndarray,
        v: np.ndarray,
        state: RobotState | None,
        feet: tuple[str, ...],
        order: Sequence[int],
        targets: Sequence[Any],
    ) -> tuple[np.ndarray, RobotState, ContactDynamics, PendingTerms]:
        """One tick's torque, state, contact model and task terms (``WboscController.tick``).

        The terms come as :data:`PendingTerms`, made into TaskTerms by :meth:`terms` when
        asked for (a tick's caller may not read them). ``order``: the levels (indices into
        the stack's tasks), highest first; ``targets[k]`` is level ``order[k]``'s. With
        every level compiled and no ``state`` given, the whole tick is one call of the core;
        a Python task is evaluated on the core's state first.
        ``state``, when given, must come from :meth:`CompiledCore.robot_state` or an earlier
        tick. The arrays are the core's, viewed read-only on first access
        (:class:`_CompiledState`, :class:`_CompiledContact`, :class:`_CompiledTerms`).
        """
        try:
            feet_index = self._feet[feet]
        except (KeyError, TypeError):  # a contact set not seen yet, or given as a list
            feet = tuple(feet)
            feet_index = self._feet.setdefault(feet, [FEET.index(f) for f in feet])
        external = self._external
        levels: list[Any] | None = None  # the levels' targets, Python tasks' terms in place
        if state is None and (not external or external.isdisjoint(order)):
            torque, held, compiled, result = self._stack.tick(q, v, feet_index, order, targets)
            state = _compiled_state(self.core.nao, q, v, compiled)
        else:
            if state is None:
                state = self.core.robot_state(q, v, self.include_bias)
            levels = list(targets)
            for k, i in enumerate(order):
                if i in external:  # a Python task: its terms, evaluated on the core's state
                    levels[k] = self.tasks[i].evaluate(state, targets[k])
            torque, held, _, result = self._stack.tick_on(state.compiled, feet_index, order, levels)
        contact = object.__new__(_CompiledContact)
        fields = contact.__dict__
        fields["feet"] = feet
        fields["held_joints"] = held
        fields["_result"] = result
        return torque, state, contact, (result, order, levels)

    def terms(self, pending: PendingTerms) -> tuple[TaskTerms, ...]:
        """A tick's task terms from its :data:`PendingTerms` (the last item of :meth:`tick`).

        The compiled levels' :class:`_CompiledTerms`, which view the tick's result, and the
        Python levels' own terms, in the tick's priority order.
        """
        result, order, levels = pending
        external = self._external
        classes = self._terms
        terms: list[TaskTerms] = []
        for k, i in enumerate(order):
            if levels is not None and i in external:
                terms.append(levels[k])
                continue
            out: TaskTerms = object.__new__(classes[i])
            fields = out.__dict__
            fields["_result"] = result
            fields["_level"] = k
            terms.append(out)
        return tuple(terms)


def _compiled_state(nao: NaoModel, q: np.ndarray, v: np.ndarray, compiled: Any) -> RobotState:
    """The :class:`_CompiledState` of the core's ``compiled`` (a ``_core.State``) at (q, v)."""
    state = object.__new__(_CompiledState)
    fields = state.__dict__  # frozen: filled directly, as dataclasses.replace would
    fields["nao"] = nao
    fields["q"] = q
    fields["v"] = v
    fields["mass_kg"] = nao.total_mass_kg
    fields["compiled"] = compiled
    return state


class Cached:
    """A cached property: ``make(obj, i)`` on first access, stored in ``obj.__dict__``.

    As ``functools.cached_property`` (a non-data descriptor, so the stored value is then a
    plain attribute), without its lock (Python < 3.12), which costs as much as the view.
    """

    def __init__(self, make: Any, i: int = 0) -> None:
        self.make = make
        self.i = i
        self.name = ""

    def __set_name__(self, owner: type, name: str) -> None:
        self.name = name

    def __get__(self, obj: Any, owner: type | None = None) -> Any:
        if obj is None:
            return self
        value = obj.__dict__[self.name] = self.make(obj, self.i)
        return value


def _viewed(cls: type, names: Sequence[str], view: Any) -> None:
    """Give ``cls`` one cached property per name: ``view(self, i)`` for the i-th name.

    A frozen dataclass's fields live in the instance ``__dict__``; these properties fill it
    on first access, so a value, once read, is a plain attribute as on the parent class.
    """
    for i, name in enumerate(names):
        prop = Cached(view, i)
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
