#include "geometry/collision.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "geometry/mesh.h"
#include "geometry/primitives.h"

namespace packbot::geometry {
namespace {

Eigen::Isometry3d At(double x, double y = 0.0, double z = 0.0) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

Eigen::Isometry3d Rotated(double angle_rad, const Eigen::Vector3d& axis) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(angle_rad, axis.normalized()).toRotationMatrix();
  return T;
}

// A fixed, "ugly" world frame: every pair test below also runs with both meshes moved into
// it, so nothing depends on axis-aligned coordinates.
Eigen::Isometry3d UglyFrame() {
  return At(0.3, -1.7, 2.9) * Rotated(0.83, Eigen::Vector3d(1.0, -2.0, 0.5));
}

// The message of the std::invalid_argument thrown by f, or "" when f does not throw one.
template <typename F>
std::string InvalidArgumentMessage(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

double MaxDepth(const std::vector<ContactPoint>& contacts) {
  double depth = -1.0;
  for (const ContactPoint& c : contacts) depth = std::max(depth, c.penetration_depth_m);
  return depth;
}

const CollisionMesh& UnitBox() {
  static const CollisionMesh box(MakeBox(Eigen::Vector3d::Ones()));
  return box;
}

TEST(CollisionMeshTest, DescribesMesh) {
  EXPECT_EQ(UnitBox().NumFaces(), 12);
  EXPECT_TRUE(UnitBox().IsClosedSolid());
  EXPECT_TRUE(UnitBox().Bounds().isApprox(
      Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-0.5), Eigen::Vector3d::Constant(0.5))));
}

TEST(CollisionMeshTest, RejectsBadMeshes) {
  EXPECT_TRUE(Contains(InvalidArgumentMessage([] { CollisionMesh{TriangleMesh{}}; }), "no faces"));

  TriangleMesh nan_vertex = MakeBox(Eigen::Vector3d::Ones());
  nan_vertex.vertices_m[3].y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(
      Contains(InvalidArgumentMessage([&] { CollisionMesh{nan_vertex}; }), "NaN or infinite"));

  TriangleMesh bad_index = MakeBox(Eigen::Vector3d::Ones());
  bad_index.faces[5][1] = 8;
  EXPECT_TRUE(
      Contains(InvalidArgumentMessage([&] { CollisionMesh{bad_index}; }), "outside [0, 8)"));

  TriangleMesh degenerate = MakeBox(Eigen::Vector3d::Ones());
  degenerate.faces[0] = Eigen::Vector3i(0, 0, 1);
  EXPECT_TRUE(Contains(InvalidArgumentMessage([&] { CollisionMesh{degenerate}; }), "degenerate"));
}

TEST(CollisionMeshTest, RejectsBadScale) {
  const TriangleMesh box = MakeBox(Eigen::Vector3d::Ones());
  for (double scale : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(),
                       std::numeric_limits<double>::infinity()}) {
    EXPECT_TRUE(Contains(
        InvalidArgumentMessage([&] { CollisionMesh(box, scale, Eigen::Vector3d::Zero()); }),
        "scale"))
        << scale;
  }
  EXPECT_FALSE(InvalidArgumentMessage([&] {
                 CollisionMesh(box, 1.0,
                               Eigen::Vector3d(std::numeric_limits<double>::infinity(), 0, 0));
               }).empty());
}

TEST(CollisionMeshTest, OpenSurfaceIsNotASolid) {
  TriangleMesh open_box = MakeBox(Eigen::Vector3d::Ones());
  open_box.faces.resize(10);  // drop one side
  EXPECT_FALSE(CollisionMesh(open_box).IsClosedSolid());
}

