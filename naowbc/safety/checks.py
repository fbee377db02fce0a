"""Sensor-value checks: what makes a reading a fault, what makes it a warning.

Sensor-value checks (docs/nao-hardware.md §12): what makes a reading a fault, what
makes it a warning. The transport's faults (malformed, missing key, watchdog, connection)
are the backends'; these are the values'.

:func:`inspect` is pure: a reading's faults and warnings. :class:`FrozenDetector` keeps the
one piece of state a check needs: how long every value has been unchanged.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from naowbc.backends.base import FOOT_SIDES, NaoSensors
from naowbc.errors import RobotFault
from naowbc.safety.config import (
    ACCEL_RANGE_MPS2,
    BATTERY_LOW_FRACTION,
    FROZEN_TIMEOUT_S,
    FSR_MAX_KG,
    FSR_NEGATIVE_TOLERANCE_KG,
    GYRO_RANGE_RAD_S,
    IMU_RANGE_MARGIN,
    JOINT_RANGE_MARGIN_RAD,
    STIFFNESS_TOLERANCE,
    TEMPERATURE_FAULT_STATUS,
    TEMPERATURE_WARNING_STATUS,
    JointLimits,
)


@dataclass(frozen=True)
class Findings:
    """A reading's faults (the first one ends the run) and warnings (recorded)."""

    faults: tuple[RobotFault, ...] = ()
    warnings: tuple[str, ...] = ()


def _fmt(names: Sequence[str], values: np.ndarray) -> str:
    return ", ".join(f"{n} = {float(v):.4g}" for n, v in zip(names, values, strict=True))


def _vector(value: ArrayLike, shape: tuple[int, ...]) -> np.ndarray:
    array = np.asarray(value, dtype=float)
    if array.shape != shape:
        raise RobotFault("malformed", f"a sensor array of shape {array.shape}, {shape} expected")
    return array


def inspect(sensors: NaoSensors, limits: JointLimits, has_yaw_gyro: bool = True) -> Findings:
    """Faults: the values outside what a working robot can report.

    Faults: non-finite values (the gyro's z may be NaN without a yaw gyro, the battery
    when not reported); joints beyond their limits by more than
    :data:`JOINT_RANGE_MARGIN_RAD`; gyro or accelerometer beyond :data:`IMU_RANGE_MARGIN`
    × the IMU's range; an FSR cell below −:data:`FSR_NEGATIVE_TOLERANCE_KG` or above
    :data:`FSR_MAX_KG`; stiffness or battery charge outside [0, 1]; a temperature status
    of :data:`TEMPERATURE_FAULT_STATUS` or more. Warnings: a temperature status of
    :data:`TEMPERATURE_WARNING_STATUS`, a battery below :data:`BATTERY_LOW_FRACTION`.
    AngleX/AngleY are checked for finiteness only (angles: the emulator's filter does not
    wrap them to ±π after a fall).
    """
    names = limits.joint_names
    n = len(names)
    joints = _vector(sensors.joint_positions, (n,))
    stiffness = _vector(sensors.stiffness, (n,))
    gyro = _vector(sensors.gyro_rad_s, (3,))
    accel = _vector(sensors.accel_mps2, (3,))
    angles = _vector(sensors.angle_xy_rad, (2,))
    fsr = {side: _vector(sensors.fsr_kg[side], (4,)) for side in FOOT_SIDES}
    faults: list[RobotFault] = []
    warnings: list[str] = []

    gyro_checked = gyro if has_yaw_gyro else gyro[:2]
    arrays = {
        "joint position": (names, joints),
        "stiffness": (names, stiffness),
        "gyro": (("x", "y", "z")[: gyro_checked.size], gyro_checked),
        "accelerometer": (("x", "y", "z"), accel),
        "angle": (("AngleX", "AngleY"), angles),
        **{f"{side} FSR": (("FL", "FR", "RL", "RR"), fsr[side]) for side in FOOT_SIDES},
    }
    if sensors.temperature_c is not None:
        arrays["temperature"] = (names, _vector(sensors.temperature_c, (n,)))
    for what, (labels, values) in arrays.items():
        bad = ~np.isfinite(values)
        if bad.any():
            faults.append(
                RobotFault(
                    "non_finite",
                    f"{what}: {_fmt([labels[i] for i in np.flatnonzero(bad)], values[bad])}",
                )
            )
    if faults:
        return Findings(tuple(faults), ())

    def out_of_range(
        what: str,
        labels: tuple[str, ...],
        values: np.ndarray,
        low: float | np.ndarray,
        high: float | np.ndarray,
        allowed: str,
    ) -> None:
        bad = (values < low) | (values > high)
        if bad.any():
            picked = [labels[i] for i in np.flatnonzero(bad)]
            faults.append(
                RobotFault("out_of_range", f"{what} {_fmt(picked, values[bad])}: {allowed}")
            )

    margin = JOINT_RANGE_MARGIN_RAD
    out_of_range(
        "joint position",
        names,
        joints,
        limits.lower - margin,
        limits.upper + margin,
        f"within the joint limits ± {margin} rad",
    )
    out_of_range(
        "stiffness", names, stiffness, -STIFFNESS_TOLERANCE, 1.0 + STIFFNESS_TOLERANCE, "in [0, 1]"
    )
    gyro_max = IMU_RANGE_MARGIN * GYRO_RANGE_RAD_S
    out_of_range(
        "gyro",
        ("x", "y", "z"),
        gyro_checked,
        -gyro_max,
        gyro_max,
        f"within ± {gyro_max:.3g} rad/s ({IMU_RANGE_MARGIN} × the gyro's range)",
    )
    accel_max = IMU_RANGE_MARGIN * ACCEL_RANGE_MPS2
    out_of_range(
        "accelerometer",
        ("x", "y", "z"),
        accel,
        -accel_max,
        accel_max,
        f"within ± {accel_max:.3g} m/s² ({IMU_RANGE_MARGIN} × the accelerometer's range)",
    )
    for side in FOOT_SIDES:
        out_of_range(
            f"{side} FSR",
            ("FL", "FR", "RL", "RR"),
            fsr[side],
            -FSR_NEGATIVE_TOLERANCE_KG,
            FSR_MAX_KG,
            f"in [0, {FSR_MAX_KG}] kg",
        )
    battery = float(sensors.battery_charge)
    if math.isfinite(battery):
        if not -STIFFNESS_TOLERANCE <= battery <= 1.0 + STIFFNESS_TOLERANCE:
            faults.append(
                RobotFault("out_of_range", f"battery charge {battery:.4g}: a fraction in [0, 1]")
            )
        elif battery < BATTERY_LOW_FRACTION:
            warnings.append(f"battery {100 * battery:.0f} %")
    elif not math.isnan(battery):
        faults.append(RobotFault("non_finite", f"battery charge {battery!r}"))

    if sensors.temperature_status is not None:
        status = np.asarray(sensors.temperature_status)
        if status.shape != (n,):
            raise RobotFault(
                "malformed", f"temperature status of shape {status.shape}, ({n},) expected"
            )
        hot = np.flatnonzero(status >= TEMPERATURE_FAULT_STATUS)
        if hot.size:
            faults.append(
                RobotFault(
                    "temperature",
                    ", ".join(f"{names[i]} status {int(status[i])}" for i in hot)
                    + f" (>= {TEMPERATURE_FAULT_STATUS}: the firmware has cut its stiffness)",
                )
            )
        warm = np.flatnonzero(status == TEMPERATURE_WARNING_STATUS)
        warnings.extend(f"temperature {names[i]} hot" for i in warm)
    return Findings(tuple(faults), tuple(warnings))


