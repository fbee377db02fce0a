// The compiled WBOSC core (issue 14): one tick's rigid-body quantities, contact model,
// built-in task terms and prioritized recursion in C++, on Pinocchio's header-only
// algorithms, bound with nanobind.
//
// This file: the contact model, the tasks, the recursion and the bindings (Eigen only);
// cpp/model.cpp: the rigid-body quantities (Pinocchio). Every function mirrors a Python
// function that stays the reference and states the equations (naowbc/control/
// robot_state.py, contact.py, tasks.py, wbosc.py, controller.py); the comments name it.
// tests/test_compiled_core.py checks both give the same quantities to round-off.
//
// The Pinocchio model is rebuilt from the Python pin.Model's arrays (joint types,
// parents, placements, inertias, the sole frames), so nothing of the two bindings'
// binaries has to match: only Pinocchio's headers are used (no libpinocchio is linked).

#include <nanobind/eigen/dense.h>
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "model.hpp"

namespace nb = nanobind;

namespace naowbc {
void bind_ekf(nb::module_& m);    // cpp/ekf.cpp: the compiled orientation EKF
void bind_plant(nb::module_& m);  // cpp/plant.cpp: the emulated NAO's contact solve
}  // namespace naowbc

using naowbc::Core;
using naowbc::Mat;
using naowbc::Mat3;
using naowbc::RMat;
using naowbc::State;
using naowbc::Vec;
using naowbc::Vec3;
using VRef = nb::DRef<const Eigen::VectorXd>;

namespace {

// The tolerances of naowbc.control.contact and naowbc.control.wbosc (same meaning there).
constexpr double PHI_RANK_RTOL = 1e-9;
constexpr double CONTACT_RANK_RTOL = 1e-9;
constexpr double LEVEL_RANK_RTOL = 1e-9;

// Task kinds (naowbc.control.compiled.TaskKind).
enum Kind { COM_HEIGHT = 0, CAPTURE_POINT = 1, CAM = 2, FOOT_POSE = 3, POSTURE = 4, EXTERNAL = 5 };

struct DivergenceError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
struct LinAlgError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The Cholesky factor and triangular inverse of the small matrices of a tick (Φ of na ≈ 22
// rows, the contact and task Gram matrices of 6-12) by plain loops on contiguous rows: at
// these sizes Eigen's blocked LLT and triangular solve cost more in dispatch and copies
// than in arithmetic. The same algorithms (column-by-column Cholesky, as Eigen's
// unblocked LLT; forward substitution), so the same results to round-off.

// x · y over n contiguous entries in four interleaved partial sums: a single sum is one
// chain of dependent additions (IEEE order forbids the compiler to split it), four run
// side by side.
double dot(const double* x, const double* y, Eigen::Index n) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  Eigen::Index k = 0;
  for (; k + 4 <= n; k += 4) {
    s0 += x[k] * y[k];
    s1 += x[k + 1] * y[k + 1];
    s2 += x[k + 2] * y[k + 2];
    s3 += x[k + 3] * y[k + 3];
  }
  for (; k < n; ++k) s0 += x[k] * y[k];
  return (s0 + s1) + (s2 + s3);
}

// A = L Lᵀ: L (lower, zero above), or false when a pivot is not positive (LLT's failure).
bool cholesky(const Eigen::Ref<const RMat>& a, RMat& lower) {
  const Eigen::Index n = a.rows();
  lower = a;
  for (Eigen::Index j = 0; j < n; ++j) {
    double* row_j = lower.row(j).data();
    double d = row_j[j] - dot(row_j, row_j, j);
    if (!(d > 0.0)) return false;
    d = std::sqrt(d);
    row_j[j] = d;
    for (Eigen::Index i = j + 1; i < n; ++i) {
      double* row_i = lower.row(i).data();
      row_i[j] = (row_i[j] - dot(row_i, row_j, j)) / d;
    }
  }
  lower.triangularView<Eigen::StrictlyUpper>().setZero();
  return true;
}

// L⁻¹ (lower) of a lower-triangular L, row by row: row i of L⁻¹ is
// −(Σ_{k<i} L_ik (L⁻¹)_k) / L_ii on its first i entries and 1/L_ii on the diagonal.
RMat lower_inverse(const Eigen::Ref<const RMat>& lower) {
  const Eigen::Index n = lower.rows();
  RMat inv = RMat::Zero(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    double* out = inv.row(i).data();
    for (Eigen::Index k = 0; k < i; ++k) {
      const double l_ik = lower(i, k);
      const double* row_k = inv.row(k).data();
      for (Eigen::Index j = 0; j <= k; ++j) out[j] += l_ik * row_k[j];
    }
    const double pivot = 1.0 / lower(i, i);
    for (Eigen::Index j = 0; j < i; ++j) out[j] *= -pivot;
    out[i] = pivot;
  }
  return inv;
}

// ------------------------------------------------------------------------ contact model
// contact_dynamics / _factor_phi / hold_joints (contact.py).
struct Contact {
  std::vector<int> feet;
  std::vector<int> held;  // ascending
  RMat jacobian;          // J_c (m, nv)
  Vec drift;              // γ_c
  RMat inertia;           // Λ_c
  RMat jbar;              // J̄_c (nv, m)
  RMat p;                 // P = N_c A⁻¹
  Vec w;                  // P h + J̄_c γ_c
  // row-major: the tick's result moves them out. B⁺ = L⁻¹ is left empty in single support
  // with no joint held (lower()): the recursion solves with L, the result inverts it
  // only when viewed
  RMat factor, factor_pinv;

  bool lower() const { return feet.size() == 1 && held.empty(); }