TEST(CollideTest, RejectsBadQueryArguments) {
  const CollisionMesh& box = UnitBox();
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  EXPECT_TRUE(Contains(InvalidArgumentMessage([&] { Collide(box, I, box, At(2), -1e-9); }),
                       "touch_tolerance_m"));
  EXPECT_FALSE(InvalidArgumentMessage([&] {
                 Collide(box, I, box, At(2), std::numeric_limits<double>::quiet_NaN());
               }).empty());

  Eigen::Isometry3d scaled = I;
  scaled.linear() *= 1.1;
  EXPECT_TRUE(Contains(InvalidArgumentMessage([&] { Collide(box, scaled, box, At(2)); }),
                       "not a rigid transform"));
  Eigen::Isometry3d mirrored = I;
  mirrored.linear()(0, 0) = -1.0;
  EXPECT_TRUE(
      Contains(InvalidArgumentMessage([&] { Distance(box, I, box, mirrored); }), "T_world_b"));
  EXPECT_TRUE(Contains(InvalidArgumentMessage([&] { Contacts(box, At(std::nan("")), box, At(2)); }),
                       "NaN or infinite"));
  EXPECT_TRUE(
      Contains(InvalidArgumentMessage([&] { Contacts(box, I, box, At(0.5), 0); }), "max_contacts"));
}

TEST(CollideTest, SeparatedBoxes) {
  for (const Eigen::Isometry3d& W :
       {Eigen::Isometry3d(Eigen::Isometry3d::Identity()), UglyFrame()}) {
    const Eigen::Isometry3d T_a = W;
    const Eigen::Isometry3d T_b = W * At(1.25, 0.3, -0.2);
    EXPECT_FALSE(Collide(UnitBox(), T_a, UnitBox(), T_b));
    EXPECT_TRUE(Contacts(UnitBox(), T_a, UnitBox(), T_b).empty());

    const DistanceResult d = Distance(UnitBox(), T_a, UnitBox(), T_b);
    EXPECT_NEAR(d.distance_m, 0.25, 1e-6);
    EXPECT_NEAR((d.point_on_b_world_m - d.point_on_a_world_m).norm(), d.distance_m, 1e-9);
    // Nearest points, in box a's frame: on a's +x face and b's -x face, where they face
    // each other (y in [-0.2, 0.5], z in [-0.5, 0.3]), with the gap along x.
    const Eigen::Vector3d p_a = W.inverse() * d.point_on_a_world_m;
    const Eigen::Vector3d p_b = W.inverse() * d.point_on_b_world_m;
    EXPECT_NEAR(p_a.x(), 0.5, 1e-9);
    EXPECT_NEAR(p_b.x(), 0.75, 1e-9);
    EXPECT_NEAR(p_a.y(), p_b.y(), 1e-9);
    EXPECT_NEAR(p_a.z(), p_b.z(), 1e-9);
    EXPECT_GE(p_a.y(), -0.2 - 1e-9);
    EXPECT_LE(p_a.y(), 0.5 + 1e-9);
    EXPECT_GE(p_a.z(), -0.5 - 1e-9);
    EXPECT_LE(p_a.z(), 0.3 + 1e-9);
  }
}

