// itemgen: generates the item library (meshes + items.json) from our catalog, lists it,
// renders a montage, and samples seeded item orders from a library.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>

#include "geometry/atomic_file.h"
#include "packing/items/catalog.h"
#include "packing/items/item_library.h"
#include "packing/items/itemset_sampler.h"
#include "packing/items/library_generator.h"
#include "tools/cli_util.h"

namespace {

using namespace packbot::packing;

constexpr char kDescription[] = R"(itemgen [options]

Generates, lists and samples our synthetic item library: closed, watertight meshes of
realistic items patterned on the YCB object set and the Amazon Picking Challenge 2015
objects (real product sizes and masses where the public object lists give them; items.json
says which in "dims_source"). Generation is deterministic: the same detail level gives
byte-identical files.

Generate:   itemgen --out DIR [--detail coarse|standard|full] [--only ID,ID] [--montage PNG]
List:       itemgen --list
Sample:     itemgen --library DIR/items.json --sample N [--items 3-5 | --classes 2
                    --per-class 4-6] [--subset NAME] [--seed S]
            prints one order per line: comma-separated item ids (copies repeat an id).

Output layout (--out DIR):
  DIR/items.json            {"format": "packbot-items/1", "detail": ..., "items": [
                              {"id", "name", "category", "mesh" (relative path), "mass_kg",
                               "friction" (0.7), "class" (copies of one product share it),
                               "dims_source" (ycb_object_list | arc2017_item_data |
                               apc2015_team_estimate | plausible), "size_m" [x, y, z]
                               (bounding box), "subsets" (e.g. "ycb_video_15")}, ...]}
  DIR/meshes/<id>.ply       binary little-endian PLY, float64 vertices in metres, centred
                            on the bounding box; faces counter-clockwise seen from outside.

Detail: coarse (24 segments per circle, fast tests), standard (48, the shipped library),
full (128 segments: about the dissertation's ~10k vertices on curved items).

Exit status: 0 ok, 1 generation failed (the message names the item), 2 bad arguments.)";

bool ParseRange(const std::string& text, int* lo, int* hi) {
  const auto dash = text.find('-');
  try {
    if (dash == std::string::npos) {
      *lo = *hi = std::stoi(text);
    } else {
      *lo = std::stoi(text.substr(0, dash));
      *hi = std::stoi(text.substr(dash + 1));
    }
  } catch (const std::exception&) {
    return false;
  }
  return *lo >= 1 && *hi >= *lo;
}

int Run(int argc, char** argv) {
  CLI::App app{kDescription, "itemgen"};
  std::string out_dir, detail = "standard", only, montage, library_path, items_range = "3-5",
                       per_class = "4-6", subset;
  bool list = false;
  int sample = 0, classes = 0;
  std::uint64_t seed = 1;
  app.add_option("--out", out_dir, "directory to write the library to");
  app.add_option("--detail", detail, "coarse, standard or full")->capture_default_str();
  app.add_option("--only", only, "comma-separated item ids to generate");
  app.add_option("--montage", montage, "also write a montage PNG of the generated library");
  bool keep_going = false;
  app.add_flag("--keep-going", keep_going, "go on after a failed item, report all at the end");
  app.add_flag("--list", list, "list the catalog (id, category, mass, source)");
  app.add_option("--library", library_path, "items.json to sample from");
  app.add_option("--sample", sample, "number of item orders to sample");
  app.add_option("--items", items_range, "items per order, N or MIN-MAX")->capture_default_str();
  app.add_option("--classes", classes, "class mode: number of product classes per order");
  app.add_option("--per-class", per_class, "copies per class, N or MIN-MAX")
      ->capture_default_str();
  app.add_option("--subset", subset, "sample only from this subset (e.g. ycb_video_15)");
  app.add_option("--seed", seed, "random seed for --sample")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  if (list) {
    for (const auto& r : ItemCatalog()) {
      std::printf("%-46s %-9s %8.4f kg  %-22s %s\n", r.record.id.c_str(),
                  r.record.category.c_str(), r.record.mass_kg, r.record.dims_source.c_str(),
                  r.record.name.c_str());
    }
    return 0;
  }

  if (sample > 0) {
    if (library_path.empty()) {
      std::cerr << "itemgen: --sample needs --library items.json\n";
      return 2;
    }
    ItemsetOptions o;
    o.subset = subset;
    o.num_classes = classes;
    if (!ParseRange(items_range, &o.min_items, &o.max_items) ||
        !ParseRange(per_class, &o.min_per_class, &o.max_per_class)) {
      std::cerr << "itemgen: --items and --per-class take N or MIN-MAX with 1 <= MIN <= MAX\n";
      return 2;
    }
    try {
      const ItemLibrary lib = LoadItemLibrary(packbot::tools::ResolveUserPath(library_path));
      for (const auto& order : SampleItemsets(lib, o, sample, seed)) {
        std::string line;
        for (const auto& id : order) line += (line.empty() ? "" : ",") + id;
        std::printf("%s\n", line.c_str());
      }
    } catch (const std::exception& e) {
      std::cerr << "itemgen: " << e.what() << "\n";
      return 2;
    }
    return 0;
  }

  if (out_dir.empty()) {
    std::cerr << "itemgen: nothing to do; give --out DIR, --list or --sample N (see --help)\n";
    return 2;
  }
  GenerateOptions options;
  options.detail = detail;
  options.keep_going = keep_going;
  std::stringstream ids(only);
  for (std::string id; std::getline(ids, id, ',');) {
    if (!id.empty()) options.only.push_back(id);
  }
  const std::string dir = packbot::tools::ResolveUserPath(out_dir);
  try {
    (void)MeshDetailByName(detail);
    packbot::geometry::PrepareOutputDirectory(dir, "library directory (--out)");
    if (!montage.empty()) {
      packbot::geometry::CheckFileWritable(packbot::tools::ResolveUserPath(montage), "montage (--montage)");
    }
  } catch (const std::exception& e) {
    std::cerr << "itemgen: " << e.what() << "\n";
    return 2;
  }
  try {
    const ItemLibrary lib =
        GenerateItemLibrary(dir, options, [](int k, int n, const std::string& id) {
          std::fprintf(stderr, "[%d/%d] %s\n", k + 1, n, id.c_str());
        });
    std::printf("wrote %zu items to %s (detail %s)\n", lib.items.size(), dir.c_str(),
                detail.c_str());
    if (!montage.empty()) {
      const std::string png = packbot::tools::ResolveUserPath(montage);
      WriteLibraryMontage(lib, png);
      std::printf("montage: %s\n", png.c_str());
    }
  } catch (const std::invalid_argument& e) {
    std::cerr << "itemgen: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "itemgen: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return Run(argc, argv); }
