#!/usr/bin/env bash
# The main job: set-up and build, then distributed training over DDS on this machine: the
# simulator, one policy process per agent and the central learner, with the learner's progress
# display. With no arguments it trains RDHNet on cooperative navigation with 3 agents.
#   ./launch_scripts/train.sh [--config config/<preset>.yaml] [--seed N] [--out DIR]
#                             [--set key=value ...] [--resume RUN_DIR] [--agents-per-process K]
#                             [--secure KEYSTORE] [--restart-limit N] [--restart-window S]
#                             [--start-secs S] [--no-respawn] [--join]
# --agents-per-process K composes K agents in each agent process (each still its own DDS
# participant and topics; fewer processes and wake-ups on a small machine; docs/runtime.md);
# auto: one agent process per core. A process that dies is restarted after a back-off (the
# learner with --resume from its checkpoint), always once it had run --start-secs (10); only a
# crash loop (--restart-limit 5 failed starts in a row, or 5 failures in --restart-window 60 s)
# or --no-respawn stops the run. Ctrl-C stops every process within a few seconds and leaves a
# checkpoint to --resume from. --secure KEYSTORE: DDS Security (docs/security.md). It refuses
# (exit 2) to start where a live simulator or learner already is in the namespace, naming that
# run's folder; --join starts beside it anyway.
# RDH_SKIP_SETUP=1 skips the set-up and build step. For the fastest single-machine training without DDS: ./launch_scripts/train_local.sh.
set -uo pipefail
supervises=1  # dds_env.sh takes the restart options (--restart-limit, ..., --no-respawn)
source "$(dirname "${BASH_SOURCE[0]}")/dds_env.sh" "$@"; set -- "${ARGS[@]}"

config="" out="" resume="" per_process=1
common=()   # options every process takes (--seed, --set)
while (($#)); do
  case "$1" in
    --config) config="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --resume) resume="$2"; shift 2 ;;
    --seed|--set) common+=("$1" "$2"); shift 2 ;;
    --agents-per-process) check_per_process train.sh "${2:-}"; per_process="$2"; shift 2 ;;
    -h|--help) sed -n '2,18p' "$0"; exit 0 ;;
    *) echo "train.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
# After the arguments, so that --help and a mistake answer at once, before any build.
[[ "${RDH_SKIP_SETUP:-0}" == 1 ]] || "$ROOT/launch_scripts/setup.sh" || exit 1
cd "$ROOT"
if [[ -n "$resume" ]]; then
  [[ -z "$config$out" ]] || { echo "train.sh: --resume takes the run's own config: drop --config and --out" >&2; exit 2; }
  out="$resume"
  config="$resume/config.yaml"
  learner_args=(--resume "$resume")
  for ((i = 0; i < ${#common[@]}; i += 2)); do
    [[ "${common[i]}" == --seed ]] && { echo "train.sh: --resume keeps the run's seed: drop --seed" >&2; exit 2; }
    learner_args+=("${common[i]}" "${common[i+1]}")
  done
else
  config="${config:-config/cn3.yaml}"
  out="${out:-runs/$(basename "$config" .yaml)-$(date +%Y%m%d-%H%M%S)}"
  # As the learner refuses it, but before any process starts.
  [[ ! -e "$out/log.csv" ]] || { echo "train.sh: --out $out: already holds a run (log.csv); use --resume $out to continue it or another --out" >&2; exit 2; }
  learner_args=(--config "$config" --out "$out" "${common[@]}")
fi
resume_args=(--resume "$out")  # a restarted learner continues from its checkpoint
for ((i = 0; i < ${#common[@]}; i += 2)); do
  [[ "${common[i]}" == --set ]] && resume_args+=(--set "${common[i+1]}")
done
# A bad config fails here, before any process starts.
agents="$("$BIN/sim_node" --config "$config" "${common[@]}" --num-agents)" || exit 2
# Every process says which run it serves (its status' run), and none starts beside a live run.
RDH_RUN="$(realpath -m "$out")"
export RDH_RUN
"$BIN/sim_node" --config "$config" "${common[@]}" --check-namespace sim,learner || exit 2
per_process="$(per_process_for train.sh "$per_process" "$agents")"
mapfile -t groups < <(agent_groups "$agents" "$per_process")
roles=(learner "${groups[@]}" sim)
check_enclaves "${roles[@]}"
mkdir -p "$out/logs"
logs="$out/logs"
echo "train.sh: $agents agents, simulator and learner over DDS (domain ${ROS_DOMAIN_ID:-0}); run folder $out"

declare -A pid
start() {  # start ROLE: launches one process in the background
  local role="$1"
  case "$role" in
    learner)
      if [[ -n "${restarts[learner]:-}" && -f "$out/checkpoint.pt" ]]; then
        "$BIN/learner_node" "${resume_args[@]}" 2>>"$logs/learner.log" &
      else
        "$BIN/learner_node" "${learner_args[@]}" 2>>"$logs/learner.log" &
      fi ;;
    sim) "$BIN/sim_node" --config "$config" "${common[@]}" >>"$logs/sim.log" 2>&1 & ;;
    agent_*|agents_*) "$BIN/agent_node" --config "$config" "${common[@]}" --agent "$(agent_list "$role")" \
               >>"$logs/$role.log" 2>&1 & ;;
  esac
  pid[$role]=$!
  started "$role"
}

for r in "${roles[@]}"; do start "$r"; done

stop_all() {
  stopping=1
  for r in "${roles[@]}"; do kill -INT "${pid[$r]}" 2>/dev/null; done
  local deadline=$((SECONDS + 15))
  for r in "${roles[@]}"; do
    while kill -0 "${pid[$r]}" 2>/dev/null && ((SECONDS < deadline)); do sleep 0.1; done
    if kill -0 "${pid[$r]}" 2>/dev/null; then
      echo "train.sh: $r did not stop in time; killing it" >&2
      kill -KILL "${pid[$r]}" 2>/dev/null
      clean=0
    fi
    wait "${pid[$r]}" 2>/dev/null
  done
}
clean=1
trap 'echo; echo "train.sh: stopping (signal)"; stop_all; echo "train.sh: stopped; resume with: ./launch_scripts/train.sh --resume $out"; exit $((clean ? 0 : 1))' INT TERM

# Supervise (dds_env.sh): the learner finishing ends the run, the simulator finishing stays
# down; a process that dies is restarted after a back-off (at least 2 s, so the others notice
# the loss first), until a crash loop stops the run.
clean_exit() {
  if [[ "$1" == learner ]]; then
    stop_all
    echo "train.sh: finished; run folder $out (process logs in $logs)"
    exit 0
  fi
  return 0  # the simulator is done
}
give_up() { stop_all; exit 1; }
log_of() { echo "$logs/$1.log"; }
supervise log_of
