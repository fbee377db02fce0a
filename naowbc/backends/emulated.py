"""The ``emulated`` backend: the DART world, with the robot a NAO as a controller meets it.

The ``emulated`` backend: the DART world of the ``dart`` backend
(:class:`~naowbc.backends.dart_world.DartWorld`, by composition), but the robot is a NAO as
a controller meets it (docs/design.md §6). Numbers come from a :class:`NaoProfile`
(:mod:`naowbc.robot_description`, every value with its source).

The controller sends one :class:`PositionCommand` (joint angles and stiffness) per low-level
cycle (10 ms V4/V5, 12 ms NAO6) with :meth:`EmulatedBackend.step` and gets back an
:class:`EmulatedObservation`: ground truth in the base fields (for metrics only) and
``sensors``, the :class:`NaoSensors` a real NAO reports. With ``ground_truth=False`` it
returns only a :class:`RobotReading`, as a real robot does. A :class:`TorqueCommand` is
refused: this robot takes positions only.

What happens in one cycle, and the assumptions behind it:

- **Latency.** The command given at cycle k is latched and acts from cycle k + 1
  (``latency_cycles``); within a cycle it is held. Positions are clipped to the joint
  limits as the DCM does (docs/nao-hardware.md §8.1).
- **Hip yaw-pitch.** One motor: the RHipYawPitch servo is driven by the LHipYawPitch
  command and stiffness (its own are ignored), and its encoder reports the left one.
- **Locked joints.** The joints the controller's model locks are servos in the plant too,
  commanded to their locked angles at stiffness 1 (the hip yaw-pitch pair coupled as
  above), so the plant is the same whatever the controller locks; only the controller's
  joints are reported.
- **Servos**, one per actuated joint, at the physics rate (``physics_dt``, 1 ms), with the
  stiffness ``s`` as a torque limit (docs/nao-hardware.md §5.1: stiffness "is equivalent to a
  torque limitation"). Each joint follows a PT2 reference ``(y, ẏ, ÿ)`` driven by the
  latched command ``u``, ``T² ÿ + 2 D T ẏ + y = K u`` with ``|ẏ| <= V`` (B-Human's
  measured fits, docs/nao-hardware.md §5.2), stepped exactly at the physics rate; a free
  joint's (``s = 0``) reference follows the joint, so restoring stiffness starts from
  where the limp joint is. Two laws act on the joint (profile key ``servo_law``):
- **The position loop as a torque law** (``servo_law: pd``, the default). The motor
  board's loop on the joint angle its encoder reads ([U]: taken to read the joint itself;
  docs/nao-hardware.md §7.1 does not say where it sits) acts as a
  torque, ``τ = K (y − q) + B (ẏ − q̇) + J ÿ + f(ẏ)``: ``K = τ_s / servo_saturation_error_rad``
  (the error that asks for the stall torque, [U] 0.02 rad: 445 N·m/rad on a V5 leg pitch
  joint, 684 on a roll), ``B = 2 ζ √(K J)`` (``ζ = servo_damping_ratio``, [U] 1: critically
  damped on the unloaded joint), ``J`` the joint's unloaded inertia (the diagonal of DART's
  mass matrix at the zero posture, nominal plant), so the unloaded joint moves along its
  fit, and ``f(ẏ)`` the gearbox friction the reference motion meets (the fits were
  measured on joints with friction). The torque stays inside ``±s τ_stall`` and the
  motor envelope ``[lower(ω), upper(ω)]`` (the line through stall torque and no-load
  speed, :mod:`naowbc.actuators`) at a speed of the step (below); the gearbox's Coulomb friction
  is DART's joint friction constraint (solved with the contacts: real stiction), its
  viscous friction an explicit ``−d q̇``. A loaded joint at rest sits ``τ / K`` off its
  reference, and with both feet down the load is shared (both edges of each foot read on
  the FSRs).

  Stepped as backward Euler: ``q̇, q`` at the end of the step stand in for the start's,
  with the step's acceleration ``a`` predicted from the robot's dynamics,
  ``(M + h B + h² K) a = τ₀ − c + Jᵀ λ``, the ground holding the contact points that bore
  load in the last step (:mod:`naowbc.backends.motor_step`: an active set of unilateral
  point contacts); when this step's contact solve loads another set of points
  (a foot lands, lifts or tips), the step is taken again from the same state with that
  set. An explicit PD at 1 ms is unstable here (a foot's ~3e-4 kg·m² behind 684 N·m/rad;
  NAO's rotor inertia, which would slow that mode, is not published and DART has no
  armature), and the prediction must see the contacts. The former prediction held the
  last step's contact *forces* fixed instead: a change of the servo torque was then
  predicted to accelerate the foot freely (measured: an ankle roll predicted at −300 to
  −630 rad/s² while it turned at a steady 0.28 rad/s, a torque error of up to ~5 N·m), and
  a one-legged robot pushed sideways rocked from sole edge to sole edge in a growing limit
  cycle (at ζ = 10; the kick fell after its swing). A motor at its bound gets the bound as
  its law, implicit where the bound is the motor's line (its back-EMF; on a foot its time
  constant is below the step): taken explicitly at the start speed, a saturated swing
  ankle chattered between ±15 rad/s from step to step. With a large ζ any wrong
  prediction is amplified by ``h B / J`` (32 on the ankle roll at ζ = 10).

  Gear backlash (``gear_backlash_rad``, [U] 0.1°): the motor side sits ``gap`` ahead of
  the joint, ``|gap| <= band / 2``; the joint gets the law's torque only while the gap is
  closed on the side the torque pushes, else the motor turns freely across the band (at
  the speed its drive asks unloaded, ``drive / B_emf``) and the joint gets none. The loop
  closes on the joint, so a joint at rest has no offset from the play; each reversal of
  the torque costs the time the motor takes to cross the band. 0.1° is an upper bound the
  fits allow, not a measurement: at 0.2° the unloaded LAnkleRoll step is 4.5 ms late
  against its fit (a small drive turns the free motor slowly across the band).
- **Rigid servos** (``servo_law: constraint``; the emulated scenarios' variant
  ``rigid_servos``). The joint is held on its reference by DART's servo-motor constraint
  (``ActuatorType.SERVO``): each step it asks for the joint velocity
  ``ẏ + (y − q) / servo_tracking_time_s``, capped at the fit's V (the measured top
  speed), with the joint torque bounded by the motor, ``±s τ_stall`` and the envelope at
  the joint's speed at the start of the step; DART's constraint solver finds that torque
  together with the contact forces. The gearbox adds Coulomb and viscous friction against
  the joint's motion at the start of the step, as a shift of the servo's torque bounds
  (the servo must overcome it; a joint at rest gets ``±τ_c`` of stiction on top of them),
  so the one constraint impulse is the drive train's whole torque. A joint holds its
  reference while its load is within the limit (no deflection), and an overloaded joint
  gets exactly ``±s τ_stall`` and yields; its reference runs on, so the servo keeps
  pushing at its limit for as long as the load exceeds it and then catches up at up to V.
  With both feet down the chain is closed and its internal load statically
  indeterminate; the solver picks a distribution in which each foot bears on one edge
  (FSRs of the other edge read 0). No backlash.

  The torque recorded (both laws) is the drive train's over the step: the motor's with the
  gearbox friction, plus the end stop's when the joint is at a position limit. DART's
  implicit joint springs and dampers are not used for either law: its contact solver does
  not see them (a stance leg on such springs carried 1.2 N·m at the ankle where the spring
  formula said 3.9 N·m).
- **Encoders.** The true angle rounded to ``2π / 2**encoder_bits``.
- **Gyro.** Torso angular velocity in the IMU frame (at the end of the cycle) + a bias
  (drawn at reset, then a random walk) + white noise, clipped to the range; NaN z on V4.
- **Accelerometer.** Specific force ``Rᵀ (a − g)`` of the accelerometer point, IMU frame
  (``(0, 0, +9.81)`` upright at rest): ``a`` from the difference of the point's DART
  velocity over each physics step (it includes the contact impulses; DART's stored
  accelerations do not), averaged over the cycle (a boxcar anti-alias filter); + noise,
  clipped to the range. At reset ``a = 0`` is assumed.
- **AngleX/AngleY.** Aldebaran's on-board fusion is unpublished (docs/nao-hardware.md §7.2
  describes it qualitatively: accelerometer reference at rest, gyro integration in motion). Our
  assumption: a complementary filter of the noisy gyro (Euler-angle rates; the yaw rate
  taken as 0 on V4) and the accelerometer tilt with time constant
  ``angle_filter_time_constant_s``, started at the true tilt. A constant gyro bias ``b``
  gives a steady tilt error ``τ b``.
- **FSRs.** From the contacts of the last physics step, each foot's normal force and CoP
  in the sole frame, distributed on the 4 cells (docs/nao-hardware.md §7.3) as the minimum-norm
  non-negative forces with that total and CoP (a CoP outside the cells' quadrilateral is
  first moved to its nearest point), in kg (÷ 9.81), + noise, clipped to
  ``[0, fsr_range_kg]``; below ``fsr_zero_threshold`` a cell reads 0. At reset no contact
  force is known yet: the cells read 0 (plus noise).
- **Determinism.** All noise comes from ``numpy.random.default_rng(seed)``, re-created at
  every reset, and every reset starts a fresh collision detector (Bullet caches contacts
  between steps): the same seed and inputs give bit-identical runs and sensor streams.

``fixed_base=True`` welds the torso where :meth:`reset` puts it (DART ``LOCKED`` root): a
robot on a test stand.

Why this module is long (~970 lines): a third of it is this docstring, the plant's every
assumption in one place; the rest is one physics cycle (latency, servo laws and the torque
law's contact-aware implicit step, friction, sensors) acting on one DART world. The pure
parts are :mod:`naowbc.backends.servos` and :mod:`naowbc.backends.nao_sensors`.
"""

