#include "tools/cli_util.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace packbot::tools {

std::string ResolveUserPath(const std::string& path) {
  if (path.empty()) return path;
  const std::filesystem::path p(path);
  if (p.is_absolute()) return path;
  if (const char* wd = std::getenv("BUILD_WORKING_DIRECTORY"); wd != nullptr && *wd != '\0') {
    return (std::filesystem::path(wd) / p).string();
  }
  return path;
}

std::vector<std::string> SplitIds(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string id; std::getline(in, id, ',');) {
    if (!id.empty()) out.push_back(id);
  }
  return out;
}

}  // namespace packbot::tools
