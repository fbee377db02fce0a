"""``naowbc run SCENARIO --check``: read a robot's sensors, drive nothing.

``naowbc run SCENARIO --check`` (docs/design.md §1): connect to the scenario's robot, read
one second of sensors, report its state; drive nothing.

Only holds at zero stiffness are sent: each cycle a :class:`PositionCommand` of the joints'
measured positions with stiffness 0 (the first thing SPL teams send a robot, docs/design.md
§6), so the servos stay limp. Works on every position-controlled backend (``emulated``,
and the real robots' adapters); a torque-controlled simulation has nothing to check.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import cast

import numpy as np

from naowbc.backends.base import NaoSensors, PositionCommand, RobotReading
from naowbc.backends.registry import make_backend
from naowbc.control.stance import standing_configuration
from naowbc.errors import NaowbcError
from naowbc.experiment.runner import build_model
from naowbc.scenario import Scenario

__all__ = ["CHECK_DURATION_S", "CheckReport", "check_robot"]

CHECK_DURATION_S = 1.0


@dataclass(frozen=True, eq=False)
class CheckReport:
    """What ``--check`` read.

    What ``--check`` read: the last reading, the cycles read, the joint names, the
    range each joint's angle moved over the second, and every warning seen.
    """

    backend: str
    joint_names: tuple[str, ...]
    cycles: int
    period_s: float
    sensors: NaoSensors
    joint_span_rad: np.ndarray
    warnings: tuple[str, ...]

    def summary(self) -> dict[str, object]:
        """The state as one flat mapping (for ``--json``)."""
        s = self.sensors
        out: dict[str, object] = {
            "backend": self.backend,
            "cycles": self.cycles,
            "time_s": float(s.time_s),
            "battery_charge": float(s.battery_charge),
            "chest_button": bool(s.chest_button),
            "warnings": list(self.warnings),
        }
        for axis, g, a in zip("xyz", s.gyro_rad_s, s.accel_mps2, strict=True):
            out[f"gyro_{axis}"] = float(g)
            out[f"accel_{axis}"] = float(a)
        out["angle_x"], out["angle_y"] = (float(v) for v in s.angle_xy_rad)
        for side, cells in s.fsr_kg.items():
            for i, kg in enumerate(cells):
                out[f"fsr_{side}_{i}"] = float(kg)
        for i, name in enumerate(self.joint_names):
            out[f"q_{name}"] = float(s.joint_positions[i])
            if s.temperature_c is not None:
                out[f"temperature_{name}"] = float(s.temperature_c[i])
        return out


def check_robot(scenario: Scenario, duration_s: float = CHECK_DURATION_S) -> CheckReport:
    """Read ``duration_s`` of ``scenario``'s robot's sensors while holding it at zero stiffness.

    Connect to ``scenario``'s backend, read ``duration_s`` of sensors while sending
    zero-stiffness holds, and return what was read. Raises :class:`NaowbcError` for a
    torque-controlled backend and lets a :class:`~naowbc.errors.RobotFault` through.
    """
    nao = build_model(scenario)
    q0 = standing_configuration(nao, scenario.initial.support, scenario.initial.posture)
    with make_backend(scenario, nao) as backend:
        info = backend.info
        if info.actuation != "position":
            raise NaowbcError(
                f"--check reads a position-controlled robot (emulated, lola, naoqi); backend "
                f"{scenario.backend.type!r} is torque controlled"
            )
        period = info.control_period_s or scenario.controller.dt
        # a position-controlled backend reports readings
        reading = cast(RobotReading, backend.reset(q0, np.zeros(nao.nv)))
        sensors = reading.sensors
        low = high = np.asarray(sensors.joint_positions, dtype=float)
        warnings: list[str] = list(getattr(reading, "warnings", ()))
        cycles = max(1, math.ceil(duration_s / period - 1e-9))
        zero = np.zeros(nao.na)
        for _ in range(cycles):
            hold = PositionCommand(np.array(sensors.joint_positions, dtype=float), zero.copy())
            reading = cast(RobotReading, backend.step(hold, period))
            sensors = reading.sensors
            low = np.minimum(low, sensors.joint_positions)
            high = np.maximum(high, sensors.joint_positions)
            for warning in getattr(reading, "warnings", ()):
                if warning not in warnings:
                    warnings.append(warning)
    return CheckReport(
        backend=scenario.backend.type,
        joint_names=tuple(nao.joint_names),
        cycles=cycles,
        period_s=float(period),
        sensors=sensors,
        joint_span_rad=high - low,
        warnings=tuple(warnings),
    )
