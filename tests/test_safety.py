"""The safety layer (naowbc/safety, docs/nao-hardware.md §12).

Tolerances, and why:

- ``EXACT = 1e-12`` rad: sanitation is clipping arithmetic; only float round-off of
  ``start ± max_step`` separates a result from its bound.
- ``STILL_TILT_DEG = 10``: "the robot stays upright" — a crouching NAO leans a few degrees
  (the crouch is 3° forward); a fall passes 45° (docs/design.md §3). 10° leaves room for
  the sway of the crouch, and is far below a fall.
- ``CROUCH_REACHED_RAD = 0.05``: the crouch is "reached" when every joint is within this of
  it at the end of the stop: the servos' steady-state error under the crouching load at
  stiffness 1 (measured ≤ 0.01 rad) plus the encoder resolution, with margin.
- ``RAMP_HOLD_RAD = 0.01``: at the end of the start ramp the joints are back within this of
  the measured start (measured 0.8 mrad on the emulated V5): a robot that sagged and did
  not recover would not be.
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from naowbc.backends.base import (
    Backend,
    BackendInfo,
    ExternalForce,
    NaoSensors,
    PositionCommand,
    RobotReading,
    TorqueCommand,
)
from naowbc.backends.emulated import EmulatedBackend
from naowbc.control.stance import standing_configuration
from naowbc.errors import RobotFault
from naowbc.robot_description import PROFILES, joint_motors
from naowbc.safety import checks, config, sanitize, sequences
from naowbc.safety.robot import NonFiniteCommand, SafeRobot, StopRequested
from naowbc.safety.supervisor import DONE, RobotSpec, watch
from tests.conftest import REDUCED_LOCK, URDF

EXACT = 1e-12
STILL_TILT_DEG = 10.0
CROUCH_REACHED_RAD = 0.05
RAMP_HOLD_RAD = 0.01
PERIOD = 0.01  # the V5 cycle


@pytest.fixture(scope="module")
def motors(nao):
    return joint_motors(PROFILES["v5"], nao.joint_names)


@pytest.fixture(scope="module")
def limits(nao, motors):
    return config.joint_limits(nao, motors, PERIOD)


@pytest.fixture(scope="module")
def q_stand(nao):
    return standing_configuration(nao, "double")


class Spy(Backend):
    """A robot that records every command that reaches it.

    Records every command that reaches the robot; ``mutate(k, sensors)`` may change the
    k-th step's sensors (k = 0 is the reset), ``interrupt_at`` raises a Ctrl-C there.
    """

    def __init__(self, inner: Backend, mutate=None, interrupt_at: int | None = None):
        self.inner, self.mutate, self.interrupt_at = inner, mutate, interrupt_at
        self.sent: list[PositionCommand] = []
        self.readings = []
        self.k = 0
        self.closed = False

    @property
    def info(self):
        return self.inner.info

    def _out(self, reading):
        if self.mutate is not None:
            sensors = self.mutate(self.k, reading.sensors)
            if sensors is not reading.sensors:
                reading = dataclasses.replace(reading, sensors=sensors)
        self.readings.append(reading)
        return reading

    def reset(self, q, v):
        self.k = 0
        return self._out(self.inner.reset(q, v))

    def step(self, command, duration_s, external_forces=()):
        self.k += 1
        if self.interrupt_at is not None and self.k == self.interrupt_at:
            self.interrupt_at = None
            raise KeyboardInterrupt
        self.sent.append(command)
        return self._out(self.inner.step(command, duration_s, external_forces))

    def close(self):
        self.closed = True
        self.inner.close()


def emulated(nao, seed=0):
    return EmulatedBackend(nao, "v5", seed=seed)


def safe_robot(nao, motors, spy, **config_kwargs):
    return SafeRobot(spy, nao, motors, config=config.SafetyConfig(**config_kwargs))


def tilt_deg(obs) -> float:
    """The largest true torso tilt over the physics steps of an observation."""
    return math.degrees(math.acos(float(np.clip(np.min(obs.physics_steps.torso_up_z), -1, 1))))


def assert_all_sent_safe(spy: Spy, limits) -> None:
    """Check that every command that reached the robot was safe.

    Nothing non-finite or outside the limits reached the robot; each step within the
    speed limit of the one before (the robot's measured start before the first).
    """
    previous = None
    for command in spy.sent:
        assert np.isfinite(command.positions).all() and np.isfinite(command.stiffness).all()
        assert np.all(command.positions >= limits.lower - EXACT)
        assert np.all(command.positions <= limits.upper + EXACT)
        assert np.all((command.stiffness >= 0) & (command.stiffness <= 1))
        if previous is not None:
            stiff = command.stiffness > 0
            step = np.abs(command.positions - previous.positions)[stiff]
            assert np.all(step <= limits.max_step[stiff] + EXACT)
        previous = command


# --- 1. command sanitation (pure) ------------------------------------------------------------


def random_command(rng, limits, n):
    """Commands of every kind, inside and outside the limits.

    Commands of every kind: inside, far outside the limits, non-finite entries,
    stiffness outside [0, 1] and exactly 0.
    """
    span = limits.upper - limits.lower
    positions = limits.lower + span * rng.uniform(-1.0, 2.0, n)
    stiffness = rng.uniform(-0.5, 1.5, n)
    stiffness[rng.random(n) < 0.1] = 0.0
    kind = rng.integers(4)
    if kind == 1:
        positions[rng.integers(n)] = rng.choice([np.nan, np.inf, -np.inf])
    elif kind == 2:
        stiffness[rng.integers(n)] = rng.choice([np.nan, np.inf, -np.inf])
    return PositionCommand(positions, stiffness)


def test_sanitize_property_nothing_unsafe_ever_leaves(limits, rng):
    """Over 3000 random commands chained as a controller would send them, every one leaves safe.

    Over 3000 random commands chained as a controller would send them: every command
    that leaves is finite, inside the limits, moves each stiff joint by at most its speed
    limit × the cycle, has stiffness in [0, 1], RHipYawPitch = LHipYawPitch, and a joint at
    zero stiffness is sent its measured position.
    """
    n = len(limits.joint_names)
    left, right = limits.hip_yaw_pitch
    measured = 0.5 * (limits.lower + limits.upper)
    previous = PositionCommand(measured.copy(), np.zeros(n))
    for _ in range(3000):
        measured = np.clip(measured + rng.normal(0, 0.05, n), limits.lower - 0.05, limits.upper)
        measured[right] = measured[left]  # one motor, one sensor (docs/nao-hardware.md §2.3)
        command = random_command(rng, limits, n)
        result = sanitize.sanitize(command, previous, measured, limits)
        sent = result.command
        finite = np.isfinite(command.positions).all() and np.isfinite(command.stiffness).all()
        assert bool(result.non_finite) == (not finite)
        assert np.isfinite(sent.positions).all() and np.isfinite(sent.stiffness).all()
        assert np.all(sent.positions >= limits.lower) and np.all(sent.positions <= limits.upper)
        assert np.all((sent.stiffness >= 0.0) & (sent.stiffness <= 1.0))
        assert sent.positions[right] == sent.positions[left]
        assert sent.stiffness[right] == sent.stiffness[left]
        limp = sent.stiffness == 0.0
        expected = np.clip(measured, limits.lower, limits.upper)
        np.testing.assert_array_equal(sent.positions[limp], expected[limp])
        step = np.abs(sent.positions - previous.positions)
        assert np.all(step[~limp] <= limits.max_step[~limp] + EXACT)
        if not finite:  # the last safe command held
            np.testing.assert_array_equal(sent.stiffness, previous.stiffness)
            np.testing.assert_array_equal(sent.positions[~limp], previous.positions[~limp])
        previous = sent


def test_sanitize_names_what_it_changed(limits):
    n = len(limits.joint_names)
    knee = limits.index("LKneePitch")
    head = limits.index("HeadYaw")
    previous = PositionCommand(np.clip(np.zeros(n), limits.lower, limits.upper), np.ones(n))
    positions, stiffness = previous.positions.copy(), np.ones(n)
    positions[knee] = limits.upper[knee] + 1.0  # outside, and a big step
    positions[head] += 0.5 * limits.max_step[head]  # a small step: untouched
    stiffness[limits.index("HeadPitch")] = 1.7
    result = sanitize.sanitize(PositionCommand(positions, stiffness), previous,
                               previous.positions, limits)  # fmt: skip
    assert result.clamped == ("LKneePitch",)
    assert "LKneePitch" in result.step_limited and "HeadYaw" not in result.step_limited
    assert result.stiffness_clamped == ("HeadPitch",)
    assert result.command.positions[knee] == pytest.approx(
        previous.positions[knee] + limits.max_step[knee], abs=EXACT
    )
    assert result.command.positions[head] == positions[head]


def test_step_limit_is_the_no_load_speed_times_the_cycle(nao, motors, limits):
    expected = config.STEP_SPEED_FRACTION * motors.no_load_speed_rad_s * PERIOD
    np.testing.assert_allclose(limits.max_step, expected, rtol=0, atol=EXACT)
    assert config.STEP_SPEED_FRACTION == 1.0


def test_sanitize_non_finite_holds_the_last_safe_command(limits):
    n = len(limits.joint_names)
    previous = PositionCommand(np.clip(np.full(n, 0.1), limits.lower, limits.upper), np.ones(n))
    bad = PositionCommand(np.full(n, np.nan), np.ones(n))
    result = sanitize.sanitize(bad, previous, previous.positions + 0.01, limits)
    assert result.non_finite == limits.joint_names
    np.testing.assert_array_equal(result.command.positions, previous.positions)
    np.testing.assert_array_equal(result.command.stiffness, previous.stiffness)


def test_sanitize_torque():
    stall = np.array([1.0, 2.0])
    previous = TorqueCommand(np.array([0.1, 0.2]))
    held, bad = sanitize.sanitize_torque(TorqueCommand(np.array([np.inf, 0.0])), previous, stall)
    assert held is previous and bad == (0,)
    clipped, bad = sanitize.sanitize_torque(TorqueCommand(np.array([5.0, -5.0])), previous, stall)
    np.testing.assert_array_equal(clipped.torques, [1.0, -2.0])
    assert bad == ()


# --- 2. sensor checks ---------------------------------------------------------------------------


def nominal_sensors(limits, **changes) -> NaoSensors:
    n = len(limits.joint_names)
    sensors = NaoSensors(
        time_s=0.0,
        joint_positions=np.clip(np.zeros(n), limits.lower, limits.upper),
        gyro_rad_s=np.array([0.001, -0.002, 0.0005]),
        accel_mps2=np.array([0.0, 0.0, 9.81]),
        fsr_kg={"left": np.full(4, 0.6), "right": np.full(4, 0.6)},
        angle_xy_rad=np.array([0.0, 0.01]),
        stiffness=np.ones(n),
        temperature_status=np.zeros(n, dtype=int),
        temperature_c=np.full(n, 40.0),
        battery_charge=0.8,
    )
    return dataclasses.replace(sensors, **changes)


def faults_of(sensors, limits, has_yaw_gyro=True):
    return [f.kind for f in checks.inspect(sensors, limits, has_yaw_gyro).faults]


def test_nominal_reading_has_no_finding(limits):
    assert checks.inspect(nominal_sensors(limits), limits) == checks.Findings()


@pytest.mark.parametrize(
    "field, index, value, kind",
    [
        ("joint_positions", 3, np.nan, "non_finite"),
        ("gyro_rad_s", 0, np.inf, "non_finite"),
        ("accel_mps2", 2, np.nan, "non_finite"),
        ("angle_xy_rad", 1, np.nan, "non_finite"),
        ("stiffness", 0, np.nan, "non_finite"),
        ("temperature_c", 5, np.nan, "non_finite"),
        ("gyro_rad_s", 1, 1.01 * config.IMU_RANGE_MARGIN * config.GYRO_RANGE_RAD_S,
         "out_of_range"),
        ("accel_mps2", 0, -1.01 * config.IMU_RANGE_MARGIN * config.ACCEL_RANGE_MPS2,
         "out_of_range"),
        ("stiffness", 2, 1.1, "out_of_range"),
        ("stiffness", 2, -0.1, "out_of_range"),
    ],
)  # fmt: skip
def test_value_faults(limits, field, index, value, kind):
    sensors = nominal_sensors(limits)
    array = np.array(getattr(sensors, field), dtype=float)
    array[index] = value
    assert faults_of(dataclasses.replace(sensors, **{field: array}), limits) == [kind]


def test_joint_beyond_its_limit_by_more_than_the_margin(limits):
    knee = limits.index("RKneePitch")
    for excess, kinds in ((0.9 * config.JOINT_RANGE_MARGIN_RAD, []),
                          (1.1 * config.JOINT_RANGE_MARGIN_RAD, ["out_of_range"])):  # fmt: skip
        joints = nominal_sensors(limits).joint_positions.copy()
        joints[knee] = limits.upper[knee] + excess
        assert faults_of(nominal_sensors(limits, joint_positions=joints), limits) == kinds
        joints[knee] = limits.lower[knee] - excess
        assert faults_of(nominal_sensors(limits, joint_positions=joints), limits) == kinds


def test_fsr_faults(limits):
    for value, kinds in ((np.nan, ["non_finite"]),
                         (-1.01 * config.FSR_NEGATIVE_TOLERANCE_KG, ["out_of_range"]),
                         (-0.5 * config.FSR_NEGATIVE_TOLERANCE_KG, []),
                         (1.01 * config.FSR_MAX_KG, ["out_of_range"]),
                         (0.99 * config.FSR_MAX_KG, [])):  # fmt: skip
        cells = np.full(4, 0.6)
        cells[2] = value
        sensors = nominal_sensors(limits, fsr_kg={"left": np.full(4, 0.6), "right": cells})
        assert faults_of(sensors, limits) == kinds, value


def test_yaw_gyro_nan_only_allowed_without_a_yaw_gyro(limits):
    sensors = nominal_sensors(limits, gyro_rad_s=np.array([0.0, 0.0, np.nan]))
    assert faults_of(sensors, limits, has_yaw_gyro=False) == []
    assert faults_of(sensors, limits, has_yaw_gyro=True) == ["non_finite"]


def test_temperature_and_battery(limits):
    n = len(limits.joint_names)
    status = np.zeros(n, dtype=int)
    status[limits.index("LKneePitch")] = 1
    findings = checks.inspect(nominal_sensors(limits, temperature_status=status), limits)
    assert findings.faults == () and findings.warnings == ("temperature LKneePitch hot",)
    for level in (2, 3):
        status[limits.index("RHipPitch")] = level
        assert faults_of(nominal_sensors(limits, temperature_status=status), limits) == [
            "temperature"
        ]
    low = config.BATTERY_LOW_FRACTION
    findings = checks.inspect(nominal_sensors(limits, battery_charge=0.5 * low), limits)
    assert findings.faults == () and findings.warnings == ("battery 2 %",)
    assert checks.inspect(nominal_sensors(limits, battery_charge=2 * low), limits).warnings == ()
    assert checks.inspect(nominal_sensors(limits, battery_charge=np.nan), limits).faults == ()
    # a percentage where a fraction belongs (the unit is disputed on LoLA)
    assert faults_of(nominal_sensors(limits, battery_charge=80.0), limits) == ["out_of_range"]


def test_frozen_after_about_a_second_not_per_frame(limits):
    cycles = math.ceil(config.FROZEN_TIMEOUT_S / PERIOD)
    assert cycles == 100
    detector = checks.FrozenDetector(PERIOD)
    sensors = nominal_sensors(limits)
    changed = nominal_sensors(limits, gyro_rad_s=np.array([0.0011, -0.002, 0.0005]))
    for k in range(1000):  # a value repeated every other frame is not frozen
        detector.update(sensors if k % 2 else changed)
        detector.update(sensors)  # an exact repeat of the frame before
    detector.update(changed)
    for _ in range(cycles - 1):  # 99 repeats: 0.99 s unchanged
        detector.update(changed)
    with pytest.raises(RobotFault) as fault:
        detector.update(changed)  # 100 repeats: 1 s
    assert fault.value.kind == "frozen"


# --- 3. sequences (pure) -------------------------------------------------------------------


def test_start_ramp_is_monotone_from_zero_to_target(limits):
    n = len(limits.joint_names)
    measured = np.linspace(-0.1, 0.1, n)
    target = np.linspace(0.3, 1.0, n)
    ramp = sequences.start_ramp(measured, target, 1.0, PERIOD)
    assert len(ramp) == 101  # 0 then 100 cycles of 10 ms
    stiffness = np.array([c.stiffness for c in ramp])
    np.testing.assert_array_equal(stiffness[0], 0.0)
    np.testing.assert_allclose(stiffness[-1], target, rtol=0, atol=EXACT)
    assert np.all(np.diff(stiffness, axis=0) > 0)
    for command in ramp:
        np.testing.assert_array_equal(command.positions, measured)


def test_stop_sequence_pure(limits):
    n = len(limits.joint_names)
    start = np.clip(np.zeros(n), limits.lower, limits.upper)
    stiffness = np.full(n, 0.8)
    commands = sequences.stop_sequence(start, stiffness, limits, 2.0, 0.1, 1.0)
    assert len(commands) == 200 + 100
    crouch = sequences.posture(sequences.CROUCH, limits)
    np.testing.assert_allclose(commands[199].positions, crouch, atol=EXACT)
    for c in commands[:200]:
        np.testing.assert_array_equal(c.stiffness, stiffness)
    ramp = np.array([c.stiffness[0] for c in commands[200:]])
    assert np.all(np.diff(ramp) < 0) and ramp[-1] == pytest.approx(0.1, abs=EXACT)


@pytest.mark.parametrize(
    "angles, gyro, expected",
    [
        ((0.0, 0.7), (0.0, 1.0, 0.0), "forward"),
        ((0.0, 0.5), (0.0, 1.0, 0.0), None),  # below the forward threshold
        ((0.0, -0.5), (0.0, -1.0, 0.0), "backward"),
        ((0.5, 0.0), (1.0, 0.0, 0.0), "right"),
        ((-0.5, 0.0), (-1.0, 0.0, 0.0), "left"),
        ((0.0, 0.7), (0.0, 0.1, 0.0), None),  # tilted but not moving: resting, not falling
        ((0.0, 0.7), (0.0, -1.0, 0.0), None),  # tilted and coming back
        ((0.0, 0.9), (0.0, 0.0, 0.0), "forward"),  # beyond 45°: fallen, moving or not
    ],
)
def test_fall_detection(limits, angles, gyro, expected):
    sensors = nominal_sensors(limits, angle_xy_rad=np.array(angles), gyro_rad_s=np.array(gyro))
    assert sequences.falling(sensors) == expected


def test_upright_to_start(limits):
    assert sequences.upright_to_start(nominal_sensors(limits)) is None
    tilted = nominal_sensors(limits, angle_xy_rad=np.array([0.0, 0.25]))
    assert "tilted" in sequences.upright_to_start(tilted)
    lying = nominal_sensors(limits, accel_mps2=np.array([9.81, 0.0, 0.5]))
    assert "accelerometer" in sequences.upright_to_start(lying)
    falling = nominal_sensors(limits, accel_mps2=np.array([0.0, 0.0, 2.0]))
    assert "moving" in sequences.upright_to_start(falling)


def test_chest_button_hold():
    hold = sequences.ChestButtonHold()
    times = np.arange(0.0, 5.0, PERIOD)
    assert not any(hold.update(t < 2.99, t) for t in times)  # released just before 3 s
    hold = sequences.ChestButtonHold()
    fired = [t for t in times if hold.update(True, t)]
    assert fired[0] == pytest.approx(3.0, abs=PERIOD / 2)


# --- 4. SafeRobot on the emulated NAO --------------------------------------------------------


def _limp_at_reset(k, sensors):
    """Make the robot report stiffness 0 at the reset: the start ramps from 0.

    The robot reports stiffness 0 at the reset (a limp robot, as a NAO6 under LoLA is
    before its client stiffens it), so the start ramps from 0.
    """
    if k == 0:
        return dataclasses.replace(sensors, stiffness=np.zeros_like(sensors.stiffness))
    return sensors


def test_start_ramp_on_the_emulated_robot_keeps_it_standing(nao, motors, limits, q_stand):
    """A limp-reporting robot held upright: the ramp from 0 keeps it up.

    The emulated robot stands at stiffness 1 but reports 0 at the reset (a limp robot
    held upright): the ramp starts from 0. What happens: at low stiffness the legs give way
    (the knees fold by up to 0.36 rad, the torso drops 2.2 cm in the first 0.16 s), then the
    rising stiffness lifts the robot back; it never tilts by more than 5°, touches the
    ground only with its feet, and ends the ramp at the measured start posture.
    """
    spy = Spy(emulated(nao), mutate=_limp_at_reset)
    robot = safe_robot(nao, motors, spy)
    obs = robot.reset(q_stand, np.zeros(nao.nv))
    measured = spy.readings[0].sensors.joint_positions
    assert len(spy.sent) == 101 and obs.time_s == pytest.approx(1.01)
    stiffness = np.array([c.stiffness for c in spy.sent])
    np.testing.assert_array_equal(stiffness[0], 0.0)
    np.testing.assert_allclose(stiffness[-1], 1.0, atol=EXACT)
    assert np.all(np.diff(stiffness, axis=0) >= 0)
    for command in spy.sent:
        np.testing.assert_array_equal(command.positions, np.clip(measured, limits.lower,
                                                                 limits.upper))  # fmt: skip
    assert max(tilt_deg(r) for r in spy.readings) < STILL_TILT_DEG
    assert not any(r.non_foot_ground_contact for r in spy.readings)
    assert np.abs(obs.sensors.joint_positions - measured).max() < RAMP_HOLD_RAD
    assert [e.kind for e in robot.events] == ["start_ramp"]


def test_a_stiff_robot_is_never_softened_at_the_start(nao, motors, q_stand):
    """A robot that reports stiffness 1 is taken over at its stiffness.

    A robot that reports stiffness 1 (standing, stiff) is taken over at its stiffness:
    the ramp never drops below it, so the robot does not sag (tilt under 1°, the noise of
    a robot standing still).
    """
    spy = Spy(emulated(nao))
    robot = safe_robot(nao, motors, spy)
    robot.reset(q_stand, np.zeros(nao.nv))
    stiffness = np.array([c.stiffness for c in spy.sent])
    np.testing.assert_allclose(stiffness, 1.0, atol=EXACT)
    assert max(tilt_deg(r) for r in spy.readings) < 1.0


def test_a_slow_ramp_from_zero_lets_the_emulated_robot_fall(nao, motors, q_stand):
    """Why the ramp is short: over 2 s the robot falls.

    Why the ramp is short: over 2 s the emulated robot stays at low stiffness too long,
    its legs give way and it falls backwards; the layer sees the fall during the start and
    switches to fall protection (a 1 s ramp keeps it up, the test above).
    """
    spy = Spy(emulated(nao), mutate=_limp_at_reset)
    robot = safe_robot(nao, motors, spy, start_ramp_s=2.0)
    robot.reset(q_stand, np.zeros(nao.nv))
    assert robot.state == "fall_protection" and robot.fall_direction == "backward"
    assert len(spy.sent) < 201  # the ramp was cut at the fall
    for _ in range(30):  # the controller's command is ignored; the posture is step-limited
        robot.step(robot.last_command, PERIOD)
    np.testing.assert_allclose(
        spy.sent[-1].positions,
        sequences.posture(sequences.FALL_POSTURES["backward"], robot.limits),
        atol=EXACT,
    )
    robot.close()
    np.testing.assert_allclose(spy.sent[-1].stiffness, 0.0, atol=EXACT)


def test_no_start_unless_upright(nao, motors, q_stand):
    def tilt(k, sensors):
        return dataclasses.replace(sensors, angle_xy_rad=np.array([0.0, 0.3]))

    spy = Spy(emulated(nao), mutate=tilt)
    robot = safe_robot(nao, motors, spy)
    with pytest.raises(RobotFault) as fault:
        robot.reset(q_stand, np.zeros(nao.nv))
    assert fault.value.kind == "not_upright" and spy.sent == []


def run_until_stopped(robot, spy, steps):
    hold = robot.last_command
    for _ in range(steps):
        robot.step(hold, PERIOD)
    robot.close()
    return spy.readings[-1]


def test_stop_sequence_on_the_emulated_robot(nao, motors, limits, q_stand):
    """close(): the robot crouches and ramps to stop_stiffness, staying upright.

    close(): the robot crouches over 2 s and ramps to stop_stiffness (0) over 1 s,
    staying upright; every command was safe. (At stiffness 0 the emulated NAO then folds:
    its joints are nearly free and it has no seat to rest on; see the next test.)
    """
    spy = Spy(emulated(nao))
    robot = safe_robot(nao, motors, spy)
    robot.reset(q_stand, np.zeros(nao.nv))
    n_start = len(spy.sent)
    last = run_until_stopped(robot, spy, 20)
    stop = spy.sent[n_start + 20 :]
    assert len(stop) == 300
    crouch = sequences.posture(sequences.CROUCH, limits)
    crouched = spy.readings[n_start + 20 + 200]  # the end of the crouch phase
    assert np.abs(crouched.sensors.joint_positions - crouch).max() < CROUCH_REACHED_RAD
    np.testing.assert_allclose(stop[-1].stiffness, 0.0, atol=EXACT)
    np.testing.assert_allclose(stop[-2].positions, crouch, atol=EXACT)  # the last stiff one
    # at zero stiffness a joint is sent its measured position (sanitation rule 6)
    np.testing.assert_array_equal(stop[-1].positions, spy.readings[-2].sensors.joint_positions)
    assert max(tilt_deg(r) for r in spy.readings) < STILL_TILT_DEG
    assert not any(r.non_foot_ground_contact for r in spy.readings)
    assert robot.state == "stopped" and robot.safe_to_leave and spy.closed
    assert [e.kind for e in robot.events] == ["start_ramp", "stop_sequence"]
    assert_all_sent_safe(spy, limits)
    assert last.time_s == pytest.approx(1.01 + 0.2 + 3.0)


def test_stop_at_a_holding_stiffness_stays_crouched(nao, motors, limits, q_stand):
    """With ``stop_stiffness`` 0.2 the emulated robot holds the crouch.

    With ``stop_stiffness`` 0.2 the emulated robot holds the crouch: still upright 2 s
    after the sequence.
    """
    spy = Spy(emulated(nao))
    robot = safe_robot(nao, motors, spy, stop_stiffness=0.2)
    robot.reset(q_stand, np.zeros(nao.nv))
    run_until_stopped(robot, spy, 0)
    np.testing.assert_allclose(spy.sent[-1].stiffness, 0.2, atol=EXACT)
    inner = spy.inner
    for _ in range(200):
        obs = inner.step(spy.sent[-1], PERIOD)
        assert tilt_deg(obs) < STILL_TILT_DEG and not obs.non_foot_ground_contact


def test_fall_protection_after_a_real_push(nao, motors, limits, q_stand):
    """A push that topples the robot is detected and answered with the protective posture.

    A 30 N push on the torso for 0.1 s topples the standing robot (it holds its posture
    at stiffness 1 and nothing balances it). The layer detects the fall from the on-board
    angles and the gyro, and sends the protective posture at the teams' stiffness (head
    0.5, arms and legs 0.3 for 0.1 s), then 0.2 everywhere: not stiff, not limp. The
    controller's commands are ignored from then on; close() ramps down in place.
    """
    for force, direction in ((30.0, "forward"), (-30.0, "backward")):
        spy = Spy(emulated(nao))
        robot = safe_robot(nao, motors, spy)
        robot.reset(q_stand, np.zeros(nao.nv))
        hold = robot.last_command
        detected = None
        for k in range(150):
            pushes = [ExternalForce("torso", np.array([force, 0.0, 0.0]))] if k < 10 else []
            robot.step(hold, PERIOD, pushes)
            if robot.fell and detected is None:
                detected = k
        assert robot.fell and robot.fall_direction == direction
        assert robot.state == "fall_protection"
        # detected while still in the air: before the true tilt reached 45°
        # (readings: the reset, 101 of the ramp, then one per step; commands: 101, then ...)
        assert tilt_deg(spy.readings[102 + detected]) < 45.0
        assert tilt_deg(spy.readings[-1]) > 60.0  # it did fall
        protective = sequences.posture(sequences.FALL_POSTURES[direction], limits)
        late = spy.sent[-1]
        np.testing.assert_allclose(late.stiffness, 0.2, atol=EXACT)
        np.testing.assert_allclose(late.positions, protective, atol=EXACT)
        early = spy.sent[101 + detected + 1]  # the first command after the detection
        parts = [sequences.body_part(name) for name in limits.joint_names]
        expected = [{"head": 0.5, "arms": 0.3, "legs": 0.3}[p] for p in parts]
        np.testing.assert_allclose(early.stiffness, expected, atol=EXACT)
        assert [e.kind for e in robot.events].count("fall_protection") == 1
        robot.close()
        assert "ramp_down" in [e.kind for e in robot.events]
        np.testing.assert_allclose(spy.sent[-1].stiffness, 0.0, atol=EXACT)
        assert_all_sent_safe(spy, limits)


def test_chest_button_held_3_s_stops(nao, motors, limits, q_stand):
    press_from = 1.5  # s, robot time

    def press(k, sensors):
        return dataclasses.replace(sensors, chest_button=sensors.time_s >= press_from)

    spy = Spy(emulated(nao), mutate=press)
    robot = safe_robot(nao, motors, spy)
    robot.reset(q_stand, np.zeros(nao.nv))
    hold = robot.last_command
    with pytest.raises(StopRequested):
        for _ in range(1000):
            robot.step(hold, PERIOD)
    stopping = [e for e in robot.events if e.kind == "chest_button"][0]
    assert stopping.time_s == pytest.approx(press_from + 3.0, abs=PERIOD / 2)
    assert "stop_sequence" in [e.kind for e in robot.events]
    np.testing.assert_allclose(spy.sent[-1].stiffness, 0.0, atol=EXACT)
    assert robot.state == "stopped"
    robot.close()  # nothing more to do
    assert spy.closed


def test_keyboard_interrupt_runs_the_stop_sequence(nao, motors, limits, q_stand):
    spy = Spy(emulated(nao), interrupt_at=101 + 30)  # Ctrl-C in the 30th step's wait
    robot = safe_robot(nao, motors, spy)
    robot.reset(q_stand, np.zeros(nao.nv))
    hold = robot.last_command
    with pytest.raises(KeyboardInterrupt):
        for _ in range(100):
            robot.step(hold, PERIOD)
    assert [e.kind for e in robot.events] == ["start_ramp", "interrupted", "stop_sequence"]
    assert len(spy.sent) == 101 + 29 + 300
    np.testing.assert_allclose(spy.sent[-1].stiffness, 0.0, atol=EXACT)
    assert robot.safe_to_leave
    assert max(tilt_deg(r) for r in spy.readings) < STILL_TILT_DEG


def test_sensor_fault_stops_then_raises(nao, motors, limits, q_stand):
    def nan_gyro(k, sensors):
        if k == 101 + 10:
            return dataclasses.replace(sensors, gyro_rad_s=np.array([np.nan, 0.0, 0.0]))
        return sensors

    spy = Spy(emulated(nao), mutate=nan_gyro)
    robot = safe_robot(nao, motors, spy)
    robot.reset(q_stand, np.zeros(nao.nv))
    hold = robot.last_command
    with pytest.raises(RobotFault) as fault:
        for _ in range(50):
            robot.step(hold, PERIOD)
    assert fault.value.kind == "non_finite" and fault.value.exit_code == 4
    assert [e.kind for e in robot.events] == ["start_ramp", "fault", "stop_sequence"]
    np.testing.assert_allclose(spy.sent[-1].stiffness, 0.0, atol=EXACT)


def test_temperature_warning_recorded_once(nao, motors, q_stand):
    knee = nao.joint_index("LKneePitch")

    def hot(k, sensors):
        status = np.zeros(nao.na, dtype=int)
        status[knee] = 1 if k >= 5 else 0
        return dataclasses.replace(sensors, temperature_status=status)

    seen = []
    spy = Spy(emulated(nao), mutate=hot)
    robot = SafeRobot(spy, nao, motors, on_event=seen.append)
    robot.reset(q_stand, np.zeros(nao.nv))
    warnings = [e for e in robot.events if e.kind == "warning"]
    assert [e.message for e in warnings] == ["temperature LKneePitch hot"]
    assert warnings[0] in seen
    robot.close()


def test_non_finite_command_never_leaves(nao, motors, limits, q_stand):
    spy = Spy(emulated(nao))
    robot = safe_robot(nao, motors, spy)
    robot.reset(q_stand, np.zeros(nao.nv))
    good = robot.last_command
    robot.step(good, PERIOD)
    positions = good.positions.copy()
    positions[nao.joint_index("RAnklePitch")] = np.nan
    with pytest.raises(NonFiniteCommand):
        robot.step(PositionCommand(positions, good.stiffness), PERIOD)
    assert_all_sent_safe(spy, limits)
    kinds = [e.kind for e in robot.events]
    assert kinds == ["start_ramp", "non_finite_command", "stop_sequence"]
    # the command was not sent: the stop sequence starts from the last safe command held
    # (its first cosine step moves by (1 − cos(π/200))/2 = 6e-5 of the way)
    first = sequences.stop_sequence(good.positions, good.stiffness, limits, 2.0, 0.0, 1.0)[0]
    np.testing.assert_allclose(spy.sent[102].positions, first.positions, atol=EXACT)
    assert NonFiniteCommand("x").exit_code == 3


class _Torque(Backend):
    info = BackendInfo("torque", None, 0.001, True, True)

    def __init__(self):
        self.sent = []

    def reset(self, q, v):
        return "obs"

    def step(self, command, duration_s, external_forces=()):
        self.sent.append(command)
        return "obs"


def test_torque_backend_finite_check_and_stall_clamp(nao, motors):
    backend = _Torque()
    robot = SafeRobot(backend, nao, motors)
    robot.reset(np.zeros(nao.nq), np.zeros(nao.nv))
    robot.step(TorqueCommand(np.full(nao.na, 100.0)), 0.001)
    np.testing.assert_array_equal(backend.sent[-1].torques, motors.stall_torque_nm)
    with pytest.raises(NonFiniteCommand):
        robot.step(TorqueCommand(np.full(nao.na, np.nan)), 0.001)
    assert len(backend.sent) == 1


# --- 5. the supervisor, with real processes ------------------------------------------------
# The robot must outlive the controller, so it lives in a process of its own: a small
# test-only robot on a UNIX socket (JSON lines, one client at a time, the robot answering
# each command with its next reading), standing stiff when the test starts. At integration
# the same tests should run against `naowbc serve lola` (docs/nao-hardware.md §12).


ROOT = Path(__file__).resolve().parent.parent
#: How long a test waits for a process to do what it must (s): imports of pinocchio and
#: dartpy take ~2 s on the shared 2-core machine; 60 s leaves room for load.
PROCESS_TIMEOUT_S = 60.0


def _standing_positions() -> list[float]:
    from naowbc.model import load_model

    nao = load_model(URDF, REDUCED_LOCK)
    return [float(x) for x in standing_configuration(nao, "double")[7:]]


def serve_loopback(path: str, log: str) -> None:
    """The test robot: stiff, standing; a position command takes effect at once."""
    positions = np.array(_standing_positions())
    stiffness = np.ones(positions.size)
    rng = np.random.default_rng(0)
    server = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    server.bind(path)
    server.listen(1)
    out = open(log, "a", buffering=1)  # noqa: SIM115
    client = 0
    while True:
        conn, _ = server.accept()
        client += 1
        out.write(json.dumps({"event": "accept", "client": client, "t": time.time()}) + "\n")
        stream = conn.makefile("rw", buffering=1)
        k = 0
        while True:
            reading = {
                "time_s": k * PERIOD,
                "joint_positions": positions.tolist(),
                "stiffness": stiffness.tolist(),
                "gyro": rng.normal(0.0, 0.002, 3).tolist(),
                "accel": [0.0, 0.0, 9.81],
            }
            try:
                stream.write(json.dumps(reading) + "\n")
                line = stream.readline()
            except OSError:
                line = ""
            if not line:
                break
            command = json.loads(line)
            new_stiffness = np.array(command["stiffness"])
            stiff = new_stiffness > 0
            positions[stiff] = np.array(command["positions"])[stiff]
            stiffness = new_stiffness
            k += 1
            out.write(json.dumps({"event": "command", "client": client, "t": time.time(),
                                  "stiffness": stiffness.tolist(),
                                  "positions": positions.tolist()}) + "\n")  # fmt: skip
        conn.close()
        out.write(json.dumps({"event": "disconnect", "client": client, "t": time.time()}) + "\n")


class LoopbackRobot(Backend):
    """The client of :func:`serve_loopback`, through the contract.

    The client of :func:`serve_loopback`, through the contract (a real robot: no ground
    truth, a :class:`RobotReading` per cycle). ``log``: a file where each connection
    attempt is written (time and pid).
    """

    info = BackendInfo("position", PERIOD, None, True, False)

    def __init__(self, nao, path: str, log: str | None = None):
        self.path, self.log = path, log  # nao: the supervisor's factory convention
        self._stream = None
        self._socket = None

    def reset(self, q, v):
        if self.log:
            with open(self.log, "a") as out:
                out.write(json.dumps({"event": "connect", "pid": os.getpid(), "t": time.time()}))
                out.write("\n")
        self._socket = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        try:
            self._socket.connect(self.path)
        except OSError as exc:
            raise RobotFault("connection", f"cannot connect to {self.path}: {exc}") from exc
        self._stream = self._socket.makefile("rw", buffering=1)
        return self._read()

    def _read(self) -> RobotReading:
        line = self._stream.readline()
        if not line:
            raise RobotFault("connection", "the robot closed the connection")
        data = json.loads(line)
        n = len(data["joint_positions"])
        sensors = NaoSensors(
            time_s=data["time_s"],
            joint_positions=np.array(data["joint_positions"]),
            gyro_rad_s=np.array(data["gyro"]),
            accel_mps2=np.array(data["accel"]),
            fsr_kg={"left": np.full(4, 0.6), "right": np.full(4, 0.6)},
            angle_xy_rad=np.zeros(2),
            stiffness=np.array(data["stiffness"]),
            temperature_status=np.zeros(n, dtype=int),
        )
        return RobotReading(data["time_s"], sensors)

    def step(self, command, duration_s, external_forces=()):
        message = {"positions": list(map(float, command.positions)),
                   "stiffness": list(map(float, command.stiffness))}  # fmt: skip
        self._stream.write(json.dumps(message) + "\n")
        return self._read()

    def close(self):
        if self._socket is not None:
            self._socket.close()
            self._socket = None


def read_log(path: Path) -> list[dict]:
    if not path.exists():
        return []
    return [json.loads(line) for line in path.read_text().splitlines() if line.strip()]


def wait_for(condition, what: str, timeout_s: float = PROCESS_TIMEOUT_S):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        value = condition()
        if value:
            return value
        time.sleep(0.05)
    raise AssertionError(f"timed out waiting for {what}")


def pid_alive(pid: int) -> bool:
    """The process runs (a zombie does not: an orphan's new parent may not reap it)."""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except (OSError, IndexError):
        return True
    return state != "Z"


@pytest.fixture
def robot_server(tmp_path):
    """The test robot in its own process; yields (socket path, its log)."""
    path = str(tmp_path / "robot.sock")
    log = tmp_path / "robot.jsonl"
    code = f"from tests.test_safety import serve_loopback; serve_loopback({path!r}, {str(log)!r})"
    server = subprocess.Popen([sys.executable, "-c", code], cwd=ROOT)
    wait_for(lambda: os.path.exists(path), "the robot server")
    yield path, log
    for process in _CONTROLLERS:  # a test that failed may leave its controller running
        if process.poll() is None:
            process.kill()
            process.wait()
    _CONTROLLERS.clear()
    server.kill()
    server.wait()


_CONTROLLERS: list[subprocess.Popen] = []


CONTROLLER = """
import os, sys, time, json
import numpy as np
from naowbc.robot_description import PROFILES, joint_motors
from naowbc.model import load_model
from naowbc.safety.robot import SafeRobot
from naowbc.safety.supervisor import RobotSpec, Supervisor
from tests.conftest import REDUCED_LOCK, URDF
from tests.test_safety import LoopbackRobot

path, connects, mode = sys.argv[1], sys.argv[2], sys.argv[3]
nao = load_model(URDF, REDUCED_LOCK)
spec = RobotSpec(
    factory="tests.test_safety:LoopbackRobot", kwargs={"path": path, "log": connects},
    urdf=str(URDF), locked_joints=REDUCED_LOCK, profile="v5",
)
supervisor = Supervisor(spec).start()
robot = SafeRobot(LoopbackRobot(nao, path, connects), nao,
                  joint_motors(PROFILES["v5"], nao.joint_names))
robot.reset(np.zeros(nao.nq), np.zeros(nao.nv))
print(json.dumps({"supervisor": supervisor.pid}), flush=True)
hold = robot.last_command
if mode == "normal":
    for _ in range(20):
        robot.step(hold, 0.01)
    robot.close()
    supervisor.finish(robot.safe_to_leave)
    print("finished", flush=True)
elif mode == "gives_up":  # the pipe closed without done while the controller still lives
    supervisor.finish(False)
    print("closed", flush=True)
    for _ in range(150):  # 1.5 s more, stiff, holding the robot's one client slot
        robot.step(hold, 0.01)
        time.sleep(0.01)
    print(json.dumps({"exit": time.time()}), flush=True)
    os._exit(0)  # no stop sequence
else:  # "hang": step until killed
    while True:
        robot.step(hold, 0.01)
        time.sleep(0.005)
"""


def start_controller(path, connects, mode):
    process = subprocess.Popen(
        [sys.executable, "-c", CONTROLLER, path, str(connects), mode],
        cwd=ROOT, stdout=subprocess.PIPE, text=True,
    )  # fmt: skip
    _CONTROLLERS.append(process)
    supervisor_pid = json.loads(process.stdout.readline())["supervisor"]
    return process, supervisor_pid


def supervisor_commands(log):
    return [e for e in read_log(log) if e["event"] == "command" and e["client"] == 2]


def test_supervisor_stops_the_robot_after_the_controller_is_killed(robot_server, tmp_path):
    """SIGKILL the controller while it holds the robot stiff: the supervisor stops the robot.

    SIGKILL the controller while it holds the robot stiff: the supervisor (which had not
    connected while the controller lived) connects, crouches the robot and ramps it to
    stiffness 0, then exits. The robot, in its own process, outlived the controller.
    """
    path, log = robot_server
    connects = tmp_path / "connects.jsonl"
    controller, supervisor_pid = start_controller(path, connects, "hang")
    wait_for(lambda: len(read_log(log)) > 150, "the controller's commands")
    assert read_log(connects) and len(read_log(connects)) == 1  # the controller's only
    alive_until = time.time()  # the controller lived at least until here
    controller.send_signal(signal.SIGKILL)
    controller.wait()
    wait_for(lambda: not pid_alive(supervisor_pid), "the supervisor to finish")
    attempts = read_log(connects)
    assert len(attempts) == 2 and attempts[1]["t"] >= alive_until
    events = read_log(log)
    first_disconnect = next(e for e in events if e["event"] == "disconnect")
    second = next(e for e in events if e["event"] == "accept" and e["client"] == 2)
    assert second["t"] >= first_disconnect["t"]
    commands = supervisor_commands(log)
    assert len(commands) == 300  # 2 s crouch + 1 s ramp at 10 ms
    from naowbc.model import load_model

    nao = load_model(URDF, REDUCED_LOCK)
    motors = joint_motors(PROFILES["v5"], nao.joint_names)
    limits = config.joint_limits(nao, motors, PERIOD)
    crouch = sequences.posture(sequences.CROUCH, limits)
    np.testing.assert_allclose(commands[199]["positions"], crouch, atol=EXACT)
    np.testing.assert_allclose(commands[-1]["stiffness"], 0.0, atol=EXACT)
    np.testing.assert_allclose(commands[0]["stiffness"], 1.0, atol=EXACT)  # found stiff


def test_supervisor_exits_after_a_normal_end_without_connecting(robot_server, tmp_path):
    path, log = robot_server
    connects = tmp_path / "connects.jsonl"
    controller, supervisor_pid = start_controller(path, connects, "normal")
    assert controller.stdout.readline().strip() == "finished"
    assert controller.wait(PROCESS_TIMEOUT_S) == 0
    # finish() waited for it: the supervisor is gone when the controller is
    assert not pid_alive(supervisor_pid)
    assert len(read_log(connects)) == 1
    assert {e["client"] for e in read_log(log)} == {1}
    last = [e for e in read_log(log) if e["event"] == "command"][-1]
    np.testing.assert_allclose(last["stiffness"], 0.0, atol=EXACT)  # SafeRobot stopped it


def test_supervisor_never_connects_while_the_controller_lives(robot_server, tmp_path):
    """The pipe ends without done: the supervisor waits for the controller's exit.

    The pipe ends without done while the controller goes on for 1.5 s with the robot
    stiff: the supervisor waits for the controller's exit, then stops the robot.
    """
    path, log = robot_server
    connects = tmp_path / "connects.jsonl"
    controller, supervisor_pid = start_controller(path, connects, "gives_up")
    assert controller.stdout.readline().strip() == "closed"
    closed = time.time()
    exiting = json.loads(controller.stdout.readline())["exit"]  # just before its exit
    controller.wait(PROCESS_TIMEOUT_S)
    assert exiting - closed > 1.0
    wait_for(lambda: not pid_alive(supervisor_pid), "the supervisor to finish")
    attempts = read_log(connects)
    assert len(attempts) == 2 and attempts[1]["t"] >= exiting
    commands = supervisor_commands(log)
    assert len(commands) == 300
    np.testing.assert_allclose(commands[-1]["stiffness"], 0.0, atol=EXACT)


def test_watch_decisions_with_real_processes():
    """``watch``: done at once, or waits while the controller lives.

    ``watch``: ``done`` → done at once; the pipe ending without done → waits while the
    controller lives, "died" once it does not.
    """
    read, write = os.pipe()
    os.write(write, DONE)
    assert watch(read, lambda: True) == "done"
    os.close(read)
    os.close(write)

    # a real writer process that exits without saying done
    read, write = os.pipe()
    writer = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(0.5)"],
                              pass_fds=(write,))  # fmt: skip
    os.close(write)
    start = time.monotonic()
    assert watch(read, lambda: writer.poll() is None) == "died"
    assert time.monotonic() - start >= 0.4  # it waited for the process, not for the pipe
    os.close(read)

    # partial messages: "do" + "ne\n" is done
    read, write = os.pipe()
    child = subprocess.Popen(
        [sys.executable, "-c",
         f"import os, time; os.write({write}, b'do'); time.sleep(0.2); "
         f"os.write({write}, b'ne\\n')"],
        pass_fds=(write,),
    )  # fmt: skip
    os.close(write)
    assert watch(read, lambda: child.poll() is None) == "done"
    child.wait()
    os.close(read)


