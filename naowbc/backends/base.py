"""The backend interface (docs/design.md §6): what every simulated or real robot offers the runner.

A backend is driven in ticks: :meth:`Backend.reset` puts the robot in a state, then each
:meth:`Backend.step` holds a command (joint torques, or joint positions and stiffness) for
a duration and returns an :class:`Observation` (ground truth) or, on a robot without
ground truth, a :class:`RobotReading`. Conventions (docs/design.md §4): world frame
z up, x forward, y left; SI units; ``q, v`` in Pinocchio's convention for the controller's
(possibly reduced) model, ``tau`` ordered as :attr:`NaoModel.joint_names`.
"""

from __future__ import annotations

import abc
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np

from naowbc.errors import NaowbcError

FOOT_SIDES = ("left", "right")


@dataclass(frozen=True, eq=False)
class ExternalForce:
    """A push: a world-frame force on a body, at a point of it or at its centre of mass.

    A push: the world-frame force ``force_world`` (3,) in N on the body (link) ``body``,
    applied at ``point_body`` (3,), m in the body's (link) frame, or at the body's centre of
    mass when None.
    """

    body: str
    force_world: np.ndarray
    point_body: np.ndarray | None = None


@dataclass(frozen=True, eq=False)
class PhysicsSteps:
    """Ground truth at the end of every physics step since the previous observation.

    Ground truth at the end of every physics step since the previous observation (one
    sample at a reset), so that a fall is seen at the physics step where it happens, not
    only at the last step of a control cycle.

    - ``time_s``: (n,) the end of each step.
    - ``torso_up_z``: (n,) the world z component of the torso's z axis, cos(tilt).
    - ``com_height_m``: (n,) the robot's CoM height above the ground plane z = 0.
    - ``non_foot_ground_contact``: per step, the sorted names of robot bodies other than
      the feet that touch the ground.
    - ``joint_velocities``: (n, na) rad/s and ``joint_torques``: (n, na) N·m, the
      actuators' torques over each step (zero at a reset), in ``joint_names`` order.
    """

    time_s: np.ndarray
    torso_up_z: np.ndarray
    com_height_m: np.ndarray
    non_foot_ground_contact: tuple[tuple[str, ...], ...]
    joint_velocities: np.ndarray
    joint_torques: np.ndarray


@dataclass(frozen=True, eq=False)
class Observation:
    """What the backend reports after a reset or a step.

    - ``time_s``: simulated (or robot) time since the reset.
    - ``q, v``: the robot state in Pinocchio convention of the controller's model
      (``[p, quat xyzw, joints]``, ``[v_lin, ω]`` local then joint rates). Ground truth for
      the ``dart`` backend.
    - ``foot_contact``: ``{"left": bool, "right": bool}``, a foot touches the ground.
    - ``foot_wrench_world``: per foot, ``[f, m]`` (6,) the ground contact force on the foot
      and its moment about the sole-frame origin, both in world axes.
    - ``cop_world``: (3,) centre of pressure of both feet on the ground plane (z = 0); NaN
      when the feet carry no vertical force.
    - ``non_foot_ground_contact``: names of robot bodies other than the feet that touched
      the ground at any physics step since the previous observation (a fall), sorted.
    - ``ball_position``: (3,) ball centre in the world, or None without a ball.
    - ``physics_steps``: the truth at every physics step since the previous observation
      (:class:`PhysicsSteps`), or None for a backend without ground truth.
    """

    time_s: float
    q: np.ndarray
    v: np.ndarray
    foot_contact: Mapping[str, bool]
    foot_wrench_world: Mapping[str, np.ndarray]
    cop_world: np.ndarray
    non_foot_ground_contact: tuple[str, ...] = ()
    ball_position: np.ndarray | None = None
    physics_steps: PhysicsSteps | None = None

    @property
    def fell(self) -> bool:
        """A body other than a foot touches the ground (a fall criterion, docs/design.md §3)."""
        return bool(self.non_foot_ground_contact)


