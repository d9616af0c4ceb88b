# The real train.sh for a small budget: every transition reaches the learner, the agents end on a
# newer weights version than the first, the run folder is complete, and nothing is left running.
# evaluate.sh on the result. Then a long run stopped with SIGINT: exit 0 within seconds, a checkpoint, no process left.
source "$(dirname "$0")/lib.sh"
cd "$SRC"
train_within 150 "${SMALL[@]}" --set learner.t_max=500 --set learner.eval_interval=250 \
  --out "$WORK/run" > "$WORK/train.out" 2>&1
rc=$?
check "train.sh exits 0 (got $rc)" test "$rc" = 0
check_trained "$WORK/run" 500 3
check "checkpoint written" test -s "$WORK/run/checkpoint.pt"
check "model written" test -s "$WORK/run/model.rdhw"
check "config written" test -s "$WORK/run/config.yaml"
check "no process left after the run" test -z "$(leftovers)"
"$SRC/launch_scripts/evaluate.sh" "$WORK/run" --episodes 2 --set "runtime.namespace=$NS" > "$WORK/evaluate.out" 2>&1
check "evaluate.sh runs the trained model over DDS and prints the mean return" \
  grep -Eq "^mean return over 2 greedy episodes: -?[0-9]" "$WORK/evaluate.out"
check "no process left after the evaluation" test -z "$(leftovers)"

start_train "${SMALL[@]}" --set learner.t_max=1000000 --set learner.eval_interval=250 --out "$WORK/run2"
check "the long run evaluates" wait_for 180 grep -q "steps 250/" "$WORK/train.out"
t0=$(date +%s%N)
kill -INT "$TRAIN"
wait "$TRAIN"
rc=$?
ms=$(( ($(date +%s%N) - t0) / 1000000 ))
echo "SIGINT to exit: $ms ms"
check "SIGINT: train.sh exits 0 (got $rc)" test "$rc" = 0
check "SIGINT: all stopped within 10 s ($ms ms)" test "$ms" -lt 10000
check "SIGINT: no process left" test -z "$(leftovers)"
check "SIGINT: checkpoint left to resume from" test -s "$WORK/run2/checkpoint.pt"
check "SIGINT: the learner stopped cleanly" grep -q "\[learner\] stopped at" "$WORK/run2/logs/learner.log"
