"""NAO's joint actuators: a brushed DC motor behind a gearbox, seen from the joint.

A DC motor driven through a saturating voltage gives at speed ω at most the torque on the
line through its stall torque τ_s (ω = 0) and its no-load speed ω_0 (τ = 0), and at least
the line's mirror image:

    upper(ω) = τ_s − b ω,  lower(ω) = −τ_s − b ω,  b = τ_s / ω_0,

a band of constant width ``2 τ_s`` (the voltage's range) that slides with the speed;
``b`` is the motor's back-EMF damping seen from the joint. No current limit is modelled:
how NAO's motor boards bound their output is not published (docs/nao-hardware.md §5.1
and §10 item 3, [U]). So a motor driven against its motion gives more than its stall
torque (the back-EMF adds to the supply), and a joint driven past its no-load speed from
outside is braked ever harder, as a DC motor is. The gearbox adds Coulomb friction
``τ_c`` and viscous friction ``d`` against the motion; they act on the joint beside the
motor torque and are not part of the envelope. ``ω_0 = ∞`` is an ideal torque source
limited at its stall torque (the paper's Sec. VI assumption).

The numbers per robot version and their sources are in
:mod:`naowbc.robot_description` (docs/nao-hardware.md §4).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

__all__ = ["JointMotors"]


@dataclass(frozen=True, eq=False)
class JointMotors:
    """Per joint, the joint-side motor and gearbox.

    Per joint, in a model's ``joint_names`` order, the joint-side motor and gearbox:
    ``no_load_speed_rad_s`` ω_0 (inf: no speed limit), ``stall_torque_nm`` τ_s,
    ``coulomb_friction_nm`` τ_c and ``viscous_friction_nms`` d.
    """

    no_load_speed_rad_s: np.ndarray
    stall_torque_nm: np.ndarray
    coulomb_friction_nm: np.ndarray
    viscous_friction_nms: np.ndarray

    @cached_property  # read at every physics step; the arrays are never changed
    def back_emf_damping_nms(self) -> np.ndarray:
        """``b = τ_s / ω_0`` (0 for an ideal source), N·m·s/rad."""
        return self.stall_torque_nm / self.no_load_speed_rad_s

    def torque_bounds(self, velocity_rad_s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``(lower(ω), upper(ω))``, the motor torques reachable at joint speeds ω."""
        stall, slope = self.stall_torque_nm, self.back_emf_damping_nms * velocity_rad_s
        return -stall - slope, stall - slope

    def clip(self, torque_nm: np.ndarray, velocity_rad_s: np.ndarray) -> np.ndarray:
        """The torque nearest to ``torque_nm`` inside the envelope at ``velocity_rad_s``."""
        lower, upper = self.torque_bounds(velocity_rad_s)
        return np.minimum(np.maximum(torque_nm, lower), upper)

    def torque_bounds_over_step(
        self, start_rad_s: np.ndarray, end_rad_s: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """``(lower, upper)``: the torques reachable at some speed of a step.

        The torques the motors can give at some speed between ``start_rad_s`` and
        ``end_rad_s``: the union of the envelopes at the two speeds (each bound is monotonic
        in the speed).
        """
        lower_start, upper_start = self.torque_bounds(start_rad_s)
        lower_end, upper_end = self.torque_bounds(end_rad_s)
        return np.minimum(lower_start, lower_end), np.maximum(upper_start, upper_end)

    def envelope_excess_nm(
        self, torque_nm: np.ndarray, start_rad_s: np.ndarray, end_rad_s: np.ndarray
    ) -> np.ndarray:
        """How far (N·m) the worst joint's torque lies outside the envelope over a step.

        How far (N·m) the worst joint's torque, held over a time step in which the joint
        speeds went from ``start_rad_s`` to ``end_rad_s``, lies outside the envelope at
        every speed of the step (0 if it is inside at some speed: a discrete torque stands
        for the motor's over the step, evaluated at one of its speeds). Joints along the
        last axis: ``(n, na)`` arrays of n steps give the n steps' values, ``(na,)`` a
        0-d array.
        """
        lower, upper = self.torque_bounds_over_step(start_rad_s, end_rad_s)
        excess = np.maximum(torque_nm - upper, lower - torque_nm)
        return np.asarray(np.max(excess, axis=-1, initial=0.0))

    def speed_ratio(self, velocity_rad_s: np.ndarray) -> np.ndarray:
        """The largest ``|ω| / ω_0`` over the joints (0 for ideal sources).

        The largest ``|ω| / ω_0`` over the joints, the last axis (0 for ideal sources):
        per step for ``(n, na)`` speeds, a 0-d array for ``(na,)``.
        """
        ratio = np.abs(velocity_rad_s) / self.no_load_speed_rad_s
        return np.asarray(np.max(ratio, axis=-1, initial=0.0))

    def rotor_inertia_kgm2(self, time_constant_s: float) -> np.ndarray:
        """The rotor inertia seen at each joint, ``J_a = τ_m τ_s / ω_0``, kg·m².

        A DC motor's mechanical time constant ``τ_m = J_r ω_m0 / τ_m0`` (rotor inertia
        ``J_r`` against the motor-side back-EMF slope) is the same seen through a gearbox of
        ratio N: ``N² J_r = τ_m (N τ_m0) / (ω_m0 / N) = τ_m τ_s / ω_0`` at the joint. 0 for an
        ideal source (ω_0 = ∞).
        """
        return time_constant_s * self.stall_torque_nm / self.no_load_speed_rad_s

    def ideal(self) -> JointMotors:
        """The same stall torques as ideal sources: no speed limit, no friction."""
        zeros = np.zeros_like(self.stall_torque_nm)
        return JointMotors(np.full_like(zeros, np.inf), self.stall_torque_nm, zeros, zeros)
