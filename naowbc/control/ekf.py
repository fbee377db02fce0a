"""The paper's orientation EKF (Sec. V, eq. 31-37, appendix eq. 38-51; docs/design.md §5).

State
    ``q``  IMU orientation, world ← IMU (Hamilton ``[w, x, y, z]``,
    :mod:`naowbc.control.quaternion`);
    ``z``  stance-foot (sole) orientation, world ← foot;
    ``b``  gyro bias (rad/s, IMU frame).

Error state (9-D) ``δx = [δφ_q, δφ_z, δb]`` with *world-frame* (extrinsic) attitude errors::

    q = exp(δφ_q) ⊗ q̂,   z = exp(δφ_z) ⊗ ẑ                        (eq. 38)
    b = b̂ + δb                                                      (eq. 39)

Gyro model and prediction (our bias sign; the paper's appendix writes ``ω + b``)::

    ω_meas = ω_true + b + w_ω          (body rates, IMU frame)
    q̂⁻ = q̂⁺ ⊗ exp((ω_meas − b̂) Δt)    intrinsic: about the body axes     (eq. 31)
    ẑ⁻ = ẑ⁺,  b̂⁻ = b̂⁺                                                (eq. 32-33)

Linearizing ``q⁻ ⊗ q̂⁻⁻¹`` gives ``δφ_q⁻ = δφ_q − R[q̂] J_l(θ) Δt δb`` with
``θ = (ω_meas − b̂) Δt`` and ``J_l`` the SO(3) left Jacobian, so::

    F = [[I, 0, −R[q̂] J_l(θ) Δt], [0, I, 0], [0, 0, I]]           (eq. 36, 51)

which is eq. 36 with the sign flipped by our bias convention and exact to first order in
``δx`` (``J_l(θ) = I + O(|ω| Δt)``; eq. 36 itself is :func:`transition_matrix` with
``exact=False``). Process noise as in the paper::

    Q_k = F L Q_c Lᵀ Fᵀ Δt,   L = diag(R[q̂], I, I),
    Q_c = diag(σ_gyro² I, σ_foot² I, σ_bias_walk² I)

``Q_c`` holds continuous-time densities: a white noise of per-sample standard deviation
``s`` at period ``Δt`` has density ``σ = s √Δt``.

Observations (eq. 34-35)
    *s1, leg kinematics.* The encoders measure the IMU orientation in the stance-foot
    frame, ``m = z⁻¹ ⊗ q`` (foot ← IMU), not the paper's ``s1 = q ⊗ z⁻¹`` (which equals
    ``z ⊗ m ⊗ z⁻¹``, the same relative rotation with its axis expressed in the world, and
    would need the unknown ``z`` to be formed from ``m``). The innovation is the
    world-frame rotation vector ``y1 = log(ẑ ⊗ m ⊗ q̂⁻¹)``; with the true ``m``,
    ``ẑ ⊗ m ⊗ q̂⁻¹ = exp(−δφ_z) ⊗ exp(δφ_q)``, so ``H1 = [I, −I, 0]``. (Eq. 37's row
    ``[I, −R[q̂ ⊗ ẑ⁻¹], 0]`` is the Jacobian of ``log(s1 ⊗ ŝ1⁻¹)`` for a measured ``s1``
    that would not depend on ``ẑ``; ``tests/test_ekf.py`` checks both.)

    *s2, flat foot.* The sole normal ``n = R[z] e_z`` is parallel to the ground normal
    ``g`` (``e_z`` unless given). The yaw of ``z`` is unobservable from this, so only the
    two components of ``g × n`` orthogonal to ``g`` are observed, with measured value 0:
    ``h2 = B (g × n)``, ``B`` (2×3) an orthonormal basis of the plane ⊥ ``g``. For
    small errors ``g × n`` is the world-frame rotation vector of the foot's tilt (the
    roll/pitch part of ``log``), and ``H2 = B((g·n̂) I − n̂ gᵀ)`` on the ``δφ_z`` columns.

    ``R_k = R_c / Δt`` (paper), ``R_c = diag(σ_kin² I₃, σ_flat² I₂)``.

Update in the world frame (extrinsic): ``K = P Hᵀ (H P Hᵀ + R_k)⁻¹``, ``δx = K y``,
``q̂ ← exp(δφ_q) ⊗ q̂``, ``ẑ ← exp(δφ_z) ⊗ ẑ``, ``b̂ ← b̂ + δb``, and the Joseph form
``P ← (I − K H) P (I − K H)ᵀ + K R_k Kᵀ`` (then symmetrized).

FSR switch (paper Sec. V): when more than ``max_unloaded_cells`` (1) of the stance foot's
four FSR cells read at most ``fsr_zero_threshold_kg``, the foot is not flat and the foot
terms of ``Q_c`` (``σ_foot²``) and ``R_c`` (``σ_flat²``) are multiplied by
``not_flat_variance_factor``. The flag set by an update is used by the following predicts.

Robots without a yaw gyro (NAO V4): :class:`YawRateFilter` estimates the IMU-frame yaw
rate from a kinematic measurement and the EKF uses it as the gyro's z reading.

Two cores compute the filter steps, as for the WBOSC tick (:mod:`naowbc.control.controller`):
``python``, the functions of this module (the reference), and ``compiled`` (the default),
the same arithmetic of :meth:`OrientationEkf.predict` and :meth:`OrientationEkf.update` in
C++ (``cpp/ekf.cpp`` in ``naowbc._core``), equal to round-off
(``tests/test_compiled_ekf.py``). The class keeps the state, the input checks, the FSR
switch and the yaw-rate filter on both; ``core=`` or ``$NAOWBC_CORE`` chooses. No I/O.

Why this module is long (~550 lines): the filter's equations (eq. 31-51) are written out
with their Jacobians beside the code that uses them, so that they can be checked line by
line against the paper.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

import naowbc._core as _core
from naowbc.control import quaternion as quat
from naowbc.control.compiled import resolve_core

_E_Z = np.array([0.0, 0.0, 1.0])
_E_Z.setflags(write=False)
_I3 = np.eye(3)
_I3.setflags(write=False)
_I9 = np.eye(9)
_I9.setflags(write=False)

# Defaults, per-sample equivalents at the NAO's 100 Hz DCM rate in brackets.
# B-Human's InertialDataProvider: gyroDeviation = 0.03 °/s/√Hz (≈ 0.0052 rad/s per sample).
NAO_GYRO_NOISE_DENSITY = math.radians(0.03)


@dataclass(frozen=True)
class YawRateParams:
    """Noise of the 1-state yaw-rate filter (continuous-time densities).

    - ``yaw_acceleration_density`` (rad/s²/√Hz): the random-walk yaw rate,
      ``Q = σ² Δt``. 0.3 minimizes the RMS error on 0.25-1 Hz torso yaw oscillations of
      ±0.3-0.4 rad/s at the default measurement noise (steady-state gain 0.45, σ ≈ 0.033
      rad/s, 0.6× the raw noise). Tuning choice.
    - ``measurement_density`` (rad/s·√s): the kinematic yaw rate, ``R = σ²/Δt``;
      0.005 ⇔ 0.05 rad/s per sample at 100 Hz, the size of a finite-differenced 12-bit
      NAO encoder (0.088°) over 10 ms on a few leg joints. Tuning choice.
    """

    yaw_acceleration_density: float = 0.3
    measurement_density: float = 0.005

    def __post_init__(self) -> None:
        for name in ("yaw_acceleration_density", "measurement_density"):
            if not getattr(self, name) > 0.0:
                raise ValueError(f"YawRateParams.{name} = {getattr(self, name)!r}: must be > 0")


@dataclass(frozen=True)
class EkfParams:
    """EKF noise parameters (continuous-time densities, SI) and the FSR switch.

    - ``gyro_noise_density`` (rad/s/√Hz): white gyro noise ``w_ω``. Default 0.03 °/s/√Hz
      = 5.2e-4, B-Human's NAO tuning (InertialDataProvider ``gyroDeviation``), i.e.
      0.0052 rad/s per sample at 100 Hz.
    - ``gyro_bias_walk_density`` (rad/s/√s): bias random walk; 1e-4 lets the bias wander
      ~8e-4 rad/s in a minute (NAO gyro offsets drift with temperature). Tuning choice.
    - ``foot_process_density`` (rad/√s): world-frame random walk of a *flat* stance foot
      (carpet compliance, small rocking); 1e-3. Tuning choice.
    - ``kinematic_noise_density`` (rad·√s): leg-kinematics orientation noise of s1;
      1e-3 ⇔ 0.01 rad (0.57°) per sample at 100 Hz: six 12-bit encoders (0.088° each)
      plus backlash and link compliance. Tuning choice.
    - ``flat_foot_noise_density`` (rad·√s): the flat-foot pseudo-measurement s2;
      2e-3 ⇔ 0.02 rad (1.1°) per sample. Tuning choice.
    - ``fsr_zero_threshold_kg``: an FSR cell reading ≤ this counts as zero (unloaded);
      0.1 kg is above the NAO FSRs' unloaded offset noise. Tuning choice.
    - ``max_unloaded_cells``: the foot stays "flat" while at most this many of its four
      cells read zero (the paper: more than one zero ⇒ not flat).
    - ``not_flat_variance_factor``: multiplies ``σ_foot²`` and ``σ_flat²`` when the foot
      is not flat ("very high", paper); 1e6.
    - ``stance_switch_std_rad``: extra error of a new stance foot's orientation located
      through kinematics at :meth:`OrientationEkf.switch_stance`; one kinematic sample.
    - ``has_yaw_gyro``: False for NAO V4 (no z gyro): gyro z comes from
      :class:`YawRateFilter` with ``yaw_rate`` parameters.
    """

    gyro_noise_density: float = NAO_GYRO_NOISE_DENSITY
    gyro_bias_walk_density: float = 1e-4
    foot_process_density: float = 1e-3
    kinematic_noise_density: float = 1e-3
    flat_foot_noise_density: float = 2e-3
    fsr_zero_threshold_kg: float = 0.1
    max_unloaded_cells: int = 1
    not_flat_variance_factor: float = 1e6
    stance_switch_std_rad: float = 0.01
    has_yaw_gyro: bool = True
    yaw_rate: YawRateParams = field(default_factory=YawRateParams)

    def __post_init__(self) -> None:
        for name in (
            "gyro_noise_density",
            "gyro_bias_walk_density",
            "foot_process_density",
            "kinematic_noise_density",
            "flat_foot_noise_density",
            "stance_switch_std_rad",
        ):
            if not getattr(self, name) > 0.0:
                raise ValueError(f"EkfParams.{name} = {getattr(self, name)!r}: must be > 0")
        if not self.not_flat_variance_factor >= 1.0:
            raise ValueError(
                f"EkfParams.not_flat_variance_factor = {self.not_flat_variance_factor!r}: "
                "must be >= 1"
            )
        if not 0 <= self.max_unloaded_cells <= 3:
            raise ValueError(
                f"EkfParams.max_unloaded_cells = {self.max_unloaded_cells!r}: must be 0..3"
            )
        if not self.fsr_zero_threshold_kg >= 0.0:
            raise ValueError(
                f"EkfParams.fsr_zero_threshold_kg = {self.fsr_zero_threshold_kg!r}: must be >= 0"
            )


# --- pure functions of the filter (used by the class and checked by the tests) -------


def inject(
    q: np.ndarray, z: np.ndarray, b: np.ndarray, dx: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``x̂ ⊞ δx``: ``(exp(δφ_q) ⊗ q, exp(δφ_z) ⊗ z, b + δb)`` (eq. 38-39)."""
    return (
        quat.normalize(quat.multiply(quat.exp(dx[0:3]), q)),
        quat.normalize(quat.multiply(quat.exp(dx[3:6]), z)),
        b + dx[6:9],
    )


