#!/usr/bin/env bash
# A soak: a train.sh run over DDS whose processes are SIGKILLed one at a time, in turn, for
# MINUTES, and what it shows at the end.
#   bench/soak.sh MINUTES [--interval S] [--rss-every S] [--config FILE] [--seed N] [--out DIR]
#                         [--undisturbed] [--set key=value ...]
# Every --interval (70) s it kills the next role in the order agent_0, sim, learner, agent_1,
# agent_2, ... (train.sh restarts each), and every --rss-every (20) s it samples each process's
# resident memory. After MINUTES it stops killing, lets every role come back, stops the run with
# SIGTERM (a train.sh started in the background of a script ignores SIGINT), and checks:
#   - train.sh survived: each kill was followed by a restart, and it exits 0;
#   - nothing accepted was lost: the simulator's env steps = the learner's accepted env steps +
#     those it never acknowledged (the last few, in flight at the stop), none rejected or dropped;
#     the learner replayed its journal after each of its kills; log.csv has one row per evaluation
#     from 0, none missing and none twice;
#   - the run kept learning: its gradient steps and env steps grew after the last kill.
# And it reports: the kills per role, what each kind of kill cost (zero-force steps of a killed
# agent, steps a killed simulator had in flight), each role's RSS when the replay buffer became
# full and at the end, and the last test return. --undisturbed also runs the same config and seed
# beside it, never killed, so the two are compared at the same env steps on the same machine.
# Output in --out (default soak-YYYYmmdd-HHMMSS): run/ (and undisturbed/), soak.out, kills.tsv,
# rss.tsv, summary.txt. Exit 0 if every check passed, 1 if one failed, 2 on bad arguments.
# Needs a build (RDH_BUILD_DIR, default build/); runs in a network namespace of its own with only
# loopback when it can (root, unshare), and in any case in its own domain id and topic namespace.
set -uo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
usage() { sed -n '2,23p' "$0"; }
[[ "${1:-}" == -h || "${1:-}" == --help ]] && { usage; exit 0; }
minutes="${1:-}"
[[ "$minutes" =~ ^[0-9]+([.][0-9]+)?$ ]] || { echo "soak.sh: MINUTES must be a number (see --help)" >&2; exit 2; }
shift
interval=70 rss_every=20 config=config/cn3.yaml seed=0 out="" undisturbed=0 sets=()
while (($#)); do
  case "$1" in
    --interval) interval="$2"; shift 2 ;;
    --rss-every) rss_every="$2"; shift 2 ;;
    --config) config="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --undisturbed) undisturbed=1; shift ;;
    --set) sets+=(--set "$2"); shift 2 ;;
    *) echo "soak.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
for v in interval rss_every; do
  [[ "${!v}" =~ ^[1-9][0-9]*$ ]] || { echo "soak.sh: --${v/_/-} must be an integer >= 1 (got '${!v}')" >&2; exit 2; }
done
[[ "$seed" =~ ^[0-9]+$ ]] || { echo "soak.sh: --seed must be an integer >= 0 (got '$seed')" >&2; exit 2; }
[[ -f "$config" ]] || { echo "soak.sh: --config $config: no such file" >&2; exit 2; }
BUILD="${RDH_BUILD_DIR:-$ROOT/build}"
[[ -x "$BUILD/nodes/sim_node" ]] || { echo "soak.sh: no build in $BUILD (run launch_scripts/setup.sh, or set RDH_BUILD_DIR)" >&2; exit 2; }
out="${out:-soak-$(date +%Y%m%d-%H%M%S)}"
[[ ! -e "$out/run" ]] || { echo "soak.sh: --out $out already holds a soak" >&2; exit 2; }
mkdir -p "$out"
out="$(cd "$out" && pwd)" config="$(realpath "$config")"

# A private network namespace with only loopback, as the DDS tests have.
if [[ -z "${RDH_TEST_NETNS:-}" && "$(id -u)" == 0 ]] && command -v unshare >/dev/null && unshare -n true 2>/dev/null; then
  export RDH_TEST_NETNS=1
  exec unshare -n bash -c 'ip link set lo up && exec bash "$0" "$@"' "$0" "$minutes" \
    --interval "$interval" --rss-every "$rss_every" --config "$config" --seed "$seed" --out "$out" \
    $( ((undisturbed)) && echo --undisturbed) "${sets[@]}"