TEST(CollideTest, OverlappingBoxesGiveUnitNormalContacts) {
  const CollisionMesh small(MakeBox(Eigen::Vector3d(0.8, 0.8, 0.8)));
  for (const Eigen::Isometry3d& W :
       {Eigen::Isometry3d(Eigen::Isometry3d::Identity()), UglyFrame()}) {
    // The small box's -x face is 1 cm inside the unit box.
    const Eigen::Isometry3d T_a = W;
    const Eigen::Isometry3d T_b = W * At(0.89);
    EXPECT_TRUE(Collide(UnitBox(), T_a, small, T_b));
    EXPECT_TRUE(Collide(small, T_b, UnitBox(), T_a));

    const std::vector<ContactPoint> contacts = Contacts(UnitBox(), T_a, small, T_b);
    ASSERT_FALSE(contacts.empty());
    for (const ContactPoint& c : contacts) {
      EXPECT_NEAR(c.normal_world.norm(), 1.0, 1e-12);
      EXPECT_GE(c.penetration_depth_m, 0.0);
      // Every contact lies on both surfaces: inside the overlap slab x in [0.49, 0.5].
      const Eigen::Vector3d p = W.inverse() * c.position_world_m;
      EXPECT_GE(p.x(), 0.49 - 1e-9);
      EXPECT_LE(p.x(), 0.5 + 1e-9);
      EXPECT_LE(std::abs(p.y()), 0.4 + 1e-9);
      EXPECT_LE(std::abs(p.z()), 0.4 + 1e-9);
    }
    // The deepest pairs say: push b out along +x by 1 cm. Shallower pairs (near the small
    // box's edges) may separate faster diagonally, but every normal points from a to b.
    const Eigen::Vector3d x_axis = W.linear() * Eigen::Vector3d::UnitX();
    EXPECT_NEAR(MaxDepth(contacts), 0.01, 1e-9);
    for (const ContactPoint& c : contacts) {
      if (c.penetration_depth_m > 0.01 - 1e-9) {
        EXPECT_TRUE(c.normal_world.isApprox(x_axis, 1e-9)) << c.normal_world.transpose();
      }
      if (c.penetration_depth_m > 1e-9) {
        EXPECT_GT(c.normal_world.dot(x_axis), 0.5);
      }
    }
    // Swapping a and b flips the normals.
    for (const ContactPoint& c : Contacts(small, T_b, UnitBox(), T_a)) {
      if (c.penetration_depth_m > 0.01 - 1e-9) {
        EXPECT_TRUE(c.normal_world.isApprox(-x_axis, 1e-9)) << c.normal_world.transpose();
      }
    }

    const DistanceResult d = Distance(UnitBox(), T_a, small, T_b);
    EXPECT_EQ(d.distance_m, 0.0);
    EXPECT_EQ(d.point_on_a_world_m, d.point_on_b_world_m);
    EXPECT_NEAR((W.inverse() * d.point_on_a_world_m).x(), 0.495, 0.005 + 1e-9);
  }
}

TEST(CollideTest, MaxContactsCapsTheResult) {
  const std::vector<ContactPoint> all = Contacts(UnitBox(), At(0), UnitBox(), At(0.3, 0.2, 0.1));
  ASSERT_GT(all.size(), 3u);
  EXPECT_EQ(Contacts(UnitBox(), At(0), UnitBox(), At(0.3, 0.2, 0.1), 3).size(), 3u);
}

TEST(CollideTest, SpheresAtDistance) {
  // With an even number of rings and segment 0 at angle 0, both meshes have a vertex exactly
  // on the x axis, so the mesh distance equals the sphere distance.
  const CollisionMesh sphere(MakeSphere(0.1));
  for (const Eigen::Isometry3d& W :
       {Eigen::Isometry3d(Eigen::Isometry3d::Identity()), UglyFrame()}) {
    const DistanceResult d = Distance(sphere, W, sphere, W * At(0.3));
    EXPECT_NEAR(d.distance_m, 0.1, 1e-9);
    EXPECT_TRUE((W.inverse() * d.point_on_a_world_m).isApprox(Eigen::Vector3d(0.1, 0, 0), 1e-9));
    EXPECT_TRUE((W.inverse() * d.point_on_b_world_m).isApprox(Eigen::Vector3d(0.2, 0, 0), 1e-9));
    EXPECT_FALSE(Collide(sphere, W, sphere, W * At(0.3)));
    EXPECT_FALSE(Collide(sphere, W, sphere, W * At(0.2 + 1e-6)));
    EXPECT_TRUE(Collide(sphere, W, sphere, W * At(0.19)));
    EXPECT_EQ(Distance(sphere, W, sphere, W * At(0.19)).distance_m, 0.0);
  }
}

