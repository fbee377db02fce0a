"""The ``dart`` backend: NAO in a DART world, fully torque controlled (the paper's Sec. VI).

The world (ground, robot, ball, contacts, pushes, the truth of every physics step) is a
:class:`~naowbc.backends.dart_world.DartWorld`, shared with the ``emulated`` backend by
composition; this backend adds torque motors. It takes :class:`TorqueCommand` through
:meth:`DartBackend.step` and returns ground truth (:class:`Observation`).

Choices, and why:

- Actuation: every unlocked joint is a DART ``FORCE`` joint driven by
  ``Skeleton.setForces``, which DART does *not* clip to the URDF effort limits (checked:
  100 N·m on HeadYaw, limit 1.547 N·m, gives the full acceleration). With ``motors``
  (:class:`~naowbc.actuators.JointMotors`) each joint is a DC motor whose torque lies in
  its envelope at the joint's speed, by backward Euler: a command inside the envelope at
  the step's start and end speeds is applied as it is; where the envelope binds, each
  motor gives the envelope's bound at the end speed that the robot's dynamics predict
  with the loaded ground contacts held and the joints that it drives into their end
  stops held there (:mod:`naowbc.backends.motor_step`), re-stepped with the torque
  clipped where DART's real end speed still leaves it outside. Evaluated
  at the start speed, the bound overshoots on NAO's light links, whose back-EMF time
  constant ``J / b`` is below the step (a forearm about its own axis: 0.35 ms), and
  the joint chatters from step to step (the kick's elbow yaw went from −2 to +18 rad/s
  and back). DART's implicit joint damping cannot carry the bound's slope on a loaded
  leg: it acts before the contact impulses, on a speed they then take away. Coulomb
  friction is DART's joint friction constraint (it holds a joint still below ``τ_c``,
  solved with the contacts); viscous friction is implicit joint damping. Without
  ``motors`` the torque is applied as given.
- Locked joints (a reduced controller model) use DART's ``LOCKED`` actuator at their locked
  angle: a velocity constraint in the LCP, so they hold exactly under any load (see
  ``tests/test_dart_backend.py``).
- Joint position limits are enforced by DART's joint-limit constraint. DART would also
  enforce the URDF *velocity* limits with the same constraint, an unmodelled brake acting
  on a torque-controlled robot; those are set to infinity (speed limits of real servos
  belong to the ``emulated`` backend).
- Friction: DART combines two shapes' coefficients with ``min(μ_a, μ_b)`` (and
  restitution with the product, 0 here: inelastic contacts). Ground, every robot collision
  shape and the ball get ``ground_friction``, so every pair has exactly that coefficient.
- Collision detector: ``"bullet"`` by default. Every detector in dartpy 6.20 (FCL, DART,
  Bullet, ODE) gives the four corner contacts of a flat box sole and rests a box or sphere
  at the right height; FCL and DART's own detector let a cylinder lying on the ground sink
  by 2.7 mm (FCL also 1 mm standing upright), Bullet and ODE do not, and Bullet was as fast
  as any for NAO standing (about 0.1 ms a step; measured in the tests' timing printout).
- Deactivation ("sleeping" of slow bodies, on by default in DART 6.20) is turned off: a
  torque-controlled robot standing still must keep responding to its torques.
- Self-collision stays off (DART's default for a skeleton): neighbouring NAO shapes overlap
  at the joints.
"""

from __future__ import annotations

from collections.abc import Sequence

import dartpy as dart
import numpy as np

from naowbc.actuators import JointMotors
from naowbc.backends.base import (
    Backend,
    BackendInfo,
    Command,
    ExternalForce,
    Observation,
    TorqueCommand,
)
from naowbc.backends.dart_world import (
    COLLISION_DETECTORS,
    MAX_SPEED,
    DartWorld,
    OnDartWorld,
    damping_rate,
)
from naowbc.backends.motor_step import (
    TORQUE_MOTOR_ROUNDS,
    StepDynamics,
    backward_euler_torques,
    restep_into_envelope,
)
from naowbc.errors import DivergenceError, NaowbcError
from naowbc.model import NaoModel

__all__ = ["COLLISION_DETECTORS", "MAX_SPEED", "DartBackend", "damping_rate"]