def state_error(
    q: np.ndarray,
    z: np.ndarray,
    b: np.ndarray,
    q_ref: np.ndarray,
    z_ref: np.ndarray,
    b_ref: np.ndarray,
) -> np.ndarray:
    """``x ⊟ x_ref`` = ``[log(q ⊗ q_ref⁻¹), log(z ⊗ z_ref⁻¹), b − b_ref]`` (world frame)."""
    return np.concatenate(
        (
            quat.log(quat.multiply(q, quat.conjugate(q_ref))),
            quat.log(quat.multiply(z, quat.conjugate(z_ref))),
            b - b_ref,
        )
    )


def predict_imu_orientation(
    q: np.ndarray, b: np.ndarray, gyro_rad_s: np.ndarray, dt_s: float
) -> np.ndarray:
    """``q ⊗ exp((ω_meas − b) Δt)`` (eq. 31, intrinsic; ``ω_meas = ω + b + w_ω``)."""
    return quat.normalize(quat.multiply(q, quat.exp((gyro_rad_s - b) * dt_s)))


def transition_matrix(
    q: np.ndarray, b: np.ndarray, gyro_rad_s: np.ndarray, dt_s: float, *, exact: bool = True
) -> np.ndarray:
    """``F`` of the error state (eq. 36 with our bias sign; eq. 51 ``F_k = e^{F_c Δt}``).

    ``exact=True``: ``F13 = −R[q̂] J_l((ω_meas − b̂) Δt) Δt``, the exact first-order map of
    :func:`predict_imu_orientation`. ``exact=False``: eq. 36 as printed (up to the sign),
    ``F13 = −R[q̂] Δt``; the two differ by ``≤ ½ |ω − b̂| Δt²``.
    """
    f = _I9.copy()
    r = quat.to_rotation_matrix(q)
    if exact:
        f[0:3, 6:9] = -(r @ quat.left_jacobian((gyro_rad_s - b) * dt_s)) * dt_s
    else:
        f[0:3, 6:9] = -r * dt_s
    return f


