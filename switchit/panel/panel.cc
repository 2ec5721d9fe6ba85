#include "switchit/panel/panel.h"

#include <set>
#include <stdexcept>

namespace packbot::switchit {

const char* ZoneRoleName(ZoneRole role) {
  switch (role) {
    case ZoneRole::kPress: return "press";
    case ZoneRole::kHalfA: return "half_a";
    case ZoneRole::kHalfB: return "half_b";
    case ZoneRole::kLed: return "led";
  }
  return "?";
}

ZoneRole ZoneRoleByName(const std::string& name) {
  for (ZoneRole r : {ZoneRole::kPress, ZoneRole::kHalfA, ZoneRole::kHalfB, ZoneRole::kLed}) {
    if (name == ZoneRoleName(r)) return r;
  }
  throw std::invalid_argument("unknown zone role '" + name + "' (use press, half_a, half_b or led)");
}

void ValidatePanel(const Panel& p) {
  auto fail = [&](const std::string& what) { throw std::invalid_argument("panel '" + p.id + "': " + what); };
  if (p.id.empty()) throw std::invalid_argument("panel: the id must not be empty");
  if (p.tag_id < 0) fail("tag_id must be >= 0");
  if (!(p.tag_size_m > 0.0)) fail("tag_size_m must be > 0");
  std::set<std::string> ids;
  for (const auto& b : p.buttons) {
    if (b.id.empty()) fail("a button has an empty id");
    if (!ids.insert(b.id).second) fail("button id '" + b.id + "' appears twice");
    bool allowed = false;
    for (Operation o : OperationsOf(b.type)) allowed |= o == b.operation;
    if (!allowed) {
      fail("button '" + b.id + "': a " + ButtonTypeName(b.type) + " button cannot be " + OperationName(b.operation));
    }
    for (const auto& z : b.zones) {
      if (!(z.u1 > z.u0) || !(z.v1 > z.v0)) {
        fail("button '" + b.id + "': its " + ZoneRoleName(z.role) + " zone is empty (need u0 < u1 and v0 < v1)");
      }
    }
  }
}

}  // namespace packbot::switchit
