"""The ``dart`` backend: NAO in a DART world, fully torque controlled (the paper's Sec. VI).

The world (ground, robot, ball, contacts, pushes, the truth of every physics step) is a
:class:`~naowbc.backends.dart_world.DartWorld`, shared with the ``emulated`` backend by
composition; this backend adds torque motors. It takes :class:`TorqueCommand` through
:meth:`DartBackend.step` and returns ground truth (:class:`Observation`).

Choices, and why:

- Actuation: every unlocked joint is a DART ``FORCE`` joint driven by
  ``Skeleton.setForces``, which DART does *not* clip to the URDF effort limits (checked:
  100 N·m on HeadYaw, limit 1.547 N·m, gives the full acceleration). With ``motors``
  (:class:`~naowbc.actuators.JointMotors`) each joint is a DC motor: at every physics
  step the commanded torque is bounded by the motor's envelope at the joint's speed, and
  the gearbox's friction acts on the joint. A joint whose command lies beyond the sloped
  part of the envelope (``τ_s − b ω``, speeding up in the direction it pushes) gets
  ``±τ_s`` with the slope ``b`` as DART's implicit joint damping for that step, so the
  torque is ``τ_s − b ω`` at the step's end speed: explicit, that slope is unstable on a
  light link (``b dt / I`` = 4 for a foot's ankle pitch, stable only below 2). Coulomb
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
        self._joints = [self.skeleton.getJoint(name) for name in nao.joint_names]
        self._on_slope = np.zeros(nao.na, dtype=bool)
        self._any_on_slope = False  # _on_slope.any(), asked at every physics step
        rotors = np.zeros(nao.na) if rotor_inertia is None else np.asarray(rotor_inertia, float)
        if rotors.shape != (nao.na,) or not (np.isfinite(rotors).all() and (rotors >= 0).all()):
            raise NaowbcError(f"rotor_inertia must be {nao.na} finite values >= 0 (kg·m²)")
        self._rotor_damping = rotors / self._dt  # J_a / dt, N·m·s/rad
        self._has_rotors = bool(rotors.any())
        viscous = np.zeros(nao.na) if motors is None else motors.viscous_friction_nms
        self._damping = viscous + self._rotor_damping  # the joints' implicit damping, off-slope
        for i, joint in enumerate(self._joints):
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
        sim, skeleton = self.sim, self.sim.skeleton
        pushes = sim.resolve_pushes(external_forces)
        forces = sim.state_map.torque_to_dart(tau)
        motor_torque = tau
        for _ in range(n):
            if self.motors is not None:
                motor_torque = self._motor_torque(tau)
            if self._has_rotors:  # the rotors' explicit half; their implicit half is damping
                velocities = sim.velocities[self._joint_dofs]
                forces[self._joint_dofs] = motor_torque + self._rotor_damping * velocities
            elif self.motors is not None:
                forces[self._joint_dofs] = motor_torque
            skeleton.setForces(forces)
            sim.advance(pushes)  # raises DivergenceError on a diverged state
            if self._any_on_slope:  # the slope's damping acted at the end speed
                assert self.motors is not None  # a joint is on the slope only with motors
                velocities = sim.velocities[self._joint_dofs]
                motor_torque = motor_torque - np.where(
                    self._on_slope, self.motors.back_emf_damping_nms * velocities, 0.0
                )
            sim.record_physics_step(motor_torque)
        return sim.observe(with_forces=True)

    def close(self) -> None:
        """Nothing to release: the world lives as long as this object."""

    # --- internals -----------------------------------------------------------------------

    def _motor_torque(self, tau: np.ndarray) -> np.ndarray:
        """The motors' torques for command ``tau`` at the current joint speeds.

        The motors' torques for command ``tau`` at the current joint speeds, to apply
        this step, and which joints are on the envelope's slope (their damping becomes
        ``viscous + b`` for the step; see the module docstring).
        """
        motors = self.motors
        assert motors is not None  # called only with motors (step)
        velocity = self.sim.velocities[self._joint_dofs]  # the state read after the last step
        lower, upper = motors.torque_bounds(velocity)
        if not self._any_on_slope and (tau <= upper).all() and (tau >= lower).all():
            return tau  # inside the envelope (the runner's commands are): no joint on the slope
        # The slope runs from stall at rest to −stall at twice the no-load speed, where the
        # current limit takes over (a joint driven that fast from outside: a fall).
        on_slope = (((tau > upper) & (velocity > 0.0)) | ((tau < lower) & (velocity < 0.0))) & (
            np.abs(velocity) < 2.0 * motors.no_load_speed_rad_s
        )
        stall = motors.stall_torque_nm
        torque = np.where(on_slope, np.sign(tau) * stall, np.clip(tau, lower, upper))
        for i in np.flatnonzero(on_slope != self._on_slope):
            slope = motors.back_emf_damping_nms[i] if on_slope[i] else 0.0
            self._joints[i].setDampingCoefficient(0, float(self._damping[i] + slope))
        self._on_slope = on_slope
        self._any_on_slope = bool(on_slope.any())
        return torque
