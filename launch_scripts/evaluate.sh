#!/usr/bin/env bash
# Loads a trained model and runs greedy episodes over DDS (the simulator and one agent process
# per agent, no learner), printing the mean return.
#   ./launch_scripts/evaluate.sh RUN_DIR [--episodes N] [--set key=value ...]
#                                [--agents-per-process K] [--secure KEYSTORE]
#                                [--restart-limit N] [--restart-window S] [--start-secs S]
#                                [--no-respawn] [--join]
# A process that dies is restarted as train.sh restarts one (a restarted simulator runs the
# episodes again); only a crash loop stops the evaluation.
# --agents-per-process K composes K agents in each agent process (as in train.sh; auto: one
# process per core): the returns are the same as with one process per agent.
# --set changes the evaluation world, e.g. --set sim.frame=body (no compass); --secure runs with
# DDS Security (docs/security.md). It refuses (exit 2) to start where a live simulator is in the
# namespace, naming its run's folder; --join starts beside it anyway.
set -uo pipefail
supervises=1  # dds_env.sh takes the restart options (--restart-limit, ..., --no-respawn)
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
agents="$("$BIN/sim_node" --config "$config" "${sets[@]}" --num-agents)" || exit 2
RDH_RUN="$(realpath -m "$run")"
export RDH_RUN
"$BIN/sim_node" --config "$config" "${sets[@]}" --check-namespace sim || exit 2
mkdir -p "$run/logs"
per_process="$(per_process_for evaluate.sh "$per_process" "$agents")"
check_enclaves sim $(agent_groups "$agents" "$per_process")
roles=($(agent_groups "$agents" "$per_process") sim)
declare -A pid
start() {  # start ROLE: launches one process in the background
  local role="$1"
  if [[ "$role" == sim ]]; then
    "$BIN/sim_node" --config "$config" "${sets[@]}" --evaluate "$episodes" 2>>"$run/logs/evaluate_sim.log" &
  else
    "$BIN/agent_node" --config "$config" "${sets[@]}" --agent "$(agent_list "$role")" --model "$run/model.rdhw" 2>>"$run/logs/evaluate_$role.log" &
  fi
  pid[$role]=$!
  started "$role"
}
cleanup() {
  local r
  for r in "${roles[@]}"; do kill -INT "${pid[$r]}" 2>/dev/null; done
  for r in "${roles[@]}"; do wait "${pid[$r]}" 2>/dev/null; done
}
trap 'cleanup; exit 130' INT TERM
for r in "${roles[@]}"; do start "$r"; done
# Supervise as train.sh does (dds_env.sh): the simulator finishing its episodes ends the
# evaluation (it prints the mean return); a process that dies is restarted (a restarted
# simulator runs the episodes again from the first).
clean_exit() {
  [[ "$1" == sim ]] && { cleanup; exit 0; }
  return 1  # an agent has no reason to end first: restarted
}
give_up() { cleanup; exit "$1"; }
log_of() { echo "$run/logs/evaluate_$1.log"; }
supervise log_of
