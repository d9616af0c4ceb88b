# rdh_topic on a running system: list shows every topic with its type (DDS or ROS 2 names); node
# list and node info show the processes and what each reads and writes; info shows the endpoints
# and QoS (-v: every policy); echo prints a sample, one field, or values as CSV; hz measures a
# known 50 Hz publisher from source timestamps and stops reporting a rate when it stops; delay
# measures a publisher that stamps its samples 0.25 s early; type and find name types and
# topics; bag record writes an indexed, compressed MCAP file that bag info reads back from its
# summary and bag play publishes again, leaves out what -x names, picks up a topic that appears
# later, and a recording SIGKILLed is recovered whole;
# pub feeds a hand-written observation to a lone agent on the trained model, which answers it.
source "$(dirname "$0")/lib.sh"
cd "$SRC"
start_train "${SMALL[@]}" --set learner.t_max=1000000 --out "$WORK/run"
check "the system runs" wait_for 60 grep -q "running" "$WORK/run/logs/sim.log"
"$TOPIC" list -t > "$WORK/list.out"
cat "$WORK/list.out"
for t in "agent_0/observation Observation_" "agent_2/action Action_" "world/state WorldState_" \
         "learner/transitions Transition_" "learner/policy_weights PolicyWeights_" \
         "learner/status NodeStatus_" "sim/evaluation Evaluation_" "sim/episodes EpisodeSummary_"; do
  set -- $t
  check "list shows rt/$NS/$1 with its type" grep -qx "rt/$NS/$1 \[rdhnet_msgs::msg::dds_::$2\]" "$WORK/list.out"
done
check "list shows the ROS 2 graph that every process publishes" \
  grep -qx "ros_discovery_info \[rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_\]" "$WORK/list.out"
"$TOPIC" node list > "$WORK/nodes.out"
check "node list names the five processes as ROS 2 nodes of /rdh/<run namespace> ($(tr '\n' ' ' < "$WORK/nodes.out"))" \
  test "$(tr '\n' ' ' < "$WORK/nodes.out")" = "/rdh/$NS/agent_0 /rdh/$NS/agent_1 /rdh/$NS/agent_2 /rdh/$NS/learner /rdh/$NS/sim "
"$TOPIC" node list -v > "$WORK/nodes_v.out"
pid=$(pgrep -f "agent_node .*runtime.namespace=$NS.* --agent 0$")
check "node list -v: agent_0's process, pid $pid and endpoint counts" \
  grep -qx "/rdh/$NS/agent_0  host .*, agent_node (pid $pid), 2 publisher(s), 2 subscriber(s)" "$WORK/nodes_v.out"
"$TOPIC" node info "/rdh/$NS/agent_0" > "$WORK/node_info.out"
cat "$WORK/node_info.out"
check "node info: agent_0 reads its observation and the weights, writes its action and status" \
  cmp -s <(sed 1,3d "$WORK/node_info.out") - <<EOF2
  Subscribers:
    rt/$NS/agent_0/observation: rdhnet_msgs::msg::dds_::Observation_
    rt/$NS/learner/policy_weights: rdhnet_msgs::msg::dds_::PolicyWeights_
  Publishers:
    rt/$NS/agent_0/action: rdhnet_msgs::msg::dds_::Action_
    rt/$NS/agent_0/status: rdhnet_msgs::msg::dds_::NodeStatus_
EOF2
check "node info: its full name first" test "$(head -1 "$WORK/node_info.out")" = "/rdh/$NS/agent_0"
check "node info --ros2: a bare name, ROS 2 names and types" \
  bash -c "'$TOPIC' node info learner --ros2 | grep -qx '    /$NS/learner/policy_weights: rdhnet_msgs/msg/PolicyWeights'"
