// Fuzz targets of the packing file parsers (PB_FUZZ_PARSER, set per target in BUILD): plans,
// item libraries, container catalogs. Only the documented std::invalid_argument may escape
// the parser; an accepted file must serialise again and parse back (plans).
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "packing/items/container_catalog.h"
#include "packing/items/item_library.h"
#include "packing/plan.h"

#define PB_PLAN 1
#define PB_ITEMS 2
#define PB_CONTAINERS 3

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace packbot::packing;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
#if PB_FUZZ_PARSER == PB_PLAN
    const Plan plan = ParsePlan(text, "fuzz.json");
    const Plan again = ParsePlan(PlanToJson(plan), "again.json");
    if (again.items.size() != plan.items.size() || again.placements.size() != plan.placements.size()) {
      __builtin_trap();  // a plan that does not survive its own round trip
    }
#elif PB_FUZZ_PARSER == PB_ITEMS
    const ItemLibrary library = ParseItemLibrary(text, "fuzz.json", ".");
    (void)ParseItemLibrary(ItemLibraryToJson(library), "again.json", ".");
#elif PB_FUZZ_PARSER == PB_CONTAINERS
    (void)ParseContainerCatalog(text, "fuzz.json");
#else
#error "PB_FUZZ_PARSER must be PB_PLAN, PB_ITEMS or PB_CONTAINERS"
#endif
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
