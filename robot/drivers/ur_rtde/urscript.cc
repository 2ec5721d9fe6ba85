#include "robot/drivers/ur_rtde/urscript.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace packbot::robot::ur {
namespace {

std::string Num(double x) {
  if (!std::isfinite(x)) throw std::invalid_argument("URScript: a non-finite number");
  char b[32];
  std::snprintf(b, sizeof(b), "%.6f", x);
  return b;
}

std::string List(const std::array<double, 6>& v) {
  std::string s = "[";
  for (int i = 0; i < 6; ++i) s += (i ? ", " : "") + Num(v[i]);
  return s + "]";
}

void CheckPositive(double x, const char* what) {
  if (!(x > 0.0) || !std::isfinite(x)) throw std::invalid_argument(std::string("URScript: ") + what + " must be > 0");
}

// A tiny cursor over one line.
struct Cursor {
  std::string_view s;
  std::size_t i = 0;
  void Space() {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  }
  bool Eat(std::string_view t) {
    Space();
    if (s.substr(i, t.size()) != t) return false;
    i += t.size();
    return true;
  }
  std::optional<double> Number() {
    Space();
    const std::string rest(s.substr(i));
    char* end = nullptr;
    const double x = std::strtod(rest.c_str(), &end);
    if (end == rest.c_str() || !std::isfinite(x)) return std::nullopt;
    i += static_cast<std::size_t>(end - rest.c_str());
    return x;
  }
  bool AtEnd() {
    Space();
    return i == s.size();
  }
};

std::optional<std::array<double, 6>> Six(Cursor& c) {
  if (!c.Eat("[")) return std::nullopt;
  std::array<double, 6> v{};
  for (int k = 0; k < 6; ++k) {
    if (k > 0 && !c.Eat(",")) return std::nullopt;
    const std::optional<double> x = c.Number();
    if (!x) return std::nullopt;
    v[k] = *x;
  }
  if (!c.Eat("]")) return std::nullopt;
  return v;
}

// ", a=..., v=..." then ")".
bool Keywords(Cursor& c, UrScriptCommand& cmd) {
  while (c.Eat(",")) {
    double* field = c.Eat("a") ? &cmd.a : (c.Eat("v") ? &cmd.v : nullptr);
    if (field == nullptr || !c.Eat("=")) return false;
    const std::optional<double> x = c.Number();
    if (!x) return false;
    *field = *x;
  }
  return c.Eat(")") && c.AtEnd();
}

}  // namespace

std::string MoveJScript(const std::array<double, 6>& q, double a, double v) {
  CheckPositive(a, "acceleration");
  CheckPositive(v, "speed");
  return "movej(" + List(q) + ", a=" + Num(a) + ", v=" + Num(v) + ")";
}

std::string MoveLScript(const std::array<double, 6>& pose, double a, double v) {
  CheckPositive(a, "acceleration");
  CheckPositive(v, "speed");
  return "movel(p" + List(pose) + ", a=" + Num(a) + ", v=" + Num(v) + ")";
}

std::string StopJScript(double a) {
  CheckPositive(a, "deceleration");
  return "stopj(" + Num(a) + ")";
}

std::string SetStandardDigitalOutScript(int pin, bool value) {
  if (pin < 0 || pin > 7) throw std::invalid_argument("URScript: standard digital outputs are 0..7, got " + std::to_string(pin));
  return "set_standard_digital_out(" + std::to_string(pin) + ", " + (value ? "True" : "False") + ")";
}

std::optional<UrScriptCommand> ParseUrScriptCommand(std::string_view line) {
  Cursor c{line};
  UrScriptCommand cmd;
  if (c.Eat("movej(")) {
    cmd.kind = UrScriptCommandKind::kMoveJ;
    const auto q = Six(c);
    if (!q) return std::nullopt;
    cmd.target = *q;
    return Keywords(c, cmd) ? std::optional(cmd) : std::nullopt;
  }
  if (c.Eat("movel(")) {
    cmd.kind = UrScriptCommandKind::kMoveL;
    if (!c.Eat("p")) return std::nullopt;
    const auto p = Six(c);
    if (!p) return std::nullopt;
    cmd.target = *p;
    return Keywords(c, cmd) ? std::optional(cmd) : std::nullopt;
  }
  if (c.Eat("stopj(")) {
    cmd.kind = UrScriptCommandKind::kStopJ;
    const std::optional<double> a = c.Number();
    if (!a || !c.Eat(")") || !c.AtEnd()) return std::nullopt;
    cmd.a = *a;
    return cmd;
  }
  if (c.Eat("set_standard_digital_out(")) {
    cmd.kind = UrScriptCommandKind::kSetStandardDigitalOut;
    const std::optional<double> n = c.Number();
    if (!n || *n != std::floor(*n) || *n < 0 || *n > 7 || !c.Eat(",")) return std::nullopt;
    cmd.pin = static_cast<int>(*n);
    if (c.Eat("True")) cmd.value = true;
    else if (c.Eat("False")) cmd.value = false;
    else return std::nullopt;
    return c.Eat(")") && c.AtEnd() ? std::optional(cmd) : std::nullopt;
  }
  return std::nullopt;
}

}  // namespace packbot::robot::ur
