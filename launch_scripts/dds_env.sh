# Sourced by the DDS scripts: where the binaries are, and the project's Cyclone DDS configuration
# (loopback) unless CYCLONEDDS_URI is already set (several hosts: see config/cyclonedds_hosts.xml).
# The domain is $ROS_DOMAIN_ID (default 0), as in ROS 2.
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BIN="${RDH_BUILD_DIR:-$ROOT/build}/nodes"
export CYCLONEDDS_URI="${CYCLONEDDS_URI:-file://$ROOT/config/cyclonedds.xml}"
