#!/usr/bin/env bash
# The whole test suite: set-up, build, then every ctest test. Extra arguments go to ctest
# (for example -R Navigation).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/launch_scripts/setup.sh"
cd "${RDH_BUILD_DIR:-$ROOT/build}"
ctest --output-on-failure -j "${RDH_JOBS:-2}" "$@"
