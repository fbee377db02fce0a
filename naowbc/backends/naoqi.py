"""The ``naoqi`` backend: a NAO V4/V5 driven through NAOqi's DCM and ALMemory, over libqi.

The ``naoqi`` backend: a NAO V4/V5 driven through NAOqi's DCM and ALMemory, over libqi
(the ``qi`` package, the ``naoqi`` extra). docs/nao-hardware.md §8.1 (the DCM), §8.3 (this
client: keys, timing, faults).

Each cycle (:meth:`NaoqiBackend.step`, 10 ms):

1. the command is checked at the wire (finite positions, stiffness in [0, 1]: anything
   else is refused before it leaves the process);
2. it is dated ``DCM.getTime(command_delay_ms)``, a little in the future (§8.1), and sent
   with ``DCM.setAlias(alias, "ClearAll", "time-separate", 0, [date], values)`` on two
   aliases made once at :meth:`reset` (positions; stiffness, re-sent only when it
   changes). RHipYawPitch is not in the aliases: the hip yaw-pitch motor follows
   LHipYawPitch (§2.3);
3. ``ALMemory.getListData`` reads every sensor key (:func:`sensor_keys`) in one call,
   ``DCM/Time`` among them, until that time has advanced past the previous reading's
   (normally one call: the next read is timed one cycle after the previous new one).

Values are passed on faithfully: a NaN, an out-of-range or a frozen value reaches
:class:`NaoSensors` as it was read (judging them is the safety layer's job). What this
module judges is the transport, raising :class:`RobotFault`:

- ``missing_key``: ALMemory has no such key, or the DCM has no such actuator;
- ``malformed``: a value that is not a number (a string, a list, None), a reply of the
  wrong length, ``DCM/Time`` going backwards, a DCM call rejected;
- ``watchdog``: no new DCM cycle (``DCM/Time`` not advancing) within ``watchdog_s``, or a
  call not answered within it;
- ``connection``: the session cannot connect or was disconnected, or the robot refuses
  this controller because another one drives it.

Why this module is long (~560 lines): the key lists, the decoding of every sensor and the
DCM's timed aliases and clock are one protocol; splitting them would split one link.
"""

from __future__ import annotations

import dataclasses
import math
import socket
import time
import uuid
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass
from types import ModuleType
from typing import TYPE_CHECKING, Any

import numpy as np

from naowbc.backends.base import (
    FOOT_SIDES,
    Backend,
    BackendInfo,
    Command,
    ExternalForce,
    NaoSensors,
    RobotReading,
    command_arrays,
)
from naowbc.errors import NaowbcError, RobotFault
from naowbc.model import NaoModel

if TYPE_CHECKING:
    # the naoqi extra, imported at run time by import_qi: sessions and services are qi
    # Objects (their methods are the remote ones), calls with _async=True return Futures
    from qi.qi_python import Future as QiFuture
    from qi.qi_python import Object as QiObject

__all__ = [
    "DCM_TIME_KEY",
    "NaoqiBackend",
    "SensorKeys",
    "actuator_keys",
    "decode_reading",
    "import_qi",
    "joint_key",
    "sensor_keys",
]

PREFIX = "Device/SubDeviceList/"
DCM_TIME_KEY = "DCM/Time"  # ms, an int, updated every cycle (§8.1); no prefix
# FSR cells in naowbc's order (docs/nao-hardware.md §7.3) and the feet's device names
FSR_CELLS = ("FrontLeft", "FrontRight", "RearLeft", "RearRight")
FOOT_DEVICES = {"left": "LFoot", "right": "RFoot"}
# the hip yaw-pitch motor has one actuator and one sensor, under the left joint's name (§2.3)
FOLLOWER, LEADER = "RHipYawPitch", "LHipYawPitch"
CONTROL_PERIOD_S = 0.010  # DCM cycle on V4/V5 (§6)
VERSIONS = ("v4", "v5")
RETRY_S = 0.002  # between reads of a cycle not published yet (each one costs the robot too)
CHARGE_WARNING = 0.2  # warn below 20 % battery
# libqi's errors for a call that the session's end cut short, seen before the disconnected
# signal arrives: a closing NAOqi unregisters its services first ("Service removed"), and
# answers a call sent while it closes, before isConnected() turns False, with "could not
# be handled" (seen in the served-robot test under load).
LOST_CONNECTION_MESSAGES = (
    "service removed",
    "not connected",
    "disconnected",
    "socket",
    "could not be handled",
)


