# A plain rclcpp node (rdh_rclcpp_agent: rclcpp and the rosidl-generated rdhnet_msgs, no rdhnet
# code, ROS 2 default QoS) takes agent 0's place for a whole short training run beside the
# project's simulator, learner and two agents: the simulator ends with 0 missed actions, the
# node answered every observation it was sent, and the weights blob it reassembled from
# /learner/policy_weights (size checked against the chunks' header) is the learner's newest and
# loads as an rdhnet model.
source "$(dirname "$0")/ros2_lib.sh"
cd "$SRC"
run=("${SMALL[@]}" --config config/cn3.yaml --set learner.t_max=500 --set learner.eval_interval=250)
# Its own process group with default SIGINT handling (job control), so that Ctrl-C's signal
# reaches ros2 run and the node it starts.
set -m
ros2 run rdh_rclcpp_agent rclcpp_agent --ros-args -p ns:="$NS" -p agent:=0 \
  -p blob:="$WORK/agent0.rdhw" > "$WORK/rclcpp.out" 2> "$WORK/rclcpp.err" &
NODE=$!
set +m
start_without_agent0 "${run[@]}"
check "the simulator accepts the rclcpp node as agent_0" wait_for 90 grep -q "agent_0 joined" "$L/sim.log"
check "the run finishes" wait_for 200 grep -q "done at" "$L/sim.log"
wait "$LEARNER"
check "the learner finishes" grep -q "\[learner\] done at 500 env steps" "$L/learner.log"
sleep 1  # the last weights reach every agent
kill -INT -- "-$NODE"; wait "$NODE"
rc=$?
pkill -INT -f "agent_node .*runtime.namespace=$NS"
check "the project's agents stop" wait_for 15 none_left
cat "$WORK/rclcpp.out"; tail -3 "$WORK/rclcpp.err"
check "the rclcpp node exits cleanly on SIGINT (exit $rc)" test "$rc" = 0
check "sim: 500 steps, no missed action" grep -q "done at 500 env steps; 0 missed actions, 0 rejected" "$L/sim.log"
n() { sed -n "s/^$1: \([0-9]*\).*/\1/p" "$WORK/rclcpp.out"; }
# 500 training steps and the evaluations' greedy episodes (3 x 2 episodes of 25 steps).
check "the node answered every observation it got ($(n observations) observations, $(n actions) actions)" \
  test "$(n observations)" -ge 500 -a "$(n actions)" = "$(n observations)"
check "... and no weights chunk was malformed (bad $(n bad))" test "$(n bad)" = 0
check "... it reassembled several blobs ($(n blobs))" test "$(n blobs)" -ge 2
installed=$(sed -n 's/^installed: v\([0-9]*\), \([0-9]*\) bytes$/\1 \2/p' "$WORK/rclcpp.out")
read -r version bytes <<<"$installed"
v1=$(agent_version "$WORK/run" 1)
check "it installed the learner's newest blob, as the project's agent_1 did (v${version:-none}, agent_1 v${v1:-none})" \
  test -n "$version" -a "${version:-x}" = "${v1:-y}" -a "${version:-0}" -gt 0
check "the blob file is the size it checked (${bytes:-none} bytes)" \
  test "$(stat -c %s "$WORK/agent0.rdhw")" = "${bytes:-x}"
"$NODES/rdh_rollout" --config config/cn3.yaml --model "$WORK/agent0.rdhw" --episodes 2 \
  > "$WORK/rollout.out" 2>&1
rc=$?
tail -2 "$WORK/rollout.out"
check "the blob it reassembled loads and acts as an rdhnet model (rdh_rollout exit $rc)" test "$rc" = 0
echo "PASS"
