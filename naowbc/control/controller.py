"""One WBOSC control tick: model quantities → contact model → task terms → torque.

The controller is a pure function of model, state, contact set and task targets (typed,
:mod:`naowbc.control.references`); its only state is a Pinocchio workspace (``pin.Data``),
reused across ticks to avoid allocation.

Two cores compute the tick, with the same torques to round-off
(tests/test_compiled_core.py): ``python``, the modules of this package (the reference,
whose docstrings state the equations), and ``compiled`` (:mod:`naowbc.control.compiled`,
the default), the same arithmetic in C++. On the compiled core a task without a compiled
counterpart (a task written in Python) is evaluated in Python on the compiled state and
enters the compiled recursion at its priority. ``core=`` or ``$NAOWBC_CORE`` chooses.

Held joints: each tick starts from an empty held set (the torque stays a function of this
tick's state and targets, not of the previous ticks'), and every growth of the set updates
the contact model (:func:`~naowbc.control.contact.hold_joints`) instead of rebuilding it.
"""

from __future__ import annotations

from collections.abc import Collection, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from naowbc.control.compiled import (
    Cached,
    CompiledCore,
    CompiledStack,
    PendingTerms,
    resolve_core,
)
from naowbc.control.contact import ContactDynamics, contact_dynamics, hold_joints
from naowbc.control.references import References, Targets
from naowbc.control.robot_state import RobotState, compute_robot_state
from naowbc.control.tasks import Task, TaskTerms
from naowbc.control.wbosc import WboscSolution, wbosc_torque
from naowbc.model import NaoModel


@dataclass(frozen=True, eq=False)
class ControlTick:
    """Everything one tick computed (for logging, metrics and tests)."""

    torque: np.ndarray
    state: RobotState
    contact: ContactDynamics
    terms: tuple[TaskTerms, ...]
    solution: WboscSolution


# A joint this close to a position limit is at it: about one 12-bit encoder count
# (2π/4096 = 1.5 mrad), closer than the robot can tell. The virtual model clips to the
# limit exactly; DART's limit constraint keeps a joint within ~1e-5 rad of it.
LIMIT_MARGIN_RAD = 1e-3


class WboscController:
    """The prioritized task stack ``tasks`` (highest first) on ``nao``.

    ``include_bias=False`` drops gravity and Coriolis terms (paper Sec. VII-C).
    ``hold_limits``: a joint at a position limit that the solution would accelerate through
    it is held there as a constraint and the tasks are solved again without it
    (:mod:`naowbc.control.contact`); otherwise limits are left to the robot.
    ``speed_limits`` (na,) rad/s: the same for speed, with ``hold_limits``: a joint at its
    speed limit that the solution would speed up further is held at zero acceleration
    (its motor has little torque left there: the DC motor's envelope, :mod:`naowbc.actuators`,
    falls to zero at the no-load speed). None: no speed limits.
    ``core``: ``compiled`` or ``python`` (see the module docstring); None:
    :func:`~naowbc.control.compiled.default_core` (``$NAOWBC_CORE``, else compiled).
    """

    def __init__(
        self,
        nao: NaoModel,
        tasks: Sequence[Task],
        include_bias: bool = True,
        hold_limits: bool = True,
        speed_limits: np.ndarray | None = None,
        core: str | None = None,
    ) -> None:
        names = [t.name for t in tasks]
        if len(set(names)) != len(names):
            raise ValueError(f"task names must be unique, got {names}")
        self.nao = nao
        self.tasks = tuple(tasks)
        self.include_bias = include_bias
        self.hold_limits = hold_limits
        self._data = nao.create_data()
        lower, upper = nao.position_limits
        self._lower, self._upper = lower + LIMIT_MARGIN_RAD, upper - LIMIT_MARGIN_RAD
        self._speed_limits = (
            np.full(nao.na, np.inf) if speed_limits is None else np.asarray(speed_limits, float)
        )
        self.core = resolve_core(core)
        self._stack = (
            CompiledStack(CompiledCore.of(nao), self.tasks, include_bias, hold_limits,
                          self._lower, self._upper, self._speed_limits)
            if self.core == "compiled"
            else None
        )  # fmt: skip
        self._order = tuple(range(len(self.tasks)))  # the levels when all tasks are active

    def tick(
        self,
        q: np.ndarray,
        v: np.ndarray,
        feet: tuple[str, ...],
        targets: Targets,
        active: Collection[str] | None = None,
        state: RobotState | None = None,
    ) -> ControlTick:
        """Torque for state ``(q, v)`` with ``feet`` in contact.

        Torque for state ``(q, v)`` with ``feet`` in contact; each task tracks its own
        target in ``targets``.

        ``active``: the names of the tasks to use (default all), in their priority order.
        ``state``: reuse rigid-body quantities already computed at ``(q, v)`` (e.g. for a
        second contact set during a contact switch); one the compiled core did not compute
        (the Python core's, or a changed copy) is used as it is, by the Python core.
        """
        stack = self._stack
        if stack is not None and (state is None or state.compiled is not None):
            order = self._order if active is None else self._active_order(active)
            tasks = self.tasks
            torque, state, contact, pending = stack.tick(
                q, v, state, feet, order, [tasks[i].target(targets, feet) for i in order]
            )
            return _compiled_tick(torque, state, contact, stack, pending)
        if state is None:
            state = compute_robot_state(self.nao, self._data, q, v, self.include_bias)
        terms = self.task_terms(state, feet, targets, active)
        contact = contact_dynamics(state, feet)
        while True:  # the held set only grows, so at most na + 1 solves (1 away from limits)
            solution = wbosc_torque(contact, terms)
            if not self.hold_limits:
                break
            driven = self._driven_into_limits(q, v, contact.acceleration(solution.torque))
            new = tuple(int(i) for i in driven if i not in contact.held_joints)
            if not new:
                break
            contact = hold_joints(state, contact, new)  # an update, not a rebuild
        return ControlTick(solution.torque, state, contact, terms, solution)

    def task_terms(
        self,
        state: RobotState,
        feet: tuple[str, ...],
        targets: Targets,
        active: Collection[str] | None = None,
    ) -> tuple[TaskTerms, ...]:
        """The task terms at ``state``, in priority order.

        The terms of the tasks named in ``active`` (default all), in priority order, at
        ``state`` with ``feet`` in contact, each on its own target in ``targets``.
        """
        return tuple(
            task.evaluate(state, task.target(targets, feet)) for task in self._active(active)
        )

    def _active(self, active: Collection[str] | None) -> Sequence[Task]:
        """The tasks named in ``active`` (default all), in priority order."""
        return self.tasks if active is None else [t for t in self.tasks if t.name in active]

    def _active_order(self, active: Collection[str]) -> tuple[int, ...]:
        """The indices of the tasks named in ``active``, in priority order."""
        return tuple(i for i, t in enumerate(self.tasks) if t.name in active)

    def _driven_into_limits(self, q: np.ndarray, v: np.ndarray, v_dot: np.ndarray) -> np.ndarray:
        """Joints at a position or speed limit whose acceleration points through it."""
        joints, rates, acc = q[7:], v[6:], v_dot[6:]
        at_speed_limit = np.abs(rates) >= self._speed_limits
        return np.flatnonzero(
            ((joints <= self._lower) & (acc < 0.0))
            | ((joints >= self._upper) & (acc > 0.0))
            | (at_speed_limit & (acc * rates > 0.0))
        )

    def tick_blended(
        self,
        q: np.ndarray,
        v: np.ndarray,
        refs: References,
    ) -> tuple[ControlTick, np.ndarray]:
        """The tick for ``refs`` and the torque to apply.

        During a contact switch, ``refs.blend = (old, α)`` gives ``(1 − α) τ(old) + α τ(refs)``,
        both from the same rigid-body quantities, so the torque is continuous across the change of
        contact set.
        """
        tick = self.tick(q, v, refs.feet, refs.targets, refs.active)
        if refs.blend is None:
            return tick, tick.torque
        old, alpha = refs.blend
        before = self.tick(q, v, old.feet, old.targets, old.active, state=tick.state)
        return tick, (1.0 - alpha) * before.torque + alpha * tick.torque


