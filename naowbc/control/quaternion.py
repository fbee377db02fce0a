"""Hamilton unit quaternions ``[w, x, y, z]`` as in the paper (Sec. V, eq. 29-30).

Conventions (docs/design.md §4):

- A quaternion is a numpy array ``[w, x, y, z]`` (scalar first), the product ``⊗`` is
  Hamilton's (``i j = k``), and a unit quaternion ``q`` rotates vectors actively:
  ``R[q] v = q ⊗ [0, v] ⊗ q*`` (paper: ``q ⊗ Q[v] ⊗ q* = Q[R[q] v]``).
- ``q_ab`` maps coordinates in frame b to frame a ("a ← b"), so ``q_ac = q_ab ⊗ q_bc``
  and ``R[p ⊗ q] = R[p] R[q]``.
- Intrinsic vs extrinsic (paper Fig. 2): ``q ⊗ exp(ω Δt)`` rotates about the *body*
  (local, moving) axes, which is how a body-frame gyro rate is integrated;
  ``exp(δφ) ⊗ q`` rotates about the *world* (fixed) axes, which is how a world-frame
  correction is applied.
- ``exp``/``log`` map rotation vectors (axis × angle, rad) to quaternions and back;
  ``log`` returns the shortest rotation (angle in [0, π]).
- Pinocchio stores quaternions as ``[x, y, z, w]``: use :func:`from_xyzw` and
  :func:`to_xyzw` at that boundary only.

All functions take and return single quaternions of shape ``(4,)`` (vectors ``(3,)``,
matrices ``(3, 3)``); none modifies its arguments.
"""

from __future__ import annotations

import math

import numpy as np

# Below this angle (rad) exp/log/left_jacobian switch to their Taylor series: the next
# neglected term is O(θ⁴) ≈ 1e-16 relative, i.e. at machine precision.
_SMALL_ANGLE = 1e-4

IDENTITY = np.array([1.0, 0.0, 0.0, 0.0])
IDENTITY.setflags(write=False)
_I3 = np.eye(3)
_I3.setflags(write=False)


