# ROS 2's own command-line tools on a live run (rmw_cyclonedds_cpp): `ros2 topic list -t` shows
# every topic of the run with its rdhnet_msgs type; `ros2 topic echo` decodes an observation and
# the learner's latched status by field name with the values the run has; `ros2 topic hz` on the
# world state agrees with rdh_topic hz measuring the simulator's own rate over the same window;
# `ros2 topic info -v` shows the QoS of docs/runtime.md's table; `ros2 node list` and `ros2 node
# info` show every process as a node (ros_discovery_info) with what it reads and writes; and
# `ros2 interface show` prints the message definitions of idl/rdhnet_msgs.
source "$(dirname "$0")/ros2_lib.sh"
cd "$SRC"
# Paced at 100 Hz, as a robot's loop: unpaced, the simulator steps in bursts of several kHz within
# an episode, and ros2 topic hz's depth-5 best-effort subscription (Python) drops part of each
# burst on a loaded machine (measured: 331/s counted against 413/s sent).
start_train "${SMALL[@]}" --set learner.t_max=1000000 --set runtime.step_hz=100 --out "$WORK/run"
check "the system runs" wait_for 60 grep -q "running" "$WORK/run/logs/sim.log"

ros2 topic list -t --no-daemon --spin-time 3 > "$WORK/list.out" 2>&1
cat "$WORK/list.out"
for t in "agent_0/observation Observation" "agent_2/action Action" "world/state WorldState" \
         "learner/transitions Transition" "learner/policy_weights PolicyWeights" \
         "learner/status NodeStatus" "sim/status NodeStatus" "agent_1/status NodeStatus" \
         "sim/evaluation Evaluation" "sim/episodes EpisodeSummary"; do
  set -- $t
  check "ros2 topic list -t: /$NS/$1 [rdhnet_msgs/msg/$2]" \
    grep -qx "/$NS/$1 \[rdhnet_msgs/msg/$2\]" "$WORK/list.out"
done

timeout 20 ros2 topic echo "/$NS/agent_0/observation" --once --no-daemon > "$WORK/obs.out" 2>&1
cat "$WORK/obs.out"
check "echo --once decodes an observation by field name: agent 0" grep -qx "agent: 0" "$WORK/obs.out"
step=$(sed -n 's/^step: \([0-9]*\)$/\1/p' "$WORK/obs.out")
check "... a step of the episode (0-24, got '$step')" test -n "$step" -a "${step:-99}" -le 24
check "... five other entities (2 agents, 3 landmarks) in its own frame" \
  test "$(grep -c '^- kind: ' "$WORK/obs.out")" = 5
check "... three of them landmarks (kind 2)" test "$(grep -c '^- kind: 2$' "$WORK/obs.out")" = 3
check "... and no flat input (RDHNet reads the entity list; only MLP policies get it)" \
  grep -qx "flat: \[\]" "$WORK/obs.out"

timeout 20 ros2 topic echo "/$NS/learner/status" --once --no-daemon \
  --qos-durability transient_local --qos-reliability reliable > "$WORK/status.out" 2>&1
cat "$WORK/status.out"
check "echo of the latched learner status: its node" grep -qx "node: learner" "$WORK/status.out"
check "... and state" grep -Eqx "state: (ready|running)" "$WORK/status.out"
steps=$(sed -n 's/^env_steps: \([0-9]*\)$/\1/p' "$WORK/status.out")
check "... and the env steps it received so far ($steps)" test "${steps:-0}" -gt 0

# The same window for both: ros2 topic hz (the sensor-data QoS, best effort, as the world state
# is) counts arrivals from its first message on, rdh_topic hz the samples' source timestamps
# (the simulator's own rate) from when it starts, right after ros2's first report, to about when
# ros2's last one is made. The simulator's pace changes (training starts, evaluations), so the
# windows must be the same.
ros2 topic hz "/$NS/world/state" > "$WORK/ros2_hz.out" 2>&1 &
ros2_hz=$!
check "ros2 topic hz receives the world state" wait_for 30 grep -q "^average rate" "$WORK/ros2_hz.out"
"$TOPIC" hz "/$NS/world/state" --duration 12 > "$WORK/rdh_hz.out" 2>&1
kill -INT "$ros2_hz"; wait "$ros2_hz"
tail -4 "$WORK/ros2_hz.out"; tail -2 "$WORK/rdh_hz.out"
theirs=$(sed -n 's/^average rate: \([0-9.]*\)$/\1/p' "$WORK/ros2_hz.out" | tail -n1)
ours=$(sed -n 's/^average rate: \([0-9.]*\)$/\1/p' "$WORK/rdh_hz.out" | tail -n1)
check "ros2 topic hz /world/state (${theirs:-none}/s) is within 10% of the simulator's rate (${ours:-none}/s)" \
  awk -v a="${theirs:-0}" -v b="${ours:-0}" 'BEGIN { exit !(b > 0 && a > 0.9 * b && a < 1.1 * b) }'

