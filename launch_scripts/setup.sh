#!/usr/bin/env bash
# Shared set-up: installs the Debian packages the project needs when any is missing (quiet when all
# are there), then configures and builds with CMake (Release, incremental, -j2) into build/.
# Sourced or run by the other scripts; run it alone to just build.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${RDH_BUILD_DIR:-$ROOT/build}"
JOBS="${RDH_JOBS:-2}"

# libopenblas0-openmp: without it LibTorch runs on the reference BLAS, about 30x slower.
# gnuplot-nox: rdh_report's learning-curve PNGs.
# libssl-dev, openssl: DDS Security (the enclave checks, launch_scripts/keystore.sh).
# chromium, libxml2-utils, libpng-dev: the rendering test (Scripts.render) parses rdh_render's
# SVG (xmllint) and checks a headless Chromium screenshot of it (libpng); nothing else uses them.
# clang-format: Scripts.format checks every source against .clang-format.
# libzstd-dev, liblz4-dev: the compressed chunks of bag record's MCAP files.
# libwebsocketpp-dev, libasio-dev, nlohmann-json3-dev: rdh_topic bridge's Foxglove WebSocket
# server (header-only) and the protocol's JSON.
# libfastrtps-dev, fastddsgen: Fast DDS (ROS 2's default RMW vendor) for the cross-vendor test
# (Dds.fastdds); nothing in the product links it.
PACKAGES=(
  build-essential cmake
  cyclonedds-dev cyclonedds-tools
  libeigen3-dev
  libtorch-dev libopenblas0-openmp
  libyaml-cpp-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev
  libssl-dev openssl
  libzstd-dev liblz4-dev
  libwebsocketpp-dev libasio-dev nlohmann-json3-dev
  gnuplot-nox
  libfastrtps-dev fastddsgen
  chromium libxml2-utils libpng-dev
  clang-format
)

missing=()
for p in "${PACKAGES[@]}"; do
  status="$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)"
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done
# node and npm (Debian's nodejs, npm, unless a node is already there): the tests' MCAP and
# Foxglove clients below.
command -v npm >/dev/null || missing+=(nodejs npm)
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  if [[ "$(id -u)" != 0 ]]; then SUDO="sudo"; fi
  log="$(mktemp)"
  if ! { $SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq \
         --no-install-recommends "${missing[@]}"; } >"$log" 2>&1; then
    cat "$log" >&2
    echo "setup: package installation failed (log above)" >&2
    exit 1
  fi
  rm -f "$log"
fi

mkdir -p "$BUILD_DIR"
log="$BUILD_DIR/build.log"
if [[ ! -f "$BUILD_DIR/CMakeCache.txt" ]]; then
  echo "setup: configuring (Release) in $BUILD_DIR"
  if ! cmake -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release >"$log" 2>&1; then
    cat "$log" >&2
    echo "setup: cmake configure failed (log: $log)" >&2
    exit 1
  fi
fi
if ! cmake --build "$BUILD_DIR" -j "$JOBS" >"$log" 2>&1; then
  grep -E -B2 -A12 'error|Error' "$log" | head -80 >&2 || tail -40 "$log" >&2
  echo "setup: build failed (full log: $log)" >&2
  exit 1
fi

# The test-only clients from the npm registry, at the versions tests/clients/package-lock.json
# pins: the MCAP format's own reader and Foxglove's decompressors and ROS 2 deserializer, which
# the tests open bag files with. Into build/clients/, again only when the lock file changed.
clients="$BUILD_DIR/clients"
if ! cmp -s "$ROOT/tests/clients/package-lock.json" "$clients/package-lock.json" ||
   [[ ! -d "$clients/node_modules" ]]; then
  echo "setup: installing the test clients (npm ci, tests/clients/package-lock.json)"
  mkdir -p "$clients"
  cp "$ROOT/tests/clients/package.json" "$ROOT/tests/clients/package-lock.json" "$clients/"
  if ! (cd "$clients" && npm ci --no-audit --no-fund --loglevel=error) >"$clients/npm.log" 2>&1; then
    cat "$clients/npm.log" >&2
    rm -f "$clients/package-lock.json"  # tried again next time
    echo "setup: npm ci of the test clients failed (log above)" >&2
    exit 1
  fi
fi