  Vec acceleration(const Vec& tau) const {
    const Eigen::Index na = p.cols() - 6;
    return p.rightCols(na) * tau - w;
  }
};

// at most `rank` (nv − rank J_c) eigenvalues are kept in double support (_factor_phi)
void factor_phi(const Eigen::Ref<const RMat>& phi, size_t n_feet, const std::vector<int>& held,
                Eigen::Index rank, RMat& factor, RMat& factor_pinv) {
  const Eigen::Index na = phi.rows();
  if (n_feet == 1 && held.empty()) {  // B = L, B⁺ = L⁻¹ (the branch below, all joints free)
    if (!cholesky(phi, factor)) throw LinAlgError("Φ is not positive definite in single support");
    factor_pinv.resize(0, na);  // L⁻¹, formed only when viewed (Contact::factor_pinv)
    return;
  }
  if (n_feet == 1) {
    std::vector<int> free;
    for (int i = 0; i < na; ++i)
      if (!std::binary_search(held.begin(), held.end(), i)) free.push_back(i);
    const Eigen::Index nf = static_cast<Eigen::Index>(free.size());
    Mat block(nf, nf);
    for (Eigen::Index a = 0; a < nf; ++a)
      for (Eigen::Index b = 0; b < nf; ++b) block(a, b) = phi(free[a], free[b]);
    Eigen::LLT<Mat> llt(block);
    if (llt.info() != Eigen::Success)
      throw LinAlgError(held.empty() ? "Φ is not positive definite in single support"
                                     : "Φ is not positive definite on the free joints");
    const Mat lower = llt.matrixL();
    const Mat lower_inv = lower_inverse(lower);
    factor = Mat::Zero(na, nf);
    factor_pinv = Mat::Zero(nf, na);
    for (Eigen::Index a = 0; a < nf; ++a) {
      factor.row(free[a]) = lower.row(a);
      factor_pinv.col(free[a]) = lower_inv.col(a);
    }
    return;
  }
  Eigen::SelfAdjointEigenSolver<Mat> eig(phi);
  const Vec& val = eig.eigenvalues();
  const double cut = PHI_RANK_RTOL * val(val.size() - 1);
  std::vector<Eigen::Index> keep;
  for (Eigen::Index i = std::max<Eigen::Index>(0, val.size() - rank); i < val.size(); ++i)
    if (val(i) > cut) keep.push_back(i);  // ascending: the largest `rank` at most
  factor.resize(na, keep.size());
  factor_pinv.resize(keep.size(), na);
  for (size_t k = 0; k < keep.size(); ++k) {
    const double root = std::sqrt(val(keep[k]));
    factor.col(k) = eig.eigenvectors().col(keep[k]) * root;
    factor_pinv.row(k) = eig.eigenvectors().col(keep[k]).transpose() / root;
  }
}

void finish(Contact& c, Eigen::Index rank) {
  const Eigen::Index na = c.p.cols() - 6;
  factor_phi(c.p.bottomRightCorner(na, na), c.feet.size(), c.held, rank, c.factor,
             c.factor_pinv);
}

// x B⁺ᵀ for rows x (k, na). With B = L (Contact::lower), each row is L⁻¹ xᵀ by forward
// substitution on L's contiguous rows, as many flops as the product with L⁻¹ and no L⁻¹.
RMat times_factor_pinv_t(const Eigen::Ref<const RMat>& x, const RMat& factor,
                         const RMat& factor_pinv, bool lower) {
  if (!lower) return x * factor_pinv.transpose();
  RMat out = x;
  const Eigen::Index n = factor.rows();
  for (Eigen::Index r = 0; r < out.rows(); ++r) {
    double* y = out.row(r).data();
    for (Eigen::Index j = 0; j < n; ++j) {
      const double* l = factor.row(j).data();
      y[j] = (y[j] - dot(l, y, j)) / l[j];
    }
  }
  return out;
}

// The whitening K = P Uᵀ B⁺ᵀ (nv, r), a task's whitened rows being H = J K. The
// recursion forms H = (J P Uᵀ) B⁺ᵀ instead (k × nv × na + k × na × r flops against
// nv × na × r + k × nv × r with K formed), so K is computed only when viewed.
RMat whitening(const RMat& p, const RMat& factor, const RMat& factor_pinv, bool lower) {
  const Eigen::Index na = p.cols() - 6;
  return times_factor_pinv_t(p.rightCols(na), factor, factor_pinv, lower);
}

Contact build_contact(const State& s, const std::vector<int>& feet, std::vector<int> held) {
  if (feet.empty()) throw std::invalid_argument("a contact set needs at least one foot");
  std::sort(held.begin(), held.end());
  held.erase(std::unique(held.begin(), held.end()), held.end());
  const int nv = s.nv;
  const Eigen::Index m = 6 * static_cast<Eigen::Index>(feet.size()) + held.size();
  Contact c;
  c.feet = feet;
  c.held = held;
  c.jacobian = Mat::Zero(m, nv);
  c.drift = Vec::Zero(m);
  for (size_t k = 0; k < feet.size(); ++k) {
    c.jacobian.middleRows(6 * k, 6) = s.foot_jacobian[feet[k]];
    c.drift.segment(6 * k, 6) = s.foot_drift[feet[k]];
  }
  for (size_t k = 0; k < held.size(); ++k) c.jacobian(6 * feet.size() + k, 6 + held[k]) = 1.0;
  // the temporaries, kept per thread across ticks (as the recursion's)
  static thread_local RMat jc_minv, gram, lower, lower_inv, y;
  const RMat& minv = s.minv;
  // J_c A⁻¹ row by row, Σ_k J_ik (A⁻¹)_k over the nonzero J_ik (A⁻¹ symmetric, its rows
  // contiguous): a sole's Jacobian is zero but on the base's and its leg's columns
  jc_minv.setZero(m, nv);
  for (Eigen::Index i = 0; i < m; ++i) {
    double* out = jc_minv.row(i).data();
    for (Eigen::Index k = 0; k < nv; ++k) {
      const double a = c.jacobian(i, k);
      if (a == 0.0) continue;
      const double* row = minv.row(k).data();
      for (Eigen::Index j = 0; j < nv; ++j) out[j] += a * row[j];
    }
  }
  gram.noalias() = jc_minv * c.jacobian.transpose();
  bool factored = cholesky(gram, lower);
  if (factored) {
    factored = lower.diagonal().minCoeff() * lower.diagonal().minCoeff() >
               CONTACT_RANK_RTOL * gram.trace();
    if (factored) {  // Λ_c⁻¹ = L Lᵀ: Y = L⁻¹ J_c A⁻¹, J̄_c = Yᵀ L⁻¹, Λ_c = L⁻ᵀ L⁻¹
      lower_inv = lower_inverse(lower);
      y.setZero(m, nv);  // L⁻¹ is lower triangular: row i of Y is Σ_{k≤i} (L⁻¹)_ik rows
      for (Eigen::Index i = 0; i < m; ++i) {
        double* out = y.row(i).data();
        for (Eigen::Index k = 0; k <= i; ++k) {
          const double a = lower_inv(i, k);
          const double* row = jc_minv.row(k).data();
          for (Eigen::Index j = 0; j < nv; ++j) out[j] += a * row[j];
        }
      }
      c.jbar = y.transpose() * lower_inv;
      c.inertia = lower_inv.transpose() * lower_inv;
    }
  }
  if (!factored) {  // redundant contact rows: Λ_c = (J_c A⁻¹ J_cᵀ)⁺ over its range
    Eigen::SelfAdjointEigenSolver<Mat> eig(gram);
    const Vec& val = eig.eigenvalues();
    std::vector<Eigen::Index> keep;
    for (Eigen::Index i = 0; i < val.size(); ++i)
      if (val(i) > CONTACT_RANK_RTOL * val(val.size() - 1)) keep.push_back(i);
    Mat w(m, keep.size());
    for (size_t k = 0; k < keep.size(); ++k)
      w.col(k) = eig.eigenvectors().col(keep[k]) / std::sqrt(val(keep[k]));
    y = w.transpose() * jc_minv;
    c.jbar = y.transpose() * w.transpose();
    c.inertia = w * w.transpose();
  }
  // P = A⁻¹ − Yᵀ Y, symmetric: the upper triangle row by row on contiguous rows, mirrored
  c.p = minv;
  for (Eigen::Index r = 0; r < nv; ++r) {
    double* out = c.p.row(r).data();
    for (Eigen::Index i = 0; i < y.rows(); ++i) {
      const double a = y(i, r);
      const double* row = y.row(i).data();
      for (Eigen::Index j = r; j < nv; ++j) out[j] -= a * row[j];
    }
  }
  c.p.triangularView<Eigen::StrictlyLower>() = c.p.transpose();
  c.w = c.p * s.bias + c.jbar * c.drift;
  finish(c, nv - y.rows());  // y has rank J_c rows
  return c;
}

// hold_joints: one Sherman-Morrison step of the bordered Gram matrix per joint.
Contact hold_joints(const State& s, const Contact& contact, const std::vector<int>& joints) {
  std::vector<int> add;
  for (int i : joints)
    if (!std::binary_search(contact.held.begin(), contact.held.end(), i)) add.push_back(i);
  std::sort(add.begin(), add.end());
  add.erase(std::unique(add.begin(), add.end()), add.end());
  if (add.empty()) return contact;
  std::vector<int> held = contact.held;
  held.insert(held.end(), add.begin(), add.end());
  RMat p = contact.p, jbar = contact.jbar, lam = contact.inertia;
  Vec w = contact.w;
  const Eigen::Index nv = p.rows();
  for (int i : add) {
    const Eigen::Index col = 6 + i;
    const Vec p_col = p.col(col);
    const double sigma = p_col(col);
    if (!(sigma > CONTACT_RANK_RTOL * s.minv(col, col)))  // a redundant row: rebuild
      return build_contact(s, contact.feet, held);
    const Vec g = jbar.row(col).transpose();
    const Eigen::Index m = jbar.cols();
    RMat jbar_new(nv, m + 1);
    jbar_new.leftCols(m) = jbar - p_col * (g / sigma).transpose();
    jbar_new.col(m) = p_col / sigma;
    RMat lam_new(m + 1, m + 1);
    lam_new.topLeftCorner(m, m) = lam + g * (g / sigma).transpose();
    lam_new.topRightCorner(m, 1) = -g / sigma;
    lam_new.bottomLeftCorner(1, m) = (-g / sigma).transpose();
    lam_new(m, m) = 1.0 / sigma;
    jbar.swap(jbar_new);
    lam.swap(lam_new);
    p -= p_col * (p_col / sigma).transpose();
    w -= p_col * (w(col) / sigma);
  }
  // rows of the held joints in ascending joint order, as contact_dynamics builds them
  const Eigen::Index n_feet_rows = 6 * static_cast<Eigen::Index>(contact.feet.size());
  std::vector<Eigen::Index> order(n_feet_rows + held.size());
  for (Eigen::Index k = 0; k < n_feet_rows; ++k) order[k] = k;
  std::vector<Eigen::Index> by_joint(held.size());
  for (size_t k = 0; k < held.size(); ++k) by_joint[k] = static_cast<Eigen::Index>(k);
  std::stable_sort(by_joint.begin(), by_joint.end(),
                   [&](Eigen::Index a, Eigen::Index b) { return held[a] < held[b]; });
  for (size_t k = 0; k < held.size(); ++k) order[n_feet_rows + k] = n_feet_rows + by_joint[k];
  const Eigen::Index m = static_cast<Eigen::Index>(order.size());
  Contact c;
  c.feet = contact.feet;
  c.held = held;
  std::sort(c.held.begin(), c.held.end());
  c.jacobian = Mat::Zero(m, nv);
  c.jacobian.topRows(n_feet_rows) = contact.jacobian.topRows(n_feet_rows);
  for (size_t k = 0; k < c.held.size(); ++k) c.jacobian(n_feet_rows + k, 6 + c.held[k]) = 1.0;
  c.drift = Vec::Zero(m);
  c.drift.head(n_feet_rows) = contact.drift.head(n_feet_rows);
  c.inertia.resize(m, m);
  c.jbar.resize(nv, m);
  for (Eigen::Index a = 0; a < m; ++a) {
    c.jbar.col(a) = jbar.col(order[a]);
    for (Eigen::Index b = 0; b < m; ++b) c.inertia(a, b) = lam(order[a], order[b]);
  }
  c.p = std::move(p);
  c.w = std::move(w);
  // each held row is independent of the others (σ > 0): Φ loses one rank per joint
  finish(c, contact.factor.cols() - static_cast<Eigen::Index>(add.size()));
  return c;
}

// ---------------------------------------------------------------------------- tasks
// The built-in tasks' evaluate (tasks.py) and external (Python-evaluated) terms.
struct Terms {
  bool joint_space = false;
  bool compiled = true;
  RMat jacobian;  // empty for the joint-space posture task (J = U)
  Vec drift, desired_acceleration, actual, desired, error;
};

Vec3 v3(const Vec& x, Eigen::Index at) { return Vec3(x(at), x(at + 1), x(at + 2)); }

Terms evaluate(const State& s, int kind, const Vec& a) {
  Terms t;
  const double m = s.mass_kg;
  switch (kind) {
    case COM_HEIGHT: {  // ComHeightTask: [kp, kd, height, velocity, acceleration]
      t.jacobian = s.ag.row(2) / m;
      t.drift = Vec::Constant(1, s.ag_dot_v(2) / m);
      const double z = s.com(2), dz = s.vcom(2), err = a(2) - z;
      t.desired_acceleration = Vec::Constant(1, a(4) + a(0) * err + a(1) * (a(3) - dz));
      t.actual = Vec::Constant(1, z);
      t.desired = Vec::Constant(1, a(2));
      t.error = Vec::Constant(1, err);
      return t;
    }
    case CAPTURE_POINT: {  // CapturePointTask: [k, g, x, y, ground height]
      const double height = s.com(2) - a(4);
      if (!(height > 0.0)) {
        char msg[96];
        std::snprintf(msg, sizeof msg, "CoM %.3f m from the support surface: no pendulum", height);
        throw DivergenceError(msg);
      }
      const double g_over_h = a(1) / height, omega0 = std::sqrt(g_over_h);
      const Eigen::Vector2d xd = s.vcom.head<2>();
      const Eigen::Vector2d cp = s.com.head<2>() + xd / omega0;
      const Eigen::Vector2d err = Eigen::Vector2d(a(2), a(3)) - cp;
      t.jacobian = s.ag.topRows(2) / m;
      t.drift = s.ag_dot_v.head(2) / m;
      t.desired_acceleration = -omega0 * xd + a(0) * g_over_h * err;
      t.actual = cp;
      t.desired = Eigen::Vector2d(a(2), a(3));
      t.error = err;
      return t;
    }
    case CAM: {  // CamTask (damping): [kd]
      const Mat3 inertia_inv = Mat3(s.ig.block(3, 3, 3, 3)).inverse();
      t.jacobian = inertia_inv * s.ag.bottomRows(3);
      const Vec3 omega_g = t.jacobian * s.v;
      t.drift = inertia_inv * (s.ag_dot_v.tail<3>() - Mat3(s.ig_dot) * omega_g);
      t.desired_acceleration = -a(0) * omega_g;
      t.actual = omega_g;
      t.desired = Vec3::Zero();
      t.error = -omega_g;
      return t;
    }
    case FOOT_POSE: {  // FootPoseTask: [foot, kp, kd, yaw, roll, p (3), R (9), v (6), a (6)]
      const int f = static_cast<int>(a(0));
      const Mat3 r = s.foot_rotation[f];
      const RMat& jl = s.foot_jacobian[f];
      Eigen::Matrix<double, 6, 1> twist = jl * s.v, drift = s.foot_drift[f], vel;
      drift.head<3>() += twist.tail<3>().cross(twist.head<3>());
      Mat jac(6, s.nv);
      jac.topRows(3) = r * jl.topRows(3);
      jac.bottomRows(3) = r * jl.bottomRows(3);
      vel << r * twist.head<3>(), r * twist.tail<3>();
      Eigen::Matrix<double, 6, 1> drift_world, err, u;
      drift_world << r * drift.head<3>(), r * drift.tail<3>();
      Mat3 target_rotation;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) target_rotation(i, j) = a(8 + 3 * i + j);
      const Vec3 position = s.foot_position[f];
      err << v3(a, 5) - position, naowbc::rotation_log(Mat3(target_rotation * r.transpose()));
      Eigen::Matrix<double, 6, 1> v_d = a.segment<6>(17), a_d = a.segment<6>(23);
      u = a_d + a(1) * err + a(2) * (v_d - vel);
      std::vector<int> rows = {0, 1, 2};
      if (a(4) != 0.0) rows.push_back(3);
      rows.push_back(4);
      if (a(3) != 0.0) rows.push_back(5);
      const Eigen::Index n = static_cast<Eigen::Index>(rows.size());
      t.jacobian.resize(n, s.nv);
      t.drift.resize(n);
      t.desired_acceleration.resize(n);
      t.error.resize(n);
      for (Eigen::Index k = 0; k < n; ++k) {
        t.jacobian.row(k) = jac.row(rows[k]);
        t.drift(k) = drift_world(rows[k]);
        t.desired_acceleration(k) = u(rows[k]);
        t.error(k) = err(rows[k]);
      }
      t.actual = position;
      t.desired = v3(a, 5);
      return t;
    }
    case POSTURE: {  // PostureTask: [kp, kd, has velocities, positions (na), velocities (na)]
      const Eigen::Index na = s.nv - 6;
      t.joint_space = true;
      const auto joints = s.q.tail(na), rates = s.v.tail(na);
      t.error = a.segment(3, na) - joints;
      if (a(2) != 0.0)
        t.desired_acceleration = a(0) * t.error + a(1) * (a.segment(3 + na, na) - rates);
      else
        t.desired_acceleration = a(0) * t.error - a(1) * rates;
      t.drift = Vec::Zero(na);
      t.actual = joints;
      t.desired = a.segment(3, na);
      return t;
    }
    default:
      throw std::invalid_argument("unknown compiled task kind " + std::to_string(kind));
  }
}