from __future__ import annotations

import dataclasses
import math
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass

import dartpy as dart
import numpy as np
import pinocchio as pin

from naowbc.backends.base import (
    FOOT_SIDES,
    Backend,
    BackendInfo,
    Command,
    EmulatedObservation,
    ExternalForce,
    NaoSensors,
    Observation,
    PositionCommand,
    RobotReading,
    command_arrays,
)
from naowbc.backends.dart_world import COLLISION_DETECTORS, DartWorld, OnDartWorld
from naowbc.backends.motor_step import (
    StepDynamics,
    backward_euler_torques,
    contact_keys,
    restep_into_envelope,
)
from naowbc.backends.nao_sensors import FsrCells, fsr_cell_positions, quantize_angle
from naowbc.backends.servos import (
    PositionLoopGains,
    joint_servos,
    position_loop_gains,
    pt2_transition,
)
from naowbc.errors import ModelError, NaowbcError
from naowbc.model import FOOT_BODIES, GRAVITY_MPS2, NaoModel
from naowbc.robot_description import (
    PROFILES,
    NaoProfile,
    profile_with_overrides,
)

__all__ = ["CycleTrace", "EmulatedBackend", "PlantError"]

IMU_FRAME = "imu"
ACCELEROMETER_FRAME = "accelerometer"
HIP_YAW_PITCH = ("LHipYawPitch", "RHipYawPitch")
# Normal force (N) below which a foot's CoP is undefined (its cells get no force).
MIN_FOOT_FORCE_N = 1e-6


