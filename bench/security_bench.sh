#!/usr/bin/env bash
# The cost of DDS Security, side by side in one run: the closed loop over DDS (the simulator and
# one process per agent, greedy RDHNet, no learner) on cn3 and cn7, and a short train.sh run on
# cn3, each with security off, signed and encrypted (keystores made here by keystore.sh). The
# modes take turns, ROUNDS times (default 3), and the medians are printed with their ratio to off.
#   bench/security_bench.sh [EPISODES=20] [ROUNDS=3] [TRAIN_STEPS=3000]
set -uo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/launch_scripts/dds_env.sh" "$@"; set -- "${ARGS[@]}"
episodes="${1:-20}" rounds="${2:-3}" train_steps="${3:-3000}"
export ROS_DOMAIN_ID="${ROS_DOMAIN_ID:-78}"
work="$(mktemp -d)"
ns="secbench_$$"
trap 'pkill -INT -f "runtime.namespace=$ns" 2>/dev/null; rm -rf "$work"' EXIT
"$ROOT/launch_scripts/setup.sh" || exit 1
echo "machine: $(nproc) vCPU, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
for p in sign encrypt; do
  "$ROOT/launch_scripts/keystore.sh" "$work/ks_$p" --agents 7 --protection "$p" > /dev/null || exit 1
done
modes=(off sign encrypt)
# in_mode MODE COMMAND...: the command with that mode's security settings.
in_mode() {
  local m="$1"; shift
  if [[ "$m" == off ]]; then
    (unset ROS_SECURITY_ENABLE ROS_SECURITY_KEYSTORE; "$@")
  else
    (export ROS_SECURITY_ENABLE=true ROS_SECURITY_KEYSTORE="$work/ks_$m"; "$@")
  fi
}
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%.2f", a / b}'; }
# summary WHAT FILE: per mode, the median of the figures in $work/FILE_<mode> (one per round),
# the rounds, and the ratio to off.
summary() {
  local base med m
  base=$(median < "$work/$2_off")
  for m in "${modes[@]}"; do
    med=$(median < "$work/$2_$m")
    printf '%s, %s: median %s over %d rounds (%s), %sx off\n' "$1" "$m" "$med" "$rounds" \
      "$(paste -sd' ' "$work/$2_$m")" "$(ratio "$med" "$base")"
  done
}

# One closed-loop evaluation over DDS: prints env steps/s.
closed_loop() {  # closed_loop CONFIG MODEL
  local cfg="$1" model="$2" n pids=() i
  n=$("$BIN/sim_node" --config "$cfg" --num-agents)
  for ((i = 0; i < n; i++)); do
    "$BIN/agent_node" --config "$cfg" --set "runtime.namespace=$ns" --agent "$i" --model "$model" 2>/dev/null &
    pids+=($!)
  done
  "$BIN/sim_node" --config "$cfg" --set "runtime.namespace=$ns" --evaluate "$episodes" 2>/dev/null |
    sed -n 's/.*steps: \([0-9.]*\) env steps\/s.*/\1/p'
  kill -INT "${pids[@]}" 2>/dev/null
  wait "${pids[@]}" 2>/dev/null
}
for task in cn3 cn7; do
  "$BIN/rdh_train" --config "$ROOT/config/$task.yaml" --set learner.t_max=25 --set learner.eval_episodes=0 \
    --out "$work/$task" > /dev/null || exit 1
  for ((r = 0; r < rounds; r++)); do
    for m in "${modes[@]}"; do
      in_mode "$m" closed_loop "$work/$task/config.yaml" "$work/$task/model.rdhw" >> "$work/loop_${task}_$m"
    done
  done
  summary "$task closed loop [env steps/s]" "loop_$task"
done

# Training over DDS: the whole train.sh run (learner, simulator, 3 agents) on cn3.
for ((r = 0; r < rounds; r++)); do
  for m in "${modes[@]}"; do
    secure=()
    [[ "$m" == off ]] || secure=(--secure "$work/ks_$m")
    start=$(date +%s%N)
    (unset ROS_SECURITY_ENABLE; RDH_SKIP_SETUP=1 "$ROOT/launch_scripts/train.sh" "${secure[@]}" \
      --set "runtime.namespace=$ns" --set learner.t_max="$train_steps" --set learner.eval_interval="$train_steps" \
      --out "$work/train_${m}_$r" > "$work/train_${m}_$r.out" 2>&1) || { cat "$work/train_${m}_$r.out"; exit 1; }
    awk -v a="$(date +%s%N)" -v b="$start" 'BEGIN {printf "%.1f\n", (a - b) / 1e9}' >> "$work/train_$m"
    sed -n 's/.*| \([0-9.]*\) steps\/s |.*/\1/p' "$work/train_${m}_$r.out" | tail -1 >> "$work/train_rate_$m"
  done
done
summary "cn3 train.sh $train_steps steps [env steps/s]" train_rate
summary "cn3 train.sh $train_steps steps, whole run [s]" train