// ------------------------------------------------------------------------ recursion
// wbosc_torque / _whitened_level / _stacked_solution (wbosc.py).
void whitened_level(const Mat& h_p, const Vec& residual, double scale, Vec& step, Mat& used) {
  const Mat gram = h_p * h_p.transpose();
  Eigen::LLT<Mat> llt(gram);
  if (llt.info() == Eigen::Success) {
    const Mat lower = llt.matrixL();
    const double pivot = lower.diagonal().minCoeff();
    if (pivot * pivot > LEVEL_RANK_RTOL * scale) {
      const Mat lower_inv = lower_inverse(lower);
      const Mat y = lower_inv * h_p;
      step = y.transpose() * (lower_inv * residual);
      used = y.transpose() * y;
      return;
    }
  }
  Eigen::SelfAdjointEigenSolver<Mat> eig(gram);  // a conflict with higher tasks
  const Vec& val = eig.eigenvalues();
  std::vector<Eigen::Index> keep;
  for (Eigen::Index i = 0; i < val.size(); ++i)
    if (val(i) > LEVEL_RANK_RTOL * scale) keep.push_back(i);
  Mat wt(keep.size(), gram.rows());
  for (size_t k = 0; k < keep.size(); ++k)
    wt.row(k) = eig.eigenvectors().col(keep[k]).transpose() / std::sqrt(val(keep[k]));
  const Mat y = wt * h_p;
  step = y.transpose() * (wt * residual);
  used = y.transpose() * y;
}