out=$("$TOPIC" node info /nobody --wait 0.5 2>&1); rc=$?
check "node info of an unknown node exits 2 (got $rc)" test "$rc" = 2
check "saying so ($out)" grep -q "node '/nobody' not found in the domain" <<<"$out"
"$TOPIC" list -t --ros2 > "$WORK/list2.out"
check "list --ros2 shows ROS 2 names and types" grep -qx "/$NS/agent_0/observation \[rdhnet_msgs/msg/Observation\]" "$WORK/list2.out"
"$TOPIC" info -v "/$NS/learner/policy_weights" > "$WORK/info2.out"
cat "$WORK/info2.out"
check "info takes a ROS 2 name" grep -qx "Topic: rt/$NS/learner/policy_weights" "$WORK/info2.out"
check "info -v: the learner offers a 1 s liveliness lease" grep -qx "    Liveliness: automatic, lease 1.000 s" "$WORK/info2.out"
check "info -v: the agents request an infinite one" grep -qx "    Liveliness: automatic, lease infinite" "$WORK/info2.out"
check "info -v: durability and deadline" grep -qx "    Durability: transient_local" "$WORK/info2.out"
check "info -v: no deadline" grep -qx "    Deadline: infinite" "$WORK/info2.out"
"$TOPIC" echo "/$NS/agent_0/observation" --once --field step > "$WORK/field.out"
check "echo --once --field step prints one step line (got: $(tr '\n' '|' < "$WORK/field.out"))" \
  test "$(grep -c . "$WORK/field.out")" = 2 -a "$(grep -c '^step: [0-9]*$' "$WORK/field.out")" = 1
"$TOPIC" echo "rt/$NS/agent_0/action" -n 2 --csv > "$WORK/csv.out"
cat "$WORK/csv.out"
check "echo --csv: one line per action, its 6 values (agent 0 first, the force in [-1, 1] last)" \
  awk -F, 'NF != 6 || $1 != 0 || $5 < -1 || $5 > 1 || $6 < -1 || $6 > 1 { bad = 1 }
           END { exit bad || NR != 2 }' "$WORK/csv.out"
"$TOPIC" echo "rt/$NS/world/state" --once --csv > "$WORK/csv2.out"
check "echo --csv flattens the world state's entities: 5 fields, then 6 per entity (3 agents, 3 landmarks)" \
  awk -F, 'END { exit NR != 1 || NF != 5 + 6 * 6 }' "$WORK/csv2.out"
"$TOPIC" echo "rt/$NS/learner/status" --once --qos-reliability best_effort --duration 10 > "$WORK/be.out"
check "echo --qos-reliability best_effort receives" grep -qx "node: learner" "$WORK/be.out"
"$TOPIC" info "rt/$NS/learner/policy_weights" > "$WORK/info.out"
# RDHNet's cn3 blob is 3 chunks of 512 KiB: the learner's history holds exactly one blob.
check "info: the learner publishes the weights, latched, one blob deep" grep -q "reliable, transient_local, keep_last 3\b" "$WORK/info.out"
check "info: the agents read them 16 chunks deep" grep -q "reliable, transient_local, keep_last 16\b" "$WORK/info.out"
# The weights are keyless: a reader that joins now gets the history (one blob's worth of chunks,
# which may straddle two versions if the learner is publishing) and then the live chunks, so it
# holds every chunk of some version within a few samples.
"$TOPIC" echo "rt/$NS/learner/policy_weights" -n 6 --duration 20 > "$WORK/weights.out"
complete=$(paste <(sed -n 's/^version: //p' "$WORK/weights.out") <(sed -n 's/^chunk: //p' "$WORK/weights.out") |
  sort -u | awk '{n[$1]++} END {for (v in n) if (n[v] == 3) c++; print c + 0}')
check "a late reader gets all 3 chunks of a version ($complete complete)" test "$complete" -ge 1
check "every chunk says 3 chunks" test "$(sed -n 's/^num_chunks: //p' "$WORK/weights.out" | sort -u)" = 3
# A raw reader reassembles a sample from its UDP fragments: a 512 KiB chunk is ~400 of them. Of
# any 3 chunks in a row one is a whole 512 KiB one (only a blob's last chunk is shorter).
"$TOPIC" echo "rt/$NS/learner/policy_weights" -n 3 --raw --duration 20 > "$WORK/weights_raw.out"
size=$(sed -n 's/^size: //p' "$WORK/weights_raw.out" | sort -n | tail -1)
check "echo --raw reads a whole 512 KiB weights chunk from its fragments (largest of 3: $size bytes)" \
  test "${size:-0}" -gt 524288
