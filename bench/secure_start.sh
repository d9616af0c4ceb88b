#!/usr/bin/env bash
# How often a secure run's first observation misses an agent, and whether the simulator's resend
# covers it: RUNS short secure closed-loop evaluations over DDS on cn3 (the simulator and one
# process per agent acting greedily on a 25-step model, no learner, 2 episodes each, a keystore
# made here by keystore.sh). Per run it counts the agents whose first observation the simulator
# had to send again (it says so once per agent) and the steps missed; prints the totals.
#   bench/secure_start.sh [RUNS=20]
set -uo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/launch_scripts/dds_env.sh" "$@"; set -- "${ARGS[@]}"
runs="${1:-20}"
export ROS_DOMAIN_ID="${ROS_DOMAIN_ID:-79}"
work="$(mktemp -d)"
ns="secstart_$$"
trap 'pkill -INT -f "runtime.namespace=$ns" 2>/dev/null; rm -rf "$work"' EXIT
"$ROOT/launch_scripts/setup.sh" || exit 1
echo "machine: $(nproc) vCPU, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
cfg="$ROOT/config/cn3.yaml"
"$ROOT/launch_scripts/keystore.sh" "$work/ks" --agents 3 > /dev/null || exit 1
"$BIN/rdh_train" --config "$cfg" --set learner.t_max=25 --set learner.eval_episodes=0 \
  --out "$work/model" > /dev/null || exit 1
export ROS_SECURITY_ENABLE=true ROS_SECURITY_KEYSTORE="$work/ks" ROS_SECURITY_STRATEGY=Enforce
resent=0 missed=0 affected=0
for ((r = 0; r < runs; r++)); do
  pids=()
  for i in 0 1 2; do
    "$BIN/agent_node" --config "$cfg" --set "runtime.namespace=$ns" --agent "$i" \
      --model "$work/model/model.rdhw" 2>/dev/null &
    pids+=($!)
  done
  "$BIN/sim_node" --config "$cfg" --set "runtime.namespace=$ns" --evaluate 2 > /dev/null 2> "$work/sim.log"
  kill -INT "${pids[@]}" 2>/dev/null
  wait "${pids[@]}" 2>/dev/null
  s=$(grep -c "sent it again" "$work/sim.log")
  m=$(sed -n 's/.*done at [0-9]* env steps; \([0-9]*\) missed actions.*/\1/p' "$work/sim.log")
  printf 'run %d: %d agents sent their first observation again, %s steps missed\n' "$r" "$s" "${m:-?}"
  resent=$((resent + s)) missed=$((missed + ${m:-0})) affected=$((affected + (s > 0)))
done
echo "secure_start: $runs runs; $affected with a first observation sent again ($resent agents in all); $missed steps missed"
