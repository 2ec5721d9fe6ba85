#include "packing/items/item_library.h"

#include <gtest/gtest.h>

#include <string>

namespace packbot::packing {
namespace {

const char* kGood = R"({"format": "packbot-items/1", "detail": "coarse", "items": [
  {"id": "box_a", "name": "Box A", "category": "food_box", "mesh": "meshes/box_a.ply",
   "mass_kg": 0.4, "friction": 0.6, "class": "box", "dims_source": "plausible",
   "size_m": [0.1, 0.2, 0.3], "subsets": ["ycb_video_15"]},
  {"id": "box_b", "category": "food_box", "mesh": "/abs/box_b.ply", "mass_kg": 0.5},
  {"id": "part_c", "category": "spare part", "mesh": "cad/part_c.stl", "unit": "mm", "mass_kg": 0.2,
   "sku": "PC-0042", "barcodes": [4006381333931, "x"]}]})";

std::string Error(const std::string& json) {
  try {
    ParseItemLibrary(json, "lib.json", "/root");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(ItemLibrary, ParsesAndRoundTrips) {
  const ItemLibrary lib = ParseItemLibrary(kGood, "lib.json", "/data/items");
  ASSERT_EQ(lib.items.size(), 3u);
  EXPECT_EQ(lib.detail, "coarse");
  const ItemRecord& a = lib.Find("box_a");
  EXPECT_DOUBLE_EQ(a.friction, 0.6);
  EXPECT_EQ(lib.MeshPath(a), "/data/items/meshes/box_a.ply");
  EXPECT_EQ(lib.MeshPath(lib.Find("box_b")), "/abs/box_b.ply");
  EXPECT_EQ(lib.Find("box_b").class_tag, "box_b");   // default: its own class
  EXPECT_DOUBLE_EQ(lib.Find("box_b").friction, 0.7);  // default friction
  EXPECT_EQ(lib.Subset("ycb_video_15").size(), 1u);
  EXPECT_EQ(a.mesh_unit, geometry::LengthUnit::kMetre);  // default: metres
  EXPECT_EQ(lib.Find("part_c").mesh_unit, geometry::LengthUnit::kMillimetre);
  const std::string json = ItemLibraryToJson(lib);
  EXPECT_NE(json.find(R"("unit": "mm")"), std::string::npos);
  EXPECT_EQ(json.find(R"("unit": "m")"), std::string::npos);  // metres are not written
  // A user's own category and fields survive the round trip.
  EXPECT_EQ(lib.Find("part_c").category, "spare part");
  ASSERT_EQ(lib.Find("part_c").extra_fields.size(), 2u);
  EXPECT_EQ(lib.Find("part_c").extra_fields[0].first, "barcodes");
  EXPECT_NE(json.find(R"("sku": "PC-0042")"), std::string::npos) << json;
  EXPECT_NE(json.find(R"("barcodes": [4006381333931,"x"])"), std::string::npos) << json;
  const ItemLibrary back = ParseItemLibrary(json, "again.json", "/data/items");
  EXPECT_EQ(ItemLibraryToJson(back), json);
}

TEST(ItemLibrary, UnknownIdSuggestsNearMatches) {
  const ItemLibrary lib = ParseItemLibrary(kGood, "lib.json", "");
  try {
    lib.Find("box_c");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean: box_a"), std::string::npos) << e.what();
  }
}

TEST(ItemLibrary, RejectsMalformedFilesNamingTheField) {
  EXPECT_NE(Error("{").find("not valid JSON"), std::string::npos);
  EXPECT_NE(Error(R"({"format": "x", "items": []})").find("format"), std::string::npos);
  EXPECT_NE(Error(R"({"format": "packbot-items/1", "items": []})").find("is empty"),
            std::string::npos);
  const std::string head = R"({"format": "packbot-items/1", "items": [)";
  EXPECT_NE(Error(head + R"({"id": "a", "category": "food_box", "mesh": "a.ply"}]})")
                .find("items[0] (a).mass_kg: is missing"),
            std::string::npos);
  EXPECT_NE(Error(head + R"({"id": "a", "category": "food_box", "mesh": "a.ply", "mass_kg": -1}]})")
                .find("positive"),
            std::string::npos);
  EXPECT_NE(Error(head + R"({"id": "a", "category": "", "mesh": "a", "mass_kg": 1}]})")
                .find("items[0] (a).category: must not be empty"),
            std::string::npos);
  EXPECT_NE(Error(head + R"({"id": "a", "category": "toy", "mesh": "a", "mass_kg": 1},
                            {"id": "a", "category": "toy", "mesh": "b", "mass_kg": 1}]})")
                .find("duplicate id"),
            std::string::npos);
  EXPECT_NE(Error(head + R"({"id": "a", "category": "toy", "mesh": "a", "mass_kg": 1,
                             "friction": 5}]})")
                .find("friction"),
            std::string::npos);
  EXPECT_NE(Error(head + R"({"id": "a", "category": "toy", "mesh": "a", "unit": "furlong", "mass_kg": 1}]})")
                .find("items[0] (a).unit: unknown length unit 'furlong'"),
            std::string::npos);
  EXPECT_NE(Error(head + R"({"id": "a", "category": "toy", "mesh": "a", "mass_kg": "1"}]})")
                .find("must be a number"),
            std::string::npos);
  EXPECT_THROW(LoadItemLibrary("/nonexistent/items.json"), std::runtime_error);
}

}  // namespace
}  // namespace packbot::packing
