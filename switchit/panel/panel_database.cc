#include "switchit/panel/panel_database.h"

#include <sqlite3.h>

#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "switchit/panel/panel_json.h"

namespace packbot::switchit {
namespace {

constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS schema_version (version INTEGER NOT NULL);
CREATE TABLE IF NOT EXISTS panels (
  id TEXT PRIMARY KEY,
  tag_id INTEGER NOT NULL UNIQUE,
  tag_size_m REAL NOT NULL,
  reference_color_path TEXT NOT NULL,
  reference_depth_path TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS buttons (
  panel_id TEXT NOT NULL REFERENCES panels(id) ON DELETE CASCADE,
  id TEXT NOT NULL,
  position INTEGER NOT NULL,
  type TEXT NOT NULL,
  operation TEXT NOT NULL,
  PRIMARY KEY (panel_id, id));
CREATE TABLE IF NOT EXISTS zones (
  panel_id TEXT NOT NULL,
  button_id TEXT NOT NULL,
  position INTEGER NOT NULL,
  role TEXT NOT NULL,
  u0 REAL NOT NULL, v0 REAL NOT NULL, u1 REAL NOT NULL, v1 REAL NOT NULL,
  FOREIGN KEY (panel_id, button_id) REFERENCES buttons(panel_id, id) ON DELETE CASCADE);
)sql";

// A prepared statement that finalizes itself.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK) {
      throw std::runtime_error(std::string("panel database: ") + sqlite3_errmsg(db));
    }
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  Statement& Bind(int k, const std::string& v) {
    sqlite3_bind_text(stmt_, k, v.c_str(), -1, SQLITE_TRANSIENT);
    return *this;
  }
  Statement& Bind(int k, int v) {
    sqlite3_bind_int(stmt_, k, v);
    return *this;
  }
  Statement& Bind(int k, double v) {
    sqlite3_bind_double(stmt_, k, v);
    return *this;
  }
  /// True while rows come; throws on an error.
  bool Step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw std::runtime_error(std::string("panel database: ") + sqlite3_errmsg(db_));
  }
  void Run() {
    Step();
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }
  std::string Text(int k) const {
    const unsigned char* t = sqlite3_column_text(stmt_, k);
    return t ? reinterpret_cast<const char*>(t) : "";
  }
  int Int(int k) const { return sqlite3_column_int(stmt_, k); }
  double Real(int k) const { return sqlite3_column_double(stmt_, k); }

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

void Exec(sqlite3* db, const char* sql) {
  char* err = nullptr;
  if (sqlite3_exec(db, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string msg = err ? err : "unknown error";
    sqlite3_free(err);
    throw std::runtime_error("panel database: " + msg);
  }
}

}  // namespace

struct PanelDatabase::Impl {
  sqlite3* db = nullptr;
  std::string path;
  int version = 0;

  std::vector<Panel> Load(const char* where, const std::function<void(Statement&)>& bind) const {
    std::vector<Panel> panels;
    Statement p(db, (std::string("SELECT id, tag_id, tag_size_m, reference_color_path, reference_depth_path FROM panels ") +
                     where + " ORDER BY id")
                        .c_str());
    bind(p);
    while (p.Step()) {
      Panel panel;
      panel.id = p.Text(0);
      panel.tag_id = p.Int(1);
      panel.tag_size_m = p.Real(2);
      panel.reference_color_path = p.Text(3);
      panel.reference_depth_path = p.Text(4);
      Statement b(db, "SELECT id, type, operation FROM buttons WHERE panel_id = ? ORDER BY position");
      b.Bind(1, panel.id);
      while (b.Step()) {
        PanelButton button;
        button.id = b.Text(0);
        button.type = ButtonTypeByName(b.Text(1));
        button.operation = OperationByName(b.Text(2));
        Statement z(db, "SELECT role, u0, v0, u1, v1 FROM zones WHERE panel_id = ? AND button_id = ? ORDER BY position");
        z.Bind(1, panel.id).Bind(2, button.id);
        while (z.Step()) {
          button.zones.push_back({ZoneRoleByName(z.Text(0)), z.Real(1), z.Real(2), z.Real(3), z.Real(4)});
        }
        panel.buttons.push_back(std::move(button));
      }
      panels.push_back(std::move(panel));
    }
    return panels;
  }
};

