"""One physics step's motor torques, by backward Euler through the robot's predicted dynamics.

Shared by the two DART plants (``dart``: torque motors; ``emulated``: the servos' torque
law). A DC motor's torque depends on the joint's speed (its envelope, the line through
stall torque and no-load speed, :mod:`naowbc.actuators`), and on NAO's light links the
back-EMF's time constant ``J / b`` is below the 1 ms step (0.35 ms for a forearm about its
own axis, 0.5 ms for a foot): a bound evaluated at the step's start speed then overshoots
and the joint chatters from step to step (measured: a forearm between −2 and +18 rad/s,
a swing ankle between ±15 rad/s). The torque is therefore taken at the step's *end* speed,
predicted from the robot's dynamics with the ground holding the contact points that bore
load in the last step:

    (M + diag(D)) a = f + τ_e + Jᵀ λ,   J a = 0 (unilateral),   τ = τ_e − D a

(:class:`StepDynamics`, :func:`contact_constrained_acceleration`), and a joint whose
torque leaves the envelope takes the bound as its law, implicit where the bound is the
motor's line (:func:`backward_euler_torques`).

DART's own implicit joint damping cannot stand in for the line: DART computes the step's
unconstrained acceleration first and the contact impulses after, so the damping acts on a
speed the contacts then take away (measured on a stance ankle roll: 7.5 rad/s before the
impulse, −0.26 after, every step), a torque of ``b × 7.8`` N·m that no motor gives.
"""

from __future__ import annotations

import copy
from collections.abc import Callable, Sequence
from typing import TypeVar

import dartpy as dart
import numpy as np

import naowbc._core as _core
from naowbc.actuators import JointMotors
from naowbc.backends.dart_world import DartWorld

T = TypeVar("T")

# Rounds of choosing each joint's bound at the predicted end speed for the torque motors
# (dart backend): the bounds settle in two or three; more only go round a kink.
TORQUE_MOTOR_ROUNDS = 4
# A joint this close to (or past) a position limit is at its end stop: DART's limit
# constraint keeps a resting joint within ~1e-5 rad of the limit and lets a hard impact
# through by a few mrad (the controller's LIMIT_MARGIN_RAD is the same 1 mrad).
AT_STOP_RAD = 1e-3
# Re-steps a physics step may take to bring its torque inside the envelope at its real end
# speed (:func:`restep_into_envelope`): a re-step's own end speed moves a little, and a
# single re-step left 0.0007 N·m outside in a kick swung in 0.20 s and up to 0.93 N·m in
# falling emulated runs; with up to four, no run of the ninth session had any left.
ENVELOPE_RESTEPS = 4

__all__ = [
    "AT_STOP_RAD",
    "ENVELOPE_RESTEPS",
    "TORQUE_MOTOR_ROUNDS",
    "StepDynamics",
    "backward_euler_torques",
    "contact_constrained_acceleration",
    "contact_keys",
    "restep_into_envelope",
]


def contact_constrained_acceleration(
    mass: np.ndarray, force: np.ndarray, jacobian: np.ndarray
) -> np.ndarray:
    """The acceleration of ``M a = f + Jᵀ λ`` with the contact points held, ``J a = 0``.

    ``mass`` M (n, n), ``force`` f (n,), ``jacobian`` J (3 m, n) of m contact points in
    the world frame. ``λ = −(J M⁻¹ Jᵀ + ε I)⁻¹ J M⁻¹ f``, ε = 1e-10 of the Delassus
    matrix's mean diagonal (a flat foot's four corners are redundant: the regularized
    solve picks the least-norm forces), then a point the solution would pull on
    (λ_z < 0: it would lift) is let go and the rest solved again, as a unilateral contact
    does (an active set; at most m rounds).
    """
    return _core.contact_constrained_acceleration(mass, force, jacobian)  # cpp/plant.cpp