def test_robot_spec_round_trips_json():
    spec = RobotSpec("a.b:c", {"path": "/tmp/x"}, "m.urdf", ("LWristYaw",), {"LWristYaw": 0.1},
                     "v6", 0.2, 2.0, 1.0, (0.0, 1.0), None)  # fmt: skip
    assert RobotSpec.from_json(spec.to_json()) == spec


LOLA_CONTROLLER = """
import json, sys
from naowbc.backends.lola import LolaBackend
from naowbc.robot_description import PROFILES, joint_motors
from naowbc.model import load_model
from naowbc.safety import SafeRobot
from naowbc.safety.supervisor import RobotSpec, Supervisor
from tests.conftest import REDUCED_LOCK, URDF

sock = sys.argv[1]
nao = load_model(URDF, REDUCED_LOCK)
# the watchdog at 0.5 s, not 0.1: the served robot's cycles run late on a loaded test machine
spec = RobotSpec(factory="naowbc.backends.lola:LolaBackend",
                 kwargs={"socket_path": sock, "watchdog_s": 0.5},
                 urdf=str(URDF), locked_joints=REDUCED_LOCK, profile="v6")
supervisor = Supervisor(spec).start()
robot = SafeRobot(LolaBackend(nao, sock, watchdog_s=0.5), nao,
                  joint_motors(PROFILES["v6"], nao.joint_names))
robot.reset(None, None)
print(json.dumps({"supervisor": supervisor.pid}), flush=True)
hold = robot.last_command
while True:
    robot.step(hold, robot.info.control_period_s)
"""


