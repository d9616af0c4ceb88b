# runtime.step_hz paces the simulator: at 50 Hz each step starts on its tick, so the world state
# comes at most 50 times a second, and near it while training (the gaps are the episodes' ends),
# where the same run unpaced steps several times faster.
source "$(dirname "$0")/lib.sh"
cd "$SRC"
start_train "${SMALL[@]}" --set learner.t_max=1000000 --set runtime.step_hz=50 --out "$WORK/run"
check "the system runs" wait_for 60 grep -q "running" "$WORK/run/logs/sim.log"
"$TOPIC" hz "/$NS/world/state" --duration 8 > "$WORK/hz.out"
tail -2 "$WORK/hz.out"
rate=$(sed -n 's/^average rate: \([0-9.]*\)$/\1/p' "$WORK/hz.out" | tail -n1)
check "the world state comes at 40-50.5 Hz with runtime.step_hz=50 (got ${rate:-none})" \
  awk -v r="${rate:-0}" 'BEGIN { exit !(r >= 40 && r <= 50.5) }'
# Each step starts on its tick; its world state follows the agents' answers, whose latency
# varies, so single intervals jitter, but no report of the rate exceeds the tick rate.
max=$(sed -n 's/^average rate: \([0-9.]*\)$/\1/p' "$WORK/hz.out" | sort -n | tail -n1)
check "no report of the rate is above 50.5 Hz (highest ${max:-none})" \
  awk -v r="${max:-99}" 'BEGIN { exit !(r <= 50.5) }'
kill -INT "$TRAIN"; wait "$TRAIN"
start_train "${SMALL[@]}" --set learner.t_max=1000000 --out "$WORK/run2"
check "the same run unpaced runs" wait_for 60 grep -q "running" "$WORK/run2/logs/sim.log"
"$TOPIC" hz "/$NS/world/state" --duration 4 > "$WORK/hz2.out"
fast=$(sed -n 's/^average rate: \([0-9.]*\)$/\1/p' "$WORK/hz2.out" | tail -n1)
check "unpaced, it steps faster than 100 Hz here (got ${fast:-none})" \
  awk -v r="${fast:-0}" 'BEGIN { exit !(r > 100) }'
kill -INT "$TRAIN"; wait "$TRAIN"
