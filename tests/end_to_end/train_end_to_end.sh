# The real train.sh for a small budget: every transition reaches the learner, the agents end on a
# newer weights version than the first, the final test at t_max is logged off the evaluation
# schedule (as the in-process trainer logs it), the run folder is complete, and nothing is left
# running.
# evaluate.sh on the result. Then a long run stopped with SIGINT: exit 0 within seconds, a checkpoint, no process left.
source "$(dirname "$0")/lib.sh"
cd "$SRC"
train_within 150 "${SMALL[@]}" --set learner.t_max=500 --set learner.eval_interval=200 \
  --out "$WORK/run" > "$WORK/train.out" 2>&1
rc=$?
check "train.sh exits 0 (got $rc)" test "$rc" = 0
check_trained "$WORK/run" 500 4
rows=$(cut -d, -f1 "$WORK/run/log.csv" | tail -n +2 | paste -sd' ')
check "evaluations at 0, 200, 400 and the final test at 500 (got $rows)" test "$rows" = "0 200 400 500"
out=$("$SRC/launch_scripts/train.sh" "${SMALL[@]}" --out "$WORK/run" 2>&1); rc=$?
check "train.sh --out a folder holding a run: exit 2 (got $rc), one line saying so ($out)" \
  test "$rc" = 2 -a "$(grep -c "already holds a run (log.csv); use --resume" <<<"$out")" = 1
check "... before any process started" none_left
wall() { tail -n1 "$WORK/run/log.csv" | awk -F, '{print $NF}'; }  # the last row's wall_time
before=$(wall)
train_within 150 "${SMALL[@]}" --resume "$WORK/run" > "$WORK/resume.out" 2>&1
rc=$?
rows=$(cut -d, -f1 "$WORK/run/log.csv" | tail -n +2 | paste -sd' ') after=$(wall)
check "resumed at t_max: train.sh exits 0 (got $rc)" test "$rc" = 0
check "resumed at t_max: the final test is redone in its own row (got $rows)" test "$rows" = "0 200 400 500"
check "resumed at t_max: the row is the new test (wall time $before -> $after s)" \
  awk -v a="$before" -v b="$after" 'BEGIN { exit !(b > a) }'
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