def import_qi() -> ModuleType:
    """The ``qi`` module, or a :class:`NaowbcError` saying how to install it."""
    try:
        import qi
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise NaowbcError(
            "the naoqi backend needs libqi's Python SDK, the 'qi' package (wheels for "
            "CPython 3.7-3.12 on x86-64 Linux): pip install 'naowbc[naoqi]' "
            f"({exc})"
        ) from None
    # libqi logs to stdout (a "No Application was created" warning at the first session,
    # every service registration at info level), which would mix into a command's output
    # (``run --json`` prints its result as the last line): keep only its errors
    qi.logging.setLevel(qi.logging.ERROR)
    return qi


def joint_key(joint: str, what: str) -> str:
    """The ALMemory key of a joint's ``what``.

    The ALMemory key of a joint's ``what``: ``"Position/Sensor"``, ``"Position/Actuator"``,
    ``"Hardness/Actuator"``, ``"Temperature/Sensor"`` (value), ``"Temperature/Status"``.
    """
    if what == "Temperature/Status":
        return f"{PREFIX}{joint}/Temperature/Sensor/Status"
    return f"{PREFIX}{joint}/{what}/Value"


def device_key(name: str) -> str:
    """``Device/SubDeviceList/<name>/Sensor/Value``.

    ``Device/SubDeviceList/<name>/Sensor/Value`` (an inertial, FSR, button or battery
    sensor).
    """
    return f"{PREFIX}{name}/Sensor/Value"


def driven_joints(joint_names: Sequence[str]) -> tuple[str, ...]:
    """The joints with their own motor and sensor: all but RHipYawPitch (§2.3)."""
    return tuple(name for name in joint_names if name != FOLLOWER)


def actuator_keys(joint_names: Sequence[str]) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """The DCM actuator keys of the position and stiffness aliases, without RHipYawPitch."""
    joints = driven_joints(joint_names)
    return (
        tuple(joint_key(j, "Position/Actuator") for j in joints),
        tuple(joint_key(j, "Hardness/Actuator") for j in joints),
    )


@dataclass(frozen=True)
class SensorKeys:
    """The keys read by one ``getListData`` call, and where each quantity sits in it.

    Blocks, in order: joint positions, stiffness (``Hardness/Actuator``: the last value the
    DCM sent), temperatures, temperature statuses (one per joint of ``joints``, i.e.
    without RHipYawPitch), gyro (X, Y and, with a yaw gyro, Z), accelerometer X, Y, Z,
    AngleX, AngleY, the left and right foot's four FSR cells, the chest button, the
    battery charge, and ``DCM/Time`` last.
    """

    keys: tuple[str, ...]
    joints: tuple[str, ...]
    has_yaw_gyro: bool

    def block(self, name: str) -> slice:
        """The slice of :attr:`keys` that holds the block ``name``."""
        n, g = len(self.joints), 3 if self.has_yaw_gyro else 2
        sizes = {
            "positions": n,
            "stiffness": n,
            "temperature_c": n,
            "temperature_status": n,
            "gyro": g,
            "accel": 3,
            "angles": 2,
            "fsr_left": 4,
            "fsr_right": 4,
            "chest_button": 1,
            "battery_charge": 1,
            "dcm_time": 1,
        }
        start = 0
        for block, size in sizes.items():
            if block == name:
                return slice(start, start + size)
            start += size
        raise KeyError(name)


