// switchit: SwitchIt operating a button panel (dissertation Ch. 6). `--sim` runs the robot's
// own code (localisation, state detection, primitives on guarded moves) against the
// simulated cell: the demo panel's switches jointed in the physics simulator, the arm
// driving the fingertip, the camera rendering it.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

#include "perception/camera/frame_directory.h"
#include "reconstruction/icp_registration.h"
#include "switchit/annotate/annotation_server.h"
#include "switchit/operation/panel_session.h"
#include "switchit/panel/panel_database.h"
#include "switchit/sim/simulated_cell.h"
#include "tools/cli_util.h"

namespace {

using namespace packbot;
using namespace packbot::switchit;

constexpr char kDescription[] = R"(switchit --sim (--demo | --db FILE --panel ID --press SEQ) [options]
switchit --sim --write-reference DIR [--db FILE --panel ID]
switchit annotate --db FILE [--port N]      serve the annotation page on localhost
switchit export --db FILE                   print the database as JSON

Operates the buttons of a panel in sequence: for each step a capture localises the panel (its
AprilTag, then ICP of the reference capture onto the live one), the button's state is read
from its zones (the two-halves test; an LED against its unlit brightness), the primitive that
brings it where the step asks runs on the arm as guarded moves, and a new capture reads the
state again. SEQ is a comma-separated list: "bell" presses once (a toggle or a rocker is
flipped), "lamp:on" / "lamp:off" bring it on or off (nothing moves when it already is).

--sim: the simulated cell, the demo panel (a momentary push button "bell", a latching one with
an LED "lamp", a "toggle" and a "rocker"; tag36h11 id 5) in front of the arm, its switches
jointed in the physics simulator with Table 6.1's mean forces. --demo operates it annotated as
a careful user would (default sequence bell,lamp:on,toggle,rocker,lamp:off). With --db FILE
--panel ID the panel's zones come from the database (drawn on the reference capture that
--write-reference DIR writes as a one-frame recording; --db with --demo or --write-reference
saves the demo's annotation there to start from). --moved shifts the panel by up to 5 mm and
turns it by up to 0.05 rad between the reference and the operation.

Prints one line per step with the state read before and after and, in simulation, the
simulator's own state. Exit status 0 when every step did what it asked, 1 when one did not
(the reason is printed), 2 for bad arguments. Hardware (--port) is not supported yet: it needs
an RGB-D camera driver.
)";

std::string State(const std::optional<bool>& s) { return s ? (*s ? "on" : "off") : "-"; }

