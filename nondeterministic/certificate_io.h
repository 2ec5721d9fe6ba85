#pragma once
// NDOP certificates as files, "ndop-certificate/1":
//
// { "format": "ndop-certificate/1",
//   "container": {"id": "K3", "inner_size_m": [x, y, z]},
//   "items": ["id", ...],                 (instance ids; graph and plan items refer to them)
//   "options": {...},                     (SolverSettings: constraints, grasp, arm, ...)
//   "plans": [<"packing-plan/1" object>, ...],
//   "cdgs": [[["before", "after"], ...], ...],   (one edge list per plan)
//   "stats": {"planner_calls": n, "time_s": t} }  (numbers only)

#include <map>
#include <string>
#include <vector>

#include "nondeterministic/ndop.h"
#include "nondeterministic/solver_settings.h"
#include "packing/items/container_catalog.h"

namespace packbot::nondeterministic {

struct NdopCertificateFile {
  packing::ContainerSpec container;  // id and inner size only
  std::vector<std::string> items;    // instance ids; item i of the graphs is items[i]
  SolverSettings settings;
  NdopCertificate certificate;
  std::map<std::string, double> stats;
};

std::string NdopCertificateToJson(const NdopCertificateFile& file);

/// Strict: wrong format tag, missing or mistyped fields, a plan count different from the
/// graph count, plans that do not place exactly the file's items in its container, edges
/// naming unknown items or forming a cycle are rejected with std::invalid_argument naming
/// `source_name` and the field (e.g. "cdgs[1][0]").
NdopCertificateFile ParseNdopCertificate(const std::string& json_text, const std::string& source_name);

/// File versions (std::runtime_error when the file cannot be read or written).
NdopCertificateFile LoadNdopCertificate(const std::string& path);
void SaveNdopCertificate(const NdopCertificateFile& file, const std::string& path);

}  // namespace packbot::nondeterministic
