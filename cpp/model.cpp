// The rigid-body half of the compiled core (cpp/model.hpp): Pinocchio, header-only.
#include "model.hpp"

#include <cmath>
#include <stdexcept>

// Pinocchio 4's header layout (pyproject.toml pins pin to 4.x at build and run time)
#include <pinocchio/multibody.hpp>
#include <pinocchio/spatial.hpp>
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/centroidal.hpp>
#include <pinocchio/algorithm/compute-all-terms.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/rnea.hpp>

namespace pin = pinocchio;

namespace naowbc {

struct Core::Impl {
  pin::Model model;
  pin::Data data;
  pin::FrameIndex feet[2] = {0, 0};
  double mass_kg = 0.0;
  Mat foot_jacobian[2];  // getFrameJacobian's column-major output, kept across ticks
};

namespace {
pin::SE3 se3(const Mat& rows, Eigen::Index i) {
  Mat3 r;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) r(a, b) = rows(i, 3 * a + b);
  return pin::SE3(r, Vec3(rows(i, 9), rows(i, 10), rows(i, 11)));
}

// computeMinverse(model, data, q) on what all_terms left: its first pass's placements oMi,
// world Jacobians J and starting articulated inertias oYaba (AllTermsForward), then its
// own backward and second forward passes; the same arithmetic, so the same A⁻¹ (upper
// triangle) bit for bit.
void minverse(const pin::Model& model, pin::Data& data) {
  using Backward = pin::impl::ComputeMinverseBackwardStep<double, 0, pin::JointCollectionDefaultTpl>;
  using Forward = pin::impl::ComputeMinverseForwardStep2<double, 0, pin::JointCollectionDefaultTpl>;
  data.Minv.triangularView<Eigen::Upper>().setZero();
  data.Fcrb[0].setZero();
  for (pin::JointIndex i = static_cast<pin::JointIndex>(model.njoints) - 1; i > 0; --i)
    Backward::run(model.joints[i], data.joints[i], Backward::ArgsType(model, data));
  for (pin::JointIndex i = 1; i < static_cast<pin::JointIndex>(model.njoints); ++i)
    Forward::run(model.joints[i], data.joints[i], Forward::ArgsType(model, data));
}

// computeAllTerms's forward step (pinocchio::impl::CATForwardStep), with one line added:
// each body's spatial inertia in world axes is also the articulated inertia computeMinverse
// starts from (its first pass's data.oYaba[i]), so minverse does not redo it.
struct AllTermsForward : pin::fusion::JointUnaryVisitorBase<AllTermsForward> {
  typedef boost::fusion::vector<const pin::Model&, pin::Data&, const Vec&, const Vec&> ArgsType;

  template <typename JointModel>
  static void algo(const pin::JointModelBase<JointModel>& jmodel,
                   pin::JointDataBase<typename JointModel::JointDataDerived>& jdata,
                   const pin::Model& model, pin::Data& data, const Vec& q, const Vec& v) {
    using ColsBlock =
        typename pin::SizeDepType<JointModel::NV>::template ColsReturn<pin::Data::Matrix6x>::Type;
    const pin::JointIndex i = jmodel.id();
    const pin::JointIndex parent = model.parents[i];
    jmodel.calc(jdata.derived(), q, v);
    data.liMi[i] = model.jointPlacements[i] * jdata.M();
    data.v[i] = jdata.v();
    if (parent > 0) {
      data.oMi[i] = data.oMi[parent] * data.liMi[i];
      data.v[i] += data.liMi[i].actInv(data.v[parent]);
    } else {
      data.oMi[i] = data.liMi[i];
    }
    data.ov[i] = data.oMi[i].act(data.v[i]);
    data.oYcrb[i] = data.oMi[i].act(model.inertias[i]);
    data.oYaba[i] = data.oYcrb[i].matrix();  // the line added
    data.doYcrb[i] = data.oYcrb[i].variation(data.ov[i]);
    ColsBlock J_cols = jmodel.jointCols(data.J);
    J_cols = data.oMi[i].act(jdata.S());
    ColsBlock dJ_cols = jmodel.jointCols(data.dJ);
    pin::motionSet::motionAction(data.ov[i], J_cols, dJ_cols);
    data.a_gf[i] = data.a[i] = jdata.c() + (data.v[i] ^ jdata.v());
    if (parent > 0) data.a[i] += data.liMi[i].actInv(data.a[parent]);
    data.a_gf[i] += data.liMi[i].actInv(data.a_gf[parent]);
    data.h[i] = model.inertias[i] * data.v[i];
    data.f[i] = model.inertias[i] * data.a_gf[i] + data.v[i].cross(data.h[i]);
  }
};

// computeAllTerms(model, data, q, v) without what the tick does not read (the mechanical
// energy, M's armature, g, J_com, h_G, ḣ_G): its two passes and its centroidal
// quantities about the CoM, the same arithmetic, so the same values bit for bit.
void all_terms(const pin::Model& model, pin::Data& data, const Vec& q, const Vec& v) {
  using Backward = pin::impl::CATBackwardStep<double, 0, pin::JointCollectionDefaultTpl>;
  data.v[0].setZero();
  data.a[0].setZero();
  data.h[0].setZero();
  data.a_gf[0] = -model.gravity;
  data.oYcrb[0].setZero();
  for (pin::JointIndex i = 1; i < static_cast<pin::JointIndex>(model.njoints); ++i)
    AllTermsForward::run(model.joints[i], data.joints[i],
                         AllTermsForward::ArgsType(model, data, q, v));
  for (pin::JointIndex i = static_cast<pin::JointIndex>(model.njoints) - 1; i > 0; --i)
    Backward::run(model.joints[i], data.joints[i], Backward::ArgsType(model, data));
  data.mass[0] = data.oYcrb[0].mass();
  data.com[0] = data.oYcrb[0].lever();
  data.vcom[0] = data.h[0].linear() / data.mass[0];
  auto ag_lin = data.Ag.middleRows<3>(pin::Force::LINEAR);
  auto ag_ang = data.Ag.middleRows<3>(pin::Force::ANGULAR);
  for (Eigen::Index i = 0; i < model.nv; ++i)
    ag_ang.col(i) += ag_lin.col(i).cross(data.com[0]);
  auto dag_lin = data.dAg.middleRows<3>(pin::Force::LINEAR);
  auto dag_ang = data.dAg.middleRows<3>(pin::Force::ANGULAR);
  for (Eigen::Index i = 0; i < model.nv; ++i)
    dag_ang.col(i) += dag_lin.col(i).cross(data.com[0]) + ag_lin.col(i).cross(data.vcom[0]);
  data.Ig.mass() = data.oYcrb[0].mass();
  data.Ig.lever().setZero();
  data.Ig.inertia() = data.oYcrb[0].inertia();
}
}  // namespace

