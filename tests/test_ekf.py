"""The orientation EKF (paper Sec. V and appendix; docs/design.md §5).

Every simulated trajectory is generated from the filter's own stochastic model:
gyro ``ω_meas = ω + b + w_ω`` with ``w_ω ~ N(0, σ_gyro²/Δt)`` per sample, bias and
flat-foot random walks with variance ``σ² Δt`` per step, kinematic and flat-foot
measurement noise ``N(0, σ²/Δt)``.
"""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest
from scipy.stats import chi2

from naowbc.control import ekf
from naowbc.control import quaternion as quat

# every filter here is built without core=, so it follows $NAOWBC_CORE, which the core
# fixture sets: each test runs on the Python reference and on the compiled EKF
pytestmark = pytest.mark.usefixtures("core")

DT = 0.01  # NAO V5 DCM period (s)
# Central finite differences with step 1e-6 on the error manifold: truncation O(h²)
# ≈ 1e-12, round-off of log/exp of 1e-6 rotations O(ε/h) ≈ 1e-10.
FD_STEP = 1e-6
FD_TOL = 1e-8
FLAT_FSR = np.array([0.6, 0.7, 0.5, 0.6])  # ~2.4 kg on one foot (a NAO weighs 5.3 kg)
TRUE_BIAS = np.array([0.02, -0.015, 0.01])  # rad/s
E_Z = np.array([0.0, 0.0, 1.0])


# --- helpers -----------------------------------------------------------------------------


def random_state(rng):
    return (
        quat.normalize(rng.normal(size=4)),
        quat.normalize(rng.normal(size=4)),
        rng.normal(scale=0.05, size=3),
    )


def numerical_jacobian(fun, n_in, step=FD_STEP):
    cols = []
    for i in range(n_in):
        d = np.zeros(n_in)
        d[i] = step
        cols.append((fun(d) - fun(-d)) / (2 * step))
    return np.column_stack(cols)


def sway(t):
    """IMU orientation (world ← IMU) of a torso swaying ±10° in roll/pitch at ~1 Hz."""
    roll = math.radians(10) * math.sin(2 * math.pi * 1.0 * t)
    pitch = math.radians(10) * math.sin(2 * math.pi * 0.9 * t + 0.7)
    yaw = 0.3 + 0.1 * math.sin(2 * math.pi * 0.5 * t)
    return quat.from_roll_pitch_yaw(roll, pitch, yaw)


FOOT = quat.from_roll_pitch_yaw(0.0, 0.0, 0.25)  # flat stance foot, world ← foot


class Truth:
    """A true trajectory plus noisy sensors, drawn from the filter's model."""

    def __init__(
        self,
        params,
        rng,
        q_offset=None,
        z0=FOOT,
        bias=TRUE_BIAS,
        random_walks=False,
        flat_noise=False,
    ):
        self.p, self.rng = params, rng
        self.q_offset = quat.IDENTITY if q_offset is None else q_offset  # constant world rotation
        self.k = 0
        self.q = quat.multiply(self.q_offset, sway(0.0))
        self.z = z0.copy()
        self.b = np.array(bias, dtype=float)
        self.random_walks, self.flat_noise = random_walks, flat_noise

    def body_rate(self):
        q_next = quat.multiply(self.q_offset, sway((self.k + 1) * DT))
        return quat.log(quat.multiply(quat.conjugate(self.q), q_next)) / DT, q_next

    def step(self):
        """Advance one period; return the gyro reading of the interval and the true rate."""
        omega, q_next = self.body_rate()
        noise = self.rng.normal(scale=self.p.gyro_noise_density / math.sqrt(DT), size=3)
        gyro = omega + self.b + noise
        self.q = q_next
        self.k += 1
        if self.random_walks:
            self.b = self.b + self.rng.normal(
                scale=self.p.gyro_bias_walk_density * math.sqrt(DT), size=3
            )
            self.z = quat.multiply(
                quat.exp(
                    self.rng.normal(scale=self.p.foot_process_density * math.sqrt(DT), size=3)
                ),
                self.z,
            )
        return gyro, omega

    def kinematics(self):
        """Measured foot ← IMU rotation m = z⁻¹ ⊗ q ⊗ exp(noise) and the ground normal."""
        noise = self.rng.normal(scale=self.p.kinematic_noise_density / math.sqrt(DT), size=3)
        m = quat.multiply(quat.multiply(quat.conjugate(self.z), self.q), quat.exp(noise))
        n = quat.rotate(self.z, E_Z)
        if self.flat_noise:  # measured normal = true sole normal tilted by the s2 noise
            tilt = self.rng.normal(scale=self.p.flat_foot_noise_density / math.sqrt(DT), size=2)
            basis = ekf._normal_plane_basis(n)
            n = quat.rotate(quat.exp(basis.T @ tilt), n)
        return m, n


