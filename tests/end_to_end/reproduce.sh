# reproduce.sh end to end on a tiny budget: runs every task x algorithm x seed two at a time,
# writes the report with its PNGs, skips finished runs when rerun, resumes them to a larger
# budget, and refuses a bad preset or --set before starting anything.
set -uo pipefail
BUILD="$1" SRC="$2"
export RDH_SKIP_SETUP=1 RDH_BUILD_DIR="$BUILD"
WORK="$(mktemp -d)"
trap 'pkill -INT -f "$WORK"; rm -rf "$WORK"' EXIT  # a failed check leaves no trainer behind
fail() { echo "FAIL: $*"; tail -20 "$WORK"/*.out 2>/dev/null; exit 1; }
check() { local what="$1"; shift; if "$@"; then echo "ok: $what"; else fail "$what"; fi; }
SMALL=(--tasks cn3 --algs "comix iddpg" --seeds "0 1" --jobs 2 --eval-episodes 2 --out "$WORK/out"
       --set learner.batch_size=2 --set learner.eval_interval=50 --set learner.eval_episodes=2)
R="$SRC/launch_scripts/reproduce.sh"
source "$(dirname "${BASH_SOURCE[0]}")/wait_for.sh"
gone() { ! kill -0 "$1" 2>/dev/null; }  # gone PID: for wait_for
# ended_within SECONDS PID: true if the background script PID ends within SECONDS; its exit
# status is then in $rc.
ended_within() {
  wait_for "$1" gone "$2" || return 1
  wait "$2"
  rc=$?
}

"$R" "${SMALL[@]}" --steps 100 > "$WORK/first.out" 2>&1
check "first pass exits 0" test $? = 0
check "four runs done" test "$(grep -c '^done ' "$WORK/first.out")" = 4
for d in cn3_comix/seed0 cn3_comix/seed1 cn3_iddpg/seed0 cn3_iddpg/seed1; do
  check "$d: model, log, rotation table, budget marker" test -s "$WORK/out/$d/model.rdhw" -a \
    -s "$WORK/out/$d/log.csv" -a -s "$WORK/out/$d/rotation.tsv" -a "$(cat "$WORK/out/$d/done")" = 100
  check "$d: the last evaluation is at the budget" test "$(tail -n 1 "$WORK/out/$d/log.csv" | cut -d, -f1)" = 100
done
check "the seeds differ" test "$(tail -n 1 "$WORK/out/cn3_comix/seed0/log.csv" | cut -d, -f3)" != \
  "$(tail -n 1 "$WORK/out/cn3_comix/seed1/log.csv" | cut -d, -f3)"
check "report with both algorithms of cn3" grep -q "^| cn3 | .*(n=2).*(n=2)" "$WORK/out/report/report.md"
check "every run has a drawn episode" test -s "$WORK/out/cn3_comix/seed0/episode.svg" -a -s "$WORK/out/cn3_iddpg/seed1/episode.svg"
check "the report embeds one episode of cn3" test -s "$WORK/out/report/episode_cn3.svg" -a \
  "$(grep -c '](episode_cn3.svg)' "$WORK/out/report/report.md")" = 1
check "curve PNG" bash -c "head -c 8 '$WORK/out/report/curves_cn3.png' | od -An -tx1 | grep -q '89 50 4e 47 0d 0a 1a 0a'"

"$R" "${SMALL[@]}" --steps 100 > "$WORK/second.out" 2>&1
check "second pass exits 0" test $? = 0
check "second pass skips all four" test "$(grep -c '^skip ' "$WORK/second.out")" = 4

"$R" "${SMALL[@]}" --steps 150 > "$WORK/third.out" 2>&1
check "larger budget exits 0" test $? = 0
check "the runs resume from their checkpoints" grep -q "^resuming" "$WORK/out/cn3_iddpg/seed1/train.log"
check "and reach the new budget" test "$(tail -n 1 "$WORK/out/cn3_iddpg/seed1/log.csv" | cut -d, -f1)" = 150

# --status: where each run of a plan stands, from the run folders alone.
"$R" "${SMALL[@]}" --steps 150 --status > "$WORK/status.out" 2>&1
check "--status exits 0" test $? = 0
check "all four runs done" grep -q "^reproduce: 4 of 4 runs done" "$WORK/status.out"
"$R" "${SMALL[@]}" --seeds "0 1 2" --steps 300 --status > "$WORK/status2.out" 2>&1
check "a larger budget: the runs stand at 150" \
  test "$(grep -c "^cn3  [a-z]* *seed [01] *at 150  *150/300 env steps" "$WORK/status2.out")" = 4
check "seed 2 not started" test "$(grep -c "seed 2 *not started" "$WORK/status2.out")" = 2
check "an estimate of the time left" \
  grep -q "^reproduce: 0 of 6 runs done, 4 started, 2 not started; .* h left at 2 at a time$" "$WORK/status2.out"
check "and nothing was run" test ! -e "$WORK/out/cn3_comix/seed2"

# --list: one command per run; the listed commands, run one by one from the repository root,
# leave the same run folders as one invocation (the comix seed-0 log above, row for row).
"$R" "${SMALL[@]}" --algs "comix rdhnet_relative" --steps 100 --list > "$WORK/list.out" 2>&1
check "--list exits 0" test $? = 0
check "one command per run" test "$(wc -l < "$WORK/list.out")" = 4
check "each self-contained" test "$(grep -c -- "--tasks cn3 --algs [a-z_]* --seeds [01] --steps 100 .*--no-report$" "$WORK/list.out")" = 4
check "the input variant is its own algorithm" grep -q -- "--algs rdhnet_relative --seeds 1" "$WORK/list.out"
sed -i "s|--out [^ ]*|--out $WORK/listed|" "$WORK/list.out"
(cd "$SRC" && head -n 1 "$WORK/list.out" | bash) > "$WORK/listed.out" 2>&1
check "a listed command runs its one run" test $? = 0 -a "$(cat "$WORK/listed/cn3_comix/seed0/done" 2>/dev/null)" = 100
check "and writes no report" test ! -e "$WORK/listed/report"
check "the same log as the batch run" cmp -s <(cut -d, -f1-8 "$WORK/listed/cn3_comix/seed0/log.csv") \
  <(cut -d, -f1-8 "$WORK/out/cn3_comix/seed0/log.csv" | head -n "$(wc -l < "$WORK/listed/cn3_comix/seed0/log.csv")")

"$R" --tasks cn3 --algs bogus --out "$WORK/bad" > "$WORK/bad.out" 2>&1
check "an unknown algorithm is refused (exit 2)" test $? = 2
check "naming the missing preset" grep -q "no preset .*cn3_bogus.yaml" "$WORK/bad.out"
"$R" --tasks cn3 --algs comix --seeds 0 --set learner.gamma=7 --out "$WORK/bad2" > "$WORK/bad2.out" 2>&1
check "a bad --set is refused (exit 2)" test $? = 2
check "naming the key" grep -q "learner.gamma" "$WORK/bad2.out"
check "before any run started" test ! -e "$WORK/bad2/cn3_comix"
# The check sees each algorithm's own input variant: a --set that needs rdhnet_relative's input
# is refused for the default row and accepted for the variant.
"$R" --tasks cn3 --algs "rdhnet_relative rdhnet" --seeds 0 --set policy.static_velocity_scale=0.5 \
  --out "$WORK/bad3" > "$WORK/bad3.out" 2>&1
check "a --set the default input refuses (exit 2)" test $? = 2
check "naming the run and the key" grep -q "cn3 rdhnet:" "$WORK/bad3.out"
check "no run started" test ! -e "$WORK/bad3/cn3_rdhnet_relative"
"$R" --tasks cn3 --algs rdhnet_relative --seeds 0 --steps 25 --eval-episodes 1 \
  --set policy.static_velocity_scale=0.5 --set learner.eval_episodes=1 --no-report \
  --out "$WORK/variant" > "$WORK/variant.out" 2>&1
check "the same --set with the variant runs" test $? = 0
check "with its input and scale" grep -q "static_velocity_scale: 0.5" \
  "$WORK/variant/cn3_rdhnet_relative/seed0/config.yaml"

# RDHNet's actor is an algorithm of its own (its preset), a row of its own in the report, and its
# actions stay in the unit disk (bench/action_stats.sh, on these runs and the MLP ones above).
"$R" --tasks cn3 --algs iddpg_rdhnet --seeds 0 --steps 50 --eval-episodes 1 --set learner.batch_size=2 \
  --set learner.eval_interval=25 --set learner.eval_episodes=1 --out "$WORK/actor" > "$WORK/actor.out" 2>&1
check "RDHNet's actor runs" test $? = 0 -a "$(cat "$WORK/actor/cn3_iddpg_rdhnet/seed0/done" 2>/dev/null)" = 50
check "as its own row" grep -q "^| task | IDDPG (RDHNet actor) |$" "$WORK/actor/report/report.md"
"$SRC/bench/action_stats.sh" --episodes 2 "$WORK/actor" "$WORK/out" > "$WORK/stats.out" 2>&1
check "action_stats.sh exits 0" test $? = 0
check "one row per run" test "$(grep -c $'^/.*/seed[01]\t' "$WORK/stats.out")" = 5
check "per algorithm the runs counted" grep -q $'^cn3_iddpg\t2\t' "$WORK/stats.out"
check "RDHNet's actor inside the unit disk, never at a corner of the box" \
  awk -F'\t' '$1 ~ /cn3_iddpg_rdhnet\/seed/ { n++; if ($2 < 0 || $2 > 1.0005 || $3 != 0) bad = 1 } END { exit !(n == 1 && !bad) }' "$WORK/stats.out"
check "every run's shares and heading sectors in range" \
  awk -F'\t' '$1 ~ /\/seed[01]$/ { n++; if ($3 < 0 || $3 > 100 || $4 < 0 || $4 > 100 || $5 !~ /^[0-9]+$/ || $5 > 16) bad = 1 } END { exit !(n == 5 && !bad) }' "$WORK/stats.out"
check "the MLP actors' inside the box" \
  awk -F'\t' '$1 ~ /cn3_(comix|iddpg)\/seed/ { n++; if ($2 < 0 || $2 > 1.4143) bad = 1 } END { exit !(n == 4 && !bad) }' "$WORK/stats.out"
check "each row ends with its run's env steps" \
  awk -F'\t' '$1 ~ /\/seed[01]$/ { n++; if ($8 != ($1 ~ /cn3_iddpg_rdhnet/ ? 50 : 150)) bad = 1 } END { exit !(n == 5 && !bad) }' "$WORK/stats.out"
# Only runs at the budget, and never one being trained (a held run.lock: its model is not final).
exec {held}>> "$WORK/out/cn3_comix/seed0/run.lock"  # this shell holds it, as a trainer would
check "the test holds a run's lock" flock -n "$held"
"$SRC/bench/action_stats.sh" --episodes 2 --budget 100 "$WORK/actor" "$WORK/out" > "$WORK/stats_budget.out" 2> "$WORK/stats_budget.err"
check "--budget exits 0" test $? = 0
check "three rows: the short run and the one being trained left out" \
  test "$(grep -c $'^/.*/seed[01]\t' "$WORK/stats_budget.out")" = 3
check "the short one named" grep -q "left out .*/cn3_iddpg_rdhnet/seed0 (at 50 of 100 env steps)" "$WORK/stats_budget.err"
check "the held one named" grep -q "left out .*/cn3_comix/seed0 (pid [0-9]* is training it)" "$WORK/stats_budget.err"
exec {held}>&-
"$SRC/bench/action_stats.sh" --budget 1000 "$WORK/actor" > "$WORK/stats_none.out" 2>&1
check "nothing left: exit 1, said" test $? = 1 -a -n "$(grep "every run under $WORK/actor was left out" "$WORK/stats_none.out")"
"$SRC/bench/action_stats.sh" "$WORK/nowhere" > "$WORK/stats_bad.out" 2>&1
check "a missing folder is refused (exit 2)" test $? = 2 -a -n "$(grep "no folder $WORK/nowhere" "$WORK/stats_bad.out")"

# A signal stops every run with a checkpoint, and the script exits 130 once they have.
set -m
"$R" --tasks cn3 --algs comix --seeds "0 1" --steps 1000000 --out "$WORK/long" > "$WORK/long.out" 2>&1 &
pid=$!
set +m
wait_for 20 grep -qs "^training" "$WORK/long/cn3_comix/seed1/train.log"
sleep 2
# A second instance on an overlapping plan, or a --resume by hand, leaves a run being trained alone.
trainer="$(pgrep -f "rdh_train .*$WORK/long/cn3_comix/seed0( |$)" | head -n 1)"
"$R" --tasks cn3 --algs comix --seeds 0 --steps 1000000 --no-report --out "$WORK/long" > "$WORK/busy.out" 2>&1
check "a second instance on the same run exits 1" test $? = 1
check "saying who trains it" grep -q "^busy  cn3 comix seed 0 (pid $trainer is training it; left to it)$" "$WORK/busy.out"
check "and that it is not done" grep -q "^reproduce: 1 run(s) not done (failed or busy)$" "$WORK/busy.out"
"$BUILD/nodes/rdh_train" --resume "$WORK/long/cn3_comix/seed0" > "$WORK/resume_busy.out" 2>&1
check "rdh_train --resume of it is refused (exit 2)" test $? = 2
check "naming the folder and the trainer" \
  grep -q "$WORK/long/cn3_comix/seed0: pid $trainer is training this run" "$WORK/resume_busy.out"
check "the running run goes on, untouched" pgrep -f "rdh_train .*$WORK/long/cn3_comix/seed0( |$)" > /dev/null
check "(its log never resumed)" bash -c "! grep -q '^resuming' '$WORK/long/cn3_comix/seed0/train.log'"
"$R" --tasks cn3 --algs comix --seeds "0 1" --steps 1000000 --out "$WORK/long" --status > "$WORK/busy_status.out" 2>&1
check "--status shows both running" test "$(grep -c ', running ' "$WORK/busy_status.out")" = 2
kill -TERM "$pid"
wait "$pid"
rc=$?
check "stopped: exit 130 (got $rc)" test "$rc" = 130
check "both runs report their stop" test "$(grep -c '^stop  cn3 comix seed [01] at [0-9]* env steps' "$WORK/long.out")" = 2
check "and keep a checkpoint" test -s "$WORK/long/cn3_comix/seed0/checkpoint.pt" -a -s "$WORK/long/cn3_comix/seed1/checkpoint.pt"
check "no run left" test -z "$(pgrep -f "$WORK/long" || true)"

# A campaign in the background without job control (nohup setsid ... &), where a signal to one
# run's own shell (a kill by pid, pkill -f reproduce.sh) used to kill that shell alone: its
# trainer went on orphaned and the script started the next run beside it.
setsid "$R" --tasks cn3 --algs comix --seeds "0 1" --steps 1000000 --jobs 1 --no-report \
  --out "$WORK/bg" > "$WORK/bg.out" 2>&1 < /dev/null &
pid=$!
wait_for 20 grep -qs "^training" "$WORK/bg/cn3_comix/seed0/train.log"
trainer="$(pgrep -f "rdh_train .*$WORK/bg/cn3_comix/seed0( |$)" | head -n 1)"
check "the run is training" test -n "$trainer"
shell="$(ps -o ppid= -p "$trainer" | tr -d ' ')"
check "under a shell of its own" test -n "$shell" -a "$shell" != "$pid"
kill -TERM "$shell"
check "the script ends within 30 s" ended_within 30 "$pid"
check "a signal to the run's shell stops the campaign: exit 130 (got $rc)" test "$rc" = 130
check "the run reports its stop" grep -q '^stop  cn3 comix seed 0 at [0-9]* env steps' "$WORK/bg.out"
check "with a checkpoint" test -s "$WORK/bg/cn3_comix/seed0/checkpoint.pt"
check "no next run started" test ! -e "$WORK/bg/cn3_comix/seed1"
check "no trainer left" test -z "$(pgrep -f "$WORK/bg" || true)"

# The same signal during a run's evaluation stops the evaluation at once (it used to reach the
# script only when rdh_evaluate ended); a rerun evaluates the run without training it again.
EVAL=(--tasks cn3 --algs comix --seeds 0 --steps 100 --jobs 1 --no-report --out "$WORK/ev"
      --set learner.batch_size=2 --set learner.eval_interval=50 --set learner.eval_episodes=2)
setsid "$R" "${EVAL[@]}" --eval-episodes 100000 > "$WORK/ev.out" 2>&1 < /dev/null &
pid=$!
wait_for 30 pgrep -f "rdh_evaluate $WORK/ev/" > /dev/null
evaluator="$(pgrep -f "rdh_evaluate $WORK/ev/" | head -n 1)"
check "the run is being evaluated" test -n "$evaluator"
kill -TERM "$(ps -o ppid= -p "$evaluator" | tr -d ' ')"
check "the script ends within 10 s" ended_within 10 "$pid"
check "stopped in the evaluation: exit 130 (got $rc)" test "$rc" = 130
check "saying so" grep -q '^stop  cn3 comix seed 0 in its evaluation (trained to 100 env steps; rerun to evaluate)$' "$WORK/ev.out"
check "not done, no evaluator left" test ! -e "$WORK/ev/cn3_comix/seed0/done" -a -z "$(pgrep -f "$WORK/ev/" || true)"
rows="$(wc -l < "$WORK/ev/cn3_comix/seed0/log.csv")"
"$R" "${EVAL[@]}" --eval-episodes 2 > "$WORK/ev2.out" 2>&1
check "the rerun exits 0" test $? = 0
check "and evaluates the run" test -s "$WORK/ev/cn3_comix/seed0/rotation.tsv" -a "$(cat "$WORK/ev/cn3_comix/seed0/done")" = 100
check "without training it again ($rows log rows)" test "$(wc -l < "$WORK/ev/cn3_comix/seed0/log.csv")" = "$rows"

# A run claimed by another reproduce.sh whose trainer has not yet taken run.lock (the second
# between the check and the trainer's start) is left to it, and its folder is not cleared.
mkdir -p "$WORK/claimed/.claims" "$WORK/claimed/cn3_comix/seed0"
echo keep > "$WORK/claimed/cn3_comix/seed0/marker"
exec {claim}>> "$WORK/claimed/.claims/cn3_comix_seed0.lock"
flock -n "$claim"
"$R" --tasks cn3 --algs comix --seeds 0 --steps 1000 --no-report --out "$WORK/claimed" > "$WORK/claimed.out" 2>&1
check "a claimed run is busy: exit 1" test $? = 1
check "left to the other instance" grep -q "^busy  cn3 comix seed 0 (another reproduce.sh is training it; left to it)$" "$WORK/claimed.out"
check "its folder untouched" test "$(cat "$WORK/claimed/cn3_comix/seed0/marker")" = keep
exec {claim}>&-
