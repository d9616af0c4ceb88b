#!/usr/bin/env bash
# The main job: set-up, build, then training with a progress display and a run folder under runs/.
# With no arguments it trains RDHNet on cooperative navigation with 3 agents (config/cn3.yaml).
#   ./launch_scripts/train.sh [--config config/<preset>.yaml] [--seed N] [--out DIR]
#                             [--set key=value ...] [--resume RUN_DIR]
# Training currently runs in one process (simulator, agents and learner; no DDS yet).
# Ctrl-C stops after the current episode and leaves a checkpoint to --resume from.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/launch_scripts/setup.sh"
cd "$ROOT"
args=("$@")
if [[ " ${args[*]-} " != *" --config "* && " ${args[*]-} " != *" --resume "* ]]; then
  args=(--config config/cn3.yaml "${args[@]}")
fi
exec "${RDH_BUILD_DIR:-$ROOT/build}/nodes/rdh_train" "${args[@]}"
