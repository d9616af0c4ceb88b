# More than ten participants on loopback with unicast discovery (Cyclone's default participant
# index range, 0..9, would run out at the 11th; config/cyclonedds.xml allows 0..120):
# pp9 is 9 agents + simulator + learner, plus four topic tools at once, 15 participants.
source "$(dirname "$0")/lib.sh"
cd "$SRC"
start_train --config config/pp9.yaml "${SMALL[@]}" --set learner.t_max=1000000 --out "$WORK/run"
check "all 9 agents join and the simulator runs" wait_for 120 grep -q "running: 9 agents" "$WORK/run/logs/sim.log"
tools=()
for k in 1 2 3; do "$TOPIC" hz "rt/$NS/world/state" --duration 8 > "$WORK/hz$k.out" 2>&1 & tools+=($!); done
sleep 2
"$TOPIC" list > "$WORK/list.out"
check "the 15th participant (rdh_topic) sees agent_8" grep -q "rt/$NS/agent_8/action" "$WORK/list.out"
wait "${tools[@]}"
check "the three other tools measured the world state" test "$(grep -l "average rate" "$WORK"/hz?.out | wc -l)" = 3
kill -INT "$TRAIN"; wait "$TRAIN"
rc=$?
check "SIGINT: train.sh exits 0 (got $rc)" test "$rc" = 0
check "SIGINT: no process left" test -z "$(leftovers)"
