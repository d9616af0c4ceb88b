#!/usr/bin/env bash
# Closed-loop env steps per second over DDS (the simulator and the agents' processes, greedy
# RDHNet, no learner) next to the same policy and world in one process, for cn3 and cn7, in three
# layouts: one process per agent on the fused greedy path (the default) and through LibTorch
# (--libtorch-greedy), and the fused agents composed into one process per core (agent_node
# --agent 0,1,..., as train.sh --agents-per-process); and the DDS round trip floor from ddsperf;
# all in one run on this machine. Run it on an otherwise idle machine: the CPU cost per step is
# read from the machine's busy time.
#   bench/dds_bench.sh [EPISODES=400]  (25 steps each, >= 20 episodes: long enough that start-up
#                                      does not count)
set -uo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/launch_scripts/dds_env.sh" "$@"; set -- "${ARGS[@]}"
episodes="${1:-400}"
# The CPU figure subtracts a run of a tenth of the episodes from the whole: it needs >= 20.
[[ "$episodes" =~ ^[0-9]+$ ]] && ((episodes >= 20)) ||
  { echo "dds_bench.sh: EPISODES must be an integer >= 20, got '$episodes'" >&2; exit 2; }
export ROS_DOMAIN_ID="${ROS_DOMAIN_ID:-77}"
work="$(mktemp -d)"
trap 'pkill -INT -f "runtime.namespace=bench_$$" 2>/dev/null; rm -rf "$work"' EXIT
"$ROOT/launch_scripts/setup.sh" || exit 1
echo "machine: $(nproc) vCPU, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
# sim_run EPISODES: the machine's busy clock ticks (all CPUs) while the simulator runs, its steps,
# and its "env steps/s" line.
busy_ticks() { awk '/^cpu / { print $2 + $3 + $4 + $7 + $8 + $9 }' /proc/stat; }
sim_run() {
  local before line
  before=$(busy_ticks)
  line=$("$BIN/sim_node" --config "$cfg" "${ns[@]}" --evaluate "$1" 2>/dev/null | grep "env steps/s")
  echo "$(($(busy_ticks) - before)) ${line%% steps:*} $line"
}
for task in cn3 cn7; do
  ns=(--set "runtime.namespace=bench_$$")
  # A model file of the preset's network (its values do not change the cost of a step).
  "$BIN/rdh_train" --config "$ROOT/config/$task.yaml" --set learner.t_max=25 --set learner.eval_episodes=0 \
    --out "$work/$task" > /dev/null || exit 1
  cfg="$work/$task/config.yaml" model="$work/$task/model.rdhw"
  n=$("$BIN/sim_node" --config "$cfg" --num-agents)
  for path in fused libtorch composed; do
    flag=(); [[ $path == libtorch ]] && flag=(--libtorch-greedy)
    per=1; [[ $path == composed ]] && per=$(((n + $(nproc) - 1) / $(nproc)))
    [[ $path == composed ]] || inproc=$("$BIN/rdh_rollout" --config "$cfg" --model "$model" --episodes "$episodes" "${flag[@]}" | tail -1)
    pids=()
    rm -f "$work"/agent_"$task"_*.log
    for role in $(agent_groups "$n" "$per"); do
      "$BIN/agent_node" --config "$cfg" "${ns[@]}" --agent "$(agent_list "$role")" --model "$model" "${flag[@]}" \
        2> "$work/agent_${task}_$role.log" &
      pids+=($!)
    done
    # Two simulator runs against the same agents, a tenth and the whole of the episodes: the
    # difference of the machine's busy CPU time over the difference of their steps is what one
    # env step costs every process together (inference, DDS, wake-ups), start-up excluded.
    short=$(sim_run $((episodes / 10)))
    dds=$(sim_run "$episodes")
    kill -INT "${pids[@]}"; wait "${pids[@]}" 2>/dev/null
    act=$(sed -n 's/.*, \([0-9.]*\) ms per action/\1/p' "$work"/agent_"$task"_*.log | sort -n | tail -1)
    cpu=$(awk -v a="$short" -v b="$dds" -v hz="$(getconf CLK_TCK)" -v cores="$(nproc)" 'BEGIN {
      split(a, x, " "); split(b, y, " "); ms = 1000 * (y[1] - x[1]) / hz / (y[2] - x[2]);
      printf "%.3f ms of CPU per env step (all processes), a ceiling of %.0f env steps/s on %d cores", ms, 1000 * cores / ms, cores }')
    [[ $path == composed ]] || echo "$task $path in-process: $inproc"
    echo "$task $path over DDS ($n agents in ${#pids[@]} processes): ${dds#* * }; slowest agent's inference $act ms per action"
    echo "$task $path over DDS: $cpu"
  done
done
echo "ddsperf round trip, 1 KiB at 100 Hz, reliable (the floor of one lockstep step):"
ddsperf -D 6 pong > /dev/null 2>&1 &
pong=$!
ddsperf -D 5 ping 100Hz size 1k 2>/dev/null | grep -E "min|mean|50%|90%|99%" | tail -3
wait "$pong" 2>/dev/null