int Run(int argc, char** argv) {
  CLI::App app{kDescription, "switchit"};
  bool sim = false, demo = false, moved = false, verbose = false;
  std::string db_path, panel_id, press, reference_dir, write_reference, tip = "scallop", port;
  SimulatedCellOptions cell_options;
  app.add_flag("--sim", sim, "run against the simulated cell");
  app.add_flag("--demo", demo, "the demo panel, annotated, with a default sequence");
  app.add_option("--db", db_path, "panel database (SQLite)");
  app.add_option("--panel", panel_id, "panel id in the database");
  app.add_option("--press", press, "sequence, e.g. bell,lamp:on,toggle:off");
  app.add_option("--reference", reference_dir, "the panel's reference capture (a one-frame recording directory)");
  app.add_option("--write-reference", write_reference, "write the simulated panel's reference capture to DIR and exit");
  app.add_option("--tip", tip, "cylinder or scallop")->capture_default_str();
  app.add_option("--width", cell_options.width_px, "camera image width (px)")->capture_default_str();
  app.add_option("--seed", cell_options.seed, "seed of the sensor noise and the panel's move")->capture_default_str();
  app.add_flag("--moved", moved, "move the panel a little after the reference capture");
  app.add_option("--port", port, "serial port of the arm (hardware: not supported yet)");
  app.add_flag("--verbose", verbose, "print the zones of each button");
  std::string sub_db;
  int http_port = 8080;
  CLI::App* annotate = app.add_subcommand("annotate", "serve the annotation page: draw each button's zones on a panel's reference image");
  annotate->add_option("--db", sub_db, "panel database (SQLite; created when missing)")->required();
  annotate->add_option("--port", http_port, "port on 127.0.0.1 (0: any free one)")->capture_default_str();
  CLI::App* exporter = app.add_subcommand("export", "print the panel database as JSON (switchit-panels/1)");
  exporter->add_option("--db", sub_db, "panel database (SQLite)")->required();
  std::vector<SequenceStep> steps;
  try {
    app.parse(argc, argv);
    if (annotate->parsed() || exporter->parsed()) {
      // (handled below)
    } else if (!port.empty() || !sim) {
      throw std::invalid_argument(
          "only --sim is supported yet (hardware needs an RGB-D camera driver packbot does not have); run with --sim");
    }
    cell_options.physics.tip_shape = TipShapeByName(tip);
    if (moved) {
      cell_options.max_shift_m = 0.005;
      cell_options.max_yaw_rad = 0.05;
    }
    ValidateSimulatedCellOptions(cell_options);
    if (annotate->parsed() || exporter->parsed()) {
    } else if (write_reference.empty()) {
      if (!demo && (db_path.empty() || panel_id.empty() || press.empty())) {
        throw std::invalid_argument("give --demo, or --db FILE --panel ID --press SEQ");
      }
      steps = ParseSequence(press.empty() ? "bell,lamp:on,toggle,rocker,lamp:off" : press);
    } else if (demo || !press.empty()) {
      throw std::invalid_argument("--write-reference writes the reference and exits: no --demo or --press with it");
    }
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "switchit: " << e.what() << "\n";
    return 2;
  }
  if (annotate->parsed() || exporter->parsed()) {
    try {
      PanelDatabase db(tools::ResolveUserPath(sub_db));
      if (exporter->parsed()) {
        std::printf("%s\n", db.ExportJson().c_str());
        return 0;
      }
      AnnotationServer server(&db, "127.0.0.1", http_port);
      std::printf("serving the annotation page of %s on http://127.0.0.1:%d/ (stop with Ctrl-C)\n", sub_db.c_str(),
                  server.port());
      std::fflush(stdout);
      server.Serve();
      return 0;
    } catch (const std::exception& e) {
      std::cerr << "switchit: " << e.what() << "\n";
      return 1;
    }
  }
  reconstruction::SilencePclMessages();
  // Paths as the user gave them, against the directory `bazel run` was started from; the
  // reference paths stored in a database are absolute, so any working directory reads them.
  if (!db_path.empty()) db_path = tools::ResolveUserPath(db_path);
  if (!reference_dir.empty()) reference_dir = std::filesystem::absolute(tools::ResolveUserPath(reference_dir)).string();
  if (!write_reference.empty()) {
    write_reference = std::filesystem::absolute(tools::ResolveUserPath(write_reference)).string();
  }
  try {
    SimulatedCell cell(cell_options);
    const std::string id = panel_id.empty() ? "demo" : panel_id;
    if (!write_reference.empty()) {
      cell.WriteReference(write_reference);
      std::printf("wrote the reference capture to %s (camera.json, colour/000000.png, depth/000000.png)\n",
                  write_reference.c_str());
      if (!db_path.empty()) {
        Panel panel = cell.AnnotatedPanel(id);
        panel.reference_color_path = perception::FramePath(write_reference, "colour", 0);
        panel.reference_depth_path = perception::FramePath(write_reference, "depth", 0);
        PanelDatabase(db_path).SavePanel(panel);
        std::printf("saved panel '%s' (the demo's annotation) to %s\n", id.c_str(), db_path.c_str());
      }
      return 0;
    }
    Panel panel;
    geometry::Image8 ref_colour = cell.reference_colour();
    perception::DepthImage ref_depth = cell.reference_depth();
    if (demo) {
      panel = cell.AnnotatedPanel(id);
      if (!db_path.empty()) {
        PanelDatabase(db_path).SavePanel(panel);
        std::printf("saved panel '%s' (the demo's annotation) to %s\n", id.c_str(), db_path.c_str());
      }
    } else {
      PanelDatabase db(db_path);
      const std::optional<Panel> found = db.FindPanel(panel_id);
      if (!found) {
        std::string ids;
        for (const Panel& p : db.Panels()) ids += (ids.empty() ? "" : ", ") + p.id;
        std::cerr << "switchit: no panel '" << panel_id << "' in " << db_path << " (it has "
                  << (ids.empty() ? "none" : ids) << ")\n";
        return 2;
      }
      panel = *found;
      const int sim_tag = cell_options.physics.plate.tag_id;
      if (panel.tag_id != sim_tag) {
        std::cerr << "switchit: panel '" << panel.id << "' carries tag " << panel.tag_id
                  << "; the simulated panel carries tag " << sim_tag << "\n";
        return 2;
      }
      if (!reference_dir.empty()) cell.ReadReference(reference_dir, &ref_colour, &ref_depth);
    }
    PanelSession session(panel, ref_colour, ref_depth, cell.arm(), &cell.camera(), &cell.world());
    if (verbose) {
      for (const ButtonZones& z : session.buttons()) {
        std::printf("button %-8s %-6s press (%.1f, %.1f) mm, height %.1f mm%s%s%s\n", z.id.c_str(),
                    ButtonTypeName(z.type), z.press_m.x() * 1e3, z.press_m.y() * 1e3, z.height_m * 1e3,
                    z.half_a ? ", half A" : "", z.half_b ? ", half B" : "", z.led ? ", LED" : "");
      }
    }
    int done = 0;
    for (const SequenceStep& step : steps) session.CheckStep(step);  // all refused before anything moves
    for (size_t k = 0; k < steps.size(); ++k) {
      const StepReport r = session.Run(steps[k]);
      std::string truth = "-";
      for (int b = 0; b < cell.world().num_buttons(); ++b) {
        if (cell.world().button(b).name == r.step.button) truth = cell.world().State(b).on ? "on" : "off";
      }
      const std::string label = r.step.button + (r.step.goal == StepGoal::kPress ? "" : std::string(":") + StepGoalName(r.step.goal));
      std::printf("step %zu %-12s read %-3s -> %-3s  simulator %-3s  %s  %s (%d captures, %d stalls, %.1f s)%s%s\n", k + 1,
                  label.c_str(), State(r.before).c_str(), State(r.after).c_str(), truth.c_str(),
                  r.acted ? "acted" : "still", r.done ? "DONE  " : "FAILED", r.localisations, r.stalls, r.seconds,
                  r.failure.empty() ? "" : ": ", r.failure.c_str());
      done += r.done;
    }
    std::printf("%d of %zu steps done\n", done, steps.size());
    return done == static_cast<int>(steps.size()) ? 0 : 1;
  } catch (const std::invalid_argument& e) {
    std::cerr << "switchit: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "switchit: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) { return Run(argc, argv); }
