# A foreign reader that stops acknowledging (`ros2 topic echo` suspended with Ctrl-Z, a laptop
# asleep) must not stall the run: reliable readers with ROS 2's default QoS and a 20 s
# participant lease subscribe to the transitions, agent 0's observations and the weights, and are
# stopped with SIGSTOP for 60 s during a run. No process exits or restarts, the run keeps >= 80%
# of its env-steps/s (the mean of the rates before and after), and the learner receives every
# transition.
source "$(dirname "$0")/lib.sh"
cd "$SRC"
start_train "${SMALL[@]}" --set learner.t_max=1000000 --set learner.eval_interval=1000000 --out "$WORK/run"
L="$WORK/run/logs"
check "the system runs" wait_for 60 grep -q "running" "$L/sim.log"
sleep 5
before=$(rate_over 20)
"$TOPIC" bw "rt/$NS/learner/transitions" --duration 5 | tail -1
echo "before the stall: $before env steps/s"
CYCLONEDDS_URI="$CYCLONEDDS_URI,<Discovery><LeaseDuration>20s</LeaseDuration></Discovery>" \
  "$FAULT" stall "$NS" > "$WORK/stall.out" 2>&1 &
STALL=$!
check "the stalled reader receives first" wait_for 20 grep -q "stall: [1-9][0-9]* transitions, [1-9][0-9]* observations, [1-9]" "$WORK/stall.out"
kill -STOP "$STALL"
during=$(rate_over 60)
echo "during the 60 s stall: $during env steps/s"
kill -CONT "$STALL"
sleep 3
tail -1 "$WORK/stall.out"
# Against the rate before and after the stall: a run's rate drifts as it trains (and with the
# machine's load), which a before-only comparison would count against the stall.
after=$(rate_over 20)
echo "after the stall: $after env steps/s"
check "the stall kept >= 80% of the rate ($during vs $before before, $after after)" \
  awk -v d="$during" -v b="$before" -v a="$after" 'BEGIN { exit !(d >= 0.8 * (b + a) / 2) }'
check "no process exited or restarted" test "$(grep -c "exited\|restarting" "$WORK/train.out")" = 0
check "the simulator skipped no write (write_failures $(status sim write_failures))" test "$(status sim write_failures)" = 0
check "the learner skipped no write" test "$(status learner write_failures)" = 0
kill -INT "$STALL"
kill -INT "$TRAIN"; wait "$TRAIN"
rc=$?
check "SIGINT: train.sh exits 0 (got $rc)" test "$rc" = 0
# Every transition reached the learner: it drops (and counts) any episode with a hole, and only
# the episodes in flight at SIGINT may be short.
sim_steps=$(sim_steps "$WORK/run" stopped)
received=$(learner_transitions "$WORK/run")
check "the learner dropped no episode" grep -q " 0 episodes dropped" "$L/learner.log"
check "the learner received every transition but the last episodes' ($received of $sim_steps)" \
  test $(( ${sim_steps:-0} - ${received:-0} )) -ge 0 -a $(( ${sim_steps:-0} - ${received:-0} )) -le 52