def sensor_values(sensors: NaoSensors) -> np.ndarray:
    """Every sensor value of a reading (not its time) as one vector, for the frozen check."""
    parts = [
        sensors.joint_positions,
        sensors.gyro_rad_s,
        sensors.accel_mps2,
        sensors.angle_xy_rad,
        sensors.stiffness,
        *(sensors.fsr_kg[side] for side in FOOT_SIDES),
    ]  # fmt: skip
    return np.concatenate([np.ravel(np.asarray(p, dtype=float)) for p in parts])


class FrozenDetector:
    """Raises ``RobotFault("frozen")`` once every sensor value has stayed unchanged.

    Raises ``RobotFault("frozen")`` once every sensor value has stayed unchanged (NaN
    equal to NaN) for :data:`FROZEN_TIMEOUT_S`, i.e. over ``ceil(timeout / period)``
    consecutive cycles after the first of them.
    """

    def __init__(self, period_s: float, timeout_s: float = FROZEN_TIMEOUT_S) -> None:
        self.cycles = max(1, math.ceil(timeout_s / period_s - 1e-9))
        self.timeout_s = timeout_s
        self._last: np.ndarray | None = None
        self._repeats = 0

    def reset(self) -> None:
        """Forget the values seen so far."""
        self._last, self._repeats = None, 0

    def update(self, sensors: NaoSensors) -> None:
        """Take one cycle's ``sensors``; raises ``RobotFault("frozen")`` as described above."""
        values = sensor_values(sensors)
        same = (
            self._last is not None
            and values.shape == self._last.shape
            and np.array_equal(values, self._last, equal_nan=True)
        )
        self._repeats = self._repeats + 1 if same else 0
        self._last = values
        if self._repeats >= self.cycles:
            raise RobotFault(
                "frozen",
                f"every sensor value unchanged for {self._repeats} cycles "
                f"(>= {self.timeout_s} s): the robot's sensors are not updating",
            )
