#!/usr/bin/env bash
# The main job. Until the DDS runtime lands it builds everything and runs simulator episodes with
# the scripted policy, printing each episode's return.
#   ./launch_scripts/train.sh [--config config/pp3.yaml] [--episodes N] [--policy scripted|random]
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/launch_scripts/setup.sh"
cd "$ROOT"
exec "${RDH_BUILD_DIR:-$ROOT/build}/nodes/rdh_rollout" "$@"
