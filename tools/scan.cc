// scan: in-hand scanning (dissertation Ch. 4). A recording of an item turned in a person's
// hands in front of an RGB-D camera, the item marked in the first frame -> a mask per frame
// (BackFlow), a registered, fused point cloud and a closed mesh, and an items.json entry.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <algorithm>
#include <iostream>
#include <optional>
#include <mutex>
#include <string>

#include "geometry/atomic_file.h"
#include "geometry/mesh_io.h"
#include "packing/benchmark/parallel_for.h"
#include "packing/items/item_library.h"
#include "packing/pack_item.h"
#include "perception/camera/pinhole_camera.h"
#include "perception/synthetic/inhand_dataset.h"
#include "perception/synthetic/inhand_recording.h"
#include "perception/synthetic/inhand_sequence.h"
#include "reconstruction/icp_registration.h"
#include "reconstruction/reconstruction_error.h"
#include "reconstruction/recording_scan.h"
#include "tools/cli_util.h"

namespace {

using namespace packbot;

constexpr char kDescription[] = R"(scan [options] RECORDING
Reconstructs an item from an in-hand RGB-D recording (the dissertation's Ch. 4 pipeline):
BackFlow segments the item in every frame from the first frame's mask, keyframes (every
10th frame, nearer ones when a step does not register) are registered with SIFT + RANSAC
and point-to-plane ICP, a pose graph with loop closures joins them, 2 mm voxels fuse them
(colour outliers and lonely points dropped), and a Poisson surface closes the model.

  scan REC --out item.ply [--mass-kg M] [--id ID]    scan a recording
  scan --demo --out item.ply [--item ID]             generate a synthetic recording (as
                                                      inhandgen does) and scan it; prints the
                                                      model's error against the true mesh

RECORDING (as inhandgen writes it): camera.json, colour/NNNNNN.png (RGB), depth/NNNNNN.png
(16-bit, camera.json's depth_scale_m per unit), mask/000000.png (the item's pixels non-zero
in the first frame; more masks are used only with --masks-from recorded).
Writes: the mesh (--out, .ply or .obj; metres, centred on its bounding box), the masks
(--masks DIR, default OUT_masks/), a contact sheet of masks over frames (--sheet, default
OUT_sheet.png) and, with --mass-kg, an items.json holding the new item (--items-json,
default OUT.items.json) that pack and the benches load. Progress goes to stderr.

Exit status: 0 ok, 1 the scan failed (too little registered, no surface), 2 bad input.)";

std::string Stem(const std::string& path) {
  const std::filesystem::path p(path);
  return (p.parent_path() / p.stem()).string();
}

