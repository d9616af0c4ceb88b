#!/usr/bin/env bash
# Draws runs trained to the paper's budget beside the shorter runs they continue: the running
# mean of the last 5 tests (the statistic of the authors' curves) of every seed of both, and the
# paper's value as a line.
#   bench/long_run_plot.sh LONG_DIR SHORT_DIR PAPER_VALUE OUT.png [TITLE]
# LONG_DIR and SHORT_DIR hold seed*/log.csv (e.g. bench/results/pp6_1m/pp6_rdhnet and
# bench/results/table1_100k/runs/pp6_rdhnet).
set -euo pipefail
(($# >= 4)) || { sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
long="$1" short="$2" paper="$3" out="$4" title="${5:-$(basename "$long")}"
for d in "$long" "$short"; do
  compgen -G "$d/seed*/log.csv" > /dev/null || { echo "long_run_plot.sh: no $d/seed*/log.csv" >&2; exit 2; }
done
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
running_mean() {  # log.csv -> "env_steps mean-of-the-last-5-tests" lines
  awk -F, 'NR > 1 { v[++n] = $3; k = n < 5 ? n : 5; t = 0
                    for (i = n - k + 1; i <= n; i++) t += v[i]; print $1, t / k }' "$1"
}
plots=()
for d in "$long" "$short"; do
  tag=$([[ "$d" == "$long" ]] && echo long || echo short)
  for f in "$d"/seed*/log.csv; do
    seed=$(basename "$(dirname "$f")")
    running_mean "$f" > "$work/$tag-$seed.dat"
    if [[ $tag == long ]]; then
      plots+=("'$work/$tag-$seed.dat' with lines lw 2 title '$seed, $(tail -1 "$f" | cut -d, -f1) env steps'")
    else
      plots+=("'$work/$tag-$seed.dat' with lines lw 2 dt 2 title '$seed, $(tail -1 "$f" | cut -d, -f1) env steps (Table 1 run)'")
    fi
  done
done
gnuplot <<GP
set terminal pngcairo size 900,520
set output '$out'
set title '$title: mean of the last 5 tests'
set xlabel 'env steps'
set ylabel 'test return'
set key right bottom box opaque font ',9'
set grid
plot $(IFS=,; echo "${plots[*]}"), $paper with lines lc rgb 'black' dt 3 title 'paper ($paper)'
GP
echo "long_run_plot.sh: wrote $out"
