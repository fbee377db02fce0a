"""Start, stop and fall-protection sequences (docs/nao-hardware.md §12).

Pure functions: a sequence is the list of commands to send, one per cycle; the detectors
are functions of one reading (:class:`ChestButtonHold` keeps how long the button has been
held). The postures are the SPL teams' (B-Human, HULKs), named per joint.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np

from naowbc.backends.base import NaoSensors, PositionCommand
from naowbc.model import GRAVITY_MPS2
from naowbc.safety.config import (
    CHEST_BUTTON_HOLD_S,
    FALL_MIN_RATE_RAD_S,
    FALL_PITCH_BACKWARD_RAD,
    FALL_PITCH_FORWARD_RAD,
    FALL_ROLL_RAD,
    FALLEN_TILT_RAD,
    UPRIGHT_ACCEL_TOLERANCE,
    UPRIGHT_TILT_RAD,
    JointLimits,
)
from naowbc.safety.sanitize import couple_hip_yaw_pitch


def _deg(**angles: float) -> dict[str, float]:
    return {name: math.radians(value) for name, value in angles.items()}


#: The safe crouch the stop sequence moves to: B-Human's ``sit`` pose
#: (Config/Robots/Default/staticJointPoses.cfg, the posture its sitDown reaches over 2 s
#: before stiffness goes to 0: knees at 110°, ankles at −45°, arms forward-down), except the
#: hip pitch: −62° instead of B-Human's −40°, so that the torso stands upright (3° forward)
#: over the feet instead of leaning back 25°. A real NAO in B-Human's sit rests on its seat;
#: the emulated NAO has no seat contact and tipped backwards out of it even at stiffness 0.2,
#: while it holds this crouch at 0.2 (docs/nao-hardware.md §12).
CROUCH = _deg(
    HeadYaw=0, HeadPitch=0,
    LShoulderPitch=77, LShoulderRoll=20, LElbowYaw=0, LElbowRoll=-35, LWristYaw=-90,
    RShoulderPitch=77, RShoulderRoll=-20, RElbowYaw=0, RElbowRoll=35, RWristYaw=90,
    LHipYawPitch=0, LHipRoll=0, LHipPitch=-62, LKneePitch=110, LAnklePitch=-45, LAnkleRoll=0,
    RHipYawPitch=0, RHipRoll=0, RHipPitch=-62, RKneePitch=110, RAnklePitch=-45, RAnkleRoll=0,
)  # fmt: skip

_FALL_LEGS_FORWARD = {"HipYawPitch": 0.0, "HipRoll": 0.0, "HipPitch": -0.349, "KneePitch": 1.920,
                      "AnklePitch": -0.785, "AnkleRoll": 0.0}  # fmt: skip
_FALL_LEGS_BACKWARD = {**_FALL_LEGS_FORWARD, "HipPitch": -1.571}


def _sides(arm_left: Mapping[str, float], legs: Mapping[str, float]) -> dict[str, float]:
    """Left values and their mirror image on the right (roll and yaw joints change sign)."""
    table = {}
    for name, value in {**arm_left, **legs}.items():
        mirrored = -value if ("Roll" in name or "Yaw" in name) and name != "HipYawPitch" else value
        table["L" + name], table["R" + name] = value, mirrored
    return table


#: Fall-protection postures, from HULKs' fall protector (etc/parameters/default.json,
#: ``fall_protection.front_early`` / ``back_early``), made symmetric with HULKs' left arm
#: and left leg mirrored (HULKs twists the right arm and hip): falling forward the head
#: goes back (pitch −0.58 rad) and the arms forward and bent; falling backward the head
#: tucks (pitch +0.44 rad), the arms go back, the hips flex to sit. Falling sideways:
#: the crouch (B-Human's ``sit``: arms in, legs together).
FALL_POSTURES: Mapping[str, Mapping[str, float]] = {
    "forward": {
        "HeadYaw": 0.0, "HeadPitch": -0.576,
        **_sides({"ShoulderPitch": 1.047, "ShoulderRoll": 0.0, "ElbowYaw": 2.094,
                  "ElbowRoll": 0.0, "WristYaw": -1.571}, _FALL_LEGS_FORWARD),
    },
    "backward": {
        "HeadYaw": 0.0, "HeadPitch": 0.436,
        **_sides({"ShoulderPitch": 2.094, "ShoulderRoll": 0.262, "ElbowYaw": 0.175,
                  "ElbowRoll": -1.222, "WristYaw": -1.571}, _FALL_LEGS_BACKWARD),
    },
    "left": CROUCH,
    "right": CROUCH,
}  # fmt: skip

#: Fall-protection stiffness per body part: (first ``fall_early_s``, then). The teams
#: start higher so that the posture is reached — B-Human's FallEngine head 0.5, arms 0.3,
#: legs 0.3 (fallEngine.cfg, in %); HULKs the same (head 0.5, arms and legs 0.3) — then
#: drop: about 0.2 everywhere (B-Human and HULKs hold head and legs at 0.2; they let the
#: arms go to 0.05, we keep them at 0.2 so that they stay in front of the head).
FALL_STIFFNESS = {"head": (0.5, 0.2), "arms": (0.3, 0.2), "legs": (0.3, 0.2)}


def body_part(joint: str) -> str:
    """``"head"``, ``"arms"`` or ``"legs"``."""
    if joint.startswith("Head"):
        return "head"
    if any(part in joint for part in ("Shoulder", "Elbow", "Wrist", "Hand")):
        return "arms"
    return "legs"


def posture(table: Mapping[str, float], limits: JointLimits) -> np.ndarray:
    """A posture table as positions in ``limits``' joint order, inside the limits."""
    missing = [name for name in limits.joint_names if name not in table]
    if missing:
        raise KeyError(f"the posture has no angle for {', '.join(missing)}")
    values = np.array([table[name] for name in limits.joint_names])
    return couple_hip_yaw_pitch(np.clip(values, limits.lower, limits.upper), limits)


