#!/usr/bin/env bash
# Do the greedy actions sit on the bound of the action set? For every run folder (config.yaml and
# model.rdhw) at or under each DIR: EPISODES greedy episodes of its final weights with
# `rdh_rollout --stats`, one row per run with the mean |action| over agents and steps, the share
# of forces at a corner of the action box (both components within 5% of 1), the share on or past
# the unit circle (|a| >= 0.95), in how many of 16 heading sectors the forces lie, the mean
# distance of the agents from the origin and the mean return; then per task and algorithm the
# range over seeds. An MLP actor's actions fill the box [-1, 1]^2 (|a| up to sqrt 2 = 1.414 at a
# corner, where only 4 headings are left); RDHNet's actor's fill the unit disk (|a| up to 1, at
# any heading); CEM's the box. Each row ends with the env steps of the run's last log row;
# --budget N leaves out runs that stopped short of N env steps, and a run being trained (its
# run.lock held) is always left out: its model.rdhw is not its final one. Both are named on stderr.
#   bench/action_stats.sh [--episodes N=10] [--budget N] [--out OUT.tsv] DIR...
set -uo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BIN="${RDH_BUILD_DIR:-$ROOT/build}/nodes"
episodes=10 budget=0 out="" dirs=()
while (($#)); do
  case "$1" in
    --episodes) episodes="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --budget) budget="$2"; shift 2 ;;
    -h|--help) sed -n '2,/^set -uo pipefail/{/^#/p}' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2 ;;
    *) dirs+=("$1"); shift ;;
  esac
done
[[ "$episodes" =~ ^[1-9][0-9]*$ ]] ||
  { echo "action_stats.sh: --episodes must be a positive integer, got '$episodes'" >&2; exit 2; }
[[ "$budget" =~ ^[0-9]+$ ]] ||
  { echo "action_stats.sh: --budget must be a non-negative integer, got '$budget'" >&2; exit 2; }
((${#dirs[@]})) || { echo "action_stats.sh: name at least one run folder or folder of runs" >&2; exit 2; }
for d in "${dirs[@]}"; do
  [[ -d "$d" ]] || { echo "action_stats.sh: no folder $d" >&2; exit 2; }
done
[[ -x "$BIN/rdh_rollout" ]] || { echo "action_stats.sh: no $BIN/rdh_rollout (build first)" >&2; exit 1; }

mapfile -t runs < <(find "${dirs[@]}" -name model.rdhw -printf '%h\n' | sort)
((${#runs[@]})) || { echo "action_stats.sh: no run folder (model.rdhw) under ${dirs[*]}" >&2; exit 1; }
rows="$(mktemp)"
trap 'rm -f "$rows"' EXIT
echo -e "run\tmean_abs_action\tcorner_pct\tcircle_pct\tsectors\tmean_distance_m\tmean_return\tenv_steps" > "$rows"
kept=0
for r in "${runs[@]}"; do
  [[ -f "$r/config.yaml" ]] || { echo "action_stats.sh: $r has model.rdhw but no config.yaml" >&2; exit 1; }
  if [[ -f "$r/run.lock" ]] && ! flock -n "$r/run.lock" true; then
    echo "action_stats.sh: left out $r ($(cat "$r/run.lock") is training it)" >&2
    continue
  fi
  steps="$(tail -n 1 "$r/log.csv" 2>/dev/null | awk -F, '$1 ~ /^[0-9]+$/ {print $1; exit} {print 0}')"
  if ((${steps:-0} < budget)); then
    echo "action_stats.sh: left out $r (at ${steps:-0} of $budget env steps)" >&2
    continue
  fi
  kept=$((kept + 1))
  if ! text="$("$BIN/rdh_rollout" --model "$r/model.rdhw" --config "$r/config.yaml" \
                 --episodes "$episodes" --stats 2>&1)"; then
    echo "action_stats.sh: rdh_rollout failed on $r:" >&2
    echo "$text" | tail -n 3 >&2
    exit 1
  fi
  # "episode K agents: mean speed S m/s, mean |action| A, mean distance from the origin D m"
  echo "$text" | awk -v run="$r" -v steps="${steps:-0}" '
    /agents: mean speed/ { for (i = 1; i <= NF; i++) {
                             if ($i == "|action|") { a += $(i + 1) + 0 }
                             if ($i == "origin") { d += $(i + 1) + 0 } }
                           n++ }
    /^mean return over/ { ret = $NF }
    # "forces N: C% at a corner of the box, R% on the unit circle or past it; headings in S of 16"
    /^forces [0-9]+:/ { corner = $3; circle = $10; sectors = $20; sub(/%/, "", corner)
                        sub(/%/, "", circle) }
    END { if (n == 0 || ret == "" || sectors == "") exit 1
          printf "%s\t%.3f\t%s\t%s\t%s\t%.3f\t%s\t%s\n", run, a / n, corner, circle, sectors, d / n, ret,
                 steps }' >> "$rows" ||
    { echo "action_stats.sh: no --stats lines from rdh_rollout on $r" >&2; exit 1; }
done
((kept)) || { echo "action_stats.sh: every run under ${dirs[*]} was left out" >&2; exit 1; }
[[ -n "$out" ]] && { mkdir -p "$(dirname "$out")"; cp "$rows" "$out"; }
cat "$rows"
# Per task and algorithm (the run folder's parent, as reproduce.sh lays them out): the range.
echo
echo -e "group\truns\tmean_abs_action\tcorner_pct\tsectors\tmean_distance_m\tmean_return"
awk -F'\t' 'function range(lo, hi, f) { return lo == hi ? sprintf(f, lo) : sprintf(f "-" f, lo, hi) }
            NR > 1 { g = $1; sub(/\/[^\/]*$/, "", g); sub(/.*\//, "", g)
                     if (!(g in n)) { amin[g] = amax[g] = $2; cmin[g] = cmax[g] = $3
                                      smin[g] = smax[g] = $5; dmin[g] = dmax[g] = $6 }
                     n[g]++
                     if ($2 < amin[g]) amin[g] = $2; if ($2 > amax[g]) amax[g] = $2
                     if ($3 < cmin[g]) cmin[g] = $3; if ($3 > cmax[g]) cmax[g] = $3
                     if ($5 < smin[g]) smin[g] = $5; if ($5 > smax[g]) smax[g] = $5
                     if ($6 < dmin[g]) dmin[g] = $6; if ($6 > dmax[g]) dmax[g] = $6
                     s[g] += $7 }
            END { for (g in n) printf "%s\t%d\t%s\t%s\t%s\t%s\t%.2f\n", g, n[g],
                                      range(amin[g], amax[g], "%.2f"), range(cmin[g], cmax[g], "%.0f"),
                                      range(smin[g], smax[g], "%d"), range(dmin[g], dmax[g], "%.1f"),
                                      s[g] / n[g] }' "$rows" | sort