"$TOPIC" echo "rt/$NS/agent_0/observation" -n 1 > "$WORK/echo.out"
check "echo prints an observation" grep -q "^agent: 0$" "$WORK/echo.out"
check "an RDHNet observation carries no absolute position" grep -qx "own_position: \[\]" "$WORK/echo.out"
"$TOPIC" echo "rt/$NS/agent_0/observation" -n 1 --raw > "$WORK/raw.out"
check "echo --raw prints an observation's bytes" \
  grep -qx "type: rdhnet_msgs::msg::dds_::Observation_" "$WORK/raw.out"
check "... in Cyclone's little-endian CDR" grep -qx "encapsulation: CDR_LE" "$WORK/raw.out"
# A plain DDS topic (no rt/ prefix) of a keyed type rdh_topic does not know: ddsperf's data.
ddsperf -i "$ROS_DOMAIN_ID" -D 12 pub 20Hz > "$WORK/ddsperf.out" 2>&1 &
"$TOPIC" hz DDSPerfRDataKS --wait 10 --duration 4 > "$WORK/hz_dds.out" 2>&1
cat "$WORK/hz_dds.out"
rate=$(sed -n 's/^average rate: //p' "$WORK/hz_dds.out" | tail -1)
check "hz reads ddsperf's DDSPerfRDataKS, a keyed type it does not know, at 20 Hz (got ${rate:-none})" \
  awk -v r="${rate:-0}" 'BEGIN { exit !(r > 18 && r < 22) }'
"$TOPIC" echo DDSPerfRDataKS -n 1 > "$WORK/echo_dds.out" 2>&1
check "echo prints its bytes" grep -qx "type: KeyedSeq" "$WORK/echo_dds.out"
out=$("$TOPIC" echo DDSPerfRDataKS -n 1 --field seq 2>&1); rc=$?
check "echo --field on raw bytes exits 2 (got $rc), saying why ($out)" \
  test "$rc" = 2 -a -n "$(grep "which have no fields" <<<"$out")"
out=$("$TOPIC" echo DDSPerfRDataKS -n 1 --csv 2>&1); rc=$?
check "echo --csv on raw bytes exits 2 (got $rc), saying why ($out)" \
  test "$rc" = 2 -a -n "$(grep "which have no values to list" <<<"$out")"
"$FAULT" world "rt/$NS/probe" --rate 50 --duration 6 &
# The probe process may take a few seconds to start under load: hz waits up to 10 s for it.
"$TOPIC" hz "rt/$NS/probe" --wait 10 --duration 10 > "$WORK/hz.out"
cat "$WORK/hz.out"
rate=$(sed -n 's/^average rate: //p' "$WORK/hz.out" | tail -1)
check "hz measures the 50 Hz publisher within 10% (got $rate)" awk -v r="$rate" 'BEGIN { exit !(r > 45 && r < 55) }'
# From the writer's timestamps: samples taken in one batch keep their spacing (reception times
# would give ~0). The probe keeps a fixed schedule but writes no sooner than half a period after
# its last write, however late that one was under load (an on-time write after a late one was
# seen 3.4 ms after it), so the spacing is at least 10 ms and the bound is a quarter of the
# 20 ms period.
mn=$(sed -n 's/^\tmin: \([0-9.]*\)s.*/\1/p' "$WORK/hz.out" | sort -n | head -1)
check "hz: no interval under 5 ms at 50 Hz (smallest $mn s)" awk -v m="$mn" 'BEGIN { exit !(m > 0.005) }'
check "hz: no stale rate once the publisher stopped" test "$(tail -1 "$WORK/hz.out")" = "no new messages"
"$TOPIC" hz "rt/$NS/world/state" --duration 3 > "$WORK/hz2.out"
check "hz measures the world state" grep -q "average rate" "$WORK/hz2.out"
# delay: a probe that stamps each sample 0.25 s before writing it.
"$FAULT" world "rt/$NS/old_probe" --rate 50 --duration 6 --age 0.25 &
"$TOPIC" delay "rt/$NS/old_probe" --wait 10 --duration 10 > "$WORK/delay.out"
cat "$WORK/delay.out"
age=$(sed -n 's/^average delay: //p' "$WORK/delay.out" | tail -1)
check "delay measures samples stamped 0.25 s early as 0.25 s old (got ${age:-none})" \
  awk -v a="$age" 'BEGIN { exit !(a >= 0.25 && a < 0.3) }'
