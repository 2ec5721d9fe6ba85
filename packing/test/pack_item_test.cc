#include "packing/pack_item.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "geometry/mesh_io.h"
#include "geometry/primitives.h"
#include "packing/items/item_library.h"

namespace packbot::packing {
namespace {

const ItemLibrary& Library() {
  static const ItemLibrary lib = LoadItemLibrary("tests/data/items/items.json");
  return lib;
}

TEST(PackItem, LoadsAnOrderWithCopiesSharingTheirMesh) {
  const auto items =
      LoadOrder(Library(), {"ycb_003_cracker_box", "ycb_025_mug", "ycb_003_cracker_box"});
  ASSERT_EQ(items.size(), 3u);
  EXPECT_EQ(items[0].instance_id, "ycb_003_cracker_box");
  EXPECT_EQ(items[2].instance_id, "ycb_003_cracker_box#2");
  EXPECT_EQ(items[0].mesh.get(), items[2].mesh.get());  // loaded once
  EXPECT_EQ(items[0].class_tag, items[2].class_tag);
  // Cracker box: 60 x 158 x 210 mm, 411 g, centred on its bounding box.
  EXPECT_NEAR(items[0].mass_kg, 0.411, 1e-12);
  EXPECT_NEAR(items[0].BoundingBoxVolume_m3(), 0.060 * 0.158 * 0.210, 1e-6);
  EXPECT_NEAR(items[0].com_mesh_m.norm(), 0.0, 1e-6);
  EXPECT_GT(items[0].volume_m3, 0.95 * 0.060 * 0.158 * 0.210);
  // The mug's handle moves its centre of mass off the cup's axis.
  EXPECT_GT(std::abs(items[1].com_mesh_m.x()) + std::abs(items[1].com_mesh_m.y()), 1e-3);
  EXPECT_GT(items[1].inertia_com_kg_m2.trace(), 0.0);
}

TEST(PackItem, RejectsBadOrders) {
  EXPECT_THROW(LoadOrder(Library(), {}), std::invalid_argument);
  try {
    LoadOrder(Library(), {"ycb_025_mugg"});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ycb_025_mug"), std::string::npos) << e.what();
  }
  ItemLibrary broken = Library();
  broken.items.front().mesh = "meshes/does_not_exist.ply";
  try {
    LoadOrder(broken, {broken.items.front().id});
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("does_not_exist.ply"), std::string::npos) << e.what();
  }
}

// A one-item library whose mesh is a 10 cm cube with all faces pointing inwards.
ItemLibrary InsideOutCubeLibrary(const std::string& name) {
  const std::string dir = std::string(std::getenv("TEST_TMPDIR")) + "/" + name;
  std::filesystem::create_directories(dir);
  geometry::TriangleMesh cube = geometry::MakeBox({0.1, 0.1, 0.1});
  for (auto& f : cube.faces) std::swap(f[1], f[2]);
  geometry::SavePly(cube, dir + "/cube.ply");
  ItemLibrary lib;
  lib.root_dir = dir;
  ItemRecord r;
  r.id = r.name = r.class_tag = "cube";
  r.category = "test";
  r.mesh = "cube.ply";
  r.mass_kg = 0.5;
  r.size_m = {0.1, 0.1, 0.1};
  lib.items.push_back(r);
  return lib;
}

TEST(PackItem, RepairsAMeshOnLoadAndSaysSo) {
  const ItemLibrary lib = InsideOutCubeLibrary("repair");
  LoadOrderOptions options;
  std::vector<std::string> heard;
  options.on_repair = [&](const std::string& id, const std::string& path,
                          const geometry::MeshRepairReport& report) {
    heard.push_back(id + " " + std::filesystem::path(path).filename().string() + " " +
                    report.Summary());
  };
  const auto items = LoadOrder(lib, {"cube", "cube"}, options);
  ASSERT_EQ(items.size(), 2u);
  EXPECT_NEAR(items[0].volume_m3, 1e-3, 1e-9);
  ASSERT_EQ(heard.size(), 1u);  // once per product
  EXPECT_NE(heard[0].find("cube cube.ply reversed the vertex order of 12 faces"), std::string::npos)
      << heard[0];
}

TEST(PackItem, StrictLoadingRefusesAMeshThatNeedsRepair) {
  const ItemLibrary lib = InsideOutCubeLibrary("strict");
  LoadOrderOptions strict;
  strict.repair.reset();
  try {
    LoadOrder(lib, {"cube"}, strict);
    FAIL();
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("item 'cube'"), std::string::npos) << what;
    EXPECT_NE(what.find("inwards"), std::string::npos) << what;
    EXPECT_NE(what.find("--strict-meshes"), std::string::npos) << what;
  }
}

TEST(PackItem, KeepsTheMeshUnitForReloading) {
  ItemLibrary lib = Library();
  ItemRecord& r = lib.items.front();
  // The same file read in centimetres is a hundredth of the size.
  r.mesh_unit = geometry::LengthUnit::kCentimetre;
  const auto items = LoadOrder(lib, {r.id});
  EXPECT_EQ(items[0].mesh_unit, geometry::LengthUnit::kCentimetre);
  EXPECT_TRUE(items[0].bounds_mesh_m.sizes().isApprox(0.01 * Library().items.front().size_m, 1e-6));
}

}  // namespace
}  // namespace packbot::packing
