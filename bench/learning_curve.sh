#!/usr/bin/env bash
# Trains RDHNet on cn3 (the authors' settings: 3 random references, soft targets) for a budget
# and writes its learning curve next to the authors' logged one. Long: run it in the background.
#   bench/learning_curve.sh [ENV_STEPS=300000] [RUN_DIR=runs/curve-cn3-rdhnet] [extra rdh_train args]
#   bench/learning_curve.sh --resume RUN_DIR       (continue an interrupted curve)
# Output: RUN_DIR/log.csv (env_steps, test return mean/std, ...) and RUN_DIR/curve.tsv with the
# running mean of the last 5 tests, the statistic of the authors' curve.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/launch_scripts/setup.sh"
cd "$ROOT"
TRAIN="${RDH_BUILD_DIR:-$ROOT/build}/nodes/rdh_train"
if [[ "${1:-}" == "--resume" ]]; then
  dir="$2"
  "$TRAIN" --resume "$dir"
else
  steps="${1:-300000}"
  dir="${2:-runs/curve-cn3-rdhnet}"
  shift $(( $# > 2 ? 2 : $# ))
  "$TRAIN" --config config/cn3.yaml --out "$dir" --set learner.t_max="$steps" "$@"
fi
awk -F, 'NR > 1 { n++; v[n] = $3; s = 0; k = 0;
               for (i = n; i > n - 5 && i > 0; i--) { s += v[i]; k++ }
               printf "%d\t%.3f\t%.3f\t%.1f\n", $1, s / k, $3, $11 }' \
  "$dir/log.csv" > "$dir/curve.tsv"
echo "curve: $dir/curve.tsv (env_steps, running mean of 5 tests, test mean, wall seconds)"