def kinematic_innovation(q: np.ndarray, z: np.ndarray, foot_imu_rotation: np.ndarray) -> np.ndarray:
    """``y1 = log(ẑ ⊗ m ⊗ q̂⁻¹)``, world frame, for the measured ``m = z⁻¹ ⊗ q`` (eq. 34)."""
    return quat.log(quat.multiply(quat.multiply(z, foot_imu_rotation), quat.conjugate(q)))


def _sole_normal(z: np.ndarray) -> np.ndarray:
    """``n = R[z] e_z``, the third column of eq. 30."""
    w, x, y, zz = z[0], z[1], z[2], z[3]
    return np.array([2 * (x * zz + y * w), 2 * (y * zz - x * w), 1 - 2 * (x * x + y * y)])


def _normal_plane_basis(g: np.ndarray) -> np.ndarray:
    """``B`` (2×3): orthonormal rows spanning the plane ⊥ unit ``g`` (``[e_x; e_y]`` for e_z)."""
    # Rows 0-1 of R(e_z → g)ᵀ, R the minimal rotation (Rodrigues with axis e_z × g).
    c = g[2]
    if c < -1.0 + 1e-12:
        return np.array([[1.0, 0.0, 0.0], [0.0, -1.0, 0.0]])
    k = 1.0 / (1.0 + c)
    x, y = g[0], g[1]
    return np.array(
        [
            [1.0 - k * x * x, -k * x * y, -x],
            [-k * x * y, 1.0 - k * y * y, -y],
        ]
    )


