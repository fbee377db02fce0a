"""The safety layer's settings and the per-joint limits it enforces.

The safety layer's settings and the per-joint limits it enforces (docs/nao-hardware.md
§12). Every number is named here with its source; the code elsewhere only uses them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from naowbc.actuators import JointMotors
from naowbc.errors import NaowbcError
from naowbc.model import GRAVITY_MPS2, NaoModel

# --- command sanitation ------------------------------------------------------------------

#: Fraction of each joint's motor no-load speed allowed as the per-cycle step of the
#: position command. 1.0: the no-load speed is the fastest an unloaded motor turns
#: (docs/nao-hardware.md §4); a command moving faster cannot be followed, it only builds a
#: position error that the servo closes at its torque limit, i.e. a jerk. A smaller fraction
#: would also cut commands the joint can follow (B-Human measured V5 leg joints at up to
#: 1.25 times the V5 no-load figure, §5.2, when the body throws them).
STEP_SPEED_FRACTION = 1.0

# --- sensor checks -----------------------------------------------------------------------

#: How far (rad) a joint reading may lie beyond its model limit before it is a fault: 0.1
#: rad (5.7°) covers B-Human's limits beyond the URDF's (hip pitch −93° against −88°,
#: docs/nao-hardware.md §2.2), encoder resolution (0.0015 rad, §7.1) and calibration
#: offsets; a reading further out is a broken encoder or a wrong joint map.
JOINT_RANGE_MARGIN_RAD = 0.1
#: The IMU's nominal ranges, docs/nao-hardware.md §7.2: gyro ≈ 500 °/s, accelerometer ≈ 2 g.
GYRO_RANGE_RAD_S = math.radians(500.0)
ACCEL_RANGE_MPS2 = 2.0 * GRAVITY_MPS2
#: A reading beyond this multiple of the nominal range cannot be a measurement (the sensor
#: saturates at its range; the ranges are published as "≈", so 50 % headroom).
IMU_RANGE_MARGIN = 1.5
#: FSR cells: a reading below −this (kg) is a fault (the cells' sensitivity is about 40 g,
#: §7.3; a calibrated cell may read a little below 0).
FSR_NEGATIVE_TOLERANCE_KG = 0.04
#: FSR cells: a reading above this (kg) is a fault: about twice the robot's weight (5.3 kg
#: V5, 5.48 kg NAO6, §3) on a single cell, more than standing or stepping puts on it.
FSR_MAX_KG = 10.0
#: Reported stiffness outside [−this, 1 + this] is a fault (LoLA sends float32).
STIFFNESS_TOLERANCE = 1e-3
#: Every sensor value unchanged for this long is a fault (frozen): B-Human treats a gyro
#: frozen for more than 1 s as a disconnect (GyroOffsetProvider); values legitimately
#: repeat from one frame to the next, so a single repeat is not.
FROZEN_TIMEOUT_S = 1.0
#: Temperature status (docs/nao-hardware.md §5.1): 1 hot (warning), 2 and 3 the firmware
#: has cut the stiffness (fault).
TEMPERATURE_WARNING_STATUS = 1
TEMPERATURE_FAULT_STATUS = 2
#: Battery charge (fraction) below which a warning is recorded: B-Human's `batteryLow = 5`
#: (%, robotHealthProvider.cfg).
BATTERY_LOW_FRACTION = 0.05

# --- start, fall ------------------------------------------------------------------------

#: Start only if |AngleX| and |AngleY| and the accelerometer's tilt are below this (rad):
#: Nao Devils stand up only with |AngleX|, |AngleY| < 0.2 rad (naodevilsbase.cpp).
UPRIGHT_TILT_RAD = 0.2
#: ... and the accelerometer's norm within this fraction of g (a robot carried, shaken or
#: in free fall does not start). Ours: the accelerometer noise is 0.15 m/s² (§7.2).
UPRIGHT_ACCEL_TOLERANCE = 0.2
#: Falling: the on-board pitch leaves [−0.4, 0.6] rad (HULKs
#: `falling_angle_threshold_forward`); roll beyond ±0.4 rad (ours: HULKs' backward figure
#: for the sideways direction, where the support is narrowest) ...
FALL_PITCH_FORWARD_RAD = 0.6
FALL_PITCH_BACKWARD_RAD = 0.4
FALL_ROLL_RAD = 0.4
#: ... while tilting further away from upright faster than this (rad/s): B-Human's
#: `maxGyroToRegainStableState = 10deg` (per s) is the rate under which a robot counts as
#: stable again.
FALL_MIN_RATE_RAD_S = math.radians(10.0)
#: A torso tilted beyond this (rad) has fallen, moving or not: the fall criterion of
#: docs/design.md §3 (45°).
FALLEN_TILT_RAD = math.radians(45.0)
#: Chest button held this long stops the run (B-Human, Nao Devils).
CHEST_BUTTON_HOLD_S = 3.0


@dataclass(frozen=True)
class SafetyConfig:
    """The scenario's safety settings and the durations of the sequences.

    The scenario's safety settings (``backend.start_ramp_s``, ``backend.stop_stiffness``,
    ``backend.stop_ramp_s``) and the durations of the sequences, in s.

    - ``start_ramp_s``: stiffness 0 → target while the measured positions are held (1 s:
      mc_naoqi ramps 0 → 1 in 100 steps of 10 ms).
    - ``crouch_s``: stop: interpolation to the crouch (2 s: B-Human's sitDown).
    - ``stop_stiffness`` and ``stop_ramp_s``: stop: then stiffness → this over this (0 and
      1 s: B-Human ends at 0; mc_naoqi ramps to 0 over 1 s).
    - ``fall_early_s``: fall protection: the first phase, at the teams' higher stiffness,
      so that the posture is reached (B-Human `highStiffnessDuration = 100` ms).
    """

    start_ramp_s: float = 1.0
    crouch_s: float = 2.0
    stop_stiffness: float = 0.0
    stop_ramp_s: float = 1.0
    fall_early_s: float = 0.1

    def __post_init__(self) -> None:
        for name in ("start_ramp_s", "crouch_s", "stop_ramp_s", "fall_early_s"):
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value >= 0):
                raise NaowbcError(f"safety: {name} = {value!r}: a number of seconds >= 0")
        if not (
            isinstance(self.stop_stiffness, (int, float)) and 0.0 <= self.stop_stiffness <= 1.0
        ):
            raise NaowbcError(f"safety: stop_stiffness = {self.stop_stiffness!r}: in [0, 1]")


@dataclass(frozen=True, eq=False)
class JointLimits:
    """Per joint, the position limits, the largest command step per cycle and the cycle.

    Per joint, in ``joint_names`` order: position limits ``lower``, ``upper`` (rad), the
    largest command step per cycle ``max_step`` (rad), and the cycle ``period_s``.
    ``hip_yaw_pitch``: the indices (left, right) of the one-motor pair, or None.
    """

    joint_names: tuple[str, ...]
    lower: np.ndarray
    upper: np.ndarray
    max_step: np.ndarray
    period_s: float
    hip_yaw_pitch: tuple[int, int] | None

    def index(self, name: str) -> int:
        """The index of joint ``name`` in ``joint_names``."""
        return self.joint_names.index(name)


def joint_limits(nao: NaoModel, motors: JointMotors, period_s: float) -> JointLimits:
    """The limits of ``nao``'s joints.

    The limits of ``nao``'s joints: the model's position limits, and per cycle of
    ``period_s`` a step of :data:`STEP_SPEED_FRACTION` × the motor's no-load speed
    (``motors`` in ``nao.joint_names`` order, e.g. ``robot_description.joint_motors``).
    """
    if not (math.isfinite(period_s) and period_s > 0):
        raise NaowbcError(f"safety: control period {period_s!r}: a positive number of seconds")
    speed = np.asarray(motors.no_load_speed_rad_s, dtype=float)
    if speed.shape != (nao.na,) or not np.all(np.isfinite(speed) & (speed > 0)):
        raise NaowbcError(
            f"safety: needs a finite positive no-load speed for each of the {nao.na} joints"
        )
    lower, upper = nao.position_limits
    names = tuple(nao.joint_names)
    hyp = None
    if "LHipYawPitch" in names and "RHipYawPitch" in names:
        hyp = (names.index("LHipYawPitch"), names.index("RHipYawPitch"))
    return JointLimits(names, lower, upper, STEP_SPEED_FRACTION * speed * period_s, period_s, hyp)
