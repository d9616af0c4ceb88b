# No accepted transition lost when the learner dies: the learner SIGKILLed twice between
# checkpoints, each time restarted by train.sh. The restarted learner replays its journal (every
# episode and evaluation its predecessor accepted after the checkpoint), the simulator sends it
# the episodes it had not acknowledged, and at the end the two agree: the learner accepted every
# one of the simulator's t_max env steps, dropped and rejected none, and log.csv has one row per
# evaluation, none missing and none twice.
source "$(dirname "$0")/lib.sh"
cd "$SRC"
T_MAX=15000 EVAL=2500
start_train --config config/cn3_comix.yaml "${SMALL[@]}" --set "learner.t_max=$T_MAX" \
  --set "learner.eval_interval=$EVAL" --set learner.checkpoint_interval=4000 --out "$WORK/run"
L="$WORK/run/logs"
check "the system runs" wait_for 90 grep -q "running: 3 agents" "$L/sim.log"
learner_pid() { pgrep -f "learner_node.*runtime.namespace=$NS"; }
past() { local s; s=$(status learner env_steps); test "${s:-0}" -ge "$1"; }
kills=0
for at in 5500 10500; do
  check "the learner reaches $at env steps" wait_for 120 past "$at"
  before=$(status learner env_steps)
  kill -KILL "$(learner_pid)"
  kills=$((kills + 1))
  check "kill $kills: train.sh restarts the learner with --resume" \
    wait_for 30 at_least "$kills" "$WORK/train.out" "^resuming:"
  check "kill $kills: the restarted learner replays its journal" \
    wait_for 60 at_least "$kills" "$L/learner.log" "journal: replayed [1-9][0-9]* episodes"
  replayed=$(sed -n 's/.*journal: replayed .* at \([0-9]*\) env steps.*/\1/p' "$L/learner.log" | tail -1)
  check "kill $kills: it is back at least where it was ($before -> $replayed env steps)" \
    test "${replayed:-0}" -ge "$before"
done
check "train.sh finishes" wait_for 240 bash -c "! kill -0 $TRAIN 2>/dev/null"
wait "$TRAIN"; rc=$?
check "train.sh exits 0 (got $rc)" test "$rc" = 0
sim=$(sim_steps "$WORK/run")
learner=$(sed -n 's/.*done at \([0-9]*\) env steps:.*/\1/p' "$L/learner.log" | tail -1)
check "the simulator ran its $T_MAX env steps (got '$sim')" test "$sim" = "$T_MAX"
check "the learner accepted all of them (got '$learner')" test "$learner" = "$T_MAX"
check "... none rejected, none dropped" \
  grep -Eq "done at $T_MAX env steps: .* 0 rejected, 0 episodes dropped" "$L/learner.log"
check "the simulator sent unacknowledged episodes again after a restart" \
  grep -q "the learner restarted at episode" "$L/sim.log"
want=$(seq 0 "$EVAL" "$T_MAX" | tr '\n' ' ')
got=$(tail -n +2 "$WORK/run/log.csv" | cut -d, -f1 | tr '\n' ' ')
check "log.csv: one row per evaluation, none missing, none twice ($got)" test "$got" = "$want"
