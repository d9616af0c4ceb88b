# The faults a user hits: an agent killed mid-run (noticed within about a second, the run goes on,
# the restarted agent rejoins with the current weights), the learner killed (restarted with
# --resume from its checkpoint), the simulator killed (restarted, continuing the run), malformed
# weights and actions (rejected, counted, not applied), an agent that never got its first
# observation (sent again), one that never answers (one long first wait, then the step timeout).
source "$(dirname "$0")/lib.sh"
cd "$SRC"
start_train --config config/cn3_comix.yaml "${SMALL[@]}" --set learner.t_max=1000000 \
  --set learner.eval_interval=100000 --set learner.checkpoint_interval=500 --out "$WORK/run"
L="$WORK/run/logs"
check "the system runs" wait_for 60 grep -q "running" "$L/sim.log"
check "the learner has trained" wait_for 60 test -s "$WORK/run/checkpoint.pt"

# An agent killed with SIGKILL (no goodbye: only the liveliness lease can tell).
victim=$(pgrep -f "agent_node.*runtime.namespace=$NS.*--agent 1")
kill -KILL "$victim"
t0=$(date +%s%N)
check "the simulator notices the dead agent" wait_for 10 grep -q "agent_1 lost" "$L/sim.log"
ms=$(( ($(date +%s%N) - t0) / 1000000 ))
echo "agent death noticed after $ms ms"
check "noticed within 2.5 s ($ms ms)" test "$ms" -lt 2500
check "train.sh restarts it and it rejoins" wait_for 30 at_least 2 "$L/sim.log" "agent_1 joined"
v=$(grep "ready with weights" "$L/agent_1.log" | tail -1 | sed -n 's/.*weights v\([0-9]*\).*/\1/p')
check "the restarted agent got the current weights (v$v), not the first" test "${v:-0}" -gt 0
s1=$(status sim env_steps); sleep 2; s2=$(status sim env_steps)
check "the run goes on ($s1 -> $s2 env steps)" test "$s2" -gt "$s1"

# The learner killed: train.sh restarts it with --resume from its checkpoint.
kill -KILL "$(pgrep -f "learner_node.*runtime.namespace=$NS")"
check "the learner is restarted with --resume" wait_for 30 grep -q "^resuming:" "$WORK/train.out"
check "it continues from its checkpoint" wait_for 30 grep -Eq "ready: .*, [1-9][0-9]* env steps so far" "$L/learner.log"
g1=$(status learner gradient_steps); sleep 3; g2=$(status learner gradient_steps)
check "the resumed learner trains on ($g1 -> $g2 gradient steps)" test "$g2" -gt "$g1"

# The simulator killed: train.sh restarts it, and it continues the learner's env steps and
# episode ids (a new numbering from 0 would reuse ids the learner has seen).
e1=$(status learner episode)
kill -KILL "$(pgrep -f "sim_node.*runtime.namespace=$NS")"
check "the simulator is restarted and continues the run" \
  wait_for 30 grep -Eq "continuing the learner's run at [1-9][0-9]* env steps, episode [1-9]" "$L/sim.log"
e2=$(sed -n "s/.*continuing the learner's run at .*, episode \([0-9]*\)/\1/p" "$L/sim.log" | tail -1)
check "its episode ids go on after the learner's last one ($e1 -> $e2)" test "${e2:-0}" -gt "${e1:-0}"
g1=$(status learner gradient_steps); sleep 3; g2=$(status learner gradient_steps)
check "the learner trains on the restarted simulator's episodes ($g1 -> $g2 gradient steps)" test "$g2" -gt "$g1"

# Malformed weights: garbage (fails the checksum), a chunk that contradicts its header, another
# network's weights, each sent once the three agents' readers have matched. Each is rejected and
# counted; the agent keeps its weights.
arch=$(sed -n 's/^\[agent_0\] \(.*\) on rt\/.*/\1/p' "$L/agent_0.log" | head -1)
r0=$(status agent_0 rejected)
"$FAULT" weights "rt/$NS/learner/policy_weights" --version 1000000000 --architecture "$arch" --readers 3
"$FAULT" weights "rt/$NS/learner/policy_weights" --version 1000000001 --architecture "$arch" --bad-size --readers 3
"$FAULT" weights "rt/$NS/learner/policy_weights" --version 1000000002 --architecture "bogus/1" --readers 3
# Each poll is a whole rdh_topic run (discovery included): on a loaded machine 10 s allowed only a
# few, and the check once failed while the test suite ran beside two training runs.
check "agent_0 rejected the three (from $r0)" wait_for 30 bash -c "test \$(\"$TOPIC\" echo rt/$NS/agent_0/status -n 1 | sed -n 's/^rejected: //p') -ge $((r0 + 3))"
v=$(status agent_0 policy_version)
check "agent_0 still acts with the learner's weights (v$v)" test "$v" -lt 1000000000
check "the rejections are logged" grep -q "rejected weights" "$L/agent_0.log"