def multiply(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Hamilton product ``p ⊗ q`` = [pw qw − pv·qv, pw qv + qw pv + pv × qv]."""
    pw, px, py, pz = p[0], p[1], p[2], p[3]
    qw, qx, qy, qz = q[0], q[1], q[2], q[3]
    return np.array(
        [
            pw * qw - px * qx - py * qy - pz * qz,
            pw * qx + px * qw + py * qz - pz * qy,
            pw * qy - px * qz + py * qw + pz * qx,
            pw * qz + px * qy - py * qx + pz * qw,
        ]
    )


def conjugate(q: np.ndarray) -> np.ndarray:
    """``q* = [w, −x, −y, −z]`` (the inverse of a unit quaternion)."""
    return np.array([q[0], -q[1], -q[2], -q[3]])


def inverse(q: np.ndarray) -> np.ndarray:
    """``q⁻¹ = q* / |q|²`` (any non-zero quaternion)."""
    n2 = float(np.dot(q, q))
    if n2 == 0.0:
        raise ValueError("the zero quaternion has no inverse; pass a non-zero [w, x, y, z]")
    return conjugate(q) / n2


def normalize(q: np.ndarray) -> np.ndarray:
    """``q / |q|`` (the sign is kept: ``q`` and ``−q`` are the same rotation)."""
    q = np.asarray(q, dtype=float)
    n = math.sqrt(float(np.dot(q, q)))
    if not n > 0.0 or not math.isfinite(n):
        raise ValueError(f"cannot normalize quaternion {q!r}: its norm must be finite and > 0")
    return q / n


def from_axis_angle(axis: np.ndarray, angle: float) -> np.ndarray:
    """``[cos(θ/2), v/|v| sin(θ/2)]`` (eq. 29): rotation by ``angle`` (rad) about ``axis``."""
    axis = np.asarray(axis, dtype=float)
    n = math.sqrt(float(np.dot(axis, axis)))
    if n == 0.0:
        raise ValueError("the rotation axis must be a non-zero 3-vector")
    half = 0.5 * angle
    return np.concatenate(([math.cos(half)], (math.sin(half) / n) * axis))


def to_rotation_matrix(q: np.ndarray) -> np.ndarray:
    """``R[q]`` of a unit quaternion (eq. 30), so that ``R[q] v = q ⊗ [0, v] ⊗ q*``.

    The paper's printed eq. 30 has a typo in row 2, column 1 (``2qxqy + 2qzqz``); the
    correct entry, used here, is ``2qxqy + 2qzqw``.
    """
    w, x, y, z = q[0], q[1], q[2], q[3]
    return np.array(
        [
            [1 - 2 * y * y - 2 * z * z, 2 * x * y - 2 * z * w, 2 * x * z + 2 * y * w],
            [2 * x * y + 2 * z * w, 1 - 2 * x * x - 2 * z * z, 2 * y * z - 2 * x * w],
            [2 * x * z - 2 * y * w, 2 * y * z + 2 * x * w, 1 - 2 * x * x - 2 * y * y],
        ]
    )


def from_rotation_matrix(rot: np.ndarray) -> np.ndarray:
    """The unit quaternion with ``R[q] = rot`` and ``w ≥ 0`` (Shepperd's method)."""
    # Python floats: the same IEEE double arithmetic as numpy's scalars, at a third the cost
    # (this runs once a control cycle)
    (m00, m01, m02), (m10, m11, m12), (m20, m21, m22) = np.asarray(rot, dtype=float).tolist()
    trace = m00 + m11 + m22
    diag = (trace, m00, m11, m22)
    k = diag.index(max(diag))  # the first largest, as np.argmax
    if k == 0:
        s = 2.0 * math.sqrt(max(1.0 + trace, 0.0))
        q = [0.25 * s, (m21 - m12) / s, (m02 - m20) / s, (m10 - m01) / s]
    elif k == 1:
        s = 2.0 * math.sqrt(max(1.0 + m00 - m11 - m22, 0.0))
        q = [(m21 - m12) / s, 0.25 * s, (m01 + m10) / s, (m02 + m20) / s]
    elif k == 2:
        s = 2.0 * math.sqrt(max(1.0 - m00 + m11 - m22, 0.0))
        q = [(m02 - m20) / s, (m01 + m10) / s, 0.25 * s, (m12 + m21) / s]
    else:
        s = 2.0 * math.sqrt(max(1.0 - m00 - m11 + m22, 0.0))
        q = [(m10 - m01) / s, (m02 + m20) / s, (m12 + m21) / s, 0.25 * s]
    unit = normalize(np.array(q))
    return -unit if unit[0] < 0.0 else unit


def exp(v: np.ndarray) -> np.ndarray:
    """Rotation vector ``v`` (axis × angle, rad) → unit quaternion (safe near 0)."""
    v = np.asarray(v, dtype=float)
    theta2 = float(np.dot(v, v))
    theta = math.sqrt(theta2)
    if theta < _SMALL_ANGLE:
        # cos(θ/2) ≈ 1 − θ²/8 + θ⁴/384, sin(θ/2)/θ ≈ 1/2 − θ²/48
        w = 1.0 - theta2 / 8.0 + theta2 * theta2 / 384.0
        k = 0.5 - theta2 / 48.0
    else:
        w = math.cos(0.5 * theta)
        k = math.sin(0.5 * theta) / theta
    return np.array([w, k * v[0], k * v[1], k * v[2]])


def log(q: np.ndarray) -> np.ndarray:
    """Unit quaternion → rotation vector of the shortest rotation (angle in [0, π])."""
    w, vec = q[0], np.asarray(q[1:4], dtype=float)
    if w < 0.0:  # q and −q are the same rotation; −q is the shorter way round
        w, vec = -w, -vec
    n = math.sqrt(float(np.dot(vec, vec)))
    if n < _SMALL_ANGLE:
        # 2 atan2(n, w)/n ≈ (2/w)(1 − n²/(3w²)), w ≈ 1 here
        k = (2.0 / w) * (1.0 - n * n / (3.0 * w * w))
    else:
        k = 2.0 * math.atan2(n, w) / n
    return k * vec


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``a × b`` for two 3-vectors (``np.cross`` is ~10× slower on single vectors)."""
    return np.array(
        [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    )


def rotate(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """``R[q] v`` = vector part of ``q ⊗ [0, v] ⊗ q*`` (unit ``q``)."""
    u = q[1:4]
    t = 2.0 * cross(u, v)
    return v + q[0] * t + cross(u, t)


def skew(v: np.ndarray) -> np.ndarray:
    """``[v]×``, the matrix with ``[v]× a = v × a``."""
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


def left_jacobian(v: np.ndarray) -> np.ndarray:
    """SO(3) left Jacobian ``J_l(v)``: ``exp(v + δ) ≈ exp(J_l(v) δ) ⊗ exp(v)``.

    ``J_l(v) = I + (1 − cos θ)/θ² [v]× + (θ − sin θ)/θ³ [v]×²``; equivalently
    ``exp(v + δ) ≈ exp(v) ⊗ exp(J_l(−v) δ)`` (``J_l(−v)`` is the right Jacobian).
    """
    v = np.asarray(v, dtype=float)
    theta2 = float(np.dot(v, v))
    theta = math.sqrt(theta2)
    if theta < _SMALL_ANGLE:
        a, b = 0.5 - theta2 / 24.0, 1.0 / 6.0 - theta2 / 120.0
    else:
        a = (1.0 - math.cos(theta)) / theta2
        b = (theta - math.sin(theta)) / (theta2 * theta)
    k = skew(v)
    return _I3 + a * k + b * (k @ k)


def roll_pitch_yaw(q: np.ndarray) -> np.ndarray:
    """``[roll, pitch, yaw]`` (rad) with ``R[q] = R_z(yaw) R_y(pitch) R_x(roll)`` (ZYX).

    Pitch is in [−π/2, π/2]; roll and yaw in (−π, π].
    """
    w, x, y, z = q[0], q[1], q[2], q[3]
    roll = math.atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y))
    pitch = math.asin(max(-1.0, min(1.0, 2.0 * (w * y - z * x))))
    yaw = math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))
    return np.array([roll, pitch, yaw])


def from_roll_pitch_yaw(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """``q_z(yaw) ⊗ q_y(pitch) ⊗ q_x(roll)``, the inverse of :func:`roll_pitch_yaw`."""
    cr, sr = math.cos(0.5 * roll), math.sin(0.5 * roll)
    cp, sp = math.cos(0.5 * pitch), math.sin(0.5 * pitch)
    cy, sy = math.cos(0.5 * yaw), math.sin(0.5 * yaw)
    return np.array(
        [
            cy * cp * cr + sy * sp * sr,
            cy * cp * sr - sy * sp * cr,
            cy * sp * cr + sy * cp * sr,
            sy * cp * cr - cy * sp * sr,
        ]
    )


def from_xyzw(q_xyzw: np.ndarray) -> np.ndarray:
    """Pinocchio/Eigen order ``[x, y, z, w]`` → ``[w, x, y, z]``."""
    return np.array([q_xyzw[3], q_xyzw[0], q_xyzw[1], q_xyzw[2]], dtype=float)


def to_xyzw(q: np.ndarray) -> np.ndarray:
    """``[w, x, y, z]`` → Pinocchio/Eigen order ``[x, y, z, w]``."""
    return np.array([q[1], q[2], q[3], q[0]], dtype=float)
