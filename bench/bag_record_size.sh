#!/usr/bin/env bash
# What `rdh_topic bag record -a` writes on a running system, per compression: the file's size
# and its rate on disk for SECONDS of recording, none, zstd and lz4 taking turns ROUNDS times
# (so a noisy machine slows them alike), and the same with -x policy_weights. Prints each
# case's median MiB/s and the median ratio of its size to the uncompressed recording of its round.
# Start a run first (./launch_scripts/train.sh) in the same domain.
#   bench/bag_record_size.sh [SECONDS=10] [ROUNDS=3]
set -uo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/launch_scripts/dds_env.sh"
seconds="${1:-10}" rounds="${2:-3}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cases=("none" "zstd" "lz4" "zstd -x policy_weights")
for ((r = 0; r < rounds; r++)); do
  for c in "${cases[@]}"; do
    set -- $c
    key="${c// /_}"
    "$BIN/rdh_topic" bag record -a --compression "$1" "${@:2}" --duration "$seconds" \
      -o "$work/$key.mcap" > "$work/$key.out" || exit 1
    size=$(stat -c %s "$work/$key.mcap")
    echo "$size" >> "$work/$key.sizes"
    [[ "$key" == none ]] && none=$size
    awk -v s="$size" -v n="$none" 'BEGIN { printf "%.4f\n", s / n }' >> "$work/$key.ratios"
    rm -f "$work/$key.mcap"
  done
done
median() { sort -n "$1" | awk '{v[NR]=$1} END {print v[int((NR+1)/2)]}'; }
for c in "${cases[@]}"; do
  key="${c// /_}"
  printf "%-24s median %6.2f MiB/s on disk, %.3f of the uncompressed size, over %d rounds of %s s\n" \
    "$c" "$(awk -v s="$(median "$work/$key.sizes")" -v t="$seconds" 'BEGIN { print s / t / 1048576 }')" \
    "$(median "$work/$key.ratios")" "$rounds" "$seconds"
done