"$TOPIC" delay "rt/$NS/agent_0/action" --duration 3 > "$WORK/delay2.out"
age=$(sed -n 's/^average delay: //p' "$WORK/delay2.out" | tail -1)
check "an action reaches this host within 50 ms of its stamp (got ${age:-none} s)" \
  awk -v a="$age" 'BEGIN { exit !(a >= 0 && a < 0.05) }'
check "type prints a topic's type" \
  test "$("$TOPIC" type "rt/$NS/world/state")" = "rdhnet_msgs::msg::dds_::WorldState_"
check "type --ros2 takes a ROS 2 name and prints a ROS 2 type" \
  test "$("$TOPIC" type "/$NS/agent_1/action" --ros2)" = "rdhnet_msgs/msg/Action"
"$TOPIC" find rdhnet_msgs/msg/Action > "$WORK/find.out"
check "find lists the three agents' action topics ($(grep -c "^rt/$NS/" "$WORK/find.out") of the run's)" \
  test "$(grep "^rt/$NS/" "$WORK/find.out" | paste -sd' ')" = "rt/$NS/agent_0/action rt/$NS/agent_1/action rt/$NS/agent_2/action"
# bag record: the world state and agent 0's actions for 3 s into an MCAP file; bag info reads it.
"$TOPIC" bag record "rt/$NS/world/state" "/$NS/agent_0/action" -o "$WORK/run.mcap" --duration 3 \
  > "$WORK/record.out"
"$TOPIC" bag info "$WORK/run.mcap" > "$WORK/bag_info.out"
cat "$WORK/record.out" "$WORK/bag_info.out"
while read -r topic type; do
  check "bag info: /$NS/$topic recorded as $type, CDR, with its .msg schema" grep -Eq \
    "^  Topic: /$NS/$topic \| Type: rdhnet_msgs/msg/$type \| Count: [1-9][0-9]* \| Serialization Format: cdr \| Schema: ros2msg$" \
    "$WORK/bag_info.out"
done <<< $'world/state WorldState\nagent_0/action Action'
n=$(sed -n 's/^recorded \([0-9]*\) messages.*/\1/p' "$WORK/record.out")
m=$(sed -n 's/^Messages: *//p' "$WORK/bag_info.out")
check "bag info reads back every message recorded ($m of ${n:-none})" test "${n:-0}" -gt 0 -a "$n" = "$m"
"$TOPIC" bag record -a -o "$WORK/all.mcap" --duration 1 > /dev/null
"$TOPIC" bag info "$WORK/all.mcap" > "$WORK/bag_all.out"
check "bag record -a records every topic of the run, the weights' 512 KiB chunks too" \
  test "$(grep -c "^  Topic: /$NS/" "$WORK/bag_all.out")" = 16 -a \
  -n "$(grep -E "^  Topic: /$NS/learner/policy_weights \| Type: rdhnet_msgs/msg/PolicyWeights \| Count: [1-9]" "$WORK/bag_all.out")"
check "bag record -a leaves the ROS 2 graph (ros_discovery_info) out, as ros2 bag does" \
  test "$(grep -c "ros_discovery_info" "$WORK/bag_all.out")" = 0