// The recursion's temporaries, kept per thread across ticks: Eigen reallocates a matrix
// only when its size changes, so a tick's recursion allocates nothing of its own.
struct RecursionWorkspace {
  std::vector<const Terms*> operational;
  RMat jac, jp, gram, lower;
  Vec target, residual;
};

Vec wbosc_torque(const Contact& c, const std::vector<Terms>& tasks) {
  static thread_local RecursionWorkspace ws;
  const Eigen::Index rank = c.factor.cols();
  const Eigen::Index na = c.p.cols() - 6;
  std::vector<const Terms*>& operational = ws.operational;
  operational.clear();
  const Terms* joint_space = nullptr;
  for (size_t k = 0; k < tasks.size(); ++k) {
    if (!tasks[k].joint_space) {
      operational.push_back(&tasks[k]);
    } else {
      if (joint_space != nullptr || k + 1 != tasks.size())
        throw std::invalid_argument("a joint-space (posture) task can only be the last task");
      joint_space = &tasks[k];
    }
  }
  Vec s = Vec::Zero(rank);
  Mat null_y(0, rank);  // N_s = I − Yᵀ Y (fast path)
  Mat null_s;           // explicit N_s (level-by-level path)
  bool explicit_null = false;
  if (!operational.empty()) {
    Eigen::Index rows = 0;
    for (auto* t : operational) rows += t->jacobian.rows();
    RMat& jac = ws.jac;
    Vec& target = ws.target;
    jac.resize(rows, c.p.rows());
    target.resize(rows);
    rows = 0;
    for (auto* t : operational) {
      jac.middleRows(rows, t->jacobian.rows()) = t->jacobian;
      target.segment(rows, t->jacobian.rows()) = t->desired_acceleration - t->drift;
      rows += t->jacobian.rows();
    }
    // H = J K = (J P Uᵀ) B⁺ᵀ (whitening); J P Uᵀ row by row on P's contiguous rows, over
    // J's nonzero entries (a task row is zero on the joints it does not depend on)
    RMat& jp = ws.jp;
    jp.setZero(rows, na);
    for (Eigen::Index i = 0; i < rows; ++i) {
      double* out = jp.row(i).data();
      for (Eigen::Index k = 0; k < jac.cols(); ++k) {
        const double a = jac(i, k);
        if (a == 0.0) continue;
        const double* row = c.p.row(k).data() + 6;
        for (Eigen::Index j = 0; j < na; ++j) out[j] += a * row[j];
      }
    }
    const Mat h = times_factor_pinv_t(jp, c.factor, c.factor_pinv, c.lower());
    Vec& residual = ws.residual;
    residual = target;
    residual.noalias() += jac * c.w;
    const Vec row_scale = h.rowwise().squaredNorm();
    RMat& gram = ws.gram;
    gram.noalias() = h * h.transpose();
    RMat& lower = ws.lower;
    bool stacked = cholesky(gram, lower);
    if (stacked)
      stacked = (lower.diagonal().array().square() > LEVEL_RANK_RTOL * row_scale.array()).all();
    if (stacked) {
      const Mat lower_inv = lower_inverse(lower);
      null_y = lower_inv * h;
      s = null_y.transpose() * (lower_inv * residual);
    } else {  // some task conflicts with a higher one: one level at a time
      explicit_null = true;
      null_s = Mat::Identity(rank, rank);
      Eigen::Index row = 0;
      for (auto* t : operational) {
        const Eigen::Index dim = t->jacobian.rows();
        const Mat h_k = h.middleRows(row, dim);
        Vec step;
        Mat used;
        whitened_level(h_k * null_s, residual.segment(row, dim) - h_k * s, h_k.squaredNorm(),
                       step, used);
        row += dim;
        s += step;
        null_s -= used;
      }
    }
  }
  // B = L lower triangular in single support with no joint held: B⁺ x = L⁻¹ x by solves
  const bool lower = c.lower();
  if (joint_space != nullptr) {  // J = U: G τ = B s, whitened rows I
    Vec residual = joint_space->desired_acceleration - joint_space->drift + c.w.tail(na);
    if (lower)
      residual.noalias() -= c.factor.triangularView<Eigen::Lower>() * s;
    else
      residual.noalias() -= c.factor * s;
    Vec step(rank);
    if (lower)
      step = c.factor.triangularView<Eigen::Lower>().solve(residual);
    else
      step.noalias() = c.factor_pinv * residual;
    s += explicit_null ? Vec(null_s * step) : Vec(step - null_y.transpose() * (null_y * step));
  }
  if (lower) return c.factor.transpose().triangularView<Eigen::Upper>().solve(s);
  return c.factor_pinv.transpose() * s;
}