def tilt_errors_deg(q_true, q_est):
    d = quat.roll_pitch_yaw(q_true) - quat.roll_pitch_yaw(q_est)
    return np.degrees(np.abs(d[:2]))


# --- (a) linearization ---------------------------------------------------------------------


def test_transition_matrix_matches_numerical_linearization(rng):
    """F (eq. 36, our bias sign) is the Jacobian of the prediction on the error manifold."""
    for _ in range(10):
        q, z, b = random_state(rng)
        gyro = rng.normal(scale=1.5, size=3)

        def propagated_error(dx, q=q, z=z, b=b, gyro=gyro):
            qt, zt, bt = ekf.inject(q, z, b, dx)
            return ekf.state_error(
                ekf.predict_imu_orientation(qt, bt, gyro, DT),
                zt,
                bt,
                ekf.predict_imu_orientation(q, b, gyro, DT),
                z,
                b,
            )

        num = numerical_jacobian(propagated_error, 9)
        f = ekf.transition_matrix(q, b, gyro, DT)
        np.testing.assert_allclose(f, num, atol=FD_TOL)
        # Eq. 36 as printed (no J_l): first order in |ω − b| Δt, off by ≤ ½ |ω − b| Δt².
        f36 = ekf.transition_matrix(q, b, gyro, DT, exact=False)
        bound = 0.5 * np.linalg.norm(gyro - b) * DT**2
        assert np.linalg.norm(f36 - num, 2) <= 1.01 * bound + FD_TOL
        # The appendix's sign (+R[q̂] Δt, for ω_meas = ω − b) is wrong for our convention.
        f_wrong = f36.copy()
        f_wrong[0:3, 6:9] *= -1.0
        assert np.linalg.norm(f_wrong - num, 2) > 1.9 * DT


def test_measurement_jacobian_matches_numerical_linearization(rng):
    """H = [[I, −I, 0], [0, H2, 0]] is the Jacobian of the innovations we form."""
    for _ in range(10):
        q, z, b = random_state(rng)
        g = quat.normalize(E_Z + rng.normal(scale=0.2, size=3))  # a sloped ground too

        # s1: innovation log(ẑ ⊗ m ⊗ q̂⁻¹) when m = z⁻¹ ⊗ q is measured at the true state.
        def y1(dx, q=q, z=z, b=b):
            qt, zt, _ = ekf.inject(q, z, b, dx)
            m = quat.multiply(quat.conjugate(zt), qt)
            return ekf.kinematic_innovation(q, z, m)

        # s2: predicted flat-foot measurement at the true state.
        def h2(dx, q=q, z=z, b=b, g=g):
            _, zt, _ = ekf.inject(q, z, b, dx)
            return ekf.flat_foot_prediction(zt, g)

        h = ekf.measurement_jacobian(z, g)
        np.testing.assert_allclose(h[0:3], numerical_jacobian(y1, 9), atol=FD_TOL)
        np.testing.assert_allclose(h[3:5], numerical_jacobian(h2, 9), atol=FD_TOL)
        assert np.allclose(ekf.kinematic_innovation(q, z, quat.multiply(quat.conjugate(z), q)), 0)