class _CompiledTick(ControlTick):
    """A compiled tick's :class:`ControlTick`: its terms and solution made on first access.

    Their arrays are the compiled result's views either way; only the Python objects that
    wrap them (one TaskTerms per level, the WboscSolution) wait until asked for.
    """


def _compiled_terms(tick: Any, _: int) -> tuple[TaskTerms, ...]:
    stack, pending = tick._pending
    return stack.terms(pending)


def _compiled_solution(tick: Any, _: int) -> WboscSolution:
    solution = object.__new__(WboscSolution)  # frozen: filled directly, as the tick is
    fields = solution.__dict__
    fields["torque"] = tick.torque
    fields["contact"] = tick.contact
    fields["tasks"] = tick.terms
    return solution


for _name, _make in (("terms", _compiled_terms), ("solution", _compiled_solution)):
    _prop = Cached(_make)
    _prop.__set_name__(_CompiledTick, _name)
    setattr(_CompiledTick, _name, _prop)


def _compiled_tick(
    torque: np.ndarray,
    state: RobotState,
    contact: ContactDynamics,
    stack: CompiledStack,
    pending: PendingTerms,
) -> ControlTick:
    """The :class:`_CompiledTick` of a compiled tick, filled directly.

    As :mod:`naowbc.control.compiled` fills its results: a frozen dataclass's ``__init__``
    sets each field by ``object.__setattr__``.
    """
    tick = object.__new__(_CompiledTick)
    fields = tick.__dict__
    fields["torque"] = torque
    fields["state"] = state
    fields["contact"] = contact
    fields["_pending"] = (stack, pending)
    return tick


def speed_hold_torque(
    tick: ControlTick, joint_speeds_rad_s: np.ndarray, speed_limits_rad_s: np.ndarray
) -> np.ndarray:
    """The torques that keep the joints ``tick`` holds at their speed limits there.

    The WBOSC solves the tasks with a held joint as the constraint row ``e_iᵀ v̇ = 0`` of
    ``J_c`` and gives it no torque (Φ is zero there, :mod:`naowbc.control.contact`): the
    constraint's force is left to whatever holds the joint. At a position limit that is
    the end stop; at a speed limit, on a torque-controlled robot, only the motor can. A
    held joint's row of the constraint forces
    (:meth:`~naowbc.control.contact.ContactDynamics.constraint_forces`) is the torque about
    its axis that holds it: added to ``tick.torque``, the robot without that constraint
    accelerates exactly as the held solution says. Returns (na,) N·m, zero but on the
    joints held at a speed limit (a joint held at a position limit is left to its end stop).
    """
    contact = tick.contact
    hold = np.zeros(joint_speeds_rad_s.shape)
    if not contact.held_joints:
        return hold
    forces = contact.constraint_forces(tick.torque, tick.state.bias)
    held = np.asarray(contact.held_joints)
    at_speed = np.abs(joint_speeds_rad_s[held]) >= speed_limits_rad_s[held]
    hold[held[at_speed]] = forces[6 * len(contact.feet) :][at_speed]
    return hold