// The case: FCL reports touching-but-not-overlapping boxes as non-colliding at
// distance ~0. FCL's own triangle test is closed, so for an exact touch it reports the faces
// as intersecting; Collide must still say "free".
TEST(CollideTest, TouchingBoxesDoNotCollide) {
  const CollisionMesh small(MakeBox(Eigen::Vector3d(0.8, 0.8, 0.8)));
  for (const Eigen::Isometry3d& W :
       {Eigen::Isometry3d(Eigen::Isometry3d::Identity()), UglyFrame()}) {
    // Same-size boxes side by side: the touching faces are coplanar, and so are the four
    // side faces of each box with those of the other.
    const Eigen::Isometry3d T_a = W;
    const Eigen::Isometry3d T_b = W * At(1.0);
    EXPECT_FALSE(Collide(UnitBox(), T_a, UnitBox(), T_b));
    EXPECT_FALSE(Collide(UnitBox(), T_b, UnitBox(), T_a));
    const DistanceResult d = Distance(UnitBox(), T_a, UnitBox(), T_b);
    EXPECT_LE(d.distance_m, 1e-12);
    EXPECT_NEAR((W.inverse() * d.point_on_a_world_m).x(), 0.5, 1e-9);

    // A smaller box touching the middle of a face, and one touching with an offset.
    EXPECT_FALSE(Collide(UnitBox(), T_a, small, W * At(0.9)));
    EXPECT_FALSE(Collide(UnitBox(), T_a, UnitBox(), W * At(1.0, 0.3, -0.2)));
    EXPECT_FALSE(Collide(UnitBox(), T_a, UnitBox(), W * At(0.0, 0.0, 1.0)));
    EXPECT_LE(Distance(UnitBox(), T_a, small, W * At(0.9)).distance_m, 1e-12);
  }
}

TEST(CollideTest, TouchingContactsHaveZeroDepth) {
  // Exactly representable poses, so FCL sees the faces touch and reports the pairs.
  const std::vector<ContactPoint> contacts = Contacts(UnitBox(), At(0), UnitBox(), At(1.0));
  ASSERT_FALSE(contacts.empty());
  int face_normals = 0;
  for (const ContactPoint& c : contacts) {
    EXPECT_LE(c.penetration_depth_m, 1e-12);
    EXPECT_NEAR(c.position_world_m.x(), 0.5, 1e-12);
    EXPECT_NEAR(c.normal_world.norm(), 1.0, 1e-12);
    // Face-on-face pairs give the face normal; pairs touching only at a corner of the
    // contact patch give some direction that separates them, never one pointing into a.
    EXPECT_GE(c.normal_world.x(), -1e-12) << c.normal_world.transpose();
    face_normals += c.normal_world.isApprox(Eigen::Vector3d::UnitX(), 1e-12);
  }
  EXPECT_GE(face_normals, 4);  // at least the corners of the coplanar face pairs
}

TEST(CollideTest, FaceToFaceTouchInRandomFramesNeverCollides) {
  // Property: b's -x face lies in a's +x face plane (b turned about that face's normal and
  // shifted within it), seen from random world frames. Rounding puts b a few 1e-16 m inside
  // or outside; touching is never a collision, while 1 um of overlap always is.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const CollisionMesh small(MakeBox(Eigen::Vector3d(0.6, 0.5, 0.7)));
  for (int i = 0; i < 100; ++i) {
    const Eigen::Isometry3d W =
        At(u(rng), u(rng), u(rng)) * Rotated(3.0 * u(rng), Eigen::Vector3d(u(rng), u(rng), 1.0));
    const Eigen::Isometry3d in_plane =
        At(0.0, 0.3 * u(rng), 0.3 * u(rng)) * Rotated(3.0 * u(rng), Eigen::Vector3d::UnitX());
    const Eigen::Isometry3d touching = W * At(0.8) * in_plane;
    const Eigen::Isometry3d overlapping = W * At(0.8 - 1e-6) * in_plane;
    EXPECT_FALSE(Collide(UnitBox(), W, small, touching)) << i;
    EXPECT_FALSE(Collide(small, touching, UnitBox(), W)) << i;
    EXPECT_LE(Distance(UnitBox(), W, small, touching).distance_m, 1e-12) << i;
    EXPECT_TRUE(Collide(UnitBox(), W, small, overlapping)) << i;
    EXPECT_TRUE(Collide(small, overlapping, UnitBox(), W)) << i;
  }
}

