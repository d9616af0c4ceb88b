# Bad input to every program that reads a configuration or a run folder: each mistake is one
# line on stderr naming the file (or option) and the reason, exit 2, and no C++ stack trace.
# Real processes on a real run folder, damaged in every way a user meets: a directory, an empty
# file or a duplicated key as --config; a truncated, empty, foreign or alien checkpoint.pt; a
# journal.bin that is not one; a truncated or foreign model.rdhw; a missing config.yaml; a
# malformed log.csv.
set -uo pipefail
BUILD="$1" SRC="$2"
# The DDS processes (learner_node, agent_node) get a private network namespace when possible.
if [[ -z "${RDH_TEST_NETNS:-}" && "$(id -u)" == 0 ]] && command -v unshare >/dev/null && unshare -n true 2>/dev/null; then
  export RDH_TEST_NETNS=1
  exec unshare -n bash -c 'ip link set lo up && exec bash "$0" "$@"' "$0" "$@"
fi
export CYCLONEDDS_URI="file://$SRC/config/cyclonedds.xml" ROS_DOMAIN_ID=$(( (RANDOM % 200) + 10 ))
N="$BUILD/nodes"
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT
failures=0 passed=0
# expect2 NAME PATTERN COMMAND...: exit 2, stderr matches PATTERN, at most two lines (the error
# and the --verbose hint), no LibTorch frames.
expect2() {
  local name="$1" pattern="$2"; shift 2
  "$@" >"$WORK/out" 2>"$WORK/err" </dev/null
  local rc=$? lines
  lines=$(wc -l <"$WORK/err")
  if [[ $rc == 2 ]] && grep -Eq -- "$pattern" "$WORK/err" && ((lines <= 2)) && ! grep -q "frame #" "$WORK/err"; then
    echo "ok: $name"; passed=$((passed + 1))
  else
    echo "FAIL: $name (exit $rc, $lines lines; want exit 2 and /$pattern/):"; sed 's/^/    /' "$WORK/err" | head -8
    failures=$((failures + 1))
  fi
}
SMALL=(--set learner.t_max=60 --set learner.batch_size=2 --set learner.eval_interval=50
       --set learner.eval_episodes=1)

# Two small finished runs: COMIX (MLP utility) and IDDPG (actor), each with every file.
"$N/rdh_train" --config "$SRC/config/cn3_comix.yaml" --out "$WORK/comix" "${SMALL[@]}" >"$WORK/train1.log" 2>&1 &&
  "$N/rdh_train" --config "$SRC/config/cn3_iddpg.yaml" --out "$WORK/iddpg" "${SMALL[@]}" >"$WORK/train2.log" 2>&1 ||
  { echo "FAIL: could not train the fixture runs"; tail "$WORK"/train*.log; exit 1; }
damaged() {  # NAME: a copy of the COMIX run to damage
  rm -rf "$WORK/$1"; cp -r "$WORK/comix" "$WORK/$1"; echo "$WORK/$1"
}

# --config
mkdir -p "$WORK/dir.yaml"; : >"$WORK/empty.yaml"
printf 'sim:\n  num_agents: 3\n  num_agents: 5\n' >"$WORK/dup.yaml"
expect2 "--config a directory" "config error: --config $WORK/dir.yaml: is a directory" \
  "$N/rdh_train" --config "$WORK/dir.yaml" --out "$WORK/x1"
expect2 "--config a device" "config error: --config /dev/null: is not a regular file" \
  "$N/rdh_train" --config /dev/null --out "$WORK/x2"
expect2 "--config an empty file" "config error: $WORK/empty.yaml: the configuration is empty" \
  "$N/rdh_train" --config "$WORK/empty.yaml" --out "$WORK/x3"
expect2 "--config with a key twice" "config error: $WORK/dup.yaml: key sim.num_agents appears twice \(lines 2 and 3\)" \
  "$N/rdh_train" --config "$WORK/dup.yaml" --out "$WORK/x4"
expect2 "learner_node --config with a key twice" "key sim.num_agents appears twice" \
  "$N/learner_node" --config "$WORK/dup.yaml" --out "$WORK/x5"
expect2 "rdh_rollout --config a directory" "config" "$N/rdh_rollout" --config "$WORK/dir.yaml"
expect2 "--out a file" "config error: --out $WORK/empty.yaml: is a file, not a folder" \
  "$N/rdh_train" --config "$SRC/config/cn3_comix.yaml" --out "$WORK/empty.yaml"
expect2 "--out already holding a run" "error: --out $WORK/comix: already holds a run \\(log.csv\\); use --resume" \
  "$N/rdh_train" --config "$SRC/config/cn3_comix.yaml" --out "$WORK/comix"
check_nothing_created() { test ! -e "$WORK/x1" -a ! -e "$WORK/x3" -a ! -e "$WORK/x4"; }
if check_nothing_created; then echo "ok: no run folder was created"; passed=$((passed + 1)); else echo "FAIL: a run folder was created"; failures=$((failures + 1)); fi

# --resume
expect2 "--resume a missing folder" "config error: --resume $WORK/nowhere: no such folder" \
  "$N/rdh_train" --resume "$WORK/nowhere"