# As Foxglove opens a file: the format's own indexed reader (@mcap/core) and Foxglove's
# decompressors and ROS 2 deserializer (tests/clients/, installed by setup.sh).
# mcap_agrees FILE INFO: it opens FILE through its summary, reads every message through the
# indexes with CRCs checked and decodes each by field name, and its counts are bag info's (INFO).
mcap_agrees() {
  node "$BUILD/clients/mcap_check.mjs" "$1" > "$1.node" || return 1
  test "$(sed -n 's/^messages //p' "$1.node")" = "$(sed -n 's/^Messages: *//p' "$2")" || return 1
  awk '$1 == "topic" && $3 ~ /^rdhnet_msgs/ && $4 != $5 { print "not decoded:", $0; bad = 1 }
       END { exit bad }' "$1.node" || return 1
  diff <(awk '$1 == "topic" { print $2, $4 }' "$1.node" | sort) \
       <(sed -n 's/^  Topic: \([^ ]*\) | Type: [^ ]* | Count: \([0-9]*\) .*/\1 \2/p' "$2" | sort)
}
check "@mcap/core reads the -a recording (zstd) through its summary, every message decoded, as bag info counts" \
  mcap_agrees "$WORK/all.mcap" "$WORK/bag_all.out"
check "... a world state by field name: the run's 6 entities (3 agents, 3 landmarks)" \
  grep -qx "first /$NS/world/state entities.length 6" "$WORK/all.mcap.node"
check "... agent 1's action by field name: agent 1" grep -qx "first /$NS/agent_1/action agent 1" "$WORK/all.mcap.node"
# The negative control: one byte changed inside the first chunk, and the same reader refuses it.
cp "$WORK/all.mcap" "$WORK/bad.mcap"
b=$(od -An -tu1 -j 2000 -N 1 "$WORK/bad.mcap" | tr -d ' ')
printf "\\$(printf '%03o' $((255 - b)))" | dd of="$WORK/bad.mcap" bs=1 seek=2000 conv=notrunc status=none
check "... and refuses a copy with one byte of a chunk changed" bash -c "! node '$BUILD/clients/mcap_check.mjs' '$WORK/bad.mcap' > /dev/null"
rm -f "$WORK/bad.mcap"
check "bag info reads a recording from its summary (indexed, zstd chunks by default)" \
  grep -q "^Indexed: *yes (read from the summary)" "$WORK/bag_all.out" -a \
  -n "$(grep -E "^Chunks: *[1-9][0-9]* \(zstd\)$" "$WORK/bag_all.out")"
rm -f "$WORK/all.mcap"*
# -x leaves a heavy topic out; -a picks up a topic whose publisher appears after the start.
"$TOPIC" bag record -a -x policy_weights --compression lz4 -o "$WORK/light.mcap" --duration 8 \
  > "$WORK/light.out" 2>&1 &
REC=$!
sleep 3
late='{agent: 9, episode: 1, step: 0, test: true, own_velocity: [0, 0], others: [{kind: 0, x: 0.5}]}'
"$TOPIC" pub "rt/$NS/agent_9/observation" "$late" --rate 10 --times 30 --wait 10 > /dev/null 2>&1
wait "$REC"
"$TOPIC" bag info "$WORK/light.mcap" > "$WORK/light_info.out"
cat "$WORK/light.out" "$WORK/light_info.out"
check "bag record -x policy_weights: recorded without the weights, in lz4 chunks" \
  test "$(grep -c "policy_weights" "$WORK/light_info.out")" = 0 -a \
  -n "$(grep -E "^Chunks: *[1-9][0-9]* \(lz4\)$" "$WORK/light_info.out")"
check "@mcap/core reads the lz4 recording as bag info counts" mcap_agrees "$WORK/light.mcap" "$WORK/light_info.out"
check "bag record -a: a topic that appeared 3 s in is recorded too" \
  bash -c "grep -q 'recording /$NS/agent_9/observation too' '$WORK/light.out' &&
           grep -Eq '^  Topic: /$NS/agent_9/observation \| Type: rdhnet_msgs/msg/Observation \| Count: [1-9]' '$WORK/light_info.out'"