TEST(CollideTest, MicronGapAndMillimetreOverlap) {
  for (const Eigen::Isometry3d& W :
       {Eigen::Isometry3d(Eigen::Isometry3d::Identity()), UglyFrame()}) {
    // 1 um gap: free, and the distance is the gap.
    EXPECT_FALSE(Collide(UnitBox(), W, UnitBox(), W * At(1.0 + 1e-6)));
    EXPECT_NEAR(Distance(UnitBox(), W, UnitBox(), W * At(1.0 + 1e-6)).distance_m, 1e-6, 1e-9);
    EXPECT_TRUE(Contacts(UnitBox(), W, UnitBox(), W * At(1.0 + 1e-6)).empty());

    // 1 mm overlap of same-size boxes (side faces coplanar): colliding, depth 1 mm.
    EXPECT_TRUE(Collide(UnitBox(), W, UnitBox(), W * At(0.999)));
    EXPECT_EQ(Distance(UnitBox(), W, UnitBox(), W * At(0.999)).distance_m, 0.0);
    EXPECT_NEAR(MaxDepth(Contacts(UnitBox(), W, UnitBox(), W * At(0.999))), 1e-3, 1e-9);

    // A 1 um overlap collides at the default tolerance but not at a 10 um tolerance.
    EXPECT_TRUE(Collide(UnitBox(), W, UnitBox(), W * At(1.0 - 1e-6)));
    EXPECT_FALSE(Collide(UnitBox(), W, UnitBox(), W * At(1.0 - 1e-6), 1e-5));
  }
}

TEST(CollideTest, SmallBoxSinkingARoundingErrorIntoABigOneDoesNotCollide) {
  // The small box's bottom corners lie 0.1 um inside the big box's top face (poses from
  // single-precision heightmaps): touching within the tolerance, not contained.
  const CollisionMesh big(MakeBox({0.2, 0.2, 0.1}));
  const CollisionMesh small(MakeBox({0.05, 0.05, 0.05}));
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.02, 0.03, 0.05 + 0.025 - 1e-7);
  EXPECT_FALSE(Collide(big, Eigen::Isometry3d::Identity(), small, T, 1e-6));
  EXPECT_FALSE(Collide(small, T, big, Eigen::Isometry3d::Identity(), 1e-6));
  // Sunk 1 cm it collides.
  T.translation().z() -= 0.01;
  EXPECT_TRUE(Collide(big, Eigen::Isometry3d::Identity(), small, T, 1e-6));
}

TEST(CollideTest, BoxOnASharpRimSunkByRoundingOnlyTouches) {
  // A box lying on the knife-edge rim of a flared cup (outer wall widening up to the rim
  // at r = 3 cm, its normal pointing down; inner wall sloping away from the rim), sunk 50 nm into it as float poses leave items: the
  // only normal-compatible axis of an (edge, face) pair is sideways through the rim, so
  // judged as a crossing it read millimetres deep. Touching within rounding is a contact.
  const CollisionMesh cup(MakeLathe({{0.0, 0.0}, {0.025, 0.0}, {0.03, 0.05}, {0.027, 0.045}, {0.0, 0.045}}, 64));
  const CollisionMesh box(MakeBox({0.1, 0.1, 0.02}));
  for (double dx : {0.0, 0.011}) {
    EXPECT_FALSE(Collide(box, At(dx, 0.0, 0.06 - 5e-8), cup, Eigen::Isometry3d::Identity(), 1e-6));
    EXPECT_FALSE(Collide(cup, Eigen::Isometry3d::Identity(), box, At(dx, 0.0, 0.06 - 5e-8), 1e-6));
    EXPECT_TRUE(Collide(box, At(dx, 0.0, 0.06 - 1e-3), cup, Eigen::Isometry3d::Identity(), 1e-6));
  }
}

TEST(CollideTest, DeepOverlapOffsetByRoundingOnTwoAxesStillCollides) {
  // Two unit boxes 5 mm into each other along x, offset by 50 nm in y and z: every crossing
  // pair lies within 50 nm of a face boundary on an edge axis, but no face normal separates
  // it, so it is an overlap, not a touch.
  EXPECT_TRUE(Collide(UnitBox(), Eigen::Isometry3d::Identity(), UnitBox(), At(0.995, 5e-8, 5e-8)));
  EXPECT_TRUE(Collide(UnitBox(), At(0.995, 5e-8, 5e-8), UnitBox(), Eigen::Isometry3d::Identity()));
}

