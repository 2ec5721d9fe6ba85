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

// assimp hands what its glTF 2.0 reader refuses to every other importer: all of it is a
// problem here.
TEST(GltfStructure, RefusesWhatIsNotAGltf2Document) {
  EXPECT_NE(ProblemOf("quick3do0blender").find("its JSON does not start with '{'"), std::string::npos);
  EXPECT_NE(ProblemOf("").find("does not start with '{'"), std::string::npos);
  EXPECT_NE(ProblemOf("[1, 2]").find("does not start with '{'"), std::string::npos);
  EXPECT_NE(ProblemOf("\xEF\xBB\xBF{}").find("byte order mark"), std::string::npos);
  EXPECT_NE(ProblemOf(R"({"asset": )").find("its JSON does not parse (parse error at line 1"),
            std::string::npos);
  // Ill-formed UTF-8 (rapidjson in assimp reads it; found by fuzzing with a buffer that then
  // overflowed).
  EXPECT_NE(ProblemOf("{\"asset\": {\"version\": \"2.0\"}, \"na\x92me\": 1}").find("does not parse"),
            std::string::npos);
  EXPECT_NE(ProblemOf("glTF\x02").find("it looks like a binary glTF"), std::string::npos);
  // nlohmann reports an out-of-range number as another exception type; rapidjson refuses it too.
  EXPECT_NE(ProblemOf(R"({"asset": {"version": "2.0"}, "x": 1e400})").find("its JSON does not parse (number overflow"),
            std::string::npos);
  // The error names no raw byte of the input.
  EXPECT_EQ(ProblemOf("{\"asset\": \x92}").find('\x92'), std::string::npos);
  // rapidjson (assimp) finds the first of a repeated key, nlohmann keeps the last: the checks
  // would see other data than assimp reads.
  EXPECT_NE(ProblemOf(R"({"asset": 1, "asset": {"version": "2.0"}})").find("repeats the key \"asset\" in one object"),
            std::string::npos);
  EXPECT_EQ(ProblemOf(R"({"asset": {"version": "2.0"}, "a": {"x": 1}, "b": {"x": 1}})"), "") << "per object";
  // rapidjson parses recursively: deep nesting overflows assimp's stack.
  EXPECT_NE(ProblemOf(R"({"asset": {"version": "2.0"}, "x": )" + std::string(200, '[') + std::string(200, ']') + "}")
                .find("nests arrays and objects more than 128 deep"),
            std::string::npos);
  EXPECT_EQ(ProblemOf(R"({"asset": {"version": "2.0"}, "x": )" + std::string(100, '[') + std::string(100, ']') + "}"), "");
  EXPECT_NE(ProblemOf(R"({"buffers": []})").find("no \"asset\" object"), std::string::npos);
  EXPECT_NE(ProblemOf(R"({"asset": {}})").find("declares no version"), std::string::npos);
  EXPECT_NE(ProblemOf(R"({"asset": {"version": 2}})").find("declares version 2;"), std::string::npos);
  EXPECT_NE(ProblemOf(R"({"asset": {"version": "3.0"}})").find("declares version 3.0;"), std::string::npos);
  EXPECT_NE(ProblemOf(R"({"asset": {"version": "1.0"}})").find("glTF 1.0 file, which is not read"),
            std::string::npos);
  // assimp's sniffing reads "profile" and refuses the file when it is not an object.
  EXPECT_NE(ProblemOf(R"({"asset": {"version": "2.0", "profile": 1}})").find("a \"profile\" that is not an object"),
            std::string::npos);
  EXPECT_EQ(ProblemOf(R"({"asset": {"version": "2.0", "profile": {"api": "WebGL"}}})"), "");
  // What the file declares is shown printable and short.
  const std::string odd_version = ProblemOf(R"({"asset": {"version": "\u001b[31m3.0 and then a lot more text"}})");
  EXPECT_NE(odd_version.find("declares version ?[31m3.0 and then a ...;"), std::string::npos) << odd_version;
  EXPECT_LT(ProblemOf(R"({"asset": {"version": "2.0"}, "x": 1)" + std::string(5000, '0') + "e400}").size(), 400u);
}

// assimp 5.2.5 crashes on an indexed line loop (found by fuzzing) and asks for 2^64 - 2 faces
// for a strip or fan of fewer than 2 indices; without indices it reads all of them.
TEST(GltfStructure, RefusesIndexedPrimitivesAssimpMisreads) {
  const auto with_mesh = [](const std::string& primitive) {
    std::string doc = Doc(kBuffer, kViews, kAccessors);
    doc.pop_back();
    return doc + R"(, "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}, )" + primitive + "]}]}";
  };
  EXPECT_EQ(ProblemOf(with_mesh(R"({"attributes": {"POSITION": 0}, "indices": 1})")), "");
  for (const int mode : {0, 1, 3, 4, 5, 6}) {
    EXPECT_EQ(ProblemOf(with_mesh(R"({"attributes": {"POSITION": 0}, "indices": 1, "mode": )" + std::to_string(mode) +
                                  "}")),
              "")
        << "mode " << mode << " of 3 indices";
  }
  EXPECT_EQ(ProblemOf(with_mesh(R"({"attributes": {"POSITION": 0}, "mode": 2})")), "") << "not indexed";
  EXPECT_NE(ProblemOf(with_mesh(R"({"attributes": {"POSITION": 0}, "indices": 1, "mode": 2})"))
                .find("mesh 0's primitive 1 is an indexed line loop (mode 2)"),
            std::string::npos);
  const std::string one_index = R"({"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
       {"bufferView": 1, "componentType": 5123, "count": 1, "type": "SCALAR"})";
  std::string doc = Doc(kBuffer, kViews, one_index);
  doc.pop_back();
  doc += R"(, "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "mode": 6}]}]})";
  EXPECT_NE(ProblemOf(doc).find("mesh 0's primitive 0 is a triangle fan (mode 6) of 1 indices (accessor 1), fewer "
                                "than the 3 one triangle needs"),
            std::string::npos);
  // Without indices assimp counts the positions, in unsigned 32-bit arithmetic (found by
  // fuzzing: allocations of 64 GB).
  EXPECT_NE(ProblemOf(with_mesh(R"({"attributes": {"NORMAL": 0}, "mode": 3})"))
                .find("mesh 0's primitive 1 is a line strip (mode 3) of 0 positions (it has no POSITION), fewer than "
                      "the 2 one line needs"),
            std::string::npos);
  std::string one_position = Doc(kBuffer, kViews, R"({"bufferView": 0, "componentType": 5126, "count": 1, "type": "VEC3"})");
  one_position.pop_back();
  EXPECT_NE((ProblemOf(one_position + R"(, "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "mode": 5}]}]})"))
                .find("is a triangle strip (mode 5) of 1 positions (accessor 0)"),
            std::string::npos);
  EXPECT_EQ(ProblemOf(one_position + R"(, "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "mode": 0}]}]})"),
            "")
      << "one point";
  // The count is required (assimp would read 0).
  EXPECT_NE(ProblemOf(Doc(kBuffer, kViews, R"({"bufferView": 0, "componentType": 5126, "type": "VEC3"})"))
                .find("accessor 0 declares no element count"),
            std::string::npos);
}

