# Agents composed in one process (agent_node --agent 0,1; train.sh and evaluate.sh
# --agents-per-process): a run trains with every hosted agent on its own topics and status, a
# killed composed process is noticed and restarted, the greedy returns are those of one process
# per agent, with DDS Security a composed process authenticates as one enclave for its agents,
# and a repeated index or a keystore without that enclave is refused before anything starts.
source "$(dirname "$0")/lib.sh"
cd "$SRC"
start_train "${SMALL[@]}" --agents-per-process 2 --set learner.t_max=1000000 \
  --set learner.eval_interval=250 --set learner.checkpoint_interval=250 --out "$WORK/run"
L="$WORK/run/logs"
check "two agent processes for three agents (agents_0-1, agent_2)" \
  wait_for 60 test -f "$L/agents_0-1.log" -a -f "$L/agent_2.log"
check "all 3 agents join and the simulator runs" wait_for 120 grep -q "running: 3 agents" "$L/sim.log"
check "the learner has trained" wait_for 120 test -s "$WORK/run/checkpoint.pt"
check "agent_1 publishes its own status from the composed process" \
  test "$(status agent_1 state)" = ready
trained() { test "$(status agent_0 policy_version)" -gt 0 && test "$(status agent_1 policy_version)" -gt 0; }
wait_for 60 trained
v0=$(status agent_0 policy_version) v1=$(status agent_1 policy_version)
check "agent_0 and agent_1 act with trained weights (v$v0, v$v1)" test "${v0:-0}" -gt 0 -a "${v1:-0}" -gt 0

# SIGKILL the composed process: both of its agents are lost, and train.sh restarts it whole.
kill -KILL "$(pgrep -f "agent_node.*runtime.namespace=$NS.*--agent 0,1")"
check "the simulator notices both agents gone" \
  wait_for 10 bash -c "grep -q 'agent_0 lost' '$L/sim.log' && grep -q 'agent_1 lost' '$L/sim.log'"
check "train.sh restarts the composed process" wait_for 30 grep -q "restarting agents_0-1" "$WORK/train.out"
check "both agents rejoin" \
  wait_for 30 bash -c "test \$(grep -c 'agent_[01] joined' '$L/sim.log') -ge 4"
s1=$(status sim env_steps); sleep 2; s2=$(status sim env_steps)
check "the run goes on ($s1 -> $s2 env steps)" test "$s2" -gt "$s1"
kill -INT "$TRAIN"; wait "$TRAIN"
rc=$?
check "SIGINT: train.sh exits 0 (got $rc)" test "$rc" = 0
check "SIGINT: no process left" test -z "$(leftovers)"

# Each hosted agent keeps its own CEM stream: composed, the greedy episodes are the same.
evaluate() { "$SRC/launch_scripts/evaluate.sh" "$WORK/run" --episodes 3 --set "runtime.namespace=$NS" "$@" 2>&1 | tail -1; }
one=$(evaluate) all=$(evaluate --agents-per-process 3)
check "evaluate.sh prints a mean return ($one)" grep -Eq "^mean return over 3 greedy episodes: -?[0-9]" <<<"$one"
check "the same return with the 3 agents in one process ($all)" test "$one" = "$all"
check "the composed evaluation logged each agent" \
  test "$(grep -c "stopped: " "$L/evaluate_agents_0-2.log")" = 3
# auto: one agent process per core, ceil(3 / cores) agents each.
per=$(((3 + $(nproc) - 1) / $(nproc)))
rm -f "$L"/evaluate_*.log
auto=$("$SRC/launch_scripts/evaluate.sh" "$WORK/run" --episodes 3 --set "runtime.namespace=$NS" --agents-per-process auto 2>&1)
check "auto says what it chose ($per per process on $(nproc) cores)" \
  grep -q "agents-per-process auto: $per per process (3 agents, $(nproc) cores)" <<<"$auto"
check "and gives the same return ($(tail -1 <<<"$auto"))" test "$(tail -1 <<<"$auto")" = "$one"
if ((per == 1)); then first="evaluate_agent_0.log"; else first="evaluate_agents_0-$((per < 3 ? per - 1 : 2)).log"; fi
check "its first agent process hosts agents 0..$((per < 3 ? per - 1 : 2)) ($first)" test -s "$L/$first"

# DDS Security: Cyclone's access control keeps one set of local permissions per process and
# domain, so the composed process authenticates as /rdh/agents_0-1 (keystore.sh
# --agents-per-process) and each of its agents still only uses its own topics.
KS="$WORK/keystore"
"$SRC/launch_scripts/keystore.sh" "$KS" --agents 3 --agents-per-process 2 > "$WORK/keystore.out" 2>&1
check "keystore.sh --agents-per-process 2 makes the enclave agents_0-1" \
  grep -q "rt/agent_1/observation" "$KS/enclaves/rdh/agents_0-1/permissions.xml"
train_within 150 --secure "$KS" "${SMALL[@]}" --agents-per-process 2 --set learner.t_max=500 \
  --set learner.eval_interval=250 --out "$WORK/secure" > "$WORK/secure.out" 2>&1
rc=$?
check "a secure composed train.sh run finishes (exit $rc)" test "$rc" = 0
check "it checked the process's enclave" grep -q "DDS Security on: 4 enclaves" "$WORK/secure.out"
for i in 0 1; do
  v=$(sed -n "s/.*\[agent_$i\] stopped: .* weights v\([0-9]*\),.*/\1/p" "$WORK/secure/logs/agents_0-1.log")
  check "secure and composed, agent_$i acted with trained weights (v$v)" test "${v:-0}" -gt 0
done
out=$("$SRC/launch_scripts/train.sh" --secure "$KS" "${SMALL[@]}" --agents-per-process 3 --out "$WORK/refused" 2>&1); rc=$?
check "three agents per process with this keystore are refused with status 2 (got $rc)" test "$rc" = 2
check "naming the missing enclave and how to make it ($out)" \
  bash -c 'grep -q "enclave /rdh/agents_0-2 not found" <<<"$1" && grep -q "keystore.sh --agents N --agents-per-process K" <<<"$1"' _ "$out"
check "and nothing started" test ! -e "$WORK/refused/logs"

out=$("$NODES/agent_node" --config "$WORK/run/config.yaml" --agent 1,1 2>&1); rc=$?
check "--agent 1,1 is refused with status 2 (got $rc)" test "$rc" = 2
check "naming the repeated index ($out)" grep -q "agent 1 is given twice" <<<"$out"
out=$("$SRC/launch_scripts/train.sh" --agents-per-process 0 2>&1); rc=$?
check "train.sh --agents-per-process 0 is refused with status 2 (got $rc)" test "$rc" = 2
check "naming the option ($out)" grep -q "agents-per-process must be an integer >= 1 or auto" <<<"$out"
check "no process left" test -z "$(leftovers)"