def sensor_keys(joint_names: Sequence[str], has_yaw_gyro: bool = True) -> SensorKeys:
    """The ALMemory keys of everything :class:`NaoSensors` holds, for a model's ``joint_names``.

    The ALMemory keys of everything :class:`NaoSensors` holds (docs/nao-hardware.md §8.3),
    for a model's ``joint_names``; V4 (``has_yaw_gyro=False``) has no GyroscopeZ key.
    """
    joints = driven_joints(joint_names)
    keys: list[str] = []
    for what in ("Position/Sensor", "Hardness/Actuator", "Temperature/Sensor"):
        keys += [joint_key(j, what) for j in joints]
    keys += [joint_key(j, "Temperature/Status") for j in joints]
    gyro_axes = "XYZ" if has_yaw_gyro else "XY"
    keys += [device_key(f"InertialSensor/Gyroscope{a}") for a in gyro_axes]
    keys += [device_key(f"InertialSensor/Accelerometer{a}") for a in "XYZ"]
    keys += [device_key(f"InertialSensor/Angle{a}") for a in "XY"]
    for side in FOOT_SIDES:
        keys += [device_key(f"{FOOT_DEVICES[side]}/FSR/{cell}") for cell in FSR_CELLS]
    keys += [device_key("ChestBoard/Button"), device_key("Battery/Charge"), DCM_TIME_KEY]
    return SensorKeys(tuple(keys), joints, bool(has_yaw_gyro))


def _numbers(keys: SensorKeys, values: Any) -> np.ndarray:
    """The reply as floats; RobotFault ``malformed`` naming the first bad key."""
    if not isinstance(values, (list, tuple)) or len(values) != len(keys.keys):
        got = f"{len(values)} values" if isinstance(values, (list, tuple)) else repr(values)
        raise RobotFault(
            "malformed", f"ALMemory.getListData returned {got} for {len(keys.keys)} keys"
        )
    for key, value in zip(keys.keys, values, strict=True):
        # a number: int or float (a bool is tolerated for the button); not str, list, None
        if not isinstance(value, (int, float)):
            raise RobotFault(
                "malformed", f"{key} = {value!r}: expected a number, got {type(value).__name__}"
            )
    return np.array(values, dtype=float)


def decode_reading(
    keys: SensorKeys, values: Any, joint_names: Sequence[str], accel_sign: float = 1.0
) -> tuple[int, NaoSensors]:
    """``(DCM time in ms, sensors)`` of one ``getListData`` reply.

    ``(DCM time in ms, sensors)`` of one ``getListData`` reply, values as read (NaN,
    out-of-range and stale values pass); ``time_s`` is the DCM time in s (the caller makes
    it relative). RHipYawPitch gets LHipYawPitch's readings. RobotFault ``malformed`` if
    the reply is not a list of numbers of the right length.
    """
    x = _numbers(keys, values)
    dcm_time = values[keys.block("dcm_time").start]
    if isinstance(dcm_time, bool) or not isinstance(dcm_time, int):
        if not (isinstance(dcm_time, float) and dcm_time.is_integer()):
            raise RobotFault("malformed", f"{DCM_TIME_KEY} = {dcm_time!r}: expected an int (ms)")
        dcm_time = int(dcm_time)
    source = [keys.joints.index(LEADER if j == FOLLOWER else j) for j in joint_names]

    def per_joint(block: str) -> np.ndarray:
        return x[keys.block(block)][source]

    gyro = np.full(3, np.nan)
    gyro[: 3 if keys.has_yaw_gyro else 2] = x[keys.block("gyro")]
    status = per_joint("temperature_status")
    sensors = NaoSensors(
        time_s=dcm_time / 1000.0,
        joint_positions=per_joint("positions"),
        gyro_rad_s=gyro,
        accel_mps2=accel_sign * x[keys.block("accel")],
        fsr_kg={side: x[keys.block(f"fsr_{side}")] for side in FOOT_SIDES},
        angle_xy_rad=x[keys.block("angles")],
        stiffness=per_joint("stiffness"),
        # statuses are small ints on the wire; a NaN stays NaN (float array) for the checks
        temperature_status=status.astype(int) if np.isfinite(status).all() else status,
        temperature_c=per_joint("temperature_c"),
        battery_charge=float(x[keys.block("battery_charge")][0]),
        chest_button=bool(x[keys.block("chest_button")][0] > 0.5),
    )
    return int(dcm_time), sensors


