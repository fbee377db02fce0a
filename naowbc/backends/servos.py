"""The emulated NAO's joint servos, as pure functions of their parameters.

The emulated NAO's joint servos, as pure functions of their parameters
(docs/nao-hardware.md §5): each joint's PT2 reference (B-Human's measured fits), its
stiffness-limited motor, and the position loop's gains of the torque law; the step-response
figures the tests compare with the fits. The physics that uses them is
:mod:`naowbc.backends.emulated`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.linalg import expm

from naowbc.actuators import JointMotors
from naowbc.errors import ModelError, NaowbcError
from naowbc.robot_description import NaoProfile, PT2Target, joint_motors


@dataclass(frozen=True, eq=False)
class JointServos:
    """Per-joint servo parameters in ``nao.joint_names`` order.

    Per-joint servo parameters in ``nao.joint_names`` order: the PT2 targets ``T`` s,
    ``D``, ``K``, ``V`` rad/s and the joints' motors and gearboxes ``motors``.
    """

    T: np.ndarray
    D: np.ndarray
    K: np.ndarray
    V: np.ndarray
    motors: JointMotors

    @property
    def stall(self) -> np.ndarray:
        """Stall torques, N·m: the torque limit at stiffness 1."""
        return self.motors.stall_torque_nm


def joint_servos(profile: NaoProfile, joint_names: Sequence[str]) -> JointServos:
    """The servo parameters of ``joint_names`` under ``profile``, in that order."""
    missing = [name for name in joint_names if name not in profile.pt2]
    if missing:
        raise ModelError(
            f"NAO profile {profile.name!r} has no PT2 fit for {', '.join(missing)}; it has "
            + ", ".join(profile.pt2)
        )
    fits = [profile.pt2[name] for name in joint_names]
    T, D, K, V = (np.array([getattr(fit, key) for fit in fits]) for key in "TDKV")
    return JointServos(T, D, K, V, joint_motors(profile, joint_names))


@dataclass(frozen=True, eq=False)
class PositionLoopGains:
    """``servo_law: pd``, per plant joint: the position loop's gains and inertia.

    ``servo_law: pd``, per plant joint: the position loop's stiffness ``K`` N·m/rad,
    damping ``B`` N·m·s/rad, and the unloaded inertia ``J`` kg·m² its gains and its
    acceleration feedforward are set for.
    """

    stiffness: np.ndarray
    damping: np.ndarray
    inertia: np.ndarray


def position_loop_gains(
    profile: NaoProfile, servos: JointServos, inertia: np.ndarray
) -> PositionLoopGains:
    """The position loop's stiffness ``K`` and damping ``B``.

    ``K = τ_s / servo_saturation_error_rad`` (the error that asks for the stall torque)
    and ``B = 2 ζ √(K J)`` (``ζ = servo_damping_ratio`` on the unloaded inertia ``J``).
    """
    inertia = np.asarray(inertia, dtype=float)
    stiffness = servos.stall / profile.servo_saturation_error_rad
    damping = 2.0 * profile.servo_damping_ratio * np.sqrt(stiffness * inertia)
    return PositionLoopGains(stiffness, damping, inertia)


def pt2_transition(T: np.ndarray, D: np.ndarray, dt: float) -> np.ndarray:
    """(2, 2, n): the exact one-step map of the PT2 per joint.

    (2, 2, n): the exact one-step map of ``[y − K u, ẏ]`` for ``T² ÿ + 2 D T ẏ + y = K u``
    with ``u`` held over ``dt``, per joint (``expm`` of the 2x2 system matrix).
    """
    T, D = np.atleast_1d(np.asarray(T, dtype=float)), np.atleast_1d(np.asarray(D, dtype=float))
    maps = [
        expm(np.array([[0.0, 1.0], [-1.0 / t**2, -2.0 * d / t]]) * dt)
        for t, d in zip(T, D, strict=True)
    ]
    return np.stack(maps, axis=-1)


def pt2_step_response(target: PT2Target, t: float | np.ndarray) -> np.ndarray:
    """Unit-step response of ``T² ÿ + 2 D T ẏ + y = K u`` from rest (no velocity cap)."""
    t = np.asarray(t, dtype=float)
    T, D, K = target.T, target.D, target.K
    if D < 1.0:
        wd = math.sqrt(1.0 - D * D) / T
        shape = np.cos(wd * t) + D / math.sqrt(1.0 - D * D) * np.sin(wd * t)
        return K * (1.0 - np.exp(-D * t / T) * shape)
    if D == 1.0:
        return K * (1.0 - np.exp(-t / T) * (1.0 + t / T))
    root = math.sqrt(D * D - 1.0)
    p1, p2 = (D - root) / T, (D + root) / T  # both poles, -p
    return K * (1.0 - (p2 * np.exp(-p1 * t) - p1 * np.exp(-p2 * t)) / (p2 - p1))


def pt2_step_metrics(target: PT2Target) -> tuple[float, float]:
    """``(t63, overshoot)`` of the PT2 unit step.

    ``(t63, overshoot)`` of the PT2 unit step: the first time the response reaches
    1 − 1/e (63.2 %) of its final value ``K``, and the peak's excess over ``K`` as a
    fraction (``exp(−π D / √(1 − D²))`` for ``D < 1``, else 0).
    """
    level = 1.0 - math.exp(-1.0)
    lo, hi = 0.0, target.T
    while pt2_step_response(target, hi) / target.K < level:
        lo, hi = hi, 2.0 * hi
    for _ in range(60):  # bisection; the response rises monotonically before its peak
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if pt2_step_response(target, mid) / target.K < level else (lo, mid)
    overshoot = 0.0
    if target.D < 1.0:
        overshoot = math.exp(-math.pi * target.D / math.sqrt(1.0 - target.D**2))
    return 0.5 * (lo + hi), overshoot


def step_response_metrics(
    t: np.ndarray, y: np.ndarray, start: float, final: float
) -> tuple[float, float]:
    """``(t63, overshoot)`` of a sampled step response from ``start`` to ``final``.

    ``(t63, overshoot)`` of a sampled step response from ``start`` to ``final``: the
    first time (linear interpolation between samples) ``y`` covers 63.2 % of the step, and
    the largest excess beyond ``final`` as a fraction of the step (0 if none).
    """
    t = np.asarray(t, dtype=float)
    s = (np.asarray(y, dtype=float) - start) / (final - start)
    level = 1.0 - math.exp(-1.0)
    above = np.flatnonzero(s >= level)
    if above.size == 0:
        raise NaowbcError(f"the response never reaches 63 % of the step (max {s.max():.3f})")
    k = int(above[0])
    t63 = t[0] if k == 0 else t[k - 1] + (level - s[k - 1]) / (s[k] - s[k - 1]) * (t[k] - t[k - 1])
    return float(t63), float(max(0.0, s.max() - 1.0))
