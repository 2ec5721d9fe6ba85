#pragma once
// The annotation page's HTTP API over the panel database (Sec. 6.4.3, Fig. 6.6), as a plain
// request handler so that it is tested without a socket (annotation_server.h serves it):
//
//   GET  /                               the page
//   GET  /api/panels                     the database's export ("switchit-panels/1")
//   GET  /api/panels/ID/reference.png    the panel's reference colour image
//   PUT  /api/panels/ID                  a panel as JSON (panel_json.h) saved, atomically;
//                                        the id in the body must be ID
//
// Errors are JSON {"error": "..."} with 400 (a bad panel, named field), 404 (no such panel
// or route, no reference image) or 500.
#include <string>

#include "switchit/panel/panel_database.h"

namespace packbot::switchit {

struct HttpReply {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
};

/// The page's HTML (annotation_page.cc, made from web/annotate.html).
const std::string& AnnotationPageHtml();

/// Handles one request. `path` is URL-decoded already (as the HTTP server hands it over),
/// without the query string; a panel id may contain '/'.
HttpReply HandleAnnotationRequest(PanelDatabase& db, const std::string& method, const std::string& path,
                                  const std::string& body);

}  // namespace packbot::switchit
