"""The ``lola`` backend: a NAO6 through LoLA, its low-level socket (docs/design.md §6).

LoLA (docs/nao-hardware.md §8.2) is a UNIX stream socket, ``/tmp/robocup`` on the robot.
Every 12 ms the robot sends one MessagePack map of sensor arrays; the client answers each
with one map of joint positions, stiffness and LEDs (:mod:`naowbc.backends.lola_protocol`).
:class:`LolaBackend` speaks it: :meth:`LolaBackend.reset` connects and reads the first
sensor map; each :meth:`LolaBackend.step` answers the newest map with one command and waits
for the next one. This is the transport only: it converts units and conventions, passes
sensor values through as they came (judging them, clamping commands, ramping stiffness is
the safety layer's job) and turns transport failures into :class:`RobotFault`:

- ``malformed``: bytes that are not MessagePack, a message that is not a map of arrays of
  the right length, or a message cut off by the end of the stream;
- ``missing_key``: a sensor category missing from the map;
- ``watchdog``: no complete message for ``watchdog_s`` (docs/nao-hardware.md §8.2: teams
  treat ~100 ms without a frame as a lost link);
- ``connection``: the socket cannot be reached, or the robot closed it.

Conversions (docs/nao-hardware.md §8.2): joints by name through :class:`JointMap`
(RHipYawPitch reads LHipYawPitch; its command is dropped); the accelerometer times
``accel_sign`` (default −1, as B-Human, HULKs and Nao Devils do: the specific force,
+9.81 z upright, :class:`NaoSensors`); the battery charge is already a fraction; FSRs in kg.
A non-finite command is refused before the wire. One client at a time: an exclusive
``flock`` on ``socket_path + ".lock"``.
"""

from __future__ import annotations

import fcntl
import math
import os
import select
import socket
import time
from collections.abc import Mapping, Sequence

import numpy as np

from naowbc.backends.base import (
    FOOT_SIDES,
    Backend,
    BackendInfo,
    Command,
    ExternalForce,
    NaoSensors,
    PositionCommand,
    RobotReading,
)
from naowbc.backends.lola_protocol import (
    BATTERY_CHARGE,
    JointMap,
    LolaFrame,
    MessageReader,
    decode_sensors,
    encode_command,
)
from naowbc.errors import NaowbcError, RobotFault
from naowbc.model import NaoModel

__all__ = ["CYCLE_S", "DEFAULT_SOCKET", "LolaBackend", "reading_from_frame"]

DEFAULT_SOCKET = "/tmp/robocup"
CYCLE_S = 0.012  # docs/nao-hardware.md §6
TEMPERATURE_STATUS = {1: "hot", 2: "stiffness reduced by the firmware", 3: "stiffness 0"}


def reading_from_frame(
    frame: LolaFrame,
    joints: JointMap,
    time_s: float,
    accel_sign: float = -1.0,
    low_battery: float = 0.2,
) -> RobotReading:
    """The :class:`RobotReading` of one LoLA sensor map.

    The :class:`RobotReading` of one LoLA sensor map: values as sent, in the model's
    joint order and naowbc's conventions; warnings for hot joints and a low battery.
    """
    fsr = {side: frame.fsr[4 * i : 4 * i + 4].copy() for i, side in enumerate(FOOT_SIDES)}
    charge = float(frame.battery[BATTERY_CHARGE])
    status = joints.to_model(frame.status).astype(int)
    sensors = NaoSensors(
        time_s=time_s,
        joint_positions=joints.to_model(frame.position),
        gyro_rad_s=frame.gyroscope.copy(),
        accel_mps2=accel_sign * frame.accelerometer,
        fsr_kg=fsr,
        angle_xy_rad=frame.angles.copy(),
        stiffness=joints.to_model(frame.stiffness),
        temperature_status=status,
        temperature_c=joints.to_model(frame.temperature),
        battery_charge=charge,
        chest_button=bool(frame.touch[0] != 0.0),
    )
    warnings = []
    for name, value in zip(joints.joint_names, status, strict=True):
        if value >= 1 and name != "RHipYawPitch":  # one sensor: warn once, as LHipYawPitch
            warnings.append(f"temperature {name} {TEMPERATURE_STATUS.get(int(value), value)}")
    if charge > 1.0:
        warnings.append(
            f"battery charge {charge:g} > 1: LoLA reports a fraction (docs/nao-hardware.md §8.2.1)"
        )
    elif charge < low_battery:
        warnings.append(f"battery {100.0 * charge:.0f} %")
    return RobotReading(time_s=time_s, sensors=sensors, warnings=tuple(warnings))