# A malformed action (NaN force) is rejected by the simulator and counted.
q0=$(status sim rejected)
"$FAULT" action "rt/$NS/agent_0/action" --agent 0
check "the simulator rejected the NaN action" wait_for 10 bash -c "test \$(\"$TOPIC\" echo rt/$NS/sim/status -n 1 | sed -n 's/^rejected: //p') -gt $q0"
check "and logged it" grep -q "rejected an action" "$L/sim.log"
# The same from a writer with ROS 2's default QoS (infinite liveliness lease): it matches the
# simulator's reader (which requests an infinite lease), so its sample arrives and is judged.
q1=$(status sim rejected)
"$FAULT" action "rt/$NS/agent_0/action" --agent 0 --ros2-qos
check "a ROS 2-QoS writer's action reaches the simulator (rejected: $q1 -> more)" wait_for 10 bash -c "test \$(\"$TOPIC\" echo rt/$NS/sim/status -n 1 | sed -n 's/^rejected: //p') -gt $q1"
kill -INT "$TRAIN"; wait "$TRAIN"
check "the run still ends cleanly" test -z "$(leftovers)"

# An agent whose first observation never reaches it (under DDS Security its reader may match the
# simulator only after that one was written): the simulator sends it again and the step is not
# missed. The deaf agent drops the first observation it gets; the other two act on a model.
"$NODES/rdh_train" --config config/cn3_comix.yaml "${SMALL[@]}" --set learner.t_max=25 \
  --set learner.eval_episodes=0 --out "$WORK/tiny" > "$WORK/tiny.log" 2>&1
D="${NS}_deaf"
# deaf_episode TAG [--mute]: one evaluation episode with rdh_fault deaf as agent 0 and the other
# two agents acting on the model; the episode's seconds in $took, its logs in $WORK/TAG*.
deaf_episode() {
  local tag="$1" fault i t0; shift
  "$FAULT" deaf "$D" --agent 0 --duration 120 "$@" > "$WORK/$tag.out" 2>&1 &
  fault=$!
  for i in 1 2; do
    "$NODES/agent_node" --config config/cn3_comix.yaml --set "runtime.namespace=$D" --agent "$i" \
      --model "$WORK/tiny/model.rdhw" > "$WORK/${tag}_agent_$i.log" 2>&1 &
  done
  t0=$SECONDS
  "$NODES/sim_node" --config config/cn3_comix.yaml --set "runtime.namespace=$D" --evaluate 1 \
    > "$WORK/${tag}_sim.out" 2> "$WORK/${tag}_sim.log"
  took=$((SECONDS - t0))
  kill -INT "$fault"; wait "$fault"
  pkill -INT -f "runtime.namespace=$D"
}
deaf_episode deaf
cat "$WORK/deaf.out" "$WORK/deaf_sim.log"
check "the deaf agent dropped its first observation" grep -qx "deaf: dropped episode 0 step 0" "$WORK/deaf.out"
check "the simulator sent it again" \
  grep -q "agent_0 has not answered its first observation (episode 0 step 0) in 0.5 s: sent it again" "$WORK/deaf_sim.log"
check "the agent answered the copy" grep -qx "deaf: answered episode 0 step 0" "$WORK/deaf.out"
check "and no step was missed; the count is in the last line" \
  grep -q "done at 0 env steps; 0 missed actions, 0 rejected; 1 first observations sent again" "$WORK/deaf_sim.log"
check "no process left" wait_for 15 none_left

# Joined but silent (as an agent rejecting every observation is): the 5 s first-action wait is
# spent once, then each step waits the 1 s step timeout (25 steps at 5 s each took 127 s before).
deaf_episode mute --mute
tail -3 "$WORK/mute_sim.log"
check "a silent agent misses every step of the episode" grep -q "done at 0 env steps; 25 missed actions" "$WORK/mute_sim.log"
check "and costs one long wait, not one a step (${took} s for 25 steps)" test "$took" -lt 60
check "no process left" wait_for 15 none_left