out=$("$TOPIC" bag record "/$NS/nobody/here" --wait 2 -o "$WORK/none.mcap" 2>&1); rc=$?
check "a named topic still without a publisher after --wait 2: exit 2, naming it ($out)" \
  test "$rc" = 2 -a -n "$(grep "topic 'rt/$NS/nobody/here' has no publisher in the domain after --wait 2 s" <<<"$out")" -a \
  -n "$(grep "^waiting for 'rt/$NS/nobody/here' (no publisher yet)" <<<"$out")"
# A recording SIGKILLed: bag info says how many complete messages it holds, and bag recover
# writes them all to an indexed file.
"$TOPIC" bag record -a -o "$WORK/killed.mcap" > /dev/null 2>&1 &
REC=$!
sleep 5
kill -KILL "$REC"; wait "$REC" 2>/dev/null
"$TOPIC" bag info "$WORK/killed.mcap" > "$WORK/killed_info.out" 2> "$WORK/killed_info.err"; rc=$?
cat "$WORK/killed_info.err"
held=$(sed -n 's/.*it holds the \([0-9]*\) complete messages.*/\1/p' "$WORK/killed_info.err")
check "bag info on a SIGKILLed recording: exit 0, cut short, holding ${held:-no} complete messages" \
  test "$rc" = 0 -a "${held:-0}" -gt 0
"$TOPIC" bag recover "$WORK/killed.mcap" -o "$WORK/recovered.mcap" > "$WORK/recover.out"; rc=$?
"$TOPIC" bag info "$WORK/recovered.mcap" > "$WORK/recovered_info.out"
cat "$WORK/recover.out"
check "bag recover writes all $held to an indexed file (exit $rc)" \
  bash -c "test $rc = 0 && grep -q '^Indexed: *yes' '$WORK/recovered_info.out' &&
           test \"\$(sed -n 's/^Messages: *//p' '$WORK/recovered_info.out')\" = '$held'"
check "@mcap/core reads the recovered file, all $held, as bag info counts" \
  mcap_agrees "$WORK/recovered.mcap" "$WORK/recovered_info.out"
rm -f "$WORK"/{light,none,killed,recovered}.mcap
out=$("$TOPIC" type "rt/$NS/nowhere" 2>&1); rc=$?
check "type of an unknown topic exits 2 (got $rc), saying so ($out)" \
  test "$rc" = 2 -a -n "$(grep "not found in the domain" <<<"$out")"
kill -INT "$TRAIN"; wait "$TRAIN"

# bag play, the run gone: the recording's world states come again on their topic, and echo
# decodes them as it decodes the simulator's.
"$TOPIC" echo "rt/$NS/world/state" --wait 15 -n 5 --field step > "$WORK/replayed.out" &
echo_pid=$!
"$TOPIC" bag play "$WORK/run.mcap" -r 2 > "$WORK/play.out"
wait "$echo_pid"
cat "$WORK/play.out"
check "bag play publishes every message of the file ($(sed -n 's/^played //p' "$WORK/play.out"))" \
  grep -qx "played $m messages" "$WORK/play.out"
check "echo decodes 5 replayed world states ($(grep -c '^step: [0-9]*$' "$WORK/replayed.out"))" \
  test "$(grep -c '^step: [0-9]*$' "$WORK/replayed.out")" = 5

# pub: a hand-written observation to an agent acting alone on the trained model (no simulator,
# no learner), as on a robot: it answers with a force for that very step.
P="${NS}_pub"
"$NODES/agent_node" --config "$WORK/run/config.yaml" --agent 0 --model "$WORK/run/model.rdhw" \
  --set "runtime.namespace=$P" > "$WORK/pub_agent.out" 2>&1 &