class LolaBackend(Backend):
    """A NAO6 over LoLA (see the module docstring).

    Args:
        nao: the controller's model; its joints are read and commanded by name, its locked
            joints are held at their locked angles (:class:`JointMap`).
        socket_path: LoLA's socket.
        watchdog_s: the longest wait for a sensor message before ``RobotFault("watchdog")``.
        accel_sign: multiplies LoLA's accelerometer vector (−1: B-Human's reading of the
            raw sign, docs/nao-hardware.md §7.2; check it on a robot).
        low_battery: a charge (fraction) below which each reading carries a warning.
        connect_timeout_s: how long :meth:`reset` retries connecting.
        leds: LED arrays sent with every command (name → values, see ``LED_LENGTHS``).
    """

    def __init__(
        self,
        nao: NaoModel,
        socket_path: str | os.PathLike = DEFAULT_SOCKET,
        watchdog_s: float = 0.1,
        accel_sign: float = -1.0,
        low_battery: float = 0.2,
        connect_timeout_s: float = 1.0,
        leds: Mapping[str, Sequence[float]] | None = None,
    ) -> None:
        if not (watchdog_s > 0 and math.isfinite(watchdog_s)):
            raise NaowbcError(f"watchdog_s = {watchdog_s!r}: a positive number of seconds")
        if accel_sign not in (-1.0, 1.0):
            raise NaowbcError(f"accel_sign = {accel_sign!r}: +1 or -1")
        self.nao = nao
        self.socket_path = os.fspath(socket_path)
        self.watchdog_s = float(watchdog_s)
        self.accel_sign = float(accel_sign)
        self.low_battery = float(low_battery)
        self.connect_timeout_s = float(connect_timeout_s)
        self.leds = dict(leds or {})
        self.joints = JointMap(nao.joint_names, nao.locked_joints)
        self._sock: socket.socket | None = None
        self._lock_fd: int | None = None
        self._reader: MessageReader | None = None
        self._frame: LolaFrame | None = None
        self._t0 = 0.0

    # --- Backend interface -----------------------------------------------------------------

    @property
    def info(self) -> BackendInfo:
        """See :attr:`Backend.info`."""
        return BackendInfo(
            actuation="position",
            control_period_s=CYCLE_S,
            physics_dt_s=None,
            has_yaw_gyro=True,
            has_ground_truth=False,
        )

    def reset(self, q: np.ndarray | None = None, v: np.ndarray | None = None) -> RobotReading:
        """Connect (taking the lock) and return the first sensor message.

        Connect (taking the lock) and return the first sensor message. ``q, v`` are
        ignored: a real robot is where it is.
        """
        self.close()
        self._take_lock()
        try:
            self._connect()
            self._reader = MessageReader()
            self._t0 = time.monotonic()
            self._frame = self._wait_for_message()
        except BaseException:
            self.close()
            raise
        return self._reading()

    def step(
        self,
        command: Command,
        duration_s: float = CYCLE_S,
        external_forces: Sequence[ExternalForce] = (),
    ) -> RobotReading:
        """Answer the newest sensor message with ``command`` and return the next one.

        Answer the newest sensor message with ``command`` (model order) and return the
        next one. ``duration_s`` must be one LoLA cycle; a real robot takes no pushes.
        """
        if self._sock is None or self._frame is None:
            raise NaowbcError("reset (connect) the lola backend before stepping it")
        if abs(duration_s - CYCLE_S) > 1e-9:
            raise NaowbcError(f"duration_s = {duration_s!r}: a LoLA step is one {CYCLE_S} s cycle")
        if external_forces:
            raise NaowbcError("a real robot takes no simulated pushes (external_forces)")
        if not isinstance(command, PositionCommand):
            raise NaowbcError(f"the lola backend takes a PositionCommand, got {type(command)}")
        positions, stiffness = self.joints.to_lola(
            command.positions, command.stiffness, self._frame.position
        )
        packet = encode_command(positions, stiffness, self.leds)  # raises on non-finite
        try:
            self._sock.sendall(packet)
        except OSError as exc:
            try:  # what the robot sent before it hung up says why (a truncated message?)
                self._drain(None)
            finally:
                self.close()
            raise RobotFault("connection", f"LoLA socket {self.socket_path}: {exc}") from exc
        try:
            self._frame = self._wait_for_message()
        except BaseException:
            self.close()
            raise
        return self._reading()

    def close(self) -> None:
        """See :meth:`Backend.close`."""
        if self._sock is not None:
            try:
                self._sock.close()
            finally:
                self._sock = None
        if self._lock_fd is not None:
            try:
                fcntl.flock(self._lock_fd, fcntl.LOCK_UN)
                os.close(self._lock_fd)
            finally:
                self._lock_fd = None
        self._reader = None
        self._frame = None

    # --- transport -------------------------------------------------------------------------

    def _take_lock(self) -> None:
        path = self.socket_path + ".lock"
        try:
            fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o666)
        except OSError as exc:
            raise NaowbcError(f"cannot open the LoLA client lock {path}: {exc}") from exc
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            os.close(fd)
            raise NaowbcError(
                f"another client drives the robot at {self.socket_path} (the lock {path} is "
                "held): one client at a time"
            ) from None
        self._lock_fd = fd

    def _connect(self) -> None:
        deadline = time.monotonic() + self.connect_timeout_s
        while True:
            sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
            try:
                sock.connect(self.socket_path)
            except OSError as exc:
                sock.close()
                if time.monotonic() >= deadline:
                    raise RobotFault(
                        "connection", f"cannot connect to LoLA at {self.socket_path}: {exc}"
                    ) from exc
                time.sleep(0.01)
                continue
            sock.setblocking(False)
            self._sock = sock
            return

    def _wait_for_message(self) -> LolaFrame:
        """Block until a complete message arrives and return the newest.

        Block until at least one complete message arrives (within the watchdog), read
        everything that is there, and return the newest message.
        """
        assert self._sock is not None  # connected (reset)
        deadline = time.monotonic() + self.watchdog_s
        newest = None
        while True:
            newest = self._drain(newest)
            if newest is not None:
                return newest
            remaining = deadline - time.monotonic()
            if remaining <= 0.0:
                raise RobotFault(
                    "watchdog", f"no LoLA message within {1e3 * self.watchdog_s:.0f} ms"
                )
            select.select([self._sock], [], [], remaining)

    def _drain(self, newest: LolaFrame | None) -> LolaFrame | None:
        """Decode every complete message available now and return the newest.

        Read all bytes available now and decode every complete message (any bad one
        is a fault, not only the newest); return the newest (``newest`` if none came).
        """
        assert self._sock is not None and self._reader is not None  # connected (reset)
        while True:
            try:
                data = self._sock.recv(65536)
            except (BlockingIOError, InterruptedError):
                return newest
            except OSError as exc:
                # a robot that hangs up with our answer unread resets the socket (after the
                # bytes it sent): a message cut off before that is still a truncated message
                if self._reader.pending:
                    raise RobotFault(
                        "malformed", f"a truncated message, then the robot reset the link: {exc}"
                    ) from exc
                raise RobotFault("connection", f"LoLA socket {self.socket_path}: {exc}") from exc
            if not data:
                if self._reader.pending:
                    raise RobotFault("malformed", "a truncated message, then the robot closed")
                raise RobotFault("connection", f"LoLA closed the socket {self.socket_path}")
            self._reader.feed(data)
            for message in self._reader.messages():
                newest = decode_sensors(message)

    def _reading(self) -> RobotReading:
        assert self._frame is not None  # a message came (reset)
        return reading_from_frame(
            self._frame,
            self.joints,
            time.monotonic() - self._t0,
            self.accel_sign,
            self.low_battery,
        )

    @property
    def last_frame(self) -> LolaFrame | None:
        """The newest decoded LoLA message, in LoLA's order and units (for logs and tests)."""
        return self._frame
