# Sourced by the DDS scripts as `source dds_env.sh "$@"; set -- "${ARGS[@]}"`: where the binaries
# are, the project's Cyclone DDS configuration (loopback) unless CYCLONEDDS_URI is already set
# (several hosts: see config/cyclonedds_hosts.xml), and the option every DDS script takes:
#   --secure KEYSTORE   DDS Security with a keystore from launch_scripts/keystore.sh (README
#                       "Security"), set the way ROS 2 sets it (ROS_SECURITY_ENABLE=true,
#                       ROS_SECURITY_KEYSTORE, ROS_SECURITY_STRATEGY=Enforce); every process then
#                       authenticates as its own enclave, /rdh/<role>.
# ARGS holds the script's arguments without --secure. The domain is $ROS_DOMAIN_ID (default 0),
# as in ROS 2.
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BIN="${RDH_BUILD_DIR:-$ROOT/build}/nodes"
export CYCLONEDDS_URI="${CYCLONEDDS_URI:-file://$ROOT/config/cyclonedds.xml}"
ARGS=()
while (($#)); do
  if [[ "$1" == --secure ]]; then
    [[ $# -ge 2 && -n "$2" ]] || { echo "$(basename "$0"): --secure needs a KEYSTORE" >&2; exit 2; }
    [[ -d "$2/enclaves" ]] || { echo "$(basename "$0"): --secure $2: not a keystore (no $2/enclaves; create one with launch_scripts/keystore.sh)" >&2; exit 2; }
    ROS_SECURITY_KEYSTORE="$(cd "$2" && pwd)"
    export ROS_SECURITY_KEYSTORE ROS_SECURITY_ENABLE=true ROS_SECURITY_STRATEGY=Enforce
    shift 2
  else
    ARGS+=("$1")
    shift
  fi
done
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