// ------------------------------------------------------------------------- one tick
// The results, their numpy views and the tick's entry points (WboscController.tick).
// A read-only numpy view of a State's array, which keeps the State alive.
template <typename M>
nb::object view(const M& m, nb::handle owner, bool vector) {
  const double* data = m.data();
  if (vector) {
    size_t shape[1] = {static_cast<size_t>(m.size())};
    return nb::cast(nb::ndarray<nb::numpy, const double>(data, 1, shape, owner));
  }
  size_t shape[2] = {static_cast<size_t>(m.rows()), static_cast<size_t>(m.cols())};
  return nb::cast(nb::ndarray<nb::numpy, const double>(data, 2, shape, owner));
}


// What one tick computed, owned by one Python object whose numpy views it backs
// (row-major: C-contiguous like the Python core's arrays).
struct TickResult {
  Vec torque;
  std::vector<int> held;
  RMat jacobian, inertia, jbar, p, phi, factor, factor_pinv;
  RMat whitening;             // K, computed when first viewed (whitening)
  bool lower_factor = false;  // B⁺ = L⁻¹ (single support, no joint held)
  Vec drift, w;
  struct TermArrays {
    bool present = false, joint_space = false;
    RMat jacobian;
    Vec drift, desired_acceleration, actual, desired, error;
  };
  std::vector<TermArrays> terms;
};