TEST(CollideTest, TiltedBoxRestingOnAnEdge) {
  // Box b rotated 45 degrees about y stands on its lower edge on box a's top face. The pose
  // is not exactly representable, so FCL sees a tiny gap or a tiny overlap; either way the
  // answer is "touching".
  const Eigen::Isometry3d T_b =
      At(0.1, 0.0, 0.5 + std::sqrt(0.5)) * Rotated(std::numbers::pi / 4, Eigen::Vector3d::UnitY());
  for (const Eigen::Isometry3d& W :
       {Eigen::Isometry3d(Eigen::Isometry3d::Identity()), UglyFrame()}) {
    EXPECT_FALSE(Collide(UnitBox(), W, UnitBox(), W * T_b));
    EXPECT_LE(Distance(UnitBox(), W, UnitBox(), W * T_b).distance_m, 1e-12);
    EXPECT_TRUE(Collide(UnitBox(), W, UnitBox(), W * At(0, 0, -1e-4) * T_b));
    EXPECT_FALSE(Collide(UnitBox(), W, UnitBox(), W * At(0, 0, 1e-4) * T_b));
  }
}

TEST(CollideTest, SlopedSidesRestingOnAFaceOnlyTouch) {
  // A cone, and a wedge lying on its right-angled side, stand on the unit box's top face
  // (z = 0.5): the bottom edges of their sloped faces, whose outward normals point up, lie
  // in the face. Touching, not overlapping; a millimetre lower they overlap.
  const CollisionMesh cone(MakeCone(0.3, 0.4, 32));
  TriangleMesh wedge_mesh;
  wedge_mesh.vertices_m = {{0, 0, 0}, {0.3, 0, 0}, {0, 0, 0.2}, {0, 0.1, 0}, {0.3, 0.1, 0}, {0, 0.1, 0.2}};
  wedge_mesh.faces = {{0, 1, 2}, {3, 5, 4}, {0, 3, 4}, {0, 4, 1}, {0, 2, 5}, {0, 5, 3}, {1, 4, 5}, {1, 5, 2}};
  const CollisionMesh wedge(wedge_mesh);
  ASSERT_TRUE(wedge.IsClosedSolid());
  for (const Eigen::Isometry3d& W :
       {Eigen::Isometry3d(Eigen::Isometry3d::Identity()), UglyFrame()}) {
    for (const CollisionMesh* item : {&cone, &wedge}) {
      const Eigen::Isometry3d on_top = W * At(-0.1, -0.05, 0.5);
      EXPECT_FALSE(Collide(*item, on_top, UnitBox(), W));
      EXPECT_FALSE(Collide(UnitBox(), W, *item, on_top));
      EXPECT_LE(MaxDepth(Contacts(*item, on_top, UnitBox(), W)), 1e-9);
      EXPECT_TRUE(Collide(*item, W * At(-0.1, -0.05, 0.499), UnitBox(), W));
      EXPECT_FALSE(Collide(*item, W * At(-0.1, -0.05, 0.501), UnitBox(), W));
    }
  }
}

TEST(CollideTest, CoincidentAndContainedSolidsCollide) {
  const CollisionMesh small(MakeBox(Eigen::Vector3d(0.2, 0.3, 0.4)));
  for (const Eigen::Isometry3d& W :
       {Eigen::Isometry3d(Eigen::Isometry3d::Identity()), UglyFrame()}) {
    // Two copies of an item at the same pose: every face coincides with a face of the other.
    EXPECT_TRUE(Collide(UnitBox(), W, UnitBox(), W));
    EXPECT_EQ(Distance(UnitBox(), W, UnitBox(), W).distance_m, 0.0);

    // Small box strictly inside: the surfaces never meet, but the solids overlap.
    const Eigen::Isometry3d T_small =
        W * At(0.1, -0.05, 0.02) * Rotated(0.4, Eigen::Vector3d(1, 1, 0));
    EXPECT_TRUE(Collide(UnitBox(), W, small, T_small));
    EXPECT_TRUE(Collide(small, T_small, UnitBox(), W));
    const DistanceResult d = Distance(small, T_small, UnitBox(), W);
    EXPECT_EQ(d.distance_m, 0.0);
    EXPECT_EQ(d.point_on_a_world_m, d.point_on_b_world_m);
    EXPECT_TRUE(Contacts(UnitBox(), W, small, T_small).empty());  // no surface contact

    // Small box flush with the inside of the unit box's top face.
    EXPECT_TRUE(Collide(UnitBox(), W, small, W * At(0.0, 0.0, 0.3)));
  }
}

