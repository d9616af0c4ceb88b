# Bags both ways between rdh_topic and ROS 2's rosbag2 (MCAP storage), on a live run:
# - `ros2 bag record` (its default MCAP layout: chunked) of the run is read by `rdh_topic bag
#   info` with every topic, type and count, and `rdh_topic bag play` publishes it again into a
#   viewer (rdh_topic echo) after the run has stopped;
# - `rdh_topic bag record --scene`'s file is read by `ros2 bag info` with the same topics and
#   counts (the scene one per world state), and
#   `ros2 bag play` replays it: the latched learner status as latched (transient-local, from the
#   channel's offered_qos_profiles: a subscriber that joins after it was played still gets it),
#   the world state as volatile, and a project agent acting alone on a model answers the
#   replayed observations, and `ros2 topic echo` decodes the replayed scene with Jazzy's own
#   visualization_msgs/msg/MarkerArray, field by field.
source "$(dirname "$0")/ros2_lib.sh"
cd "$SRC"
start_train "${SMALL[@]}" --set learner.t_max=2000 --set learner.eval_interval=1000 --out "$WORK/run"
check "the system runs" wait_for 60 grep -q "running" "$WORK/run/logs/sim.log"
topics=("/$NS/world/state" "/$NS/learner/status" "/$NS/agent_0/observation")
ros2 bag record -s mcap -o "$WORK/ros2_bag" "${topics[@]}" > "$WORK/ros2_record.out" 2>&1 &
RECORD=$!
"$TOPIC" bag record "${topics[@]}" --scene -o "$WORK/ours.mcap" --duration 6 > "$WORK/our_record.out"
kill -INT "$RECORD"; wait "$RECORD"
tail -3 "$WORK/ros2_record.out"
check "the run ends (its budget, with a model to act on)" wait_for 200 grep -q "done at" "$WORK/run/logs/sim.log"
wait "$TRAIN"
check "... leaving its model" test -s "$WORK/run/model.rdhw"

# ros2 bag -> rdh_topic
bag=$(ls "$WORK"/ros2_bag/*.mcap)
"$TOPIC" bag info "$bag" > "$WORK/info_theirs.out" 2>&1
cat "$WORK/info_theirs.out"
for t in "world/state WorldState" "learner/status NodeStatus" "agent_0/observation Observation"; do
  set -- $t
  check "rdh_topic bag info reads ros2 bag's /$NS/$1 as rdhnet_msgs/msg/$2 with messages" \
    grep -Eq "^  Topic: /$NS/$1 \| Type: rdhnet_msgs/msg/$2 \| Count: [1-9][0-9]* \|" "$WORK/info_theirs.out"
done
"$TOPIC" echo "/$NS/world/state" -n 3 --wait 20 > "$WORK/viewer.out" 2>&1 &
VIEWER=$!
sleep 1
"$TOPIC" bag play "$bag" > "$WORK/play_theirs.out" 2>&1
wait "$VIEWER"
check "rdh_topic bag play of ros2 bag's file drives a viewer (3 world states echoed)" \
  test "$(grep -c '^step: ' "$WORK/viewer.out")" = 3

# rdh_topic -> ros2 bag
ros2 bag info "$WORK/ours.mcap" > "$WORK/info_ours.out" 2>&1
cat "$WORK/info_ours.out"
"$TOPIC" bag info "$WORK/ours.mcap" > "$WORK/info_ours_rdh.out"
for t in "world/state WorldState" "learner/status NodeStatus" "agent_0/observation Observation"; do
  set -- $t
  n=$(sed -n "s|^  Topic: /$NS/$1 .* Count: \([0-9]*\) .*|\1|p" "$WORK/info_ours_rdh.out")
  check "ros2 bag info reads our /$NS/$1: rdhnet_msgs/msg/$2, $n messages as rdh_topic counts" \
    grep -Eq "Topic: /$NS/$1 \| Type: rdhnet_msgs/msg/$2 \| Count: ${n:-x} \| Serialization Format: cdr" \
    "$WORK/info_ours.out"
done
n=$(sed -n "s|^  Topic: /$NS/world/state .* Count: \([0-9]*\) .*|\1|p" "$WORK/info_ours_rdh.out")
check "ros2 bag info reads the scene (--scene): visualization_msgs/msg/MarkerArray, one per world state ($n)" \
  grep -Eq "Topic: /$NS/world/scene \| Type: visualization_msgs/msg/MarkerArray \| Count: ${n:-x} \| Serialization Format: cdr" \
    "$WORK/info_ours.out"
"$NODES/agent_node" --config "$WORK/run/config.yaml" --agent 0 --model "$WORK/run/model.rdhw" \
  > "$WORK/agent.out" 2>&1 &
AGENT=$!
"$TOPIC" echo "/$NS/agent_0/action" -n 20 --wait 30 --csv > "$WORK/actions.out" 2>&1 &
ACTIONS=$!
sleep 2
# Jazzy's own visualization_msgs reads the replayed scene.
timeout 20 ros2 topic echo "/$NS/world/scene" visualization_msgs/msg/MarkerArray --once --no-daemon \
  > "$WORK/scene_echo.out" 2>&1 &
SCENE=$!
# At half speed: 12 s in which to discover the player's publishers, also on a loaded machine.
ros2 bag play "$WORK/ours.mcap" --rate 0.5 > "$WORK/ros2_play.out" 2>&1 &
PLAY=$!
player_info() {  # TOPIC FILE: ros2 topic info -v of TOPIC into FILE, once it has a publisher
  ros2 topic info -v "$1" --no-daemon > "$2" 2>&1 && grep -q "^Publisher count: [1-9]" "$2"
}
check "ros2 bag play's publishers are discovered" \
  wait_for 10 player_info "/$NS/learner/status" "$WORK/play_status_qos.out"
wait_for 5 player_info "/$NS/world/state" "$WORK/play_world_qos.out"
timeout 15 ros2 topic echo "/$NS/learner/status" --once --no-daemon \
  --qos-durability transient_local --qos-reliability reliable > "$WORK/late_status.out" 2>&1
wait "$PLAY"
tail -3 "$WORK/ros2_play.out"
cat "$WORK/play_status_qos.out"
check "ros2 bag play publishes the status transient-local (latched, as recorded)" \
  grep -qx "  Durability: TRANSIENT_LOCAL" "$WORK/play_status_qos.out"
check "... and the world state volatile, as recorded" \
  grep -qx "  Durability: VOLATILE" "$WORK/play_world_qos.out"
check "a late transient-local subscriber gets the replayed status" grep -qx "node: learner" "$WORK/late_status.out"
wait "$SCENE"
head -40 "$WORK/scene_echo.out"
check "ros2 topic echo decodes a replayed scene with Jazzy's MarkerArray: a delete-all, then agents as cylinders in frame world" \
  grep -qx "  action: 3" "$WORK/scene_echo.out" -a -n "$(grep -x "    frame_id: world" "$WORK/scene_echo.out")" \
  -a -n "$(grep -x "  ns: agent" "$WORK/scene_echo.out")" -a -n "$(grep -x "  type: 3" "$WORK/scene_echo.out")"
check "... and its text marker, the last field but three, reads whole (episode, step, return)" \
  grep -Eq "^  text: (test )?episode [0-9]+  step [0-9]+  return -?[0-9.]+$" "$WORK/scene_echo.out"
wait "$ACTIONS"
check "the agent answered the replayed observations (20 actions)" test "$(grep -c . "$WORK/actions.out")" = 20
kill -INT "$AGENT"; wait "$AGENT"
echo "PASS"
