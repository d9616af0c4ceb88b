# Sourced by the ROS 2 tests (tests/ros2/*.sh BUILD_DIR SOURCE_DIR): end_to_end/lib.sh's private
# network namespace, domain, topic namespace and cleanup, then the ROS 2 installation that
# $RDH_ROS2_SETUP names (tests/ros2/build_ros2.sh writes PREFIX/rdh_setup.bash; a distribution's
# /opt/ros/jazzy/setup.bash with rdhnet_msgs built over it works too) with rmw_cyclonedds_cpp on
# the project's Cyclone DDS config. Without RDH_ROS2_SETUP a test exits 77: ctest lists it as not
# run (SKIP_RETURN_CODE), and nothing of it is counted as passed.
if [[ -z "${RDH_ROS2_SETUP:-}" ]]; then
  echo "not run: set RDH_ROS2_SETUP to a ROS 2 setup.bash (tests/ros2/build_ros2.sh makes one)"
  exit 77
fi
if [[ ! -f "$RDH_ROS2_SETUP" ]]; then
  echo "FAIL: RDH_ROS2_SETUP=$RDH_ROS2_SETUP: no such file"
  exit 1
fi
source "$(dirname "${BASH_SOURCE[0]}")/../end_to_end/lib.sh"
set +u
source "$RDH_ROS2_SETUP"
set -u
export RMW_IMPLEMENTATION=rmw_cyclonedds_cpp ROS_HOME="$WORK/ros_home" ROS_LOG_DIR="$WORK/ros_log"
export PYTHONDONTWRITEBYTECODE=1 PYTHONUNBUFFERED=1
command -v ros2 >/dev/null || fail "RDH_ROS2_SETUP=$RDH_ROS2_SETUP puts no ros2 on PATH"
ros2 interface show rdhnet_msgs/msg/Action >/dev/null 2>&1 ||
  fail "rdhnet_msgs is not built in the ROS 2 setup $RDH_ROS2_SETUP (tests/ros2/build_ros2.sh)"
# The ros2 commands run with --no-daemon where they take it; a daemon that another one starts
# (topic hz, bag) is stopped with the test's processes.
# start_without_agent0 RUN_OPTIONS...: a run's learner (its folder $WORK/run), agents 1 and 2 and
# simulator, their logs in $L ($WORK/run/logs); agent 0 is the test's ROS 2 node. Sets LEARNER.
L="$WORK/run/logs"
start_without_agent0() {
  mkdir -p "$L"
  "$NODES/learner_node" "$@" --out "$WORK/run" 2> "$L/learner.log" &
  LEARNER=$!
  for i in 1 2; do "$NODES/agent_node" "$@" --agent "$i" > "$L/agent_$i.log" 2>&1 & done
  "$NODES/sim_node" "$@" > "$L/sim.log" 2>&1 &
}
ros2_cleanup() { ros2 daemon stop > /dev/null 2>&1; cleanup; }
trap ros2_cleanup EXIT
