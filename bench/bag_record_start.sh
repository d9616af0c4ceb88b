#!/usr/bin/env bash
# How long `rdh_topic bag record` takes to start recording on a running system: the time from
# its launch to its "recording N topic(s)" line, with -a (every topic) and with three named
# topics, ROUNDS times each, for each rdh_topic binary given (default: this build's), the
# binaries taking turns so that a noisy machine slows them alike. Prints each case's median.
# Start a run first (./launch_scripts/train.sh) in the same domain.
#   bench/bag_record_start.sh [ROUNDS=7] [RDH_TOPIC ...]
set -uo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/launch_scripts/dds_env.sh"
rounds="${1:-7}"; shift || true
bins=("$@"); ((${#bins[@]})) || bins=("$BIN/rdh_topic")
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
named=(/world/state /agent_0/observation /agent_0/action)
# Seconds from launch to the "recording" line (the recording itself is cut at 0.5 s).
start_time() {
  local t0 t1
  t0=$(date +%s.%N)
  "$@" --duration 0.5 -o "$work/b.mcap" | while read -r line; do
    [[ "$line" == recording\ * ]] && { date +%s.%N > "$work/t1"; }
  done
  t1=$(cat "$work/t1" 2>/dev/null || echo nan); rm -f "$work/t1"
  awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f\n", b - a }'
}
for ((r = 0; r < rounds; r++)); do
  for b in "${bins[@]}"; do
    start_time "$b" bag record -a >> "$work/$(basename "$b")_$(echo "$b" | md5sum | cut -c1-6)_all"
    start_time "$b" bag record "${named[@]}" >> "$work/$(basename "$b")_$(echo "$b" | md5sum | cut -c1-6)_named"
  done
done
for b in "${bins[@]}"; do
  key="$(basename "$b")_$(echo "$b" | md5sum | cut -c1-6)"
  for c in all named; do
    printf "%-40s %-6s median %s s over %d\n" "$b" "$c" \
      "$(sort -n "$work/${key}_$c" | awk '{v[NR]=$1} END {print v[int((NR+1)/2)]}')" "$rounds"
  done
done
