#pragma once
// Test-only: decide a CNF formula with the external picosat binary (Debian package picosat,
// installed by tools/setup.sh), as an independent oracle for the Theorem-2 reduction.

#include <string>

#include "nondeterministic/sat_reduction.h"

namespace packbot::nondeterministic::testing {

/// Path of the picosat binary: the first executable `picosat` on PATH, else /usr/bin/picosat.
/// @throws std::runtime_error if there is none, saying how to install it.
std::string FindPicosat();

/// True iff picosat finds `formula` satisfiable. Writes <dir>/<name>.cnf (dir: TEST_TMPDIR, or
/// /tmp outside Bazel) and runs picosat on it (exit status 10 = SAT, 20 = UNSAT).
/// @throws std::runtime_error if picosat is missing or exits with another status.
bool PicosatSatisfiable(const CnfFormula& formula, const std::string& name);

}  // namespace packbot::nondeterministic::testing