class Backend(abc.ABC):
    """A robot the runner can reset and step: one contract for simulated and real robots.

    A robot the runner can reset and step (docs/design.md §6): one contract for simulated
    and real robots. Use as a context manager to close it.

    A backend declares what it is (:attr:`info`: actuation, control period, physics step,
    yaw gyro, ground truth) and the runner picks its loop from that, never from a type
    name. :meth:`step` takes the :data:`Command` of its actuation; a backend with ground
    truth returns an :class:`Observation` (an :class:`EmulatedObservation` when it also
    reports a NAO's sensors), one without returns a :class:`RobotReading`. A backend that
    meets a robot fault raises :class:`naowbc.errors.RobotFault`.
    """

    @property
    @abc.abstractmethod
    def info(self) -> BackendInfo:
        """What this backend is (:class:`BackendInfo`)."""

    @abc.abstractmethod
    def reset(self, q: np.ndarray, v: np.ndarray) -> Observation | RobotReading:
        """Put the robot in state ``(q, v)`` at time 0 with no forces; return what it sees.

        Put the robot in state ``(q, v)`` at time 0 with no forces; return what it sees.
        A real robot connects and returns its first reading; it ignores ``q, v``.
        """

    @abc.abstractmethod
    def step(
        self,
        command: Command,
        duration_s: float,
        external_forces: Sequence[ExternalForce] = (),
    ) -> Observation | RobotReading:
        """Apply ``command`` for ``duration_s``.

        Apply ``command`` (a :class:`TorqueCommand` or a :class:`PositionCommand`, as
        :attr:`info` says) for ``duration_s``.

        ``external_forces`` (pushes, simulation only) act for this whole step.
        ``duration_s`` must be a positive integer multiple of ``info.physics_dt_s`` (to
        within 1e-9 of a step), and equal ``info.control_period_s`` when that is set.
        Raises :class:`naowbc.errors.DivergenceError` when a simulated state blows up and
        :class:`naowbc.errors.RobotFault` when a robot misbehaves.
        """

    def close(self) -> None:  # noqa: B027 - a no-op is a valid default
        """Release resources (sockets, viewers). Idempotent."""

    def __enter__(self) -> Backend:
        return self

    def __exit__(self, *exc_info: object) -> None:
        self.close()


# --- a position-controlled NAO as a controller meets it (docs/design.md §6, ``emulated``) -------


@dataclass(frozen=True, eq=False)
class NaoSensors:
    """What a real NAO reports each low-level cycle (DCM on V4/V5, LoLA on NAO6).

    - ``time_s``: robot time of the reading (the end of the cycle).
    - ``joint_positions``: (na,) rad, encoder readings in :attr:`NaoModel.joint_names`
      order. RHipYawPitch is a copy of LHipYawPitch (one motor, one sensor, as on the
      robot).
    - ``gyro_rad_s``: (3,) angular velocity of the torso in the IMU frame (x forward, y
      left, z up on an upright robot). ``z`` is NaN on a V4 (no yaw gyro).
    - ``accel_mps2``: (3,) specific force ``Rᵀ (a − g)`` of the accelerometer point in the
      IMU frame, with ``g = (0, 0, −9.81)`` in the world: an upright robot at rest reads
      about ``(0, 0, +9.81)``, a robot in free fall ``(0, 0, 0)``. (LoLA's raw sign is
      disputed, docs/nao-hardware.md §7.2; hardware backends convert to this convention.)
    - ``fsr_kg``: ``{"left": (4,), "right": (4,)}`` foot force sensors in kg, cells in the
      order front-left, front-right, rear-left, rear-right.
    - ``angle_xy_rad``: (2,) the on-board torso tilt estimate (AngleX = roll about x,
      AngleY = pitch about y, positive when leaning forward).
    - ``stiffness``: (na,) the stiffness the servos currently apply, in [0, 1].
    - ``temperature_status``: (na,) ints, each joint's temperature status (0 normal, 1 hot,
      2 stiffness reduced by the firmware, 3 stiffness 0), or None when not reported.
    - ``temperature_c``: (na,) °C, or None when not reported.
    - ``battery_charge``: the battery's charge as a fraction in [0, 1], NaN when not
      reported.
    - ``chest_button``: the chest button is pressed.
    """

    time_s: float
    joint_positions: np.ndarray
    gyro_rad_s: np.ndarray
    accel_mps2: np.ndarray
    fsr_kg: Mapping[str, np.ndarray]
    angle_xy_rad: np.ndarray
    stiffness: np.ndarray
    temperature_status: np.ndarray | None = None
    temperature_c: np.ndarray | None = None
    battery_charge: float = float("nan")
    chest_button: bool = False