Core::Core(const std::vector<std::string>& kinds, const std::vector<int>& parents,
           const Mat& placements, const Mat& inertias, const Mat& axes, const Vec& armature,
           const Vec& gravity, const std::vector<int>& foot_joints, const Mat& foot_placements,
           double total_mass_kg)
    : impl_(std::make_unique<Impl>()) {
  pin::Model& model = impl_->model;
  impl_->mass_kg = total_mass_kg;
  for (size_t i = 0; i < kinds.size(); ++i) {
    const auto& kind = kinds[i];
    // the joint types of the Python model exactly: RX and RevoluteUnaligned((1, 0, 0))
    // round differently
    pin::JointModel joint;
    if (kind == "JointModelFreeFlyer")
      joint = pin::JointModelFreeFlyer();
    else if (kind == "JointModelRX")
      joint = pin::JointModelRX();
    else if (kind == "JointModelRY")
      joint = pin::JointModelRY();
    else if (kind == "JointModelRZ")
      joint = pin::JointModelRZ();
    else if (kind == "JointModelRevoluteUnaligned")
      joint = pin::JointModelRevoluteUnaligned(Vec3(axes(i, 0), axes(i, 1), axes(i, 2)));
    else
      throw std::invalid_argument("the compiled core has no joint type " + kind +
                                  " (free flyer and revolute joints only)");
    const auto id = model.addJoint(parents[i], joint, se3(placements, i), "j" + std::to_string(i));
    Mat3 rotational;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) rotational(a, b) = inertias(i, 4 + 3 * a + b);
    model.appendBodyToJoint(
        id,
        pin::Inertia(inertias(i, 0), Vec3(inertias(i, 1), inertias(i, 2), inertias(i, 3)),
                     rotational),
        pin::SE3::Identity());
  }
  if (armature.size() != model.nv) throw std::invalid_argument("armature needs nv entries");
  model.armature = armature;
  model.gravity = pin::Motion(Vec3(gravity.head<3>()), Vec3(gravity.tail<3>()));
  for (int f = 0; f < 2; ++f)
    impl_->feet[f] = model.addFrame(pin::Frame("foot" + std::to_string(f), foot_joints[f],
                                               se3(foot_placements, f), pin::OP_FRAME));
  impl_->data = pin::Data(model);
  for (auto& jac : impl_->foot_jacobian) jac = Mat::Zero(6, model.nv);
}

Core::~Core() = default;