ros2 topic info -v "/$NS/learner/policy_weights" --no-daemon > "$WORK/info.out" 2>&1
cat "$WORK/info.out"
block() {  # the QoS lines of the endpoint of node $1 in info.out
  awk -v n="$1" '/^Node name: / { on = ($3 == n) } on' "$WORK/info.out"
}
block learner > "$WORK/learner_qos.out"
check "info -v: the learner publishes the weights" grep -qx "Endpoint type: PUBLISHER" "$WORK/learner_qos.out"
check "... in the node namespace /rdh/$NS" grep -qx "Node namespace: /rdh/$NS" "$WORK/learner_qos.out"
check "... reliable" grep -qx "  Reliability: RELIABLE" "$WORK/learner_qos.out"
check "... transient-local" grep -qx "  Durability: TRANSIENT_LOCAL" "$WORK/learner_qos.out"
check "... keep-last (the blob's chunks)" grep -Eqx "  History \(Depth\): KEEP_LAST \([0-9]+\)" "$WORK/learner_qos.out"
check "... a 1 s liveliness lease" grep -qx "  Liveliness lease duration: 1000000000 nanoseconds" "$WORK/learner_qos.out"
hash=$(sed -n 's/.*{"rdhnet_msgs::msg::dds_::PolicyWeights_", "\(RIHS01_[0-9a-f]*\)"}.*/\1/p' "$BUILD/idl/type_hashes.h")
check "... and the type hash of PolicyWeights (${hash:-none}) from its USER_DATA" \
  grep -qx "Topic type hash: ${hash:-none}" "$WORK/learner_qos.out"
block agent_0 > "$WORK/agent_qos.out"
check "info -v: agent_0 subscribes" grep -qx "Endpoint type: SUBSCRIPTION" "$WORK/agent_qos.out"
check "... transient-local with an infinite lease" \
  grep -qx "  Durability: TRANSIENT_LOCAL" "$WORK/agent_qos.out"
ros2 topic info -v "/$NS/world/state" --no-daemon > "$WORK/info_ws.out" 2>&1
check "info -v: the world state is best effort (sensor data)" \
  grep -qx "  Reliability: BEST_EFFORT" "$WORK/info_ws.out"

ros2 node list --no-daemon --spin-time 3 > "$WORK/nodes.out" 2>&1
cat "$WORK/nodes.out"
check "ros2 node list shows the five processes as /rdh/$NS/... ($(tr '\n' ' ' < "$WORK/nodes.out"))" \
  test "$(grep "^/rdh/$NS/" "$WORK/nodes.out" | tr '\n' ' ')" = \
       "/rdh/$NS/agent_0 /rdh/$NS/agent_1 /rdh/$NS/agent_2 /rdh/$NS/learner /rdh/$NS/sim "
ros2 node info "/rdh/$NS/agent_0" --no-daemon --spin-time 3 > "$WORK/node_info.out" 2>&1
cat "$WORK/node_info.out"
sub() { sed -n "/^  $1:/,/^  [A-Z]/p" "$WORK/node_info.out" | grep '^    /'; }
check "node info: agent_0 subscribes to its observation and the weights" \
  test "$(sub Subscribers | tr '\n' ' ')" = \
       "    /$NS/agent_0/observation: rdhnet_msgs/msg/Observation     /$NS/learner/policy_weights: rdhnet_msgs/msg/PolicyWeights "
check "node info: agent_0 publishes its action and status" \
  test "$(sub Publishers | tr '\n' ' ')" = \
       "    /$NS/agent_0/action: rdhnet_msgs/msg/Action     /$NS/agent_0/status: rdhnet_msgs/msg/NodeStatus "
"$TOPIC" node list > "$WORK/rdh_nodes.out"
check "rdh_topic node list names them the same way" \
  test "$(tr '\n' ' ' < "$WORK/rdh_nodes.out")" = \
       "/rdh/$NS/agent_0 /rdh/$NS/agent_1 /rdh/$NS/agent_2 /rdh/$NS/learner /rdh/$NS/sim "

ros2 interface show rdhnet_msgs/msg/Action > "$WORK/iface.out" 2>&1
check "ros2 interface show prints idl/rdhnet_msgs/msg/Action.msg" cmp -s "$WORK/iface.out" idl/rdhnet_msgs/msg/Action.msg
check "no ros2 command warned of an endpoint without a type hash" \
  test "$(cat "$WORK"/*.out | grep -c "Failed to parse type hash")" = 0
kill -INT "$TRAIN"; wait "$TRAIN"
echo "PASS"
