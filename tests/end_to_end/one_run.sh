# One run per namespace: a second train.sh in the namespace of a live run is refused before it
# starts anything (exit 2, one line naming the namespace and the live run's folder), and so are
# a simulator or an agent started by hand in a role the run has; the live run goes on untouched.
# evaluate.sh is refused beside a live simulator too. --join (RDH_JOIN=1) skips the check, and
# once the run has stopped the namespace is free again.
source "$(dirname "$0")/lib.sh"
cd "$SRC"
start_train --config config/cn3_comix.yaml "${SMALL[@]}" --set learner.t_max=1000000 --out "$WORK/a"
L="$WORK/a/logs"
check "run A runs" wait_for 90 grep -q "running: 3 agents" "$L/sim.log"
A="$(realpath "$WORK/a")"

timeout 60 "$SRC/launch_scripts/train.sh" --config config/cn3_comix.yaml "${SMALL[@]}" \
  --set learner.t_max=4000 --out "$WORK/b" > "$WORK/b.out" 2>&1
rc=$?
cat "$WORK/b.out"
check "a second train.sh in the namespace exits 2 (got $rc)" test "$rc" = 2
check "... in one line naming the namespace and run A's folder" \
  grep -Eq "^error: namespace '$NS' \(ROS_DOMAIN_ID [0-9]+\) already has a live (sim|learner) of another run: run folder $A, (ready|running) at [0-9]+ env steps" "$WORK/b.out"
check "... having started nothing (no run folder $WORK/b)" test ! -e "$WORK/b"

timeout 60 "$SRC/launch_scripts/start_sim.sh" --config config/cn3_comix.yaml "${SMALL[@]}" \
  > "$WORK/sim.out" 2>&1
rc=$?
cat "$WORK/sim.out"
check "a simulator started by hand beside run A exits 2 (got $rc)" \
  bash -c "test $rc = 2 && grep -q \"already has a live sim: run folder $A\" '$WORK/sim.out'"
timeout 60 "$SRC/launch_scripts/start_agent.sh" --config config/cn3_comix.yaml "${SMALL[@]}" \
  --agent 1 > "$WORK/agent.out" 2>&1
rc=$?
cat "$WORK/agent.out"
check "so does a second agent_1 (got $rc)" \
  bash -c "test $rc = 2 && grep -q \"already has a live agent_1: run folder $A\" '$WORK/agent.out'"
"$NODES/rdh_train" --config config/cn3_comix.yaml "${SMALL[@]}" --set learner.t_max=25 \
  --set learner.eval_episodes=0 --out "$WORK/tiny" > "$WORK/tiny.out" 2>&1
timeout 60 "$SRC/launch_scripts/evaluate.sh" "$WORK/tiny" --episodes 2 --set "runtime.namespace=$NS" \
  > "$WORK/eval.out" 2>&1
rc=$?
cat "$WORK/eval.out"
check "and evaluate.sh of another run folder (got $rc)" \
  bash -c "test $rc = 2 && grep -q \"already has a live sim of another run: run folder $A\" '$WORK/eval.out'"
RDH_JOIN=1 timeout 60 "$NODES/sim_node" --config config/cn3_comix.yaml "${SMALL[@]}" \
  --check-namespace sim,learner
rc=$?
check "--join (RDH_JOIN=1) skips the check (got $rc)" test "$rc" = 0

s1=$(status sim env_steps); sleep 3; s2=$(status sim env_steps)
check "run A goes on ($s1 -> $s2 env steps)" test "${s2:-0}" -gt "${s1:-0}"
check "... its train.sh still running" kill -0 "$TRAIN"
check "... and nothing restarted in it" bash -c "! grep -q restarting '$WORK/train.out'"
kill -INT "$TRAIN"; wait "$TRAIN"
check "run A stopped, the namespace is free (check exits 0)" \
  timeout 60 "$NODES/sim_node" --config config/cn3_comix.yaml "${SMALL[@]}" --check-namespace sim,learner