def contact_keys(contacts: Sequence[tuple[dart.dynamics.BodyNode, np.ndarray]]) -> set:
    """Contacts by body and point (to 0.1 mm): the same set of contacts, or not."""
    return {(body.getName(), *(round(x * 1e4) for x in point.tolist())) for body, point in contacts}


class StepDynamics:
    """One physics step's dynamics as a motor law's prediction sees them.

    ``mass`` M and ``force`` f (−c, friction) over the skeleton's dofs; ``joints`` the
    motor dofs; ``free`` the dofs that move (all, or the joints of a welded torso).
    The last step's joint constraint forces ``constraint_force`` (per motor joint: Coulomb
    friction and end stops, DART's joint impulses over the step) stand in for this step's,
    but at an end stop (a joint within :data:`AT_STOP_RAD` of its limit ``lower`` /
    ``upper``): a stop is a one-sided constraint, not a force. Taken as a force, the
    impulse of a hard stop (an arm swung into it) throws the link off the stop in the
    prediction, and the motors' bounds at the speeds so predicted are wrong (measured in
    the kick: when the shoulder pitch hit its stop, the elbow roll was flung to −10 rad/s
    in one step, 1.55 times its no-load speed). :meth:`holding_stops` holds a joint that
    the law drives into its stop at the stop instead (:func:`backward_euler_torques`).
    """

    def __init__(
        self,
        mass: np.ndarray,
        force: np.ndarray,
        joints: np.ndarray,
        free: np.ndarray | None,
        constraint_force: np.ndarray,
        positions: np.ndarray,
        lower: np.ndarray,
        upper: np.ndarray,
    ) -> None:
        self.mass, self.joints = mass, joints
        self.free = np.arange(force.size) if free is None else free
        self._at_lower = positions <= lower + AT_STOP_RAD
        self._at_upper = positions >= upper - AT_STOP_RAD
        self.force = force.copy()
        self.force[joints] += np.where(self._at_lower | self._at_upper, 0.0, constraint_force)

    def holding_stops(self, acc: np.ndarray) -> StepDynamics:
        """These dynamics with the joints that ``acc`` drives into their stops held there.

        ``acc`` the motor joints' acceleration predicted with these dynamics (the stops
        free); ``self`` if no joint is driven into its stop.
        """
        into = (self._at_lower & (acc < 0.0)) | (self._at_upper & (acc > 0.0))
        if not into.any():
            return self
        held = copy.copy(self)
        held.free = np.setdiff1d(self.free, self.joints[into])
        return held

    def acceleration(
        self, explicit: np.ndarray, implicit: np.ndarray, jacobian: np.ndarray
    ) -> np.ndarray:
        """The motor joints' acceleration under ``τ = explicit − implicit a``, contacts held.

        ``(M + diag(implicit)) a = f + explicit + Jᵀ λ`` (:func:`contact_constrained_acceleration`).
        """
        mass, force = self.mass.copy(), self.force.copy()
        mass[self.joints, self.joints] += implicit
        force[self.joints] += explicit
        free = self.free
        acc = np.zeros_like(force)
        acc[free] = contact_constrained_acceleration(
            mass[np.ix_(free, free)], force[free], jacobian[:, free]
        )
        return acc[self.joints]


