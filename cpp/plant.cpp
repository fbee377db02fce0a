// The emulated NAO's per-step contact solve (issue 14: the simulation loop's per-step work):
// contact_constrained_acceleration of naowbc/backends/emulated.py, which states the
// equations and wraps this. The servo law's backward-Euler prediction calls it at every
// physics step (twice when a foot lands, lifts or tips); in numpy it cost about 170 µs,
// more than the DART step it predicts.

#include <nanobind/eigen/dense.h>
#include <nanobind/nanobind.h>

#include <Eigen/Dense>
#include <vector>

namespace nb = nanobind;

namespace {

using Mat = Eigen::MatrixXd;
using Vec = Eigen::VectorXd;
using RMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// M a = f + Jᵀ λ with the contact points held (J a = 0) by an active set: the Delassus
// matrix J M⁻¹ Jᵀ regularised by 1e-10 of its mean diagonal (a flat foot's four corners
// are redundant), λ = −(J M⁻¹ Jᵀ + ε I)⁻¹ J M⁻¹ f; the points the solution pulls on
// (λ_z < 0) are let go together and the rest solved again, at most m rounds.
Vec contact_constrained_acceleration(const Eigen::Ref<const RMat>& mass,
                                     const Eigen::Ref<const Vec>& force,
                                     const Eigen::Ref<const RMat>& jacobian) {
  const Eigen::Index n = mass.rows();
  if (mass.cols() != n || force.size() != n || jacobian.cols() != n || jacobian.rows() % 3)
    throw nb::value_error("mass (n, n), force (n,) and jacobian (3 m, n) do not fit");
  const Eigen::LLT<Mat> llt(mass);
  if (llt.info() != Eigen::Success) {
    nb::object error = nb::module_::import_("numpy.linalg").attr("LinAlgError");
    PyErr_SetString(error.ptr(), "the mass matrix is not positive definite");
    throw nb::python_error();
  }
  const Vec free = llt.solve(force);
  const Eigen::Index points = jacobian.rows() / 3;
  if (points == 0) return free;
  const Mat response = llt.solve(Mat(jacobian.transpose()));  // M⁻¹ Jᵀ (n, 3 m)
  std::vector<Eigen::Index> held(points);
  for (Eigen::Index p = 0; p < points; ++p) held[p] = p;
  while (!held.empty()) {
    const Eigen::Index rows = 3 * static_cast<Eigen::Index>(held.size());
    Mat j_held(rows, n), r_held(n, rows);
    for (size_t k = 0; k < held.size(); ++k) {
      j_held.middleRows(3 * k, 3) = jacobian.middleRows(3 * held[k], 3);
      r_held.middleCols(3 * k, 3) = response.middleCols(3 * held[k], 3);
    }
    Mat delassus = j_held * r_held;
    delassus.diagonal().array() += 1e-10 * delassus.trace() / static_cast<double>(rows);
    const Vec impulse = -delassus.partialPivLu().solve(j_held * free);
    std::vector<Eigen::Index> pushing;
    for (size_t k = 0; k < held.size(); ++k)
      if (!(impulse(3 * k + 2) < 0.0)) pushing.push_back(held[k]);
    if (pushing.size() == held.size()) return free + r_held * impulse;
    held = std::move(pushing);
  }
  return free;
}

}  // namespace

namespace naowbc {
void bind_plant(nb::module_& m) {
  m.def("contact_constrained_acceleration", &contact_constrained_acceleration, nb::arg("mass"),
        nb::arg("force"), nb::arg("jacobian"));
}
}  // namespace naowbc
