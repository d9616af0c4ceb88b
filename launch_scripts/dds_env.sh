# Sourced by the DDS scripts as `source dds_env.sh "$@"; set -- "${ARGS[@]}"`: where the binaries
# are, the project's Cyclone DDS configuration (loopback) unless CYCLONEDDS_URI is already set
# (several hosts: see config/cyclonedds_hosts.xml), and the option every DDS script takes:
#   --secure KEYSTORE   DDS Security with a keystore from launch_scripts/keystore.sh
#                       (docs/security.md), set the way ROS 2 sets it (ROS_SECURITY_ENABLE=true,
#                       ROS_SECURITY_KEYSTORE, ROS_SECURITY_STRATEGY=Enforce); every process then
#                       authenticates as its own enclave, /rdh/<role>.
#   --join              start beside a live run in the same namespace (RDH_JOIN=1). Without it
#                       every node refuses (exit 2, naming the live run's folder) where a live
#                       process in its own role, or a live simulator or learner of another run,
#                       already is (docs/runtime.md, "One run per namespace").
# and the restart policy of the scripts that supervise processes (train.sh, evaluate.sh: they set
# supervises=1 before sourcing this; the others leave these options to refuse as unknown): a
# process that exits with an error is restarted after a back-off, always, once it had run a
# while; only a crash loop stops the run (supervisord restarts a process that ran past
# `startsecs` without limit; systemd stops at `StartLimitBurst` starts within
# `StartLimitIntervalSec`):
#   --restart-limit N   stop when a process fails N times in a row within --start-secs of its
#                       start, or N times within --restart-window (default 5)
#   --restart-window S  [s] the window of that count (default 60)
#   --start-secs S      [s] a process that dies sooner failed to start (default 10)
#   --no-respawn        never restart: the first failure stops the run
# An input error (exit 2) is never retried. The back-off is 2 s after a process that had run a
# while, doubling with each failed start up to 30 s.
# ARGS holds the script's arguments without these. The domain is $ROS_DOMAIN_ID (default 0), as
# in ROS 2.
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BIN="${RDH_BUILD_DIR:-$ROOT/build}/nodes"
export CYCLONEDDS_URI="${CYCLONEDDS_URI:-file://$ROOT/config/cyclonedds.xml}"
ARGS=()
restart_limit=5 restart_window=60 start_secs=10 respawn=1
value_of=""  # the option whose value comes next; the loop reads "$@" without shifting it:
             # sourced with no arguments, the caller's own are left as they are
for arg in "$@"; do
  case "$value_of" in
    --secure)
      [[ -d "$arg/enclaves" ]] || { echo "$(basename "$0"): --secure $arg: not a keystore (no $arg/enclaves; create one with launch_scripts/keystore.sh)" >&2; exit 2; }
      ROS_SECURITY_KEYSTORE="$(cd "$arg" && pwd)"
      export ROS_SECURITY_KEYSTORE ROS_SECURITY_ENABLE=true ROS_SECURITY_STRATEGY=Enforce ;;
    --restart-limit|--restart-window|--start-secs)
      [[ "$arg" =~ ^[0-9]+$ ]] && ((arg >= 1)) || { echo "$(basename "$0"): $value_of must be an integer >= 1, got '$arg'" >&2; exit 2; }
      case "$value_of" in
        --restart-limit) restart_limit="$arg" ;;
        --restart-window) restart_window="$arg" ;;
        --start-secs) start_secs="$arg" ;;
      esac ;;
    *)
      case "$arg" in
        --secure) value_of="$arg"; continue ;;
        --join) export RDH_JOIN=1 ;;
        --restart-limit|--restart-window|--start-secs)
          if [[ -n "${supervises:-}" ]]; then value_of="$arg"; continue; fi
          ARGS+=("$arg") ;;
        --no-respawn) if [[ -n "${supervises:-}" ]]; then respawn=0; else ARGS+=("$arg"); fi ;;
        *) ARGS+=("$arg") ;;
      esac ;;
  esac
  value_of=""
done
[[ -z "$value_of" ]] || { echo "$(basename "$0"): $value_of needs a value" >&2; exit 2; }
unset value_of arg

