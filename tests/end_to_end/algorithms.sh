# Every actor-critic baseline and the PI-only ablation over DDS: train.sh for a small budget with
# the task's preset; the agent processes run the actor (or the HPN utility with CEM) they receive
# from the learner, every transition arrives, the agents end on a newer weights version, and the
# run folder's model loads into rdh_evaluate.
source "$(dirname "$0")/lib.sh"
cd "$SRC"
for alg in facmac maddpg iddpg hpn; do
  out="$WORK/run_$alg"
  train_within 120 --config "config/cn3_$alg.yaml" "${SMALL[@]}" --set learner.t_max=250 \
    --set learner.eval_interval=250 --out "$out" > "$WORK/train_$alg.out" 2>&1
  rc=$?
  check "$alg: train.sh exits 0 (got $rc)" test "$rc" = 0
  grep -q "ready: actor/1" "$out/logs/learner.log" && kind=actor || kind=utility
  [[ "$alg" == hpn ]] && want=utility || want=actor
  check "$alg: the learner publishes the $want ($kind)" test "$kind" = "$want"
  check_trained "$out" 250 2 "$alg"
  "$BUILD/nodes/rdh_evaluate" "$out" --episodes 2 > "$WORK/eval_$alg.out" 2>&1
  check "$alg: rdh_evaluate reads the model" grep -q "^rotated_body	2	" "$WORK/eval_$alg.out"
  check "$alg: no process left" test -z "$(leftovers)"
done