def _warnings(sensors: NaoSensors, joint_names: Sequence[str], missed: int) -> tuple[str, ...]:
    out = []
    status = sensors.temperature_status
    if status is not None:
        labels = {1: "hot", 2: "very hot (stiffness reduced)", 3: "critical (stiffness 0)"}
        for name, s in zip(joint_names, status, strict=True):
            if name != FOLLOWER and np.isfinite(s) and int(s) >= 1:
                out.append(f"temperature {name} {labels.get(int(s), f'status {int(s)}')}")
    if sensors.battery_charge < CHARGE_WARNING:
        out.append(f"battery {100.0 * sensors.battery_charge:.0f} %")
    if missed > 0:
        out.append(f"missed {missed} DCM cycle{'s' if missed > 1 else ''}")
    return tuple(out)


class NaoqiBackend(Backend):
    """A NAO V4/V5 through NAOqi (see the module docstring).

    Args:
        nao: the controller's model; its ``joint_names`` are read and commanded (locked
            joints are left alone: the DCM keeps their last command).
        url: NAOqi's address, ``tcp://HOST:9559``.
        version: ``"v5"`` (3-axis gyro) or ``"v4"`` (no yaw gyro: no GyroscopeZ key, NaN).
        watchdog_s: the longest time without a new DCM cycle (and the longest wait for
            any call's answer) before a RobotFault ``watchdog``.
        command_delay_ms: commands are dated ``DCM.getTime(command_delay_ms)``.
        accel_sign: multiplies the raw accelerometer to give the specific force (upright
            reads +9.81 z). 1.0 assumes the DCM reports the specific force; the raw sign
            on a real V5 is not verified (docs/nao-hardware.md §7.2, §8.3).
        connect_timeout_s: the longest wait for the session to connect.
    """

    def __init__(
        self,
        nao: NaoModel,
        url: str = "tcp://127.0.0.1:9559",
        version: str = "v5",
        watchdog_s: float = 0.1,
        command_delay_ms: int = 10,
        accel_sign: float = 1.0,
        connect_timeout_s: float = 5.0,
    ) -> None:
        if version not in VERSIONS:
            raise NaowbcError(f"version = {version!r}: the DCM drives " + " or ".join(VERSIONS))
        if not (isinstance(url, str) and url.startswith(("tcp://", "tcps://"))):
            raise NaowbcError(f"url = {url!r}: expected tcp://HOST:PORT (NAOqi: port 9559)")
        if not watchdog_s > 0:
            raise NaowbcError(f"watchdog_s = {watchdog_s!r}: must be > 0")
        if isinstance(command_delay_ms, bool) or not isinstance(command_delay_ms, int):
            raise NaowbcError(f"command_delay_ms = {command_delay_ms!r}: an int, ms")
        if accel_sign not in (1.0, -1.0):
            raise NaowbcError(f"accel_sign = {accel_sign!r}: 1.0 or -1.0")
        self.nao = nao
        self.url = url
        self.version = version
        self.watchdog_s = float(watchdog_s)
        self.command_delay_ms = command_delay_ms
        self.accel_sign = float(accel_sign)
        self.connect_timeout_s = float(connect_timeout_s)
        self.keys = sensor_keys(nao.joint_names, has_yaw_gyro=version != "v4")
        self._position_keys, self._stiffness_keys = actuator_keys(nao.joint_names)
        self._command_index = np.array(
            [nao.joint_index(j) for j in driven_joints(nao.joint_names)], dtype=int
        )
        token = uuid.uuid4().hex[:12]
        # one owner tag per client: the served robot refuses a second one (§8.3)
        self.aliases = (f"naowbc/{token}/positions", f"naowbc/{token}/stiffness")
        self._session: QiObject | None = None
        self._memory: QiObject | None = None  # the ALMemory and DCM services
        self._dcm: QiObject | None = None
        self._disconnected = False
        self._t0_ms: int | None = None
        self._last_ms: int | None = None
        self._last_new_wall = 0.0
        self._lag_ms = 0.0
        self._lags: deque[float] = deque(maxlen=50)
        self._sent_stiffness: np.ndarray | None = None
        self.polls = 0  # getListData calls since reset (cycles + early retries)
        self.cycles = 0

    # --- Backend interface -------------------------------------------------------------

    @property
    def info(self) -> BackendInfo:
        """See :attr:`Backend.info`."""
        return BackendInfo(
            actuation="position",
            control_period_s=CONTROL_PERIOD_S,
            physics_dt_s=None,
            has_yaw_gyro=self.version != "v4",
            has_ground_truth=False,
        )

    @property
    def physics_dt(self) -> float:
        """The DCM cycle, s."""
        return CONTROL_PERIOD_S  # a real robot has no physics step: its cycle stands in

    @property
    def control_period_s(self) -> float:
        """The DCM cycle, s."""
        return CONTROL_PERIOD_S

    def reset(self, q: np.ndarray | None = None, v: np.ndarray | None = None) -> RobotReading:
        """Connect, make the command aliases, read the first sensors.

        Connect, make the command aliases, read the first sensors (``q``, ``v`` are
        ignored: a real robot is where it is). Sends no command.
        """
        self.close()
        qi = import_qi()
        self._disconnected = False
        self._probe()
        session = qi.Session()
        try:
            session.connect(self.url, _async=True).value(int(1000 * self.connect_timeout_s))
        except RuntimeError as exc:
            message = f"cannot connect to NAOqi at {self.url}: {exc}"
            raise RobotFault("connection", message) from None
        self._session = session
        session.disconnected.connect(self._on_disconnected)
        self._memory = self._service("ALMemory")
        self._dcm = self._service("DCM")
        for alias, keys in zip(
            self.aliases, (self._position_keys, self._stiffness_keys), strict=True
        ):
            made = self._call(
                self._dcm.createAlias([alias, list(keys)], _async=True), "DCM.createAlias"
            )
            unknown = [k for k, m in zip(keys, _alias_keys(made), strict=False) if m != k]
            if unknown or len(_alias_keys(made)) != len(keys):
                raise RobotFault("missing_key", f"the DCM has no actuator {', '.join(unknown)}")
        self._sent_stiffness = None
        self.polls = self.cycles = 0
        dcm_ms, sensors = self._read()
        self._t0_ms = self._last_ms = dcm_ms
        self._last_new_wall = time.monotonic()
        self._lags.clear()
        self._track_lag(dcm_ms, self._last_new_wall)
        return self._reading(dcm_ms, sensors, missed=0)

    def step(
        self,
        command: Command,
        duration_s: float = CONTROL_PERIOD_S,
        external_forces: Sequence[ExternalForce] = (),
    ) -> RobotReading:
        """Send ``command`` for the next cycle; return the next cycle's sensors."""
        if self._session is None:
            raise NaowbcError("reset the naoqi backend before stepping it")
        if abs(duration_s - CONTROL_PERIOD_S) > 1e-9:
            raise NaowbcError(f"duration_s = {duration_s!r}: the DCM cycle is 0.010 s")
        if external_forces:
            raise NaowbcError("a real robot takes no simulated external forces")
        self._check_connected()
        assert self._dcm is not None  # connected (reset)
        positions, stiffness = self._wire_values(command)
        date = self._call(self._dcm.getTime(self.command_delay_ms, _async=True), "DCM.getTime")
        if isinstance(date, bool) or not isinstance(date, int):
            raise RobotFault("malformed", f"DCM.getTime returned {date!r}: expected an int (ms)")
        sent = [self._dcm.setAlias(_time_separate(self.aliases[0], date, positions), _async=True)]
        if self._sent_stiffness is None or np.any(stiffness != self._sent_stiffness):
            sent.append(
                self._dcm.setAlias(_time_separate(self.aliases[1], date, stiffness), _async=True)
            )
        for future in sent:
            self._call(future, "DCM.setAlias")
        self._sent_stiffness = stiffness
        return self._wait_next_cycle()

    def close(self) -> None:
        """Release the aliases (the served robot's controller lock) and disconnect.

        Release the aliases (the served robot's controller lock) and disconnect. The DCM
        keeps the last command (§8.1): stop the robot (stiffness down) before closing.
        """
        session, self._session = self._session, None
        if session is None:
            return
        try:
            if not self._disconnected and self._dcm is not None:
                futures = [self._dcm.createAlias([a, []], _async=True) for a in self.aliases]
                for future in futures:
                    future.wait(int(1000 * self.watchdog_s))
        except RuntimeError:
            pass
        finally:
            self._memory = self._dcm = None
            session.close()

    # --- transport ---------------------------------------------------------------------

    def _probe(self) -> None:
        """A plain TCP connection first, so that a robot that is not there is seen before libqi.

        A plain TCP connection first: with Pinocchio loaded before libqi (both bring
        their own Boost), freeing a qi session whose connect failed hangs the process
        (docs/nao-hardware.md §8.3), so a robot that is not there must be seen before a
        session exists.
        """
        host, _, port = self.url.split("://", 1)[1].rpartition(":")
        try:
            with socket.create_connection((host.strip("[]"), int(port)), self.connect_timeout_s):
                pass
        except (OSError, ValueError) as exc:
            raise RobotFault(
                "connection", f"cannot connect to NAOqi at {self.url}: {exc}"
            ) from None

    def _on_disconnected(self, reason: object = None) -> None:
        self._disconnected = True

    def _check_connected(self) -> None:
        if self._disconnected or self._session is None or not self._session.isConnected():
            raise RobotFault("connection", f"the session to {self.url} was disconnected")

    def _service(self, name: str) -> QiObject:
        assert self._session is not None  # connected (reset)
        try:
            future = self._session.service(name, _async=True)
            return future.value(int(1000 * self.connect_timeout_s))
        except RuntimeError as exc:
            raise RobotFault("connection", f"NAOqi at {self.url} has no {name}: {exc}") from None

    def _call(self, future: QiFuture, what: str) -> Any:  # a remote call's answer: anything
        """A call's answer, or the RobotFault its failure means."""
        try:
            return future.value(max(1, int(1000 * self.watchdog_s)))
        except RuntimeError as exc:
            message = str(exc).split("\n")[0]
            lost = any(m in message.lower() for m in LOST_CONNECTION_MESSAGES)
            if lost or self._disconnected or not self._session or not self._session.isConnected():
                raise RobotFault(
                    "connection", f"{what}: the session to {self.url} was lost ({message})"
                ) from None
            if "timeout" in message.lower():
                raise RobotFault(
                    "watchdog", f"{what} not answered within {1000 * self.watchdog_s:.0f} ms"
                ) from None
            if "not found" in message.lower():
                raise RobotFault("missing_key", f"{what}: {message}") from None
            if "controller" in message.lower() and "refuse" in message.lower():
                raise RobotFault("connection", f"{what}: {message}") from None
            raise RobotFault("malformed", f"{what} failed: {message}") from None

    def _read(self) -> tuple[int, NaoSensors]:
        self.polls += 1
        assert self._memory is not None  # connected (reset)
        values = self._call(
            self._memory.getListData(list(self.keys.keys), _async=True), "ALMemory.getListData"
        )
        return decode_reading(self.keys, values, self.nao.joint_names, self.accel_sign)

    def _wait_next_cycle(self) -> RobotReading:
        """Read until ``DCM/Time`` advances.

        Read until ``DCM/Time`` advances: the first read when the next cycle's data is
        due, retries every ``RETRY_S``, a RobotFault ``watchdog`` after ``watchdog_s``.

        When data is due comes from the DCM clock: ``lag`` is the usual delay between a
        cycle's DCM time and its reading's arrival here (local clock minus DCM clock, ms;
        :meth:`_track_lag`), so the next cycle's data is due at ``DCM/Time + period + lag``. (Timing
        the read from the previous reading's arrival instead lets every read slip by a
        round trip until a cycle is skipped.)
        """
        assert self._last_ms is not None  # set by reset
        deadline = self._last_new_wall + self.watchdog_s
        due_ms = self._last_ms + 1000 * CONTROL_PERIOD_S + self._lag_ms
        pause = due_ms / 1000.0 - time.monotonic()
        while True:
            if pause > 0:
                time.sleep(pause)
            self._check_connected()
            dcm_ms, sensors = self._read()
            now = time.monotonic()
            if dcm_ms > self._last_ms:
                break
            if dcm_ms < self._last_ms:
                raise RobotFault(
                    "malformed", f"{DCM_TIME_KEY} went backwards: {self._last_ms} -> {dcm_ms}"
                )
            if now > deadline:
                raise RobotFault(
                    "watchdog",
                    f"no new DCM cycle for {1000 * (now - self._last_new_wall):.0f} ms "
                    f"({DCM_TIME_KEY} stuck at {dcm_ms}; watchdog {1000 * self.watchdog_s:.0f} ms)",
                )
            pause = min(RETRY_S, deadline - now)
        missed = max(0, round((dcm_ms - self._last_ms) / (1000 * CONTROL_PERIOD_S)) - 1)
        self._last_ms, self._last_new_wall = dcm_ms, now
        self._track_lag(dcm_ms, now)
        self.cycles += 1
        return self._reading(dcm_ms, sensors, missed)

    def _track_lag(self, dcm_ms: int, now: float) -> None:
        """``lag``: the lower quartile of the last 50 arrival lags.

        ``lag``: the lower quartile of the last 50 arrival lags (local clock minus DCM
        clock, ms). The minimum would be the earliest a reading ever came, so that with a
        jittery cycle most reads would come too early and be repeated.
        """
        self._lags.append(1000.0 * now - dcm_ms)
        self._lag_ms = float(np.percentile(self._lags, 25))

    def _reading(self, dcm_ms: int, sensors: NaoSensors, missed: int) -> RobotReading:
        assert self._t0_ms is not None  # set by reset
        time_s = (dcm_ms - self._t0_ms) / 1000.0
        sensors = dataclasses.replace(sensors, time_s=time_s)
        return RobotReading(time_s, sensors, _warnings(sensors, self.nao.joint_names, missed))

    def _wire_values(self, command: Command) -> tuple[np.ndarray, np.ndarray]:
        """The command's values for the aliases, checked at the wire.

        The command's values for the aliases; never anything non-finite (checked here,
        at the wire), stiffness in [0, 1].
        """
        positions, stiffness = command_arrays(command, self.nao.na, "the DCM")
        positions, stiffness = positions[self._command_index], stiffness[self._command_index]
        joints = driven_joints(self.nao.joint_names)
        bad = [
            j
            for j, p, s in zip(joints, positions, stiffness, strict=True)
            if not (math.isfinite(p) and math.isfinite(s))
        ]
        if bad:
            raise NaowbcError(f"refusing to send a non-finite command to {', '.join(bad)}")
        bad = [j for j, s in zip(joints, stiffness, strict=True) if not 0.0 <= s <= 1.0]
        if bad:
            raise NaowbcError(f"refusing to send stiffness outside [0, 1] to {', '.join(bad)}")
        return positions, stiffness


def _alias_keys(made: Any) -> list:
    """The key list of ``createAlias``'s answer ``[name, [keys]]`` (unknown keys are "")."""
    if isinstance(made, (list, tuple)) and len(made) == 2 and isinstance(made[1], (list, tuple)):
        return list(made[1])
    raise RobotFault("malformed", f"DCM.createAlias returned {made!r}")


def _time_separate(alias: str, date_ms: int, values: np.ndarray) -> list:
    """One DCM ``setAlias`` command with plain Python floats.

    ``[alias, "ClearAll", "time-separate", 0, [date], [[v] per actuator]]`` (§8.1),
    with plain Python floats (qi sends them as doubles; a real DCM converts to ALValue).
    """
    assert np.isfinite(values).all(), "non-finite value at the wire"
    return [alias, "ClearAll", "time-separate", 0, [int(date_ms)], [[float(v)] for v in values]]
