#include "geometry/mesh_io.h"

#include <gtest/gtest.h>

#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/length_unit.h"
#include "geometry/mesh.h"
#include "geometry/primitives.h"

namespace packbot::geometry {
namespace {

// bazel test runs in the runfiles root of the main workspace.
std::string Data(const std::string& rel) { return "geometry/test/data/" + rel; }

std::string TempPath(const std::string& name) {
  return (std::filesystem::path(::testing::TempDir()) / name).string();
}

std::string ReadBytes(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  EXPECT_TRUE(file) << "cannot open " << path;
  return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

void WriteBytes(const std::string& path, const std::string& bytes) {
  std::ofstream file(path, std::ios::binary);
  file << bytes;
  ASSERT_TRUE(file) << "cannot write " << path;
}

// A gtest parameter name made of the file name: "cube_mm.stl" -> "cube_mm_stl".
std::string TestName(std::string file) {
  for (char& c : file) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return file;
}

// Runs `load` and returns the MeshIoError message ("" and a test failure if none is thrown).
template <typename Load>
std::string MeshIoErrorOf(Load load) {
  try {
    load();
  } catch (const MeshIoError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a MeshIoError";
  return "";
}

// ----- good samples: all are the closed cube [0,1]^3 -----

struct GoodSample {
  std::string file;
  double scale = 1.0;
};

void PrintTo(const GoodSample& sample, std::ostream* out) { *out << sample.file; }

class GoodSampleTest : public ::testing::TestWithParam<GoodSample> {};

TEST_P(GoodSampleTest, LoadsAsClosedUnitCube) {
  const GoodSample& sample = GetParam();
  const TriangleMesh mesh = LoadMesh(Data("good/" + sample.file), {.scale = sample.scale});
  EXPECT_EQ(mesh.vertices_m.size(), 8u);
  EXPECT_EQ(mesh.faces.size(), 12u);
  const MeshValidationReport report = ValidateMesh(mesh);
  EXPECT_TRUE(report.IsClosedManifold()) << report.ToString();
  EXPECT_EQ(report.unreferenced_vertices, 0);
  const Eigen::AlignedBox3d bounds = mesh.Bounds();
  EXPECT_LT(bounds.min().cwiseAbs().maxCoeff(), 1e-9) << bounds.min().transpose();
  EXPECT_TRUE(bounds.max().isApprox(Eigen::Vector3d::Ones(), 1e-9)) << bounds.max().transpose();
  EXPECT_NEAR(mesh.SurfaceArea_m2(), 6.0, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(AllFormats, GoodSampleTest,
                         ::testing::Values(GoodSample{"cube.obj"}, GoodSample{"cube_objects.obj"},
                                           GoodSample{"cube_ascii.stl"},
                                           GoodSample{"cube_binary.stl"},
                                           GoodSample{"cube_mm.stl", 0.001}, GoodSample{"cube.ply"},
                                           GoodSample{"cube_big_endian.ply"},
                                           GoodSample{"cube.off"}, GoodSample{"cube.gltf"},
                                           GoodSample{"cube.glb"},
                                           GoodSample{"cube_mirrored.gltf"}),
                         [](const auto& info) { return TestName(info.param.file); });

TEST(LoadMeshTest, ScaleMultipliesFileCoordinates) {
  const TriangleMesh mm = LoadMesh(Data("good/cube_mm.stl"),
                                   {.max_extent_m = std::numeric_limits<double>::infinity()});
  EXPECT_TRUE(mm.Bounds().max().isApprox(Eigen::Vector3d::Constant(1000.0), 1e-12));
  const TriangleMesh metres = LoadMesh(Data("good/cube_mm.stl"), {.scale = MetresPerUnit(LengthUnit::kMillimetre)});
  EXPECT_TRUE(metres.Bounds().max().isApprox(Eigen::Vector3d::Constant(1.0), 1e-12));
  const TriangleMesh half = LoadMesh(Data("good/cube.obj"), {.scale = 0.5});
  EXPECT_TRUE(half.Bounds().max().isApprox(Eigen::Vector3d::Constant(0.5), 1e-12));
}

TEST(LoadMeshTest, RefusesAMeshTooBigForAnItemAndSuggestsTheUnit) {
  // A 1000-unit cube read as metres: 1 km. As millimetres it is 1 m, so the message says so.
  const std::string message = MeshIoErrorOf([&] { LoadMesh(Data("good/cube_mm.stl")); });
  EXPECT_NE(message.find("cube_mm.stl"), std::string::npos) << message;
  EXPECT_NE(message.find("1000 m across"), std::string::npos) << message;
  EXPECT_NE(message.find("--unit mm"), std::string::npos) << message;
  EXPECT_NE(message.find("--max-extent-m"), std::string::npos) << message;
  // The same from memory, and a limit of its own.
  std::ifstream file(Data("good/cube_mm.stl"), std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  EXPECT_NE(MeshIoErrorOf([&] { LoadMeshFromMemory(bytes, "stl"); }).find("--unit mm"), std::string::npos);
  EXPECT_NO_THROW(LoadMeshFromMemory(bytes, "stl", {.max_extent_m = 1000.5}));
  EXPECT_NE(MeshIoErrorOf([&] { LoadMesh(Data("good/cube.obj"), {.max_extent_m = 0.0}); }).find("max_extent_m"),
            std::string::npos);
}

TEST(LengthUnitTest, NamesAndFactors) {
  EXPECT_EQ(ParseLengthUnit("mm"), LengthUnit::kMillimetre);
  EXPECT_EQ(ParseLengthUnit("Inch"), LengthUnit::kInch);
  EXPECT_EQ(ParseLengthUnit("metres"), LengthUnit::kMetre);
  EXPECT_EQ(ParseLengthUnit(LengthUnitName(LengthUnit::kCentimetre)), LengthUnit::kCentimetre);
  EXPECT_DOUBLE_EQ(MetresPerUnit(LengthUnit::kInch), 0.0254);
  EXPECT_DOUBLE_EQ(MetresPerUnit(LengthUnit::kMillimetre), 0.001);
  try {
    ParseLengthUnit("feet");
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("use m, cm, mm or in"), std::string::npos) << e.what();
  }
}

TEST(LoadMeshTest, RejectsScaleThatIsNotFiniteAndPositive) {
  for (const double scale : {0.0, -0.001, std::nan(""), std::numeric_limits<double>::infinity()}) {
    const std::string message =
        MeshIoErrorOf([&] { LoadMesh(Data("good/cube.obj"), {.scale = scale}); });
    EXPECT_NE(message.find("scale"), std::string::npos) << message;
    EXPECT_NE(message.find("cube.obj"), std::string::npos) << message;
  }
}

TEST(LoadMeshTest, ExtensionIsCaseInsensitive) {
  const std::string path = TempPath("CUBE.STL");
  WriteBytes(path, ReadBytes(Data("good/cube_binary.stl")));
  EXPECT_TRUE(ValidateMesh(LoadMesh(path)).IsClosedManifold());
}

TEST(LoadMeshFromMemoryTest, LoadsBytesWithFormatHint) {
  const std::string stl = ReadBytes(Data("good/cube_binary.stl"));
  for (const std::string hint : {"stl", ".STL"}) {
    const TriangleMesh mesh = LoadMeshFromMemory(stl, hint);
    EXPECT_EQ(mesh.vertices_m.size(), 8u) << hint;
    EXPECT_TRUE(ValidateMesh(mesh).IsClosedManifold()) << hint;
  }
  const TriangleMesh glb = LoadMeshFromMemory(ReadBytes(Data("good/cube.glb")), "glb");
  EXPECT_TRUE(ValidateMesh(glb).IsClosedManifold());
  EXPECT_TRUE(glb.Bounds().max().isApprox(Eigen::Vector3d::Ones(), 1e-9));
}

TEST(LoadMeshFromMemoryTest, RejectsBadInput) {
  EXPECT_NE(MeshIoErrorOf([] {
              LoadMeshFromMemory("solid x\nendsolid x\n", "step");
            }).find("unsupported format hint 'step'"),
            std::string::npos);
  EXPECT_NE(MeshIoErrorOf([] { LoadMeshFromMemory("", "obj"); }).find("empty"), std::string::npos);
  const std::string truncated = ReadBytes(Data("bad/truncated.stl"));
  EXPECT_NE(
      MeshIoErrorOf([&] { LoadMeshFromMemory(truncated, "stl"); }).find("declares 12 triangles"),
      std::string::npos);
}

// ----- bad files -----

TEST(LoadMeshTest, MissingFileIsAnError) {
  const std::string message = MeshIoErrorOf([] { LoadMesh(Data("bad/does_not_exist.obj")); });
  EXPECT_NE(message.find("does_not_exist.obj"), std::string::npos) << message;
  EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
}

TEST(LoadMeshTest, DirectoryIsAnError) {
  const std::string message = MeshIoErrorOf([] { LoadMesh(Data("good")); });
  EXPECT_NE(message.find("not a regular file"), std::string::npos) << message;
}

TEST(LoadMeshTest, UnsupportedExtensionListsSupportedOnes) {
  const std::string path = TempPath("cube.step");
  WriteBytes(path, ReadBytes(Data("good/cube.obj")));
  const std::string message = MeshIoErrorOf([&] { LoadMesh(path); });
  EXPECT_NE(message.find("cube.step"), std::string::npos) << message;
  EXPECT_NE(message.find(".obj, .stl, .ply, .off, .gltf, .glb"), std::string::npos) << message;
}

struct BadFile {
  std::string file;
  // A phrase the message must contain besides the file name (the diagnosis).
  std::string diagnosis;
};

void PrintTo(const BadFile& bad, std::ostream* out) { *out << bad.file; }

class UnloadableFileTest : public ::testing::TestWithParam<BadFile> {};

TEST_P(UnloadableFileTest, ThrowsMeshIoErrorNamingTheFile) {
  const BadFile& bad = GetParam();
  const std::string message = MeshIoErrorOf([&] { LoadMesh(Data("bad/" + bad.file)); });
  EXPECT_NE(message.find(bad.file), std::string::npos) << message;
  EXPECT_NE(message.find(bad.diagnosis), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(
    Catalog, UnloadableFileTest,
    ::testing::Values(
        BadFile{"empty.obj", "the file is empty"},
        BadFile{"garbage.stl", "it is truncated or not an STL file"},
        BadFile{"truncated.stl",
                "declares 12 triangles, which take 684 bytes, but the file has 184"},
        BadFile{"out_of_range.obj", "refers to vertex 99, but the file has 4 vertices"},
        BadFile{"no_faces.obj", "contains no triangles"},
        // assimp alone would skip the "v .5 0 0" lines and renumber the vertices silently.
        BadFile{"leading_dot.obj", "OBJ line 3 'v .5 0 0' is not \"v x y z\""},
        BadFile{"text_not_mesh.ply", "does not start with the line \"ply\""},
        // assimp alone would loop forever on this one.
        BadFile{"truncated_header.ply", "no \"end_header\" line"},
        // assimp alone would pad the missing faces with copies of the last one.
        BadFile{"truncated_faces.ply", "declares 12 'face' elements, but the file ends after 7"},
        // assimp alone would clamp the index to the last vertex.
        BadFile{"out_of_range.off", "refers to vertex '99', but the file has 8 vertices"},
        // assimp alone would abort the process (an assertion in its triangulation).
        BadFile{"truncated.off", "declares 6 faces, but it ends after 4"},
        // assimp alone would leak what it allocated before failing.
        BadFile{"truncated_ascii.stl", "expected \"vertex x y z\", found the end of the file"},
        // Found by fuzzing: assimp alone would allocate the 4 GB the JSON chunk declares.
        BadFile{"chunk_4gb.glb", "declares 4294902184 bytes, more than the 856 left"},
        // Declared sizes beyond the data: assimp refuses the text glTFs in its own terms and
        // loads the GLB; these name the entry and both sizes.
        BadFile{"buffer_4gb.gltf", "buffer 0 declares 4000000000 bytes but its embedded data holds 168"},
        BadFile{"view_4gb.gltf", "buffer view 0 spans 4000000000 bytes from byte 0 of buffer 0, which has 168"},
        BadFile{"buffer_999.glb", "buffer 0 declares 999 bytes but the GLB's binary chunk holds 168"},
        BadFile{"accessor_3e8.gltf",
                "accessor 0 declares 300000000 elements, 3600000000 bytes of buffer view 0, which has 96"},
        BadFile{"zeros_3e8.gltf", "accessor 0 declares 300000000 elements (3600000000 bytes) without a buffer view"}),
    [](const auto& info) { return TestName(info.param.file); });

// Inputs that assimp 5.2 would misread silently (or hang or crash on) are rejected first.
TEST(LoadMeshFromMemoryTest, RejectsWhatAssimpWouldMisread) {
  struct Case {
    std::string format, bytes, diagnosis;
  };
  const std::string ply_header =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const std::vector<Case> cases = {
      // assimp ignores indented lines: the face would vanish.
      {"obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n f 1 2 3\n", "starts with white space"},
      // assimp skips a "v" line with 5 numbers and renumbers the rest.
      {"obj", "v 0 0 0\nv 1 0 0 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n", "is not \"v x y z\""},
      // assimp drops OFF faces with more than 9 corners.
      {"off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n10 0 1 2 0 1 2 0 1 2 0\n", "has 10 corners"},
      // assimp ignores unknown PLY header lines.
      {"ply", "ply\nformat ascii 1.0\nelement vertex 3\nbogus\n", "is not a PLY header line"},
      // assimp reads the count of an element it has no name for from the name (found by
      // fuzzing: "element 5555face 8" allocated 91 GB); elements it skips that way misread
      // the rest.
      {"ply", "ply\nformat ascii 1.0\nelement 5555face 8\n", "names an element that starts with a digit"},
      {"ply",
       "ply\nformat ascii 1.0\nelement camera 1\nproperty float view_px\nelement vertex 3\n",
       "follows 1 'camera' elements, whose count assimp 5.2 reads as 0"},
      // assimp ends a line at a lone carriage return, the checks do not (found by fuzzing).
      {"off", "OFF\n#s\r3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "is a carriage return that does not end a line"},
      // assimp reads a missing ASCII PLY value as 0.
      {"ply", ply_header + "0 0 0\n1 0\n0 1 0\n3 0 1 2\n", "holds 2 values but the header"},
      // assimp fails on a form feed between words, and leaks.
      {"stl", "solid a\nfacet\fnormal 0 0 1\n", "control character 12"},
      // Bytes the glTF readers refuse go to assimp's other importers, several of which crash
      // on them (found by fuzzing).
      {"glb", "geometrynode JSON{\"as", "does not start with the 4 bytes \"glTF\""},
      {"glb", " {\"asset\": {\"version\": \"2.0\"}}", "it looks like a text glTF: read it as gltf"},
      {"glb", "glTF\x02", "it ends inside its 12-byte GLB header, after 5 bytes"},
      {"glb", std::string("glTF\1\0\0\0\x0c\0\0\0", 12), "binary glTF 1.0"},
      {"glb", std::string("glTF\3\0\0\0\x0c\0\0\0", 12), "declares version 3; GLB version 2 is read"},
      // The header's length does not stop assimp from reading (and allocating) the JSON chunk.
      {"glb", std::string("glTF\2\0\0\0\0\0\0\0\xff\xff\xff\x7fJSON{}", 22),
       "GLB chunk at byte 12 declares 2147483647 bytes, more than the 2 left"},
      {"glb", std::string("glTF\2\0\0\0\x0e\0\0\0\0\0", 14), "ends inside the header of its JSON chunk"},
      {"glb", std::string("glTF\2\0\0\0\x16\0\0\0\2\0\0\0BIN\0{}", 22), "is not the JSON chunk"},
      {"gltf", "scal{vertexarray (attrib", "its JSON does not start with '{'"},
      {"gltf", R"({"asset": {"version": "1.0"}, "meshes": {}})", "glTF 1.0 file, which is not read"},
  };
  for (const Case& c : cases) {
    const std::string message = MeshIoErrorOf([&] { LoadMeshFromMemory(c.bytes, c.format); });
    EXPECT_NE(message.find(c.diagnosis), std::string::npos) << message;
  }
}

// Property: every prefix of a good file either throws MeshIoError or loads as a mesh that
// ValidateMesh flags, unless the cut lost nothing but the end of the text (then it is the
// whole cube). Never a crash, a hang or another exception type.
TEST(LoadMeshFromMemoryTest, EveryTruncationThrowsOrIsFlaggedByValidation) {
  for (const std::string file : {"cube_binary.stl", "cube_ascii.stl", "cube.obj", "cube.ply",
                                 "cube_big_endian.ply", "cube.off", "cube.glb", "cube.gltf"}) {
    const std::string bytes = ReadBytes(Data("good/" + file));
    const std::string format = file.substr(file.rfind('.') + 1);
    for (size_t length = 0; length < bytes.size(); ++length) {
      try {
        const TriangleMesh mesh = LoadMeshFromMemory(bytes.substr(0, length), format);
        if (ValidateMesh(mesh).IsClosedManifold()) {
          EXPECT_EQ(mesh.faces.size(), 12u) << file << " cut to " << length << " bytes";
          EXPECT_TRUE(mesh.Bounds().max().isApprox(Eigen::Vector3d::Ones()))
              << file << " cut to " << length << " bytes";
        }
      } catch (const MeshIoError&) {
      } catch (const std::exception& e) {
        ADD_FAILURE() << file << " cut to " << length << " bytes: " << e.what();
      }
    }
  }
}

TEST(LoadMeshTest, NanVertexIsKeptForValidation) {
  const TriangleMesh mesh = LoadMesh(Data("bad/nan.obj"));
  const MeshValidationReport report = ValidateMesh(mesh);
  EXPECT_EQ(report.num_vertices, 8);
  EXPECT_EQ(report.num_faces, 12);
  EXPECT_EQ(report.non_finite_vertices, 1);
  EXPECT_FALSE(report.IsWellFormed());
  // Every finite corner of the cube is still there, once: nothing was merged with the NaN.
  int finite_corners = 0;
  for (const Eigen::Vector3d& v : mesh.vertices_m) {
    if (!v.allFinite()) {
      EXPECT_EQ(v.head<2>(), Eigen::Vector2d(1, 1));
      continue;
    }
    EXPECT_TRUE((v.array() == 0.0 || v.array() == 1.0).all()) << v.transpose();
    ++finite_corners;
  }
  EXPECT_EQ(finite_corners, 7);
}

TEST(LoadMeshTest, ManyNanVerticesDoNotRewireFaces) {
  // assimp's JoinIdenticalVertices treats NaN as equal to anything; the loader must not let
  // it rewire faces. A strip of triangles whose every 5th vertex is NaN must come back with
  // each face on its own (distinct) vertices.
  std::ostringstream obj;
  const int n = 60;
  for (int i = 0; i < n; ++i) {
    if (i % 5 == 0) {
      obj << "v nan " << i << " 0\n";
    } else {
      obj << "v " << i << " " << (i % 2) << " " << 0.5 * i << "\n";
    }
  }
  for (int i = 1; i + 2 <= n; ++i) obj << "f " << i << " " << i + 1 << " " << i + 2 << "\n";
  const TriangleMesh mesh =
      LoadMeshFromMemory(obj.str(), "obj", {.max_extent_m = std::numeric_limits<double>::infinity()});
  ASSERT_EQ(mesh.faces.size(), static_cast<size_t>(n - 2));
  EXPECT_EQ(mesh.vertices_m.size(), static_cast<size_t>(n));
  EXPECT_EQ(ValidateMesh(mesh).non_finite_vertices, n / 5);
  for (int f = 0; f < n - 2; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int i = f + k;  // 0-based input vertex of this corner
      const Eigen::Vector3d& v = mesh.vertices_m[mesh.faces[f][k]];
      if (i % 5 == 0) {
        EXPECT_TRUE(std::isnan(v.x())) << "face " << f;
        EXPECT_EQ(v.y(), i) << "face " << f;
      } else {
        EXPECT_EQ(v, Eigen::Vector3d(i, i % 2, 0.5 * i)) << "face " << f;
      }
    }
  }
}

TEST(LoadMeshTest, OpenBoxLoadsAndReportsItsHole) {
  const MeshValidationReport report = ValidateMesh(LoadMesh(Data("bad/open_box.obj")));
  EXPECT_EQ(report.num_faces, 10);
  EXPECT_TRUE(report.IsWellFormed()) << report.ToString();
  EXPECT_EQ(report.boundary_edges, 4);  // the rim of the missing top
  EXPECT_FALSE(report.IsClosedManifold());
}

TEST(LoadMeshTest, FlippedCubeLoadsAndReportsInsideOut) {
  const MeshValidationReport report = ValidateMesh(LoadMesh(Data("bad/flipped.obj")));
  EXPECT_EQ(report.num_faces, 12);
  EXPECT_EQ(report.boundary_edges, 0);
  EXPECT_EQ(report.inconsistent_orientation_edges, 0);
  EXPECT_TRUE(report.inside_out) << report.ToString();
  EXPECT_FALSE(report.IsClosedManifold());
}

// ----- saving -----

// Parses `count` vertices "x y z" with strtod (double precision) from the text after the
// header: OBJ "v" lines or the vertex lines of an ASCII PLY file.
std::vector<Eigen::Vector3d> TextVertices(const std::string& text, size_t count) {
  std::vector<Eigen::Vector3d> out;
  const bool ply = text.rfind("ply\n", 0) == 0;
  std::istringstream lines(ply ? text.substr(text.find("end_header\n") + 11) : text);
  std::string line;
  while (out.size() < count && std::getline(lines, line)) {
    if (!ply && line.rfind("v ", 0) != 0) continue;
    const char* p = line.c_str() + (ply ? 0 : 2);
    char* end = nullptr;
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k) {
      v[k] = std::strtod(p, &end);
      p = end;
    }
    out.push_back(v);
  }
  return out;
}

// The float64 vertices of a binary PLY file written by SavePly.
std::vector<Eigen::Vector3d> BinaryPlyVertices(const std::string& bytes, size_t count) {
  const std::string end_header = "end_header\n";
  const size_t start = bytes.find(end_header) + end_header.size();
  std::vector<Eigen::Vector3d> out(count);
  for (size_t i = 0; i < count; ++i) {
    for (int k = 0; k < 3; ++k) {
      std::uint64_t bits = 0;
      for (int b = 7; b >= 0; --b) {
        bits = (bits << 8) | static_cast<unsigned char>(bytes[start + 24 * i + 8 * k + b]);
      }
      out[i][k] = std::bit_cast<double>(bits);
    }
  }
  return out;
}

struct SaveFormat {
  std::string name;
  std::string extension;
  void (*save)(const TriangleMesh&, const std::string&);
};

void PrintTo(const SaveFormat& format, std::ostream* out) { *out << format.name; }

class SaveTest : public ::testing::TestWithParam<SaveFormat> {};

TEST_P(SaveTest, RoundTripPreservesSphere) {
  const SaveFormat& format = GetParam();
  const TriangleMesh sphere = MakeSphere(0.05);
  ASSERT_TRUE(ValidateMesh(sphere).IsClosedManifold());
  const std::string path = TempPath("sphere_" + format.name + format.extension);
  format.save(sphere, path);

  const TriangleMesh loaded = LoadMesh(path);
  ASSERT_EQ(loaded.vertices_m.size(), sphere.vertices_m.size());
  ASSERT_EQ(loaded.faces.size(), sphere.faces.size());
  EXPECT_TRUE(ValidateMesh(loaded).IsClosedManifold());
  // assimp stores coordinates as float32: below 6.25 cm its resolution is 2^-28 m = 3.7e-9 m,
  // so a coordinate can move by half of that, plus the file's own rounding ("%.9g" text).
  // 1e-9 is out of reach through assimp; SaveTest.FileHoldsCoordinatesToOneNanometre checks
  // the files themselves to that precision.
  constexpr double kAssimpFloatTolerance_m = 0x1p-29 + 0.05 * 5e-9;
  double max_error_m = 0.0;
  for (size_t f = 0; f < sphere.faces.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& original = sphere.vertices_m[sphere.faces[f][k]];
      const Eigen::Vector3d& back = loaded.vertices_m[loaded.faces[f][k]];
      max_error_m = std::max(max_error_m, (original - back).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LE(max_error_m, kAssimpFloatTolerance_m);
}

TEST_P(SaveTest, FileHoldsCoordinatesToOneNanometre) {
  const SaveFormat& format = GetParam();
  const TriangleMesh sphere = MakeSphere(0.05);
  const std::string path = TempPath("sphere_precision_" + format.name + format.extension);
  format.save(sphere, path);
  const std::string bytes = ReadBytes(path);
  const size_t n = sphere.vertices_m.size();
  const std::vector<Eigen::Vector3d> written =
      format.name == "ply_binary" ? BinaryPlyVertices(bytes, n) : TextVertices(bytes, n);
  ASSERT_EQ(written.size(), sphere.vertices_m.size());
  for (size_t i = 0; i < written.size(); ++i) {
    if (format.name == "ply_binary") {
      EXPECT_EQ(written[i], sphere.vertices_m[i]) << "vertex " << i;
    } else {
      EXPECT_LE((written[i] - sphere.vertices_m[i]).cwiseAbs().maxCoeff(), 1e-9) << "vertex " << i;
    }
  }
}

TEST_P(SaveTest, SavingTwiceGivesIdenticalBytes) {
  const SaveFormat& format = GetParam();
  const TriangleMesh sphere = MakeSphere(0.05);
  const std::string first = TempPath("first_" + format.name + format.extension);
  const std::string second = TempPath("second_" + format.name + format.extension);
  format.save(sphere, first);
  format.save(sphere, second);
  const std::string bytes = ReadBytes(first);
  EXPECT_FALSE(bytes.empty());
  EXPECT_TRUE(bytes == ReadBytes(second));
}

TEST_P(SaveTest, UnwritablePathIsAnError) {
  const SaveFormat& format = GetParam();
  const std::string path = TempPath("no_such_directory/box" + format.extension);
  const std::string message = MeshIoErrorOf([&] { format.save(MakeBox({1, 1, 1}), path); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
}

TEST_P(SaveTest, RejectsOutOfRangeFaceWithoutWriting) {
  const SaveFormat& format = GetParam();
  TriangleMesh mesh = MakeBox({1, 1, 1});
  mesh.faces.emplace_back(0, 1, 8);
  const std::string path = TempPath("bad_face_" + format.name + format.extension);
  EXPECT_THROW(format.save(mesh, path), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(path));
}

INSTANTIATE_TEST_SUITE_P(
    Formats, SaveTest,
    ::testing::Values(
        SaveFormat{"obj", ".obj",
                   [](const TriangleMesh& m, const std::string& p) { SaveObj(m, p); }},
        SaveFormat{"ply_ascii", ".ply",
                   [](const TriangleMesh& m, const std::string& p) { SavePly(m, p); }},
        SaveFormat{"ply_binary", ".ply",
                   [](const TriangleMesh& m, const std::string& p) { SavePly(m, p, true); }}),
    [](const ::testing::TestParamInfo<SaveFormat>& info) { return info.param.name; });

TEST(SaveObjTest, WritesExpectedText) {
  TriangleMesh mesh;
  mesh.vertices_m = {{0, 0, 0}, {0.1, -0.0, 0}, {0, 1.0 / 3.0, 1e-12}};
  mesh.faces = {{0, 1, 2}};
  const std::string path = TempPath("triangle.obj");
  SaveObj(mesh, path);
  EXPECT_EQ(ReadBytes(path),
            "# packbot TriangleMesh: 3 vertices, 1 faces, coordinates in metres\n"
            "v 0 0 0\n"
            "v 0.1 -0 0\n"
            "v 0 0.333333333 1e-12\n"
            "f 1 2 3\n");
}

TEST(SavePlyTest, WritesExpectedHeaderAndSizes) {
  const TriangleMesh box = MakeBox({1, 1, 1});
  const std::string header =
      "ply\n"
      "format binary_little_endian 1.0\n"
      "comment packbot TriangleMesh, coordinates in metres\n"
      "element vertex 8\n"
      "property double x\nproperty double y\nproperty double z\n"
      "element face 12\n"
      "property list uchar int vertex_indices\n"
      "end_header\n";
  const std::string path = TempPath("box_binary.ply");
  SavePly(box, path, true);
  const std::string bytes = ReadBytes(path);
  EXPECT_EQ(bytes.substr(0, header.size()), header);
  EXPECT_EQ(bytes.size(), header.size() + 8 * 3 * 8 + 12 * (1 + 3 * 4));
  // First face: count byte 3, then three little-endian int32 indices.
  const size_t face0 = header.size() + 8 * 3 * 8;
  EXPECT_EQ(bytes[face0], 3);
  EXPECT_EQ(bytes.substr(face0 + 1, 4), std::string("\0\0\0\0", 4));
  EXPECT_EQ(bytes.substr(face0 + 5, 4), std::string("\2\0\0\0", 4));
}

}  // namespace
}  // namespace packbot::geometry