PanelDatabase::PanelDatabase(const std::string& path) : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  if (sqlite3_open_v2(path.c_str(), &impl_->db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) != SQLITE_OK) {
    const std::string msg = impl_->db ? sqlite3_errmsg(impl_->db) : "out of memory";
    sqlite3_close(impl_->db);
    throw std::runtime_error("panel database " + path + ": cannot open: " + msg);
  }
  try {
    Exec(impl_->db, "PRAGMA foreign_keys = ON;");
    Exec(impl_->db, "BEGIN;");
    Exec(impl_->db, kSchema);
    Statement v(impl_->db, "SELECT version FROM schema_version");
    if (v.Step()) {
      impl_->version = v.Int(0);
    } else {
      Statement set(impl_->db, "INSERT INTO schema_version VALUES (?)");
      set.Bind(1, kSchemaVersion).Run();
      impl_->version = kSchemaVersion;
    }
    Exec(impl_->db, "COMMIT;");
  } catch (const std::runtime_error& e) {
    sqlite3_close(impl_->db);
    throw std::runtime_error("panel database " + path + ": not a panel database (" + e.what() + ")");
  }
  if (impl_->version > kSchemaVersion) {
    sqlite3_close(impl_->db);
    throw std::runtime_error("panel database " + path + ": written by a newer version (schema " +
                             std::to_string(impl_->version) + ", this build reads " + std::to_string(kSchemaVersion) +
                             "); upgrade packbot");
  }
}

PanelDatabase::~PanelDatabase() { sqlite3_close(impl_->db); }

int PanelDatabase::schema_version() const { return impl_->version; }

void PanelDatabase::SavePanel(const Panel& panel) {
  ValidatePanel(panel);
  sqlite3* db = impl_->db;
  {
    Statement other(db, "SELECT id FROM panels WHERE tag_id = ? AND id != ?");
    other.Bind(1, panel.tag_id).Bind(2, panel.id);
    if (other.Step()) {
      throw std::invalid_argument("panel '" + panel.id + "': tag " + std::to_string(panel.tag_id) +
                                  " is already on panel '" + other.Text(0) + "'");
    }
  }
  Exec(db, "BEGIN IMMEDIATE;");
  try {
    Statement del(db, "DELETE FROM panels WHERE id = ?");
    del.Bind(1, panel.id).Run();
    Statement p(db,
                "INSERT INTO panels (id, tag_id, tag_size_m, reference_color_path, reference_depth_path) VALUES "
                "(?, ?, ?, ?, ?)");
    p.Bind(1, panel.id).Bind(2, panel.tag_id).Bind(3, panel.tag_size_m).Bind(4, panel.reference_color_path);
    p.Bind(5, panel.reference_depth_path).Run();
    Statement b(db, "INSERT INTO buttons (panel_id, id, position, type, operation) VALUES (?, ?, ?, ?, ?)");
    Statement z(db,
                "INSERT INTO zones (panel_id, button_id, position, role, u0, v0, u1, v1) VALUES (?, ?, ?, ?, ?, ?, ?, ?)");
    for (int k = 0; k < static_cast<int>(panel.buttons.size()); ++k) {
      const PanelButton& button = panel.buttons[k];
      b.Bind(1, panel.id).Bind(2, button.id).Bind(3, k).Bind(4, std::string(ButtonTypeName(button.type)));
      b.Bind(5, std::string(OperationName(button.operation))).Run();
      for (int j = 0; j < static_cast<int>(button.zones.size()); ++j) {
        const Zone& zone = button.zones[j];
        z.Bind(1, panel.id).Bind(2, button.id).Bind(3, j).Bind(4, std::string(ZoneRoleName(zone.role)));
        z.Bind(5, zone.u0).Bind(6, zone.v0).Bind(7, zone.u1).Bind(8, zone.v1).Run();
      }
    }
    Exec(db, "COMMIT;");
  } catch (...) {
    sqlite3_exec(db, "ROLLBACK;", nullptr, nullptr, nullptr);
    throw;
  }
}

std::optional<Panel> PanelDatabase::FindPanel(const std::string& id) const {
  auto found = impl_->Load("WHERE id = ?", [&](Statement& s) { s.Bind(1, id); });
  if (found.empty()) return std::nullopt;
  return found.front();
}

std::optional<Panel> PanelDatabase::FindPanelByTag(int tag_id) const {
  auto found = impl_->Load("WHERE tag_id = ?", [&](Statement& s) { s.Bind(1, tag_id); });
  if (found.empty()) return std::nullopt;
  return found.front();
}

std::vector<Panel> PanelDatabase::Panels() const {
  return impl_->Load("", [](Statement&) {});
}

bool PanelDatabase::RemovePanel(const std::string& id) {
  Statement del(impl_->db, "DELETE FROM panels WHERE id = ?");
  del.Bind(1, id).Run();
  return sqlite3_changes(impl_->db) > 0;
}

std::string PanelDatabase::ExportJson() const {
  nlohmann::json out;
  out["format"] = "switchit-panels/1";
  out["panels"] = nlohmann::json::array();
  for (const Panel& p : Panels()) out["panels"].push_back(nlohmann::json::parse(PanelToJson(p)));
  return out.dump(2);
}

}  // namespace packbot::switchit