@dataclass(frozen=True, eq=False)
class PositionCommand:
    """A low-level joint command: target ``positions`` and ``stiffness``.

    A low-level joint command: target ``positions`` (na,) in rad and ``stiffness`` (na,)
    in [0, 1], in :attr:`NaoModel.joint_names` order (the RHipYawPitch entries are ignored
    by a NAO: the hip yaw-pitch motor follows LHipYawPitch).
    """

    positions: np.ndarray
    stiffness: np.ndarray


@dataclass(frozen=True, eq=False)
class TorqueCommand:
    """Joint torques ``torques`` (na,) in N·m, held for the step.

    Joint torques ``torques`` (na,) in N·m, in :attr:`NaoModel.joint_names` order, held
    for the step (a torque-controlled robot: the paper's Sec. VI).
    """

    torques: np.ndarray


Command = TorqueCommand | PositionCommand


def command_arrays(command: object, na: int, who: str) -> tuple[np.ndarray, np.ndarray]:
    """The positions and stiffness of a :class:`PositionCommand` for ``na`` joints.

    The positions and stiffness of a :class:`PositionCommand` for ``na`` joints, as float
    arrays (copies); a :class:`NaowbcError` naming ``who`` (what refuses it) otherwise.
    """
    if not isinstance(command, PositionCommand):
        raise NaowbcError(
            f"{who} takes a PositionCommand (joint positions and stiffness), got "
            f"{type(command).__name__}"
        )
    positions = np.array(command.positions, dtype=float)
    stiffness = np.array(command.stiffness, dtype=float)
    if positions.shape != (na,) or stiffness.shape != (na,):
        raise NaowbcError(
            f"{who}: a PositionCommand needs positions and stiffness of shape ({na},), got "
            f"{positions.shape} and {stiffness.shape}"
        )
    return positions, stiffness


@dataclass(frozen=True)
class BackendInfo:
    """What a backend declares, so that the runner picks its loop from capabilities.

    What a backend declares, so that the runner picks its loop from capabilities, never
    from a type name.

    - ``actuation``: ``"torque"`` (takes :class:`TorqueCommand`) or ``"position"``
      (takes :class:`PositionCommand`).
    - ``control_period_s``: the cycle the robot imposes (10 ms DCM, 12 ms LoLA, 10 ms the
      emulated V5), or None when any multiple of ``physics_dt_s`` is accepted.
    - ``physics_dt_s``: the simulation's internal step, None on a real robot.
    - ``has_yaw_gyro``: the IMU measures the yaw rate (V5, NAO6; not V4).
    - ``has_ground_truth``: observations carry the true state (simulation); a real robot
      reports its sensors only (:class:`RobotReading`).
    """

    actuation: Literal["torque", "position"]
    control_period_s: float | None
    physics_dt_s: float | None
    has_yaw_gyro: bool
    has_ground_truth: bool


@dataclass(frozen=True, eq=False)
class RobotReading:
    """What a robot without ground truth reports each cycle.

    What a robot without ground truth reports each cycle: its sensors, and the
    warnings (``"temperature LKneePitch hot"``, ``"battery 12 %"``) seen this cycle.
    """

    time_s: float
    sensors: NaoSensors
    warnings: tuple[str, ...] = ()


@dataclass(frozen=True, eq=False, kw_only=True)
class EmulatedObservation(Observation):
    """An :class:`Observation` of ground truth plus the robot's own ``sensors``.

    An :class:`Observation` whose base fields are ground truth (for metrics) plus
    ``sensors``: what the robot itself reports (the only thing a controller may use).
    """

    sensors: NaoSensors
