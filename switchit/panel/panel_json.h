#pragma once
// One panel as JSON, the form the database's export ("switchit-panels/1") and the annotation
// page use: {"id", "tag_id", "tag_size_m", "reference_color_path", "reference_depth_path",
// "buttons": [{"id", "type", "operation", "zones": [{"role", "u0", "v0", "u1", "v1"}]}]},
// enums by name (button_type.h, panel.h).
#include <string>

#include "switchit/panel/panel.h"

namespace packbot::switchit {

std::string PanelToJson(const Panel& panel);

/// Parses and validates (ValidatePanel) a panel. Throws std::invalid_argument naming the
/// field ("buttons[1].zones[0].role: ...") for invalid JSON, a missing or mistyped field, an
/// unknown name, or a panel ValidatePanel refuses. The reference paths and the tag size are
/// optional (empty, 0.04 m).
Panel PanelFromJson(const std::string& text);

}  // namespace packbot::switchit
