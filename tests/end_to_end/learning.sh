# Learning over DDS matches the in-process trainer within noise: the same preset, seed and budget
# as TrainerLearningTest (COMIX on cn3, 10k env steps, tau 0.05). The DDS run is not
# bit-identical to the in-process one: agents draw their exploration noise from their own
# generators and weights arrive asynchronously (at most runtime.max_episode_lag episodes old), so
# two runs differ by timing alone, as two seeds would. Over 39 runs of this test on a 2 vCPU
# machine the mean of the last 3 tests had a median of -80 (the in-process seeds 0-5: -71 to -83)
# and a tail down to -106.1, with 2 runs below the in-process test's -95; one at -94.4, whose logs
# were read, had missed no action, and its agents ended on the learner's last weights. The bar
# here is -110: the tail passes, and a run that does not learn (about -155 untrained) or learns
# far less cannot.
source "$(dirname "$0")/lib.sh"
cd "$SRC"
train_within 360 --config config/cn3_comix.yaml --set "runtime.namespace=$NS" \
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
check "trained above -110" awk -v t="$trained" 'BEGIN { exit !(t > -110) }'
