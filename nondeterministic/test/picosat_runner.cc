#include "nondeterministic/test/picosat_runner.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace packbot::nondeterministic::testing {

std::string FindPicosat() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const std::string candidate = dir + "/picosat";
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  if (access("/usr/bin/picosat", X_OK) == 0) return "/usr/bin/picosat";
  throw std::runtime_error(
      "picosat not found on PATH or at /usr/bin/picosat: the SAT-reduction test needs it as an "
      "independent solver. Install it with tools/setup.sh (Debian package picosat: "
      "apt-get install --no-install-recommends picosat)");
}

bool PicosatSatisfiable(const CnfFormula& formula, const std::string& name) {
  const std::string solver = FindPicosat();
  const char* tmp = std::getenv("TEST_TMPDIR");
  const std::string dir = tmp && *tmp ? tmp : "/tmp";
  const std::string cnf_path = dir + "/" + name + ".cnf";
  {
    std::ofstream out(cnf_path);
    if (!out) throw std::runtime_error("cannot write " + cnf_path);
    WriteDimacs(formula, out);
  }
  const std::string command = "'" + solver + "' '" + cnf_path + "' > '" + cnf_path + ".out' 2>&1";
  const int status = std::system(command.c_str());
  if (status == -1 || !WIFEXITED(status)) {
    throw std::runtime_error("could not run '" + command + "'");
  }
  const int code = WEXITSTATUS(status);
  if (code == 10) return true;
  if (code == 20) return false;
  throw std::runtime_error("picosat exited with status " + std::to_string(code) + " on " +
                           cnf_path + " (expected 10 = SAT or 20 = UNSAT); see " + cnf_path +
                           ".out");
}

}  // namespace packbot::nondeterministic::testing