def flat_foot_prediction(z: np.ndarray, ground_normal: np.ndarray = _E_Z) -> np.ndarray:
    """``h2 = B (g × R[z] e_z)`` (eq. 35 without the unobservable yaw); measured value 0."""
    return _normal_plane_basis(ground_normal) @ quat.cross(ground_normal, _sole_normal(z))


def measurement_jacobian(z: np.ndarray, ground_normal: np.ndarray = _E_Z) -> np.ndarray:
    """``H`` (5×9): ``[[I, −I, 0], [0, B((g·n̂) I − n̂ gᵀ), 0]]`` (eq. 37 for s1 as measured)."""
    n = _sole_normal(z)
    h = np.zeros((5, 9))
    h[0:3, 0:3] = _I3
    h[0:3, 3:6] = -_I3
    h[3:5, 3:6] = _normal_plane_basis(ground_normal) @ (
        float(np.dot(ground_normal, n)) * _I3 - np.outer(n, ground_normal)
    )
    return h


def foot_is_flat(fsr_kg: np.ndarray, params: EkfParams) -> bool:
    """True while at most ``params.max_unloaded_cells`` FSR cells read ≤ the zero threshold."""
    fsr = np.asarray(fsr_kg, dtype=float)
    if fsr.shape != (4,):
        raise ValueError(f"fsr_stance_kg has shape {fsr.shape}: one foot's 4 FSR cells, (4,)")
    return int(np.count_nonzero(fsr <= params.fsr_zero_threshold_kg)) <= params.max_unloaded_cells


