# A short soak (bench/soak.sh): every role of a training run SIGKILLed in turn, one every 15 s
# for 2 min (each of the 5 killed once or twice). train.sh restarts each; at the end the
# simulator's env steps are the learner's accepted ones plus those it never acknowledged, none
# rejected or dropped, the learner replayed its journal after each of its kills, log.csv has every
# evaluation once, and the run still learns (gradient and env steps grow after the last kill).
source "$(dirname "$0")/lib.sh"
cd "$SRC"
RDH_BUILD_DIR="$BUILD" timeout 400 "$SRC/bench/soak.sh" 2 --interval 15 --rss-every 10 \
  --out "$WORK/soak" --set learner.batch_size=4 --set learner.eval_episodes=2 \
  --set learner.checkpoint_interval=4000 > "$WORK/soak.out" 2>&1
rc=$?
cat "$WORK/soak.out"
check "bench/soak.sh: every check passed (exit $rc)" test "$rc" = 0
kills=$(($(wc -l < "$WORK/soak/kills.tsv") - 1))
check "it killed each of the 5 roles at least once ($kills kills: $(cut -f2 "$WORK/soak/kills.tsv" | tail -n +2 | sort | uniq -c | tr -s ' \n' ' '))" \
  test "$(cut -f2 "$WORK/soak/kills.tsv" | tail -n +2 | sort -u | wc -l)" = 5
check "the summary says no transition was lost" grep -q "^transitions lost: 0 " "$WORK/soak/summary.txt"
check "it sampled every role's RSS" \
  test "$(cut -f2 "$WORK/soak/rss.tsv" | tail -n +2 | sort -u | wc -l)" = 5
