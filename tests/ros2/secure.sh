# DDS Security with a ROS 2 node: in a --secure run (a keystore from launch_scripts/keystore.sh,
# ROS 2's own ROS_SECURITY_* variables), the rclcpp node given agent 0's enclave of that keystore
# (--enclave /rdh/agent_0) takes agent 0's place for a whole short run: it authenticates, reads
# its observation and the weights and writes its action, 0 missed actions. Its permissions let it
# read nothing else: a subscription to agent 1's observation is refused. The same node with no
# certificates is not let in: the simulator never hears from it. Then a keystore made by SROS2
# (ros2 security create_keystore/create_enclave) runs a secure train.sh to its end.
source "$(dirname "$0")/ros2_lib.sh"
cd "$SRC"
KS="$WORK/keystore"
check "keystore.sh creates a keystore for 3 agents" "$SRC/launch_scripts/keystore.sh" "$KS" --agents 3
export ROS_SECURITY_ENABLE=true ROS_SECURITY_KEYSTORE="$KS" ROS_SECURITY_STRATEGY=Enforce
run=("${SMALL[@]}" --config config/cn3.yaml --set learner.t_max=500 --set learner.eval_interval=250)
node=(ros2 run rdh_rclcpp_agent rclcpp_agent --ros-args -p ns:="$NS" -p agent:=0
      -p start_type_description_service:=false)
set -m
"${node[@]}" -p blob:="$WORK/agent0.rdhw" -p probe:="/$NS/agent_1/observation" \
  --enclave /rdh/agent_0 > "$WORK/rclcpp.out" 2> "$WORK/rclcpp.err" &
NODE=$!
( unset ROS_SECURITY_ENABLE; exec "${node[@]}" ) > "$WORK/outsider.out" 2> "$WORK/outsider.err" &
OUTSIDER=$!
set +m
start_without_agent0 "${run[@]}"
check "the ROS 2 node authenticates as /rdh/agent_0 and joins as agent_0" \
  wait_for 90 grep -q "agent_0 joined" "$L/sim.log"
check "the run finishes" wait_for 200 grep -q "done at" "$L/sim.log"
wait "$LEARNER"
sleep 1
kill -INT -- "-$NODE" "-$OUTSIDER"; wait "$NODE"; rc=$?; wait "$OUTSIDER"
pkill -INT -f "agent_node .*runtime.namespace=$NS"
cat "$WORK/rclcpp.out"; tail -3 "$WORK/rclcpp.err"
check "the node exits cleanly (exit $rc)" test "$rc" = 0
check "sim: 500 steps, no missed action" grep -q "done at 500 env steps; 0 missed actions, 0 rejected" "$L/sim.log"
n() { sed -n "s/^$1: \([0-9]*\).*/\1/p" "$2"; }
check "the secure node answered every observation ($(n actions "$WORK/rclcpp.out") of $(n observations "$WORK/rclcpp.out"))" \
  test "$(n observations "$WORK/rclcpp.out")" -ge 500 -a "$(n actions "$WORK/rclcpp.out")" = "$(n observations "$WORK/rclcpp.out")"
check "... and installed the learner's weights" grep -Eq "^installed: v[1-9][0-9]*, [1-9][0-9]* bytes$" "$WORK/rclcpp.out"
check "agent 0's enclave may not read agent 1's observation" \
  grep -q "^probe /$NS/agent_1/observation: denied" "$WORK/rclcpp.out"
cat "$WORK/outsider.out"
check "the node without certificates received nothing (observations: $(n observations "$WORK/outsider.out"))" \
  test "$(n observations "$WORK/outsider.out")" = 0 -a "$(n chunks "$WORK/outsider.out")" = 0
check "no process left" wait_for 15 none_left

# A keystore made by SROS2 itself (ros2 security create_keystore / create_enclave, its default
# policies and governance for this domain) runs the project: a secure train.sh trains to its end.
SKS="$WORK/sros2_keystore"
ros2 security create_keystore "$SKS" > "$WORK/sros2.out" 2>&1
for e in sim learner agent_0 agent_1 agent_2 viewer; do
  ros2 security create_enclave "$SKS" "/rdh/$e" >> "$WORK/sros2.out" 2>&1
done
check "sros2 made the six enclaves" test "$(ls "$SKS/enclaves/rdh" | wc -l)" = 6
train_within 200 --secure "$SKS" "${run[@]}" --out "$WORK/sros2_run" > "$WORK/sros2_train.out" 2>&1
check "train.sh --secure with SROS2's keystore checks its enclaves" \
  grep -q "DDS Security on: 5 enclaves of $SKS checked" "$WORK/sros2_train.out"
check "... and trains to its budget, 0 missed actions" \
  grep -q "done at 500 env steps; 0 missed actions, 0 rejected" "$WORK/sros2_run/logs/sim.log"
echo "PASS"