// B⁺ of a result, L⁻¹ formed on first request when the tick solved with L (Contact::lower).
const RMat& factor_pinv(nb::handle self) {
  TickResult& r = nb::cast<TickResult&>(self);
  if (r.lower_factor && r.factor_pinv.rows() != r.factor.cols())
    r.factor_pinv = lower_inverse(r.factor);
  return r.factor_pinv;
}

// TickResult.contact(i): the contact model's arrays in ContactDynamics's field order (J_c,
// γ_c, Λ_c, J̄_c, P, w, Φ, B, B⁺, K), each viewed on request only.
nb::object contact_view(nb::handle self, int i) {
  const TickResult& r = nb::cast<const TickResult&>(self);
  switch (i) {
    case 0: return view(r.jacobian, self, false);
    case 1: return view(r.drift, self, true);
    case 2: return view(r.inertia, self, false);
    case 3: return view(r.jbar, self, false);
    case 4: return view(r.p, self, false);
    case 5: return view(r.w, self, true);
    case 6: return view(r.phi, self, false);
    case 7: return view(r.factor, self, false);
    case 8: return view(factor_pinv(self), self, false);
    case 9: {
      TickResult& mutable_r = nb::cast<TickResult&>(self);
      if (mutable_r.whitening.size() == 0)
        mutable_r.whitening = whitening(r.p, r.factor, r.factor_pinv, r.lower_factor);
      return view(r.whitening, self, false);
    }
    default: throw nb::index_error("contact array index");
  }
}

// TickResult.term(k, i): level k's compiled terms (J, drift, u, actual, desired, error); J
// is None for a joint-space task (J = U).
nb::object term_view(nb::handle self, size_t k, int i) {
  const TickResult& r = nb::cast<const TickResult&>(self);
  if (k >= r.terms.size() || !r.terms[k].present) throw nb::index_error("no compiled level");
  const auto& t = r.terms[k];
  switch (i) {
    case 0: return t.joint_space ? nb::none() : view(t.jacobian, self, false);
    case 1: return view(t.drift, self, true);
    case 2: return view(t.desired_acceleration, self, true);
    case 3: return view(t.actual, self, true);
    case 4: return view(t.desired, self, true);
    case 5: return view(t.error, self, true);
    default: throw nb::index_error("term array index");
  }
}

// The State's arrays in RobotState's order (A⁻¹, h, c, ċ, A_G, Ȧ_G v, I_G, İ_G,ang, R_torso),
// then per foot (R, p, J, drift) at 9 + 4 f: each viewed on request only.
nb::object state_view(nb::handle self, int i) {
  const State& s = nb::cast<const State&>(self);
  if (i >= 9 && i < 17) {
    const int f = (i - 9) / 4;
    switch ((i - 9) % 4) {
      case 0: return view(s.foot_rotation[f], self, false);
      case 1: return view(s.foot_position[f], self, true);
      case 2: return view(s.foot_jacobian[f], self, false);
      default: return view(s.foot_drift[f], self, true);
    }
  }
  switch (i) {
    case 0: return view(s.minv, self, false);
    case 1: return view(s.bias, self, true);
    case 2: return view(s.com, self, true);
    case 3: return view(s.vcom, self, true);
    case 4: return view(s.ag, self, false);
    case 5: return view(s.ag_dot_v, self, true);
    case 6: return view(s.ig, self, false);
    case 7: return view(s.ig_dot, self, false);
    case 8: return view(s.torso_rotation, self, false);
    default: throw nb::index_error("state array index");
  }
}

// A controller's task stack (WboscController), packed once: each task's kind and its
// parameters in evaluate's layouts, with the task's own entries (gains, foot, axes) set
// here and the target's entries written in place each tick (read_target); the joint-limit
// data of the held-set loop. Python tasks are EXTERNAL: their terms come with the tick.
struct Stack {
  Core* core;  // kept alive by the Stack's Python object
  std::vector<int> kinds;
  std::vector<Vec> params;
  bool include_bias, hold;
  Vec lower, upper, speed_limits;
};

// Copy `n` numbers of the array-like `obj` (any shape, C order) into a(at ...).
void copy_into(nb::handle obj, Vec& a, Eigen::Index at, Eigen::Index n, const char* what) {
  using Array = nb::ndarray<const double, nb::c_contig, nb::device::cpu>;
  Array array;
  if (!nb::try_cast(obj, array, true))  // a list, or an array of another dtype
    array = nb::cast<Array>(nb::module_::import_("numpy").attr("ascontiguousarray")(obj, "f8"));
  if (static_cast<Eigen::Index>(array.size()) != n)
    throw std::invalid_argument(std::string(what) + " needs " + std::to_string(n) + " values");
  std::copy(array.data(), array.data() + n, a.data() + at);
}

