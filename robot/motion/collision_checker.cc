#include "robot/motion/collision_checker.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/narrowphase/collision.h>

#include <stdexcept>

namespace packbot::robot::motion {
namespace {

struct Obstacle {
  std::string name;
  std::shared_ptr<fcl::Boxd> shape;
  fcl::Transform3d pose;
  bool is_table;
};

fcl::Transform3d CapsulePose(const Capsule& c, double* length) {
  const Eigen::Vector3d d = c.p1 - c.p0;
  *length = d.norm();
  fcl::Transform3d T = fcl::Transform3d::Identity();
  T.translation() = 0.5 * (c.p0 + c.p1);
  if (*length > 1e-12)
    T.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d / *length)
                     .toRotationMatrix();
  return T;
}

}  // namespace

struct CollisionChecker::Impl {
  struct Held {
    std::string name;
    std::shared_ptr<fcl::Boxd> shape;
    Eigen::Isometry3d T_flange_box;
  };
  std::vector<Obstacle> obstacles;
  std::vector<Held> held;
};

CollisionChecker::CollisionChecker(const ArmKinematics& arm, const CellScene& scene,
                                   const CollisionOptions& options)
    : arm_(arm), impl_(std::make_unique<Impl>()), options_(options) {
  ValidateScene(scene);
  if (!(options_.clearance_m >= 0.0))
    throw std::invalid_argument("collision clearance must be >= 0");
  for (const SceneBox& b : scene.obstacles) {
    const Eigen::Vector3d s = b.size_m + Eigen::Vector3d::Constant(2.0 * options_.clearance_m);
    fcl::Transform3d T = fcl::Transform3d::Identity();
    T.matrix() = b.T_base_box.matrix();
    impl_->obstacles.push_back(
        {b.name, std::make_shared<fcl::Boxd>(s.x(), s.y(), s.z()), T, b.supports_arm});
  }
  for (const SceneBox& h : scene.held)
    impl_->held.push_back({h.name,
                           std::make_shared<fcl::Boxd>(h.size_m.x(), h.size_m.y(), h.size_m.z()),
                           h.T_base_box});
}

CollisionChecker::~CollisionChecker() = default;

bool CollisionChecker::Free(const JointVector& q) const { return FirstContact(q).empty(); }

std::string CollisionChecker::FirstContact(const JointVector& q) const {
  ++checks_;
  const std::vector<Capsule> links = arm_.LinkCapsules(q);
  fcl::CollisionRequestd request;
  for (std::size_t i = 0; i < links.size(); ++i) {
    double length = 0.0;
    const fcl::Transform3d T = CapsulePose(links[i], &length);
    const fcl::Capsuled capsule(links[i].radius_m, length);
    for (const Obstacle& o : impl_->obstacles) {
      if (o.is_table && static_cast<int>(i) < options_.links_on_table) continue;
      fcl::CollisionResultd result;
      if (fcl::collide(&capsule, T, o.shape.get(), o.pose, request, result) > 0)
        return "link " + std::to_string(i) + " / " + o.name;
    }
  }
  if (!impl_->held.empty()) {
    const Eigen::Isometry3d T_base_flange = arm_.ForwardKinematics(q);
    for (const Impl::Held& h : impl_->held) {
      fcl::Transform3d T = fcl::Transform3d::Identity();
      T.matrix() = (T_base_flange * h.T_flange_box).matrix();
      for (const Obstacle& o : impl_->obstacles) {
        fcl::CollisionResultd result;
        if (fcl::collide(h.shape.get(), T, o.shape.get(), o.pose, request, result) > 0)
          return h.name + " / " + o.name;
      }
    }
  }
  return {};
}

}  // namespace packbot::robot::motion
