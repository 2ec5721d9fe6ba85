#pragma once
// Whether an arm configuration is free: the arm's link capsules (ArmKinematics::LinkCapsules)
// and what the flange carries (tool, item) against the scene's boxes grown by a clearance, by
// FCL (kept in the .cc). The base column and shoulder may touch the table they stand on
// (SceneBox::supports_arm); links do not
// test against each other (the transfer's joint bounds keep the elbow from folding into
// the base).
#include <memory>
#include <string>

#include "robot/kinematics/arm_kinematics.h"
#include "robot/motion/cell_scene.h"

namespace packbot::robot::motion {

struct CollisionOptions {
  /// Every obstacle is grown by this much on each side (m, >= 0).
  double clearance_m = 0.01;
  /// Link capsules (from the base) exempt from obstacles that support the arm (the table).
  int links_on_table = 2;
};

class CollisionChecker {
 public:
  /// Keeps a reference to `arm`. Throws std::invalid_argument for a bad scene or options.
  CollisionChecker(const ArmKinematics& arm, const CellScene& scene,
                   const CollisionOptions& options = {});
  ~CollisionChecker();
  CollisionChecker(const CollisionChecker&) = delete;
  CollisionChecker& operator=(const CollisionChecker&) = delete;

  /// True when nothing touches.
  bool Free(const JointVector& q) const;
  /// The first contact at `q` as "link 3 / box wall x-" (empty when free), for messages.
  std::string FirstContact(const JointVector& q) const;
  /// Configurations checked so far.
  long checks() const { return checks_; }

 private:
  struct Impl;
  const ArmKinematics& arm_;
  std::unique_ptr<Impl> impl_;
  CollisionOptions options_;
  mutable long checks_ = 0;
};

}  // namespace packbot::robot::motion
