// inhandgen: writes synthetic in-hand scanning recordings (Ch. 4's problem on our data): an
// item of the library turned in a person's hands in front of an SR300-like RGB-D camera,
// regrasped between the hands, with exact masks and poses.
#include <CLI/CLI.hpp>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <string>

#include "geometry/atomic_file.h"
#include "packing/benchmark/parallel_for.h"
#include "packing/items/item_library.h"
#include "packing/pack_item.h"
#include "perception/synthetic/inhand_dataset.h"
#include "perception/synthetic/inhand_recording.h"
#include "perception/synthetic/inhand_sequence.h"
#include "perception/camera/pinhole_camera.h"
#include "tools/cli_util.h"

namespace {

using namespace packbot;

constexpr char kDescription[] = R"(inhandgen [options]

Writes a synthetic in-hand scanning recording: the item turned in one hand through its
sides and handed to the other hand (regrasps) so the faces under the palm come into view,
fingers over it, a person, a table with distractors (skin-coloured and item-coloured ones)
and a wall behind; depth noise growing with range, dropout at edges, grazing angles and dark
surfaces, colour noise. Deterministic: the same item, frames and seed give the same files.

  inhandgen --out DIR [--item ID] [--library items.json] [--frames N] [--seed S] [--force]
  inhandgen --list          the default sequences (the dissertation's 13 YCB food items)

Without --item, writes the default sequence of ycb_005_tomato_soup_can. A default item keeps
its product colours, frame count and seed unless --frames / --seed are given; any other
library item gets a texture from its id (mottled for fruit).

Output (DIR): camera.json (intrinsics, depth_scale_m 0.0001, fps), colour/NNNNNN.png (RGB),
depth/NNNNNN.png (16-bit, 0.1 mm units, 0 = no return), mask/NNNNNN.png (the item's exact
mask, every frame), ground_truth.json (per frame the item pose T_camera_item, the grasp and
whether the hands are handing over).

Exit status: 0 ok, 1 generation failed, 2 bad arguments.)";

int Run(int argc, char** argv) {
  CLI::App app{kDescription, "inhandgen"};
  std::string out_dir, item_id, library_path;
  int frames = 0, threads = 2, width = 640;
  std::uint64_t seed = 0;
  bool list = false, force = false;
  app.add_option("--out", out_dir, "recording directory to write (must not hold a recording)");
  app.add_flag("--force", force, "replace a recording already in --out (its frames, masks and files)");
  app.add_option("--item", item_id, "library item id (default ycb_005_tomato_soup_can)");
  app.add_option("--library", library_path, "items.json (default: the shipped library)");
  CLI::Option* frames_flag = app.add_option("--frames", frames, "number of frames (default: the sequence's own)");
  CLI::Option* seed_flag = app.add_option("--seed", seed, "motion, scene and noise seed (default: the sequence's own)");
  app.add_option("--width", width, "image width in pixels (the height is 3/4 of it; 640 is the SR300's)")
      ->capture_default_str();
  app.add_option("--threads", threads, "frames rendered in parallel")->capture_default_str();
  app.add_flag("--list", list, "list the default sequences");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  const std::vector<perception::InHandSequenceSpec> defaults = perception::DefaultInHandSequences();
  if (list) {
    for (const auto& s : defaults) {
      std::printf("%-28s %4d frames  seed %llu  %s texture\n", s.item_id.c_str(), s.num_frames,
                  static_cast<unsigned long long>(s.seed),
                  std::string(perception::TexturePatternName(s.texture.pattern)).c_str());
    }
    return 0;
  }
  if (out_dir.empty()) {
    std::cerr << "inhandgen: give --out DIR (or --list); see --help\n";
    return 2;
  }
  if (width < 16 || width > 4096 || width % 4 != 0) {
    std::cerr << "inhandgen: --width must be a multiple of 4 in [16, 4096]\n";
    return 2;
  }
  if (frames_flag->count() > 0 && frames < 2) {
    std::cerr << "inhandgen: --frames must be >= 2\n";
    return 2;
  }
  if (item_id.empty()) item_id = "ycb_005_tomato_soup_can";
  const std::string dir = tools::ResolveUserPath(out_dir);
  perception::InHandSequenceSpec spec;
  packing::PackItem item;
  try {
    const packing::ItemLibrary library = packing::LoadItemLibrary(
        library_path.empty() ? "tests/data/items/items.json" : tools::ResolveUserPath(library_path));
    const packing::ItemRecord& record = library.Find(item_id);
    item = packing::LoadOrder(library, {item_id}).front();
    spec = perception::InHandSpecForItem(item_id, record.category);
    if (frames_flag->count() > 0) spec.num_frames = frames;
    if (seed_flag->count() > 0) spec.seed = seed;
    // An old recording's frames past the new one's end would be read as part of it.
    const std::filesystem::path out(dir);
    const bool holds_recording = std::filesystem::exists(out / "camera.json") || std::filesystem::exists(out / "colour");
    if (holds_recording && !force) {
      std::cerr << "inhandgen: " << dir << " already holds a recording; choose another --out or pass --force to replace it\n";
      return 2;
    }
    if (holds_recording) {
      for (const char* entry : {"colour", "depth", "mask", "camera.json", "ground_truth.json"}) {
        std::filesystem::remove_all(out / entry);
      }
    }
    geometry::PrepareOutputDirectory(dir, "recording directory (--out)");
  } catch (const std::exception& e) {
    std::cerr << "inhandgen: " << e.what() << "\n";
    return 2;
  }
  try {
    perception::InHandSequenceOptions options;
    options.num_frames = spec.num_frames;
    options.seed = spec.seed;
    options.intrinsics = perception::Sr300LikeIntrinsics(width);
    const perception::InHandSequence sequence(*item.mesh, spec.texture, options);
    perception::WriteInHandGroundTruth(dir, sequence, item_id);
    std::atomic<int> done{0};
    std::mutex failure_mutex;
    std::string failure;
    packing::ParallelFor(sequence.num_frames(), threads, [&](int k) {
      try {
        perception::WriteInHandFrame(dir, sequence, k);
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (failure.empty()) failure = "frame " + std::to_string(k) + ": " + e.what();
        return;
      }
      const int n = ++done;
      if (n % 25 == 0 || n == sequence.num_frames()) std::fprintf(stderr, "[%d/%d] frames\n", n, sequence.num_frames());
    });
    if (!failure.empty()) {
      std::cerr << "inhandgen: " << failure << "\n";
      return 1;
    }
    std::printf("wrote %d frames of %s (%d regrasps, seed %llu) to %s\n", sequence.num_frames(), item_id.c_str(),
                sequence.num_regrasps(), static_cast<unsigned long long>(spec.seed), dir.c_str());
  } catch (const std::invalid_argument& e) {
    std::cerr << "inhandgen: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "inhandgen: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return Run(argc, argv); }