# --- filters --------------------------------------------------------------------------


class YawRateFilter:
    """1-state Kalman filter of the IMU-frame yaw rate (robots without a yaw gyro).

    1-state Kalman filter of the IMU-frame yaw rate ``r`` (rad/s) for robots without a
    yaw gyro (NAO V4).

    Model: random walk ``r_{k+1} = r_k + w``, ``w ~ N(0, σ_a² Δt)``; measurement
    ``y = r + v``, ``v ~ N(0, σ_m² / Δt)``, where ``y`` is the kinematic yaw rate: the z
    component (IMU frame) of the IMU's angular velocity relative to the stance foot, from
    the leg Jacobian and joint velocities. A flat stance foot does not rotate, so that
    relative rate is the absolute one.
    """

    def __init__(
        self, params: YawRateParams | None = None, rate0: float = 0.0, variance0: float = 1.0
    ) -> None:
        self.params = params or YawRateParams()
        if not variance0 > 0.0:
            raise ValueError(f"variance0 = {variance0!r}: must be > 0")
        self._rate = float(rate0)
        self._var = float(variance0)
        self._gain = 0.0

    @property
    def rate(self) -> float:
        """The yaw-rate estimate ``r``, rad/s."""
        return self._rate

    @property
    def variance(self) -> float:
        """The variance ``P`` of the yaw-rate estimate, (rad/s)²."""
        return self._var

    @property
    def last_gain(self) -> float:
        """The Kalman gain of the last update."""
        return self._gain

    def predict(self, dt_s: float) -> None:
        """``P ← P + σ_a² Δt`` (the rate estimate is held)."""
        _check_dt(dt_s)
        self._var += self.params.yaw_acceleration_density**2 * dt_s

    def update(self, measured_rate_rad_s: float, dt_s: float) -> None:
        """Scalar Kalman update with ``R = σ_m² / Δt``."""
        _check_dt(dt_s)
        r = self.params.measurement_density**2 / dt_s
        k = self._var / (self._var + r)
        self._rate += k * (float(measured_rate_rad_s) - self._rate)
        self._var = (1.0 - k) ** 2 * self._var + k * k * r  # Joseph form
        self._gain = k