// An attribute name, interned once on first use and kept for the interpreter's life
// (attr(const char*) makes a new string per lookup, several times the lookup's cost).
struct Name {
  const char* text;
  PyObject* interned = nullptr;
};

nb::object field(nb::handle obj, Name& name) {
  if (name.interned == nullptr) name.interned = PyUnicode_InternFromString(name.text);
  PyObject* value = PyObject_GetAttr(obj.ptr(), name.interned);
  if (value == nullptr) throw nb::python_error();
  return nb::steal(value);
}

double number(nb::handle obj, Name& name) { return nb::cast<double>(field(obj, name)); }

// the fields of naowbc.control.references' targets (and of TaskTerms) the core reads
Name HEIGHT{"height_m"}, VELOCITY{"velocity_mps"}, ACCELERATION{"acceleration_mps2"},
    POSITION_XY{"position_xy"}, GROUND{"ground_height_m"}, POSITION{"position_world"},
    ROTATION{"rotation_world"}, TWIST{"velocity_world"}, TWIST_RATE{"acceleration_world"},
    POSITIONS{"positions"}, VELOCITIES{"velocities"}, JOINT_SPACE{"joint_space"},
    JACOBIAN{"jacobian"}, DRIFT{"drift"}, DESIRED_ACCELERATION{"desired_acceleration"};

// A target's values into its level's parameters, in evaluate's layouts (the task's own
// entries were set once, by _packed in naowbc/control/compiled.py).
void read_target(int kind, nb::handle target, Vec& a, Eigen::Index na) {
  switch (kind) {
    case COM_HEIGHT:  // ComHeightTarget
      a(2) = number(target, HEIGHT);
      a(3) = number(target, VELOCITY);
      a(4) = number(target, ACCELERATION);
      return;
    case CAPTURE_POINT: {  // CapturePointTarget
      nb::object xy = field(target, POSITION_XY);
      a(2) = nb::cast<double>(xy[0]);
      a(3) = nb::cast<double>(xy[1]);
      a(4) = number(target, GROUND);
      return;
    }
    case FOOT_POSE:  // FootPoseTarget, R row-major
      copy_into(field(target, POSITION), a, 5, 3, "a foot position target");
      copy_into(field(target, ROTATION), a, 8, 9, "a foot rotation target");
      copy_into(field(target, TWIST), a, 17, 6, "a foot velocity target");
      copy_into(field(target, TWIST_RATE), a, 23, 6, "a foot acceleration target");
      return;
    case POSTURE: {  // PostureTarget
      copy_into(field(target, POSITIONS), a, 3, na, "a posture target");
      nb::object rates = field(target, VELOCITIES);
      a(2) = rates.is_none() ? 0.0 : 1.0;
      if (!rates.is_none()) copy_into(rates, a, 3 + na, na, "a posture velocity target");
      return;
    }
    default:  // CAM: no target
      return;
  }
}

// The tick after the task terms (WboscController.tick): the contact model, the recursion
// and the held set, which grows from empty, by updates.
TickResult solve(const State& s, const std::vector<int>& feet, std::vector<Terms>& terms,
                 const Stack& st) {
  Contact contact = build_contact(s, feet, {});
  Vec torque;
  const Eigen::Index na = s.nv - 6;
  while (true) {  // the held set only grows, so at most na + 1 solves (1 away from limits)
    torque = wbosc_torque(contact, terms);
    if (!st.hold) break;
    // _driven_into_limits: at a position or speed limit, accelerated through it
    const Vec acc = contact.acceleration(torque).tail(na);
    std::vector<int> add;
    for (Eigen::Index i = 0; i < na; ++i) {
      const double joint = s.q(7 + i), rate = s.v(6 + i);
      const bool driven = (joint <= st.lower(i) && acc(i) < 0.0) ||
                          (joint >= st.upper(i) && acc(i) > 0.0) ||
                          (std::abs(rate) >= st.speed_limits(i) && acc(i) * rate > 0.0);
      if (driven && !std::binary_search(contact.held.begin(), contact.held.end(), int(i)))
        add.push_back(static_cast<int>(i));
    }
    if (add.empty()) break;
    contact = hold_joints(s, contact, add);  // an update, not a rebuild
  }
  TickResult r;
  r.torque = std::move(torque);
  r.held = contact.held;
  r.phi = contact.p.bottomRightCorner(na, na);
  r.jacobian = std::move(contact.jacobian);
  r.drift = std::move(contact.drift);
  r.inertia = std::move(contact.inertia);
  r.jbar = std::move(contact.jbar);
  r.p = std::move(contact.p);
  r.w = std::move(contact.w);
  r.factor = std::move(contact.factor);
  r.factor_pinv = std::move(contact.factor_pinv);
  r.lower_factor = contact.feet.size() == 1 && contact.held.empty();
  r.terms.resize(terms.size());
  for (size_t k = 0; k < terms.size(); ++k) {
    Terms& t = terms[k];
    auto& out = r.terms[k];
    out.present = t.compiled;
    if (!t.compiled) continue;
    out.joint_space = t.joint_space;
    out.jacobian = std::move(t.jacobian);
    out.drift = std::move(t.drift);
    out.desired_acceleration = std::move(t.desired_acceleration);
    out.actual = std::move(t.actual);
    out.desired = std::move(t.desired);
    out.error = std::move(t.error);
  }
  return r;
}

