#!/usr/bin/env bash
# Loads a trained model and runs greedy episodes over DDS (the simulator and one agent process
# per agent, no learner), printing the mean return.
#   ./launch_scripts/evaluate.sh RUN_DIR [--episodes N] [--set key=value ...]
#                                [--agents-per-process K] [--secure KEYSTORE]
# --agents-per-process K composes K agents in each agent process (as in train.sh; auto: one
# process per core): the returns are the same as with one process per agent.
# --set changes the evaluation world, e.g. --set sim.frame=body (no compass); --secure runs with
# DDS Security (docs/security.md).
set -uo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/dds_env.sh" "$@"; set -- "${ARGS[@]}"
run="${1:-}"
[[ -n "$run" && "$run" != -* ]] || { echo "usage: evaluate.sh RUN_DIR [--episodes N] [--set key=value ...] [--agents-per-process K] [--secure KEYSTORE]" >&2; exit 2; }
shift
episodes=10 sets=() per_process=1
while (($#)); do
  case "$1" in
    --episodes) episodes="$2"; shift 2 ;;
    --set) sets+=(--set "$2"); shift 2 ;;
    --agents-per-process) check_per_process evaluate.sh "${2:-}"; per_process="$2"; shift 2 ;;
    *) echo "evaluate.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
for f in config.yaml model.rdhw; do
  [[ -f "$run/$f" ]] || { echo "evaluate.sh: $run/$f not found (a finished or stopped run folder has it)" >&2; exit 2; }
done
[[ "${RDH_SKIP_SETUP:-0}" == 1 ]] || "$ROOT/launch_scripts/setup.sh" || exit 1
config="$run/config.yaml"
mkdir -p "$run/logs"
agents="$("$BIN/sim_node" --config "$config" "${sets[@]}" --num-agents)" || exit 2
per_process="$(per_process_for evaluate.sh "$per_process" "$agents")"
check_enclaves sim $(agent_groups "$agents" "$per_process")
pids=()
cleanup() { for p in "${pids[@]}"; do kill -INT "$p" 2>/dev/null; done; wait "${pids[@]}" 2>/dev/null; }
trap 'cleanup; exit 130' INT TERM
for role in $(agent_groups "$agents" "$per_process"); do
  "$BIN/agent_node" --config "$config" "${sets[@]}" --agent "$(agent_list "$role")" --model "$run/model.rdhw" 2>>"$run/logs/evaluate_$role.log" &
  pids+=($!)
done
"$BIN/sim_node" --config "$config" "${sets[@]}" --evaluate "$episodes" 2>>"$run/logs/evaluate_sim.log"
rc=$?
cleanup
exit $rc
