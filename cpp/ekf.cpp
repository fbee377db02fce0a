// The compiled orientation EKF (issue 14): the arithmetic of OrientationEkf.predict and
// OrientationEkf.update (naowbc/control/ekf.py, which stays the reference and states the
// equations, eq. 31-51 of the paper) in C++ on fixed-size Eigen matrices, bound with
// nanobind into naowbc._core.
//
// Only the arithmetic is here: the Python class keeps the state, the parameter checks,
// the FSR switch and the yaw-rate filter of a robot without a yaw gyro, and passes the
// variances they decide. Every function mirrors a Python function of ekf.py or
// quaternion.py (the comments name it), with the same formulas and the same small-angle
// branches, so both agree to round-off (tests/test_compiled_ekf.py).
//
// Quaternions are Hamilton [w, x, y, z] as in naowbc.control.quaternion; the matrices are
// row-major so that their numpy copies are C-contiguous like the Python EKF's.

#include <nanobind/eigen/dense.h>
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>
#include <string>

namespace nb = nanobind;

namespace {

using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;  // a quaternion [w, x, y, z]
using Vec5 = Eigen::Matrix<double, 5, 1>;
using Vec9 = Eigen::Matrix<double, 9, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat23 = Eigen::Matrix<double, 2, 3>;
using Mat5 = Eigen::Matrix<double, 5, 5, Eigen::RowMajor>;
using Mat9 = Eigen::Matrix<double, 9, 9, Eigen::RowMajor>;
using Mat59 = Eigen::Matrix<double, 5, 9, Eigen::RowMajor>;
using Mat95 = Eigen::Matrix<double, 9, 5, Eigen::RowMajor>;

// quaternion._SMALL_ANGLE: below it exp/log/left_jacobian use their Taylor series.
constexpr double SMALL_ANGLE = 1e-4;

// ------------------------------------------------------------------ quaternion.py
Vec4 multiply(const Vec4& p, const Vec4& q) {  // p ⊗ q (Hamilton)
  const double pw = p(0), px = p(1), py = p(2), pz = p(3);
  const double qw = q(0), qx = q(1), qy = q(2), qz = q(3);
  return Vec4(pw * qw - px * qx - py * qy - pz * qz, pw * qx + px * qw + py * qz - pz * qy,
              pw * qy - px * qz + py * qw + pz * qx, pw * qz + px * qy - py * qx + pz * qw);
}

Vec4 conjugate(const Vec4& q) { return Vec4(q(0), -q(1), -q(2), -q(3)); }

Vec4 normalize(const Vec4& q) {  // q / |q|, the sign kept
  const double n = std::sqrt(q.dot(q));
  if (!(n > 0.0) || !std::isfinite(n))
    throw std::invalid_argument(
        "cannot normalize quaternion: its norm must be finite and > 0");
  return q / n;
}

Vec4 quat_exp(const Vec3& v) {  // rotation vector → unit quaternion
  const double theta2 = v.dot(v);
  const double theta = std::sqrt(theta2);
  double w, k;
  if (theta < SMALL_ANGLE) {  // cos(θ/2) ≈ 1 − θ²/8 + θ⁴/384, sin(θ/2)/θ ≈ 1/2 − θ²/48
    w = 1.0 - theta2 / 8.0 + theta2 * theta2 / 384.0;
    k = 0.5 - theta2 / 48.0;
  } else {
    w = std::cos(0.5 * theta);
    k = std::sin(0.5 * theta) / theta;
  }
  return Vec4(w, k * v(0), k * v(1), k * v(2));
}

Vec3 quat_log(const Vec4& q) {  // unit quaternion → rotation vector, angle in [0, π]
  double w = q(0);
  Vec3 vec = q.tail<3>();
  if (w < 0.0) {  // q and −q are the same rotation; −q is the shorter way round
    w = -w;
    vec = -vec;
  }
  const double n = std::sqrt(vec.dot(vec));
  const double k = n < SMALL_ANGLE ? (2.0 / w) * (1.0 - n * n / (3.0 * w * w))
                                   : 2.0 * std::atan2(n, w) / n;
  return k * vec;
}

Vec3 cross(const Vec3& a, const Vec3& b) {
  return Vec3(a(1) * b(2) - a(2) * b(1), a(2) * b(0) - a(0) * b(2), a(0) * b(1) - a(1) * b(0));
}

Mat3 rotation_matrix(const Vec4& q) {  // R[q] (eq. 30, its row-2 typo corrected)
  const double w = q(0), x = q(1), y = q(2), z = q(3);
  Mat3 r;
  r << 1 - 2 * y * y - 2 * z * z, 2 * x * y - 2 * z * w, 2 * x * z + 2 * y * w,
      2 * x * y + 2 * z * w, 1 - 2 * x * x - 2 * z * z, 2 * y * z - 2 * x * w,
      2 * x * z - 2 * y * w, 2 * y * z + 2 * x * w, 1 - 2 * x * x - 2 * y * y;
  return r;
}

Mat3 skew(const Vec3& v) {
  Mat3 k;
  k << 0.0, -v(2), v(1), v(2), 0.0, -v(0), -v(1), v(0), 0.0;
  return k;
}

// J_l(v) = I + (1 − cos θ)/θ² [v]× + (θ − sin θ)/θ³ [v]×²
Mat3 left_jacobian(const Vec3& v) {
  const double theta2 = v.dot(v);
  const double theta = std::sqrt(theta2);
  double a, b;
  if (theta < SMALL_ANGLE) {
    a = 0.5 - theta2 / 24.0;
    b = 1.0 / 6.0 - theta2 / 120.0;
  } else {
    a = (1.0 - std::cos(theta)) / theta2;
    b = (theta - std::sin(theta)) / (theta2 * theta);
  }
  const Mat3 k = skew(v);
  return Mat3::Identity() + a * k + b * (k * k);
}

// One call's results in one heap block, which its numpy arrays view (writable, as the
// reference's fresh arrays): nanobind would copy each small Eigen result through numpy
// (~1 µs an array, more than the arithmetic).
template <typename Out>
nb::capsule owner_of(Out* out) {
  return nb::capsule(out, [](void* p) noexcept { delete static_cast<Out*>(p); });
}

template <typename M>
nb::object array_of(M& m, nb::handle owner) {
  if constexpr (M::ColsAtCompileTime == 1) {
    size_t shape[1] = {static_cast<size_t>(m.size())};
    return nb::cast(nb::ndarray<nb::numpy, double>(m.data(), 1, shape, owner));
  } else {
    static_assert(M::IsRowMajor, "numpy's C order");
    size_t shape[2] = {static_cast<size_t>(m.rows()), static_cast<size_t>(m.cols())};
    return nb::cast(nb::ndarray<nb::numpy, double>(m.data(), 2, shape, owner));
  }
}

// ------------------------------------------------------------------------ ekf.py
Vec3 sole_normal(const Vec4& z) {  // _sole_normal: n = R[z] e_z
  const double w = z(0), x = z(1), y = z(2), zz = z(3);
  return Vec3(2 * (x * zz + y * w), 2 * (y * zz - x * w), 1 - 2 * (x * x + y * y));
}

Mat23 normal_plane_basis(const Vec3& g) {  // _normal_plane_basis: B (2×3), rows ⊥ g
  Mat23 basis;
  const double c = g(2);
  if (c < -1.0 + 1e-12) {
    basis << 1.0, 0.0, 0.0, 0.0, -1.0, 0.0;
    return basis;
  }
  const double k = 1.0 / (1.0 + c);
  const double x = g(0), y = g(1);
  basis << 1.0 - k * x * x, -k * x * y, -x, -k * x * y, 1.0 - k * y * y, -y;
  return basis;
}

// OrientationEkf.predict after its checks and the yaw-rate filter: θ = (ω_meas − b̂) Δt,
//   F = [[I, 0, −R[q̂] J_l(θ) Δt], [0, I, 0], [0, 0, I]]                 (eq. 36, 51)
//   P ← F (P + L Q_c Lᵀ Δt) Fᵀ (symmetrized),  L Q_c Lᵀ = diag(R diag(σ_ω²) Rᵀ,
//       σ_foot² I, σ_bias² I),  q̂ ← q̂ ⊗ exp(θ)                            (eq. 31)
// gyro_var = σ_ω² per axis, foot_var = σ_foot² (FSR switch applied), bias_var = σ_bias².
nb::tuple ekf_predict(const Vec4& q, const Vec3& b, const Mat9& p, const Vec3& gyro,
                      const Vec3& gyro_var, double foot_var, double bias_var, double dt) {
  const Vec3 theta = (gyro - b) * dt;
  const Mat3 r = rotation_matrix(q);
  Mat9 f = Mat9::Identity();  // transition_matrix(exact=True)
  f.block<3, 3>(0, 6) = -(r * left_jacobian(theta)) * dt;
  Mat9 g_c = Mat9::Zero();  // L Q_c Lᵀ
  g_c.block<3, 3>(0, 0) = (r * gyro_var.asDiagonal()) * r.transpose();
  g_c.block<3, 3>(3, 3) = foot_var * Mat3::Identity();
  g_c.block<3, 3>(6, 6) = bias_var * Mat3::Identity();
  const Mat9 pp = f * (p + g_c * dt) * f.transpose();
  struct Out {
    Vec4 q;
    Mat9 p;
  };
  auto* out = new Out{normalize(multiply(q, quat_exp(theta))),  // predict_imu_orientation
                      0.5 * (pp + pp.transpose())};
  nb::capsule owner = owner_of(out);
  return nb::make_tuple(array_of(out->q, owner), array_of(out->p, owner));
}

// OrientationEkf.update after its checks and the FSR switch, with m (foot ← IMU):
//   y = [log(ẑ ⊗ m ⊗ q̂⁻¹), −B (g × n̂)],  H = [[I, −I, 0], [0, B((g·n̂) I − n̂ gᵀ), 0]],
//   R_k = diag(σ_kin² I₃, σ_flat² I₂) / Δt,  S = H P Hᵀ + R_k,  K = P Hᵀ S⁻¹,
//   P ← (I − K H) P (I − K H)ᵀ + K R_k Kᵀ (Joseph form, symmetrized),  x̂ ← x̂ ⊞ K y.
// Returns (q̂, ẑ, b̂, P, K, y, S).
nb::tuple ekf_update(const Vec4& q, const Vec4& z, const Vec3& b, const Mat9& p,
                     const Vec4& foot_imu_rotation, const Vec3& ground_normal,
                     double kinematic_var, double flat_var, double dt) {
  const Vec4 m = normalize(foot_imu_rotation);
  const Vec3& g = ground_normal;
  const Mat23 basis = normal_plane_basis(g);
  const Vec3 n = sole_normal(z);
  Vec5 y;
  y.head<3>() = quat_log(multiply(multiply(z, m), conjugate(q)));  // kinematic_innovation
  y.tail<2>() = -(basis * cross(g, n));                              // −flat_foot_prediction
  Mat59 h = Mat59::Zero();  // measurement_jacobian
  h.block<3, 3>(0, 0) = Mat3::Identity();
  h.block<3, 3>(0, 3) = -Mat3::Identity();
  h.block<2, 3>(3, 3) = basis * (g.dot(n) * Mat3::Identity() - n * g.transpose());
  Vec5 r_k;
  r_k << kinematic_var, kinematic_var, kinematic_var, flat_var, flat_var;
  r_k /= dt;
  const Mat95 pht = p * h.transpose();
  Mat5 s = h * pht;
  s.diagonal() += r_k;
  // LU with partial pivoting, as numpy.linalg.solve (LAPACK gesv) in the reference
  const Mat95 k = s.partialPivLu().solve(pht.transpose()).transpose();
  const Vec9 dx = k * y;
  const Mat9 ikh = Mat9::Identity() - k * h;
  const Mat9 pp = ikh * p * ikh.transpose() + (k * r_k.asDiagonal()) * k.transpose();
  struct Out {
    Vec4 q, z;
    Vec3 b;
    Mat9 p;
    Mat95 k;
    Vec5 y;
    Mat5 s;
  };
  // inject: x̂ ⊞ δx (eq. 38-39)
  auto* out = new Out{normalize(multiply(quat_exp(dx.segment<3>(0)), q)),
                      normalize(multiply(quat_exp(dx.segment<3>(3)), z)),
                      b + dx.segment<3>(6),
                      0.5 * (pp + pp.transpose()),
                      k,
                      y,
                      s};
  nb::capsule owner = owner_of(out);
  return nb::make_tuple(array_of(out->q, owner), array_of(out->z, owner),
                        array_of(out->b, owner), array_of(out->p, owner),
                        array_of(out->k, owner), array_of(out->y, owner),
                        array_of(out->s, owner));
}

}  // namespace

namespace naowbc {

void bind_ekf(nb::module_& m) {
  m.def("ekf_predict", &ekf_predict, nb::arg("q"), nb::arg("b"), nb::arg("p"),
        nb::arg("gyro"), nb::arg("gyro_var"), nb::arg("foot_var"), nb::arg("bias_var"),
        nb::arg("dt"));
  m.def("ekf_update", &ekf_update, nb::arg("q"), nb::arg("z"), nb::arg("b"), nb::arg("p"),
        nb::arg("foot_imu_rotation"), nb::arg("ground_normal"), nb::arg("kinematic_var"),
        nb::arg("flat_var"), nb::arg("dt"));
}

}  // namespace naowbc
