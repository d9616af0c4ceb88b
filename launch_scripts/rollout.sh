#!/usr/bin/env bash
# Simulator episodes with a scripted or random policy, printing each return (no learning).
#   ./launch_scripts/rollout.sh [--config config/pp3.yaml] [--episodes N] [--policy scripted|random]
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/launch_scripts/setup.sh"
cd "$ROOT"
exec "${RDH_BUILD_DIR:-$ROOT/build}/nodes/rdh_rollout" "$@"