TEST(GltfStructure, EmbeddedDataMustBeWholeBase64) {
  // assimp decodes a non-base64 character as 0 and reads past a payload whose length is not
  // a multiple of 4 (found by fuzzing).
  const std::string prefix = R"({"byteLength": 3, "uri": "data:application/octet-stream;base64,)";
  EXPECT_EQ(ProblemOf(Doc(prefix + R"(AAAA"})", "", "")), "");
  EXPECT_EQ(ProblemOf(Doc(R"({"byteLength": 2, "uri": "data:application/octet-stream;base64,AAA="})", "", "")), "");
  EXPECT_NE(ProblemOf(Doc(prefix + R"(AA@A"})", "", ""))
                .find("buffer 0's data URI holds a character that is not base64 (byte 64 at character 2"),
            std::string::npos);
  EXPECT_NE(ProblemOf(Doc(prefix + R"(A=AA"})", "", "")).find("not base64"), std::string::npos);
  EXPECT_NE(ProblemOf(Doc(prefix + R"(AAAAA"})", "", "")).find("holds 5 base64 characters, not a multiple of 4"),
            std::string::npos);
  // assimp keeps offsets into a data URI in a signed char.
  const std::string long_header = R"({"byteLength": 3, "uri": "data:application/)" + std::string(120, 'x') +
                                  R"(;base64,AAAA"})";
  EXPECT_NE(ProblemOf(Doc(long_header, "", "")).find("buffer 0's data URI has a header (before the ',') of 144 characters"),
            std::string::npos);
  const std::string image = R"({"asset": {"version": "2.0"}, "images": [{"uri": "data:image/png;base64,AB\nC"}]})";
  EXPECT_NE(ProblemOf(image).find("image 0's data URI holds a character that is not base64 (byte 10"),
            std::string::npos);
}

TEST(GltfStructure, ReadsTheJsonUpToANulAsAssimpDoes) {
  // Some exporters pad a GLB's JSON chunk with NUL bytes; assimp stops reading there.
  EXPECT_EQ(ProblemOf(Doc(kBuffer, kViews, kAccessors) + std::string("\0\0\0", 3)), "");
  EXPECT_NE(ProblemOf(std::string(R"({"asset": {"version": "2.0"})") + '\0' + "}").find("does not parse"),
            std::string::npos);
}

TEST(GltfStructure, LeavesFieldsOfUnexpectedTypesToAssimp) {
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