int Run(int argc, char** argv) {
  CLI::App app{kDescription, "scan"};
  std::string recording, out, masks_dir, sheet, items_json, id, name, category = "household", masks_from = "backflow";
  std::string demo_item = "ycb_005_tomato_soup_can", library_path, work_dir;
  double mass_kg = 0.0;
  int max_frames = 0, width = 640, demo_frames = 0, threads = 2;
  bool demo = false;
  app.add_option("recording", recording, "recording directory");
  app.add_option("--out", out, "mesh to write (.ply or .obj)")->required();
  app.add_option("--masks", masks_dir, "directory for the masks (default: OUT_masks)");
  app.add_option("--masks-from", masks_from, "backflow (segment) or recorded (the recording's own mask of every frame)")
      ->capture_default_str();
  app.add_option("--sheet", sheet, "contact sheet PNG (default: OUT_sheet.png)");
  app.add_option("--max-frames", max_frames, "scan only the first N frames (0: all; --demo renders only these)");
  app.add_option("--mass-kg", mass_kg, "the item's mass: with it an items.json entry is written");
  app.add_option("--id", id, "item id of the entry (default: the mesh file's stem)");
  app.add_option("--name", name, "item name of the entry (default: the id)");
  app.add_option("--category", category, "item category of the entry")->capture_default_str();
  app.add_option("--items-json", items_json, "items.json to write (default: OUT.items.json)");
  app.add_flag("--demo", demo, "generate a synthetic recording and scan it");
  app.add_option("--item", demo_item, "--demo: library item to scan")->capture_default_str();
  app.add_option("--library", library_path, "--demo: items.json (default: the shipped library)");
  app.add_option("--width", width, "--demo: image width (640 is the SR300's)")->capture_default_str();
  app.add_option("--frames", demo_frames, "--demo: frames to generate (default: the sequence's own)");
  app.add_option("--work", work_dir, "--demo: where the recording goes (default: OUT_recording)");
  app.add_option("--threads", threads, "--demo: frames rendered in parallel")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  reconstruction::RecordingScanOptions options;
  try {
    options.masks = reconstruction::ParseMaskSource(masks_from);
  } catch (const std::exception& e) {
    std::cerr << "scan: --masks-from: " << e.what() << "\n";
    return 2;
  }
  options.max_frames = max_frames;
  if (demo == !recording.empty()) {
    std::cerr << "scan: give a RECORDING directory or --demo (not both); see --help\n";
    return 2;
  }
  if (max_frames < 0 || mass_kg < 0.0 || width < 64 || width % 4 != 0 || demo_frames < 0) {
    std::cerr << "scan: --max-frames and --frames must be >= 0, --mass-kg >= 0, --width a multiple of 4 >= 64\n";
    return 2;
  }
  out = tools::ResolveUserPath(out);
  const std::string ext = std::filesystem::path(out).extension().string();
  if (ext != ".ply" && ext != ".obj") {
    std::cerr << "scan: --out must end in .ply or .obj (got '" << out << "')\n";
    return 2;
  }
  if (masks_dir.empty()) masks_dir = Stem(out) + "_masks";
  sheet = sheet.empty() ? Stem(out) + "_sheet.png" : tools::ResolveUserPath(sheet);
  items_json = items_json.empty() ? Stem(out) + ".items.json" : tools::ResolveUserPath(items_json);
  if (id.empty()) id = std::filesystem::path(out).stem().string();
  if (name.empty()) name = id;
  masks_dir = tools::ResolveUserPath(masks_dir);

  // --demo: write the recording first.
  std::optional<perception::InHandSequence> sequence;
  if (demo) {
    recording = work_dir.empty() ? Stem(out) + "_recording" : tools::ResolveUserPath(work_dir);
    try {
      const packing::ItemLibrary library = packing::LoadItemLibrary(
          library_path.empty() ? "tests/data/items/items.json" : tools::ResolveUserPath(library_path));
      const packing::ItemRecord& record = library.Find(demo_item);
      const packing::PackItem item = packing::LoadOrder(library, {demo_item}).front();
      const perception::InHandSequenceSpec spec = perception::InHandSpecForItem(demo_item, record.category);
      perception::InHandSequenceOptions o;
      o.num_frames = demo_frames > 0 ? demo_frames : spec.num_frames;
      o.seed = spec.seed;
      o.intrinsics = perception::Sr300LikeIntrinsics(width);
      sequence.emplace(*item.mesh, spec.texture, o);
      if (mass_kg == 0.0) mass_kg = record.mass_kg;
      for (const char* entry : {"colour", "depth", "mask", "camera.json", "ground_truth.json"}) {
        std::filesystem::remove_all(std::filesystem::path(recording) / entry);
      }
      geometry::PrepareOutputDirectory(recording, "demo recording directory (--work)");
      perception::WriteInHandGroundTruth(recording, *sequence, demo_item);
      std::mutex m;
      std::string failure;
      // With --max-frames only the frames the scan reads are rendered.
      const int render = max_frames > 0 ? std::min(max_frames, sequence->num_frames()) : sequence->num_frames();
      packing::ParallelFor(render, threads, [&](int k) {
        try {
          perception::WriteInHandFrame(recording, *sequence, k);
        } catch (const std::exception& e) {
          std::lock_guard<std::mutex> lock(m);
          failure = e.what();
        }
      });
      if (!failure.empty()) throw std::runtime_error(failure);
      std::fprintf(stderr, "demo: wrote %d frames of %s to %s\n", render, demo_item.c_str(),
                   recording.c_str());
    } catch (const std::exception& e) {
      std::cerr << "scan: --demo: " << e.what() << "\n";
      return 2;
    }
  } else {
    recording = tools::ResolveUserPath(recording);
  }
  try {
    geometry::CheckFileWritable(out, "mesh (--out)");
  } catch (const std::exception& e) {
    std::cerr << "scan: " << e.what() << "\n";
    return 2;
  }

  reconstruction::RecordingScanResult result;
  try {
    result = reconstruction::ScanRecording(recording, masks_dir, options,
                                           [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); });
  } catch (const reconstruction::ScanFailed& e) {
    std::cerr << "scan: " << e.what() << "\n";  // the scan ran and made nothing usable
    return 1;
  } catch (const std::invalid_argument& e) {
    std::cerr << "scan: " << e.what() << "\n";
    return 2;
  } catch (const std::runtime_error& e) {
    std::cerr << "scan: " << e.what() << "\n";  // missing or unreadable files, size mismatches
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "scan: the scan failed: " << e.what() << "\n";
    return 1;
  }
  const reconstruction::ScanResult& scan = result.scan;
  // The model centred on its bounding box (the item library's convention); the offset is
  // printed so the pose in frame 0 can be recovered.
  const Eigen::Vector3d centre = scan.mesh.Bounds().center();
  Eigen::Isometry3d T_item_reference = Eigen::Isometry3d::Identity();
  T_item_reference.translation() = -centre;
  const geometry::TriangleMesh mesh = scan.mesh.Transformed(T_item_reference);
  try {
    if (ext == ".obj") {
      geometry::SaveObj(mesh, out);
    } else {
      geometry::SavePly(mesh, out, /*binary=*/true);
    }
    reconstruction::WriteMaskContactSheet(recording, masks_dir, sheet, result.num_frames);
  } catch (const std::exception& e) {
    std::cerr << "scan: " << e.what() << "\n";
    return 1;
  }
  const auto& s = scan.seconds;
  std::printf("scanned %d frames: %d keyframes (%d joined), %d of %d loop closures, %zu fused points, %zu faces%s\n",
              result.num_frames, static_cast<int>(scan.keyframes.size()), scan.ConnectedKeyframes(),
              scan.loop_closures_accepted, scan.loop_closures_tried, scan.fused.size(), mesh.faces.size(),
              scan.poisson.closed ? " (closed)" : " (NOT closed)");
  std::printf("seconds: segmentation %.1f, frames %.1f, features %.1f, registration %.1f, loop closures %.1f, "
              "pose graph %.2f, fusion %.2f, surface %.1f\n",
              result.segmentation_s, s.load_s, s.features_s, s.registration_s, s.loop_closure_s, s.pose_graph_s,
              s.fusion_s, s.poisson_s);
  std::printf("wrote %s (centred: in frame %d its bounding-box centre was at %.4f %.4f %.4f m), masks in %s, sheet %s\n",
              out.c_str(), scan.reference_frame, centre.x(), centre.y(), centre.z(), masks_dir.c_str(), sheet.c_str());
  if (sequence) {
   try {
    // The truth in the reference frame's camera frame: the model's error, as Table 4.2
    // measures it.
    const geometry::TriangleMesh truth = sequence->item_mesh().Transformed(sequence->T_camera_item(scan.reference_frame));
    std::vector<Eigen::Vector3d> points;
    for (const auto& p : scan.fused) points.push_back(p.position_m);
    const reconstruction::SurfaceError cloud = reconstruction::PointsToSurfaceError(points, truth);
    const reconstruction::SurfaceError model = reconstruction::MeshToSurfaceError(scan.mesh, truth);
    std::printf("error against the true mesh (of its bounding-box diagonal, 20,000 samples): fused cloud max %.3f "
                "mean %.4f rms %.4f; mesh max %.3f mean %.4f rms %.4f\n",
                cloud.MaxRelative(), cloud.MeanRelative(), cloud.RmsRelative(), model.MaxRelative(),
                model.MeanRelative(), model.RmsRelative());
   } catch (const std::exception& e) {
    std::printf("error against the true mesh: not measured (%s)\n", e.what());
   }
  }
  if (mass_kg > 0.0) {
    packing::ItemLibrary entry;
    entry.detail = "standard";
    packing::ItemRecord item;
    item.id = id;
    item.name = name;
    item.category = category;
    item.mesh = std::filesystem::relative(std::filesystem::absolute(out),
                                          std::filesystem::absolute(items_json).parent_path())
                    .string();
    item.mass_kg = mass_kg;
    item.class_tag = id;
    item.dims_source = "plausible";
    item.size_m = mesh.Bounds().sizes();
    entry.items.push_back(item);
    try {
      // Round-trips through the parser, so a bad --category or --id is refused here.
      const std::string text = packing::ItemLibraryToJson(entry);
      packing::ParseItemLibrary(text, items_json, std::filesystem::path(items_json).parent_path().string());
      geometry::WriteFileAtomically(items_json, text);
    } catch (const std::exception& e) {
      std::cerr << "scan: the items.json entry: " << e.what() << "\n";
      return 2;
    }
    std::printf("wrote %s (item %s, %.3f kg)\n", items_json.c_str(), id.c_str(), mass_kg);
  }
  if (!scan.poisson.closed) {
    std::cerr << "scan: the surface is not closed (" << scan.poisson.repair << "); pack will refuse it\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  packbot::reconstruction::SilencePclMessages();
  return Run(argc, argv);
}
