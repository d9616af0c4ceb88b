# The restart policy of train.sh and evaluate.sh (dds_env.sh): a process that dies after running a
# while is restarted, so 8 kills of one agent over a run (about one every 6 s, never 5 within the
# 20 s window given here) leave it training; a process that dies right at its start is a crash
# loop, and 5 such starts in a row stop the run, naming the role and its log; a bad option is
# refused before anything starts.
source "$(dirname "$0")/lib.sh"
cd "$SRC"
start_train "${SMALL[@]}" --start-secs 1 --restart-window 20 --set learner.t_max=1000000 --out "$WORK/run"
L="$WORK/run/logs"
check "all 3 agents join and the simulator runs" wait_for 120 grep -q "running: 3 agents" "$L/sim.log"
agent0() { pgrep -f "agent_node.*runtime.namespace=$NS.*--agent 0$"; }
for i in 1 2 3 4 5 6 7 8; do
  wait_for 60 bash -c "pgrep -f 'agent_node.*runtime.namespace=$NS.*--agent 0\$' >/dev/null" ||
    fail "agent_0 is not running before kill $i"
  sleep 3  # past --start-secs: it ran a while
  kill -KILL "$(agent0)" 2>/dev/null
  wait_for 30 at_least "$i" "$WORK/train.out" "restarting agent_0" || fail "agent_0 not restarted after kill $i"
done
check "8 kills of agent_0, 8 restarts ($(grep -c "restarting agent_0" "$WORK/train.out"))" \
  test "$(grep -c "restarting agent_0" "$WORK/train.out")" = 8
last_word() { grep -E "agent_0 (joined|lost)" "$L/sim.log" | tail -1 | grep -q joined; }
check "agent_0 rejoins after the last (the simulator's last word on it: joined)" wait_for 60 last_word
s1=$(status sim env_steps); sleep 3; s2=$(status sim env_steps)
check "the run goes on ($s1 -> $s2 env steps)" test "${s2:-0}" -gt "${s1:-0}"
check "train.sh is still running" kill -0 "$TRAIN"
kill -INT "$TRAIN"; wait "$TRAIN"; rc=$?
check "SIGINT: train.sh exits 0 (got $rc)" test "$rc" = 0

# A crash loop: a build whose agent_node for agent 0 dies at once (the others are the real one).
mkdir -p "$WORK/crash/nodes"
real="$(cd "$NODES" && pwd)"
for f in "$real"/*; do ln -s "$f" "$WORK/crash/nodes/$(basename "$f")"; done
rm "$WORK/crash/nodes/agent_node"
cat > "$WORK/crash/nodes/agent_node" <<SH
#!/bin/bash
for a in "\$@"; do [[ "\$prev" == --agent && "\$a" == 0 ]] && { echo "agent 0: crashing at start" >&2; exit 1; }; prev="\$a"; done
exec "$real/agent_node" "\$@"
SH
chmod +x "$WORK/crash/nodes/agent_node"
start=$SECONDS
RDH_BUILD_DIR="$WORK/crash" train_within 150 "${SMALL[@]}" --set learner.t_max=1000000 \
  --out "$WORK/loop" > "$WORK/loop.out" 2>&1
rc=$?
cat "$WORK/loop.out"
check "a crash loop stops train.sh with exit 1 (got $rc, after $((SECONDS - start)) s)" test "$rc" = 1
check "... after 5 failed starts, 4 restarts between them ($(grep -c "restarting agent_0" "$WORK/loop.out"))" \
  test "$(grep -c "restarting agent_0" "$WORK/loop.out")" = 4
check "... saying so, with the role and its log" \
  grep -q "agent_0 died within 10 s of starting 5 times in a row (a crash loop; log: $WORK/loop/logs/agent_0.log); stopping the run" "$WORK/loop.out"
check "... and leaving no process" wait_for 20 none_left

# evaluate.sh supervises the same way: the trained run, agent 0 crashing at start.
RDH_BUILD_DIR="$WORK/crash" timeout 150 "$SRC/launch_scripts/evaluate.sh" "$WORK/run" --episodes 2 \
  --set "runtime.namespace=$NS" --restart-limit 3 > "$WORK/eval.out" 2>&1
rc=$?
cat "$WORK/eval.out"
check "evaluate.sh: a crash loop stops it with exit 1 (got $rc), after --restart-limit 3 starts" \
  bash -c "test $rc = 1 && grep -q 'agent_0 died within 10 s of starting 3 times in a row' '$WORK/eval.out'"
check "evaluate.sh: no process left" wait_for 20 none_left
RDH_BUILD_DIR="$WORK/crash" "$SRC/launch_scripts/evaluate.sh" "$WORK/run" --restart-limit 0 > "$WORK/bad.out" 2>&1
rc=$?
check "a bad --restart-limit is refused with exit 2 (got $rc)" \
  bash -c "test $rc = 2 && grep -q 'restart-limit must be an integer >= 1' '$WORK/bad.out'"
