#!/usr/bin/env bash
# Starts the simulator (sim_node) alone, for running the
# processes in separate terminals or on separate machines (same ROS_DOMAIN_ID, same --config).
#   ./launch_scripts/start_sim.sh --config config/cn3.yaml [--set key=value ...]
# --help lists every option. Builds first if needed (RDH_SKIP_SETUP=1 skips that).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/dds_env.sh" "$@"; set -- "${ARGS[@]}"
[[ "${RDH_SKIP_SETUP:-0}" == 1 ]] || "$ROOT/launch_scripts/setup.sh"
exec "$BIN/sim_node" "$@"