// The terms of the levels `order` (indices into the stack) on `targets` (one per level:
// a compiled task's target, a Python task's TaskTerms).
std::vector<Terms> level_terms(const State& s, Stack& st, const std::vector<int>& order,
                               const nb::list& targets) {
  if (nb::len(targets) != order.size())
    throw std::invalid_argument("one target per level needed");
  std::vector<Terms> terms;
  terms.reserve(order.size());
  const Eigen::Index na = s.nv - 6;
  for (size_t k = 0; k < order.size(); ++k) {
    const int task = order[k];
    if (task < 0 || task >= static_cast<int>(st.kinds.size()))
      throw nb::index_error("no such task in the stack");
    const int kind = st.kinds[task];
    nb::handle target = targets[k];
    if (kind == EXTERNAL) {  // a Python task's TaskTerms
      Terms t;
      t.compiled = false;
      t.joint_space = nb::cast<bool>(field(target, JOINT_SPACE));
      t.jacobian = nb::cast<RMat>(field(target, JACOBIAN));
      t.drift = nb::cast<Vec>(field(target, DRIFT));
      t.desired_acceleration = nb::cast<Vec>(field(target, DESIRED_ACCELERATION));
      terms.push_back(std::move(t));
    } else {
      const Eigen::Index size[] = {5, 5, 1, 29, 3 + 2 * na};  // by kind, evaluate's layouts
      if (kind < COM_HEIGHT || kind > POSTURE || st.params[task].size() != size[kind])
        throw std::invalid_argument("task " + std::to_string(task) +
                                    ": no parameters of its kind for this model");
      read_target(kind, target, st.params[task], na);
      terms.push_back(evaluate(s, kind, st.params[task]));
    }
  }
  return terms;
}

// (torque, held joints, state, the result): numpy views and a tuple, the state the tick
// computed (or None), and the result, whose arrays TickResult.contact/term view.
nb::tuple result_tuple(TickResult&& r, nb::object state) {
  nb::object owner = nb::cast(std::move(r), nb::rv_policy::move);
  TickResult& kept = nb::cast<TickResult&>(owner);
  nb::object held = nb::steal(PyTuple_New(static_cast<Py_ssize_t>(kept.held.size())));
  for (size_t k = 0; k < kept.held.size(); ++k)
    PyTuple_SET_ITEM(held.ptr(), k, PyLong_FromLong(kept.held[k]));
  return nb::make_tuple(view(kept.torque, owner, true), held, state, owner);
}

// Stack.tick: one call for the whole tick when every level is compiled, its state included.
nb::tuple stack_tick(Stack& st, const VRef& q, const VRef& v, const std::vector<int>& feet,
                     const std::vector<int>& order, const nb::list& targets) {
  // the state moved into its own Python object first, which the tick then reads
  nb::object state = nb::cast(st.core->robot_state(q, v, st.include_bias), nb::rv_policy::move);
  const State& s = nb::cast<const State&>(state);
  std::vector<Terms> terms = level_terms(s, st, order, targets);
  return result_tuple(solve(s, feet, terms, st), std::move(state));
}

// Stack.tick_on: the tick on a state already computed (a Python task's terms evaluated on
// it, or a second contact set at the same state).
nb::tuple stack_tick_on(Stack& st, const State& s, const std::vector<int>& feet,
                        const std::vector<int>& order, const nb::list& targets) {
  std::vector<Terms> terms = level_terms(s, st, order, targets);
  return result_tuple(solve(s, feet, terms, st), nb::none());
}

}  // namespace

NB_MODULE(_core, m) {
  m.doc() = "The compiled WBOSC core (naowbc.control.compiled wraps it).";
  nb::object divergence = nb::module_::import_("naowbc.errors").attr("DivergenceError");
  nb::object linalg = nb::module_::import_("numpy.linalg").attr("LinAlgError");
  // the exception types the Python path raises, so callers catch one family
  static PyObject* divergence_type = divergence.inc_ref().ptr();
  static PyObject* linalg_type = linalg.inc_ref().ptr();
  nb::register_exception_translator([](const std::exception_ptr& p, void*) {
    try {
      std::rethrow_exception(p);
    } catch (const DivergenceError& e) {
      PyErr_SetString(divergence_type, e.what());
    } catch (const LinAlgError& e) {
      PyErr_SetString(linalg_type, e.what());
    }
  });

  nb::class_<TickResult>(m, "TickResult")
      .def("contact", &contact_view, nb::arg("i"))
      .def("term", &term_view, nb::arg("k"), nb::arg("i"));
  nb::class_<State>(m, "State").def("array", &state_view, nb::arg("i"));

  nb::class_<Core>(m, "Core")
      .def(nb::init<const std::vector<std::string>&, const std::vector<int>&, const Mat&,
                    const Mat&, const Mat&, const Vec&, const Vec&, const std::vector<int>&,
                    const Mat&, double>(),
           nb::arg("kinds"), nb::arg("parents"), nb::arg("placements"), nb::arg("inertias"),
           nb::arg("axes"), nb::arg("armature"), nb::arg("gravity"), nb::arg("foot_joints"),
           nb::arg("foot_placements"), nb::arg("total_mass_kg"))
      .def("robot_state", &Core::robot_state, nb::arg("q"), nb::arg("v"),
           nb::arg("include_bias"))
      .def("sync", &Core::sync, nb::arg("q"), nb::arg("v"), nb::arg("base_rotation"),
           nb::arg("foot"), nb::arg("anchor_rotation"), nb::arg("anchor_translation"))
      .def("sole_rotation_in_base", &Core::sole_rotation_in_base, nb::arg("joints"),
           nb::arg("foot"));

  nb::class_<Stack>(m, "Stack")
      .def(
          "__init__",
          [](Stack* st, Core& core, const std::vector<int>& kinds, const std::vector<Vec>& params,
             bool include_bias, bool hold, const Vec& lower, const Vec& upper,
             const Vec& speed_limits) {
            if (kinds.size() != params.size())
              throw std::invalid_argument("one parameter vector per task needed");
            new (st) Stack{&core, kinds, params, include_bias, hold, lower, upper, speed_limits};
          },
          nb::keep_alive<1, 2>(), nb::arg("core"), nb::arg("kinds"), nb::arg("params"),
          nb::arg("include_bias"), nb::arg("hold"), nb::arg("lower"), nb::arg("upper"),
          nb::arg("speed_limits"))
      .def("tick", &stack_tick, nb::arg("q"), nb::arg("v"), nb::arg("feet"), nb::arg("order"),
           nb::arg("targets"))
      .def("tick_on", &stack_tick_on, nb::arg("state"), nb::arg("feet"), nb::arg("order"),
           nb::arg("targets"));
  naowbc::bind_ekf(m);
  naowbc::bind_plant(m);
}
