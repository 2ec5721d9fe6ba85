#include "geometry/gltf_structure.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace packbot::geometry {
namespace {

// A triangle: 3 float positions (36 bytes) and 3 short indices (6 bytes) in one 44-byte
// buffer; `buffer`, `views` and `accessors` replace the JSON arrays.
std::string Doc(const std::string& buffer, const std::string& views, const std::string& accessors) {
  return R"({"asset": {"version": "2.0"}, "buffers": [)" + buffer + R"(], "bufferViews": [)" + views +
         R"(], "accessors": [)" + accessors + "]}";
}
const std::string kBuffer =
    R"({"byteLength": 44, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAABAAIAAAA="})";
const std::string kViews =
    R"({"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 6})";
const std::string kAccessors =
    R"({"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
       {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"})";

std::string ProblemOf(const std::string& json, const GltfDataSources& sources = {}) {
  const auto problem = GltfStructureProblem(json, sources);
  return problem ? *problem : "";
}

TEST(GltfStructure, AcceptsAConsistentDocument) {
  EXPECT_EQ(ProblemOf(Doc(kBuffer, kViews, kAccessors)), "");
}

TEST(GltfStructure, LeavesWhatIsNotAGltfToAssimp) {
  EXPECT_EQ(ProblemOf("not json {"), "");
  EXPECT_EQ(ProblemOf("[1, 2]"), "");
  EXPECT_EQ(ProblemOf(Doc(R"({"byteLength": "many"})", "", "")), "");
}

TEST(GltfStructure, ABufferMayNotDeclareMoreThanItsDataHolds) {
  const std::string big =
      R"({"byteLength": 45, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAABAAIAAAA="})";
  EXPECT_NE(ProblemOf(Doc(big, kViews, kAccessors)).find("buffer 0 declares 45 bytes but its embedded data holds 44"),
            std::string::npos);
  // A GLB's buffer without a URI is its binary chunk.
  GltfDataSources glb;
  glb.bin_chunk_bytes = 40;
  EXPECT_NE(ProblemOf(Doc(R"({"byteLength": 44})", kViews, kAccessors), glb)
                .find("buffer 0 declares 44 bytes but the GLB's binary chunk holds 40"),
            std::string::npos);
  glb.bin_chunk_bytes = 44;
  EXPECT_EQ(ProblemOf(Doc(R"({"byteLength": 44})", kViews, kAccessors), glb), "");
  // Only buffer 0 is the binary chunk; another buffer without a URI (an extension's) is not.
  EXPECT_EQ(ProblemOf(Doc(R"({"byteLength": 44}, {"byteLength": 4000})", kViews, kAccessors), glb), "");
}

TEST(GltfStructure, AnExternalBufferIsMeasuredOnDisk) {
  const std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / "gltf_structure_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "data.bin", std::ios::binary) << std::string(40, '\0');
  GltfDataSources sources;
  sources.directory = dir.string();
  const std::string doc = Doc(R"({"byteLength": 44, "uri": "data.bin"})", kViews, kAccessors);
  EXPECT_NE(ProblemOf(doc, sources).find("buffer 0 declares 44 bytes but its file 'data.bin' holds 40"),
            std::string::npos);
  // Read from memory, external buffers are not sized here (assimp cannot open them either).
  EXPECT_EQ(ProblemOf(doc), "");
  // URIs are percent-encoded.
  std::ofstream(dir / "my part.bin", std::ios::binary) << std::string(40, '\0');
  EXPECT_NE(ProblemOf(Doc(R"({"byteLength": 44, "uri": "my%20part.bin"})", kViews, kAccessors), sources)
                .find("its file 'my%20part.bin' holds 40"),
            std::string::npos);
}

