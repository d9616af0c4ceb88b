#!/usr/bin/env bash
# What keeping every block in the heap (policy/allocator.h) is worth: RDHNet's COMIX gradient step
# on cooperative navigation with 3, 7, 10 and 20 agents (3 nearest references), in its steady state
# (train_bench BM_GradientStepSteady), each case in a fresh process, with every block from the
# heap and with RDH_BENCH_MMAP_LARGE=1 (blocks above 32 MiB in a mapping of their own, unmapped on
# free: glibc's default), the two taking turns ROUNDS times so that a noisy machine slows them
# alike. Prints each case's median step time, the process's minor page faults over its 5 steps
# (set-up included) divided by 5, and its peak resident memory.
#   bench/allocator_bench.sh [ROUNDS=3] [AGENTS="3 7 10 20"]
set -uo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BENCH="${RDH_BUILD_DIR:-$ROOT/build}/bench/train_bench"
rounds="${1:-3}" agents="${2:-3 7 10 20}"
[[ -x "$BENCH" ]] || { echo "allocator_bench.sh: no $BENCH (build first)" >&2; exit 2; }
[[ "$rounds" =~ ^[1-9][0-9]*$ ]] || { echo "allocator_bench.sh: ROUNDS must be a positive integer" >&2; exit 2; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
export OMP_NUM_THREADS=1
iterations=5  # the untimed first step and BM_GradientStepSteady's 4 timed ones
for ((r = 0; r < rounds; r++)); do
  for n in $agents; do
    for mode in heap mmap; do
      large=0; [[ "$mode" == mmap ]] && large=1
      RDH_BENCH_MMAP_LARGE=$large /usr/bin/time -f "%M %R" -o "$work/time" "$BENCH" \
        --benchmark_filter="BM_GradientStepSteady/agents:$n/" --benchmark_format=csv \
        > "$work/out" 2> "$work/err" || { cat "$work/err" >&2; exit 1; }
      ms="$(grep -E '^"?BM_GradientStepSteady' "$work/out" | cut -d, -f3)"
      read -r rss faults < "$work/time"
      echo "$n $mode $ms $((faults / iterations)) $((rss / 1024))" >> "$work/rows"
    done
  done
done
# The median of column $3 over the rows of agents $1 and mode $2.
median() {
  awk -v n="$1" -v m="$2" -v c="$3" '$1 == n && $2 == m { print $c }' "$work/rows" | sort -n |
    awk '{ a[NR] = $1 } END { print a[int((NR + 1) / 2)] }'
}
printf "%-7s %-5s %10s %16s %10s\n" agents mode step_ms faults_per_step peak_MiB
for n in $agents; do
  for mode in heap mmap; do
    printf "%-7s %-5s %10.0f %16s %10s\n" "$n" "$mode" "$(median "$n" "$mode" 3)" \
      "$(median "$n" "$mode" 4)" "$(median "$n" "$mode" 5)"
  done
done
