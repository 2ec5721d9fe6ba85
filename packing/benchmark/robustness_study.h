#pragma once
// The study of bench_robustness (Fig. 5.7, the simulated Table 5.2): every order is planned
// once per kind of plan (V1/V3 without, V2/V4 with the robust margin), then every
// (order, strategy, error scale) cell is run in the simulator with the order's error draws,
// and tallied by RobustnessProtocol's rules: an order without a plan, or whose planning or
// run threw, is a failure of every cell it belongs to, with its cause.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "packing/benchmark/robustness_protocol.h"
#include "packing/cell/sim_cell.h"

namespace packbot::packing {

struct RobustnessStudyOptions {
  std::vector<CellStrategy> variants = {CellStrategy::kV1OpenLoop, CellStrategy::kV2Robust,
                                        CellStrategy::kV3ClosedLoop, CellStrategy::kV4RobustClosedLoop};
  std::vector<double> scales = {0.0, 0.5, 1.0, 1.5, 2.0};
  /// The cell's options (strategy, error scale and seed are set per cell).
  SimCellOptions base;
  /// Order k's error draws use seed * 1000 + k, the same in every strategy and scale.
  std::uint64_t seed = 1;
  int threads = 1;
};

/// One finished cell run (or, with `planning` set, one order planned), for progress output.
struct StudyProgress {
  /// An order's plans are made (outcome null; `error` says why planning threw, if it did).
  bool planning = false;
  bool plain_planned = false, robust_planned = false;
  int order = 0;
  CellStrategy strategy = CellStrategy::kV1OpenLoop;
  double scale = 0.0;
  const SimCellOutcome* outcome = nullptr;  // null when `error` is set
  std::string error;
  int done = 0, total = 0;
};

struct RobustnessStudyResult {
  /// tallies[v][s]: variant v, scale s of the options.
  std::vector<std::vector<RobustnessTally>> tallies;
};

/// Runs the study on `num_orders` orders in `container`; load_order(k) returns order k's
/// items (called once per order, from the worker threads; what it throws fails that order in
/// every cell). `progress`, when set, is called after every order is planned and after every
/// cell run (serialised). Throws
/// std::invalid_argument for empty variants or scales, a negative scale or threads < 1.
RobustnessStudyResult RunRobustnessStudy(int num_orders,
                                         const std::function<std::vector<PackItem>(int)>& load_order,
                                         const ContainerSpec& container, const RobustnessStudyOptions& options,
                                         const std::function<void(const StudyProgress&)>& progress = {});

}  // namespace packbot::packing
