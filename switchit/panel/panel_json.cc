#include "switchit/panel/panel_json.h"

#include <nlohmann/json.hpp>
#include <cmath>
#include <stdexcept>

namespace packbot::switchit {
namespace {

using nlohmann::json;

[[noreturn]] void Fail(const std::string& where, const std::string& what) {
  throw std::invalid_argument("panel JSON: " + where + ": " + what);
}

const json& Field(const json& j, const std::string& key, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) Fail(where.empty() ? key : where + "." + key, "missing");
  return j.at(key);
}

std::string Text(const json& j, const std::string& key, const std::string& where) {
  const json& v = Field(j, key, where);
  if (!v.is_string()) Fail(where.empty() ? key : where + "." + key, "must be a string");
  return v.get<std::string>();
}

double Number(const json& j, const std::string& key, const std::string& where) {
  const json& v = Field(j, key, where);
  if (!v.is_number()) Fail(where.empty() ? key : where + "." + key, "must be a number");
  return v.get<double>();
}

}  // namespace

std::string PanelToJson(const Panel& p) {
  json jp;
  jp["id"] = p.id;
  jp["tag_id"] = p.tag_id;
  jp["tag_size_m"] = p.tag_size_m;
  jp["reference_color_path"] = p.reference_color_path;
  jp["reference_depth_path"] = p.reference_depth_path;
  jp["buttons"] = json::array();
  for (const PanelButton& b : p.buttons) {
    json jb;
    jb["id"] = b.id;
    jb["type"] = ButtonTypeName(b.type);
    jb["operation"] = OperationName(b.operation);
    jb["zones"] = json::array();
    for (const Zone& z : b.zones) {
      jb["zones"].push_back({{"role", ZoneRoleName(z.role)}, {"u0", z.u0}, {"v0", z.v0}, {"u1", z.u1}, {"v1", z.v1}});
    }
    jp["buttons"].push_back(jb);
  }
  return jp.dump();
}

Panel PanelFromJson(const std::string& text) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    Fail("the text", std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object()) Fail("the text", "must be an object");
  Panel p;
  p.id = Text(j, "id", "");
  const double tag = Number(j, "tag_id", "");
  if (!(tag >= 0.0 && tag <= 1e6) || tag != std::floor(tag)) Fail("tag_id", "must be an integer in [0, 1000000]");
  p.tag_id = static_cast<int>(tag);
  if (j.contains("tag_size_m")) p.tag_size_m = Number(j, "tag_size_m", "");
  if (j.contains("reference_color_path")) p.reference_color_path = Text(j, "reference_color_path", "");
  if (j.contains("reference_depth_path")) p.reference_depth_path = Text(j, "reference_depth_path", "");
  const json& buttons = Field(j, "buttons", "");
  if (!buttons.is_array()) Fail("buttons", "must be an array");
  for (size_t i = 0; i < buttons.size(); ++i) {
    const std::string where = "buttons[" + std::to_string(i) + "]";
    const json& jb = buttons[i];
    PanelButton b;
    b.id = Text(jb, "id", where);
    try {
      b.type = ButtonTypeByName(Text(jb, "type", where));
      b.operation = OperationByName(Text(jb, "operation", where));
    } catch (const std::invalid_argument& e) {
      if (std::string(e.what()).rfind("panel JSON", 0) == 0) throw;
      Fail(where, e.what());
    }
    const json& zones = Field(jb, "zones", where);
    if (!zones.is_array()) Fail(where + ".zones", "must be an array");
    for (size_t k = 0; k < zones.size(); ++k) {
      const std::string zw = where + ".zones[" + std::to_string(k) + "]";
      Zone z;
      try {
        z.role = ZoneRoleByName(Text(zones[k], "role", zw));
      } catch (const std::invalid_argument& e) {
        if (std::string(e.what()).rfind("panel JSON", 0) == 0) throw;
        Fail(zw + ".role", e.what());
      }
      z.u0 = Number(zones[k], "u0", zw);
      z.v0 = Number(zones[k], "v0", zw);
      z.u1 = Number(zones[k], "u1", zw);
      z.v1 = Number(zones[k], "v1", zw);
      b.zones.push_back(z);
    }
    p.buttons.push_back(b);
  }
  ValidatePanel(p);
  return p;
}

}  // namespace packbot::switchit