def test_paper_eq37_is_the_jacobian_of_its_idealized_s1(rng):
    """Eq. 37's row is right for s1 = q ⊗ z⁻¹, not for the kinematic measurement.

    Eq. 37's row [I, −R[q̂ ⊗ ẑ⁻¹], 0] is right for s1 = q ⊗ z⁻¹ observed directly —
    not for the kinematic measurement, whose Jacobian is [I, −I, 0] (see ekf docstring).
    """
    for _ in range(5):
        q, z, b = random_state(rng)
        s_hat = quat.multiply(q, quat.conjugate(z))

        def y(dx, q=q, z=z, b=b, s_hat=s_hat):
            qt, zt, _ = ekf.inject(q, z, b, dx)
            return quat.log(
                quat.multiply(quat.multiply(qt, quat.conjugate(zt)), quat.conjugate(s_hat))
            )

        h37 = np.hstack((np.eye(3), -quat.to_rotation_matrix(s_hat), np.zeros((3, 3))))
        np.testing.assert_allclose(numerical_jacobian(y, 9), h37, atol=FD_TOL)


def test_flat_foot_observation_ignores_yaw():
    """s2 of a flat foot does not change with the foot's yaw (yaw is unobservable)."""
    for yaw in (0.0, 1.0, -2.5):
        z = quat.from_roll_pitch_yaw(0.0, 0.0, yaw)
        np.testing.assert_allclose(ekf.flat_foot_prediction(z), 0.0, atol=1e-15)
        h = ekf.measurement_jacobian(z)
        np.testing.assert_allclose(h[3:5, 3:6], [[1, 0, 0], [0, 1, 0]], atol=1e-15)
    # A 3° tilt about world x shows up as sin(3°) on the first component, whatever the yaw.
    z = quat.multiply(quat.from_axis_angle([1.0, 0.0, 0.0], math.radians(3)), FOOT)
    assert ekf.flat_foot_prediction(z)[0] == pytest.approx(math.sin(math.radians(3)))


# Prediction alone: the covariance F P Fᵀ + F L Q_c Lᵀ Fᵀ Δt must match the spread of
# Monte-Carlo truths propagated with the model's noises. P0 is tiny (σ = 1e-4) so that after
# 2 s each block is dominated by its process noise (gyro noise on q, the foot walk on z,
# the bias walk on b) and a missing or mis-scaled Q shows. A single draw of the sample
# NEES (9 dof × 300 samples) is tested against the two-sided 99 % χ² band.
MC_SAMPLES = 300
MC_STEPS = 200


def test_prediction_covariance_matches_monte_carlo():
    params = ekf.EkfParams()
    rng = np.random.default_rng(7)
    p0 = (1e-4) ** 2 * np.eye(9)
    q_hat0, z_hat0, b_hat0 = sway(0.0), FOOT, TRUE_BIAS.copy()
    rates = [
        quat.log(quat.multiply(quat.conjugate(sway(k * DT)), sway((k + 1) * DT))) / DT
        for k in range(MC_STEPS)
    ]
    f = ekf.OrientationEkf(params, q_hat0, z_hat0, b_hat0, p0)
    for omega in rates:
        f.predict(omega + b_hat0, DT)
    p_inv = np.linalg.inv(f.covariance)
    chol = np.linalg.cholesky(p0)
    s_gyro = params.gyro_noise_density / math.sqrt(DT)
    s_bias = params.gyro_bias_walk_density * math.sqrt(DT)
    s_foot = params.foot_process_density * math.sqrt(DT)
    nees, per_block = [], []
    for _ in range(MC_SAMPLES):
        q, z, b = ekf.inject(q_hat0, z_hat0, b_hat0, chol @ rng.normal(size=9))
        q_hat = q_hat0
        for omega in rates:
            gyro = omega + b + rng.normal(scale=s_gyro, size=3)
            q = quat.multiply(q, quat.exp(omega * DT))
            q_hat = ekf.predict_imu_orientation(q_hat, b_hat0, gyro, DT)
            b = b + rng.normal(scale=s_bias, size=3)
            z = quat.multiply(quat.exp(rng.normal(scale=s_foot, size=3)), z)
        e = ekf.state_error(q, z, b, q_hat, z_hat0, b_hat0)
        nees.append(e @ p_inv @ e)
        per_block.append(e**2 / np.diag(f.covariance))
    lo, hi = chi2.ppf([0.005, 0.995], 9 * MC_SAMPLES) / MC_SAMPLES
    assert lo <= np.mean(nees) <= hi, (np.mean(nees), lo, hi, np.mean(per_block, axis=0))