fi

export CYCLONEDDS_URI="${CYCLONEDDS_URI:-file://$ROOT/config/cyclonedds.xml}" RDH_SKIP_SETUP=1
export RDH_BUILD_DIR="$BUILD"
domain="${ROS_DOMAIN_ID:-$(( (RANDOM % 100) + 110 ))}"
NS="soak$$" UNS="calm$$"
TOPIC="$BUILD/nodes/rdh_topic"
exec > >(tee "$out/soak.out") 2>&1
say() { echo "soak: $(date +%H:%M:%S) $*"; }
failures=0
check() { local what="$1"; shift; if "$@"; then echo "ok: $what"; else echo "FAIL: $what"; failures=$((failures + 1)); fi; }

start_run() {  # start_run NAMESPACE DOMAIN DIR: a train.sh in the background; its pid in $!
  set -m
  ROS_DOMAIN_ID="$2" "$ROOT/launch_scripts/train.sh" --set "runtime.namespace=$1" --config "$config" \
    --seed "$seed" --set learner.t_max=1000000000 "${sets[@]}" --out "$3" > "$3.out" 2>&1 &
  set +m
}
start_run "$NS" "$domain" "$out/run"; TRAIN=$!
if ((undisturbed)); then start_run "$UNS" "$((domain + 1))" "$out/undisturbed"; CALM=$!; fi
cleanup() {
  pkill -TERM -f "runtime.namespace=($NS|$UNS) " 2>/dev/null; sleep 2
  pkill -KILL -f "runtime.namespace=($NS|$UNS) " 2>/dev/null  # each has --set after it
}
trap cleanup EXIT
trap 'say "interrupted"; exit 1' INT TERM

agents="$("$BUILD/nodes/sim_node" --config "$config" "${sets[@]}" --num-agents)" || exit 2
roles=(agent_0 sim learner)
for ((i = 1; i < agents; i++)); do roles+=("agent_$i"); done
# pid_of ROLE: the role's process in the soaked run (not the short-lived checks train.sh runs).
pid_of() {
  local pattern p
  case "$1" in
    sim) pattern="sim_node .*runtime.namespace=$NS " ;;
    learner) pattern="learner_node .*runtime.namespace=$NS " ;;
    agent_*) pattern="agent_node .*runtime.namespace=$NS .*--agent ${1#agent_}$" ;;
  esac
  for p in $(pgrep -f -- "$pattern"); do
    tr '\0' ' ' < "/proc/$p/cmdline" 2>/dev/null | grep -Eq -- "--check-namespace|--num-agents" && continue
    echo "$p"; return 0
  done
  return 1
}
status() {  # status NODE FIELD: a field of the soaked run's latched status
  ROS_DOMAIN_ID="$domain" "$TOPIC" echo "rt/$NS/$1/status" -n 1 --duration 5 2>/dev/null |
    sed -n "s/^$2: //p" | tr -d "'"
}
all_up() { local r; for r in "${roles[@]}"; do pid_of "$r" >/dev/null || return 1; done; }
wait_for() {  # wait_for SECONDS COMMAND...
  local until=$((SECONDS + $1)); shift
  while ((SECONDS < until)); do "$@" && return 0; sleep 1; done
  return 1
}
running() { [[ "$(status sim state)" == running ]]; }

