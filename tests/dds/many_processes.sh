# More than ten participants on loopback (DDS_NOTES: unicast discovery on a non-multicast lo runs
# out of participant indices at the 11th): pp9 is 9 agents + simulator + learner, plus rdh_topic.
source "$(dirname "$0")/lib.sh"
cd "$SRC"
start_train --config config/pp9.yaml "${SMALL[@]}" --set learner.t_max=1000000 --out "$WORK/run"
check "all 9 agents join and the simulator runs" wait_for 120 grep -q "running: 9 agents" "$WORK/run/logs/sim.log"
"$TOPIC" list > "$WORK/list.out"
check "the 12th participant (rdh_topic) sees agent_8" grep -q "rt/$NS/agent_8/action" "$WORK/list.out"
kill -INT "$TRAIN"; wait "$TRAIN"
rc=$?
check "SIGINT: train.sh exits 0 (got $rc)" test "$rc" = 0
check "SIGINT: no process left" test -z "$(leftovers)"
