#pragma once
// The annotation page served on a local port (cpp-httplib): `switchit annotate --db F`.
#include <memory>
#include <string>

#include "switchit/panel/panel_database.h"

namespace packbot::switchit {

class AnnotationServer {
 public:
  /// Binds `host`:`port` (0: a free port) for the API of annotation_api.h over `db` (not
  /// owned; requests are served one at a time against it). Throws std::runtime_error naming
  /// the address when it cannot bind.
  AnnotationServer(PanelDatabase* db, const std::string& host = "127.0.0.1", int port = 0);
  ~AnnotationServer();
  AnnotationServer(const AnnotationServer&) = delete;
  AnnotationServer& operator=(const AnnotationServer&) = delete;

  int port() const;
  /// Serves until Stop() (from another thread); returns at once after a Stop.
  void Serve();
  void Stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace packbot::switchit
