#pragma once
// The panel database: panels, their buttons and calibration zones in one SQLite file
// (schema versioned; every write one transaction, so a failed save leaves the file as it
// was), with a JSON export ("switchit-panels/1").
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "switchit/panel/panel.h"

namespace packbot::switchit {

class PanelDatabase {
 public:
  /// The schema version this code writes and reads.
  static constexpr int kSchemaVersion = 1;

  /// Opens (or creates) the database at `path` (":memory:" for a scratch one). Throws
  /// std::runtime_error naming the path when it cannot be opened, is not a panel database,
  /// or was written by a newer version ("upgrade packbot").
  explicit PanelDatabase(const std::string& path);
  ~PanelDatabase();
  PanelDatabase(const PanelDatabase&) = delete;
  PanelDatabase& operator=(const PanelDatabase&) = delete;

  /// Inserts or replaces the panel with its buttons and zones, atomically. Throws
  /// std::invalid_argument for an invalid panel or a tag id another panel has;
  /// std::runtime_error for a database error (the file is unchanged).
  void SavePanel(const Panel& panel);
  std::optional<Panel> FindPanel(const std::string& id) const;
  std::optional<Panel> FindPanelByTag(int tag_id) const;
  /// All panels, by id.
  std::vector<Panel> Panels() const;
  /// True when a panel was removed.
  bool RemovePanel(const std::string& id);
  int schema_version() const;

  /// Every panel as JSON: {"format": "switchit-panels/1", "panels": [...]}, names for enums.
  std::string ExportJson() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace packbot::switchit
