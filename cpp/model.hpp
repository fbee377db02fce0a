// The rigid-body half of the compiled core (cpp/model.cpp, the one translation unit that
// includes Pinocchio): the model rebuilt from the Python pin.Model's arrays and one tick's
// rigid-body quantities. cpp/core.cpp (contact model, tasks, recursion, bindings) sees
// only Eigen through this header, so it compiles in seconds.
#pragma once

#include <Eigen/Dense>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace naowbc {

using Mat = Eigen::MatrixXd;
using Vec = Eigen::VectorXd;
using RMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Mat3 = Eigen::Matrix3d;
using Vec3 = Eigen::Vector3d;

// compute_robot_state (naowbc/control/robot_state.py): the rigid-body quantities at (q, v).
// Matrices are row-major so that their numpy views are C-contiguous like the Python core's;
// the ones of fixed size are held inline (no allocation per tick).
using RMat3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
using RMat6 = Eigen::Matrix<double, 6, 6, Eigen::RowMajor>;
using Vec6 = Eigen::Matrix<double, 6, 1>;
struct State {
  int nv = 0;
  double mass_kg = 0.0;
  Vec q, v;
  RMat minv;  // A⁻¹
  Vec bias;   // h = b + g (or 0)
  Vec3 com, vcom;
  RMat ag;  // A_G (6, nv)
  Vec6 ag_dot_v;
  RMat6 ig;      // I_G
  RMat3 ig_dot;  // angular block of İ_G
  RMat3 torso_rotation;
  RMat3 foot_rotation[2];
  Vec3 foot_position[2];
  RMat foot_jacobian[2];  // LOCAL (6, nv)
  Vec6 foot_drift[2];     // LOCAL spatial acceleration at v̇ = 0
};

class Core {
 public:
  // kinds[i], parents[i], placements row i = [R (row-major 9), p (3)], inertias row i =
  // [m, c (3), I about c (row-major 9)], axes row i (RevoluteUnaligned), for joints 1..n;
  // gravity = [linear; angular]; the two sole frames' parent joints and placements.
  Core(const std::vector<std::string>& kinds, const std::vector<int>& parents,
       const Mat& placements, const Mat& inertias, const Mat& axes, const Vec& armature,
       const Vec& gravity, const std::vector<int>& foot_joints, const Mat& foot_placements,
       double total_mass_kg);
  ~Core();
  State robot_state(const Eigen::Ref<const Vec>& q, const Eigen::Ref<const Vec>& v,
                    bool include_bias);
  // VirtualRobot.sync (naowbc/control/virtual_model.py): (q, v) with the base rotated to
  // base_rotation, turned about the vertical so that foot's sole has the anchor's yaw,
  // placed so that the sole is at the anchor, and given the twist that keeps it still.
  std::pair<Vec, Vec> sync(const Eigen::Ref<const Vec>& q, const Eigen::Ref<const Vec>& v,
                           const Mat3& base_rotation, int foot, const Mat3& anchor_rotation,
                           const Vec3& anchor_translation);
  // The rotation (base ← foot's sole) at joint positions `joints`: the sole's orientation
  // in the world with the base at the neutral pose (PositionControlLoop._foot_imu_rotation).
  Mat3 sole_rotation_in_base(const Eigen::Ref<const Vec>& joints, int foot);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// pinocchio::log3: the rotation vector of a rotation matrix.
Vec3 rotation_log(const Mat3& rotation);

}  // namespace naowbc
