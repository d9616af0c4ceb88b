#!/usr/bin/env bash
# Starts one agent's policy process (agent_node) alone, for running the
# processes in separate terminals or on separate machines (same ROS_DOMAIN_ID, same --config).
#   ./launch_scripts/start_agent.sh --config config/cn3.yaml --agent 0 [--set key=value ...]
# --agent 0,1,2 composes those agents in this one process (with --secure, authenticated as the
# enclave /rdh/agents_0-2: launch_scripts/keystore.sh --agents-per-process).
# --help lists every option. Builds first if needed (RDH_SKIP_SETUP=1 skips that).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/dds_env.sh" "$@"; set -- "${ARGS[@]}"
[[ "${RDH_SKIP_SETUP:-0}" == 1 ]] || "$ROOT/launch_scripts/setup.sh"
exec "$BIN/agent_node" "$@"
