# Late joiners get the whole current weights blob from the learner's transient-local history,
# with no live publication to fill the gaps: a learner alone (no simulator, so it never trains or
# publishes again) has published v0 in 3 chunks; a reader that joins afterwards gets all three,
# and an agent started afterwards installs v0 and is ready to act.
source "$(dirname "$0")/lib.sh"
cd "$SRC"
"$NODES/learner_node" --config config/cn3.yaml --out "$WORK/run" "${SMALL[@]}" 2> "$WORK/learner.out" &
check "the learner publishes v0" wait_for 60 grep -q "ready: .*weights v0" "$WORK/learner.out"
sleep 1
"$TOPIC" echo "rt/$NS/learner/policy_weights" -n 3 --duration 15 > "$WORK/weights.out"
chunks=$(paste -d: <(sed -n 's/^version: //p' "$WORK/weights.out") <(sed -n 's/^chunk: //p' "$WORK/weights.out") |
  sort -u | tr '\n' ' ')
check "a late reader gets every chunk of v0 (got: $chunks)" test "$chunks" = "0:0 0:1 0:2 "
"$NODES/agent_node" --config config/cn3.yaml "${SMALL[@]}" --agent 0 > "$WORK/agent.out" 2>&1 &
check "a late agent installs v0" wait_for 30 grep -q "ready with weights v0" "$WORK/agent.out"
check "the agent reports ready" test "$(status agent_0 state)" = ready
pkill -INT -f "runtime.namespace=$NS"
check "both stop on SIGINT" wait_for 15 none_left
