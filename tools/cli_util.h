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

}  // namespace packbot::tools
