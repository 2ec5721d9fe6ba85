#!/usr/bin/env bash
# Installs every Debian package the monorepo builds against. Idempotent: packages
# already present are skipped, so re-running costs a few seconds.
#
# Usage: tools/setup.sh        (as root, or with sudo available)
set -euo pipefail

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

PACKAGES=(
  # Build system (Bazel 4.2.3, WORKSPACE mode) and toolchain.
  bazel-bootstrap bazel-platforms bazel-skylib g++ default-jdk-headless
  # Geometry core.
  libeigen3-dev libfcl-dev libccd-dev libcgal-dev libgmp-dev libmpfr-dev
  libembree-dev libassimp-dev libpng-dev zlib1g-dev
  # Planning, optimisation, physics.
  libompl-dev libboost-graph-dev libboost-serialization-dev libboost-filesystem-dev
  libboost-system-dev coinor-libclp-dev libbullet-dev libbullet-extras-dev
  libceres-dev libgoogle-glog-dev libgflags-dev
  # Perception.
  libopencv-dev libopencv-contrib-dev libpcl-dev libapriltag-dev
  # Utilities.
  nlohmann-json3-dev libcli11-dev libspdlog-dev libfmt-dev libsqlite3-dev libcpp-httplib-dev
  # Drivers: Modbus RTU (the Robotiq EPick gripper).
  libmodbus-dev
  # Tests and benchmarks (picosat: the SAT solver the Theorem-2 reduction test compares with).
  libgtest-dev libgmock-dev libbenchmark-dev picosat
  # Browser tests of the local web pages: Debian's Chromium (never a downloaded browser),
  # driven by playwright-core from npm (tools/web) on Node.js.
  chromium nodejs
)

# The npm packages of the browser tests, from tools/web/package-lock.json (idempotent).
install_web_packages() {
  local web
  web="$(dirname "$0")/web"
  if [ -f "$web/node_modules/playwright-core/package.json" ] &&
     grep -q "\"version\": \"$(sed -n 's/.*"playwright-core": "\(.*\)".*/\1/p' "$web/package.json")\"" \
       "$web/node_modules/playwright-core/package.json"; then
    echo "setup: npm packages of tools/web already installed"
    return 0
  fi
  if ! command -v npm > /dev/null; then
    $SUDO apt-get install -y -qq --no-install-recommends npm || { echo "setup: npm could not be installed"; return 1; }
  fi
  # playwright-core 1.64 needs Node.js 20 or newer (Debian 12's own nodejs is 18).
  local major
  major="$(node -p 'process.versions.node.split(".")[0]' 2>/dev/null || echo 0)"
  if [ "$major" -lt 20 ]; then
    echo "setup: Node.js $(node --version 2>/dev/null) is too old for the browser tests' playwright-core (need >= 20, e.g. NodeSource's nodejs)"
    return 1
  fi
  echo "setup: npm ci in tools/web"
  (cd "$web" && npm ci --no-audit --no-fund --loglevel=error)
}

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} packages already installed"
  install_web_packages
  exit $?
fi

echo "setup: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
install_web_packages
echo "setup: done"
