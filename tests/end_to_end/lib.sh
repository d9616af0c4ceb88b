# Sourced by the DDS tests: lib.sh BUILD_DIR SOURCE_DIR. Gives each test a private network
# namespace with only loopback when it can (root, unshare, ip), and in any case its own domain
# id and topic namespace, a scratch folder, helpers, and a cleanup that leaves no process behind.
set -uo pipefail
BUILD="$1" SRC="$2"
if [[ -z "${RDH_TEST_NETNS:-}" && "$(id -u)" == 0 ]] && command -v unshare >/dev/null && command -v ip >/dev/null; then
  if unshare -n true 2>/dev/null; then
    export RDH_TEST_NETNS=1
    exec unshare -n bash -c 'ip link set lo up && exec bash "$0" "$@"' "$0" "$@"
  fi
fi
NODES="$BUILD/nodes"
FAULT="$BUILD/tests/rdh_fault"
TOPIC="$NODES/rdh_topic"
export CYCLONEDDS_URI="file://$SRC/config/cyclonedds.xml"
export ROS_DOMAIN_ID=$(( (RANDOM % 200) + 10 ))
export RDH_SKIP_SETUP=1
NS="t$(basename "$0" .sh)_$$"
WORK="$(mktemp -d)"
SMALL=(--set "runtime.namespace=$NS" --set learner.batch_size=4 --set learner.eval_episodes=2)

dump() {
  for f in "$WORK"/*.out "$WORK"/*/logs/*.log; do
    [[ -f "$f" ]] && { echo "==== $f"; tail -25 "$f"; }
  done
}
fail() { echo "FAIL: $*"; dump; exit 1; }
check() { local what="$1"; shift; if "$@"; then echo "ok: $what"; else fail "$what"; fi; }
leftovers() { pgrep -f "runtime.namespace=$NS" || true; }
none_left() { test -z "$(leftovers)"; }  # for wait_for
# Every process naming the namespace: the run's (runtime.namespace=NS) and the test's own tools
# (rdh_fault NS, rdh_topic ... rt/NS/...), which a failed check leaves running otherwise.
cleanup() {
  pkill -INT -f -- "$NS" 2>/dev/null
  sleep 1
  pkill -KILL -f -- "$NS" 2>/dev/null
  rm -rf "$WORK"
}
trap cleanup EXIT
source "$(dirname "${BASH_SOURCE[0]}")/wait_for.sh"
# at_least N FILE PATTERN: the file has at least N lines matching PATTERN (for wait_for).
at_least() { test "$(grep -c -- "$3" "$2" 2>/dev/null)" -ge "$1"; }
# A field of a latched status: status NODE FIELD
status() { "$TOPIC" echo "rt/$NS/$1/status" -n 1 --duration 5 | sed -n "s/^$2: //p" | tr -d "'"; }
# rate_over SECONDS: the simulator's env steps per second over that long (from its status).
rate_over() {
  local s0 t0 s1 t1
  s0=$(status sim env_steps); t0=$(date +%s%N); sleep "$1"; s1=$(status sim env_steps); t1=$(date +%s%N)
  awk -v a="$s0" -v b="$s1" -v t="$((t1 - t0))" 'BEGIN { printf "%.1f", (b - a) / (t / 1e9) }'
}
# A train.sh run that must end on its own: stopped with SIGINT after SECONDS, and then its exit
# status is timeout's 124, so a hang fails the test with the logs instead of hitting ctest's limit.
train_within() { local s="$1"; shift; timeout -s INT "$s" "$SRC/launch_scripts/train.sh" "$@"; }
# What a run's logs say at its end (RUN is the run folder): the simulator's env steps (`done`, or
# `stopped` after a SIGINT), the transitions the learner received, agent I's last weights version.
sim_steps() { sed -n "s/.*${2:-done} at \([0-9]*\) env steps.*/\1/p" "$1/logs/sim.log"; }
learner_transitions() { sed -n 's/.* \([0-9]*\) transitions,.*/\1/p' "$1/logs/learner.log"; }
agent_version() { sed -n 's/.*stopped: .* weights v\([0-9]*\),.*/\1/p' "$1/logs/agent_$2.log"; }
# check_trained RUN STEPS ROWS [LABEL]: a 3-agent run that ended at its budget as it should: the
# simulator took STEPS steps, the learner received each transition, log.csv has ROWS evaluations,
# and every agent ended on weights newer than v0.
check_trained() {
  local run="$1" steps="$2" rows="$3" label="${4:+$4: }" got received i v
  got=$(sim_steps "$run") received=$(learner_transitions "$run")
  check "${label}the simulator took $steps steps (got '$got')" test "$got" = "$steps"
  check "${label}the learner received every transition ($received of $got)" test "$received" = "$got"
  got=$(($(wc -l < "$run/log.csv") - 1))
  check "${label}log.csv has the $rows evaluations (got $got)" test "$got" = "$rows"
  for i in 0 1 2; do
    v=$(agent_version "$run" "$i")
    check "${label}agent_$i acted with a newer weights version than v0 (v$v)" test "${v:-0}" -gt 0
  done
}
# Starts train.sh in the background with default SIGINT handling (job control).
start_train() {
  set -m
  "$SRC/launch_scripts/train.sh" "$@" > "$WORK/train.out" 2>&1 &
  TRAIN=$!
  set +m
}