# The supervisor's bookkeeping, per role: when it last started, its recent failures, the failed
# starts in a row.
declare -A started_ms fail_ms quick_fails
now_ms() { local t="${EPOCHREALTIME/./}"; echo $((t / 1000)); }
# started ROLE: a process of ROLE was just started.
started() { started_ms[$1]=$(now_ms); }
# restart_after ROLE STATUS LOG: after a process of ROLE exited with STATUS, sets restart_delay to
# the seconds to wait before starting it again, or says why the run stops (naming LOG) and
# returns 1.
restart_after() {
  local role="$1" rc="$2" log="$3" now ran recent=() t script
  script="$(basename "$0")"
  now=$(now_ms)
  ran=$(( (now - ${started_ms[$role]:-now}) / 1000 ))
  if [[ $rc == 2 ]]; then
    echo "$script: $role refused its input (exit 2; log: $log); stopping the run" >&2; return 1
  fi
  if ((respawn == 0)); then
    echo "$script: not restarting $role (--no-respawn; log: $log); stopping the run" >&2; return 1
  fi
  if ((ran < start_secs)); then quick_fails[$role]=$(( ${quick_fails[$role]:-0} + 1 )); else quick_fails[$role]=0; fi
  for t in ${fail_ms[$role]:-} "$now"; do ((now - t < restart_window * 1000)) && recent+=("$t"); done
  fail_ms[$role]="${recent[*]}"
  if ((quick_fails[$role] >= restart_limit)); then
    echo "$script: $role died within ${start_secs} s of starting ${quick_fails[$role]} times in a row (a crash loop; log: $log); stopping the run" >&2
    return 1
  fi
  if ((${#recent[@]} >= restart_limit)); then
    echo "$script: $role failed ${#recent[@]} times within ${restart_window} s (a crash loop; log: $log); stopping the run" >&2
    return 1
  fi
  restart_delay=2
  for ((t = 1; t < ${quick_fails[$role]}; t++)); do ((restart_delay = restart_delay * 2 > 30 ? 30 : restart_delay * 2)); done
  return 0
}
# supervise LOG_OF: the loop train.sh and evaluate.sh share, until the run ends. Every 0.2 s, a
# role of roles[] that exited is either the run's end or restarted after the back-off of the
# policy above (restarts[ROLE] counts them). The caller defines:
#   start ROLE          starts a process of ROLE in the background (pid[ROLE])
#   clean_exit ROLE     ROLE exited 0: exits the script if that ends the run; returns 0 if ROLE
#                       is done and stays down, 1 if it is restarted as a failure would be
#   give_up RC          stops every process and exits (the run cannot go on; RC: the status)
#   LOG_OF ROLE         prints ROLE's log file
# and may set stopping=1 (a stop under way: nothing more is restarted).
declare -A restarts
stopping=0
supervise() {
  local log_of="$1" r rc
  local -A due ended  # role -> time (ms) of its restart; roles done
  while :; do
    sleep 0.2 & wait $!
    for r in "${roles[@]}"; do
      [[ -n "${ended[$r]:-}" ]] && continue
      if [[ -n "${due[$r]:-}" ]]; then
        if (( $(now_ms) >= due[$r] )) && ((stopping == 0)); then
          unset "due[$r]"
          echo "$(basename "$0"): restarting $r (restart ${restarts[$r]})" >&2
          start "$r"
        fi
        continue
      fi
      kill -0 "${pid[$r]}" 2>/dev/null && continue
      wait "${pid[$r]}"; rc=$?
      if [[ $rc == 0 ]] && clean_exit "$r"; then ended[$r]=1; continue; fi
      ((stopping)) && continue
      echo "$(basename "$0"): $r exited with status $rc (log: $("$log_of" "$r"))" >&2
      restart_after "$r" "$rc" "$("$log_of" "$r")" || give_up "$rc"
      restarts[$r]=$(( ${restarts[$r]:-0} + 1 ))
      due[$r]=$(( $(now_ms) + restart_delay * 1000 ))
    done
  done
}
# agent_groups N PER: the agent process roles for N agents, PER to a process: agents_<first>-<last>
# for several (agent_node composes those agents in one process), agent_<i> for one. A role is
# also the process's enclave, /rdh/ROLE (see keystore.sh --agents-per-process).
agent_groups() {
  local n="$1" per="$2" i last
  for ((i = 0; i < n; i += per)); do
    last=$((i + per - 1 < n - 1 ? i + per - 1 : n - 1))
    if ((last == i)); then echo "agent_$i"; else echo "agents_$i-$last"; fi
  done
}
# agent_list ROLE: the --agent value of an agent role from agent_groups (3, or 0,1,2 for agents_0-2).
agent_list() {
  local r="$1"
  if [[ "$r" == agent_* ]]; then echo "${r#agent_}"; else r="${r#agents_}"; seq -s, "${r%-*}" "${r#*-}"; fi
}
# check_per_process SCRIPT VALUE: --agents-per-process takes an integer >= 1 or auto.
check_per_process() {
  [[ "$2" == auto ]] || { [[ "$2" =~ ^[0-9]+$ ]] && (($2 >= 1)); } ||
    { echo "$1: --agents-per-process must be an integer >= 1 or auto, got '$2'" >&2; exit 2; }
}
# per_process_for SCRIPT VALUE N: the agents per process for N agents; auto spreads them over one
# process per core (the layout bench/dds_bench.sh measures fastest on a small machine) and says so.
per_process_for() {
  [[ "$2" == auto ]] || { echo "$2"; return; }
  local cores per
  cores="$(nproc)"
  per=$((($3 + cores - 1) / cores))
  echo "$1: --agents-per-process auto: $per per process ($3 agents, $cores cores)" >&2
  echo "$per"
}
# check_enclaves ROLE...: with security on, checks each role's enclave (/rdh/ROLE) before any
# process starts; a bad or missing file stops the script with a message naming it.
check_enclaves() {
  [[ "${ROS_SECURITY_ENABLE:-}" == true ]] || return 0
  unset ROS_SECURITY_ENCLAVE_OVERRIDE  # each process started here is its own role
  local names=() r
  for r in "$@"; do names+=("/rdh/$r"); done
  "$BIN/rdh_security" check "${names[@]}" > /dev/null || exit 2
  echo "$(basename "$0"): DDS Security on: ${#names[@]} enclaves of ${ROS_SECURITY_KEYSTORE:-?} checked"
}