# --- (b) convergence -----------------------------------------------------------------------


# Steady-state tilt accuracy is ~0.05° (kinematics at 0.57°/sample averaged over the gyro's
# ~1 s memory); 0.5° is the brief's bar, 10× that. Biases are checked against 3σ of P,
# and σ itself must be below 1e-3 rad/s (5 % of the smallest true bias) so 3σ is no
# free pass.
CONVERGED_TILT_DEG = 0.5
KINEMATIC_SAMPLE_DEG = math.degrees(ekf.EkfParams().kinematic_noise_density / math.sqrt(DT))
BIAS_SIGMA_MAX = 1e-3


def run_convergence(params, rng, seconds=6.0):
    truth = Truth(params, rng)
    m0, _ = truth.kinematics()
    r0, p0, y0 = quat.roll_pitch_yaw(truth.q)
    q0 = quat.from_roll_pitch_yaw(r0 + math.radians(10), p0 + math.radians(10), y0)
    f = ekf.OrientationEkf.from_kinematics(params, q0, m0, b0=np.zeros(3))
    worst_after_5s = np.zeros(2)
    for k in range(int(round(seconds / DT))):
        gyro, omega = truth.step()
        if not params.has_yaw_gyro:
            gyro = np.array([gyro[0], gyro[1], np.nan])
            kin_rate = omega[2] + rng.normal(
                scale=params.yaw_rate.measurement_density / math.sqrt(DT)
            )
            f.predict(gyro, DT, kinematic_yaw_rate_rad_s=kin_rate)
        else:
            f.predict(gyro, DT)
        m, _ = truth.kinematics()
        f.update(m, FLAT_FSR, DT)
        if (k + 1) * DT >= 5.0:
            worst_after_5s = np.maximum(worst_after_5s, tilt_errors_deg(truth.q, f.imu_orientation))
    return f, truth, worst_after_5s


def test_converges_from_10deg_off_with_unknown_bias(rng):
    f, truth, worst = run_convergence(ekf.EkfParams(), rng)
    assert np.all(worst < CONVERGED_TILT_DEG), worst
    sigma_b = np.sqrt(np.diag(f.covariance)[6:9])
    assert np.all(sigma_b < BIAS_SIGMA_MAX), sigma_b
    assert np.all(np.abs(f.gyro_bias - truth.b) <= 3 * sigma_b), (f.gyro_bias, truth.b, sigma_b)
    # The foot was placed 10° tilted through kinematics and has been levelled.
    assert np.all(tilt_errors_deg(truth.z, f.foot_orientation) < CONVERGED_TILT_DEG)


# --- (c) consistency (NEES) ----------------------------------------------------------------

# Yaw is unobservable: rotating q and z together about the world vertical changes no
# measurement, i.e. the direction δx = [e_z, e_z, 0]. We test the other 8 directions:
# tilt of q (2), tilt of z (2), relative yaw δφ_q,z − δφ_z,z (1), and the bias (3).
OBSERVABLE = np.zeros((8, 9))
OBSERVABLE[0, 0] = OBSERVABLE[1, 1] = 1.0
OBSERVABLE[2, 3] = OBSERVABLE[3, 4] = 1.0
OBSERVABLE[4, 2], OBSERVABLE[4, 5] = 1.0, -1.0
OBSERVABLE[5:8, 6:9] = np.eye(3)
NEES_RUNS = 50
NEES_SECONDS = 5.0
# The run-averaged NEES at one step is χ²(N·8)/N for a consistent filter; the 95 % band
# misses 5 % of the steps by design, so ≥ 85 % of the steps must lie inside and the
# average over the steps must lie inside too.
NEES_FRACTION_INSIDE = 0.85