# --- detectors -----------------------------------------------------------------------------


def tilt_of_accelerometer(accel_mps2: np.ndarray) -> float:
    """The angle (rad) between the measured specific force and the torso's z axis."""
    a = np.asarray(accel_mps2, dtype=float)
    norm = float(np.linalg.norm(a))
    return math.acos(max(-1.0, min(1.0, a[2] / norm))) if norm > 0 else math.pi


def upright_to_start(sensors: NaoSensors) -> str | None:
    """None when the torso is upright enough to start, else why not.

    None when the torso is upright enough to start (|AngleX|, |AngleY| and the
    accelerometer's tilt below :data:`UPRIGHT_TILT_RAD`, its norm within
    :data:`UPRIGHT_ACCEL_TOLERANCE` of g), else why not.
    """
    angles = np.asarray(sensors.angle_xy_rad, dtype=float)
    if np.max(np.abs(angles)) >= UPRIGHT_TILT_RAD:
        return (
            f"torso tilted: AngleX {angles[0]:.3f}, AngleY {angles[1]:.3f} rad "
            f"(both must be within ± {UPRIGHT_TILT_RAD} rad)"
        )
    accel = np.asarray(sensors.accel_mps2, dtype=float)
    tilt = tilt_of_accelerometer(accel)
    if tilt >= UPRIGHT_TILT_RAD:
        return f"accelerometer tilted {tilt:.3f} rad (must be within {UPRIGHT_TILT_RAD} rad)"
    norm = float(np.linalg.norm(accel))
    if abs(norm / GRAVITY_MPS2 - 1.0) > UPRIGHT_ACCEL_TOLERANCE:
        return (
            f"accelerometer reads {norm:.2f} m/s² (within {UPRIGHT_ACCEL_TOLERANCE:.0%} of g "
            "at rest): the robot is moving"
        )
    return None


def beyond_fall_tilt(sensors: NaoSensors) -> str | None:
    """The direction in which the torso's angles are past the fall thresholds, or None.

    The direction (``"forward"``, ``"backward"``, ``"left"``, ``"right"``) in which the
    torso's on-board angles are past the fall thresholds, the most exceeded one; None if
    none is.
    """
    roll, pitch = (float(a) for a in sensors.angle_xy_rad)
    excess = {
        "forward": pitch / FALL_PITCH_FORWARD_RAD,
        "backward": -pitch / FALL_PITCH_BACKWARD_RAD,
        "right": roll / FALL_ROLL_RAD,  # AngleX > 0: the torso's top moves to −y
        "left": -roll / FALL_ROLL_RAD,
    }
    direction = max(excess, key=excess.__getitem__)
    return direction if excess[direction] > 1.0 else None


def falling(sensors: NaoSensors) -> str | None:
    """The direction of a fall, or None.

    The direction of a fall: the tilt past its threshold (:func:`beyond_fall_tilt`) and
    still growing faster than :data:`FALL_MIN_RATE_RAD_S` (gyro x is the roll rate, y the
    pitch rate), or past :data:`FALLEN_TILT_RAD` (fallen); None otherwise (a robot leaning
    past a threshold and not moving further is not falling).
    """
    direction = beyond_fall_tilt(sensors)
    if direction is None:
        return None
    if float(np.max(np.abs(sensors.angle_xy_rad))) > FALLEN_TILT_RAD:
        return direction
    gyro = np.asarray(sensors.gyro_rad_s, dtype=float)
    rate = {
        "forward": gyro[1], "backward": -gyro[1], "right": gyro[0], "left": -gyro[0],
    }[direction]  # fmt: skip
    return direction if rate > FALL_MIN_RATE_RAD_S else None