# --- the backend ------------------------------------------------------------------------


@dataclass(frozen=True)
class PlantError:
    """Bounds of the plant's differences from the nominal model.

    Bounds of the plant's differences from the nominal model: each link's mass is
    scaled by ``1 + u`` with ``|u| <= mass_fraction`` (its inertia about the CoM with it),
    its CoM moves by up to ``com_offset_m`` along each of its axes, and each encoder reads
    its joint plus a constant offset of up to ``encoder_offset_rad``; all uniform, drawn
    from the backend's seed (:meth:`EmulatedBackend.plant_offsets`).
    """

    mass_fraction: float = 0.0
    com_offset_m: float = 0.0
    encoder_offset_rad: float = 0.0

    def __post_init__(self) -> None:
        ok = 0 <= self.mass_fraction < 1 and self.com_offset_m >= 0
        if not (ok and self.encoder_offset_rad >= 0):
            raise NaowbcError(f"plant error {self!r}: mass_fraction in [0, 1), offsets >= 0")


@dataclass(frozen=True, eq=False)
class CycleTrace:
    """The physics steps of the last cycle (ground truth, for tests and plots).

    ``time_s`` (n,) at the end of each physics step; ``joint_positions``,
    ``joint_velocities``, ``torques`` (the drive train's torques, N·m: servo and gearbox
    friction, and an end stop's reaction at a limit) and ``targets`` (the
    servo's position target: the PT2 reference, or the command for ``"pd"``), each (n, na).
    """

    time_s: np.ndarray
    joint_positions: np.ndarray
    joint_velocities: np.ndarray
    torques: np.ndarray
    targets: np.ndarray


