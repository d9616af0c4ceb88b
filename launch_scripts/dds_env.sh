# Sourced by the DDS scripts as `source dds_env.sh "$@"; set -- "${ARGS[@]}"`: where the binaries
# are, the project's Cyclone DDS configuration (loopback) unless CYCLONEDDS_URI is already set
# (several hosts: see config/cyclonedds_hosts.xml), and the option every DDS script takes:
#   --secure KEYSTORE   DDS Security with a keystore from launch_scripts/keystore.sh
#                       (docs/security.md), set the way ROS 2 sets it (ROS_SECURITY_ENABLE=true,
#                       ROS_SECURITY_KEYSTORE, ROS_SECURITY_STRATEGY=Enforce); every process then
#                       authenticates as its own enclave, /rdh/<role>.
# ARGS holds the script's arguments without --secure. The domain is $ROS_DOMAIN_ID (default 0),
# as in ROS 2.
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BIN="${RDH_BUILD_DIR:-$ROOT/build}/nodes"
export CYCLONEDDS_URI="${CYCLONEDDS_URI:-file://$ROOT/config/cyclonedds.xml}"
ARGS=()
secure_next=0  # the loop reads "$@" without shifting it: sourced with no arguments, the
               # caller's own are left as they are
for arg in "$@"; do
  if ((secure_next)); then
    secure_next=0
    [[ -d "$arg/enclaves" ]] || { echo "$(basename "$0"): --secure $arg: not a keystore (no $arg/enclaves; create one with launch_scripts/keystore.sh)" >&2; exit 2; }
    ROS_SECURITY_KEYSTORE="$(cd "$arg" && pwd)"
    export ROS_SECURITY_KEYSTORE ROS_SECURITY_ENABLE=true ROS_SECURITY_STRATEGY=Enforce
  elif [[ "$arg" == --secure ]]; then
    secure_next=1
  else
    ARGS+=("$arg")
  fi
done
((secure_next == 0)) || { echo "$(basename "$0"): --secure needs a KEYSTORE" >&2; exit 2; }
unset secure_next arg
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
