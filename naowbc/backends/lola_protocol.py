"""LoLA's wire format (NAO6, RoboCup image): MessagePack maps over a UNIX stream socket.

docs/nao-hardware.md §8.2 has the facts and their sources. In short: every cycle (12 ms)
the robot sends one map of sensor arrays (:data:`SENSOR_LENGTHS`), the client answers it
with one map holding ``Position`` and ``Stiffness`` (25 floats each, :data:`LOLA_JOINTS`
order, no RHipYawPitch) and the LED arrays (:data:`LED_LENGTHS`). Floats are float32 both
ways. This module is the codec and the joint mapping, used by the client
(:mod:`naowbc.backends.lola`) and by the loopback server (:mod:`naowbc.serve.lola`); it
holds no socket.

A stream socket may split a message across reads or join several in one:
:class:`MessageReader` decodes incrementally and hands out complete messages only.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import msgpack
import numpy as np

from naowbc.errors import NaowbcError, RobotFault

__all__ = [
    "BATTERY_CHARGE",
    "COMMAND_KEYS",
    "LED_LENGTHS",
    "LOLA_JOINTS",
    "SENSOR_LENGTHS",
    "JointMap",
    "LolaFrame",
    "MessageReader",
    "decode_command",
    "decode_sensors",
    "encode_command",
    "encode_sensors",
]

# docs/nao-hardware.md §8.2: LoLA's joint order (25 joints, no RHipYawPitch).
LOLA_JOINTS: tuple[str, ...] = (
    "HeadYaw",
    "HeadPitch",
    "LShoulderPitch",
    "LShoulderRoll",
    "LElbowYaw",
    "LElbowRoll",
    "LWristYaw",
    "LHipYawPitch",
    "LHipRoll",
    "LHipPitch",
    "LKneePitch",
    "LAnklePitch",
    "LAnkleRoll",
    "RHipRoll",
    "RHipPitch",
    "RKneePitch",
    "RAnklePitch",
    "RAnkleRoll",
    "RShoulderPitch",
    "RShoulderRoll",
    "RElbowYaw",
    "RElbowRoll",
    "RWristYaw",
    "LHand",
    "RHand",
)
N_JOINTS = len(LOLA_JOINTS)

# docs/nao-hardware.md §8.2: the sensor map's arrays and their lengths.
SENSOR_LENGTHS: dict[str, int] = {
    "Position": N_JOINTS,
    "Stiffness": N_JOINTS,
    "Current": N_JOINTS,
    "Temperature": N_JOINTS,
    "Status": N_JOINTS,
    "FSR": 8,  # left FL, FR, RL, RR, then right FL, FR, RL, RR (kg)
    "Accelerometer": 3,
    "Gyroscope": 3,
    "Angles": 2,
    "Touch": 14,  # [0] is the chest button
    "Battery": 4,  # [charge (a fraction), ...]: docs/nao-hardware.md §8.2.1
    "Sonar": 2,
    "RobotConfig": 4,  # strings: body id, body version, head id, head version
}
# The categories a reading needs; Current, Sonar and RobotConfig are decoded when present.
REQUIRED_SENSORS: tuple[str, ...] = (
    "Position",
    "Stiffness",
    "Temperature",
    "Status",
    "FSR",
    "Accelerometer",
    "Gyroscope",
    "Angles",
    "Touch",
    "Battery",
)
BATTERY_CHARGE = 0  # index of the charge in Battery (the others disagree between teams)

# docs/nao-hardware.md §8.2: the LED arrays B-Human sends, with their lengths.
LED_LENGTHS: dict[str, int] = {
    "REar": 10,
    "LEar": 10,
    "Chest": 3,
    "LEye": 24,
    "REye": 24,
    "LFoot": 3,
    "RFoot": 3,
    "Skull": 12,
}
COMMAND_KEYS: tuple[str, ...] = ("Position", "Stiffness", *LED_LENGTHS)

# A whole LoLA packet is 896 bytes; anything this long is not one.
MAX_MESSAGE_BYTES = 64 * 1024


def _packer() -> msgpack.Packer:
    # float32 on the wire both ways (docs/nao-hardware.md §8.2); msgpack's default is float64.
    return msgpack.Packer(use_single_float=True, use_bin_type=True)


def _finite_floats(name: str, values: Sequence[float] | np.ndarray, length: int) -> list[float]:
    array = np.asarray(values, dtype=float)
    if array.shape != (length,):
        raise NaowbcError(f"LoLA {name} needs {length} values, got shape {array.shape}")
    if not np.isfinite(array).all():
        raise NaowbcError(
            f"refusing to send non-finite LoLA {name} values at indices "
            f"{np.flatnonzero(~np.isfinite(array)).tolist()}"
        )
    # float32 of a finite float64 can overflow to inf: check what goes on the wire
    if np.abs(array).max(initial=0.0) > np.finfo(np.float32).max:
        raise NaowbcError(f"LoLA {name} values overflow float32: {array.tolist()}")
    return array.tolist()


def encode_command(
    positions: Sequence[float] | np.ndarray,
    stiffness: Sequence[float] | np.ndarray,
    leds: Mapping[str, Sequence[float]] | None = None,
) -> bytes:
    """One answer map: ``Position``, ``Stiffness`` and every LED array.

    One answer map: ``Position`` and ``Stiffness`` (25 each, :data:`LOLA_JOINTS` order)
    and every LED array of :data:`LED_LENGTHS` (``leds`` overrides some; the rest are off),
    floats as float32. Raises :class:`NaowbcError` instead of sending a non-finite value or
    a stiffness outside [0, 1]: the last check before the wire.
    """
    body = {
        "Position": _finite_floats("Position", positions, N_JOINTS),
        "Stiffness": _finite_floats("Stiffness", stiffness, N_JOINTS),
    }
    if not all(0.0 <= s <= 1.0 for s in body["Stiffness"]):
        raise NaowbcError(f"refusing to send a LoLA stiffness outside [0, 1]: {body['Stiffness']}")
    leds = dict(leds or {})
    unknown = set(leds) - set(LED_LENGTHS)
    if unknown:
        raise NaowbcError(f"unknown LoLA LED arrays {sorted(unknown)}; known: {list(LED_LENGTHS)}")
    for name, length in LED_LENGTHS.items():
        body[name] = _finite_floats(name, leds.get(name, [0.0] * length), length)
    return _packer().pack(body)


def encode_sensors(frame: Mapping[str, Sequence]) -> bytes:
    """One sensor map as LoLA sends it.

    One sensor map as LoLA sends it: floats as float32, ``Status`` as integers,
    ``RobotConfig`` as strings. Values are written as given (a server may inject NaN).
    """
    body: dict[str, list[str] | list[int] | list[float]] = {}
    for key, values in frame.items():
        if key == "RobotConfig":
            body[key] = [str(v) for v in values]
        elif key == "Status":
            body[key] = [int(v) for v in values]
        else:
            body[key] = [float(v) for v in values]
    return _packer().pack(body)


class MessageReader:
    """Incremental decoding of a byte stream into complete MessagePack messages.

    :meth:`feed` the bytes of each ``recv``, however they were split or joined; iterate
    :meth:`messages` for the complete ones. Bytes that are not MessagePack raise
    :class:`RobotFault` ``malformed``. :attr:`pending` says whether a message has begun
    but not ended (a truncated message, if the stream ends now).
    """

    def __init__(self, max_message_bytes: int = MAX_MESSAGE_BYTES) -> None:
        self._unpacker = msgpack.Unpacker(raw=False, max_buffer_size=4 * max_message_bytes)
        self._fed = 0
        self._consumed = 0  # the stream offset after the last complete message

    def feed(self, data: bytes) -> None:
        """Append ``data`` to the stream (a fault if no message completes in 256 KiB)."""
        try:
            self._unpacker.feed(data)
        except msgpack.BufferFull as exc:
            raise RobotFault("malformed", "no complete message in 256 KiB of stream") from exc
        self._fed += len(data)

    def messages(self) -> Iterator[object]:
        """The complete messages fed so far, each once (bytes that are not MessagePack: a fault)."""
        while True:
            try:
                message = next(self._unpacker)
            except StopIteration:
                return
            except (ValueError, msgpack.UnpackException) as exc:  # FormatError, StackError, ...
                raise RobotFault("malformed", f"bytes that are not MessagePack: {exc}") from exc
            # (tell() also counts a partly parsed message: read it after complete ones only)
            self._consumed = self._unpacker.tell()
            yield message

    @property
    def pending(self) -> bool:
        """Whether a message has begun but not ended."""
        return self._consumed < self._fed


def _array(message: Mapping, key: str, length: int) -> list:
    values = message[key]
    if not isinstance(values, (list, tuple)) or len(values) != length:
        raise RobotFault("malformed", f"{key} must be an array of {length}, got {values!r}")
    return list(values)


def _numbers(message: Mapping, key: str, length: int) -> np.ndarray:
    values = _array(message, key, length)
    if not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values):
        raise RobotFault("malformed", f"{key} must hold numbers, got {values!r}")
    return np.array(values, dtype=float)


@dataclass(frozen=True, eq=False)
class LolaFrame:
    """One decoded sensor map, arrays in LoLA's order and units.

    One decoded sensor map, arrays in LoLA's order and units (docs/nao-hardware.md
    §8.2); ``current``, ``sonar`` and ``robot_config`` are None when absent.
    """

    position: np.ndarray
    stiffness: np.ndarray
    temperature: np.ndarray
    status: np.ndarray
    fsr: np.ndarray
    accelerometer: np.ndarray
    gyroscope: np.ndarray
    angles: np.ndarray
    touch: np.ndarray
    battery: np.ndarray
    current: np.ndarray | None = None
    sonar: np.ndarray | None = None
    robot_config: tuple[str, ...] | None = None


def decode_sensors(message: object) -> LolaFrame:
    """Check and convert one sensor map.

    Check and convert one sensor map. A message that is not a map, or an array of the
    wrong length or type, raises :class:`RobotFault` ``malformed``; a missing category
    ``missing_key``. Values are passed through as sent (NaN included: judging values is
    the safety layer's job).
    """
    if not isinstance(message, dict):
        raise RobotFault("malformed", f"a LoLA message must be a map, got {type(message).__name__}")
    missing = [key for key in REQUIRED_SENSORS if key not in message]
    if missing:
        raise RobotFault("missing_key", f"the sensor map has no {', '.join(missing)}")
    arrays = {key: _numbers(message, key, SENSOR_LENGTHS[key]) for key in REQUIRED_SENSORS}
    # LoLA's documentation says integers, nao_lola found floats (§8.2): accept both
    status = arrays.pop("Status")
    if not np.all(np.isfinite(status) & (status == np.round(status))):
        raise RobotFault("malformed", f"Status must hold integers, got {status.tolist()}")
    # LolaFrame's optional fields: current, sonar (arrays), robot_config (a tuple of str)
    optional: dict[str, Any] = {}
    for key in ("Current", "Sonar"):
        if key in message:
            optional[key.lower()] = _numbers(message, key, SENSOR_LENGTHS[key])
    if "RobotConfig" in message:
        config = _array(message, "RobotConfig", SENSOR_LENGTHS["RobotConfig"])
        optional["robot_config"] = tuple(str(v) for v in config)
    return LolaFrame(
        position=arrays["Position"],
        stiffness=arrays["Stiffness"],
        temperature=arrays["Temperature"],
        status=status.astype(int),
        fsr=arrays["FSR"],
        accelerometer=arrays["Accelerometer"],
        gyroscope=arrays["Gyroscope"],
        angles=arrays["Angles"],
        touch=arrays["Touch"],
        battery=arrays["Battery"],
        **optional,
    )


def decode_command(message: object) -> tuple[np.ndarray, np.ndarray]:
    """``(positions, stiffness)`` (25 each) of one answer map (the server's side).

    ``(positions, stiffness)`` (25 each) of one answer map (the server's side). Raises
    :class:`NaowbcError` for a map without them; values are returned as sent.
    """
    if not isinstance(message, dict):
        raise NaowbcError(f"a LoLA command must be a map, got {type(message).__name__}")
    try:
        return (
            _numbers(message, "Position", N_JOINTS),
            _numbers(message, "Stiffness", N_JOINTS),
        )
    except (KeyError, RobotFault) as exc:
        raise NaowbcError(f"bad LoLA command: {exc}") from exc


class JointMap:
    """Between a model's joints and LoLA's 25 slots.

    Between a model's joints (``joint_names``, any subset of NAO's, with RHipYawPitch)
    and LoLA's 25 slots (docs/nao-hardware.md §2.3, §8.2).

    Sensors: each model joint reads its LoLA slot; RHipYawPitch reads LHipYawPitch (one
    motor, one sensor). Commands: each LoLA slot gets its model joint's value; the
    RHipYawPitch command is dropped (LoLA has no slot for it). Slots the model does not
    actuate: a joint the model locks (``locked``, name → angle) is held at its locked
    angle with the largest stiffness of the command (so it ramps with the body); any
    other (the hands, for a model without them) is sent its measured angle at stiffness 0,
    as B-Human sends joints it switches off.
    """

    def __init__(
        self, joint_names: Sequence[str], locked: Mapping[str, float] | None = None
    ) -> None:
        self.joint_names = tuple(joint_names)
        self.locked = dict(locked or {})
        known = set(LOLA_JOINTS) | {"RHipYawPitch"}
        unknown = [n for n in (*self.joint_names, *self.locked) if n not in known]
        if unknown:
            raise NaowbcError(f"joints unknown to LoLA: {', '.join(unknown)}")
        sensor = [
            LOLA_JOINTS.index("LHipYawPitch" if n == "RHipYawPitch" else n)
            for n in self.joint_names
        ]
        self.sensor_index = np.array(sensor, dtype=int)
        slots = [
            (LOLA_JOINTS.index(n), i)
            for i, n in enumerate(self.joint_names)
            if n != "RHipYawPitch"  # no slot: the left one drives the motor
        ]
        self._command_slots = np.array([s for s, _ in slots], dtype=int)
        self._command_source = np.array([i for _, i in slots], dtype=int)
        locked_slots = [
            (LOLA_JOINTS.index(n), a)
            for n, a in self.locked.items()
            if n != "RHipYawPitch" and n not in self.joint_names
        ]
        self._locked_slots = np.array([s for s, _ in locked_slots], dtype=int)
        self._locked_angles = np.array([a for _, a in locked_slots], dtype=float)
        covered = set(self._command_slots.tolist()) | set(self._locked_slots.tolist())
        self._free_slots = np.array([s for s in range(N_JOINTS) if s not in covered], dtype=int)

    def to_model(self, lola_values: np.ndarray) -> np.ndarray:
        """A per-joint LoLA array (25,) in model order (na,)."""
        return np.asarray(lola_values, dtype=float)[self.sensor_index]

    def to_lola(
        self, positions: np.ndarray, stiffness: np.ndarray, measured: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """LoLA's ``Position`` and ``Stiffness`` (25,) for a command in model order.

        LoLA's ``Position`` and ``Stiffness`` (25,) for a command in model order;
        ``measured`` is the latest LoLA ``Position`` (25,), sent back for free slots.
        """
        positions = np.asarray(positions, dtype=float)
        stiffness = np.asarray(stiffness, dtype=float)
        na = len(self.joint_names)
        if positions.shape != (na,) or stiffness.shape != (na,):
            raise NaowbcError(
                f"a command needs positions and stiffness of shape ({na},), got "
                f"{positions.shape} and {stiffness.shape}"
            )
        out_p, out_s = np.zeros(N_JOINTS), np.zeros(N_JOINTS)
        out_p[self._command_slots] = positions[self._command_source]
        out_s[self._command_slots] = stiffness[self._command_source]
        if self._locked_slots.size:
            out_p[self._locked_slots] = self._locked_angles
            out_s[self._locked_slots] = float(np.max(stiffness)) if na else 0.0
        measured = np.asarray(measured, dtype=float)[self._free_slots]
        # a limp joint's target does not matter, a non-finite one must not be sent
        out_p[self._free_slots] = np.where(np.isfinite(measured), measured, 0.0)
        out_s[self._free_slots] = 0.0
        return out_p, out_s


def torso_tilt_rad(quaternion_xyzw: Sequence[float] | np.ndarray) -> float:
    """The angle between the torso's z axis and the world's (used by the server's truth)."""
    x, y = float(quaternion_xyzw[0]), float(quaternion_xyzw[1])
    return math.acos(max(-1.0, min(1.0, 1.0 - 2.0 * (x * x + y * y))))