class EmulatedBackend(OnDartWorld, Backend):
    """A position-controlled NAO in the DART world (see the module docstring).

    Args:
        nao: the controller's model (possibly reduced: its locked joints stay locked).
        profile: a :class:`NaoProfile` or a name in :data:`PROFILES` ("v4", "v5", "v6").
        seed: seeds every noise source; re-applied at each :meth:`reset`.
        physics_dt, ground_friction, ball, collision_detector, ball_damping: the world's
            (:class:`~naowbc.backends.dart_world.DartWorld`); the cycle must be a whole
            number of physics steps.
        fixed_base: weld the torso where :meth:`reset` puts it (a test stand).
        plant_error: how far the plant's links and encoders differ from ``nao``
            (:class:`PlantError`), drawn from ``seed`` once, here; the controller's model
            stays nominal.
        ground_truth: return :class:`EmulatedObservation` (truth and sensors, the
            default) or, when False, only a :class:`RobotReading` (the sensors), as a
            real robot does.
    """

    def __init__(
        self,
        nao: NaoModel,
        profile: NaoProfile | str = "v5",
        seed: int = 0,
        physics_dt: float = 0.001,
        ground_friction: float = 0.7,
        ball: tuple[float, float, Sequence[float]] | None = None,
        collision_detector: str = "bullet",
        ball_damping: tuple[float, float] = (0.0, 0.0),
        fixed_base: bool = False,
        plant_error: PlantError | None = None,
        ground_truth: bool = True,
    ) -> None:
        if isinstance(profile, str):
            profile = profile_with_overrides(profile)
        if not isinstance(profile, NaoProfile):
            raise NaowbcError(
                f"profile = {profile!r}: a NaoProfile or one of " + ", ".join(PROFILES)
            )
        if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)):
            raise NaowbcError(f"seed = {seed!r}: must be an integer")
        self.nao = nao
        self.sim = DartWorld(
            nao, physics_dt, ground_friction, ball, collision_detector, ball_damping=ball_damping
        )
        self.physics_dt = self.sim.dt
        self.ground_truth = bool(ground_truth)
        self._collision_detector = collision_detector
        self.profile = profile
        self.seed = int(seed)
        n = round(profile.cycle_s / self.physics_dt)
        if n < 1 or abs(n * self.physics_dt - profile.cycle_s) > 1e-9:
            raise NaowbcError(
                f"the {profile.name} cycle of {profile.cycle_s} s is not a whole number of "
                f"physics steps of {self.physics_dt} s"
            )
        self._substeps = n
        # The plant's joints: the controller's, then the ones it locks, held by their own
        # servos at their locked angles (stiffness 1), so the plant is the same whatever
        # the controller locks. Servo arrays run over these; the controller's come first.
        self._plant_joints = (*nao.joint_names, *nao.locked_joints)
        self._locked_angles = np.array(list(nao.locked_joints.values()), dtype=float)
        self._plant_dofs = np.concatenate(
            [self.state_map.dart_joint_indices, self.state_map.locked_dart_indices]
        ).astype(int)
        self.servos = joint_servos(profile, self._plant_joints)
        self._pt2_transition = pt2_transition(self.servos.T, self.servos.D, self.physics_dt)
        self._hyp = self._hip_yaw_pitch_indices()
        self._plant_hyp = tuple(self._plant_joints.index(name) for name in HIP_YAW_PITCH)
        self._joints = [self.skeleton.getJoint(name) for name in self._plant_joints]
        self._lower = np.array([j.getPositionLowerLimit(0) for j in self._joints])
        self._upper = np.array([j.getPositionUpperLimit(0) for j in self._joints])
        self._pd = profile.servo_law == "pd"
        if self._pd:
            self._pd_gains = self._position_loop_gains()
        coulomb_nm = self.servos.motors.coulomb_friction_nm
        for joint, coulomb in zip(self._joints, coulomb_nm, strict=True):
            if self._pd:  # torques set each step; the gearbox's Coulomb friction by DART
                joint.setActuatorType(dart.dynamics.ActuatorType.FORCE)
                joint.setCoulombFriction(0, float(coulomb))
            else:
                joint.setActuatorType(dart.dynamics.ActuatorType.SERVO)
        self._loaded_contacts: list[tuple[dart.dynamics.BodyNode, np.ndarray]] = []
        n_dofs = self.skeleton.getNumDofs()
        self._forces = np.zeros(n_dofs)  # "pd": the joint torques applied; root 0
        self._commands = np.zeros(n_dofs)  # joint velocities asked of the servos; root 0
        self._force_lower = np.full(n_dofs, -np.inf)  # the root is not actuated
        self._force_upper = np.full(n_dofs, np.inf)

        data = nao.create_data()
        pin.framesForwardKinematics(nao.model, data, nao.neutral())
        torso = data.oMi[1]
        self._imu_rotation = torso.actInv(data.oMf[nao.frame_id(IMU_FRAME)]).rotation.copy()
        self._accel_offset = torso.actInv(
            data.oMf[nao.frame_id(ACCELEROMETER_FRAME)]
        ).translation.copy()
        self._torso = self.skeleton.getRootBodyNode()
        self._bodies = self.sim.bodies
        self._fsr = {side: FsrCells(p) for side, p in fsr_cell_positions(nao).items()}

        self.fixed_base = bool(fixed_base)
        self._joint_dofs_all = np.arange(6, n_dofs)  # all but the root's
        self._pushes: list[tuple[dart.dynamics.BodyNode, np.ndarray, np.ndarray]] = []
        if self.fixed_base:
            self.skeleton.getRootJoint().setActuatorType(dart.dynamics.ActuatorType.LOCKED)
        self._rng: np.random.Generator | None = None
        self._trace: CycleTrace | None = None
        self.plant_error = plant_error or PlantError()
        self._encoder_offsets = self._perturb_plant(self.plant_error)

    def plant_model(self) -> NaoModel:
        """The controller's model with the plant's (perturbed) link inertias.

        The controller's model with the plant's (perturbed) link inertias: ground truth
        for metrics of mass-dependent quantities (CoM, CP, centroidal momentum). Each DART
        body's inertia, moved from its link frame into its Pinocchio joint's, summed per
        joint (a locked child's with its parent, as the reduced model does).
        """
        model = pin.Model(self.nao.model)
        inertias = [pin.Inertia.Zero() for _ in range(model.njoints)]
        for body in self.skeleton.getBodyNodes():
            frame = model.frames[model.getFrameId(body.getName(), pin.BODY)]
            inertia = body.getInertia()
            link = pin.Inertia(
                inertia.getMass(), np.asarray(inertia.getLocalCOM()), inertia.getMoment()
            )
            inertias[frame.parentJoint] += frame.placement.act(link)
        for i in range(1, model.njoints):
            model.inertias[i] = inertias[i]
        mass = float(sum(inertia.mass for inertia in model.inertias))
        return dataclasses.replace(self.nao, model=model, total_mass_kg=mass)

    def _perturb_plant(self, error: PlantError) -> np.ndarray:
        """Scale and shift every link's mass and CoM in the DART plant; return the encoder offsets.

        Scale and shift every link's mass and CoM in the DART plant; return the encoder
        offsets (na,). Drawn from a stream of the seed of its own (the sensor noise keeps
        its stream), so the same seed gives the same plant.
        """
        rng = np.random.default_rng([self.seed, 1])
        for body in self.skeleton.getBodyNodes():
            inertia = body.getInertia()
            scale = 1.0 + rng.uniform(-error.mass_fraction, error.mass_fraction)
            com = np.asarray(inertia.getLocalCOM()) + rng.uniform(
                -error.com_offset_m, error.com_offset_m, 3
            )
            body.setInertia(
                dart.dynamics.Inertia(
                    inertia.getMass() * scale, com, np.asarray(inertia.getMoment()) * scale
                )
            )
        return rng.uniform(-error.encoder_offset_rad, error.encoder_offset_rad, self.nao.na)

    def _hip_yaw_pitch_indices(self) -> tuple[int, int] | None:
        present = [name in self.nao.joint_names for name in HIP_YAW_PITCH]
        if not any(present):
            return None
        if not all(present):
            raise ModelError(
                "LHipYawPitch and RHipYawPitch are one motor: lock both or neither "
                f"(actuated here: {[n for n, p in zip(HIP_YAW_PITCH, present, strict=True) if p]})"
            )
        return self.nao.joint_index(HIP_YAW_PITCH[0]), self.nao.joint_index(HIP_YAW_PITCH[1])

    # --- Backend interface -----------------------------------------------------------------

    @property
    def info(self) -> BackendInfo:
        """Position actuation at the profile's cycle, the profile's gyro, ground truth by default.

        Position actuation at the profile's cycle; the profile's gyro; ground truth unless
        built with ``ground_truth=False``.
        """
        return BackendInfo(
            actuation="position",
            control_period_s=self.profile.cycle_s,
            physics_dt_s=self.physics_dt,
            has_yaw_gyro=self.profile.has_yaw_gyro,
            has_ground_truth=self.ground_truth,
        )

    @property
    def last_cycle(self) -> CycleTrace | None:
        """The physics steps of the last :meth:`step` (None after a reset)."""
        return self._trace

    @property
    def position_loop_stiffness(self) -> np.ndarray:
        """``servo_law: pd``: the controller's joints' loop stiffness K, N·m/rad."""
        if not self._pd:
            raise NaowbcError("the rigid servos (servo_law: constraint) have no loop stiffness")
        return self._pd_gains.stiffness[: self.nao.na].copy()

    @property
    def gyro_bias(self) -> np.ndarray:
        """The current gyro bias, rad/s (ground truth, for metrics and tests)."""
        return self._gyro_bias.copy()

    @property
    def applied_command(self) -> PositionCommand:
        """The command the controller's joints' servos follow now.

        The command the controller's joints' servos follow now (after latency, limits and
        hip coupling).
        """
        u, s = self._applied
        na = self.nao.na
        return PositionCommand(u[:na].copy(), s[:na].copy())

    def reset(
        self,
        q: np.ndarray,
        v: np.ndarray,
        initial_command: PositionCommand | None = None,
    ) -> EmulatedObservation | RobotReading:
        """Put the robot in state ``(q, v)`` at time 0; return ground truth and sensors.

        Until the first command takes effect (``latency_cycles``), the servos follow
        ``initial_command``, by default the reset joint angles at stiffness 1 (a robot
        already holding its posture). The noise generator is re-seeded.
        """
        v = np.asarray(v, dtype=float)
        if self.fixed_base and v.shape == (self.nao.nv,) and np.any(v[:6] != 0.0):
            raise NaowbcError("a fixed-base robot must be reset with zero torso velocity")
        # A fresh collision detector: Bullet keeps contact caches across steps, and a run
        # after a reset would differ from the first one in the last digits (then more).
        self.world.setCollisionDetector(COLLISION_DETECTORS[self._collision_detector]())
        obs = self.sim.reset(q, v)
        na = self.nao.na
        if initial_command is None:
            initial_command = PositionCommand(obs.q[7:].copy(), np.ones(na))
        command = self._latch(initial_command)
        self._applied = command
        self._queue = deque([command] * self.profile.latency_cycles)
        self._positions = self.skeleton.getPositions()
        self._velocities = self.skeleton.getVelocities()
        self._ref_y = self._positions[self._plant_dofs].copy()
        self._ref_v = self._velocities[self._plant_dofs].copy()
        self._hold_hip_reference()
        self._loaded_contacts = []  # none known before the first contact solve
        self._gap = np.zeros(len(self._plant_joints))  # the gearboxes' play, centred
        self._accel_point_velocity = np.asarray(
            self._torso.getLinearVelocity(self._accel_offset)
        ).copy()
        self._trace = None

        self._rng = np.random.default_rng(self.seed)
        self._gyro_bias = self._rng.normal(0.0, self.profile.gyro_bias_initial_sigma, 3)
        imu_world = self._imu_world_rotation()
        self._angles = np.array(
            [math.atan2(imu_world[2, 1], imu_world[2, 2]), -math.asin(imu_world[2, 0])]
        )
        specific_force = imu_world.T @ np.array([0.0, 0.0, GRAVITY_MPS2])
        return self._with_sensors(obs, specific_force, dt=0.0)

    def step(
        self,
        command: Command,
        duration_s: float | None = None,
        external_forces: Sequence[ExternalForce] = (),
    ) -> EmulatedObservation | RobotReading:
        """Advance exactly one low-level cycle.

        Advance exactly one low-level cycle (``duration_s``, if given, must be the
        profile's cycle). ``command``, a :class:`PositionCommand`, acts from the next cycle
        (after ``latency_cycles``); this cycle runs the command latched earlier.
        ``external_forces`` (pushes, as on the ``dart`` backend) act for this cycle.
        """
        if self._rng is None:
            raise NaowbcError("reset the emulated backend before stepping it")
        if duration_s is not None and abs(duration_s - self.profile.cycle_s) > 1e-9:
            raise NaowbcError(
                f"step duration {duration_s!r} s: the emulated {self.profile.name} takes one "
                f"command per cycle of {self.profile.cycle_s} s"
            )
        latched = self._latch(command)
        if self.profile.latency_cycles == 0:
            self._applied = latched
        else:
            self._applied = self._queue.popleft()
            self._queue.append(latched)
        u, s = self._applied
        limit = s * self.servos.stall
        pushes = self._pushes = self.sim.resolve_pushes(external_forces)

        h = self.physics_dt
        idx = self._plant_dofs
        motors = self.servos.motors
        tracking_rate = 1.0 / self.profile.servo_tracking_time_s
        speed = self.servos.V
        n, na = self._substeps, self.nao.na
        times = np.empty(n)
        trace_q, trace_v = np.empty((n, na)), np.empty((n, na))
        trace_tau, trace_target = np.empty((n, na)), np.empty((n, na))
        gravity = np.array([0.0, 0.0, -GRAVITY_MPS2])
        specific_force_sum = np.zeros(3)
        for k in range(n):
            q, qd = self._positions[idx], self._velocities[idx]
            if self._pd:
                target, tau, motor = self._position_loop_step(u, s, q, qd, limit)
                trace_q[k], trace_v[k] = self._positions[idx[:na]], self._velocities[idx[:na]]
                trace_tau[k], trace_target[k] = tau[:na], target[:na]
                times[k] = self.time_s
                specific_force_sum += self._accel_step(gravity)
                continue
            target, rate = self._servo_targets(u, s, q, qd)
            self._commands[idx] = np.clip(rate + tracking_rate * (target - q), -speed, speed)
            self.skeleton.setCommands(self._commands)
            lower, upper = motors.torque_bounds(qd)  # the motor at this speed
            friction = self._gearbox_friction(qd)
            moving = friction != 0.0  # a joint at rest: stiction, up to ±τ_c either way
            stiction = np.where(moving, 0.0, motors.coulomb_friction_nm)
            self._force_lower[idx] = np.clip(lower, -limit, limit) + friction - stiction
            self._force_upper[idx] = np.clip(upper, -limit, limit) + friction + stiction
            self.skeleton.setForceLowerLimits(self._force_lower)
            self.skeleton.setForceUpperLimits(self._force_upper)
            self.sim.advance(pushes)  # raises DivergenceError on a diverged state
            self._positions, self._velocities = self.sim.positions, self.sim.velocities
            # the drive train's torque (motor and gearbox friction: one constraint), and the
            # motor's share for the envelope (a joint that was at rest held partly by
            # stiction, a share we cannot tell apart: all of it counts as the motor's)
            tau = np.asarray(self.skeleton.getJointConstraintImpulses())[idx] / h
            self.sim.record_physics_step((tau - friction)[:na])
            specific_force_sum += self._accel_step(gravity)
            times[k] = self.time_s
            trace_q[k], trace_v[k] = self._positions[idx[:na]], self._velocities[idx[:na]]
            trace_tau[k], trace_target[k] = tau[:na], target[:na]
        self._trace = CycleTrace(times, trace_q, trace_v, trace_tau, trace_target)
        obs = self.sim.observe(with_forces=True)
        specific_force = self._imu_rotation.T @ (specific_force_sum / n)
        return self._with_sensors(obs, specific_force, dt=self.profile.cycle_s)

    def _accel_step(self, gravity: np.ndarray) -> np.ndarray:
        """The accelerometer point's specific force over the last physics step, torso frame.

        The accelerometer point's specific force over the last physics step, torso
        frame; remembers the point's velocity for the next.
        """
        point_velocity = np.asarray(self._torso.getLinearVelocity(self._accel_offset))
        rotation = np.asarray(self._torso.getTransform().rotation())
        acceleration = (point_velocity - self._accel_point_velocity) / self.physics_dt
        force = rotation.T @ (acceleration - gravity)
        self._accel_point_velocity = point_velocity
        return force

    # --- servos ----------------------------------------------------------------------------

    def _position_loop_gains(self) -> PositionLoopGains:
        """``servo_law: pd``: each plant joint's stiffness, unloaded inertia and damping.

        ``servo_law: pd``: each plant joint's stiffness ``K = τ_s / e_sat``, its
        unloaded inertia ``J`` (the diagonal of DART's mass matrix with the torso welded,
        at the zero posture, before any plant error: the nominal robot) and damping
        ``B = 2 ζ √(K J)``.
        """
        positions = self.skeleton.getPositions()
        self.skeleton.setPositions(np.zeros_like(positions))
        inertia = np.diag(np.asarray(self.skeleton.getMassMatrix()))[self._plant_dofs].copy()
        self.skeleton.setPositions(positions)
        return position_loop_gains(self.profile, self.servos, inertia)

    def _position_loop_step(
        self, u: np.ndarray, s: np.ndarray, q: np.ndarray, qd: np.ndarray, limit: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """One physics step of ``servo_law: pd``.

        One physics step of ``servo_law: pd``; returns (reference y, the drive train's
        torque, the motor's torque) per plant joint.
        """
        h, idx, gains = self.physics_dt, self._plant_dofs, self._pd_gains
        motors = self.servos.motors
        yd_old = self._ref_v.copy()
        y, yd = self._servo_targets(u, s, q, qd)
        ydd = (yd - yd_old) / h  # the reference's acceleration over the step
        K, B, J = gains.stiffness, gains.damping, gains.inertia
        # Backward Euler: τ = K (y − q₁) + B (ẏ − q̇₁) + J ÿ with q̇₁ = q̇ + h a, q₁ = q + h q̇₁
        # (q the joint angle, as the encoder reads it), a predicted below. The
        # feedforward also carries the gearbox friction the reference motion meets (the
        # PT2 fits were measured on joints with their friction).
        explicit = K * (y - q - h * qd) + B * (yd - qd) + J * ydd - self._gearbox_friction(yd)
        # Gear backlash: a joint whose motor side is crossing the dead band gets no torque
        engaged = self._gear_engaged(explicit, qd, h)
        explicit = explicit * engaged
        K, B = K * engaged, B * engaged
        implicit = h * B + h * h * K
        mass = np.array(self.skeleton.getMassMatrix())
        rhs = -np.asarray(self.skeleton.getCoriolisAndGravityForces())
        rhs[idx] -= motors.viscous_friction_nms * qd
        # the last step's joint constraint forces (stiction) stand in for this step's:
        # bounded by the friction, they carry no servo torque; an end stop is held as one
        dynamics = StepDynamics(
            mass, rhs, idx, self._joint_dofs_all if self.fixed_base else None,
            np.asarray(self.skeleton.getJointConstraintImpulses())[idx] / h,
            self.sim.positions[idx], self._lower, self._upper,
        )  # fmt: skip
        # Predict with the contacts that bore load in the last step; if this step's contact
        # solve loads another set (a foot lands, lifts or tips), step again from the same
        # state with that set, so the servo's implicit terms see the contacts they act on.
        contacts = self._loaded_contacts
        saved = self.sim.save()
        for attempt in range(2):
            jacobian = self.sim.contact_jacobian(contacts)
            motor = backward_euler_torques(
                self.servos.motors, dynamics, jacobian, explicit, implicit, qd, limit, h,
            )  # fmt: skip
            loaded = self._advance_with(motor, qd)
            if attempt == 1 or contact_keys(loaded) == contact_keys(contacts):
                break
            self.sim.undo_step(saved)
            contacts = loaded
        # The torque lies inside the envelope at the end speed the step predicted; the
        # step's real end speed (DART's contact and friction solve, a gear engaging in its
        # play) may leave it outside: then the step is taken again with it clipped there.
        motor, restepped = restep_into_envelope(
            motors, self.sim, saved, motor, idx, qd, limit,
            lambda torque: self._advance_with(torque, qd),
        )  # fmt: skip
        self._loaded_contacts = loaded if restepped is None else restepped
        self._positions, self._velocities = self.sim.positions, self.sim.velocities
        # the drive train: motor, viscous friction, and DART's Coulomb friction and end stops
        impulses = np.asarray(self.skeleton.getJointConstraintImpulses())[idx]
        tau = self._forces[idx] + impulses / h
        self.sim.record_physics_step(motor[: self.nao.na])
        return y, tau, motor

    def _advance_with(
        self, motor: np.ndarray, qd: np.ndarray
    ) -> list[tuple[dart.dynamics.BodyNode, np.ndarray]]:
        """One physics step with the motors' torques ``motor`` (viscous friction at ``qd``).

        Returns the step's ground contacts that bore load; raises DivergenceError on a
        diverged state.
        """
        self._forces[self._plant_dofs] = motor - self.servos.motors.viscous_friction_nms * qd
        self.skeleton.setForces(self._forces)
        self.sim.advance(self._pushes)
        return self.sim.loaded_ground_contacts()

    def _gear_engaged(self, drive: np.ndarray, qd: np.ndarray, h: float) -> np.ndarray:
        """Which joints the motor drives through the gearbox's dead band this step.

        Which joints the motor drives through the gearbox's dead band this step. The
        motor side sits ``gap`` ahead of the joint, ``|gap| <= gear_backlash_rad / 2``; a
        joint is driven while the gap is closed on the side its drive pushes. Otherwise
        the motor turns freely across the band at the speed its drive asks unloaded
        (``u ω₀ = drive / B`` with ``B = τ_s / ω₀``, its back-EMF: the rotor's inertia is
        not modelled, so it is at that speed at once) while the joint moves on its own,
        ``gap += h (drive / B − q̇)``, and takes hold from the next step on.
        """
        half = 0.5 * self.profile.gear_backlash_rad
        if half == 0.0:
            return np.ones_like(drive, dtype=bool)
        side = np.sign(drive)
        engaged = (side != 0.0) & (side * self._gap >= half)
        motors = self.servos.motors
        free_speed = np.clip(
            drive / motors.back_emf_damping_nms,
            -motors.no_load_speed_rad_s,
            motors.no_load_speed_rad_s,
        )
        crossing = np.clip(self._gap + h * (free_speed - qd), -half, half)
        self._gap = np.where(engaged, self._gap, crossing)
        return engaged

    def _latch(self, command: Command) -> tuple[np.ndarray, np.ndarray]:
        """Validate a command; return (positions clipped to the limits, stiffness).

        Validate a command; return (positions clipped to the limits, stiffness), with the
        right hip yaw-pitch following the left one.
        """
        positions, stiffness = command_arrays(
            command, self.nao.na, "the emulated NAO is position controlled: it"
        )
        if not np.isfinite(positions).all():
            bad = [self.nao.joint_names[i] for i in np.flatnonzero(~np.isfinite(positions))]
            raise NaowbcError(f"non-finite position command on {', '.join(bad)}")
        out = np.flatnonzero(~((stiffness >= 0.0) & (stiffness <= 1.0)))
        if out.size:
            names = ", ".join(f"{self.nao.joint_names[i]} = {float(stiffness[i])!r}" for i in out)
            raise NaowbcError(f"stiffness must be in [0, 1]: {names}")
        # the plant's command: the locked joints' servos hold their angles at stiffness 1
        positions = np.concatenate([positions, self._locked_angles])
        stiffness = np.concatenate([stiffness, np.ones(len(self._locked_angles))])
        left, right = self._plant_hyp
        positions[right], stiffness[right] = positions[left], stiffness[left]
        return np.clip(positions, self._lower, self._upper), stiffness

    def _gearbox_friction(self, qd: np.ndarray) -> np.ndarray:
        """The gearbox's kinetic friction on joints moving at ``qd``.

        The gearbox's kinetic friction on joints moving at ``qd``: ``−τ_c sign(q̇) − d q̇``
        (0 on a joint at rest, below 1e-6 rad/s).
        """
        motors = self.servos.motors
        kinetic = -motors.coulomb_friction_nm * np.sign(qd) - motors.viscous_friction_nms * qd
        return np.where(np.abs(qd) > 1e-6, kinetic, 0.0)

    def _hold_hip_reference(self) -> None:
        left, right = self._plant_hyp
        self._ref_y[right], self._ref_v[right] = self._ref_y[left], self._ref_v[left]

    def _servo_targets(
        self, u: np.ndarray, s: np.ndarray, q: np.ndarray, qd: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """``(y, ẏ)`` of every joint's servo reference for this physics step (at its end)."""
        sv, h = self.servos, self.physics_dt
        y, yd = self._ref_y, self._ref_v
        free = s <= 0.0  # a limp joint's reference follows the joint
        if free.any():
            y[free], yd[free] = q[free], np.clip(qd, -sv.V, sv.V)[free]
            self._hold_hip_reference()
        # Exact step of the linear PT2 (u held), then the velocity cap; a capped step moves
        # the position with the mean of the start and capped end velocities.
        phi = self._pt2_transition
        error = y - sv.K * u
        y_new = sv.K * u + phi[0, 0] * error + phi[0, 1] * yd
        yd_new = phi[1, 0] * error + phi[1, 1] * yd
        capped = np.abs(yd_new) > sv.V
        if capped.any():
            yd_new = np.clip(yd_new, -sv.V, sv.V)
            y_new = np.where(capped, y + 0.5 * h * (yd + yd_new), y_new)
        self._ref_y, self._ref_v = y_new, yd_new
        self._hold_hip_reference()
        return self._ref_y.copy(), self._ref_v.copy()

    # --- sensors ---------------------------------------------------------------------------

    def _imu_world_rotation(self) -> np.ndarray:
        return np.asarray(self._torso.getTransform().rotation()) @ self._imu_rotation

    def _with_sensors(
        self, obs: Observation, specific_force: np.ndarray, dt: float
    ) -> EmulatedObservation | RobotReading:
        profile, rng = self.profile, self._rng
        assert rng is not None  # set by reset
        if dt > 0.0:
            walk = profile.gyro_bias_walk * math.sqrt(dt) * rng.standard_normal(3)
            self._gyro_bias = self._gyro_bias + walk
        omega = self._imu_rotation.T @ obs.v[3:6]
        gyro = omega + self._gyro_bias + profile.gyro_noise * rng.standard_normal(3)
        gyro = np.clip(gyro, -profile.gyro_range, profile.gyro_range)
        accel = specific_force + profile.accel_noise * rng.standard_normal(3)
        accel = np.clip(accel, -profile.accel_range, profile.accel_range)
        if not profile.has_yaw_gyro:
            gyro[2] = np.nan
        if dt > 0.0:
            self._update_angles(gyro, accel, dt)

        fsr = {}
        for side in FOOT_SIDES:
            wrench = obs.foot_wrench_world[side]
            rotation = np.asarray(self._bodies[FOOT_BODIES[side]].getTransform().rotation())
            force, moment = rotation.T @ wrench[:3], rotation.T @ wrench[3:]
            normal = float(force[2])
            cells = np.zeros(4)
            if normal > MIN_FOOT_FORCE_N:
                cop = np.array([-moment[1] / normal, moment[0] / normal])
                cells = self._fsr[side].forces(normal, cop)
            kg = cells / GRAVITY_MPS2 + profile.fsr_noise_kg * rng.standard_normal(4)
            kg = np.clip(kg, 0.0, profile.fsr_range_kg)
            kg[kg < profile.fsr_zero_threshold] = 0.0
            fsr[side] = kg

        joints = quantize_angle(obs.q[7:] + self._encoder_offsets, profile.encoder_bits)
        if self._hyp is not None:
            left, right = self._hyp
            joints[right] = joints[left]
        sensors = NaoSensors(
            time_s=obs.time_s,
            joint_positions=joints,
            gyro_rad_s=gyro,
            accel_mps2=accel,
            fsr_kg=fsr,
            angle_xy_rad=self._angles.copy(),
            stiffness=self._applied[1][: self.nao.na].copy(),
        )
        if not self.ground_truth:
            return RobotReading(obs.time_s, sensors)
        base = {f.name: getattr(obs, f.name) for f in dataclasses.fields(Observation)}
        return EmulatedObservation(**base, sensors=sensors)

    def _update_angles(self, gyro: np.ndarray, accel: np.ndarray, dt: float) -> None:
        """Complementary filter (our stand-in for the on-board AngleX/AngleY fusion)."""
        roll, pitch = self._angles
        wx, wy = gyro[0], gyro[1]
        wz = gyro[2] if self.profile.has_yaw_gyro else 0.0
        sr, cr, tp = math.sin(roll), math.cos(roll), math.tan(pitch)
        predicted = self._angles + dt * np.array(
            [wx + sr * tp * wy + cr * tp * wz, cr * wy - sr * wz]
        )
        measured = np.array(
            [math.atan2(accel[1], accel[2]), math.atan2(-accel[0], math.hypot(accel[1], accel[2]))]
        )
        tau = self.profile.angle_filter_time_constant_s
        gain = dt / (tau + dt)  # 1 − α with α = τ / (τ + dt)
        error = (measured - predicted + math.pi) % (2.0 * math.pi) - math.pi
        self._angles = predicted + gain * error
