# rdh_render on a trained-for-a-moment run of each task family: the SVG parses (xmllint), has one
# frame per step plus each episode's start, loops; a still frame screenshotted by headless
# Chromium shows every entity in its kind's colour at the pixel where the episode put it (unless
# another entity is drawn over that spot) and the background where nothing is.
set -uo pipefail
BUILD="$1" SRC="$2"
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT
fail() { echo "FAIL: $*"; tail -20 "$WORK"/*.out 2>/dev/null; exit 1; }
check() { local what="$1"; shift; if "$@"; then echo "ok: $what"; else fail "$what"; fi; }
for tool in xmllint chromium; do
  command -v "$tool" > /dev/null || fail "$tool not installed (./launch_scripts/setup.sh installs it)"
done
cd "$SRC"
# The fill colour of each kind in the SVG (nodes/analysis/render.cc), as "R G B".
declare -A colour=([agent]="31 119 180" [prey]="44 160 44" [landmark]="153 153 153" [obstacle]="51 51 51")
for task in cn3 pp3; do
  "$BUILD/nodes/rdh_train" --config "config/$task.yaml" --set learner.t_max=25 --set learner.eval_episodes=0 \
    --out "$WORK/$task" > "$WORK/train_$task.out" 2>&1 || fail "training $task"
  "$BUILD/nodes/rdh_render" "$WORK/$task" --episodes 2 > "$WORK/render_$task.out" 2>&1 || fail "rdh_render $task"
  svg="$WORK/$task/episode.svg"
  check "$task: the SVG parses" xmllint --noout "$svg"
  limit=$(sed -n 's/^  episode_limit: //p' "$WORK/$task/config.yaml")
  frames=$(grep -c '^<g id="frame[0-9]*" class="f"' "$svg")
  check "$task: one frame per step plus each start (2 x ($limit + 1), got $frames)" test "$frames" = $((2 * (limit + 1)))
  check "$task: the frames loop forever" grep -q 'step-end infinite' "$svg"
  check "$task: frames show the step and the return" grep -q '>episode 2  step 25  return ' "$svg"

  still=$((limit / 2))
  "$BUILD/nodes/rdh_render" "$WORK/$task" --still "$still" --out "$WORK/still.svg" --positions "$WORK/pos.tsv" \
    > /dev/null 2>&1 || fail "rdh_render --still"
  check "$task: a still frame parses and has no animation" test "$(xmllint --noout "$WORK/still.svg" && grep -c 'class="f"' "$WORK/still.svg")" = 0
  rm -f "$WORK/still.png"
  timeout 120 chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --window-size=600,640 \
    --screenshot="$WORK/still.png" "file://$WORK/still.svg" > "$WORK/chromium.out" 2>&1
  check "$task: Chromium screenshots it" test -s "$WORK/still.png"
  # Each entity of the frame with the entities drawn above it (agents over prey over obstacles over
  # landmarks, then by index): "kind px py covered".
  awk -F'\t' -v f="$still" '
    function layer(k) { return k == "landmark" ? 0 : k == "obstacle" ? 1 : k == "prey" ? 2 : 3 }
    $1 == f { n++; k[n] = $5; x[n] = $8; y[n] = $9; r[n] = $10 }
    END {
      for (i = 1; i <= n; i++) {
        covered = 0
        for (j = 1; j <= n; j++) {
          above = layer(k[j]) > layer(k[i]) || (layer(k[j]) == layer(k[i]) && j > i)
          if (j != i && above && (x[j] - x[i]) ^ 2 + (y[j] - y[i]) ^ 2 < r[j] ^ 2) covered = 1
        }
        printf "%s %d %d %d\n", k[i], x[i], y[i], covered
      }
      # A background spot: the first corner of the world square that no entity covers.
      split("6 46 594 46 6 634 594 634", c, " ")
      for (q = 1; q <= 7; q += 2) {
        free = 1
        for (j = 1; j <= n; j++) if ((x[j] - c[q]) ^ 2 + (y[j] - c[q + 1]) ^ 2 < (r[j] + 3) ^ 2) free = 0
        if (free) { printf "background %d %d 0\n", c[q], c[q + 1]; break }
      }
    }' "$WORK/pos.tsv" > "$WORK/spots"
  checked=0 entities=0
  while read -r kind px py covered; do
    [[ "$kind" == background ]] || entities=$((entities + 1))
    ((covered)) && continue
    got=$("$BUILD/tests/png_probe" "$WORK/still.png" "$px" "$py" | cut -d' ' -f3-)
    want="${colour[$kind]:-255 255 255}"
    check "$task: $kind at ($px, $py) is drawn there (pixel $got, want $want)" test "$got" = "$want"
    [[ "$kind" == background ]] || checked=$((checked + 1))
  done < "$WORK/spots"
  check "$task: a background spot was probed" grep -q '^background' "$WORK/spots"
  check "$task: at least all but one of the $entities entities checked ($checked)" test "$checked" -ge $((entities - 1))
done
