#!/usr/bin/env bash
# What `rdh_topic bridge` costs a running system and how fresh what it forwards is:
# - the simulator's env steps/s over SECONDS with no bridge, with a bridge and one client
#   subscribed to every topic, and with a second client beside it that stopped reading (its
#   socket paused), the three cases taking turns ROUNDS times so a noisy machine slows them
#   alike; the bridge's CPU use in each case;
# - the latency of the world state through the bridge: arrival at the client minus the
#   bridge's receive stamp (tests/clients/bridge_check.mjs latency), beside the DDS hop from
#   the simulator to a reader (`rdh_topic delay`), for SECONDS each.
# Prints the medians. Start a run first (./launch_scripts/train.sh) in the same domain; NS is its
# runtime.namespace (empty for none). Needs the test clients (./launch_scripts/setup.sh).
#   bench/bridge_bench.sh [SECONDS=10] [ROUNDS=3] [NS]
set -uo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/launch_scripts/dds_env.sh"
seconds="${1:-10}" rounds="${2:-3}" ns="${3:-}"
prefix="${ns:+/$ns}"
check="${RDH_BUILD_DIR:-$ROOT/build}/clients/bridge_check.mjs"
[[ -f "$check" ]] || { echo "bridge_bench: $check missing (./launch_scripts/setup.sh)" >&2; exit 1; }
work="$(mktemp -d)"
pids=()
trap 'kill -INT "${pids[@]}" 2>/dev/null; rm -rf "$work"' EXIT
steps() { "$BIN/rdh_topic" echo "$prefix/sim/status" -n 1 --duration 5 | sed -n 's/^env_steps: //p'; }
cpu_ticks() { awk '{ print $14 + $15 }' "/proc/$1/stat"; }
# measure CASE [BRIDGE_PID]: env steps/s over the window, and the bridge's CPU share of one core.
measure() {
  local s0 s1 t0 t1 c0=0 c1=0
  s0=$(steps); t0=$(date +%s%N); [[ -n "${2:-}" ]] && c0=$(cpu_ticks "$2")
  sleep "$seconds"
  s1=$(steps); t1=$(date +%s%N); [[ -n "${2:-}" ]] && c1=$(cpu_ticks "$2")
  awk -v a="$s0" -v b="$s1" -v t="$((t1 - t0))" 'BEGIN { printf "%.1f\n", (b - a) / (t / 1e9) }' >> "$work/$1.rate"
  awk -v c="$((c1 - c0))" -v hz="$(getconf CLK_TCK)" -v t="$((t1 - t0))" \
    'BEGIN { printf "%.1f\n", 100 * c / hz / (t / 1e9) }' >> "$work/$1.cpu"
}
start_bridge() {
  "$BIN/rdh_topic" bridge --port 0 > "$work/bridge.out" 2>&1 &
  BRIDGE=$!
  pids+=("$BRIDGE")
  for _ in $(seq 100); do grep -q "serving" "$work/bridge.out" && break; sleep 0.1; done
  URL="ws://127.0.0.1:$(sed -n 's|.*on ws://127.0.0.1:\([0-9]*\)/.*|\1|p' "$work/bridge.out" | head -1)/"
  sleep 2  # discovery of every topic
}
for ((r = 0; r < rounds; r++)); do
  measure none
  start_bridge
  node "$check" "$URL" read $((seconds + 8)) > /dev/null 2>&1 &
  READER=$!
  sleep 4
  measure reader "$BRIDGE"
  node "$check" "$URL" stall $((seconds + 6)) > "$work/stall.out" 2>&1 &
  STALLED=$!
  sleep 3
  measure stalled "$BRIDGE"
  wait "$READER" "$STALLED"
  kill -INT "$BRIDGE"; wait "$BRIDGE"
  grep -o "[0-9]* dropped$" "$work/bridge.out" | sort -n | tail -1 >> "$work/dropped"
done
median() { sort -n "$1" | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
for c in none reader stalled; do
  printf "%-8s median %7.1f env steps/s (rounds: %s)" "$c" "$(median "$work/$c.rate")" "$(tr '\n' ' ' < "$work/$c.rate")"
  [[ "$c" != none ]] && printf ", bridge %5.1f%% of a core" "$(median "$work/$c.cpu")"
  echo
done
echo "stalled client: median $(median "$work/dropped") messages dropped by the bridge per round"
awk -v a="$(median "$work/none.rate")" -v b="$(median "$work/reader.rate")" -v c="$(median "$work/stalled.rate")" \
  'BEGIN { printf "ratios to no bridge: reader %.3f, reader + stalled %.3f; the stalled client: %.3f of the reader alone\n", b / a, c / a, c / b }'

start_bridge
node "$check" "$URL" latency "$seconds" "$prefix/world/state" | sed 's/^/through the bridge (arrival - bridge stamp): /'
kill -INT "$BRIDGE"; wait "$BRIDGE"
"$BIN/rdh_topic" delay "$prefix/world/state" --duration "$seconds" | tail -2 | sed 's/^/DDS hop (rdh_topic delay): /'