def test_supervisor_against_naowbc_serve_lola(tmp_path):
    """Integration: a killed controller's robot served over LoLA is stopped by the supervisor.

    Integration: the emulated NAO6 served over LoLA (``naowbc serve lola``, its own
    process); a controller on it through SafeRobot is killed; the supervisor reconnects
    over LoLA and stops the robot: it reports stiffness 0 afterwards.
    """
    from naowbc.backends.lola import LolaBackend

    sock = str(tmp_path / "lola.sock")
    server = subprocess.Popen(
        [sys.executable, "-m", "naowbc.cli", "serve", "lola", "--socket", sock],
        cwd=ROOT, stdout=subprocess.DEVNULL,
    )  # fmt: skip
    controller = None
    try:
        wait_for(lambda: os.path.exists(sock), "naowbc serve lola")
        controller = subprocess.Popen([sys.executable, "-c", LOLA_CONTROLLER, sock], cwd=ROOT,
                                      stdout=subprocess.PIPE, text=True)  # fmt: skip
        supervisor_pid = json.loads(controller.stdout.readline())["supervisor"]
        time.sleep(0.5)  # the controller holds the robot stiff
        controller.send_signal(signal.SIGKILL)
        controller.wait()
        wait_for(lambda: not pid_alive(supervisor_pid), "the supervisor to finish")
        from naowbc.model import load_model

        nao = load_model(URDF, REDUCED_LOCK)
        backend = LolaBackend(nao, sock)
        reading = backend.reset(None, None)
        backend.close()
        np.testing.assert_allclose(reading.sensors.stiffness, 0.0, atol=1e-6)  # float32
    finally:
        if controller is not None and controller.poll() is None:
            controller.kill()
            controller.wait()
        server.kill()
        server.wait()
