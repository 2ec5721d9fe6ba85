#include "switchit/annotate/annotation_server.h"

#include <httplib.h>

#include <mutex>
#include <stdexcept>

#include "switchit/annotate/annotation_api.h"

namespace packbot::switchit {

struct AnnotationServer::Impl {
  PanelDatabase* db = nullptr;
  httplib::Server server;
  std::mutex mutex;  // one request at a time against the database
  int port = 0;
};

AnnotationServer::AnnotationServer(PanelDatabase* db, const std::string& host, int port)
    : impl_(std::make_unique<Impl>()) {
  if (db == nullptr) throw std::invalid_argument("AnnotationServer: no database");
  impl_->db = db;
  Impl* s = impl_.get();
  auto handle = [s](const httplib::Request& req, httplib::Response& res) {
    // Only pages served from this address may talk to it (a page elsewhere that resolves
    // its own name to 127.0.0.1 could otherwise save panels and read files through it).
    const std::string host = req.get_header_value("Host");
    const std::string port = ":" + std::to_string(s->port);
    if (host != "127.0.0.1" + port && host != "localhost" + port) {
      res.status = 403;
      res.set_content(R"({"error": "requests must address 127.0.0.1 or localhost"})", "application/json");
      return;
    }
    HttpReply reply;
    {
      std::lock_guard<std::mutex> lock(s->mutex);
      reply = HandleAnnotationRequest(*s->db, req.method, req.path, req.body);
    }
    res.status = reply.status;
    res.set_content(reply.body, reply.content_type.c_str());
  };
  s->server.Get(".*", handle);
  s->server.Put(".*", handle);
  s->server.Post(".*", handle);
  s->server.Delete(".*", handle);
  s->port = port == 0 ? s->server.bind_to_any_port(host.c_str()) : (s->server.bind_to_port(host.c_str(), port) ? port : -1);
  if (s->port <= 0) {
    throw std::runtime_error("cannot listen on " + host + ":" + std::to_string(port) + " (is the port in use?)");
  }
}

AnnotationServer::~AnnotationServer() { impl_->server.stop(); }

int AnnotationServer::port() const { return impl_->port; }
void AnnotationServer::Serve() { impl_->server.listen_after_bind(); }
void AnnotationServer::Stop() { impl_->server.stop(); }

}  // namespace packbot::switchit