def backward_euler_torques(
    motors: JointMotors,
    dynamics: StepDynamics,
    jacobian: np.ndarray,
    explicit: np.ndarray,
    implicit: np.ndarray,
    qd: np.ndarray,
    limit: np.ndarray,
    h: float,
    rounds: int = 1,
) -> np.ndarray:
    """The motors' backward-Euler torques ``τ = τ_e − D a`` inside their envelopes.

    The motors' backward-Euler torques ``τ = τ_e − D a`` over a step of length ``h`` from
    the joint speeds ``qd`` (``a`` the step's predicted acceleration with the contacts of
    ``jacobian`` held; ``D = 0`` for a torque command), inside the envelope
    ``[−τ_s − b ω, τ_s − b ω]`` clipped to ``±limit`` (the servos' stiffness; ``inf`` for
    none). A joint whose torque leaves the envelope takes that bound as its law, implicit
    where the bound is the motor's line, ``τ_s − b q̇ − h b a``, and the step is predicted
    again. A joint that the law drives into its end stop is held there
    (:meth:`StepDynamics.holding_stops`). The bounds are chosen at the start speed; with
    ``rounds`` > 1 they are chosen
    again at the predicted end speed, the command's torque there against the envelope
    there, until no joint changes (a joint can sit on a kink between the command and a
    bound). The torque is then clipped into the envelope at a speed between the start
    and the predicted end speed.
    """
    stall, emf = motors.stall_torque_nm, motors.back_emf_damping_nms
    acc = dynamics.acceleration(explicit, implicit, jacobian)
    held = dynamics.holding_stops(acc)
    if held is not dynamics:
        dynamics = held
        acc = dynamics.acceleration(explicit, implicit, jacobian)
    piece = np.zeros(qd.shape)  # per joint: 0 the command, +1 the upper, -1 the lower bound
    law_e, law_i = explicit, implicit
    speed = qd  # where the bounds are chosen: the start speed, then the predicted end speed
    for round_ in range(rounds):
        motor = explicit - implicit * acc
        lower, upper = motors.torque_bounds(speed)
        lower, upper = np.clip(lower, -limit, limit), np.clip(upper, -limit, limit)
        chosen = np.where(motor > upper, 1.0, np.where(motor < lower, -1.0, 0.0))
        new = (piece == 0.0) & (chosen != 0.0)  # a joint once bound stays bound: no cycles
        if new.any():
            piece = np.where(new, chosen, piece)
            for side in (1.0, -1.0):  # the upper, then the lower bound at that speed
                bound = side * stall - emf * speed
                on_line = np.abs(bound) < limit
                at_limit = np.clip(bound, -limit, limit)  # beyond the stiffness's ±limit
                on_side = new & (chosen == side)
                law_e = np.where(
                    on_side, np.where(on_line, side * stall - emf * qd, at_limit), law_e
                )
                law_i = np.where(on_side, h * emf * on_line, law_i)
            acc = dynamics.acceleration(law_e, law_i, jacobian)
        elif round_ > 0:
            break  # no joint left the envelope at the predicted end speed
        speed = qd + h * acc
    if not piece.any():
        return explicit - implicit * acc
    lower_start, upper_start = motors.torque_bounds(qd)
    lower_end, upper_end = motors.torque_bounds(qd + h * acc)
    lower = np.clip(np.minimum(lower_start, lower_end), -limit, limit)
    upper = np.clip(np.maximum(upper_start, upper_end), -limit, limit)
    return np.clip(law_e - law_i * acc, lower, upper)


def restep_into_envelope(
    motors: JointMotors,
    world: DartWorld,
    saved: tuple[np.ndarray, ...],
    torque: np.ndarray,
    dofs: np.ndarray,
    start: np.ndarray,
    limit: np.ndarray,
    advance: Callable[[np.ndarray], T],
) -> tuple[np.ndarray, T | None]:
    """The torque of the step just taken, re-stepped until it lies inside the envelope.

    The step from the state ``saved`` (the motors' skeleton dofs ``dofs`` at the speeds
    ``start``) was just taken with ``torque``. Where the step's real end speed (DART's
    contact and friction solve) leaves it outside the envelope (clipped to ``±limit``) at
    every speed of the step, the motor could not have given it: the step is undone and
    taken again by ``advance`` with the torque clipped there, and again while that step's
    end speed leaves it outside, at most :data:`ENVELOPE_RESTEPS` times. Returns the torque
    and the last re-step's ``advance`` result (None if the first step stood).
    """
    result: T | None = None
    for _ in range(ENVELOPE_RESTEPS):
        lower, upper = motors.torque_bounds_over_step(start, world.velocities[dofs])
        inside = np.clip(torque, np.clip(lower, -limit, limit), np.clip(upper, -limit, limit))
        if (inside == torque).all():
            break
        world.undo_step(saved)
        torque = inside
        result = advance(torque)
    return torque, result
