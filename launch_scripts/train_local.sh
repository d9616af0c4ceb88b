#!/usr/bin/env bash
# Training in one process (simulator, agents and learner; no DDS): the fastest way to reproduce
# results on one machine. Same options and run folder as train.sh.
#   ./launch_scripts/train_local.sh [--config config/<preset>.yaml] [--seed N] [--out DIR]
#                                   [--set key=value ...] [--resume RUN_DIR]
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
