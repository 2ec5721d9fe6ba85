#pragma once
// Small helpers shared by the command-line tools in tools/.

#include <functional>
#include <string>
#include <vector>

namespace packbot::tools {

/// Resolves a path given on the command line. Under `bazel run` the process runs in the
/// runfiles tree, so a relative path is taken relative to BUILD_WORKING_DIRECTORY (the
/// directory the user ran bazel from); otherwise relative to the current directory.
std::string ResolveUserPath(const std::string& path);

/// The ids of a comma-separated list ("a,b,,c" -> a, b, c): empty entries are dropped, ids
/// are not trimmed.
std::vector<std::string> SplitIds(const std::string& text);

/// Runs fn(k) for every k in [0, n) on max(1, threads) threads, each taking the next k as it
/// finishes one; fn must be thread-safe. Returns when all are done.
void ParallelFor(int n, int threads, const std::function<void(int)>& fn);

}  // namespace packbot::tools