def test_nees_is_consistent_on_the_observable_subspace():
    params = ekf.EkfParams()
    rng = np.random.default_rng(2016)
    sa, sb = math.radians(2.0), 0.01  # initial spreads: linear regime, errors drawn from P0
    p0 = np.diag([sa**2] * 6 + [sb**2] * 3)
    chol = np.linalg.cholesky(p0)
    n_steps = int(round(NEES_SECONDS / DT))
    nees = np.zeros((NEES_RUNS, n_steps))
    for run in range(NEES_RUNS):
        q_hat0, z_hat0, b_hat0 = sway(0.0), FOOT, np.zeros(3)
        dx0 = chol @ rng.normal(size=9)
        q_true0, z_true0, b_true0 = ekf.inject(q_hat0, z_hat0, b_hat0, dx0)
        truth = Truth(
            params,
            rng,
            q_offset=quat.multiply(q_true0, quat.conjugate(sway(0.0))),
            z0=z_true0,
            bias=b_true0,
            random_walks=True,
            flat_noise=True,
        )
        f = ekf.OrientationEkf(params, q_hat0, z_hat0, b_hat0, p0)
        for k in range(n_steps):
            gyro, _ = truth.step()
            f.predict(gyro, DT)
            m, n = truth.kinematics()
            f.update(m, FLAT_FSR, DT, ground_normal=n)
            e = OBSERVABLE @ ekf.state_error(
                truth.q, truth.z, truth.b, f.imu_orientation, f.foot_orientation, f.gyro_bias
            )
            p_obs = OBSERVABLE @ f.covariance @ OBSERVABLE.T
            nees[run, k] = e @ np.linalg.solve(p_obs, e)
    dof = OBSERVABLE.shape[0]
    lo, hi = chi2.ppf([0.025, 0.975], NEES_RUNS * dof) / NEES_RUNS
    avg = nees.mean(axis=0)
    inside = np.mean((avg >= lo) & (avg <= hi))
    assert inside >= NEES_FRACTION_INSIDE, (inside, lo, hi, avg.min(), avg.max())
    assert lo <= avg.mean() <= hi, (avg.mean(), lo, hi)


# --- (d) FSR switch ------------------------------------------------------------------------

# The switch multiplies the s2 noise by 1e6: the gain on z (and on q) from s2 must drop by
# at least 3 orders of magnitude.
GAIN_DROP = 1e-3


def settled_filter(rng, steps=200):
    params = ekf.EkfParams()
    truth = Truth(params, rng)
    f = ekf.OrientationEkf(params, truth.q, truth.z, np.zeros(3))
    for _ in range(steps):
        gyro, _ = truth.step()
        f.predict(gyro, DT)
        m, _ = truth.kinematics()
        f.update(m, FLAT_FSR, DT)
    gyro, _ = truth.step()
    f.predict(gyro, DT)
    m, _ = truth.kinematics()
    return f, m


def s2_gains(f):
    k = f.last_gain
    return np.linalg.norm(k[3:6, 3:5]), np.linalg.norm(k[0:3, 3:5])


def test_fsr_switch_inflates_foot_noise(rng):
    f, m = settled_filter(rng)
    flat, one_zero, two_zero, near_zero = (copy.deepcopy(f) for _ in range(4))
    flat.update(m, FLAT_FSR, DT)
    one_zero.update(m, np.array([0.0, 0.7, 0.5, 0.6]), DT)
    two_zero.update(m, np.array([0.0, 0.0, 0.9, 1.2]), DT)
    near_zero.update(m, np.array([0.05, 0.7, 0.08, 0.6]), DT)  # two cells ≤ 0.1 kg
    assert flat.foot_flat and one_zero.foot_flat
    assert not two_zero.foot_flat and not near_zero.foot_flat
    # One zero cell: no switch at all.
    np.testing.assert_array_equal(one_zero.last_gain, flat.last_gain)
    gz_flat, gq_flat = s2_gains(flat)
    gz_off, gq_off = s2_gains(two_zero)
    # Settled, P_zz (~1e-6 rad²) ≪ the s2 noise (4e-4 rad²/sample), so K ≈ P/R ~ 1e-2:
    # still a real correction, and the switch must cut it by 1e3.
    assert gz_flat > 1e-3
    assert gz_off < GAIN_DROP * gz_flat, (gz_off, gz_flat)
    assert gq_off < GAIN_DROP * gq_flat, (gq_off, gq_flat)
    np.testing.assert_allclose(near_zero.last_gain, two_zero.last_gain)
    # The kinematic gain on q stays (s1 is valid whether or not the foot is flat).
    assert np.linalg.norm(two_zero.last_gain[0:3, 0:3]) > 0.5 * np.linalg.norm(
        flat.last_gain[0:3, 0:3]
    )
    # The next predict uses the inflated foot process noise (×1e6).
    p_flat, p_off = flat.covariance[3:6, 3:6], two_zero.covariance[3:6, 3:6]
    flat.predict(np.zeros(3), DT)
    two_zero.predict(np.zeros(3), DT)
    growth_flat = np.trace(flat.covariance[3:6, 3:6] - p_flat)
    growth_off = np.trace(two_zero.covariance[3:6, 3:6] - p_off)
    expected = 3 * ekf.EkfParams().foot_process_density ** 2 * DT
    assert growth_flat == pytest.approx(expected, rel=1e-6)
    assert growth_off == pytest.approx(1e6 * expected, rel=1e-6)


