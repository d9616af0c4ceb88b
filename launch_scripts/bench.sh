#!/usr/bin/env bash
# Builds and runs the Google Benchmarks (one thread), printing a table. Not part of the tests.
#   ./launch_scripts/bench.sh [sim_bench] [extra Google Benchmark flags]
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/launch_scripts/setup.sh"
which="${1:-sim_bench}"
shift || true
export OMP_NUM_THREADS=1
exec "${RDH_BUILD_DIR:-$ROOT/build}/bench/$which" --benchmark_repetitions=5 \
  --benchmark_report_aggregates_only=true "$@"
