// bench_picking: the picking-area perception of Ch. 5 on held-out synthetic scenes.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <string>

#include "packing/cell/picking_library.h"
#include "packing/items/item_library.h"
#include "perception/picking/picking_study.h"
#include "perception/synthetic/picking_scene.h"
#include "tools/cli_util.h"

namespace {

constexpr const char* kDescription = R"(bench_picking [options]

Measures the picking-area perception (Sec. 5.2: table plane, object segments, identification,
pose) on synthetic RGB-D scenes of library items resting at planar-stable poses on a table,
seen by an SR300-like camera with depth noise and dropout. The first --train-fraction of the
scenes train the identifier (a random forest over colour and size features of the segments,
labelled by the scenes' ground truth); the rest are held out and scored. Per item category:

  items        visible items in the held-out scenes (at least 20 pixels); every one counts
  segmented    found as a segment of its own (most of a segment's pixels are the item's)
  top-1 %      identified correctly, of all visible items (the seed: 98.5 %)
  pos cm       centre-of-mass error of the identified items (the seed: 0.7 cm)
  rot rad      rotation error, geodesic, no symmetry removed (a can turned about its axis counts)
  sym rad      the same to the nearest of the item's symmetric poses (turns about its principal
               axes that move its surface less than 3 mm; the seed: 0.3 rad)
  ADD-S cm     mean distance of the true surface to the estimated one (symmetry-blind)

  bench_picking                                   all library items, 400 scenes, 320 x 240
  bench_picking --items ycb_005_tomato_soup_can,ycb_013_apple --scenes 100

Run it optimised: bazel run -c opt //tools:bench_picking -- ...
Exit status: 0 the benchmark ran, 2 bad input.)";

}  // namespace

int main(int argc, char** argv) {
  using namespace packbot;
  CLI::App app{kDescription, "bench_picking"};
  std::string library_path, items_flag;
  int scenes = 400, width = 320;
  std::uint64_t seed = 1;
  double train = 0.7;
  app.add_option("--items-json", library_path, "items.json (default: the shipped library)");
  app.add_option("--items", items_flag,
                 "comma-separated item ids (default: every item of the library)");
  app.add_option("--scenes", scenes, "scenes drawn (train + held out)")->capture_default_str();
  app.add_option("--seed", seed, "scene seed")->capture_default_str();
  app.add_option("--train-fraction", train, "share of the scenes that train the identifier")
      ->capture_default_str();
  app.add_option("--width", width, "image width (height 3/4 of it; 640 is the SR300's)")
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (scenes < 2 || !(train > 0.0 && train < 1.0) || width < 16 || width % 4 != 0) {
    std::cerr << "bench_picking: need --scenes >= 2, --train-fraction in (0, 1), --width a "
                 "multiple of 4\n";
    return 2;
  }
  std::vector<perception::PickingItem> items;
  try {
    const packing::ItemLibrary library =
        packing::LoadItemLibrary(library_path.empty() ? "tests/data/items/items.json"
                                                      : tools::ResolveUserPath(library_path));
    const std::vector<std::string> ids =
        items_flag.empty() ? std::vector<std::string>{} : tools::SplitIds(items_flag);
    items = packing::PickingItemsOf(library, ids);
  } catch (const std::exception& e) {
    std::cerr << "bench_picking: " << e.what() << "\n";
    return 2;
  }
  try {
    perception::PickingSceneOptions so;
    so.intrinsics = perception::Sr300LikeIntrinsics(width);
    const perception::PickingSceneGenerator generator(items, so);
    perception::PickingStudyOptions o;
    o.scenes = scenes;
    o.seed = seed;
    o.train_fraction = train;
    std::fprintf(stderr, "bench_picking: %zu items, %d scenes (%d x %d)\n", items.size(), scenes,
                 so.intrinsics.width_px, so.intrinsics.height_px);
    const perception::PickingStudyResult r = perception::RunPickingStudy(generator, o);
    std::printf(
        "%d training scenes (%d segments), %d held-out scenes, %d items hidden (< %d px), %.2f s "
        "per held-out scene\n\n",
        r.train_scenes, r.train_samples, r.test_scenes, r.hidden_items, o.min_visible_pixels,
        r.seconds_per_test_scene);
    std::printf("%-16s %6s %10s %7s %7s %8s %8s %8s\n", "category", "items", "segmented", "top-1%",
                "pos cm", "rot rad", "sym rad", "ADD-S cm");
    auto row = [](const std::string& name, const perception::PickingTally& t) {
      std::printf("%-16s %6d %10d %7.1f %7.2f %8.3f %8.3f %8.2f\n", name.c_str(), t.items,
                  t.segmented, t.items ? 100.0 * t.identified / t.items : 0.0,
                  100.0 * perception::Mean(t.position_error_m),
                  perception::Mean(t.rotation_error_rad),
                  perception::Mean(t.symmetric_rotation_error_rad),
                  100.0 * perception::Mean(t.surface_error_m));
    };
    for (const auto& [name, t] : r.by_category) row(name, t);
    row("all", r.all);
    std::printf("seed (Sec. 5.2, real scenes): top-1 98.5 %%, pose 0.7 cm / 0.3 rad\n");
    for (const std::string& f : r.failures) std::printf("failed: %s\n", f.c_str());
  } catch (const std::exception& e) {
    std::cerr << "bench_picking: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
