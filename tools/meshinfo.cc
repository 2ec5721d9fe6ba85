// meshinfo: inspect a mesh file the way the packing planner sees it.
//
// Prints the validation report, mass properties, convex hull, the planar-stable poses
// with their quasi-static probabilities, and writes the top-down (H_t) and bottom-up (H_b)
// heightmaps of the most probable pose as PNG images.
//
// Exit codes: 0 success; 1 the mesh is not a closed, consistently oriented solid (the report
// says why); 2 bad command line or unreadable file.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "geometry/convex_hull.h"
#include "geometry/heightmap.h"
#include "geometry/image_io.h"
#include "geometry/length_unit.h"
#include "geometry/mass_properties.h"
#include "geometry/mesh.h"
#include "geometry/mesh_io.h"
#include "geometry/mesh_repair.h"
#include "geometry/pose.h"
#include "geometry/self_intersections.h"
#include "geometry/stable_poses.h"
#include "packing/execution/plan_execution.h"
#include "robot/sim/convex_decomposition.h"
#include "robot/sim/decomposition_fidelity.h"
#include "tools/cli_util.h"

namespace {

using namespace packbot::geometry;

constexpr char kDescription[] = R"(meshinfo FILE [options]

Inspects a triangle mesh the way the packing planner sees it:
  1. validation: non-finite vertices, out-of-range indices, degenerate faces, open
     (boundary) and non-manifold edges, bow-tie vertices, inconsistent or inward
     orientation; then the repair the planner's tools make on load (merged vertices,
     dropped duplicate faces, collapsed zero-area faces, reversed faces, holes up to
     --max-hole-m filled), each change listed (--strict: none, the mesh as loaded), and
     self-intersecting face pairs (CGAL);
  2. mass properties of the solid (divergence theorem): volume, mass, centre of mass and
     inertia about it, in the mesh file's frame, SI units;
  3. the convex hull (CGAL);
  4. planar-stable resting poses (Goldberg et al. 1999) sorted by quasi-static
     probability, as roll/pitch with R = Ry(pitch) Rx(roll) (yaw free);
  5. PNG images of the top-down map H_t and bottom-up map H_b of the most probable pose
     (dissertation Sec. 2.3.2), written to --png-dir as <name>_top.png / <name>_bottom.png;
  6. with --sim-shapes, the physics simulator's convex decomposition (HACD, cached like
     simulate's) and how faithful it is: rays on a 2 mm grid from the six axis directions,
     the fraction where the hulls stand more than 4 mm proud of the mesh (a filled dish or
     hollow) and the largest excess.

Formats read (through assimp): .obj .stl (ASCII or binary) .ply .off .gltf .glb.
Coordinates are taken as metres; use --unit mm (cm, in) for files in millimetres
(centimetres, inches), or --scale F for any other factor. A mesh more than 3 m across is
refused as implausible for an item, with the unit that would make it item-sized;
--max-extent-m raises the limit.

Exit status: 0 ok, 1 the mesh is not a closed oriented solid after repair (mass properties
and poses need one), 2 bad arguments or a file that cannot be read.)";

