#!/usr/bin/env bash
# Trains RDHNet on cn3 (the authors' settings: 3 random references, soft targets) for a budget
# and writes its learning curve next to the authors' logged one. Long: run it in the background.
#   bench/learning_curve.sh [ENV_STEPS=300000] [RUN_DIR=runs/curve-cn3-rdhnet] [extra rdh_train args]
#   bench/learning_curve.sh --resume RUN_DIR       (continue an interrupted curve)
#   bench/learning_curve.sh --plot RUN_DIR [EARLIER_CURVE.tsv]   (only write curve.tsv and curve.png)
# Output: RUN_DIR/log.csv (env_steps, test return mean/std, ...), RUN_DIR/curve.tsv with the
# running mean of the last 5 tests, the statistic of the authors' curve, and RUN_DIR/curve.png:
# that running mean beside the authors' logged run (bench/results/authors_rdhnet_cn3_curve.tsv)
# and, if given, an earlier curve.tsv of ours.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
TRAIN="${RDH_BUILD_DIR:-$ROOT/build}/nodes/rdh_train"
earlier=""
case "${1:-}" in
  --plot)
    dir="${2:?--plot needs RUN_DIR}"
    earlier="${3:-}"
    [[ -f "$dir/log.csv" ]] || { echo "learning_curve.sh: no $dir/log.csv" >&2; exit 2; }
    [[ -z "$earlier" || -f "$earlier" ]] || { echo "learning_curve.sh: no $earlier" >&2; exit 2; }
    ;;
  --resume)
    dir="${2:?--resume needs RUN_DIR}"
    "$ROOT/launch_scripts/setup.sh"
    "$TRAIN" --resume "$dir"
    ;;
  *)
    steps="${1:-300000}"
    dir="${2:-runs/curve-cn3-rdhnet}"
    shift $(( $# > 2 ? 2 : $# ))
    "$ROOT/launch_scripts/setup.sh"
    "$TRAIN" --config config/cn3.yaml --out "$dir" --set learner.t_max="$steps" "$@"
    ;;
esac
# A resumed run repeats the tests logged after its last checkpoint: the last row of each env_steps
# is the one the run continued from.
awk -F, 'NR > 1 { if (!($1 in row)) order[++m] = $1; row[$1] = $0 }
         END { for (j = 1; j <= m; j++) {
                 split(row[order[j]], f, ","); v[j] = f[3]; s = 0; k = 0;
                 for (i = j; i > j - 5 && i > 0; i--) { s += v[i]; k++ }
                 printf "%d\t%.3f\t%.3f\t%.1f\n", f[1], s / k, f[3], f[11] } }' \
  "$dir/log.csv" > "$dir/curve.tsv"
echo "curve: $dir/curve.tsv (env_steps, running mean of 5 tests, test mean, wall seconds)"
command -v gnuplot > /dev/null || { echo "learning_curve.sh: no gnuplot, no curve.png" >&2; exit 0; }
authors="$ROOT/bench/results/authors_rdhnet_cn3_curve.tsv"
{
  echo "set terminal pngcairo size 900,560 enhanced font 'sans,10'"
  echo "set output '$dir/curve.png'"
  echo "set key bottom right"
  echo "set grid"
  echo "set xlabel 'env steps'"
  echo "set ylabel 'test return, running mean of the last 5 tests'"
  echo "set title 'RDHNet on cn3, seed 0: ours and the authors'' logged run'"
  echo "set yrange [-100:-30]"
  echo "set xrange [0:$(tail -n 1 "$dir/curve.tsv" | cut -f1)]"
  plot="plot '$dir/curve.tsv' using 1:2 with lines lw 2 lc rgb '#1f77b4' title 'ours'"
  if [[ -n "$earlier" ]]; then
    plot+=", '$earlier' using 1:2 with lines lw 1.5 dt 2 lc rgb '#2ca02c' title 'ours, earlier'"
  fi
  plot+=", '$authors' using 1:2 with lines lw 2 lc rgb '#d62728' title 'the authors (RTX 3090)'"
  echo "$plot"
} | gnuplot
echo "plot: $dir/curve.png"
