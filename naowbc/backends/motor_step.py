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

from collections.abc import Sequence

import dartpy as dart
import numpy as np

import naowbc._core as _core
from naowbc.actuators import JointMotors

# Rounds of choosing each joint's bound at the predicted end speed for the torque motors
# (dart backend): the bounds settle in two or three; more only go round a kink.
TORQUE_MOTOR_ROUNDS = 4

__all__ = [
    "TORQUE_MOTOR_ROUNDS",
    "StepDynamics",
    "backward_euler_torques",
    "contact_constrained_acceleration",
    "contact_keys",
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

    ``mass`` M and ``force`` f (−c, friction, the last step's joint constraint forces)
    over the skeleton's dofs; ``joints`` the motor dofs; ``free`` the dofs that move (all,
    or the joints of a welded torso).
    """

    def __init__(
        self, mass: np.ndarray, force: np.ndarray, joints: np.ndarray, free: np.ndarray | None
    ) -> None:
        self.mass, self.force, self.joints = mass, force, joints
        self.free = np.arange(force.size) if free is None else free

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
    again. The bounds are chosen at the start speed; with ``rounds`` > 1 they are chosen
    again at the predicted end speed, the command's torque there against the envelope
    there, until no joint changes (a joint can sit on a kink between the command and a
    bound). The torque is then clipped into the envelope at a speed between the start
    and the predicted end speed.
    """
    stall, emf = motors.stall_torque_nm, motors.back_emf_damping_nms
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
