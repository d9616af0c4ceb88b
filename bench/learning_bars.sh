#!/usr/bin/env bash
# The spread behind the CI learning tests' bars: the tests' own run (RDHNet on cn3, the preset's
# settings, a test every 1000 env steps) to STEPS env steps for seeds 0..RUNS-1, in process
# (rdh_train, as TrainerLearningTest) or over DDS (train.sh, as Dds.learning), one run at a time.
# Each run's untrained return (the test at 0), the mean of its last 3 tests at 6000, 8000 and
# 10000 env steps (what the tests check, at the budgets that fit CI), its final test and its
# seconds go to OUT.tsv; the summary gives their median, min and max beside random play.
#   bench/learning_bars.sh in_process|dds [RUNS=10] [OUT=bench/results/learning_bars/<mode>.tsv]
#                          [--set key=value ...]   (more settings for every run)
# Long (about 1-2 minutes a run on 2 vCPU): run it in the background.
set -uo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
mode="${1:-}" runs="${2:-10}"
[[ "$mode" == in_process || "$mode" == dds ]] ||
  { echo "usage: learning_bars.sh in_process|dds [RUNS=10] [OUT.tsv]" >&2; exit 2; }
[[ "$runs" =~ ^[0-9]+$ ]] && ((runs >= 1)) ||
  { echo "learning_bars.sh: RUNS must be an integer >= 1, got '$runs'" >&2; exit 2; }
out="${3:-bench/results/learning_bars/$mode.tsv}"
shift $(($# < 3 ? $# : 3))
extra=("$@")
[[ "${RDH_SKIP_SETUP:-0}" == 1 ]] || "$ROOT/launch_scripts/setup.sh" || exit 1
BIN="${RDH_BUILD_DIR:-$ROOT/build}/nodes"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# The CI tests' run: keep in step with tests/nodes/run/trainer_test.cc and tests/end_to_end/learning.sh.
run_args=(--config config/cn3.yaml --set learner.t_max=10000 --set learner.eval_interval=1000 "${extra[@]}")
mkdir -p "$(dirname "$out")"
{
  echo "# $mode: RDHNet cn3 to 10000 env steps, tests every 1000 (10 episodes) ${extra[*]}; $(nproc) vCPU $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs); $(date -u +%F)"
  echo -e "seed\tuntrained\tlast3_6k\tlast3_8k\tlast3_10k\tfinal\tseconds"
} > "$out"
for ((seed = 0; seed < runs; seed++)); do
  start=$SECONDS
  if [[ "$mode" == in_process ]]; then
    "$BIN/rdh_train" "${run_args[@]}" --seed "$seed" --out "$work/$seed" > "$work/$seed.out" 2>&1
  else
    RDH_SKIP_SETUP=1 ROS_DOMAIN_ID="${ROS_DOMAIN_ID:-$((100 + seed % 100))}" \
      "$ROOT/launch_scripts/train.sh" "${run_args[@]}" --seed "$seed" \
      --set "runtime.namespace=bars_$$" --out "$work/$seed" > "$work/$seed.out" 2>&1
  fi
  rc=$?
  if ((rc != 0)) || [[ ! -f "$work/$seed/log.csv" ]]; then
    echo "learning_bars.sh: seed $seed failed (exit $rc):" >&2; tail -5 "$work/$seed.out" >&2; exit 1
  fi
  # Rows 1..11 are the tests at 0, 1000, ..., 10000 env steps.
  tail -n +2 "$work/$seed/log.csv" | cut -d, -f3 | awk -v s="$seed" -v t=$((SECONDS - start)) '
    function last3(k) { return (v[k - 2] + v[k - 1] + v[k]) / 3 }
    { v[NR] = $1 } END { printf "%d\t%.2f\t%.2f\t%.2f\t%.2f\t%.2f\t%d\n", s, v[1], last3(7), last3(9), last3(11), v[NR], t }' >> "$out"
  tail -1 "$out"
done
# Median, min and max of each last-3 mean.
for col in 3 4 5; do
  grep -v '^#' "$out" | tail -n +2 | cut -f"$col" | sort -g | awk -v k=$((2 * col)) '
    { v[NR] = $1 } END { m = NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2
      printf "last-3 mean at %dk over %d seeds: median %.2f, min %.2f, max %.2f (random play: -82)\n", k, NR, m, v[1], v[NR] }'
done
