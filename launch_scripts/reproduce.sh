#!/usr/bin/env bash
# Reruns the paper's comparison (Table 1 and the PI-only ablation) in-process: every chosen
# task x algorithm x seed, each in its own run folder, then the rotation evaluation of each trained
# model, one drawn episode (episode.svg), and the report (markdown tables + PNG curves + one
# episode per task).
#   ./launch_scripts/reproduce.sh [--tasks "cn3 pp3"] [--algs "rdhnet comix ..."] [--seeds "0 1 2"]
#                                 [--steps N | --paper] [--jobs 1|2] [--out DIR]
#                                 [--eval-episodes N] [--set key=value ...] [--list] [--status]
#                                 [--no-report]
# Defaults: cn3 and pp3, all seven algorithms (rdhnet comix covdn facmac maddpg iddpg hpn), seeds
# 0 1 2, 10000 env steps per run, two runs at a time, results/reproduce. --paper trains 500000 env
# steps per run (the authors' usual budget). rdhnet_relative and rdhnet_direction are RDHNet
# with that policy.static_velocity input (rdhnet has the default, zero); facmac_rdhnet,
# maddpg_rdhnet and iddpg_rdhnet are those algorithms with RDHNet's encoder as the actor
# (config/<task>_<alg>_rdhnet.yaml). Resumable: a run that reached the budget is not redone, a
# stopped one continues from its checkpoint (also to a larger --steps). Ctrl-C, or a SIGTERM to any
# of its processes (pkill -f reproduce.sh), stops every run with a checkpoint (one stopped in its
# evaluation is evaluated by the rerun). --list prints one self-contained command per run (to spread
# them over machines; run them from the repository root, then rerun without --list, or rdh_report,
# on the collected folders) and exits; --status prints where each run of the plan stands (done, at N
# env steps, running, not started), the training time so far and an estimate of the time left, and
# exits; --no-report skips the report at the end. A run another process is training (its run.lock is
# held, or a second reproduce.sh on an overlapping plan has claimed it in OUT/.claims/) is left to
# it, reported "busy", and counts as not done.
set -uo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BIN="${RDH_BUILD_DIR:-$ROOT/build}/nodes"
tasks="cn3 pp3" algs="rdhnet comix covdn facmac maddpg iddpg hpn" seeds="0 1 2"
steps=10000 jobs=2 out="$ROOT/results/reproduce" eval_episodes=50 sets=() list=0 status=0 report=1
out_given=""
# A trainer holds the run folder's run.lock (rdh_train or the DDS learner, however started).
training() { [[ -f "$1/run.lock" ]] && ! flock -n "$1/run.lock" true; }
usage() { sed -n '2,/^set -uo pipefail/{/^#/p}' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
while (($#)); do
  case "$1" in
    --tasks) tasks="$2"; shift 2 ;;
    --algs) algs="$2"; shift 2 ;;
    --seeds) seeds="$2"; shift 2 ;;
    --steps) steps="$2"; shift 2 ;;
    --paper) steps=500000; shift ;;
    --jobs) jobs="$2"; shift 2 ;;
    --out) out="$2"; out_given="$2"; shift 2 ;;
    --eval-episodes) eval_episodes="$2"; shift 2 ;;
    --set) sets+=(--set "$2"); shift 2 ;;
    --list) list=1; shift ;;
    --status) status=1; shift ;;
    --no-report) report=0; shift ;;
    -h|--help) usage ;;
    *) echo "reproduce.sh: unknown argument '$1'" >&2; usage ;;
  esac
done
[[ "$steps" =~ ^[1-9][0-9]*$ ]] || { echo "reproduce.sh: --steps must be a positive integer, got '$steps'" >&2; exit 2; }
[[ "$jobs" =~ ^[1-9][0-9]*$ ]] || { echo "reproduce.sh: --jobs must be a positive integer, got '$jobs'" >&2; exit 2; }
[[ "$eval_episodes" =~ ^[1-9][0-9]*$ ]] || { echo "reproduce.sh: --eval-episodes must be a positive integer" >&2; exit 2; }
for s in $seeds; do
  [[ "$s" =~ ^[0-9]+$ ]] || { echo "reproduce.sh: seeds must be non-negative integers, got '$s'" >&2; exit 2; }
