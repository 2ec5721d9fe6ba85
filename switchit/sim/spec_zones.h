#pragma once
// The calibration zones a careful user would draw for a simulated switch, in the simulator's
// panel frame (physical_panel.h): the press zone over its centre, the halves of a toggle
// (half A above the pivot, where its lever leans when "up") or a rocker (half A below the
// pivot: a rocker "up" has its upper end pressed in, so its lower end stands out), an LED
// zone over a lit cap's middle.
#include <vector>

#include "switchit/operation/button_zones.h"
#include "switchit/panel/panel.h"
#include "switchit/sim/physical_panel.h"

namespace packbot::switchit {

/// The zones of `spec` (id = its name; height: a push button's cap, a toggle's lever length,
/// a rocker's pivot height). Throws std::invalid_argument naming
/// the button for a type the simulator does not have.
ButtonZones ZonesOfSpec(const PhysicalButtonSpec& spec);

/// The panel as a user annotates it on a reference capture: each spec's zones projected into
/// the reference image (the panel at T_camera_panel_reference, the simulator's panel frame),
/// with the tag of `plate`. Throws like ZonesOfSpec and PanelRectToPixels.
Panel AnnotatedPanel(const std::string& panel_id, const std::vector<PhysicalButtonSpec>& specs,
                     const RenderedPanelOptions& plate, const perception::PinholeIntrinsics& intrinsics,
                     const Eigen::Isometry3d& T_camera_panel_reference);

}  // namespace packbot::switchit