TEST(GltfStructure, AnOddEntryDoesNotHideTheOthers) {
  // An accessor of an unknown component type (assimp's to name if used), then a huge one.
  const std::string accessors =
      R"({"bufferView": 0, "componentType": 5124, "count": 3, "type": "VEC3"},
         {"bufferView": 0, "componentType": 5126, "count": 300000000, "type": "VEC3"})";
  EXPECT_NE(ProblemOf(Doc(kBuffer, kViews, accessors)).find("accessor 1 declares 300000000 elements"),
            std::string::npos);
  // A buffer of odd shape keeps the later buffers' indices.
  const std::string buffers = R"({"byteLength": "x"}, )" + kBuffer;
  EXPECT_NE(ProblemOf(Doc(buffers, R"({"buffer": 1, "byteLength": 45})", "")).find("of buffer 1, which has 44"),
            std::string::npos);
}

TEST(GltfStructure, StridesAndOffsetsCannotWrapTheBound) {
  // (count - 1) x stride = 2^28 x 2^36 = 2^64 would wrap to 0.
  EXPECT_NE(ProblemOf(Doc(kBuffer, R"({"buffer": 0, "byteLength": 36, "byteStride": 68719476736})", ""))
                .find("byteStride of 68719476736; glTF allows 4 to 252"),
            std::string::npos);
  const std::string huge_offset =
      R"({"bufferView": 0, "byteOffset": 18446744073709551610, "componentType": 5126, "count": 1, "type": "VEC3"})";
  EXPECT_NE(ProblemOf(Doc(kBuffer, kViews, huge_offset)).find("bytes of buffer view 0, which has 36"),
            std::string::npos);
  const std::string many_strided = R"({"buffer": 0, "byteLength": 36, "byteStride": 252})";
  EXPECT_NE(ProblemOf(Doc(kBuffer, many_strided,
                          R"({"bufferView": 0, "componentType": 5126, "count": 73201365045148468, "type": "VEC3"})"))
                .find("more than 2^40 bytes of buffer view 0"),
            std::string::npos);
}

TEST(GltfStructure, ViewsStayInsideTheirBuffers) {
  EXPECT_NE(ProblemOf(Doc(kBuffer, R"({"buffer": 0, "byteOffset": 8, "byteLength": 37})", ""))
                .find("buffer view 0 spans 37 bytes from byte 8 of buffer 0, which has 44"),
            std::string::npos);
  EXPECT_NE(ProblemOf(Doc(kBuffer, R"({"buffer": 1, "byteLength": 4})", "")).find("refers to buffer 1 of 1"),
            std::string::npos);
}

TEST(GltfStructure, AccessorsStayInsideTheirViewsWithTheirStride) {
  // Three VEC3 floats at a 16-byte stride need 2 x 16 + 12 = 44 bytes.
  const std::string strided = R"({"buffer": 0, "byteLength": 44, "byteStride": 16})";
  const std::string three = R"({"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"})";
  EXPECT_EQ(ProblemOf(Doc(kBuffer, strided, three)), "");
  const std::string short_view = R"({"buffer": 0, "byteLength": 43, "byteStride": 16})";
  EXPECT_NE(ProblemOf(Doc(kBuffer, short_view, three))
                .find("accessor 0 declares 3 elements, 44 bytes of buffer view 0, which has 43"),
            std::string::npos);
  const std::string offset = R"({"bufferView": 0, "byteOffset": 4, "componentType": 5126, "count": 3, "type": "VEC3"})";
  EXPECT_NE(ProblemOf(Doc(kBuffer, kViews, offset)).find("40 bytes of buffer view 0, which has 36"),
            std::string::npos);
  EXPECT_NE(ProblemOf(Doc(kBuffer, kViews, R"({"bufferView": 2, "componentType": 5126, "count": 1, "type": "VEC3"})"))
                .find("refers to buffer view 2 of 2"),
            std::string::npos);
  // An accessor without a view is zeros: a few are fine, gigabytes are refused.
  EXPECT_EQ(ProblemOf(Doc(kBuffer, kViews, R"({"componentType": 5126, "count": 1000, "type": "VEC3"})")), "");
  EXPECT_NE(ProblemOf(Doc(kBuffer, kViews, R"({"componentType": 5126, "count": 300000000, "type": "VEC3"})"))
                .find("without a buffer view"),
            std::string::npos);
}

}  // namespace
}  // namespace packbot::geometry