TEST(CollideTest, ContainmentNeedsAClosedSolid) {
  TriangleMesh open_box = MakeBox(Eigen::Vector3d::Ones());
  open_box.faces.resize(10);
  const CollisionMesh shell(open_box);
  const CollisionMesh small(MakeBox(Eigen::Vector3d(0.2, 0.2, 0.2)));
  // An open mesh is a surface: a box inside it does not touch it.
  EXPECT_FALSE(Collide(shell, At(0), small, At(0)));
  EXPECT_GT(Distance(shell, At(0), small, At(0)).distance_m, 0.39);
}

TEST(CollideTest, SecondComponentInsideCollides) {
  // Mesh a is two separate boxes; only the second lies inside b.
  TriangleMesh two = MakeBox(Eigen::Vector3d(0.1, 0.1, 0.1)).Transformed(At(-3));
  const TriangleMesh second = MakeBox(Eigen::Vector3d(0.1, 0.1, 0.1)).Transformed(At(3));
  const int offset = static_cast<int>(two.vertices_m.size());
  two.vertices_m.insert(two.vertices_m.end(), second.vertices_m.begin(), second.vertices_m.end());
  for (const Eigen::Vector3i& f : second.faces)
    two.faces.push_back(f + Eigen::Vector3i::Constant(offset));
  const CollisionMesh pair(two);
  EXPECT_FALSE(Collide(pair, At(0), UnitBox(), At(0)));
  EXPECT_TRUE(Collide(pair, At(0), UnitBox(), At(3)));
  EXPECT_TRUE(Collide(UnitBox(), At(3), pair, At(0)));
}

TEST(CollideTest, BoxInsideBowlDoesNotTouchTheWalls) {
  // Bowl of radius 0.2 and wall 0.02 (see MakeBowl): 0.2 tall, its inner surface a
  // hemisphere of radius 0.18 centred on the axis at the rim height 0.2.
  const CollisionMesh bowl(MakeBowl(0.2, 0.02, 0.08));
  ASSERT_TRUE(bowl.IsClosedSolid());
  const double inner_radius = 0.18;
  const Eigen::Vector3d inner_centre(0, 0, 0.2);
  const CollisionMesh box(MakeBox(Eigen::Vector3d::Constant(0.1)));
  for (const Eigen::Isometry3d& W :
       {Eigen::Isometry3d(Eigen::Isometry3d::Identity()), UglyFrame()}) {
    // A 0.1 m cube centred at z = 0.12: its top (0.17) is below the rim and its lower corners
    // are ~3 cm clear of the inner wall.
    const Eigen::Isometry3d T_box = W * At(0, 0, 0.12);
    EXPECT_FALSE(Collide(bowl, W, box, T_box));
    EXPECT_FALSE(Collide(box, T_box, bowl, W));
    const double clearance_to_sphere =
        inner_radius - (Eigen::Vector3d(0.05, 0.05, 0.07) - inner_centre).norm();
    const double clearance = Distance(bowl, W, box, T_box).distance_m;
    EXPECT_LE(clearance, clearance_to_sphere + 1e-9);  // facets lie inside the sphere
    EXPECT_GT(clearance, clearance_to_sphere - 1e-3);
    // Lowered onto the foot plane, it cuts through the floor.
    EXPECT_TRUE(Collide(bowl, W, box, W * At(0, 0, 0.05)));
  }
}