say "$agents agents, roles killed in turn: ${roles[*]}; every $interval s for $minutes min; run folder $out/run"
wait_for 180 running || { say "the run did not start"; tail -20 "$out/run.out" "$out"/run/logs/*.log; exit 1; }
printf "seconds\trole\tpid\tlearner_env_steps\n" > "$out/kills.tsv"
printf "seconds\trole\tpid\trss_kb\tlearner_env_steps\n" > "$out/rss.tsv"
t0=$SECONDS end=$((SECONDS + ${minutes%.*} * 60 + $(awk "BEGIN{printf \"%d\", ($minutes - int($minutes)) * 60}")))
next_kill=$((SECONDS + interval)) next_rss=$SECONDS k=0 zero_force=0
declare -A kills
while ((SECONDS < end)); do
  if ! kill -0 "$TRAIN" 2>/dev/null; then say "train.sh ended during the soak"; break; fi
  if ((SECONDS >= next_rss)); then
    steps=$(status learner env_steps)
    for r in "${roles[@]}"; do
      p=$(pid_of "$r") || continue
      rss=$(awk '/^VmRSS:/ {print $2}' "/proc/$p/status" 2>/dev/null) || continue
      printf "%d\t%s\t%d\t%s\t%s\n" $((SECONDS - t0)) "$r" "$p" "$rss" "${steps:-}" >> "$out/rss.tsv"
    done
    next_rss=$((next_rss + rss_every))
  fi
  if ((SECONDS >= next_kill)); then
    r="${roles[k % ${#roles[@]}]}"
    if p=$(pid_of "$r"); then
      steps=$(status learner env_steps)
      # A simulator's count of zero-force steps (an agent's action missing) dies with it.
      if [[ "$r" == sim ]]; then m=$(status sim missed); zero_force=$((zero_force + ${m:-0})); fi
      kill -KILL "$p" && {
        kills[$r]=$(( ${kills[$r]:-0} + 1 )); k=$((k + 1))
        printf "%d\t%s\t%d\t%s\n" $((SECONDS - t0)) "$r" "$p" "${steps:-}" >> "$out/kills.tsv"
        say "kill $k: $r (pid $p) at ${steps:-?} learner env steps"
      }
    else
      say "$r is not running (still restarting); it is killed on the next turn"
    fi
    next_kill=$((SECONDS + interval))
  fi
  sleep 1
done

say "stopping the kills; waiting for every role to be back"
check "every role is running again after the last kill" wait_for 300 all_up
check "the simulator runs again" wait_for 180 running
g1=$(status learner gradient_steps) e1=$(status learner env_steps)
sleep 20
g2=$(status learner gradient_steps) e2=$(status learner env_steps)
check "it keeps learning after the last kill: gradient steps $g1 -> $g2, env steps $e1 -> $e2" \
  test "${g2:-0}" -gt "${g1:-0}" -a "${e2:-0}" -gt "${e1:-0}"
check "train.sh is still running" kill -0 "$TRAIN"
kill -TERM "$TRAIN"; ((undisturbed)) && kill -TERM "$CALM"
wait "$TRAIN"; rc=$?
((undisturbed)) && wait "$CALM"
check "SIGTERM: train.sh stops and exits 0 (got $rc)" test "$rc" = 0

L="$out/run/logs"
for r in "${roles[@]}"; do
  n=${kills[$r]:-0} got=$(grep -c "restarting $r " "$out/run.out")
  check "$r: killed $n times, restarted $got times" test "$got" = "$n"
done
line=$(grep "stopped at .* env steps;" "$L/sim.log" | tail -1)
sim=$(sed -n 's/.*stopped at \([0-9]*\) env steps;.*/\1/p' <<< "$line")
unacked=$(sed -n 's/.*; \([0-9]*\) env steps not acknowledged.*/\1/p' <<< "$line")
line=$(grep "stopped at .* env steps:" "$L/learner.log" | tail -1)
accepted=$(sed -n 's/.*stopped at \([0-9]*\) env steps:.*/\1/p' <<< "$line")
rejected=$(sed -n 's/.* \([0-9]*\) rejected,.*/\1/p' <<< "$line")
dropped=$(sed -n 's/.* \([0-9]*\) episodes dropped,.*/\1/p' <<< "$line")
again=$(sed -n 's/.* \([0-9]*\) steps of an unfinished episode played again.*/\1/p' <<< "$line")
check "counters agree: simulator ${sim:-?} env steps = learner accepted ${accepted:-?} + never acknowledged ${unacked:-?}" \
  test -n "$sim" -a -n "$accepted" -a -n "$unacked" -a "${sim:-0}" = "$(( ${accepted:-0} + ${unacked:-0} ))"
check "none rejected (${rejected:-?}), no episode dropped (${dropped:-?})" test "${rejected:-x}" = 0 -a "${dropped:-x}" = 0
replays=$(grep -c "journal: replayed" "$L/learner.log")
check "the learner replayed its journal after each of its ${kills[learner]:-0} kills ($replays)" \
  test "$replays" = "${kills[learner]:-0}"
eval_interval=$(sed -n 's/^  eval_interval: //p' "$out/run/config.yaml")
rows=$(tail -n +2 "$out/run/log.csv" | cut -d, -f1)
want=$(seq 0 "$eval_interval" "$(tail -1 <<< "$rows")")
check "log.csv: one row per evaluation from 0 to $(tail -1 <<< "$rows"), none missing, none twice" \
  test "$rows" = "$want"

# The report.
buffer=$(sed -n 's/^  buffer_size: //p' "$out/run/config.yaml")
limit=$(sed -n 's/^  episode_limit: //p' "$out/run/config.yaml")
full=$((buffer * limit))
m=$(sed -n 's/.*stopped at .* env steps; \([0-9]*\) missed actions.*/\1/p' "$L/sim.log" | tail -1)
zero_force=$((zero_force + ${m:-0}))
last_row=$(tail -1 "$out/run/log.csv")
{
  echo "soak: $minutes min, $(date -u +%Y-%m-%dT%H:%MZ), $(nproc) cores, $(sed -n 's/^model name\s*: //p' /proc/cpuinfo | head -1)"
  echo "config: $(basename "$config") seed $seed ${sets[*]}"
  echo "kills: $k ($(for r in "${roles[@]}"; do printf "%s %s, " "$r" "${kills[$r]:-0}"; done | sed 's/, $//')), every $interval s; all survived: $([[ $failures == 0 ]] && echo yes || echo no)"
  echo "env steps: simulator ${sim:-?}, learner accepted ${accepted:-?}, not acknowledged at the stop ${unacked:-?}, rejected ${rejected:-?}, dropped ${dropped:-?}"
  echo "transitions lost: $(( ${sim:-0} - ${accepted:-0} - ${unacked:-0} )) (accepted and then lost by a learner crash)"
  echo "cost of the kills: ${zero_force} zero-force steps (agents' actions missing: each killed simulator's count just before its kill, and the last one's); ${again:-?} steps a killed simulator had in flight, played again (the last learner's count)"
  echo "replay buffer full at $full env steps ($buffer episodes)"
  for r in "${roles[@]}"; do
    awk -F'\t' -v r="$r" -v full="$full" '
      $2 == r && $5 != "" && $5 >= full && !a { a = $4; at = $1 }
      $2 == r { z = $4; zt = $1; if (min == "" || $4 < min) min = $4; if ($4 > max) max = $4 }
      END {
        if (a) printf "RSS %-8s when full (t=%d s) %.0f MB, at the end (t=%d s) %.0f MB: %+.0f MB; range %.0f-%.0f MB\n", r, at, a/1024, zt, z/1024, (z-a)/1024, min/1024, max/1024;
        else printf "RSS %-8s at the end %.0f MB (the buffer never filled); range %.0f-%.0f MB\n", r, z/1024, min/1024, max/1024
      }' "$out/rss.tsv"
  done
  echo "last test return: $(cut -d, -f1,3 <<< "$last_row" | sed 's/,/ env steps: /')"
  if ((undisturbed)); then
    at=$(cut -d, -f1 <<< "$last_row")
    calm=$(awk -F, -v at="$at" 'NR > 1 && $1 == at {print $3}' "$out/undisturbed/log.csv")
    echo "undisturbed run, same config and seed, at $at env steps: ${calm:-not reached}; it reached $(tail -1 "$out/undisturbed/log.csv" | cut -d, -f1,3 | sed 's/,/ env steps: /')"
  fi
  echo "checks failed: $failures"
} > "$out/summary.txt"
cat "$out/summary.txt"
exit $((failures ? 1 : 0))