done

preset() {  # task alg -> the preset file (rdhnet and its input variants: the task's own preset)
  case "$2" in
    rdhnet|rdhnet_relative|rdhnet_direction) echo "$ROOT/config/$1.yaml" ;;
    *) echo "$ROOT/config/$1_$2.yaml" ;;
  esac
}
variant() {  # alg -> the --set arguments that make the variant (none for a preset of its own)
  case "$1" in
    rdhnet_relative) echo "--set policy.static_velocity=relative" ;;
    rdhnet_direction) echo "--set policy.static_velocity=direction" ;;
  esac
}
# Every preset must exist before anything starts.
runs=()
for t in $tasks; do
  for a in $algs; do
    p="$(preset "$t" "$a")"
    [[ -f "$p" ]] || { echo "reproduce.sh: no preset $p for task '$t' and algorithm '$a'" >&2; exit 2; }
    for s in $seeds; do runs+=("$t $a $s"); done
  done
done
((${#runs[@]})) || { echo "reproduce.sh: nothing to run (empty --tasks, --algs or --seeds)" >&2; exit 2; }

if ((list)); then
  # One command per run, runnable anywhere the repository is checked out.
  shown_out="${out_given:-results/reproduce}"
  for r in "${runs[@]}"; do
    read -r t a s <<<"$r"
    cmd=(./launch_scripts/reproduce.sh --tasks "$t" --algs "$a" --seeds "$s" --steps "$steps"
         --jobs 1 --out "$shown_out" --eval-episodes "$eval_episodes" "${sets[@]}" --no-report)
    printf '%q ' "${cmd[@]}" | sed 's/ $//'
    echo
  done
  exit 0
fi

if ((status)); then
  # One line per run of the plan, from its folder: log.csv's last row (env steps, wall time) and
  # the done marker. The time left is each unfinished run's remaining steps at the speed of the
  # runs of its task and algorithm so far (else of its algorithm, else of all): per run the
  # median of log.csv's env_steps_per_s, which a paused or resumed interval does not move.
  for r in "${runs[@]}"; do
    read -r t a s <<<"$r"
    dir="$out/${t}_$a/seed$s" at=0 wall=0 speed=0 state="not started"
    if [[ -f "$dir/log.csv" ]]; then
      read -r at wall < <(tail -n 1 "$dir/log.csv" | awk -F, '$1 ~ /^[0-9]+$/ {print $1, $NF; next} {print 0, 0}')
      speed="$(awk -F, 'NR == 1 {for (i = 1; i <= NF; i++) if ($i == "env_steps_per_s") c = i; next}
                        c && $c > 0 {print $c}' "$dir/log.csv" | sort -g |
               awk '{v[NR] = $1} END {print NR ? v[int((NR + 1) / 2)] : 0}')"
      state="at $at"
    fi
    [[ -f "$dir/done" && "$(cat "$dir/done")" -ge "$steps" ]] && state="done"
    [[ "$state" != done ]] && training "$dir" && state="$state, running"
    echo "$t $a $s $at $wall $speed $state"
  done | awk -v steps="$steps" -v jobs="$jobs" '
    { task[NR] = $1; alg[NR] = $2; seed[NR] = $3; at[NR] = $4; wall[NR] = $5
      state[NR] = $7; for (i = 8; i <= NF; i++) state[NR] = state[NR] " " $i
      total += $5
      if ($6 > 0) {
        sum[$1 " " $2] += 1 / $6; n[$1 " " $2]++; asum[$2] += 1 / $6; an[$2]++; all += 1 / $6; alln++
      }
      if (state[NR] == "done") done++; else if ($4 > 0) started++ }
    END {
      for (r = 1; r <= NR; r++) {
        printf "%-4s %-16s seed %-3s %-22s %7d/%d env steps  %6.1f min\n", task[r], alg[r], seed[r],
               state[r], at[r], steps, wall[r] / 60
        if (state[r] == "done") continue
        k = task[r] " " alg[r]
        rate = n[k] ? sum[k] / n[k] : an[alg[r]] ? asum[alg[r]] / an[alg[r]] : alln ? all / alln : 0
        left += (steps - at[r]) * rate
      }
      printf "reproduce: %d of %d runs done, %d started, %d not started; %.1f h of training so far", done, NR, started, NR - done - started, total / 3600
      if (done == NR) printf "\n"
      else if (alln == 0) printf "; no run has started to estimate the time left from\n"
      else printf "; about %.1f h left at %d at a time\n", left / 3600 / jobs, jobs
    }'
  exit 0
fi

[[ "${RDH_SKIP_SETUP:-0}" == 1 ]] || "$ROOT/launch_scripts/setup.sh" || exit 1
mkdir -p "$out"
# Fail on a bad --set before any run starts: every algorithm (with its variant's --set) on the
# first task, and the first algorithm on every task.
# (A folder of this invocation's own: commands from --list may run side by side on one --out.)
check="$out/.check.$$"
read -r first_task _ <<<"$tasks"
read -r first_alg _ <<<"$algs"
checked=" "
for r in "${runs[@]}"; do
  read -r t a s <<<"$r"
  [[ "$t" == "$first_task" || "$a" == "$first_alg" ]] || continue
  [[ "$checked" == *" $t:$a "* ]] && continue
  checked+="$t:$a "
  read -ra extra <<<"$(variant "$a")"
  rm -rf "$check"
  "$BIN/rdh_train" --config "$(preset "$t" "$a")" "${sets[@]}" "${extra[@]}" --set learner.t_max=1 \
    --out "$check" >/dev/null 2>"$check.log" ||
    { echo "reproduce.sh: $t $a:" >&2; cat "$check.log" >&2; rm -rf "$check" "$check.log"; exit 2; }
done
rm -rf "$check" "$check.log"

export OMP_NUM_THREADS=1
stopping=0
# Ctrl-C reaches every process of the terminal's group; a signal sent to this script alone is
# passed on to the runs (each stops after its episode with a checkpoint). Each run has a shell of
# its own, with the script's command line: a signal sent to one of those (kill by pid, or
# pkill -f reproduce.sh, which reaches them all) is passed back to the script, so that it too
# stops the campaign and leaves no trainer behind without its shell.
forward() {
  stopping=1
  local j
  # TERM, not INT: a run's programs start in the background, where SIGINT is ignored unless a
  # program catches it (rdh_train does, for both; rdh_evaluate and rdh_render do not).
  for j in $(jobs -p); do pkill -TERM -P "$j" 2>/dev/null; done
}
trap forward INT TERM
# Runs "$@" as a child that this run's shell waits for, so that the shell's trap runs at once
# when it is signalled instead of once the child ends; returns the child's exit status.
supervised() {
  "$@" &
  local pid=$! rc last
  wait "$pid"; rc=$?
  while kill -0 "$pid" 2>/dev/null; do wait "$pid"; rc=$?; done  # a trap cut the wait short
  wait "$pid" 2>/dev/null; last=$?
  ((last == 127)) || rc=$last  # the status, when the child ended just after a cut-short wait
  return "$rc"
}

run_one() {  # task alg seed; in a shell of its own (started with &)
  local t="$1" a="$2" s="$3" dir="$out/$1_$2/seed$3"
  trap 'kill -TERM $$ 2>/dev/null' INT TERM  # $$ is the script's pid, also in this shell
  if [[ -f "$dir/done" && "$(cat "$dir/done")" -ge "$steps" ]]; then
    echo "skip  $t $a seed $s (done: $(cat "$dir/done") env steps)"
    return 0
  fi
  # Another process trains this run (a second reproduce.sh on an overlapping plan, a --resume by
  # hand): rdh_train would refuse it anyway, but it must not be cleared below first. The claim,
  # held by this shell and the trainer it starts, covers the second between this check and the
  # trainer taking run.lock, when a second reproduce.sh reaching this run would find it free.
  local claim
  mkdir -p "$out/.claims" && exec {claim}>>"$out/.claims/$1_$2_seed$3.lock" || return 2
  if ! flock -n "$claim" || training "$dir"; then
    local who="another reproduce.sh"
    training "$dir" && who="$(cat "$dir/run.lock")"
    echo "busy  $t $a seed $s ($who is training it; left to it)" >&2
    return 3
  fi
  local start=$SECONDS rc
  if [[ -f "$dir/checkpoint.pt" ]]; then
    supervised "$BIN/rdh_train" --resume "$dir" --set learner.t_max="$steps" >>"$dir/train.log" 2>&1
  else
    rm -rf "$dir" && mkdir -p "$dir"
    local extra
    read -ra extra <<<"$(variant "$a")"
    supervised "$BIN/rdh_train" --config "$(preset "$t" "$a")" --seed "$s" --out "$dir" \
      "${sets[@]}" "${extra[@]}" --set learner.t_max="$steps" >"$dir/train.log" 2>&1
  fi
  rc=$?
  local trained=0
  # The log gathers every session of the run: its last word decides.
  if ((rc == 0)) && grep -E '^(finished|stopped) at' "$dir/train.log" | tail -n 1 | grep -q '^finished'; then
    trained=1
    # Supervised too: a signal during the evaluation (a minute or more on the larger tasks)
    # stops it at once. The run is then not done; a rerun resumes it at its budget, which
    # trains nothing, and evaluates it.
    supervised "$BIN/rdh_evaluate" "$dir" --episodes "$eval_episodes" >"$dir/rotation.log" 2>&1 || rc=$?
    # One greedy episode drawn (episode.svg), for the report.
    ((rc == 0)) && { supervised "$BIN/rdh_render" "$dir" >"$dir/render.log" 2>&1 || rc=$?; }
    ((rc == 128 + 15)) && rc=130  # ended by a SIGTERM (the stop's, from forward): a stop
  else
    ((rc == 0)) && rc=130  # stopped before the budget
  fi
  if ((rc == 0)); then
    echo "$steps" >"$dir/done"
    local final
    final="$(tail -n 1 "$dir/log.csv" | cut -d, -f3)"
    echo "done  $t $a seed $s: final test return $final, $((SECONDS - start)) s"
  elif ((rc == 130 && trained)); then
    echo "stop  $t $a seed $s in its evaluation (trained to $steps env steps; rerun to evaluate)" >&2
  elif ((rc == 130)); then
    echo "stop  $t $a seed $s at $(sed -n 's/^stopped at \([0-9]*\) env steps.*/\1/p' "$dir/train.log" | tail -n 1) env steps (checkpoint kept)" >&2
  else
    echo "FAIL  $t $a seed $s (exit $rc; log $dir/train.log)" >&2
  fi
  return $rc
}

echo "reproduce: ${#runs[@]} runs of $steps env steps, $jobs at a time -> $out"
failed=0 running=0
for r in "${runs[@]}"; do
  ((stopping)) && break
  while ((running >= jobs)); do
    wait -n || failed=$((failed + 1))
    running=$((running - 1))
  done
  ((stopping)) && break  # a signal that ended the wait above starts no further run
  run_one $r &
  running=$((running + 1))
done
while ((running > 0)); do
  wait -n || failed=$((failed + 1))
  running=$((running - 1))
done
if ((stopping)); then
  while [[ -n "$(jobs -pr)" ]]; do wait; done  # every run ends with its checkpoint
  echo "reproduce: stopped; rerun the same command to continue" >&2
  exit 130
fi
if ((report == 0)); then
  ((failed == 0)) || { echo "reproduce: $failed run(s) not done (failed or busy)" >&2; exit 1; }
  exit 0
fi
"$BIN/rdh_report" --out "$out/report" --budget "$steps" "$out" || exit 1
echo "reproduce: report in $out/report/report.md"
((failed == 0)) || { echo "reproduce: $failed run(s) not done (failed or busy)" >&2; exit 1; }