class DartBackend(OnDartWorld, Backend):
    """NAO in DART, torque controlled, with ground contact, pushes and an optional ball.

    Args:
        nao: the controller's model (possibly reduced); ``q, v, tau`` follow it.
        physics_dt, ground_friction, ball, collision_detector, ball_damping: the world's
            (:class:`~naowbc.backends.dart_world.DartWorld`).
        motors: the joints' motors and gearboxes (``nao.joint_names`` order), or None for
            torques applied exactly as given.
        rotor_inertia: (na,) kg·m², each joint's motor rotor as seen through its gearbox
            (``J_a``), or None. DART has no armature, so a rotor is the joint's implicit
            damping ``J_a / dt`` with the force ``J_a q̇ / dt`` at the step's start speed
            beside it: together ``−J_a q̈``, the rotor's reaction, exact without contacts
            (``tests/test_dart_backend.py``). DART computes contact and end-stop impulses
            without that damping, so under an impulse the rotor does not resist.
    """

    def __init__(
        self,
        nao: NaoModel,
        physics_dt: float = 0.001,
        ground_friction: float = 0.7,
        ball: tuple[float, float, Sequence[float]] | None = None,
        collision_detector: str = "bullet",
        ball_damping: tuple[float, float] = (0.0, 0.0),
        motors: JointMotors | None = None,
        rotor_inertia: np.ndarray | None = None,
    ) -> None:
        self.nao = nao
        self.sim = DartWorld(
            nao, physics_dt, ground_friction, ball, collision_detector, ball_damping
        )
        self._dt = self.sim.dt
        self.motors = motors
        self._joint_dofs = self.sim.joint_dofs
        self._tau_shape = (nao.na,)  # checked at every step; nao.na asks Pinocchio
        self._no_law_damping = np.zeros(nao.na)  # a torque command's law: no implicit term
        self._no_current_limit = np.full(nao.na, np.inf)  # the envelope alone bounds a motor
        self._forces = np.zeros(self.skeleton.getNumDofs())
        joints = [self.skeleton.getJoint(name) for name in nao.joint_names]
        self._lower_stop = np.array([j.getPositionLowerLimit(0) for j in joints])  # end stops
        self._upper_stop = np.array([j.getPositionUpperLimit(0) for j in joints])
        rotors = np.zeros(nao.na) if rotor_inertia is None else np.asarray(rotor_inertia, float)
        if rotors.shape != (nao.na,) or not (np.isfinite(rotors).all() and (rotors >= 0).all()):
            raise NaowbcError(f"rotor_inertia must be {nao.na} finite values >= 0 (kg·m²)")
        self._rotor_damping = rotors / self._dt  # J_a / dt, N·m·s/rad
        self._has_rotors = bool(rotors.any())
        self._viscous = np.zeros(nao.na) if motors is None else motors.viscous_friction_nms
        self._damping = self._viscous + self._rotor_damping  # the joints' implicit damping
        for i, joint in enumerate(joints):
            if motors is not None:
                joint.setCoulombFriction(0, float(motors.coulomb_friction_nm[i]))
            if motors is not None or self._has_rotors:
                joint.setDampingCoefficient(0, float(self._damping[i]))

    # --- Backend interface ---------------------------------------------------------------

    @property
    def info(self) -> BackendInfo:
        """Torque actuation, any multiple of the physics step, the true state observed."""
        return BackendInfo(
            actuation="torque",
            control_period_s=None,
            physics_dt_s=self._dt,
            has_yaw_gyro=True,
            has_ground_truth=True,
        )

    def reset(self, q: np.ndarray, v: np.ndarray) -> Observation:
        """See :meth:`Backend.reset`."""
        return self.sim.reset(q, v)

    def step(
        self,
        command: Command,
        duration_s: float,
        external_forces: Sequence[ExternalForce] = (),
    ) -> Observation:
        """Advance the simulation by ``duration_s`` with ``command.torques`` held.

        See :meth:`Backend.step`: ``command.torques`` (na,) held for ``duration_s``. Runs
        ``duration_s / physics_dt`` DART steps with the same torques and pushes; the
        observed contacts, wrenches and CoP are those of the last physics step (after a
        reset: contact flags from geometry, zero wrenches), the fall quantities those of
        every step (:class:`PhysicsSteps`).
        """
        if not isinstance(command, TorqueCommand):
            raise NaowbcError(
                f"the dart backend is torque controlled: it takes a TorqueCommand, got "
                f"{type(command).__name__}"
            )
        tau = np.asarray(command.torques, dtype=float)
        if tau.shape != self._tau_shape:
            raise NaowbcError(f"tau must have shape {self._tau_shape}, got {tau.shape}")
        if not np.isfinite(tau).all():
            bad = [self.nao.joint_names[i] for i in np.flatnonzero(~np.isfinite(tau))]
            raise DivergenceError(
                f"non-finite joint torque at t = {self.time_s:.4f} s on {', '.join(bad)}"
            )
        n = round(duration_s / self._dt)
        if n < 1 or abs(n * self._dt - duration_s) > 1e-9:
            raise NaowbcError(
                f"step duration {duration_s!r} s must be a positive multiple of "
                f"physics_dt = {self._dt} s"
            )
        sim = self.sim
        pushes = sim.resolve_pushes(external_forces)
        for _ in range(n):
            if self.motors is None:
                self._advance(tau, pushes)
                sim.record_physics_step(tau)
            else:
                sim.record_physics_step(self._motor_step(tau, pushes))
        return sim.observe(with_forces=True)

    def close(self) -> None:
        """Nothing to release: the world lives as long as this object."""

    # --- internals -----------------------------------------------------------------------

    def _advance(self, joint_torque: np.ndarray, pushes: Sequence) -> None:
        """One physics step with ``joint_torque`` (na,) on the joints (and the rotors' part)."""
        forces = self._forces
        forces[self._joint_dofs] = joint_torque
        if self._has_rotors:  # the rotors' explicit half; their implicit half is damping
            forces[self._joint_dofs] += self._rotor_damping * self.sim.velocities[self._joint_dofs]
        self.sim.skeleton.setForces(forces)
        self.sim.advance(pushes)  # raises DivergenceError on a diverged state

    def _motor_step(self, tau: np.ndarray, pushes: Sequence) -> np.ndarray:
        """One physics step of the motors under command ``tau``; their torques over it.

        A command inside the envelope at the step's start and end speeds is the torque. A
        command the envelope binds gets the motors' backward-Euler torques, taken at the
        end speed the robot's dynamics predict with the loaded ground contacts held
        (:func:`~naowbc.backends.motor_step.backward_euler_torques`); where the step's real
        end speed (DART's contact solve) leaves such a torque outside the envelope at every
        speed of the step, the step is taken again with it clipped there.
        """
        motors, sim, idx = self.motors, self.sim, self._joint_dofs
        assert motors is not None  # called only with motors (step)
        start = sim.velocities[idx]
        saved = sim.save()
        lower, upper = motors.torque_bounds(start)
        if (tau <= upper).all() and (tau >= lower).all():
            self._advance(tau, pushes)
            lower, upper = motors.torque_bounds(sim.velocities[idx])
            if (tau <= upper).all() and (tau >= lower).all():
                return tau  # inside the envelope all through the step: the command, exactly
            sim.undo_step(saved)  # its contact solve still tells which contacts bear load
        jacobian = sim.contact_jacobian(sim.loaded_ground_contacts())
        motor = backward_euler_torques(
            motors,
            self._step_dynamics(start),
            jacobian,
            tau,
            self._no_law_damping,
            start,
            self._no_current_limit,
            self._dt,
            TORQUE_MOTOR_ROUNDS,
        )
        self._advance(motor, pushes)
        motor, _ = restep_into_envelope(
            motors, sim, saved, motor, idx, start, self._no_current_limit,
            lambda torque: self._advance(torque, pushes),
        )  # fmt: skip
        return motor

    def _step_dynamics(self, qd: np.ndarray) -> StepDynamics:
        """This step's dynamics at the joint speeds ``qd``, the joints' damping implicit.

        DART integrates each joint's damping ``d`` (viscous friction, and the rotor's
        ``J_a / dt``) at the end speed, ``−d (q̇ + dt a)``; the rotor's explicit half
        ``+J_a q̇ / dt`` cancels its ``−J_a q̇ / dt``. The last step's joint constraint
        forces stand in for this step's, but at an end stop
        (:class:`~naowbc.backends.motor_step.StepDynamics`).
        """
        skeleton, idx, dt = self.sim.skeleton, self._joint_dofs, self._dt
        mass = np.array(skeleton.getMassMatrix())
        force = -np.asarray(skeleton.getCoriolisAndGravityForces())
        mass[idx, idx] += dt * self._damping
        force[idx] -= self._viscous * qd
        locked = dart.dynamics.ActuatorType.LOCKED  # held by DART's velocity constraint
        moving = np.array([
            joint.getIndexInSkeleton(i)
            for joint in skeleton.getJoints()
            if joint.getActuatorType() != locked
            for i in range(joint.getNumDofs())
        ], dtype=int)  # fmt: skip
        return StepDynamics(
            mass, force, idx, moving,
            np.asarray(skeleton.getJointConstraintImpulses())[idx] / dt,
            self.sim.positions[idx], self._lower_stop, self._upper_stop,
        )  # fmt: skip