class OrientationEkf:
    """The paper's orientation EKF (see the module docstring for every equation).

    ``q0`` (world ← IMU) and ``z0`` (world ← stance foot) are ``[w, x, y, z]``; ``b0`` is
    the gyro bias (rad/s, IMU frame, ``ω_meas = ω + b + noise``); ``P0`` the 9×9 error
    covariance of ``[δφ_q, δφ_z, δb]`` (world-frame attitude errors). Defaults: identity
    orientations, zero bias and ``P0 = diag(0.2² I, 0.2² I, 0.05² I)``. ``core``:
    ``compiled`` or ``python``, who does the arithmetic of :meth:`predict` and
    :meth:`update` (module docstring); None: :func:`~naowbc.control.compiled.default_core`.
    """

    def __init__(
        self,
        params: EkfParams | None = None,
        q0: np.ndarray | None = None,
        z0: np.ndarray | None = None,
        b0: np.ndarray | None = None,
        P0: np.ndarray | None = None,
        *,
        core: str | None = None,
    ) -> None:
        self.params = params or EkfParams()
        self.core = resolve_core(core)
        self._q = quat.normalize(quat.IDENTITY if q0 is None else np.asarray(q0, dtype=float))
        self._z = quat.normalize(quat.IDENTITY if z0 is None else np.asarray(z0, dtype=float))
        self._b = np.zeros(3) if b0 is None else np.array(b0, dtype=float).reshape(3)
        if P0 is None:
            P0 = np.diag([0.2**2] * 6 + [0.05**2] * 3)
        p0 = np.array(P0, dtype=float)
        if p0.shape != (9, 9) or not np.allclose(p0, p0.T) or np.linalg.eigvalsh(p0)[0] < 0:
            raise ValueError("P0 must be a symmetric positive semi-definite 9×9 matrix")
        self._p = 0.5 * (p0 + p0.T)
        self._flat = True
        self._gain: np.ndarray | None = None
        self._innovation: np.ndarray | None = None
        self._innovation_cov: np.ndarray | None = None
        self._yaw = None if self.params.has_yaw_gyro else YawRateFilter(self.params.yaw_rate)

    @classmethod
    def from_kinematics(
        cls,
        params: EkfParams | None,
        q0: np.ndarray,
        foot_imu_rotation: np.ndarray,
        b0: np.ndarray | None = None,
        attitude_std_rad: float = 0.2,
        bias_std_rad_s: float = 0.05,
        *,
        core: str | None = None,
    ) -> OrientationEkf:
        """Start from an IMU guess ``q0`` and place the stance foot through kinematics.

        Start from an IMU guess ``q0`` and place the stance foot through kinematics:
        ``z0 = q0 ⊗ m⁻¹``. Then ``δφ_z = δφ_q`` + kinematic error, so the prior couples
        them: ``P_qq = P_qz = σ_a² I``, ``P_zz = (σ_a² + σ_switch²) I``, ``P_bb = σ_b² I``.
        """
        params = params or EkfParams()
        z0 = quat.multiply(q0, quat.conjugate(quat.normalize(foot_imu_rotation)))
        sa2, ss2 = attitude_std_rad**2, params.stance_switch_std_rad**2
        p0 = np.zeros((9, 9))
        p0[0:6, 0:6] = np.kron(np.ones((2, 2)), sa2 * _I3)
        p0[3:6, 3:6] += ss2 * _I3
        p0[6:9, 6:9] = bias_std_rad_s**2 * _I3
        return cls(params, q0, z0, b0, p0, core=core)

    # --- read-only views --------------------------------------------------------------

    @property
    def imu_orientation(self) -> np.ndarray:
        """``q̂`` (world ← IMU), ``[w, x, y, z]``."""
        return self._q.copy()

    @property
    def foot_orientation(self) -> np.ndarray:
        """``ẑ`` (world ← stance foot), ``[w, x, y, z]``."""
        return self._z.copy()

    @property
    def gyro_bias(self) -> np.ndarray:
        """``b̂`` (rad/s, IMU frame; ``ω_meas = ω + b + noise``)."""
        return self._b.copy()

    @property
    def covariance(self) -> np.ndarray:
        """``P`` of ``[δφ_q, δφ_z, δb]`` (9×9)."""
        return self._p.copy()

    @property
    def last_gain(self) -> np.ndarray | None:
        """``K`` (9×5) of the last update; columns ``[y1 (3), y2 (2)]``; None before one."""
        return None if self._gain is None else self._gain.copy()

    @property
    def last_innovation(self) -> np.ndarray | None:
        """``[y1, y2]`` (5,) of the last update."""
        return None if self._innovation is None else self._innovation.copy()

    @property
    def last_innovation_covariance(self) -> np.ndarray | None:
        """``S = H P⁻ Hᵀ + R_k`` (5×5) of the last update."""
        return None if self._innovation_cov is None else self._innovation_cov.copy()

    @property
    def foot_flat(self) -> bool:
        """The FSR verdict of the last update (True before any)."""
        return self._flat

    @property
    def yaw_rate_filter(self) -> YawRateFilter | None:
        """The yaw-rate filter when ``has_yaw_gyro`` is False, else None."""
        return self._yaw

    # --- filter steps -------------------------------------------------------------------

    def predict(
        self,
        gyro_rad_s: np.ndarray,
        dt_s: float,
        kinematic_yaw_rate_rad_s: float | None = None,
    ) -> None:
        """Propagate over ``dt_s`` with the gyro reading ``ω_meas`` (rad/s, IMU frame).

        ``q̂ ← q̂ ⊗ exp((ω_meas − b̂) Δt)`` (eq. 31), ``ẑ, b̂`` held (eq. 32-33),
        ``P ← F P Fᵀ + F L Q_c Lᵀ Fᵀ Δt`` (eq. 36). Without a yaw gyro
        (``has_yaw_gyro=False``) ``gyro_rad_s`` may have 2 entries or a NaN z: the
        :class:`YawRateFilter` is predicted, updated with ``kinematic_yaw_rate_rad_s`` when
        given, and its rate replaces gyro z, with density ``√(P_r Δt)`` in ``Q_c``.
        ``kinematic_yaw_rate_rad_s`` is ignored when the robot has a yaw gyro.
        """
        _check_dt(dt_s)
        p = self.params
        g = np.asarray(gyro_rad_s, dtype=float)
        gyro_var = np.full(3, p.gyro_noise_density**2)
        if self._yaw is None:
            if g.shape != (3,) or not np.isfinite(g).all():
                raise ValueError(f"gyro_rad_s = {g!r}: expected 3 finite rates (rad/s)")
        else:
            if g.shape not in ((2,), (3,)) or not np.all(np.isfinite(g[:2])):
                raise ValueError(f"gyro_rad_s = {g!r}: expected finite x, y rates (rad/s)")
            self._yaw.predict(dt_s)
            if kinematic_yaw_rate_rad_s is not None:
                self._yaw.update(kinematic_yaw_rate_rad_s, dt_s)
            g = np.array([g[0], g[1], self._yaw.rate])
            gyro_var[2] = self._yaw.variance * dt_s
        foot_var = p.foot_process_density**2 * (1.0 if self._flat else p.not_flat_variance_factor)
        bias_var = p.gyro_bias_walk_density**2
        if self.core == "compiled":  # the arithmetic below, in C++ (cpp/ekf.cpp ekf_predict)
            self._q, self._p = _core.ekf_predict(
                self._q, self._b, self._p, g, gyro_var, foot_var, bias_var, dt_s
            )
            return
        f = transition_matrix(self._q, self._b, g, dt_s)
        r = quat.to_rotation_matrix(self._q)
        g_c = np.zeros((9, 9))  # L Q_c Lᵀ
        g_c[0:3, 0:3] = (r * gyro_var) @ r.T
        g_c[3:6, 3:6] = foot_var * _I3
        g_c[6:9, 6:9] = bias_var * _I3
        pp = f @ (self._p + g_c * dt_s) @ f.T  # F P Fᵀ + F L Q_c Lᵀ Fᵀ Δt
        self._p = 0.5 * (pp + pp.T)
        self._q = predict_imu_orientation(self._q, self._b, g, dt_s)

    def update(
        self,
        foot_imu_rotation_measured: np.ndarray,
        fsr_stance_kg: np.ndarray,
        dt_s: float,
        *,
        ground_normal: np.ndarray | None = None,
    ) -> None:
        """Correct with leg kinematics (s1) and the flat-foot pseudo-measurement (s2).

        ``foot_imu_rotation_measured`` is ``m`` = the IMU orientation in the stance-foot
        frame (foot ← IMU) from the joint encoders; ``fsr_stance_kg`` the stance foot's four
        FSR cells (kg); ``ground_normal`` the world-frame unit normal of the ground under
        the foot (default ``e_z``). ``R_k = R_c / Δt``; the foot terms are inflated by
        ``not_flat_variance_factor`` when :func:`foot_is_flat` says no.
        """
        _check_dt(dt_s)
        p = self.params
        self._flat = foot_is_flat(fsr_stance_kg, p)
        gn = _E_Z if ground_normal is None else _unit_vector(ground_normal, "ground_normal")
        kinematic_var = p.kinematic_noise_density**2
        flat_var = p.flat_foot_noise_density**2 * (
            1.0 if self._flat else p.not_flat_variance_factor
        )
        if self.core == "compiled":  # the arithmetic below, in C++ (cpp/ekf.cpp ekf_update)
            m = np.asarray(foot_imu_rotation_measured, dtype=float)
            (self._q, self._z, self._b, self._p, self._gain, self._innovation,
             self._innovation_cov) = _core.ekf_update(
                self._q, self._z, self._b, self._p, m, gn, kinematic_var, flat_var, dt_s
            )  # fmt: skip
            return
        m = quat.normalize(np.asarray(foot_imu_rotation_measured, dtype=float))
        y = np.concatenate(
            (kinematic_innovation(self._q, self._z, m), -flat_foot_prediction(self._z, gn))
        )
        h = measurement_jacobian(self._z, gn)
        r_k = np.diag([kinematic_var] * 3 + [flat_var] * 2) / dt_s
        pht = self._p @ h.T
        s = h @ pht + r_k
        k = np.linalg.solve(s, pht.T).T  # S symmetric
        dx = k @ y
        ikh = _I9 - k @ h
        pp = ikh @ self._p @ ikh.T + (k * np.diag(r_k)) @ k.T  # Joseph form (R_k diagonal)
        self._p = 0.5 * (pp + pp.T)
        self._q, self._z, self._b = inject(self._q, self._z, self._b, dx)
        self._gain, self._innovation, self._innovation_cov = k, y, s

    def switch_stance(self, z_new: np.ndarray, z_std_rad: float | None = None) -> None:
        """Make another foot the stance foot, with orientation ``z_new`` (world ← foot).

        ``z_std_rad=None`` (usual): ``z_new`` was located from the current estimate through
        kinematics, ``z_new = q̂ ⊗ m_new⁻¹``, so ``δφ_z = δφ_q`` + kinematic error: the z
        rows/columns of ``P`` copy those of q and ``P_zz = P_qq + σ_switch² I``. Otherwise
        ``z_new`` is independent of the rest with isotropic standard deviation
        ``z_std_rad``.
        """
        self._z = quat.normalize(np.asarray(z_new, dtype=float))
        pp = self._p.copy()
        if z_std_rad is None:
            pp[3:6, :] = pp[0:3, :]
            pp[:, 3:6] = pp[:, 0:3]
            pp[3:6, 3:6] += self.params.stance_switch_std_rad**2 * _I3
        else:
            if not z_std_rad > 0.0:
                raise ValueError(f"z_std_rad = {z_std_rad!r}: must be > 0 (or None)")
            pp[3:6, :] = 0.0
            pp[:, 3:6] = 0.0
            pp[3:6, 3:6] = z_std_rad**2 * _I3
        self._p = 0.5 * (pp + pp.T)


def _check_dt(dt_s: float) -> None:
    if not (dt_s > 0.0 and math.isfinite(dt_s)):
        raise ValueError(f"dt_s = {dt_s!r}: the time step must be finite and > 0 (s)")


def _unit_vector(v: np.ndarray, name: str) -> np.ndarray:
    v = np.asarray(v, dtype=float)
    n = float(np.linalg.norm(v)) if v.shape == (3,) else 0.0
    if not (n > 0.0 and math.isfinite(n)):
        raise ValueError(f"{name} = {v!r}: expected a finite non-zero 3-vector")
    return v / n
