#include "switchit/annotate/annotation_api.h"

#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "switchit/panel/panel_json.h"

namespace packbot::switchit {
namespace {

HttpReply Error(int status, const std::string& message) {
  HttpReply r;
  r.status = status;
  r.body = nlohmann::json({{"error", message}}).dump();
  return r;
}

}  // namespace

HttpReply HandleAnnotationRequest(PanelDatabase& db, const std::string& method, const std::string& path,
                                  const std::string& body) {
  try {
    if (method == "GET" && (path == "/" || path == "/index.html")) {
      HttpReply r;
      r.content_type = "text/html; charset=utf-8";
      r.body = AnnotationPageHtml();
      return r;
    }
    const std::string prefix = "/api/panels";
    if (path == prefix && method == "GET") {
      HttpReply r;
      r.body = db.ExportJson();
      return r;
    }
    if (path.rfind(prefix + "/", 0) != 0) return Error(404, "no route " + method + " " + path);
    std::string rest = path.substr(prefix.size() + 1);
    const std::string image_suffix = "/reference.png";
    if (method == "GET" && rest.size() > image_suffix.size() &&
        rest.compare(rest.size() - image_suffix.size(), image_suffix.size(), image_suffix) == 0) {
      const std::string id = rest.substr(0, rest.size() - image_suffix.size());
      const std::optional<Panel> panel = db.FindPanel(id);
      if (!panel) return Error(404, "no panel '" + id + "'");
      if (panel->reference_color_path.empty()) return Error(404, "panel '" + id + "' has no reference image");
      std::ifstream in(panel->reference_color_path, std::ios::binary);
      if (!in) return Error(404, "cannot read the reference image '" + panel->reference_color_path + "' of panel '" + id + "'");
      HttpReply r;
      r.content_type = "image/png";
      r.body.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
      return r;
    }
    if (method == "PUT") {
      const std::string& id = rest;
      Panel panel;
      try {
        panel = PanelFromJson(body);
      } catch (const std::invalid_argument& e) {
        return Error(400, e.what());
      }
      if (panel.id != id) return Error(400, "the panel's id '" + panel.id + "' is not the URL's '" + id + "'");
      try {
        db.SavePanel(panel);
      } catch (const std::invalid_argument& e) {
        return Error(400, e.what());
      }
      HttpReply r;
      r.body = PanelToJson(*db.FindPanel(id));
      return r;
    }
    return Error(404, "no route " + method + " " + path);
  } catch (const std::exception& e) {
    return Error(500, e.what());
  }
}

}  // namespace packbot::switchit