class ChestButtonHold:
    """A chest-button hold detector.

    ``update(pressed, time_s)`` is True once the chest button has been held for
    :data:`CHEST_BUTTON_HOLD_S` without release.
    """

    def __init__(self, hold_s: float = CHEST_BUTTON_HOLD_S) -> None:
        self.hold_s = hold_s
        self._since: float | None = None

    def update(self, pressed: bool, time_s: float) -> bool:
        """Take the button's state at ``time_s``; True once it has been held long enough."""
        if not pressed:
            self._since = None
            return False
        if self._since is None:
            self._since = time_s
        return time_s - self._since >= self.hold_s - 1e-9


# --- sequences -----------------------------------------------------------------------------


def _cycles(duration_s: float, period_s: float) -> int:
    return max(1, math.ceil(duration_s / period_s - 1e-9))


def start_ramp(
    measured: np.ndarray,
    target_stiffness: np.ndarray,
    ramp_s: float,
    period_s: float,
    start_stiffness: np.ndarray | float = 0.0,
) -> list[PositionCommand]:
    """The start: the measured positions held while stiffness ramps up.

    The start: the measured positions held while stiffness ramps linearly from
    ``start_stiffness`` (the first command; 0 for a limp robot) to ``target_stiffness``
    (the last), over ``ramp_s``. ``ramp_s = 0``: no ramp, one command at the target.
    """
    target = np.asarray(target_stiffness, dtype=float)
    positions = np.asarray(measured, dtype=float).copy()
    if ramp_s <= 0.0:
        return [PositionCommand(positions, target.copy())]
    start = np.broadcast_to(np.asarray(start_stiffness, dtype=float), target.shape)
    n = _cycles(ramp_s, period_s)
    return [PositionCommand(positions.copy(), start + (target - start) * (k / n))
            for k in range(n + 1)]  # fmt: skip


def interpolate(
    start: np.ndarray, goal: np.ndarray, stiffness: np.ndarray, duration_s: float, period_s: float
) -> list[PositionCommand]:
    """From ``start`` to ``goal`` along a cosine blend over ``duration_s``.

    From ``start`` to ``goal`` along a cosine blend (zero speed at both ends) over
    ``duration_s``, at constant ``stiffness``; the last command is ``goal``.
    """
    n = _cycles(duration_s, period_s)
    start, goal = np.asarray(start, dtype=float), np.asarray(goal, dtype=float)
    stiffness = np.asarray(stiffness, dtype=float)
    out = []
    for k in range(1, n + 1):
        blend = 0.5 * (1.0 - math.cos(math.pi * k / n))
        out.append(PositionCommand(start + blend * (goal - start), stiffness.copy()))
    return out


def ramp_stiffness(
    positions: np.ndarray, start: np.ndarray, end: float, duration_s: float, period_s: float
) -> list[PositionCommand]:
    """``positions`` held while each joint's stiffness ramps linearly.

    ``positions`` held while each joint's stiffness goes linearly from ``start`` to
    ``end`` over ``duration_s``; the last command is at ``end``.
    """
    n = _cycles(duration_s, period_s)
    start = np.asarray(start, dtype=float)
    positions = np.asarray(positions, dtype=float)
    return [
        PositionCommand(positions.copy(), start + (end - start) * (k / n)) for k in range(1, n + 1)
    ]


def stop_sequence(
    start_positions: np.ndarray,
    start_stiffness: np.ndarray,
    limits: JointLimits,
    crouch_s: float,
    stop_stiffness: float,
    stop_ramp_s: float,
) -> list[PositionCommand]:
    """The stop: crouch, then ramp the stiffness down.

    The stop: from the last command to :data:`CROUCH` over ``crouch_s`` at the
    stiffness the robot had, then stiffness → ``stop_stiffness`` over ``stop_ramp_s``.
    """
    crouch = posture(CROUCH, limits)
    period = limits.period_s
    moving = interpolate(start_positions, crouch, start_stiffness, crouch_s, period)
    return moving + ramp_stiffness(crouch, start_stiffness, stop_stiffness, stop_ramp_s, period)


def fall_command(direction: str, early: bool, limits: JointLimits) -> PositionCommand:
    """The protective posture for a fall in ``direction``.

    The protective posture for a fall in ``direction`` at the fall stiffness of its
    phase (:data:`FALL_STIFFNESS`, early or late).
    """
    positions = posture(FALL_POSTURES[direction], limits)
    stiffness = np.array(
        [FALL_STIFFNESS[body_part(name)][0 if early else 1] for name in limits.joint_names]
    )
    return PositionCommand(positions, couple_hip_yaw_pitch(stiffness, limits))
