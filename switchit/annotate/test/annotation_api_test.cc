#include "switchit/annotate/annotation_api.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

namespace packbot::switchit {
namespace {

const char kPanel[] =
    R"({"id": "lab door", "tag_id": 3, "reference_color_path": "REF", "buttons": [{"id": "B1", "type": "push",
        "operation": "momentary", "zones": [{"role": "press", "u0": 10, "v0": 12, "u1": 20, "v1": 22}]}]})";

std::string WithReference(const std::string& path) {
  std::string s = kPanel;
  s.replace(s.find("REF"), 3, path);
  return s;
}

TEST(AnnotationApi, ServesThePageAndSavesAPanel) {
  PanelDatabase db(":memory:");
  HttpReply r = HandleAnnotationRequest(db, "GET", "/", "");
  EXPECT_EQ(r.status, 200);
  EXPECT_EQ(r.content_type.rfind("text/html", 0), 0u);
  EXPECT_NE(r.body.find("<canvas id=\"canvas\""), std::string::npos);

  const std::string png = std::string(std::getenv("TEST_TMPDIR")) + "/ref.png";
  std::ofstream(png, std::ios::binary) << "\x89PNG fake bytes";
  r = HandleAnnotationRequest(db, "PUT", "/api/panels/lab door", WithReference(png));
  ASSERT_EQ(r.status, 200) << r.body;
  const std::optional<Panel> saved = db.FindPanel("lab door");
  ASSERT_TRUE(saved);
  ASSERT_EQ(saved->buttons.size(), 1u);
  EXPECT_DOUBLE_EQ(saved->buttons[0].zones[0].u1, 20.0);

  r = HandleAnnotationRequest(db, "GET", "/api/panels", "");
  EXPECT_EQ(r.status, 200);
  EXPECT_EQ(nlohmann::json::parse(r.body)["panels"][0]["id"], "lab door");

  r = HandleAnnotationRequest(db, "GET", "/api/panels/lab door/reference.png", "");
  EXPECT_EQ(r.status, 200);
  EXPECT_EQ(r.content_type, "image/png");
  EXPECT_EQ(r.body, "\x89PNG fake bytes");
}

TEST(AnnotationApi, RefusesBadRequestsWithAMessageAndLeavesTheDatabase) {
  PanelDatabase db(":memory:");
  ASSERT_EQ(HandleAnnotationRequest(db, "PUT", "/api/panels/lab door", WithReference("")).status, 200);
  // A zone that is empty: refused, naming it; the saved panel is unchanged.
  std::string bad = WithReference("");
  bad.replace(bad.find("\"u1\": 20"), 8, "\"u1\": 10");
  HttpReply r = HandleAnnotationRequest(db, "PUT", "/api/panels/lab door", bad);
  EXPECT_EQ(r.status, 400);
  EXPECT_NE(nlohmann::json::parse(r.body)["error"].get<std::string>().find("empty"), std::string::npos) << r.body;
  EXPECT_DOUBLE_EQ(db.FindPanel("lab door")->buttons[0].zones[0].u1, 20.0);
  // The body's id must be the URL's.
  r = HandleAnnotationRequest(db, "PUT", "/api/panels/other", WithReference(""));
  EXPECT_EQ(r.status, 400);
  EXPECT_EQ(HandleAnnotationRequest(db, "PUT", "/api/panels/x", "{not json").status, 400);
  EXPECT_EQ(HandleAnnotationRequest(db, "GET", "/api/panels/nope/reference.png", "").status, 404);
  EXPECT_EQ(HandleAnnotationRequest(db, "GET", "/api/panels/lab door/reference.png", "").status, 404)
      << "no reference image";
  EXPECT_EQ(HandleAnnotationRequest(db, "DELETE", "/api/panels", "").status, 404);
}

}  // namespace
}  // namespace packbot::switchit