int Run(int argc, char** argv) {
  CLI::App app{kDescription, "meshinfo"};
  std::string file;
  double scale = 1.0;
  double density = 1000.0;
  double mass = 0.0;
  double resolution = 0.002;
  int max_poses = 10;
  std::string png_dir = ".";
  bool no_png = false;
  bool sim_shapes = false;
  std::string cache_dir;
  packbot::robot::sim::ConvexDecompositionOptions dopt;
  app.add_option("file", file, "mesh file to inspect")->required();
  std::string unit;
  double max_extent_m = packbot::geometry::MeshLoadOptions{}.max_extent_m;
  auto* scale_option = app.add_option("--scale", scale, "multiply file coordinates by this to get metres")
                           ->capture_default_str();
  app.add_option("--unit", unit, "unit of the file's coordinates: m, cm, mm or in")->excludes(scale_option);
  app.add_option("--max-extent-m", max_extent_m, "refuse meshes larger than this (metres)")
      ->capture_default_str();
  app.add_option("--density-kg-m3", density, "uniform density for mass properties")
      ->capture_default_str();
  app.add_option("--mass-kg", mass, "total mass; overrides --density-kg-m3 when > 0");
  app.add_option("--resolution-m", resolution, "heightmap resolution")->capture_default_str();
  app.add_option("--max-poses", max_poses, "how many stable poses to list")
      ->capture_default_str();
  app.add_option("--png-dir", png_dir, "directory for the heightmap PNGs")
      ->capture_default_str();
  app.add_flag("--no-png", no_png, "do not write heightmap images");
  bool strict = false;
  MeshRepairOptions repair_options;
  app.add_flag("--strict", strict, "no repair: inspect the mesh as loaded");
  app.add_option("--max-hole-m", repair_options.max_hole_diameter_m,
                 "repair: fill holes up to this many metres across")
      ->capture_default_str();
  app.add_flag("--sim-shapes", sim_shapes, "also the simulator's convex decomposition and its fidelity");
  app.add_option("--cache-dir", cache_dir, "cache of convex decompositions (default ~/.cache/packbot/hulls)");
  app.add_option("--concavity", dopt.concavity, "decomposition: HACD concavity (fraction of the diagonal)")
      ->capture_default_str();
  app.add_option("--max-hulls", dopt.max_hulls, "decomposition: most convex pieces")->capture_default_str();
  app.add_option("--max-input-faces", dopt.max_input_faces, "decomposition: faces kept before HACD")
      ->capture_default_str();
  std::string method = "auto";
  app.add_option("--method", method, "decomposition: hacd (once, as configured) or auto (finer HACD where the pieces fill a hollow)")->capture_default_str();
  app.add_flag("--extra-distance-points", dopt.add_extra_distance_points,
               "decomposition: HACD's extra distance points (thin walls)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    if (!unit.empty()) scale = MetresPerUnit(ParseLengthUnit(unit));
  } catch (const std::exception& e) {
    std::cerr << "meshinfo: --unit: " << e.what() << "\n";
    return 2;
  }
  try {
    dopt.method = packbot::robot::sim::ParseDecompositionMethod(method);
  } catch (const std::exception& e) {
    std::cerr << "meshinfo: --method: " << e.what() << "\n";
    return 2;
  }
  if (!(resolution > 0.0) || max_poses < 0) {
    std::cerr << "meshinfo: --resolution-m must be > 0 and --max-poses >= 0\n";
    return 2;
  }

  const std::string path = packbot::tools::ResolveUserPath(file);
  TriangleMesh mesh;
  try {
    MeshLoadOptions options;
    options.scale = scale;
    options.max_extent_m = max_extent_m;
    mesh = LoadMesh(path, options);
  } catch (const std::exception& e) {
    std::cerr << "meshinfo: " << e.what() << "\n";
    return 2;
  }

  std::printf("file: %s\n\n== validation ==\n", path.c_str());
  MeshValidationReport report = ValidateMesh(mesh);
  std::printf("%s", report.ToString().c_str());
  if (!strict) {
    std::printf("\n== repair ==\n");
    MeshRepairReport repair;
    try {
      repair = RepairMesh(mesh, repair_options);
    } catch (const std::invalid_argument& e) {
      std::cerr << "meshinfo: --max-hole-m: " << e.what() << "\n";
      return 2;
    }
    const std::vector<std::string> actions = repair.Actions();
    if (actions.empty()) std::printf("nothing to repair\n");
    for (const std::string& a : actions) std::printf("  - %s\n", a.c_str());
    if (repair.Changed()) {
      report = ValidateMesh(mesh);
      std::printf("after repair:\n%s", report.ToString().c_str());
    }
  }
  {
    const SelfIntersectionReport si = FindSelfIntersections(mesh, 20);
    std::printf("\n== self-intersections ==\n");
    if (!si.checked) {
      std::printf("not checked (the faces do not form a polygon mesh)\n");
    } else if (si.face_pairs.empty()) {
      std::printf("none\n");
    } else {
      std::printf("%zu%s intersecting face pairs (the solid is ill-defined there: volume and "
                  "heightmaps are approximate); first:",
                  si.face_pairs.size(), si.truncated ? "+" : "");
      for (size_t k = 0; k < si.face_pairs.size() && k < 5; ++k) {
        std::printf(" (%d, %d)", si.face_pairs[k].first, si.face_pairs[k].second);
      }
      std::printf("\n");
    }
  }
  const Eigen::AlignedBox3d bounds = mesh.Bounds();
  if (report.non_finite_vertices == 0 && !mesh.vertices_m.empty()) {
    const Eigen::Vector3d size = bounds.sizes();
    std::printf("bounding box: min [%.6f, %.6f, %.6f] m, size [%.6f, %.6f, %.6f] m\n",
                bounds.min().x(), bounds.min().y(), bounds.min().z(), size.x(), size.y(),
                size.z());
    std::printf("surface area: %.6g m^2\n", mesh.SurfaceArea_m2());
  }
  if (!report.IsClosedManifold()) {
    std::printf("\nThe mesh is not a closed, consistently oriented solid:\n");
    for (const auto& p : report.Problems()) std::printf("  - %s\n", p.c_str());
    std::printf("Mass properties, stable poses and heightmaps need one; fix the mesh first.\n");
    return 1;
  }

  try {
    const MassProperties mp = mass > 0.0 ? ComputeMassPropertiesFromMass(mesh, mass)
                                         : ComputeMassPropertiesFromDensity(mesh, density);
    std::printf("\n== mass properties (%s) ==\n",
                mass > 0.0 ? "given mass" : ("density " + std::to_string(density) + " kg/m^3").c_str());
    std::printf("volume: %.9g m^3\nmass: %.6g kg\n", mp.volume_m3, mp.mass_kg);
    std::printf("centre of mass: [%.6f, %.6f, %.6f] m (mesh frame)\n", mp.com_m.x(),
                mp.com_m.y(), mp.com_m.z());
    std::printf("inertia about COM (kg m^2, mesh axes):\n");
    for (int r = 0; r < 3; ++r) {
      std::printf("  [%12.6g %12.6g %12.6g]\n", mp.inertia_com_kg_m2(r, 0),
                  mp.inertia_com_kg_m2(r, 1), mp.inertia_com_kg_m2(r, 2));
    }
    std::printf("principal moments: %.6g %.6g %.6g kg m^2\n", mp.principal_moments_kg_m2.x(),
                mp.principal_moments_kg_m2.y(), mp.principal_moments_kg_m2.z());

    const TriangleMesh hull = ConvexHull(mesh);
    const double hull_volume = ComputeVolume_m3(hull);
    std::printf("\n== convex hull ==\nvertices: %zu, faces: %zu, volume: %.9g m^3, solidity: %.3f\n",
                hull.vertices_m.size(), hull.faces.size(), hull_volume, mp.volume_m3 / hull_volume);

    const auto poses = ComputeStablePoses(mesh, mp.com_m);
    std::printf("\n== stable poses (%zu, showing %d) ==\n", poses.size(),
                std::min<int>(max_poses, static_cast<int>(poses.size())));
    std::printf("  #  probability   roll_rad  pitch_rad  com_height_m  margin_m  support normal (mesh)\n");
    for (int k = 0; k < static_cast<int>(poses.size()) && k < max_poses; ++k) {
      const StablePose& p = poses[k];
      std::printf("%3d  %11.4f  %9.4f  %9.4f  %12.4f  %8.4f  [%.3f, %.3f, %.3f]\n", k,
                  p.probability, p.roll_rad, p.pitch_rad, p.com_height_m, p.stability_margin_m,
                  p.support_normal_mesh.x(), p.support_normal_mesh.y(), p.support_normal_mesh.z());
    }

    if (!no_png && !poses.empty()) {
      HeightmapOptions hopt;
      hopt.resolution_m = resolution;
      const ItemHeightmaps maps = ComputeItemHeightmaps(mesh, poses.front().R_rest_mesh, hopt);
      const std::string dir = packbot::tools::ResolveUserPath(png_dir);
      std::filesystem::create_directories(dir);
      const std::string stem = std::filesystem::path(path).stem().string();
      const std::string top_png = (std::filesystem::path(dir) / (stem + "_top.png")).string();
      const std::string bottom_png =
          (std::filesystem::path(dir) / (stem + "_bottom.png")).string();
      const int ppc = std::max(1, 200 / std::max(maps.top.nx(), maps.top.ny()));
      const double height = maps.bbox_size_m.z();
      WritePng(RenderHeightmap(maps.top, height, ppc, /*zero_is_empty=*/true), top_png);
      WritePng(RenderHeightmap(maps.bottom, height, ppc), bottom_png);
      std::printf("\n== heightmaps of pose 0 (%d x %d cells at %.4f m, height %.4f m) ==\n",
                  maps.top.nx(), maps.top.ny(), resolution, height);
      std::printf("H_t: %s\nH_b: %s\n", top_png.c_str(), bottom_png.c_str());
    }

    if (sim_shapes) {
      namespace sim = packbot::robot::sim;
      const sim::ConvexDecomposition d = sim::DecomposeConvex(
          mesh, dopt, cache_dir.empty() ? packbot::packing::DefaultDecompositionCacheDir()
                                        : std::filesystem::path(packbot::tools::ResolveUserPath(cache_dir)));
      sim::DecompositionFidelityOptions fopt;
      fopt.excess_tolerance_m = dopt.proud_tolerance_m;
      const sim::DecompositionFidelity f = sim::MeasureDecompositionFidelity(mesh, d.hulls, fopt);
      size_t vertices = 0;
      for (const auto& h : d.hulls) vertices += h.vertices_m.size();
      std::printf("\n== simulator shapes (%s) ==\nconvex pieces: %zu, %zu vertices%s\n", method.c_str(),
                  d.hulls.size(), vertices, d.from_cache ? " (cached)" : "");
      std::printf("proud of the mesh by more than %.1f mm: %.1f %% of rays (worst direction %.1f %%), "
                  "largest excess %.1f mm\n",
                  fopt.excess_tolerance_m * 1e3, 100.0 * f.proud_fraction, 100.0 * f.worst_proud_fraction,
                  f.max_excess_m * 1e3);
      const char* names[] = {"+x", "-x", "+y", "-y", "+z", "-z"};
      std::printf("  rays along");
      for (int k = 0; k < 6; ++k) std::printf("  %s %5.1f %%", names[k], 100.0 * f.directions[k].proud_fraction());
      std::printf("\n");
    }
  } catch (const std::exception& e) {
    std::cerr << "meshinfo: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return Run(argc, argv); }
