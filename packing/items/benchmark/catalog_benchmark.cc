// A user catalog of 10,000 items (issue goal: loads in under a second): parsing items.json
// text, and writing it back. The catalog is generated here (seeded): ids, free-text
// categories, units, subsets and fields of the user's own (an SKU, barcodes) on every item.
#include <benchmark/benchmark.h>

#include <random>
#include <sstream>
#include <string>

#include "packing/items/item_library.h"

namespace {

std::string Catalog(int n) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> size(0.02, 0.3), mass(0.01, 3.0);
  const char* categories[] = {"food_box", "garden tools", "Spielzeug", "cosmetics", "spare parts"};
  const char* units[] = {"m", "mm", "cm", "in"};
  std::ostringstream out;
  out.precision(17);
  out << "{\"format\": \"packbot-items/1\", \"detail\": \"user\", \"items\": [";
  for (int k = 0; k < n; ++k) {
    out << (k ? ",\n" : "\n") << "{\"id\": \"sku_" << k << "\", \"name\": \"Item number " << k
        << "\", \"category\": \"" << categories[k % 5] << "\", \"mesh\": \"meshes/sku_" << k
        << ".stl\", \"unit\": \"" << units[k % 4] << "\", \"mass_kg\": " << mass(rng)
        << ", \"friction\": 0.6, \"class\": \"class_" << k / 3 << "\", \"size_m\": ["
        << size(rng) << ", " << size(rng) << ", " << size(rng) << "], \"subsets\": [\"aisle_" << k % 40
        << "\"], \"sku\": \"A-" << 100000 + k << "\", \"barcodes\": [\"400" << 1000000 + k
        << "\", \"401" << 1000000 + k << "\"], \"supplier\": {\"name\": \"ACME\", \"id\": " << k % 97 << "}}";
  }
  out << "\n]}\n";
  return out.str();
}

void BM_ParseCatalog(benchmark::State& state) {
  const std::string text = Catalog(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const auto library = packbot::packing::ParseItemLibrary(text, "catalog.json", "/data");
    benchmark::DoNotOptimize(library.items.data());
  }
  state.counters["bytes"] = static_cast<double>(text.size());
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ParseCatalog)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

void BM_WriteCatalog(benchmark::State& state) {
  const auto library = packbot::packing::ParseItemLibrary(Catalog(static_cast<int>(state.range(0))), "catalog.json", "/data");
  for (auto _ : state) {
    const std::string json = packbot::packing::ItemLibraryToJson(library);
    benchmark::DoNotOptimize(json.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_WriteCatalog)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace
