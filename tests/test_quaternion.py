"""Hamilton quaternion conventions (paper eq. 29-30, Fig. 2; docs/design.md §4)."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from naowbc.control import quaternion as quat

# Identities that hold exactly in real arithmetic: a few dozen flops of round-off.
EXACT = 1e-12
# Finite-difference Jacobians with a central step of 1e-6: truncation O(h²) ≈ 1e-12,
# round-off O(ε/h) ≈ 1e-10.
FD_TOL = 1e-8


def random_quaternion(rng) -> np.ndarray:
    q = quat.normalize(rng.normal(size=4))
    return q


def rot_x(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot_y(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rot_z(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


# --- eq. 29-30 ------------------------------------------------------------------------


def test_axis_angle_is_eq29():
    q = quat.from_axis_angle([0.0, 0.0, 2.0], math.pi / 2)  # axis need not be unit
    np.testing.assert_allclose(q, [math.cos(math.pi / 4), 0, 0, math.sin(math.pi / 4)])
    with pytest.raises(ValueError, match="non-zero"):
        quat.from_axis_angle([0.0, 0.0, 0.0], 1.0)


@pytest.mark.parametrize(
    ("axis", "matrix"), [((1, 0, 0), rot_x), ((0, 1, 0), rot_y), ((0, 0, 1), rot_z)]
)
@pytest.mark.parametrize("angle", [0.3, -1.2, math.pi / 2, 3.0])
def test_rotation_matrix_of_known_rotations(axis, matrix, angle):
    r = quat.to_rotation_matrix(quat.from_axis_angle(axis, angle))
    np.testing.assert_allclose(r, matrix(angle), atol=EXACT)


def test_eq30_row2_col1_typo_is_fixed():
    # 90° about z maps x to y: R[1, 0] = 2 qx qy + 2 qz qw = 1 (the printed 2 qz qz gives 1
    # too here, so use a rotation with qz ≠ qw).
    q = quat.from_axis_angle([0.0, 0.0, 1.0], 0.4)
    w, x, y, z = q
    r = quat.to_rotation_matrix(q)
    assert r[1, 0] == pytest.approx(2 * x * y + 2 * z * w, abs=EXACT)
    assert r[1, 0] == pytest.approx(math.sin(0.4), abs=EXACT)
    assert abs(r[1, 0] - (2 * x * y + 2 * z * z)) > 0.1  # the typo would be visibly wrong


def test_rotation_matrix_matches_pinocchio(rng):
    for _ in range(50):
        q = random_quaternion(rng)
        r_pin = pin.Quaternion(quat.to_xyzw(q).reshape(4, 1)).toRotationMatrix()
        np.testing.assert_allclose(quat.to_rotation_matrix(q), r_pin, atol=EXACT)
        np.testing.assert_allclose(quat.from_xyzw(quat.to_xyzw(q)), q)
        # and back: from_rotation_matrix returns q up to sign
        q2 = quat.from_rotation_matrix(r_pin)
        assert q2[0] >= 0.0
        np.testing.assert_allclose(q2, q if q[0] >= 0 else -q, atol=1e-12)


def test_from_rotation_matrix_all_branches():
    # Trace-dominant and each diagonal-dominant branch of Shepperd's method.
    for axis in ((1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1)):
        for angle in (0.1, 2.0, math.pi - 1e-3, math.pi):
            q = quat.from_axis_angle(axis, angle)
            r = quat.to_rotation_matrix(q)
            np.testing.assert_allclose(
                quat.to_rotation_matrix(quat.from_rotation_matrix(r)), r, atol=EXACT
            )


def test_conjugation_rotates_vectors(rng):
    """Q ⊗ Q[v] ⊗ q* = Q[R[q] v] (paper Sec. V), and rotate() computes it."""
    for _ in range(50):
        q, v = random_quaternion(rng), rng.normal(size=3)
        qv = quat.multiply(quat.multiply(q, np.concatenate(([0.0], v))), quat.conjugate(q))
        rv = quat.to_rotation_matrix(q) @ v
        np.testing.assert_allclose(qv, np.concatenate(([0.0], rv)), atol=EXACT)
        np.testing.assert_allclose(quat.rotate(q, v), rv, atol=EXACT)


def test_product_composes_rotations_and_inverse(rng):
    for _ in range(20):
        p, q = random_quaternion(rng), random_quaternion(rng)
        np.testing.assert_allclose(
            quat.to_rotation_matrix(quat.multiply(p, q)),
            quat.to_rotation_matrix(p) @ quat.to_rotation_matrix(q),
            atol=EXACT,
        )
        a = 3.0 * p  # non-unit
        np.testing.assert_allclose(quat.multiply(a, quat.inverse(a)), quat.IDENTITY, atol=EXACT)
    with pytest.raises(ValueError):
        quat.inverse(np.zeros(4))
    with pytest.raises(ValueError):
        quat.normalize(np.zeros(4))


# --- intrinsic vs extrinsic (paper Fig. 2) --------------------------------------------


def test_fig2_intrinsic_sequence():
    """q1 ⊗ q2: rotate 45° about z, then 63° about the NEW (body) y: R = R_z R_y."""
    q1 = quat.from_axis_angle([0, 0, 1], math.radians(45))
    q2 = quat.from_axis_angle([0, 1, 0], math.radians(63))
    q12 = quat.multiply(q1, q2)
    r_zy = rot_z(math.radians(45)) @ rot_y(math.radians(63))
    np.testing.assert_allclose(quat.to_rotation_matrix(q12), r_zy, atol=EXACT)
    # The same as an extrinsic rotation about the body y axis after the first rotation.
    new_y = quat.rotate(q1, np.array([0.0, 1.0, 0.0]))
    about_new_y = quat.multiply(quat.from_axis_angle(new_y, math.radians(63)), q1)
    np.testing.assert_allclose(about_new_y, q12, atol=EXACT)


def test_fig2_extrinsic_update():
    """q2 ⊗ q1: q2 applied to q1 about the FIXED world y: R = R_y R_z ≠ R_z R_y."""
    q1 = quat.from_axis_angle([0, 0, 1], math.radians(45))
    q2 = quat.from_axis_angle([0, 1, 0], math.radians(63))
    q21 = quat.multiply(q2, q1)
    r_yz = rot_y(math.radians(63)) @ rot_z(math.radians(45))
    np.testing.assert_allclose(quat.to_rotation_matrix(q21), r_yz, atol=EXACT)
    # Extrinsic about world y = intrinsic about world y expressed in the body frame.
    body_axis = quat.to_rotation_matrix(q1).T @ np.array([0.0, 1.0, 0.0])
    intrinsic = quat.multiply(q1, quat.from_axis_angle(body_axis, math.radians(63)))
    np.testing.assert_allclose(intrinsic, q21, atol=EXACT)
    # The two orders really differ: where the body x axis ends up (Fig. 2 b vs c).
    c45, c63 = math.cos(math.radians(45)), math.cos(math.radians(63))
    s45, s63 = math.sin(math.radians(45)), math.sin(math.radians(63))
    x12 = quat.rotate(quat.multiply(q1, q2), np.array([1.0, 0, 0]))
    x21 = quat.rotate(q21, np.array([1.0, 0, 0]))
    np.testing.assert_allclose(x12, [c45 * c63, s45 * c63, -s63], atol=EXACT)
    np.testing.assert_allclose(x21, [c63 * c45, s45, -s63 * c45], atol=EXACT)


def test_intrinsic_integration_of_constant_body_rate():
    """Q ⊗ exp(ω dt), repeated, equals the closed form q0 ⊗ exp(ω t).

    Q ⊗ exp(ω dt), repeated, equals the closed form q0 ⊗ exp(ω t) (body-fixed axis),
    while the extrinsic update exp(ω dt) ⊗ q integrates the same rate about world axes.
    """
    q0 = quat.from_roll_pitch_yaw(0.3, -0.2, 1.0)
    omega = np.array([0.4, -0.7, 1.1])
    dt, n = 0.01, 500
    q_int, q_ext = q0.copy(), q0.copy()
    for _ in range(n):
        q_int = quat.multiply(q_int, quat.exp(omega * dt))
        q_ext = quat.multiply(quat.exp(omega * dt), q_ext)
    t = n * dt
    np.testing.assert_allclose(q_int, quat.multiply(q0, quat.exp(omega * t)), atol=1e-12)
    np.testing.assert_allclose(q_ext, quat.multiply(quat.exp(omega * t), q0), atol=1e-12)
    assert np.linalg.norm(q_int - q_ext) > 0.1
    # Closed-form check of the angular velocity: d/dt R = R [ω]× (body rate).
    r0 = quat.to_rotation_matrix(q0)
    r1 = quat.to_rotation_matrix(quat.multiply(q0, quat.exp(omega * 1e-6)))
    np.testing.assert_allclose((r1 - r0) / 1e-6, r0 @ quat.skew(omega), atol=1e-5)


# --- exp / log ------------------------------------------------------------------------


@pytest.mark.parametrize("angle", [0.0, 1e-12, 1e-8, 1e-5, 9.9e-5, 1e-4, 1e-3, 0.5, 2.0, 3.1])
def test_exp_log_round_trip(rng, angle):
    for _ in range(5):
        axis = quat.normalize(rng.normal(size=3))
        v = angle * axis
        q = quat.exp(v)
        assert np.linalg.norm(q) == pytest.approx(1.0, abs=1e-15)
        np.testing.assert_allclose(quat.log(q), v, rtol=1e-12, atol=1e-18)
        np.testing.assert_allclose(quat.exp(v), pin_quaternion_of(v), atol=EXACT)


def pin_quaternion_of(v):
    q = quat.from_rotation_matrix(pin.exp3(v))
    q_direct = quat.exp(v)
    return q if np.dot(q, q_direct) >= 0 else -q


def test_log_near_pi_and_shortest(rng):
    axis = quat.normalize(np.array([0.3, -0.5, 0.8]))
    for angle in (math.pi - 1e-9, math.pi - 1e-6, math.pi):
        v = quat.log(quat.exp(angle * axis))
        assert np.linalg.norm(v) == pytest.approx(angle, abs=1e-12)
        np.testing.assert_allclose(quat.to_rotation_matrix(quat.exp(v)), pin.exp3(angle * axis))
    # 3π/2 about axis is −π/2 about it: log returns the shortest rotation, for q and −q.
    q = quat.from_axis_angle(axis, 1.5 * math.pi)
    np.testing.assert_allclose(quat.log(q), -0.5 * math.pi * axis, atol=EXACT)
    np.testing.assert_allclose(quat.log(-q), -0.5 * math.pi * axis, atol=EXACT)
    for _ in range(20):
        q = random_quaternion(rng)
        v = quat.log(q)
        assert np.linalg.norm(v) <= math.pi + 1e-12
        np.testing.assert_allclose(pin.log3(quat.to_rotation_matrix(q)), v, atol=1e-9)


def test_left_jacobian(rng):
    """exp(v + δ) ≈ exp(J_l(v) δ) ⊗ exp(v), and J_l(−v) is pinocchio's Jexp3 (right)."""
    for scale in (1e-6, 0.3, 2.5):
        v = scale * quat.normalize(rng.normal(size=3))
        jl = quat.left_jacobian(v)
        np.testing.assert_allclose(quat.left_jacobian(-v), pin.Jexp3(v), atol=1e-12)
        h = 1e-6
        num = np.zeros((3, 3))
        for i in range(3):
            d = np.zeros(3)
            d[i] = h
            qp = quat.multiply(quat.exp(v + d), quat.conjugate(quat.exp(v)))
            qm = quat.multiply(quat.exp(v - d), quat.conjugate(quat.exp(v)))
            num[:, i] = (quat.log(qp) - quat.log(qm)) / (2 * h)
        np.testing.assert_allclose(num, jl, atol=FD_TOL)


# --- Euler angles ---------------------------------------------------------------------


def test_roll_pitch_yaw_is_zyx_and_matches_pinocchio(rng):
    for _ in range(50):
        rpy = rng.uniform([-3.1, -1.5, -3.1], [3.1, 1.5, 3.1])
        q = quat.from_roll_pitch_yaw(*rpy)
        r = rot_z(rpy[2]) @ rot_y(rpy[1]) @ rot_x(rpy[0])
        np.testing.assert_allclose(quat.to_rotation_matrix(q), r, atol=EXACT)
        np.testing.assert_allclose(pin.rpy.rpyToMatrix(*rpy), r, atol=EXACT)
        np.testing.assert_allclose(quat.roll_pitch_yaw(q), rpy, atol=1e-9)