State Core::robot_state(const Eigen::Ref<const Vec>& q, const Eigen::Ref<const Vec>& v,
                        bool include_bias) {
  const pin::Model& model = impl_->model;
  pin::Data& data = impl_->data;
  const int nv = model.nv;
  State s;
  s.nv = nv;
  s.mass_kg = impl_->mass_kg;
  s.q = q;
  s.v = v;
  // One pass of forward kinematics for everything (compute_robot_state's computeAllTerms,
  // all_terms above): the placements oMi, the world Jacobians J, the drifts in data.a
  // (forwardKinematics at v̇ = 0), h = nonLinearEffects, and c, ċ, A_G, Ȧ_G, I_G (dccrba's);
  // A⁻¹ then reuses its placements and Jacobians (minverse below).
  all_terms(model, data, s.q, s.v);
  for (int f = 0; f < 2; ++f) {
    const auto fid = impl_->feet[f];
    const auto& placement = pin::updateFramePlacement(model, data, fid);
    s.foot_rotation[f] = placement.rotation();
    s.foot_position[f] = placement.translation();
    Mat& jac = impl_->foot_jacobian[f];
    jac.setZero();  // getFrameJacobian writes the sole's supporting columns only
    pin::getFrameJacobian(model, data, fid, pin::LOCAL, jac);
    s.foot_jacobian[f] = jac;
    s.foot_drift[f] = pin::getFrameAcceleration(model, data, fid, pin::LOCAL).toVector();
  }
  s.bias = include_bias ? Vec(data.nle) : Vec::Zero(nv);
  const Mat3 base_rotation = data.oMi[1].rotation();
  const Vec3 base_position = data.oMi[1].translation();
  s.com = data.com[0];
  s.ig = data.Ig.matrix();
  const RMat6& ig = s.ig;
  // _centroidal_inertia_dot: İ_ang = Ȧ_ang,lin (−Rᵀ [r]×) + (Ȧ_ang,ang − I_ang R [ω_b]×) Rᵀ
  const Mat3 rt = base_rotation.transpose();
  const Vec3 com3 = s.com;
  s.ig_dot = data.dAg.block(3, 0, 3, 3) * (-(rt * pin::skew(Vec3(base_position - com3)))) +
             (Mat3(data.dAg.block(3, 3, 3, 3)) -
              Mat3(ig.block(3, 3, 3, 3)) * base_rotation * pin::skew(Vec3(s.v.segment<3>(3)))) *
                 rt;
  s.vcom = data.vcom[0];
  s.ag = data.Ag;
  s.ag_dot_v = data.dAg * s.v;
  s.torso_rotation = base_rotation;
  minverse(model, data);
  s.minv = data.Minv;  // Pinocchio fills the upper triangle
  s.minv.triangularView<Eigen::StrictlyLower>() = s.minv.transpose();
  return s;
}

namespace {
double yaw_of(const Mat3& rotation) { return std::atan2(rotation(1, 0), rotation(0, 0)); }
}  // namespace

std::pair<Vec, Vec> Core::sync(const Eigen::Ref<const Vec>& q_in, const Eigen::Ref<const Vec>& v_in,
                               const Mat3& base_rotation, int foot, const Mat3& anchor_rotation,
                               const Vec3& anchor_translation) {
  const pin::Model& model = impl_->model;
  pin::Data& data = impl_->data;
  const auto fid = impl_->feet[foot];
  Vec q = q_in;
  q.segment<4>(3) = Eigen::Quaterniond(base_rotation).coeffs();  // pin.Quaternion(R)
  q.head<3>().setZero();
  pin::forwardKinematics(model, data, q);
  const Mat3 sole = pin::updateFramePlacement(model, data, fid).rotation();  // base at 0
  // the yaw the estimator cannot observe from a flat foot: the anchor keeps the heading
  const double yaw = yaw_of(anchor_rotation) - yaw_of(sole);
  const Mat3 r_yaw = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  q.segment<4>(3) = Eigen::Quaterniond(Mat3(r_yaw * base_rotation)).coeffs();
  pin::forwardKinematics(model, data, q);
  q.head<3>() = anchor_translation - pin::updateFramePlacement(model, data, fid).translation();
  pin::computeJointJacobians(model, data, q);
  Mat jac = Mat::Zero(6, model.nv);
  pin::getFrameJacobian(model, data, fid, pin::LOCAL, jac);
  // J_b v_b + J_j v_j = 0 for the sole's twist (LU with partial pivoting, as numpy's solve)
  Vec v = v_in;
  const Eigen::Index na = model.nv - 6;
  const Eigen::Matrix<double, 6, 6> base_jac = jac.leftCols<6>();
  v.head<6>() = -base_jac.partialPivLu().solve(Vec(jac.rightCols(na) * v_in.tail(na)));
  return {std::move(q), std::move(v)};
}

Mat3 Core::sole_rotation_in_base(const Eigen::Ref<const Vec>& joints, int foot) {
  const pin::Model& model = impl_->model;
  pin::Data& data = impl_->data;
  Vec q = pin::neutral(model);
  q.tail(model.nq - 7) = joints;
  pin::forwardKinematics(model, data, q);
  return pin::updateFramePlacement(model, data, impl_->feet[foot]).rotation();
}

Vec3 rotation_log(const Mat3& rotation) { return pin::log3(rotation); }

}  // namespace naowbc
