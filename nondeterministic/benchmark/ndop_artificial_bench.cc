// Fig. 3.14 of the dissertation with its artificial oracle: NDOP (Alg. 6) where Offline-Pack
// always succeeds and returns a plan that starts with the requested counterexample prefix, the
// rest in random order, whose CDG is a random subset of the maximally dependent CDG (every item
// depends on every earlier item of the plan), each edge kept with probability p. Prints, per
// dependency model, verifier variant and n: oracle calls (plans) and total verification time.
//
//   bazel run -c opt //nondeterministic/benchmark:ndop_artificial_bench -- [cap_s] [max_n] [seed] [variant]
//
// variant (optional) runs only the variant of that name, e.g. "incremental".
// cap_s (default 20) bounds each (model, variant, n) cell like the seed's 10-minute cap
// (cap_s = 600); a variant stops growing n after its first timeout. "incremental" resumes
// one coverage search across oracle calls (VerifyCdgCoverageIncremental) where Alg. 6 as
// printed ("standard") verifies from scratch after each.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "nondeterministic/cdg.h"
#include "nondeterministic/coverage.h"

namespace packbot::nondeterministic {
namespace {

struct Variant {
  std::string name;
  int buffer = 0;       // k
  int classes = 0;      // 0: all items distinct
  bool memoize = false;
  bool incremental = false;  // VerifyCdgCoverageIncremental instead of Alg. 6's restarts
};

struct Cell {
  int64_t oracle_calls = 0;
  double verify_s = 0.0;
  int64_t recursive_calls = 0;
  bool timed_out = false;
};

Cdg ArtificialPlanCdg(const std::vector<int>& prefix, int n, double p, std::mt19937_64& rng) {
  std::vector<char> used(n, 0);
  std::vector<int> order = prefix;
  for (int v : prefix) used[v] = 1;
  std::vector<int> rest;
  for (int v = 0; v < n; ++v) {
    if (!used[v]) rest.push_back(v);
  }
  std::shuffle(rest.begin(), rest.end(), rng);
  order.insert(order.end(), rest.begin(), rest.end());
  std::bernoulli_distribution keep(p);
  std::vector<std::pair<int, int>> edges;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (p >= 1.0 || keep(rng)) edges.emplace_back(order[i], order[j]);
    }
  }
  return Cdg(n, edges);
}

Cell RunNdop(const Variant& variant, int n, double p, double cap_s, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<int> classes(n);
  for (int v = 0; v < n; ++v) classes[v] = variant.classes > 0 ? v % variant.classes : v;
  CoverageOptions options;
  options.memoize_covered_states = variant.memoize;
  options.max_recursive_calls = 200'000'000;
  std::vector<Cdg> graphs;
  Cell cell;
  const auto start = std::chrono::steady_clock::now();
  if (variant.incremental) {
    // One resumed search; the oracle is timed with it (it only draws a random graph).
    const CoverageOracle oracle = [&](const std::vector<int>& prefix) -> std::optional<Cdg> {
      if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > cap_s) {
        cell.timed_out = true;
        return std::nullopt;
      }
      ++cell.oracle_calls;
      return ArtificialPlanCdg(prefix, n, p, rng);
    };
    const IncrementalCoverageResult r = VerifyCdgCoverageIncremental({}, n, oracle, options);
    cell.verify_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    cell.recursive_calls = r.coverage.recursive_calls;
    if (r.coverage.status == CoverageStatus::kCallLimitReached) cell.timed_out = true;
    return cell;
  }
  while (true) {
    const auto t0 = std::chrono::steady_clock::now();
    CoverageResult r;
    if (variant.classes > 0) {
      r = VerifyCdgCoverageEq(graphs, classes, options);
    } else if (variant.buffer > 0) {
      r = VerifyCdgCoverageBuf(graphs, n, variant.buffer, options);
    } else {
      r = VerifyCdgCoverage(graphs, n, options);
    }
    const auto t1 = std::chrono::steady_clock::now();
    cell.verify_s += std::chrono::duration<double>(t1 - t0).count();
    cell.recursive_calls += r.recursive_calls;
    if (r.status == CoverageStatus::kCovered) break;
    if (r.status == CoverageStatus::kCallLimitReached ||
        std::chrono::duration<double>(t1 - start).count() > cap_s) {
      cell.timed_out = true;
      break;
    }
    graphs.push_back(ArtificialPlanCdg(r.counterexample, n, p, rng));
    ++cell.oracle_calls;
  }
  return cell;
}

int Main(int argc, char** argv) {
  const double cap_s = argc > 1 ? std::atof(argv[1]) : 20.0;
  const int max_n = argc > 2 ? std::atoi(argv[2]) : 12;
  const uint64_t seed = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 1;
  const std::string only = argc > 4 ? argv[4] : "";
  if (cap_s <= 0 || max_n < 1) {
    std::fprintf(stderr,
                 "usage: ndop_artificial_bench [cap_s > 0] [max_n >= 1] [seed] [variant]\n");
    return 2;
  }
  const std::vector<Variant> variants = {
      {"standard", 0, 0, false}, {"standard+memo", 0, 0, true},
      {"incremental", 0, 0, false, true}, {"buffer k=1", 1, 0, false},
      {"buffer k=2", 2, 0, false}, {"buffer k=3", 3, 0, false}, {"equiv 2", 0, 2, false},
      {"equiv 3", 0, 3, false},   {"equiv 4", 0, 4, false},
  };
  if (!only.empty() && std::none_of(variants.begin(), variants.end(),
                                     [&](const Variant& v) { return v.name == only; })) {
    std::string names;
    for (const Variant& v : variants) names += " '" + v.name + "'";
    std::fprintf(stderr, "unknown variant '%s'; the variants are%s\n", only.c_str(), names.c_str());
    return 2;
  }
  std::printf("Fig. 3.14, artificial oracle; cap %.0f s per cell, seed %llu\n", cap_s,
              static_cast<unsigned long long>(seed));
  std::printf("%-22s %-14s %3s %12s %12s %14s\n", "model", "variant", "n", "oracle_calls",
              "verify_s", "recursive_calls");
  for (const auto& [model, p] : {std::pair<const char*, double>{"(a) fully dependent", 1.0},
                                 std::pair<const char*, double>{"(b) 50% dependencies", 0.5}}) {
    for (const Variant& variant : variants) {
      if (!only.empty() && variant.name != only) continue;
      for (int n = 2; n <= max_n; ++n) {
        const Cell cell = RunNdop(variant, n, p, cap_s, seed * 1000 + n);
        std::printf("%-22s %-14s %3d %12lld %12.4f %14lld%s\n", model, variant.name.c_str(), n,
                    static_cast<long long>(cell.oracle_calls), cell.verify_s,
                    static_cast<long long>(cell.recursive_calls),
                    cell.timed_out ? "  (cap reached)" : "");
        std::fflush(stdout);
        if (cell.timed_out) break;
      }
    }
  }
  return 0;
}

}  // namespace
}  // namespace packbot::nondeterministic

int main(int argc, char** argv) { return packbot::nondeterministic::Main(argc, argv); }
