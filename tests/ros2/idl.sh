# idl/rdhnet_msgs built by rosidl has exactly the wire types of idl/dds/: every struct, member,
# order, type, array size and bound (tests/ros2/idl_layout.py against the IDL rosidl_adapter made
# from the .msg files), and the graph message idl/dds/ParticipantEntitiesInfo.idl is rmw_dds_common's
# of this ROS 2 (Jazzy's layout); the type hashes the endpoints announce (idl/type_hashes.cmake)
# are the ones rosidl computes. A copy of idl/dds/ with two members swapped is caught.
source "$(dirname "$0")/ros2_lib.sh"
share() { echo "$(ros2 pkg prefix "$1")/share"; }
msgs_share=$(share rdhnet_msgs) rmw_share=$(share rmw_dds_common)
python3 "$SRC/tests/ros2/idl_layout.py" "$SRC/idl/dds" "$msgs_share" "$rmw_share" > "$WORK/layout.out" 2>&1
rc=$?
cat "$WORK/layout.out"
check "rosidl's types equal idl/dds/ (exit $rc)" test "$rc" = 0
check "... all 13 types compared (10 rdhnet_msgs, 3 rmw_dds_common)" \
  grep -qx "13 types compared, 0 different or missing" "$WORK/layout.out"
check "... and ROS 2 knows all 10 rdhnet_msgs messages" \
  test "$(ros2 interface list -m | grep -c '^    rdhnet_msgs/msg/')" = 10
# The type hashes idl/type_hashes.cmake computed at configure time (the endpoints' USER_DATA)
# against the ones rosidl wrote beside each message (PKG/msg/NAME.json).
python3 - "$BUILD/idl/type_hashes.h" "$msgs_share" "$rmw_share" > "$WORK/hashes.out" 2>&1 <<'PY'
import json, pathlib, re, sys
ours = {(pkg, name): hash_ for pkg, name, hash_ in re.findall(
    r'\{"(\w+)::msg::dds_::(\w+)_", "(RIHS01_[0-9a-f]{64})"\}', pathlib.Path(sys.argv[1]).read_text())}
bad = 0
for (pkg, name), hash_ in sorted(ours.items()):
    for share in sys.argv[2:]:
        f = pathlib.Path(share) / pkg / "msg" / f"{name}.json"
        if f.is_file():
            theirs = json.loads(f.read_text())["type_hashes"][0]["hash_string"]
            print(("same" if theirs == hash_ else "DIFFERENT") + f": {pkg}/msg/{name} {hash_}")
            bad += theirs != hash_
            break
    else:
        print(f"missing: rosidl wrote no {pkg}/msg/{name}.json")
        bad += 1
print(f"{len(ours)} hashes compared, {bad} different or missing")
PY
cat "$WORK/hashes.out"
check "the 13 type hashes computed at configure time are rosidl's" \
  grep -qx "13 hashes compared, 0 different or missing" "$WORK/hashes.out"
mkdir "$WORK/swapped"
cp "$SRC"/idl/dds/*.idl "$WORK/swapped/"
sed -i 's/^  uint32 episode;$/  uint32 EPISODE_TMP;/; s/^  uint32 step;$/  uint32 episode;/; s/^  uint32 EPISODE_TMP;$/  uint32 step;/' \
  "$WORK/swapped/Action.idl"
python3 "$SRC/tests/ros2/idl_layout.py" "$WORK/swapped" "$msgs_share" "$rmw_share" > "$WORK/swapped.out" 2>&1
rc=$?
grep -A3 DIFFERENT "$WORK/swapped.out"
check "a swapped pair of members is caught (exit $rc)" test "$rc" = 1
check "... naming the type and both members" \
  grep -q "member 1: ours ('uint32', 'step', ''), rosidl's ('uint32', 'episode', '')" "$WORK/swapped.out"
echo "PASS"
