// Checks the shipped item library (tests/data/items): every mesh loads, is a closed,
// outward-oriented 2-manifold with positive volume and a plausible density, and the
// catalog has the coverage the benchmarks need.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "geometry/mass_properties.h"
#include "geometry/mesh.h"
#include "geometry/mesh_io.h"
#include "geometry/self_intersections.h"
#include "packing/items/catalog.h"
#include "packing/items/item_library.h"

namespace packbot::packing {
namespace {

const ItemLibrary& Library() {
  static const ItemLibrary lib = LoadItemLibrary("tests/data/items/items.json");
  return lib;
}

TEST(ShippedLibrary, EveryMeshIsAValidSolidWithPlausibleDensity) {
  const ItemLibrary& lib = Library();
  ASSERT_GE(lib.items.size(), 90u);
  for (const ItemRecord& item : lib.items) {
    SCOPED_TRACE(item.id);
    const geometry::TriangleMesh mesh = geometry::LoadMesh(lib.MeshPath(item));
    const geometry::MeshValidationReport report = geometry::ValidateMesh(mesh);
    ASSERT_TRUE(report.IsClosedManifold()) << report.ToString();
    // As loaded (assimp rounds to 32-bit floats), no two faces cross.
    const geometry::SelfIntersectionReport si = geometry::FindSelfIntersections(mesh);
    EXPECT_TRUE(si.checked);
    EXPECT_TRUE(si.face_pairs.empty()) << si.face_pairs.size() << " intersecting face pairs";
    const double volume = geometry::ComputeVolume_m3(mesh);
    EXPECT_GT(volume, 0.0);
    const double density = item.mass_kg / volume;
    EXPECT_GT(density, 20.0) << "kg/m^3";
    EXPECT_LT(density, 8000.0) << "kg/m^3";
    EXPECT_TRUE(mesh.Bounds().sizes().isApprox(item.size_m, 1e-6));
    EXPECT_NEAR(mesh.Bounds().center().norm(), 0.0, 1e-8);  // centred on the bounding box
    EXPECT_DOUBLE_EQ(item.friction, 0.7);
  }
}

TEST(ShippedLibrary, CoversTheCategoriesAndHardCases) {
  const ItemLibrary& lib = Library();
  std::map<std::string, int> categories;
  for (const auto& item : lib.items) ++categories[item.category];
  for (const char* c : {"food_box", "food_can", "bottle", "fruit", "kitchen", "tool", "toy",
                        "ball", "office"}) {
    EXPECT_GE(categories[c], 2) << c;
  }
  EXPECT_EQ(lib.Subset("ycb_video_15").size(), 15u);
  EXPECT_TRUE(lib.Contains("ycb_024_bowl"));
  EXPECT_TRUE(lib.Contains("ycb_056_tennis_ball"));
  // Tall thin items: height at least 4x the smaller footprint side.
  int tall_thin = 0;
  for (const auto& item : lib.items) {
    const Eigen::Vector3d s = item.size_m;
    if (s.maxCoeff() > 4.0 * s.minCoeff()) ++tall_thin;
  }
  EXPECT_GE(tall_thin, 5);
  // The shipped library is the whole catalog.
  EXPECT_EQ(lib.items.size(), ItemCatalog().size());
}

TEST(Catalog, IdsAreUniqueAndRecordsComplete) {
  std::set<std::string> ids;
  for (const auto& r : ItemCatalog()) {
    EXPECT_TRUE(ids.insert(r.record.id).second) << r.record.id;
    EXPECT_GT(r.record.mass_kg, 0.0) << r.record.id;
    EXPECT_FALSE(r.record.name.empty()) << r.record.id;
    EXPECT_TRUE(static_cast<bool>(r.build));
  }
  EXPECT_THROW(MeshDetailByName("ultra"), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::packing
