#include "switchit/primitives/executor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "robot/drivers/linear_actuator/linear_actuator.h"

namespace packbot::switchit {

void ValidateExecutorOptions(const ExecutorOptions& o) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  auto fail = [](const std::string& what) { throw std::invalid_argument("ExecutorOptions: " + what); };
  if (!positive(o.step_m)) fail("step_m must be finite and > 0 (m)");
  if (!positive(o.step_time_s)) fail("step_time_s must be finite and > 0 (s)");
  if (!positive(o.stall_time_s)) fail("stall_time_s must be finite and > 0 (s)");
  if (!positive(o.stall_tolerance_m)) fail("stall_tolerance_m must be finite and > 0 (m)");
  if (!(o.lag_m >= 0.0) || !std::isfinite(o.lag_m)) fail("lag_m must be finite and >= 0 (m)");
  if (!positive(o.settle_timeout_s)) fail("settle_timeout_s must be finite and > 0 (s)");
}

PrimitiveRun ExecutePath(const std::vector<Waypoint>& path, const CalibratedArm& arm,
                         const Eigen::Isometry3d& T_camera_panel, ArmDevice* device, const ExecutorOptions& o) {
  if (device == nullptr) throw std::invalid_argument("ExecutePath: no device");
  ValidateExecutorOptions(o);
  PrimitiveRun run;
  const Eigen::Isometry3d T_panel_camera = T_camera_panel.inverse();
  auto tip_panel = [&](const ArmJoints& j) { return T_panel_camera * arm.TipInCamera(j); };
  auto fail = [&](int at, const std::string& why) {
    device->Halt();
    run.stopped_at = at;
    run.error = why;
    try {
      run.tip_panel_m = tip_panel(device->Measured());
    } catch (...) {
    }
    return run;
  };
  if (path.empty()) {
    run.completed = true;
    return run;
  }
  int current = 0;  // the waypoint being worked towards, for the report of a fault
  try {
    Eigen::Vector3d from = tip_panel(device->Measured());
    run.min_tip_z_m = std::numeric_limits<double>::infinity();
    for (int w = 0; w < static_cast<int>(path.size()); ++w) {
      current = w;
      const Waypoint& wp = path[w];
      const int steps = std::max(1, static_cast<int>(std::ceil((wp.tip_panel_m - from).norm() / o.step_m)));
      robot::linear_actuator::StallDetector stall(o.stall_time_s, o.stall_tolerance_m);
      bool stalled = false;
      for (int k = 1; k <= steps && !stalled; ++k) {
        const Eigen::Vector3d p = from + (wp.tip_panel_m - from) * (static_cast<double>(k) / steps);
        const ArmIkResult ik = arm.SolveIk(T_camera_panel * p);
        if (!ik.joints) {
          return fail(w, "the tip cannot reach (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " +
                             std::to_string(p.z()) + ") m on the panel: " + ReachFailureName(ik.failure));
        }
        device->Command(*ik.joints);
        device->WaitS(o.step_time_s);
        if (!wp.guarded) continue;
        const ArmJoints measured = device->Measured();
        run.min_tip_z_m = std::min(run.min_tip_z_m, tip_panel(measured).z());
        const bool behind = ik.joints->extension_m - measured.extension_m > o.lag_m;
        if (behind && stall.Update(device->NowS(), measured.extension_m)) stalled = true;
        if (!behind) stall.Reset();
        // Hold the last target while waiting for a stall or for the actuator to catch up; an
        // actuator that does neither within the settle timeout (held back but not still: a
        // tip trembling on a lever) has stopped making progress, which ends the segment as
        // a stall does.
        double progress_s = device->NowS(), progress_m = measured.extension_m;
        while (k == steps && behind && !stalled) {
          device->WaitS(o.step_time_s);
          const ArmJoints m = device->Measured();
          run.min_tip_z_m = std::min(run.min_tip_z_m, tip_panel(m).z());
          if (ik.joints->extension_m - m.extension_m <= o.lag_m) break;
          // The timeout runs from the last real progress, not from the last step.
          if (m.extension_m - progress_m > o.stall_tolerance_m) {
            progress_s = device->NowS();
            progress_m = m.extension_m;
          }
          stalled = stall.Update(device->NowS(), m.extension_m);
          if (!stalled && device->NowS() - progress_s > o.settle_timeout_s) {
            stalled = true;
            ++run.hold_timeouts;
          }
        }
      }
      // A stall ends this segment where the actuator stopped (a hard stop, a lever's top);
      // the path goes on from there. A free segment waits for the arm to arrive.
      if (stalled) ++run.stalls;
      if (!wp.guarded) {
        const ArmIkResult goal = arm.SolveIk(T_camera_panel * wp.tip_panel_m);
        const double t0 = device->NowS();
        for (;;) {
          const ArmJoints m = device->Measured();
          if (std::abs(goal.joints->extension_m - m.extension_m) <= o.lag_m &&
              std::abs(goal.joints->pan_rad - m.pan_rad) <= 0.002 && std::abs(goal.joints->tilt_rad - m.tilt_rad) <= 0.002) {
            break;
          }
          if (device->NowS() - t0 > o.settle_timeout_s) {
            return fail(w, "the arm did not reach waypoint " + std::to_string(w) + " within " +
                               std::to_string(o.settle_timeout_s).substr(0, 4) + " s of a free move (blocked?)");
          }
          device->WaitS(o.step_time_s);
        }
      }
      from = tip_panel(device->Measured());
    }
    if (!std::isfinite(run.min_tip_z_m)) run.min_tip_z_m = 0.0;
    run.completed = true;
    run.stopped_at = static_cast<int>(path.size());
    run.tip_panel_m = tip_panel(device->Measured());
    return run;
  } catch (const std::exception& e) {
    return fail(current, std::string("device fault, arm halted: ") + e.what());
  }
}

}  // namespace packbot::switchit
