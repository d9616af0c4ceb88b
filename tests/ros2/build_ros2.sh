#!/usr/bin/env bash
# Builds the ROS 2 Jazzy core the ROS 2 tests run against (docs/ros2.md), from source, into PREFIX:
#   tests/ros2/build_ros2.sh SRC_DIR PREFIX
# SRC_DIR holds the repositories of tests/ros2/jazzy.repos at their pinned commits (the script runs
# `vcs import` into an empty SRC_DIR where vcstool and the network are there; otherwise check them
# out yourself at those paths). It installs the Debian packages the build needs, builds with colcon
# (Release, BUILD_TESTING=OFF, only what rclcpp, rclpy, ros2cli's topic/node/interface/run verbs,
# rmw_cyclonedds_cpp over Debian's Cyclone DDS, rosbag2 with MCAP storage, sros2 and
# visualization_msgs (the type of the bridge's scene) need), then
# builds idl/rdhnet_msgs with rosidl, and the tests' rclcpp node, in an overlay, PREFIX/rdh_overlay.
# Afterwards
#   RDH_ROS2_SETUP=PREFIX/rdh_setup.bash ./launch_scripts/test.sh -L ros2
# runs the ROS 2 tests. Nothing is downloaded at build time: the two sources rosbag2's vendor
# packages would download (mcap, readerwriterqueue) come from SRC_DIR/vendor. Incremental: a
# second run rebuilds only what changed. A user with ROS 2 Jazzy installed from their
# distribution's packages skips this script and points RDH_ROS2_SETUP at /opt/ros/jazzy/setup.bash
# (after building idl/rdhnet_msgs there). LTTng tracing is off (TRACETOOLS_DISABLED).
# Environment: RDH_JOBS (default 2) parallel packages and compile jobs; RDH_ROS2_BUILD_DIR (default
# PREFIX.build) for colcon's build and log folders.
set -euo pipefail
usage() { sed -n '2,19p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
(($# == 2)) || usage
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/../.." && pwd)"
REPOS="$HERE/jazzy.repos"
mkdir -p "$1" "$2"
SRC="$(cd "$1" && pwd)"
PREFIX="$(cd "$2" && pwd)"
BUILD="${RDH_ROS2_BUILD_DIR:-$PREFIX.build}"
JOBS="${RDH_JOBS:-2}"
# Debian's python3 and tools first: another python3 earlier on PATH lacks Debian's modules
# (catkin_pkg, empy, lark) that ament and rosidl import.
export PATH="/usr/bin:/bin:$PATH"

# Debian packages: colcon, the Python modules ament/rosidl/ros2cli/sros2 import, and the system
# libraries every *_vendor package of the set accepts instead of building its own copy.
PACKAGES=(
  build-essential cmake git
  colcon python3-colcon-core python3-colcon-cmake python3-colcon-ros python3-colcon-bash
  python3-colcon-library-path python3-colcon-package-selection python3-colcon-parallel-executor
  python3-colcon-python-setup-py python3-colcon-recursive-crawl python3-colcon-output
  python3-colcon-pkg-config python3-colcon-metadata python3-colcon-defaults
  python3-colcon-package-information
  python3-dev python3-setuptools python3-empy python3-lark python3-catkin-pkg python3-numpy
  python3-yaml python3-psutil python3-netifaces python3-packaging python3-argcomplete
  python3-cryptography python3-lxml
  pybind11-dev libspdlog-dev libyaml-dev libyaml-cpp-dev libtinyxml2-dev libzstd-dev liblz4-dev
  libsqlite3-dev libiceoryx-binding-c-dev cyclonedds-dev libssl-dev libconsole-bridge-dev
)
missing=()
for p in "${PACKAGES[@]}"; do
  [[ "$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)" == "install ok installed" ]] ||
    missing+=("$p")
done
if ((${#missing[@]})); then
  echo "build_ros2: installing ${missing[*]}"
  SUDO=""; [[ "$(id -u)" == 0 ]] || SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >/dev/null
fi

# The sources: every repository of jazzy.repos at its pinned commit.
mapfile -t pins < <(python3 - "$REPOS" <<'EOF'
import sys, yaml
for path, r in yaml.safe_load(open(sys.argv[1]))["repositories"].items():
    print(path, r["version"])
EOF
)
if [[ -z "$(ls -A "$SRC")" ]] && command -v vcs >/dev/null; then
  echo "build_ros2: vcs import into $SRC"
  vcs import --input "$REPOS" "$SRC"
fi
wrong=()
for pin in "${pins[@]}"; do
  read -r path commit <<<"$pin"
  have="$(git -C "$SRC/$path" rev-parse HEAD 2>/dev/null || echo missing)"
  [[ "$have" == "$commit" ]] || wrong+=("$path (want $commit, have $have)")
done
if ((${#wrong[@]})); then
  echo "build_ros2: $SRC does not hold tests/ros2/jazzy.repos at its pinned commits:" >&2
  printf '  %s\n' "${wrong[@]}" >&2
  exit 2
fi
touch "$SRC/vendor/COLCON_IGNORE"  # the vendor sources are not colcon packages

# Three vendor packages would download at build time; point them at SRC_DIR/vendor or at Debian
# instead (idempotent edits of the checkout's work tree; HEAD stays the pinned commit):
# - shared_queues_vendor fetches readerwriterqueue as a zip: a local directory URL instead.
# - mcap_vendor's FetchContent takes FETCHCONTENT_SOURCE_DIR_MCAP (below), no edit needed.
# - yaml_cpp_vendor asks for yaml-cpp 0.8 and otherwise clones it; Debian bookworm has 0.7.0,
#   whose API rosbag2 uses the same way: accept it, and give its target the name 0.8 exports
#   (yaml-cpp::yaml-cpp, which rosbag2 links) wherever yaml_cpp_vendor is found.
sqv="$SRC/ros2/rosbag2/shared_queues_vendor/CMakeLists.txt"
sed -i -E "s#^( *URL ).*readerwriterqueue.*#\\1$SRC/vendor/readerwriterqueue#; /^ *URL_MD5 /d" "$sqv"
ycv="$SRC/ros2/yaml_cpp_vendor"
sed -i -E 's#find_package\(yaml-cpp 0\.8\.0 #find_package(yaml-cpp 0.7.0 #' "$ycv/CMakeLists.txt"
grep -q "ALIAS yaml-cpp" "$ycv/yaml_cpp_vendor-extras.cmake.in" ||
  cat >>"$ycv/yaml_cpp_vendor-extras.cmake.in" <<'CMAKE'
# Added by rdhnet's tests/ros2/build_ros2.sh: Debian's yaml-cpp 0.7 names its target yaml-cpp.
find_package(yaml-cpp QUIET)
if(TARGET yaml-cpp AND NOT TARGET yaml-cpp::yaml-cpp)
  add_library(yaml-cpp::yaml-cpp ALIAS yaml-cpp)
endif()
CMAKE

targets=(
  rclcpp rclpy ros2cli ros2topic ros2node ros2interface ros2pkg ros2run ros2bag rosbag2_storage_mcap
  rosbag2_transport rmw_cyclonedds_cpp sros2 rosidl_default_generators visualization_msgs
)
# Packages that only the targets' own tests use (--packages-up-to follows test dependencies too).
test_only=(
  test_msgs test_interface_files ros2cli_test_interfaces rosbag2_test_common rosbag2_test_msgdefs
)
export ROS_DISTRO_OVERRIDE=jazzy MAKEFLAGS="-j$JOBS"
mkdir -p "$BUILD"
start=$(date +%s)
echo "build_ros2: colcon build of ${targets[*]} (log: $BUILD/colcon.log)"
if ! (cd "$BUILD" && colcon --log-base "$BUILD/log" build --merge-install \
      --base-paths "$SRC" --build-base "$BUILD/build" --install-base "$PREFIX" \
      --packages-up-to "${targets[@]}" --packages-ignore "${test_only[@]}" \
      --parallel-workers "$JOBS" \
      --event-handlers console_cohesion- console_direct- console_start_end+ \
      --cmake-args -DBUILD_TESTING=OFF -DCMAKE_BUILD_TYPE=Release \
        -DPython3_EXECUTABLE=/usr/bin/python3 \
        -DFETCHCONTENT_FULLY_DISCONNECTED=ON -DFETCHCONTENT_SOURCE_DIR_MCAP="$SRC/vendor/mcap" \
        -DTRACETOOLS_DISABLED=ON \
      >"$BUILD/colcon.log" 2>&1); then
  grep -E 'Failed|failed|error' "$BUILD/colcon.log" | head -20 >&2 || true
  echo "build_ros2: colcon build failed (log: $BUILD/colcon.log, $BUILD/log/latest_build)" >&2
  exit 1
fi
core_s=$(($(date +%s) - start))

# The overlay, PREFIX/rdh_overlay: the project's interface package built by rosidl over the core
# (C, C++ and Python type support), and the tests' rclcpp node built against it.
msgs_start=$(date +%s)
if ! (set +u; source "$PREFIX/setup.bash"; cd "$BUILD" &&
      colcon --log-base "$BUILD/log" build --base-paths "$ROOT/idl/rdhnet_msgs" \
        "$HERE/rdh_rclcpp_agent" --build-base "$BUILD/overlay_build" \
        --install-base "$PREFIX/rdh_overlay" --merge-install \
        --event-handlers console_cohesion- console_direct- console_start_end+ \
        --cmake-args -DBUILD_TESTING=OFF -DCMAKE_BUILD_TYPE=Release \
        -DPython3_EXECUTABLE=/usr/bin/python3 >"$BUILD/overlay.log" 2>&1); then
  grep -E -A10 'error' "$BUILD/overlay.log" | head -30 >&2 || true
  echo "build_ros2: building the overlay failed (log: $BUILD/overlay.log)" >&2
  exit 1
fi
msgs_s=$(($(date +%s) - msgs_start))

size="$(du -sh "$PREFIX" | cut -f1)"
packages="$(ls "$PREFIX/share/ament_index/resource_index/packages" | wc -l)"
{
  echo "built $(date -u +%FT%TZ) from tests/ros2/jazzy.repos"
  echo "core: $packages packages in ${core_s} s with $JOBS jobs; overlay: ${msgs_s} s"
  echo "install size: $size"
} | tee "$PREFIX/rdh_build_info.txt"
cat >"$PREFIX/rdh_setup.bash" <<EOF
# The ROS 2 core and the overlay (rdhnet_msgs, rdh_rclcpp_agent), with rmw_cyclonedds_cpp (made by
# tests/ros2/build_ros2.sh).
source "$PREFIX/setup.bash"
source "$PREFIX/rdh_overlay/setup.bash"
export RMW_IMPLEMENTATION=rmw_cyclonedds_cpp
EOF
echo "build_ros2: done; RDH_ROS2_SETUP=$PREFIX/rdh_setup.bash"
