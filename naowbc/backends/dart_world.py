"""The DART world both simulated backends share.

The DART world both simulated backends share (docs/design.md §6), by composition: the
``dart`` backend drives its robot with torque motors, the ``emulated`` one with position
servos; the world is the same.

World: gravity (0, 0, -9.81), a static ground box whose top face is z = 0, the NAO skeleton
from :func:`~naowbc.backends.dart_state.load_dart_skeleton`, optionally a ball. It resets the
state, applies pushes, steps, records the truth of every physics step
(:class:`~naowbc.backends.base.PhysicsSteps`) and observes contacts, foot wrenches and the
CoP. Why each choice (friction pairs, collision detector, deactivation off, no
self-collision, no velocity limits): :mod:`naowbc.backends.dart`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import dartpy as dart
import numpy as np
import pinocchio as pin

from naowbc.backends.base import FOOT_SIDES, ExternalForce, Observation, PhysicsSteps
from naowbc.backends.dart_state import DartStateMap, load_dart_skeleton
from naowbc.errors import DivergenceError, ModelError, NaowbcError
from naowbc.model import FOOT_BODIES, FOOT_FRAMES, GRAVITY_MPS2, NaoModel

__all__ = ["COLLISION_DETECTORS", "MAX_SPEED", "DartWorld", "damping_rate"]

COLLISION_DETECTORS = {
    "bullet": dart.collision.BulletCollisionDetector,
    "fcl": dart.collision.FCLCollisionDetector,
    "dart": dart.collision.DARTCollisionDetector,
    "ode": dart.collision.OdeCollisionDetector,
}
GROUND_SIZE_M = (20.0, 20.0, 0.1)  # large and thin; its top face is the plane z = 0
# A state is "diverged" past this speed (m/s or rad/s): NAO joints top out near 25 rad/s.
MAX_SPEED = 1e3
# Vertical force (N) below which the CoP is undefined (NaN): ~0.1 % of NAO's weight.
MIN_COP_FORCE_N = 0.05


class DartWorld:
    """Ground, NAO, an optional ball, their contacts and the truth of every physics step.

    Args:
        nao: the controller's model (possibly reduced); ``q, v`` follow it. Its locked
            joints are DART ``LOCKED`` joints, the others ``FORCE`` joints (a backend may
            change the actuator type).
        physics_dt: DART time step, s.
        ground_friction: Coulomb friction coefficient of every contact pair.
        ball: optional ``(mass_kg, radius_m, (x, y))``; a free solid sphere resting on the
            ground at ``(x, y)``.
        collision_detector: one of :data:`COLLISION_DETECTORS`.
        ball_damping: ``(linear, angular)`` fractions of the ball's velocity lost per
            second (Webots' ``Damping``), see :func:`damping_rate`.
    """

    def __init__(
        self,
        nao: NaoModel,
        physics_dt: float = 0.001,
        ground_friction: float = 0.7,
        ball: tuple[float, float, Sequence[float]] | None = None,
        collision_detector: str = "bullet",
        ball_damping: tuple[float, float] = (0.0, 0.0),
    ) -> None:
        if not (np.isfinite(physics_dt) and physics_dt > 0):
            raise NaowbcError(f"physics_dt = {physics_dt!r}: must be a positive number of seconds")
        if not (np.isfinite(ground_friction) and ground_friction >= 0):
            raise NaowbcError(f"ground_friction = {ground_friction!r}: must be >= 0")
        if collision_detector not in COLLISION_DETECTORS:
            raise NaowbcError(
                f"collision_detector = {collision_detector!r}: allowed "
                + ", ".join(COLLISION_DETECTORS)
            )
        self.nao = nao
        self._dt = float(physics_dt)
        self.friction = float(ground_friction)
        self.world = dart.simulation.World()
        self.world.setGravity(np.array([0.0, 0.0, -GRAVITY_MPS2]))
        self.world.setTimeStep(self._dt)
        self.world.setCollisionDetector(COLLISION_DETECTORS[collision_detector]())
        options = self.world.getDeactivationOptions()
        options.mEnabled = False
        self.world.setDeactivationOptions(options)

        self.ground = self._make_ground()
        self.world.addSkeleton(self.ground)
        self.skeleton = load_dart_skeleton(nao.urdf_path)
        self.state_map = DartStateMap(nao, self.skeleton)
        self._configure_robot()
        self.world.addSkeleton(self.skeleton)

        self.ball = None
        self._ball_start = None
        self._ball_damping = tuple(float(c) for c in ball_damping)
        if not all(0 <= c < 1 for c in self._ball_damping):
            raise NaowbcError(
                f"ball_damping = {ball_damping!r}: two fractions of speed lost per second, "
                "0 <= c < 1"
            )
        if ball is not None:
            mass, radius, position_xy = ball
            self.ball = self._make_ball(float(mass), float(radius))
            self._ball_start = np.array([*np.asarray(position_xy, dtype=float)[:2], float(radius)])
            self.world.addSkeleton(self.ball)
        if self.ball is not None:
            self._damp_ball()

        self.joint_dofs = self.state_map.dart_joint_indices
        self.bodies = {b.getName(): b for b in self.skeleton.getBodyNodes()}
        self.root_body = self.skeleton.getRootBodyNode()
        self._na = nao.na
        self._steps = _StepTruth(1, self._na)  # the physics steps since the last observation
        self._foot_index = {FOOT_BODIES[side]: i for i, side in enumerate(FOOT_SIDES)}
        self._sole_offsets = self._sole_offsets_in_foot_bodies()
        # Collision shape node -> owner ("ground", "ball" or a robot body name). Keyed by the
        # dartpy wrapper objects: pybind11 hands back the same wrapper for the same C++
        # shape node while one is alive (this dict keeps them alive), which makes
        # classifying a contact a hash look-up (0.4 us) instead of a getName() call (3 us).
        # _owner_by_name is the fallback should a binding ever return a fresh wrapper.
        self._shape_owner: dict[dart.dynamics.ShapeFrame, str] = {}
        skeletons = [("ground", self.ground), ("robot", self.skeleton)]
        if self.ball is not None:
            skeletons.append(("ball", self.ball))
        for kind, skeleton in skeletons:
            for body in skeleton.getBodyNodes():
                for shape in body.getShapeNodes():
                    if shape.hasCollisionAspect():
                        self._shape_owner[shape] = body.getName() if kind == "robot" else kind
        self._owner_by_name = {s.getName(): owner for s, owner in self._shape_owner.items()}
        self._robot_shape_body = {
            shape: body
            for body in self.skeleton.getBodyNodes()
            for shape in body.getShapeNodes()
            if shape.hasCollisionAspect()
        }
        self._ground_shapes = {s for s, owner in self._shape_owner.items() if owner == "ground"}
        self.n_steps = 0
        # The robot's DART state and ground contacts now (after the last reset or physics
        # step), read once per step and shared by the divergence check, the step's truth and
        # the observation.
        self.positions = self.skeleton.getPositions()
        self.velocities = self.skeleton.getVelocities()
        self._contacts = _GroundContacts((), ())

    # --- construction --------------------------------------------------------------------

    def _set_friction(self, shape_node: dart.dynamics.ShapeNode) -> None:
        aspect = shape_node.getDynamicsAspect() or shape_node.createDynamicsAspect()
        aspect.setFrictionCoeff(self.friction)
        aspect.setRestitutionCoeff(0.0)

    def _make_ground(self) -> dart.dynamics.Skeleton:
        ground = dart.dynamics.Skeleton("ground")
        joint, body = ground.createWeldJointAndBodyNodePair()
        body.setName("ground")
        offset = dart.math.Isometry3()
        offset.set_translation(np.array([0.0, 0.0, -GROUND_SIZE_M[2] / 2]))
        joint.setTransformFromParentBodyNode(offset)
        shape = body.createShapeNode(dart.dynamics.BoxShape(np.array(GROUND_SIZE_M)))
        shape.setName("ground_shape")
        shape.createCollisionAspect()
        self._set_friction(shape)
        ground.setMobile(False)
        return ground

    def _make_ball(self, mass: float, radius: float) -> dart.dynamics.Skeleton:
        if not (mass > 0 and radius > 0):
            raise NaowbcError(f"ball mass {mass!r} kg and radius {radius!r} m must be > 0")
        ball = dart.dynamics.Skeleton("ball")
        _, body = ball.createFreeJointAndBodyNodePair()
        body.setName("ball")
        # Solid sphere, I = 2/5 m r². (A hollow shell would be 2/3 m r².)
        body.setInertia(
            dart.dynamics.Inertia(mass, np.zeros(3), np.eye(3) * 0.4 * mass * radius**2)
        )
        shape = body.createShapeNode(dart.dynamics.SphereShape(radius))
        shape.setName("ball_shape")
        shape.createCollisionAspect()
        self._set_friction(shape)
        return ball

    def _configure_robot(self) -> None:
        locked = set(self.nao.locked_joints)
        for i in range(self.skeleton.getNumJoints()):
            joint = self.skeleton.getJoint(i)
            if joint.getNumDofs() != 1:
                continue  # the FreeJoint root (the massless frames' weld joints are gone)
            joint.setActuatorType(
                dart.dynamics.ActuatorType.LOCKED
                if joint.getName() in locked
                else dart.dynamics.ActuatorType.FORCE
            )
            joint.setLimitEnforcement(True)
            joint.setVelocityLowerLimit(0, -np.inf)
            joint.setVelocityUpperLimit(0, np.inf)
        for body in self.skeleton.getBodyNodes():
            for shape in body.getShapeNodes():
                if shape.hasCollisionAspect():
                    self._set_friction(shape)

    def _sole_offsets_in_foot_bodies(self) -> dict[str, np.ndarray]:
        """Sole-frame origin in each foot body's frame, from the Pinocchio model's frames."""
        data = self.nao.create_data()
        pin.framesForwardKinematics(self.nao.model, data, self.nao.neutral())
        offsets = {}
        for side in FOOT_SIDES:
            body = data.oMf[self.nao.frame_id(FOOT_BODIES[side])]
            sole = data.oMf[self.nao.frame_id(FOOT_FRAMES[side])]
            relative = body.actInv(sole)
            if not np.allclose(relative.rotation, np.eye(3), atol=1e-12):
                raise ModelError(f"{FOOT_FRAMES[side]} must be parallel to {FOOT_BODIES[side]}")
            offsets[side] = relative.translation.copy()
        return offsets

    @property
    def dt(self) -> float:
        """The physics step, s."""
        return self._dt

    @property
    def time_s(self) -> float:
        """The simulated time since the reset, s."""
        return self.n_steps * self._dt

    def reset(self, q: np.ndarray, v: np.ndarray) -> Observation:
        """Put the robot in state ``(q, v)`` and the ball at its start, at time 0, no forces.

        Put the robot in state ``(q, v)`` (the controller model's convention) and the
        ball at its start, at time 0, no forces; contact flags from a geometric query.
        """
        q = np.asarray(q, dtype=float)
        v = np.asarray(v, dtype=float)
        if q.shape != (self.nao.nq,) or v.shape != (self.nao.nv,):
            raise NaowbcError(
                f"reset needs q of shape ({self.nao.nq},) and v of shape ({self.nao.nv},), "
                f"got {q.shape} and {v.shape}"
            )
        if not (np.isfinite(q).all() and np.isfinite(v).all()):
            raise NaowbcError("reset state must be finite")
        positions, velocities = self.state_map.to_dart(q, v)
        self.skeleton.setPositions(positions)
        self.skeleton.setVelocities(velocities)
        self.skeleton.resetAccelerations()
        self.skeleton.resetGeneralizedForces()
        self.skeleton.clearExternalForces()
        self.skeleton.clearConstraintImpulses()
        if self.ball is not None:
            self.ball.setPositions(np.concatenate([np.zeros(3), self._ball_start]))
            self.ball.setVelocities(np.zeros(6))
            self.ball.resetGeneralizedForces()
            self.ball.clearExternalForces()
        self.world.setTime(0.0)
        self.n_steps = 0
        # No step has run, so there are no contact forces yet; contact flags come from a
        # geometric query so the controller knows its initial support.
        result = dart.collision.CollisionResult()
        self.world.getConstraintSolver().getCollisionGroup().collide(
            dart.collision.CollisionOption(True, 1000), result
        )
        self._read_state(result.getContacts())
        self._steps = _StepTruth(1, self._na)
        self.record_physics_step(np.zeros(self._na))
        return self.observe(with_forces=False)

    def advance(
        self, pushes: Sequence[tuple[dart.dynamics.BodyNode, np.ndarray, np.ndarray]]
    ) -> None:
        """One physics step with ``pushes`` acting on it.

        One physics step with ``pushes`` (from :meth:`resolve_pushes`) acting on it; the
        robot's joint commands or forces must be set before. Then the new state
        (:attr:`positions`, :attr:`velocities`) and ground contacts are read, once for
        everything that looks at them this step, and a diverged state raises
        :class:`DivergenceError` (:meth:`check_divergence`).
        """
        for body, force, point in pushes:
            # world-frame force (isForceLocal=False) at a point in body coordinates
            body.addExtForce(force, point, False, True)
        self.world.step()  # also clears the forces set before (resetCommand=True)
        self.n_steps += 1
        self._read_state(self.world.getLastCollisionResult().getContacts())
        self.check_divergence()

    def loaded_ground_contacts(self) -> list[tuple[dart.dynamics.BodyNode, np.ndarray]]:
        """The last step's robot-ground contacts that bore load: (body, point in its frame)."""
        loaded = []
        frames: dict[str, tuple[np.ndarray, np.ndarray]] = {}  # body -> (R, p), one call each
        for contact in self.world.getLastCollisionResult().getContacts():
            first = self._robot_shape_body.get(contact.collisionObject1.getShapeFrame())
            second = self._robot_shape_body.get(contact.collisionObject2.getShapeFrame())
            body = first if second is None else second if first is None else None
            if body is None or not contact.force.any():
                continue  # robot-robot, or a touching point the solver gave no force
            other = contact.collisionObject2 if body is first else contact.collisionObject1
            if other.getShapeFrame() not in self._ground_shapes:
                continue  # the ball
            name = body.getName()
            if name not in frames:
                pose = body.getTransform().matrix()
                frames[name] = (pose[:3, :3], pose[:3, 3])
            rotation, origin = frames[name]
            loaded.append((body, rotation.T @ (contact.point - origin)))
        return loaded

    def contact_jacobian(
        self, contacts: Sequence[tuple[dart.dynamics.BodyNode, np.ndarray]]
    ) -> np.ndarray:
        """(3 m, n): the world-frame linear Jacobians of ``contacts``' points."""
        if not contacts:
            return np.zeros((0, self.skeleton.getNumDofs()))
        return np.vstack(
            [np.asarray(self.skeleton.getLinearJacobian(body, point)) for body, point in contacts]
        )

    def save(self) -> tuple[np.ndarray, ...]:
        """The state now (robot, and ball if any), for :meth:`undo_step` after the next step."""
        state: tuple[np.ndarray, ...] = (self.positions, self.velocities)  # never mutated
        if self.ball is not None:
            state += (self.ball.getPositions(), self.ball.getVelocities())
        return state

    def undo_step(self, saved: tuple[np.ndarray, ...]) -> None:
        """Undo the last physics step, back to ``saved`` (:meth:`save` before it).

        Undo the last physics step, back to the state ``saved`` before it, so that the
        step can be taken again with other forces: DART keeps no other state from step
        to step (its contact solve starts afresh; the forces were cleared by the step).
        """
        self.positions, self.velocities = saved[0], saved[1]
        self.skeleton.setPositions(self.positions)
        self.skeleton.setVelocities(self.velocities)
        if self.ball is not None:
            self.ball.setPositions(saved[2])
            self.ball.setVelocities(saved[3])
        self.n_steps -= 1
        self.world.setTime(self.time_s)

    def _read_state(self, contacts: Sequence[dart.collision.Contact]) -> None:
        """Read the robot's state and sort ``contacts`` (the current ones), once per step."""
        self.positions = self.skeleton.getPositions()
        self.velocities = self.skeleton.getVelocities()
        self._contacts = self._ground_contacts(contacts)

    def _damp_ball(self) -> None:
        """The ball's rolling resistance.

        The ball's rolling resistance: F = −k_lin m v at the centre and τ = −k_ang I ω,
        with the continuous rates ``k = −ln(1 − c)`` of the Webots fractions (see
        :func:`damping_rate`), as DART's (implicit) damping of the ball's free-joint
        velocities. The sphere is isotropic, so the damping is the same in any frame. A
        solid sphere rolling without slip slows at ``λ = (k_lin + 2/5 k_ang) / (7/5)``,
        exponentially: 0.477 /s with the Webots SPL ball values (0.17, 0.7).
        """
        assert self.ball is not None  # called only with a ball
        body = self.ball.getBodyNode(0)
        joint = self.ball.getRootJoint()
        k_lin, k_ang = (damping_rate(c) for c in self._ball_damping)
        inertia = body.getInertia().getMoment()[0, 0]
        for i in range(3):  # a FreeJoint: rotation dofs first, then translation
            joint.setDampingCoefficient(i, k_ang * inertia)
            joint.setDampingCoefficient(3 + i, k_lin * body.getMass())

    # --- truth and observations -----------------------------------------------------------

    def record_physics_step(self, joint_torques: np.ndarray) -> None:
        """Record the truth of the physics step just run (:class:`PhysicsSteps`).

        Record the truth of the physics step just run (:class:`PhysicsSteps`), with
        ``joint_torques`` (na,) the actuators' torques over it, into arrays sized for the
        steps of one observation: a few us, against about 100 us for the step itself.
        """
        self._steps.append(
            self.time_s,
            float(self.root_body.getTransform().rotation()[2, 2]),
            float(self.skeleton.getCOM()[2]),
            self._contacts.non_foot_bodies,
            self.velocities[self.joint_dofs],
            joint_torques,
        )

    def _ground_contacts(self, contacts: Sequence[dart.collision.Contact]) -> _GroundContacts:
        """``contacts`` sorted into the feet's ground contacts and the other robot bodies'."""
        feet: list[tuple[int, float, dart.collision.Contact]] = []
        others: set[str] = set()
        for contact in contacts:
            owner1 = self._owner(contact.collisionObject1.getShapeFrame())
            owner2 = self._owner(contact.collisionObject2.getShapeFrame())
            if owner1 == "ground":
                body, sign = owner2, -1.0  # DART's contact force acts on object 1
            elif owner2 == "ground":
                body, sign = owner1, 1.0
            else:
                continue  # robot-ball contact: not a ground contact
            if body == "ball" or body is None:
                continue
            side = self._foot_index.get(body)
            if side is None:
                others.add(body)  # a fall
            else:
                feet.append((side, sign, contact))
        return _GroundContacts(tuple(feet), tuple(sorted(others)))

    def resolve_pushes(
        self, external_forces: Sequence[ExternalForce]
    ) -> list[tuple[dart.dynamics.BodyNode, np.ndarray, np.ndarray]]:
        """(body node, force, application point in body coordinates) per push."""
        pushes: list[tuple[dart.dynamics.BodyNode, np.ndarray, np.ndarray]] = []
        for push in external_forces:
            name = push.body
            body = self.bodies.get(name)
            if body is None:
                raise ModelError(
                    f"cannot push {name!r}: not a body of the DART robot; allowed: "
                    + ", ".join(self.bodies)
                )
            force = np.asarray(push.force_world, dtype=float)
            point = np.asarray(body.getLocalCOM() if push.point_body is None else push.point_body,
                               dtype=float)  # fmt: skip
            for what, x in (("force", force), ("point", point)):
                if x.shape != (3,) or not np.isfinite(x).all():
                    raise NaowbcError(f"push {what} on {name!r} must be a finite 3-vector, "
                                      f"got {x!r}")  # fmt: skip
            pushes.append((body, force, point))
        return pushes

    def check_divergence(self) -> None:
        """Raise :class:`DivergenceError` for a non-finite state or a speed over ``MAX_SPEED``.

        Raise :class:`DivergenceError` for a non-finite state or a speed over
        ``MAX_SPEED`` (run after every physics step by :meth:`advance`). One test decides
        (a NaN speed fails ``<=`` too); only a failed state is looked at closer.
        """
        positions, velocities = self.positions, self.velocities
        speed = np.abs(velocities).max()
        # a NaN or ±inf position makes the sum non-finite (a finite sum that overflows is
        # looked at closer below, and passes)
        if speed <= MAX_SPEED and math.isfinite(positions.sum()):
            return
        if not (np.isfinite(positions).all() and np.isfinite(velocities).all()):
            raise DivergenceError(f"DART robot state became non-finite at t = {self.time_s:.4f} s")
        if speed > MAX_SPEED:
            dof = self.skeleton.getDof(int(np.abs(velocities).argmax())).getName()
            raise DivergenceError(
                f"DART robot speed {speed:.3g} on dof {dof} exceeds {MAX_SPEED:g} "
                f"(m/s or rad/s) at t = {self.time_s:.4f} s"
            )

    def observe(self, with_forces: bool) -> Observation:
        """The observation now, from the current ground contacts.

        The observation now (after the last reset or physics step), from its ground
        contacts. Contact flags always; the contacts' wrenches only ``with_forces`` (zero
        otherwise).
        """
        q, v = self.state_map.from_dart(self.positions, self.velocities)
        # Per foot: total force and its moment about the world origin, summed in plain
        # floats (a handful of contacts; numpy per contact would cost more than the step).
        totals = [[0.0] * 6 for _ in FOOT_SIDES]
        touching = [False] * len(FOOT_SIDES)
        for side, sign, contact in self._contacts.feet:
            touching[side] = True
            if not with_forces:
                continue
            px, py, pz = contact.point.tolist()
            fx, fy, fz = (sign * contact.force).tolist()
            acc = totals[side]
            acc[0] += fx
            acc[1] += fy
            acc[2] += fz
            acc[3] += py * fz - pz * fy
            acc[4] += pz * fx - px * fz
            acc[5] += px * fy - py * fx
        wrenches: dict[str, np.ndarray] = {}
        for k, name in enumerate(FOOT_SIDES):
            fx, fy, fz, mx, my, mz = totals[k]
            if touching[k] and with_forces:  # moment about the sole origin o: m_o = m_0 − o × f
                body = self.bodies[FOOT_BODIES[name]]  # (a foot off the ground has no wrench)
                ox, oy, oz = body.getTransform().multiply(self._sole_offsets[name]).tolist()
                mx, my, mz = (
                    mx - (oy * fz - oz * fy),
                    my - (oz * fx - ox * fz),
                    mz - (ox * fy - oy * fx),
                )
            wrenches[name] = np.array([fx, fy, fz, mx, my, mz])
        left, right = totals
        steps = self._steps.take()
        self._steps = _StepTruth(len(steps.time_s), self._na)  # the next as many
        others = {body for step in steps.non_foot_ground_contact for body in step}
        return Observation(
            time_s=self.time_s,
            q=q,
            v=v,
            foot_contact=dict(zip(FOOT_SIDES, touching, strict=True)),
            foot_wrench_world=wrenches,
            cop_world=_cop([a + b for a, b in zip(left, right, strict=True)]),
            non_foot_ground_contact=tuple(sorted(others)),
            ball_position=None
            if self.ball is None
            else np.asarray(self.ball.getBodyNode(0).getTransform().translation()).copy(),
            physics_steps=steps,
        )

    def _owner(self, shape_frame: dart.dynamics.ShapeFrame) -> str | None:
        owner = self._shape_owner.get(shape_frame)
        return owner if owner is not None else self._owner_by_name.get(shape_frame.getName())


@dataclass(frozen=True)
class _GroundContacts:
    """The robot's ground contacts at one state.

    ``feet``: per foot contact, (the foot's index in ``FOOT_SIDES``, the sign that turns
    DART's contact force into the ground's force on the foot, the contact);
    ``non_foot_bodies``: the other robot bodies touching the ground, sorted.
    """

    feet: tuple[tuple[int, float, dart.collision.Contact], ...]
    non_foot_bodies: tuple[str, ...]


class _StepTruth:
    """The truth of the physics steps since the last observation, in preallocated arrays.

    The truth of the physics steps since the last observation, written into arrays
    allocated for ``n`` steps (a backend runs as many steps between observations each
    time), doubled should more come: one row written per step, no per-step allocation.
    """

    def __init__(self, n: int, na: int) -> None:
        self.n = 0
        self.time_s = np.empty(n)
        self.torso_up_z = np.empty(n)
        self.com_height_m = np.empty(n)
        self.non_foot_ground_contact: list[tuple[str, ...]] = []
        self.joint_velocities = np.empty((n, na))
        self.joint_torques = np.empty((n, na))

    def append(
        self,
        time_s: float,
        torso_up_z: float,
        com_height_m: float,
        non_foot_bodies: tuple[str, ...],
        joint_velocities: np.ndarray,
        joint_torques: np.ndarray,
    ) -> None:
        """Write one step's row."""
        k = self.n
        if k == len(self.time_s):
            for name in ("time_s", "torso_up_z", "com_height_m", "joint_velocities",
                         "joint_torques"):  # fmt: skip
                old = getattr(self, name)
                setattr(self, name, np.concatenate([old, np.empty_like(old)]))
        self.time_s[k] = time_s
        self.torso_up_z[k] = torso_up_z
        self.com_height_m[k] = com_height_m
        self.non_foot_ground_contact.append(non_foot_bodies)
        self.joint_velocities[k] = joint_velocities
        self.joint_torques[k] = joint_torques
        self.n = k + 1

    def take(self) -> PhysicsSteps:
        """The steps written, as :class:`PhysicsSteps` (this buffer is not written again)."""
        n = self.n
        return PhysicsSteps(
            self.time_s[:n], self.torso_up_z[:n], self.com_height_m[:n],
            tuple(self.non_foot_ground_contact), self.joint_velocities[:n],
            self.joint_torques[:n],
        )  # fmt: skip


def damping_rate(fraction_per_s: float) -> float:
    """The continuous decay rate (1/s) of Webots' ``Damping``.

    The continuous decay rate (1/s) of Webots' ``Damping``: a body losing the fraction
    ``c`` of its speed per second, ``v(t + 1 s) = (1 − c) v(t)``, obeys ``v̇ = −k v`` with
    ``k = −ln(1 − c)`` (0.186 /s for c = 0.17, 1.20 /s for c = 0.7).
    """
    return -math.log1p(-fraction_per_s)


def _cop(wrench_origin: Sequence[float]) -> np.ndarray:
    """CoP on the ground plane z = 0 from the total contact wrench ``[F, M]``.

    CoP on the ground plane z = 0 from the total contact wrench ``[F, M]`` about the
    world origin (world axes): ``p = (-M_y / F_z, M_x / F_z, 0)`` is where the moment has
    no x, y components. NaN when the feet carry (almost) no vertical force.
    """
    fz = wrench_origin[2]
    if fz < MIN_COP_FORCE_N:
        return np.full(3, np.nan)
    return np.array([-wrench_origin[4] / fz, wrench_origin[3] / fz, 0.0])


class OnDartWorld:
    """What a backend built on a :class:`DartWorld` (``self.sim``) shows of it.

    What a backend built on a :class:`DartWorld` (``self.sim``) shows of it, for tests
    and tools: the DART world, the robot's skeleton, the ball, the state map, the time.
    """

    sim: DartWorld

    @property
    def world(self) -> dart.simulation.World:
        return self.sim.world

    @property
    def skeleton(self) -> dart.dynamics.Skeleton:
        return self.sim.skeleton

    @property
    def ball(self) -> dart.dynamics.Skeleton | None:
        return self.sim.ball

    @property
    def state_map(self) -> DartStateMap:
        return self.sim.state_map

    @property
    def time_s(self) -> float:
        return self.sim.time_s
