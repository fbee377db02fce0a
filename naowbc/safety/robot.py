"""``SafeRobot``: the safety layer between every controller and every robot.

``SafeRobot``: the safety layer between every controller and every robot
(docs/design.md §6, docs/nao-hardware.md §12).

It wraps any backend that follows the contract of :mod:`naowbc.backends.base` and is a
backend itself, so the runner drives it as it drives the robot:

- :meth:`SafeRobot.reset` checks the first reading, refuses to start unless the torso is
  upright, holds the measured positions and ramps stiffness from the robot's own (0 when
  limp; never below what it has) to the target over ``start_ramp_s``; it returns the last
  reading.
- :meth:`SafeRobot.step` sanitizes every command (:mod:`naowbc.safety.sanitize`), checks
  every reading (:mod:`naowbc.safety.checks`), switches to fall protection on a detected
  fall (the controller's commands are then ignored), stops through the stop sequence when
  the chest button is held for 3 s (:class:`StopRequested`). A sensor fault raises
  :class:`naowbc.errors.RobotFault` after the stop sequence (the robot upright) or a
  stiffness ramp-down in place (the robot not upright). A non-finite command is never sent:
  the last safe command is held, the stop sequence runs, :class:`NonFiniteCommand` is raised.
- :meth:`SafeRobot.close` (and a Ctrl-C inside ``reset`` or ``step``) runs the stop
  sequence if the robot is upright and stiff, a ramp-down in place if it is stiff and not
  upright, then closes the backend.

Everything it did is in :attr:`SafeRobot.events` (and passed to ``on_event``).

A torque backend (the ``dart`` simulation) gets the finite check and a clamp at ± the stall
torques only; it has no stiffness to ramp.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

import numpy as np

from naowbc.actuators import JointMotors
from naowbc.backends.base import (
    Backend,
    BackendInfo,
    Command,
    ExternalForce,
    NaoSensors,
    Observation,
    PositionCommand,
    RobotReading,
    TorqueCommand,
)
from naowbc.errors import DivergenceError, NaowbcError, RobotFault
from naowbc.model import NaoModel
from naowbc.safety.checks import FrozenDetector, inspect
from naowbc.safety.config import STIFFNESS_TOLERANCE, SafetyConfig, joint_limits
from naowbc.safety.sanitize import Sanitized, hold, sanitize, sanitize_torque
from naowbc.safety.sequences import (
    ChestButtonHold,
    beyond_fall_tilt,
    fall_command,
    falling,
    ramp_stiffness,
    start_ramp,
    stop_sequence,
    upright_to_start,
)


class NonFiniteCommand(DivergenceError):
    """The controller produced a non-finite command.

    The controller produced a non-finite command (the controller diverged: exit code
    3). It was not sent; the robot was stopped first.
    """


class StopRequested(NaowbcError):
    """The chest button was held for 3 s: the robot was stopped through the stop sequence.

    The chest button was held for 3 s: the robot was stopped through the stop sequence.
    Exit code 130, as a Ctrl-C.
    """

    exit_code = 130


@dataclass(frozen=True)
class SafetyEvent:
    """What the safety layer did or saw.

    What the safety layer did or saw. ``kind``: ``start_ramp``, ``clamped``,
    ``step_limited``, ``stiffness_clamped``, ``non_finite_command``, ``warning``, ``fault``,
    ``fall_protection``, ``chest_button``, ``stop_sequence``, ``ramp_down``,
    ``interrupted``, ``stop_aborted``. ``cycles``: how many consecutive cycles it lasted
    (repeats of the same event are counted, not listed).
    """

    time_s: float
    kind: str
    message: str
    cycles: int = 1


def sensors_of(reading: object) -> NaoSensors:
    """The :class:`NaoSensors` of a reading.

    The :class:`NaoSensors` of a reading (a ``RobotReading`` or an emulated
    observation).
    """
    sensors = getattr(reading, "sensors", None)
    if not isinstance(sensors, NaoSensors):
        raise RobotFault("malformed", f"a reading without sensors: {type(reading).__name__}")
    return sensors


class SafeRobot(Backend):
    """The safety layer around ``backend`` (see the module docstring).

    Args:
        backend: any backend following the contract (``info``, ``reset``, ``step``).
        nao: the controller's model (joint order and position limits).
        motors: the joints' motors in ``nao.joint_names`` order (the step limit uses their
            no-load speeds, the torque clamp their stall torques).
        target_stiffness: the stiffness the start ramp ends at (the scenario's), a number
            or (na,).
        config: the sequences' durations and the stop stiffness.
        on_event: called with every new :class:`SafetyEvent` (e.g. to print warnings).
    """

    def __init__(
        self,
        backend: Backend,
        nao: NaoModel,
        motors: JointMotors,
        target_stiffness: float | Sequence[float] = 1.0,
        config: SafetyConfig | None = None,
        on_event: Callable[[SafetyEvent], None] | None = None,
    ) -> None:
        self.backend = backend
        self.nao = nao
        self.motors = motors
        self.config = config or SafetyConfig()
        self.on_event = on_event
        info: BackendInfo = backend.info
        self._info = info
        self.position = info.actuation == "position"
        if self.position:
            if info.control_period_s is None:
                raise NaowbcError("safety: a position-controlled robot must declare its cycle")
            self.limits = joint_limits(nao, motors, info.control_period_s)
            self.period_s = info.control_period_s
            self._frozen = FrozenDetector(self.period_s)
        target = np.broadcast_to(np.asarray(target_stiffness, dtype=float), (nao.na,)).copy()
        if not np.all((target >= 0.0) & (target <= 1.0)):
            raise NaowbcError(f"safety: target stiffness {target_stiffness!r}: in [0, 1]")
        self.target_stiffness = target
        self.events: list[SafetyEvent] = []
        #: ``idle``, ``running``, ``fall_protection``, ``stopped`` (after a stop sequence,
        #: a ramp-down or close), ``faulted`` (stopping failed).
        self.state = "idle"
        self.fall_direction: str | None = None
        self._fall_start_s = 0.0
        self._last_sent: PositionCommand | TorqueCommand | None = None
        self._sensors: NaoSensors | None = None
        self._reading: Observation | RobotReading | None = None
        self._button = ChestButtonHold()
        self._warnings: frozenset[str] = frozenset()
        self._closed = False

    # --- the Backend contract -------------------------------------------------------------

    @property
    def info(self) -> BackendInfo:
        """The wrapped backend's :class:`BackendInfo`."""
        return self._info

    @property
    def last_command(self) -> PositionCommand | TorqueCommand | None:
        """The last command actually sent to the robot."""
        return self._last_sent

    @property
    def fell(self) -> bool:
        """A fall was detected (the robot is in fall protection)."""
        return self.fall_direction is not None

    @property
    def safe_to_leave(self) -> bool:
        """Nothing is left to do for a supervisor: the robot was stopped.

        Nothing is left to do for a supervisor: the robot was stopped (or never
        started, or is limp). A runner tells its supervisor "done" only when this holds.
        """
        if self.state in ("idle", "stopped"):
            return True
        return self.position and self._sensors is not None and not self._stiff()

    def reset(self, q: np.ndarray, v: np.ndarray, start: bool = True) -> Observation | RobotReading:
        """Reset (connect to) the robot and, with ``start``, run the start sequence.

        Reset (connect to) the robot and, with ``start``, run the start sequence; return
        the last reading. ``start=False`` takes over a robot as it is (the supervisor): the
        measured positions and stiffness become the last command, nothing is sent.
        """
        self.events.clear()
        self.state, self.fall_direction = "idle", None
        self._button = ChestButtonHold()
        self._warnings = frozenset()
        reading = self.backend.reset(q, v)
        self._reading = reading
        if not self.position:
            self._last_sent = TorqueCommand(np.zeros(self.nao.na))
            self.state = "running"
            return reading
        self._frozen.reset()
        try:
            sensors = self._check(reading)
        except RobotFault as fault:
            if start:
                self._record("fault", str(fault))
                raise
            # taking over a robot to stop it: a bad value must not prevent the stop
            self._record("fault", f"{fault} (taking over to stop the robot anyway)")
            sensors = sensors_of(reading)
        self._sensors = sensors
        measured = np.clip(sensors.joint_positions, self.limits.lower, self.limits.upper)
        self._last_sent = PositionCommand(measured, np.clip(sensors.stiffness, 0.0, 1.0))
        self.state = "running"
        if not start:
            return reading
        why = upright_to_start(sensors)
        if why is not None:
            self._record("fault", f"not started: {why}")
            raise RobotFault("not_upright", f"the robot must stand upright to start: {why}")
        # From the stiffness the robot has (0 on a limp robot, as the ramp from 0),
        # never below it: dropping a standing, stiff robot to 0 folds its knees (0.36 rad
        # in 0.16 s on the emulated V5) and, with a few late cycles, lets it fall.
        start_stiffness = np.minimum(np.clip(sensors.stiffness, 0.0, 1.0), self.target_stiffness)
        ramp = start_ramp(
            measured, self.target_stiffness, self.config.start_ramp_s, self.period_s,
            start_stiffness,
        )  # fmt: skip
        self._record(
            "start_ramp",
            f"measured positions held, stiffness {start_stiffness.min():g} → "
            f"{self.target_stiffness.max():g} over {self.config.start_ramp_s:g} s "
            f"({len(ramp)} commands)",
        )
        try:
            for command in ramp:
                self._send_checked(command)
                if self._detect_fall(self._sensors):
                    break  # the robot fell during the ramp: fall protection from here on
        except KeyboardInterrupt:
            self._interrupted()
            raise
        return self._reading

    def step(
        self,
        command: PositionCommand | TorqueCommand,
        duration_s: float,
        external_forces: Sequence[ExternalForce] = (),
    ) -> Observation | RobotReading:
        """Send ``command``, sanitized, for ``duration_s``; return the checked reading."""
        if self.state not in ("running", "fall_protection"):
            raise NaowbcError(f"safety: the robot is {self.state}; reset it before stepping")
        if not self.position:
            return self._step_torque(command, duration_s, external_forces)
        try:
            return self._step_position(command, duration_s, external_forces)
        except KeyboardInterrupt:
            self._interrupted()
            raise

    def close(self) -> None:
        """Stop the robot, then close the backend.

        Stop the robot (stop sequence if upright and stiff, ramp-down if stiff and not
        upright), then close the backend. Idempotent.
        """
        if self._closed:
            return
        try:
            if self.position and self.state in ("running", "fall_protection"):
                try:
                    self._stop("close")
                except KeyboardInterrupt:
                    self._record("interrupted", "Ctrl-C during the stop sequence: it was cut")
                    raise
        finally:
            self._closed = True
            self.backend.close()

    # --- internals ---------------------------------------------------------------------------

    def _record(self, kind: str, message: str) -> None:
        time_s = float(self._sensors.time_s) if self._sensors is not None else 0.0
        last = self.events[-1] if self.events else None
        if last is not None and last.kind == kind and last.message == message:
            self.events[-1] = replace(last, cycles=last.cycles + 1, time_s=last.time_s)
            return
        event = SafetyEvent(time_s, kind, message)
        self.events.append(event)
        if self.on_event is not None:
            self.on_event(event)

    def _check(self, reading: object) -> NaoSensors:
        """Check a reading: record its warnings (new ones only), raise its first fault."""
        sensors = sensors_of(reading)
        findings = inspect(sensors, self.limits, self._info.has_yaw_gyro)
        warnings = set(findings.warnings) | set(getattr(reading, "warnings", ()))
        for warning in sorted(warnings - self._warnings):
            self._record("warning", warning)
        self._warnings = frozenset(warnings)
        if findings.faults:
            raise findings.faults[0]
        self._frozen.update(sensors)
        return sensors

    def _send(
        self,
        command: Command,
        duration_s: float | None = None,
        forces: Sequence[ExternalForce] = (),
    ) -> Sanitized:
        """Sanitize ``command`` against the last one sent, send it, return the reading."""
        assert isinstance(self._last_sent, PositionCommand)  # position controlled, after reset
        measured = self._sensors.joint_positions if self._sensors is not None else None
        measured = self._last_sent.positions if measured is None else measured
        result = sanitize(command, self._last_sent, measured, self.limits)
        if result.non_finite:
            return result
        for kind in ("clamped", "step_limited", "stiffness_clamped"):
            joints = getattr(result, kind)
            if joints:
                self._record(kind, ", ".join(joints))
        self._last_sent = result.command
        period = self.period_s if duration_s is None else duration_s
        self._reading = self.backend.step(result.command, period, forces)
        return result

    def _send_checked(
        self,
        command: PositionCommand,
        duration_s: float | None = None,
        forces: Sequence[ExternalForce] = (),
    ) -> Observation | RobotReading:
        """:meth:`_send` and check the reading; a fault stops the robot, then raises."""
        self._send(command, duration_s, forces)
        try:
            self._sensors = self._check(self._reading)
        except RobotFault as fault:
            self._record("fault", str(fault))
            self._stop("fault")
            raise
        assert self._reading is not None  # set by reset
        return self._reading

    def _step_position(
        self, command: Command, duration_s: float, forces: Sequence[ExternalForce]
    ) -> Observation | RobotReading:
        if self.state == "fall_protection":
            assert self._sensors is not None and self.fall_direction is not None  # a fall seen
            elapsed = float(self._sensors.time_s) - self._fall_start_s
            command = fall_command(
                self.fall_direction, elapsed < self.config.fall_early_s, self.limits
            )
        result = self._send(command, duration_s, forces)
        if result.non_finite:
            self._record("non_finite_command", ", ".join(result.non_finite))
            self._last_sent = result.command
            self._stop("non-finite command")
            raise NonFiniteCommand(
                "the controller's command is non-finite on "
                + ", ".join(result.non_finite)
                + "; it was not sent (the last safe command was held, then the stop sequence ran)"
            )
        try:
            sensors = self._check(self._reading)
        except RobotFault as fault:
            self._record("fault", str(fault))
            self._stop("fault")
            raise
        self._sensors = sensors
        self._detect_fall(sensors)
        if self._button.update(bool(sensors.chest_button), float(sensors.time_s)):
            self._record("chest_button", "chest button held 3 s: stopping")
            self._stop("chest button")
            raise StopRequested("the chest button was held for 3 s: the robot was stopped")
        assert self._reading is not None  # set by reset
        return self._reading

    def _detect_fall(self, sensors: NaoSensors) -> bool:
        """Switch to fall protection on a detected fall; True if it did."""
        if self.state != "running":
            return False
        direction = falling(sensors)
        if direction is None:
            return False
        self.state, self.fall_direction = "fall_protection", direction
        self._fall_start_s = float(sensors.time_s)
        roll, pitch = (float(a) for a in sensors.angle_xy_rad)
        self._record(
            "fall_protection",
            f"falling {direction} (AngleX {roll:.2f}, AngleY {pitch:.2f} rad): "
            "protective posture, stiffness 0.5/0.3 then 0.2",
        )
        return True

    def _step_torque(
        self, command: Command, duration_s: float, forces: Sequence[ExternalForce]
    ) -> Observation | RobotReading:
        assert isinstance(self._last_sent, TorqueCommand)  # torque controlled, after reset
        safe, bad = sanitize_torque(command, self._last_sent, self.motors.stall_torque_nm)
        assert isinstance(command, TorqueCommand)  # sanitize_torque refuses any other
        if bad:
            names = ", ".join(self.nao.joint_names[i] for i in bad)
            self._record("non_finite_command", names)
            raise NonFiniteCommand(f"the controller's torque is non-finite on {names}; not sent")
        if not np.array_equal(safe.torques, np.asarray(command.torques, dtype=float)):
            self._record("clamped", "torque at the stall torque")
        self._last_sent = safe
        self._reading = self.backend.step(safe, duration_s, forces)
        return self._reading

    def _stiff(self) -> bool:
        last = self._last_sent
        assert not isinstance(last, TorqueCommand)  # only a position-controlled robot is stiff
        sent = last.stiffness if last is not None else np.zeros(1)
        measured = self._sensors.stiffness if self._sensors is not None else sent
        level = self.config.stop_stiffness + STIFFNESS_TOLERANCE
        return bool(np.max(sent) > level or np.max(measured) > level)

    def _stop(self, why: str) -> None:
        """The stop sequence (upright), a ramp-down in place (not upright), or nothing.

        The stop sequence (upright), a ramp-down in place (not upright), or nothing
        (not stiff). Faults while stopping are recorded, not raised: the commands do not
        depend on the readings, and the fault that led here is the one to report.
        """
        if self.state in ("stopped", "stopping", "faulted", "idle") or self._sensors is None:
            return
        config, last = self.config, self._last_sent
        assert isinstance(last, PositionCommand)  # set by reset with the sensors
        if not self._stiff():
            self.state = "stopped"
            return
        upright = self.state == "running" and beyond_fall_tilt(self._sensors) is None
        if upright:
            commands = stop_sequence(
                last.positions, last.stiffness, self.limits,
                config.crouch_s, config.stop_stiffness, config.stop_ramp_s,
            )  # fmt: skip
            self._record(
                "stop_sequence",
                f"{why}: crouch over {config.crouch_s:g} s, then stiffness → "
                f"{config.stop_stiffness:g} over {config.stop_ramp_s:g} s",
            )
        else:
            commands = ramp_stiffness(
                hold(last, self._sensors.joint_positions, self.limits).positions,
                last.stiffness, config.stop_stiffness, config.stop_ramp_s, self.period_s,
            )  # fmt: skip
            self._record(
                "ramp_down",
                f"{why}, robot not upright: stiffness → {config.stop_stiffness:g} over "
                f"{config.stop_ramp_s:g} s in place",
            )
        self.state = "stopping"
        try:
            for command in commands:
                self._send(command)
                try:
                    self._sensors = sensors_of(self._reading)
                except RobotFault:
                    pass
        except NaowbcError as fault:  # a robot fault, or a link its backend already closed
            self.state = "faulted"
            self._record("stop_aborted", f"the robot stopped answering: {fault}")
            return
        self.state = "stopped"

    def _interrupted(self) -> None:
        self._record("interrupted", "Ctrl-C")
        try:
            self._stop("Ctrl-C")
        except KeyboardInterrupt:
            self._record("interrupted", "Ctrl-C during the stop sequence: it was cut")