def test_not_flat_foot_keeps_tracking_through_the_imu(rng):
    """With the foot rolling 5° the IMU estimate stays good.

    With the foot rolling 5° (FSR says not flat) the IMU estimate stays good: the
    filter trusts gyro + kinematics and lets ẑ follow the tilted foot.
    """
    params = ekf.EkfParams()
    f, truth, _ = run_convergence(params, rng, seconds=3.0)
    roll_foot = quat.multiply(quat.from_axis_angle([1.0, 0.0, 0.0], math.radians(5)), truth.z)
    for k in range(100):
        truth.z = quat.multiply(
            quat.from_axis_angle([1.0, 0.0, 0.0], math.radians(5) * (k + 1) / 100), FOOT
        )
        gyro, _ = truth.step()
        f.predict(gyro, DT)
        m, _ = truth.kinematics()
        f.update(m, np.array([0.0, 0.0, 1.2, 1.2]), DT)
    assert np.all(tilt_errors_deg(truth.q, f.imu_orientation) < CONVERGED_TILT_DEG)
    # ẑ followed the 5° roll. Its yaw is unobservable and, with the foot terms inflated,
    # its tilt is about one kinematic sample (0.57° per axis): allow 3 of those.
    foot_err = quat.log(quat.multiply(roll_foot, quat.conjugate(f.foot_orientation)))
    assert np.all(np.degrees(np.abs(foot_err[:2])) < 3 * KINEMATIC_SAMPLE_DEG), foot_err


# --- (e) NAO V4: no yaw gyro ---------------------------------------------------------------

# Kinematic yaw-rate noise 0.05 rad/s per sample (the default). On a 0.5 Hz, ±0.4 rad/s
# yaw oscillation the default tuning gives ~0.030 rad/s RMS (lag + noise); it must beat the
# raw measurement clearly: RMS < 0.7 × 0.05 rad/s, and agree with its own σ within 30 %.
YAW_RATE_RMS_MAX = 0.7 * 0.05


def test_yaw_rate_filter_tracks_a_true_yaw_rate(rng):
    p = ekf.YawRateParams()
    sigma = p.measurement_density / math.sqrt(DT)
    assert sigma == pytest.approx(0.05)
    yf = ekf.YawRateFilter(p)
    errors, raw = [], []
    for k in range(1000):
        t = k * DT
        true_rate = 0.4 * math.sin(2 * math.pi * 0.5 * t)
        y = true_rate + rng.normal(scale=sigma)
        yf.predict(DT)
        yf.update(y, DT)
        if t >= 1.0:
            errors.append(yf.rate - true_rate)
            raw.append(y - true_rate)
    rms = math.sqrt(np.mean(np.square(errors)))
    assert rms < YAW_RATE_RMS_MAX, rms
    assert rms < 0.7 * math.sqrt(np.mean(np.square(raw)))
    assert rms == pytest.approx(math.sqrt(yf.variance), rel=0.3)
    assert 0.0 < yf.last_gain < 1.0


