# Learning over DDS matches the in-process trainer within noise: the same preset, seed and budget
# as TrainerLearningTest (RDHNet on cn3, seed 5, 10k env steps, tau 0.05). The DDS run is not
# bit-identical to the in-process one: agents draw their exploration noise from their own
# generators and weights arrive asynchronously (at most runtime.max_episode_lag episodes old), so
# two runs differ by timing alone, as two seeds would. Recorded over seeds 0-9 over DDS
# (bench/results/learning_bars/dds_tau0.05.tsv): the mean of the last 3 tests -67.9 .. -77.9,
# median -70.3 (seed 5: -70.0), as in process (-69.4 .. -78.7). The bar
# is -80, above random play (-82) and below every recorded run, and the run must gain 15 on its
# untrained policy (-127.8 in process for seed 5).
source "$(dirname "$0")/lib.sh"
cd "$SRC"
train_within 360 --config config/cn3.yaml --seed 5 --set "runtime.namespace=$NS" \
  --set learner.t_max=10000 --set learner.tau=0.05 --set learner.eval_interval=1000 \
  --out "$WORK/run" > "$WORK/train.out" 2>&1
rc=$?
check "train.sh exits 0 (got $rc)" test "$rc" = 0
cut -d, -f1,3 "$WORK/run/log.csv"
tests=($(tail -n +2 "$WORK/run/log.csv" | cut -d, -f3))
check "11 evaluations (got ${#tests[@]})" test "${#tests[@]}" = 11
untrained=${tests[0]}
trained=$(awk -v a="${tests[8]}" -v b="${tests[9]}" -v c="${tests[10]}" 'BEGIN { print (a + b + c) / 3 }')
echo "untrained $untrained, trained (mean of the last 3 tests) $trained"
# What a run that learnt less went through: missed actions, the learner's totals, each agent's
# last weights version.
grep -h "done at\|stopped: " "$WORK/run/logs/"*.log
check "trained beats untrained by 15" awk -v t="$trained" -v u="$untrained" 'BEGIN { exit !(t > u + 15) }'
check "trained above -80 (random play: -82)" awk -v t="$trained" 'BEGIN { exit !(t > -80) }'