AGENT=$!
"$TOPIC" echo "rt/$P/agent_0/action" -n 1 --wait 90 --duration 100 > "$WORK/pub_action.out" 2>&1 &
ECHO=$!
obs='{agent: 0, episode: 7, step: 3, test: true, own_velocity: [0.1, 0], others: [{kind: 0, x: 0.5, y: 0.2},
  {kind: 0, x: -0.4, y: 0.3}, {kind: 2, x: 0.3, y: -0.6}, {kind: 2, x: -0.7}, {kind: 2, x: 0.8, y: 0.5}]}'
# The agent opens its action topic once it sees a live observation publisher (AgentNode::
# OpenActions): pub 10 s of observations; the echo (waiting for the topic) subscribes while they
# come and takes one answer.
"$TOPIC" pub "rt/$P/agent_0/observation" "$obs" --rate 10 --times 100 --wait 60 > "$WORK/pub.out" 2>&1
rc=$?
# (test -s on a pipe is always false, so the count is what is checked)
check "pub exits 0 after a subscriber matched (exit $rc, 'no subscriber' said $(grep -c "no subscriber" "$WORK/pub.out") times)" \
  test "$rc" = 0 -a "$(grep -c "no subscriber" "$WORK/pub.out")" = 0
check "pub says what it published (100 samples)" test "$(grep -c "^publishing #" "$WORK/pub.out")" = 100
wait "$ECHO"
cat "$WORK/pub_action.out"
check "the agent answers that step (episode 7, step 3)" \
  bash -c "grep -qx 'episode: 7' '$WORK/pub_action.out' && grep -qx 'step: 3' '$WORK/pub_action.out'"
check "with a force in [-1, 1]" awk -F'[][, ]+' '/^force:/ {ok = $2 >= -1 && $2 <= 1 && $3 >= -1 && $3 <= 1}
  END {exit !ok}' "$WORK/pub_action.out"
"$TOPIC" pub "rt/$P/agent_0/observation" '{agent: 0, others: [{kind: 0}]}' --once --wait 10 > /dev/null 2>&1
check "an observation with the wrong entity count is rejected and counted" wait_for 10 \
  bash -c "'$TOPIC' echo 'rt/$P/agent_0/status' -n 1 --duration 3 | grep -qx 'rejected: 1'"
# The right count, but a landmark where the task has the other agents: acted on, it would be read
# as an agent.
swapped=$(sed 's/{kind: 0, x: 0.5, y: 0.2}/{kind: 2, x: 0.5, y: 0.2}/' <<<"$obs")
"$TOPIC" pub "rt/$P/agent_0/observation" "$swapped" --once --wait 10 > /dev/null 2>&1
check "an observation with an entity of the wrong kind in its place is rejected too" wait_for 10 \
  bash -c "'$TOPIC' echo 'rt/$P/agent_0/status' -n 1 --duration 3 | grep -qx 'rejected: 2'"
check "the agent says which entity" grep -q "entity 0 of kind 2 where the task has kind 0" "$WORK/pub_agent.out"
out=$("$TOPIC" pub "rt/$P/agent_0/observation" '{agent: 0, speed: 2}' --once 2>&1); rc=$?
check "pub refuses an unknown field with exit 2 (got $rc), naming it ($out)" \
  bash -c "test $rc = 2 && grep -q \"unknown field 'speed'\" <<<\"\$1\"" _ "$out"
kill -INT "$AGENT"; wait "$AGENT"
# interface: the compiled-in .msg definitions, like `ros2 interface`.
check "interface list names the 10 message types" \
  test "$("$TOPIC" interface list | grep -c '^rdhnet_msgs/msg/')" = 10
"$TOPIC" interface show rdhnet_msgs/msg/WorldState > "$WORK/iface.out"
check "interface show prints a definition" grep -qx "Entity\[\] entities" "$WORK/iface.out"
check "... with the nested message's fields indented under it" grep -qx "$(printf '\t')float64 radius" "$WORK/iface.out"
out=$("$TOPIC" interface show Nothing 2>&1); rc=$?
check "interface show of an unknown type exits 2 (got $rc), listing the types ($out)" \
  test "$rc" = 2 -a -n "$(grep "is not one of rdhnet_msgs's (Action, " <<<"$out")"
