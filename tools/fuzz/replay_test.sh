#!/usr/bin/env bash
# Runs a fuzz target's replay binary on its corpus directories (the regression test).
set -euo pipefail
exec "$@"