mkdir -p "$WORK/notarun"
expect2 "--resume a folder without config.yaml" "error: --resume $WORK/notarun: not a run folder" \
  "$N/rdh_train" --resume "$WORK/notarun"

# checkpoint.pt, for both programs that resume
d=$(damaged cut); head -c 3000 "$WORK/comix/checkpoint.pt" >"$d/checkpoint.pt"
for prog in rdh_train learner_node; do
  expect2 "$prog: truncated checkpoint" "^error: $d/checkpoint.pt: is truncated or damaged \([0-9]+ bytes" \
    "$N/$prog" --resume "$d" --set learner.t_max=120
done
d=$(damaged empty); : >"$d/checkpoint.pt"
expect2 "empty checkpoint" "^error: $d/checkpoint.pt: is empty \(0 bytes\)" "$N/rdh_train" --resume "$d" --set learner.t_max=120
d=$(damaged text); cp "$d/config.yaml" "$d/checkpoint.pt"
expect2 "not a checkpoint" "^error: $d/checkpoint.pt: is not a checkpoint" "$N/rdh_train" --resume "$d" --set learner.t_max=120
d=$(damaged foreign); cp "$WORK/iddpg/checkpoint.pt" "$d/checkpoint.pt"
for prog in rdh_train learner_node; do
  expect2 "$prog: another algorithm's checkpoint" "^error: $d/checkpoint.pt: (lacks a tensor this run needs|was written for another network)" \
    "$N/$prog" --resume "$d" --set learner.t_max=120
done
"$N/rdh_train" --resume "$d" --set learner.t_max=120 --verbose >/dev/null 2>"$WORK/verbose.err"
if grep -q "^  detail: " "$WORK/verbose.err"; then echo "ok: --verbose adds LibTorch's message"; passed=$((passed + 1)); else echo "FAIL: --verbose"; cat "$WORK/verbose.err"; failures=$((failures + 1)); fi
d=$(damaged gone); rm "$d/checkpoint.pt"
expect2 "no checkpoint" "^error: $d/checkpoint.pt: no checkpoint to resume from" "$N/rdh_train" --resume "$d" --set learner.t_max=120

# journal.bin, which the DDS learner replays on resume
d=$(damaged journal); cp "$d/config.yaml" "$d/journal.bin"
expect2 "learner_node: not a journal" "^error: $d/journal.bin: is not an episode journal" \
  "$N/learner_node" --resume "$d" --set learner.t_max=120

# model.rdhw, for rdh_evaluate and agent_node --model
d=$(damaged model_cut); head -c 500 "$WORK/comix/model.rdhw" >"$d/model.rdhw"
expect2 "rdh_evaluate: truncated model" "^error: $d/model.rdhw: weights blob truncated" "$N/rdh_evaluate" "$d" --episodes 1
expect2 "agent_node: truncated model" "^error: $d/model.rdhw: weights blob truncated" \
  "$N/agent_node" --config "$d/config.yaml" --agent 0 --model "$d/model.rdhw"
d=$(damaged model_foreign); cp "$WORK/iddpg/model.rdhw" "$d/model.rdhw"
expect2 "rdh_evaluate: another network's model" "^error: $d/model.rdhw: weights blob is for another architecture" \
  "$N/rdh_evaluate" "$d" --episodes 1
expect2 "agent_node: a missing model" "^error: $WORK/none.rdhw: no such model file" \
  "$N/agent_node" --config "$d/config.yaml" --agent 0 --model "$WORK/none.rdhw"
d=$(damaged noconfig); rm "$d/config.yaml"
expect2 "rdh_evaluate: no config.yaml" "config error: configuration file $d/config.yaml: no such file" "$N/rdh_evaluate" "$d"
expect2 "rdh_evaluate: not a folder" "Directory does not exist|does not exist" "$N/rdh_evaluate" "$WORK/nowhere"

# log.csv and config.yaml, for rdh_report
d=$(damaged badlog); sed -i '3s/^[0-9]*,/x,/' "$d/log.csv"
expect2 "rdh_report: malformed log" "^error: $d/log.csv:3: column env_steps" "$N/rdh_report" --no-plots --out "$WORK/rep" "$d"
d=$(damaged dupconfig); printf 'seed: 1\n' >>"$d/config.yaml"
expect2 "rdh_report: a key twice in config.yaml" "config error: $d/config.yaml: key seed appears twice" \
  "$N/rdh_report" --no-plots --out "$WORK/rep" "$d"
expect2 "rdh_report: no runs" "^error: no run folders" "$N/rdh_report" --no-plots --out "$WORK/rep" "$WORK/notarun"

# The undamaged runs still work: the checks above refused only what was wrong.
"$N/rdh_evaluate" "$WORK/comix" --episodes 1 --out - >/dev/null 2>"$WORK/err" &&
  "$N/rdh_train" --resume "$WORK/comix" --set learner.t_max=80 >/dev/null 2>>"$WORK/err"
if [[ $? == 0 ]]; then echo "ok: the intact run evaluates and resumes"; passed=$((passed + 1)); else echo "FAIL: intact run"; cat "$WORK/err"; failures=$((failures + 1)); fi

echo "$passed passed, $failures failed"
((failures == 0))
