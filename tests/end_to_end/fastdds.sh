# Cross-vendor: a Fast DDS participant (fastdds_peer: types from fastddsgen, ROS 2's localhost
# mode and default QoS) meets a real run under the project's default config. Its namespace also
# has a multicast-capable interface (a veth pair), like a real host. The peer takes agent 0's
# place: the simulator accepts its actions as agent 0's and every episode completes with no
# missed step; it decodes observations, world states, episode summaries, evaluations, the
# learner's status and every weights chunk, and the blob it reassembles loads as a model. It also
# talks on rt/chatter (std_msgs/String at 10 Hz), a type rdhnet does not know: rdh_topic's hz, bw
# and echo read it as bytes.
source "$(dirname "$0")/lib.sh"
cd "$SRC"
if [[ -n "${RDH_TEST_NETNS:-}" ]]; then
  ip link add rdh0 type veth peer name rdh1 && ip addr add 10.200.0.1/24 dev rdh0 &&
    ip link set rdh0 up && ip link set rdh1 up
  ip -brief link | sed 's/^/interface: /'
fi
PEER="$BUILD/tests/fastdds_peer"
L="$WORK/run/logs"
mkdir -p "$L"
run=("${SMALL[@]}" --config config/cn3.yaml --set learner.t_max=500 --set learner.eval_interval=250)
"$PEER" "$NS" --entities 6 --duration 170 --blob "$WORK/peer.rdhw" > "$WORK/peer.out" 2> "$WORK/peer.err" &
PEER_PID=$!
"$NODES/learner_node" "${run[@]}" --out "$WORK/run" 2> "$L/learner.log" &
LEARNER=$!
for i in 1 2; do "$NODES/agent_node" "${run[@]}" --agent "$i" > "$L/agent_$i.log" 2>&1 & done
"$NODES/sim_node" "${run[@]}" > "$L/sim.log" 2>&1 &
check "the simulator accepts the Fast DDS peer as agent_0" wait_for 60 grep -q "agent_0 joined" "$L/sim.log"
"$TOPIC" node info /fastdds_peer > "$WORK/peer_node.out" 2>&1
cat "$WORK/peer_node.out"
check "rdh_topic node info shows the Fast DDS participant writing agent 0's action" \
  grep -qx "    rt/$NS/agent_0/action: rdhnet_msgs::msg::dds_::Action_" "$WORK/peer_node.out"
"$TOPIC" hz /chatter --duration 4 > "$WORK/chatter_hz.out" 2>&1
cat "$WORK/chatter_hz.out"
rate=$(sed -n 's/^average rate: \([0-9.]*\)$/\1/p' "$WORK/chatter_hz.out" | tail -n1)
check "rdh_topic hz measures the peer's foreign-typed rt/chatter at 10 Hz (${rate:-none})" \
  awk -v r="${rate:-0}" 'BEGIN { exit !(r > 9 && r < 11) }'
"$TOPIC" bw /chatter --duration 3 > "$WORK/chatter_bw.out" 2>&1
cat "$WORK/chatter_bw.out"
# "Hello World: N" is 24-28 bytes of CDR (header, length, text with its NUL, padding): 0.02-0.03
# KB a message, 0.24-0.28 KB/s at 10 Hz.
check "rdh_topic bw measures it (0.2-0.4 KB/s of 0.02-0.03 KB messages)" \
  grep -Eq "^0\.(2|3)[0-9] KB/s from .*" "$WORK/chatter_bw.out"
"$TOPIC" echo /chatter -n 2 --wait 5 > "$WORK/chatter_echo.out" 2>&1
cat "$WORK/chatter_echo.out"
check "rdh_topic echo prints its samples' bytes, type and encapsulation" \
  grep -q "^type: std_msgs::msg::dds_::String_" "$WORK/chatter_echo.out"
check "... in Fast DDS's little-endian CDR" \
  grep -q "^encapsulation: CDR_LE" "$WORK/chatter_echo.out"
check "... with the talker's text" grep -q "|........Hello Wo|" "$WORK/chatter_echo.out"
check "the run finishes" wait_for 150 grep -q "done at" "$L/sim.log"
wait "$LEARNER"
check "the learner finishes (exit $?)" grep -q "\[learner\] done at 500 env steps" "$L/learner.log"
kill -INT "$PEER_PID"; wait "$PEER_PID"
rc=$?
cat "$WORK/peer.out"
check "the peer decoded every value right (exit $rc)" test "$rc" = 0
check "the peer talked on rt/chatter ($(sed -n 's/^chatter: //p' "$WORK/peer.out") messages)" \
  test "$(sed -n 's/^chatter: //p' "$WORK/peer.out")" -ge 50
check "sim: 500 steps, no missed action" grep -q "done at 500 env steps; 0 missed actions, 0 rejected" "$L/sim.log"
n() { sed -n "s/^$1: \([0-9]*\).*/\1/p" "$WORK/peer.out"; }
# 500 training steps and the evaluations' greedy episodes (3 x 2 episodes of 25 steps).
check "the peer answered agent 0's observations ($(n observations) observations, $(n actions) actions)" \
  test "$(n observations)" -ge 500 -a "$(n actions)" = "$(n observations)"
check "the peer read the world state ($(n 'world states'))" test "$(n 'world states')" -ge 100
check "the peer read the learner's status ($(n 'learner status'))" test "$(n 'learner status')" -ge 1
# 20 training episodes and 6 evaluation ones; 3 evaluations (0, 250, 500).
check "the peer read the episode summaries ($(n 'episode summaries'))" test "$(n 'episode summaries')" -ge 20
check "the peer read the evaluations ($(n evaluations))" test "$(n evaluations)" = 3
blobs=$(sed -n 's/^weights: [0-9]* chunks, \([0-9]*\) complete.*/\1/p' "$WORK/peer.out")
check "the peer reassembled weights blobs ($blobs)" test "${blobs:-0}" -ge 1
"$NODES/rdh_rollout" --config config/cn3.yaml --model "$WORK/peer.rdhw" --episodes 1 > "$WORK/rollout.out" 2>&1
check "the reassembled blob loads as a model and acts (rdh_rollout)" test $? = 0
pkill -INT -f "runtime.namespace=$NS"
check "no process left" wait_for 15 none_left
