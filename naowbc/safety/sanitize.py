"""Command sanitation: what may leave for a robot (docs/nao-hardware.md §12).

Pure functions of the command, the last command sent and the measured positions. The rules,
in order:

1. A command with any non-finite position or stiffness never leaves: the last safe command
   is held instead and the joints are named (the caller stops the run).
2. RHipYawPitch follows LHipYawPitch (one motor, docs/nao-hardware.md §2.3).
3. Stiffness is clamped to [0, 1].
4. Positions are clamped inside the model's joint limits (§2.2).
5. Each joint moves at most ``max_step`` from the last command sent (its motor's no-load
   speed × the cycle, :data:`naowbc.safety.config.STEP_SPEED_FRACTION`).
6. A joint at zero stiffness is sent its measured position (B-Human and HULKs do so), so
   that restoring its stiffness starts where the joint is; it exerts no torque, so its
   step is not limited.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from naowbc.backends.base import Command, PositionCommand, TorqueCommand, command_arrays
from naowbc.errors import NaowbcError
from naowbc.safety.config import JointLimits


@dataclass(frozen=True, eq=False)
class Sanitized:
    """A sanitized command and what was changed (joint names per rule)."""

    command: PositionCommand
    non_finite: tuple[str, ...] = ()
    clamped: tuple[str, ...] = ()
    step_limited: tuple[str, ...] = ()
    stiffness_clamped: tuple[str, ...] = ()
    limp: tuple[str, ...] = ()

    @property
    def changed(self) -> bool:
        """The command sent differs from the one asked for (other than rule 6)."""
        return bool(self.non_finite or self.clamped or self.step_limited or self.stiffness_clamped)


def _names(limits: JointLimits, mask: np.ndarray) -> tuple[str, ...]:
    return tuple(limits.joint_names[i] for i in np.flatnonzero(mask))


def _arrays(command: Command, n: int) -> tuple[np.ndarray, np.ndarray]:
    return command_arrays(command, n, "safety")


def couple_hip_yaw_pitch(values: np.ndarray, limits: JointLimits) -> np.ndarray:
    """``values`` with RHipYawPitch's entry set to LHipYawPitch's (a copy)."""
    values = np.array(values, dtype=float)
    if limits.hip_yaw_pitch is not None:
        left, right = limits.hip_yaw_pitch
        values[right] = values[left]
    return values


def hold(previous: PositionCommand, measured: np.ndarray, limits: JointLimits) -> PositionCommand:
    """The last safe command again, its limp joints at their measured positions."""
    positions, stiffness = _arrays(previous, len(limits.joint_names))
    measured = np.asarray(measured, dtype=float)
    limp = (stiffness <= 0.0) & np.isfinite(measured)
    positions[limp] = np.clip(measured, limits.lower, limits.upper)[limp]
    return PositionCommand(couple_hip_yaw_pitch(positions, limits), stiffness)


def sanitize(
    command: Command,
    previous: PositionCommand,
    measured: np.ndarray,
    limits: JointLimits,
) -> Sanitized:
    """Apply the module's rules to ``command``.

    Apply the module's rules to ``command`` given the last command sent ``previous``
    (itself sanitized) and the measured joint positions ``measured`` (na,).
    """
    n = len(limits.joint_names)
    positions, stiffness = _arrays(command, n)
    prev_positions, _ = _arrays(previous, n)
    measured = np.asarray(measured, dtype=float)
    bad = ~(np.isfinite(positions) & np.isfinite(stiffness))
    if bad.any():
        return Sanitized(hold(previous, measured, limits), non_finite=_names(limits, bad))

    positions = couple_hip_yaw_pitch(positions, limits)
    stiffness = couple_hip_yaw_pitch(stiffness, limits)
    clipped_stiffness = np.clip(stiffness, 0.0, 1.0)
    stiffness_clamped = clipped_stiffness != stiffness
    inside = np.clip(positions, limits.lower, limits.upper)
    clamped = inside != positions
    start = np.clip(prev_positions, limits.lower, limits.upper)
    stepped = np.clip(inside, start - limits.max_step, start + limits.max_step)
    step_limited = stepped != inside
    limp = clipped_stiffness <= 0.0
    fallback = np.where(np.isfinite(measured), measured, start)
    stepped = np.where(limp, np.clip(fallback, limits.lower, limits.upper), stepped)
    stepped = couple_hip_yaw_pitch(stepped, limits)
    return Sanitized(
        PositionCommand(stepped, clipped_stiffness),
        clamped=_names(limits, clamped),
        step_limited=_names(limits, step_limited & ~limp),
        stiffness_clamped=_names(limits, stiffness_clamped),
        limp=_names(limits, limp),
    )


def sanitize_torque(
    command: Command, previous: TorqueCommand, stall_torque_nm: np.ndarray
) -> tuple[TorqueCommand, tuple[int, ...]]:
    """A torque command, sanitized: non-finite values held, the rest clamped.

    A torque command: non-finite → the previous one held (the indices of the bad joints
    are returned, the caller stops the run); otherwise clamped to ± the stall torques.
    """
    if not isinstance(command, TorqueCommand):
        raise NaowbcError(f"safety: expected a TorqueCommand, got {type(command).__name__}")
    torques = np.array(command.torques, dtype=float)
    stall = np.asarray(stall_torque_nm, dtype=float)
    if torques.shape != stall.shape:
        raise NaowbcError(f"safety: torques of shape {stall.shape} expected, got {torques.shape}")
    bad = ~np.isfinite(torques)
    if bad.any():
        return previous, tuple(int(i) for i in np.flatnonzero(bad))
    return TorqueCommand(np.clip(torques, -stall, stall)), ()
