#include "robot/motion/collision_checker.h"

#include <gtest/gtest.h>

#include "robot/kinematics/ur5e.h"

namespace packbot::robot::motion {
namespace {

JointVector Upright() {
  JointVector q;
  q << 0.0, -1.5708, 0.0, -1.5708, 0.0, 0.0;  // the arm pointing straight up
  return q;
}

TEST(CollisionChecker, AnUprightArmIsFreeAndOneFoldedIntoTheTableIsNot) {
  const Ur5e arm;
  const CollisionChecker checker(arm, DemoPackingCell());
  EXPECT_TRUE(checker.Free(Upright())) << checker.FirstContact(Upright());
  JointVector down = Upright();
  down[1] = 0.4;  // shoulder pitched down: the upper arm goes through the table
  const std::string contact = checker.FirstContact(down);
  EXPECT_NE(contact.find("table"), std::string::npos) << contact;
  EXPECT_GT(checker.checks(), 0);
}

TEST(CollisionChecker, TheHeldItemCollidesWhereTheBareArmDoesNot) {
  const Ur5e arm;
  CellScene scene;
  SceneBox wall;
  wall.name = "wall";
  wall.size_m = Eigen::Vector3d(0.02, 2.0, 2.0);
  JointVector q = Upright();
  const Eigen::Isometry3d T = arm.ForwardKinematics(q);
  // A wall 15 cm beyond the flange along its z axis.
  wall.T_base_box.translation() = T * Eigen::Vector3d(0, 0, 0.15);
  wall.T_base_box.linear() =
      T.linear() * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  scene.obstacles.push_back(wall);
  EXPECT_TRUE(CollisionChecker(arm, scene, {0.0, 0}).Free(q));
  SceneBox item;
  item.name = "item";
  item.size_m = Eigen::Vector3d(0.08, 0.08, 0.2);
  item.T_base_box.translation() = Eigen::Vector3d(0, 0, 0.1);  // hangs 20 cm from the flange
  scene.held = {item};
  const std::string contact = CollisionChecker(arm, scene, {0.0, 0}).FirstContact(q);
  EXPECT_EQ(contact, "item / wall");
}

TEST(CollisionChecker, TheClearanceGrowsTheObstacles) {
  const Ur5e arm;
  const JointVector q = Upright();
  SceneBox post;
  post.name = "post";
  post.size_m = Eigen::Vector3d(0.05, 0.05, 2.0);
  post.T_base_box.translation() = Eigen::Vector3d(0.25, -0.25, 0.5);
  CellScene scene;
  scene.obstacles.push_back(post);
  // The gap from the capsule model's own distance (robot/kinematics), not FCL's.
  const Eigen::AlignedBox3d aabb(post.T_base_box.translation() - post.size_m / 2,
                                 post.T_base_box.translation() + post.size_m / 2);
  double gap = 1e9;
  for (const Capsule& c : arm.LinkCapsules(q)) gap = std::min(gap, CapsuleBoxDistance(c, aabb));
  ASSERT_GT(gap, 0.02);
  EXPECT_TRUE(CollisionChecker(arm, scene, {0.5 * gap, 0}).Free(q));
  EXPECT_FALSE(CollisionChecker(arm, scene, {1.5 * gap, 0}).Free(q));
  CellScene bad = scene;
  bad.obstacles.back().size_m.x() = -1.0;
  EXPECT_THROW(CollisionChecker(arm, bad), std::invalid_argument);
  EXPECT_THROW(CollisionChecker(arm, scene, {-0.1, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::robot::motion