def test_v4_mode_takes_gyro_z_from_the_yaw_rate_filter(rng):
    params = ekf.EkfParams(has_yaw_gyro=False)
    f, truth, worst = run_convergence(params, rng)
    assert f.yaw_rate_filter is not None
    assert np.all(worst < CONVERGED_TILT_DEG), worst
    # The relative yaw IMU ↔ foot stays right (kinematics + yaw-rate filter).
    rel_true = quat.multiply(quat.conjugate(truth.z), truth.q)
    rel_est = quat.multiply(quat.conjugate(f.foot_orientation), f.imu_orientation)
    assert (
        math.degrees(np.linalg.norm(quat.log(quat.multiply(rel_true, quat.conjugate(rel_est)))))
        < 0.5
    )
    # And the z rate used came from the filter, not from the (NaN) gyro.
    assert np.all(np.isfinite(f.imu_orientation))
    with pytest.raises(ValueError):
        ekf.OrientationEkf(ekf.EkfParams()).predict(np.array([0.0, 0.0, np.nan]), DT)


# --- (f) numerical hygiene -----------------------------------------------------------------

HYGIENE_STEPS = 10_000
# Eigenvalues of P may dip below zero only by round-off relative to its largest one.
PSD_RTOL = 1e-12
UNIT_TOL = 1e-12


def test_covariance_stays_symmetric_psd_and_quaternions_unit(rng):
    params = ekf.EkfParams()
    f = ekf.OrientationEkf(params)
    q_true, z_true = quat.IDENTITY.copy(), FOOT.copy()
    min_ratio = np.inf
    for k in range(HYGIENE_STEPS):
        omega = rng.normal(scale=1.0, size=3)
        q_true = quat.multiply(q_true, quat.exp(omega * DT))
        f.predict(omega + TRUE_BIAS + rng.normal(scale=0.005, size=3), DT)
        m = quat.multiply(quat.conjugate(z_true), q_true)
        fsr = FLAT_FSR if (k // 300) % 2 == 0 else np.array([0.0, 0.0, 1.0, 1.0])
        f.update(quat.multiply(m, quat.exp(rng.normal(scale=0.01, size=3))), fsr, DT)
        if k % 1000 == 999:  # a change of stance foot, located through kinematics
            f.switch_stance(quat.multiply(f.imu_orientation, quat.conjugate(m)))
        p = f.covariance
        assert np.array_equal(p, p.T)
        ev = np.linalg.eigvalsh(p)
        min_ratio = min(min_ratio, ev[0] / ev[-1])
        assert abs(np.linalg.norm(f.imu_orientation) - 1.0) < UNIT_TOL
        assert abs(np.linalg.norm(f.foot_orientation) - 1.0) < UNIT_TOL
    assert min_ratio > -PSD_RTOL, min_ratio
    assert np.all(np.isfinite(f.covariance))
    assert np.all(np.abs(f.gyro_bias - TRUE_BIAS) < 0.01)


def test_switch_stance_couples_the_new_foot_to_the_imu(rng):
    f, m = settled_filter(rng)
    p_before = f.covariance
    f.switch_stance(quat.multiply(f.imu_orientation, quat.conjugate(m)))
    p = f.covariance
    np.testing.assert_allclose(p[3:6, 0:3], p_before[0:3, 0:3])
    np.testing.assert_allclose(p[3:6, 6:9], p_before[0:3, 6:9])
    np.testing.assert_allclose(
        p[3:6, 3:6], p_before[0:3, 0:3] + ekf.EkfParams().stance_switch_std_rad ** 2 * np.eye(3)
    )
    f.switch_stance(FOOT, z_std_rad=0.1)
    p = f.covariance
    np.testing.assert_array_equal(p[3:6, 0:3], 0.0)
    np.testing.assert_allclose(p[3:6, 3:6], 0.01 * np.eye(3))


def test_bad_inputs_raise_with_what_is_allowed():
    f = ekf.OrientationEkf()
    with pytest.raises(ValueError, match="time step"):
        f.predict(np.zeros(3), 0.0)
    with pytest.raises(ValueError, match="4 FSR"):
        f.update(quat.IDENTITY, np.zeros(3), DT)
    with pytest.raises(ValueError, match="must be > 0"):
        ekf.EkfParams(kinematic_noise_density=0.0)
    with pytest.raises(ValueError, match="9×9"):
        ekf.OrientationEkf(P0=np.eye(8))