TEST(CollideTest, ScaledMeshGrowsAboutTheGivenCentre) {
  const TriangleMesh box = MakeBox(Eigen::Vector3d::Ones());
  // Boxes touching at x = 0.5. Growing a by 3 % about its centre makes them overlap ...
  const CollisionMesh grown(box, 1.03, Eigen::Vector3d::Zero());
  EXPECT_TRUE(Collide(grown, At(0), UnitBox(), At(1.0)));
  EXPECT_NEAR(MaxDepth(Contacts(grown, At(0), UnitBox(), At(1.0))), 0.015, 1e-9);
  EXPECT_NEAR(Distance(grown, At(0), UnitBox(), At(1.25)).distance_m, 0.235, 1e-9);
  // ... growing it about the centre of its touching face keeps that face in place.
  const CollisionMesh grown_from_face(box, 1.03, Eigen::Vector3d(0.5, 0, 0));
  EXPECT_FALSE(Collide(grown_from_face, At(0), UnitBox(), At(1.0)));
  EXPECT_TRUE(grown_from_face.Bounds().max().isApprox(Eigen::Vector3d(0.5, 0.515, 0.515)));
}

// Reference answers for two axis-aligned unit boxes whose centres differ by `delta` (in
// box a's frame): overlap iff every |delta_i| < 1; distance is the norm of the gaps.
bool BoxesOverlap(const Eigen::Vector3d& delta) { return (delta.cwiseAbs().array() < 1.0).all(); }
double BoxGap(const Eigen::Vector3d& delta) {
  return (delta.cwiseAbs().array() - 1.0).max(0.0).matrix().norm();
}

TEST(CollideTest, OneMeshReusedAcrossManyPosesAgreesWithClosedForm) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coordinate(-2.0, 2.0);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  const CollisionMesh copy = UnitBox();  // copies share the hierarchy
  int overlapping = 0;
  for (int i = 0; i < 300; ++i) {
    Eigen::Vector3d delta(coordinate(rng), coordinate(rng), coordinate(rng));
    // Stay clear of exact touching, which has its own tests.
    if (((delta.cwiseAbs().array() - 1.0).abs() < 1e-3).any()) continue;
    const Eigen::Isometry3d W =
        At(coordinate(rng), coordinate(rng), coordinate(rng)) *
        Rotated(angle(rng), Eigen::Vector3d(coordinate(rng), coordinate(rng), 1.0));
    const Eigen::Isometry3d T_b = W * At(delta.x(), delta.y(), delta.z());
    const bool expected = BoxesOverlap(delta);
    overlapping += expected;
    EXPECT_EQ(Collide(UnitBox(), W, copy, T_b), expected) << delta.transpose();
    EXPECT_NEAR(Distance(copy, W, UnitBox(), T_b).distance_m, BoxGap(delta), 1e-9)
        << delta.transpose();
  }
  EXPECT_GT(overlapping, 5);  // the sample exercises both answers
}

TEST(CollideTest, ConcurrentQueriesOnSharedMeshesMatchSerialOnes) {
  const CollisionMesh sphere(MakeSphere(0.1, 32, 16));
  const CollisionMesh box(MakeBox(Eigen::Vector3d(0.15, 0.1, 0.2)));
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coordinate(-0.25, 0.25);
  std::vector<Eigen::Isometry3d> poses;
  for (int i = 0; i < 200; ++i) {
    poses.push_back(At(coordinate(rng), coordinate(rng), coordinate(rng)) *
                    Rotated(10.0 * coordinate(rng), Eigen::Vector3d(1.0, coordinate(rng), 0.3)));
  }
  auto run = [&](int i) {
    return std::make_pair(Collide(sphere, At(0), box, poses[i]),
                          Distance(sphere, At(0), box, poses[i]).distance_m);
  };
  std::vector<std::pair<bool, double>> serial;
  for (int i = 0; i < static_cast<int>(poses.size()); ++i) serial.push_back(run(i));

  constexpr int kThreads = 4;
  std::vector<std::vector<std::pair<bool, double>>> parallel(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < static_cast<int>(poses.size()); ++i) parallel[t].push_back(run(i));
    });
  }
  for (std::thread& thread : threads) thread.join();
  for (int t = 0; t < kThreads; ++t) EXPECT_EQ(parallel[t], serial) << "thread " << t;
}

}  // namespace
}  // namespace packbot::geometry
