#!/usr/bin/env bash
# rdh_topic with the project's DDS configuration: list | info | echo | hz | bw | delay | type |
# find | pub | node | interface, like `ros2 topic`, `ros2 node` and `ros2 interface`.
#   ./launch_scripts/topic.sh list -v
#   ./launch_scripts/topic.sh hz rt/world/state
#   ./launch_scripts/topic.sh echo rt/agent_0/observation -n 1
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/dds_env.sh" "$@"; set -- "${ARGS[@]}"
exec "$BIN/rdh_topic" "$@"
