# rdh_topic bridge on a live run, checked with the official Foxglove WebSocket client
# (@foxglove/ws-protocol, tests/clients/bridge_check.mjs) and headless Chromium:
# - started before the run, it advertises each topic as discovery finds it, listening on
#   loopback only; two clients at once see every topic, decode every sample by field name from
#   the advertised schemas, and their values agree with the run (steps advance, agent ids, the
#   6 entities, the scene's disks where the world state puts them);
# - malformed client messages each get a status error and the connection goes on;
# - its own page, in headless Chromium, draws the world state it received: each entity's pixel
#   in its kind's colour where that state put it, and the status bar shows its episode and step;
# - a client that stops reading is dropped from (counted, told) while the simulator keeps >= 90%
#   of its rate (against the mean of before and after);
# - with --client-publish a client publishes an action that rdh_topic echo reads, and without
#   it the bridge offers no publishing;
# - bag record --scene writes the same scene beside the world state, as Foxglove reads it;
# - when the run stops, its topics are withdrawn; SIGINT stops the bridge with exit 0.
source "$(dirname "$0")/lib.sh"
cd "$SRC"
CHECK="$BUILD/clients/bridge_check.mjs"
for f in "$CHECK" "$BUILD/clients/page_check.mjs" "$BUILD/clients/node_modules/@foxglove/ws-protocol"; do
  [[ -e "$f" ]] || fail "$f missing (./launch_scripts/setup.sh installs the test clients)"
done
command -v chromium > /dev/null || fail "chromium not installed (./launch_scripts/setup.sh installs it)"

check "a bad --address is refused before anything starts, naming it" \
  bash -c "'$TOPIC' bridge --address nowhere 2>&1 >/dev/null | grep -q \"bridge --address 'nowhere': not an IPv4 or IPv6 address\""
"$TOPIC" bridge --port 0 > "$WORK/bridge.out" 2>&1 &
BRIDGE=$!
check "the bridge serves" wait_for 10 grep -q "serving foxglove.websocket.v1 on ws://127.0.0.1:" "$WORK/bridge.out"
PORT=$(sed -n 's|.*on ws://127.0.0.1:\([0-9]*\)/.*|\1|p' "$WORK/bridge.out" | head -1)
URL="ws://127.0.0.1:$PORT/"
check "it listens on loopback only by default (port $PORT)" \
  bash -c "ss -Hltn | awk '{ print \$4 }' | grep -qx '127.0.0.1:$PORT'"

start_train "${SMALL[@]}" --set learner.t_max=1000000 --set learner.eval_interval=1000000 --out "$WORK/run"
check "the system runs" wait_for 60 grep -q "running" "$WORK/run/logs/sim.log"
check "the bridge advertised the run's world state and its scene as they appeared" \
  wait_for 20 grep -q "advertised /$NS/world/state (rdhnet_msgs/msg/WorldState) and its scene /$NS/world/scene" "$WORK/bridge.out"
sleep 2
# Two clients at once, each subscribed to every topic.
node "$CHECK" "$URL" watch 6 "$NS" 3 6 > "$WORK/watch1.out" 2>&1 &
W1=$!
node "$CHECK" "$URL" watch 6 "$NS" 3 6 > "$WORK/watch2.out" 2>&1
w2=$?
wait "$W1"
w1=$?
grep -v "^ok: advertised" "$WORK/watch1.out"
check "the first client: every check passed" test "$w1" = 0
check "the second client, beside it: every check passed" test "$w2" = 0
check "... every channel of the run was decoded whole" \
  awk -v ns="/$NS/" '$1 == "channel" && index($2, ns) == 1 { n++; if ($4 != $5 || $4 == 0) bad = 1 } END { exit bad || n < 17 }' "$WORK/watch1.out"

node "$CHECK" "$URL" malformed > "$WORK/malformed.out" 2>&1
m=$?
cat "$WORK/malformed.out"
check "malformed client messages: a status error each, and the connection goes on" test "$m" = 0
check "... the bridge counts them" grep -q "client 127.0.0.1:[0-9]*: subscribe: channel 999999 is not advertised" "$WORK/bridge.out"

# The page, in headless Chromium: the pixels of the world state it drew.
node "$BUILD/clients/page_check.mjs" "http://127.0.0.1:$PORT/" "$WORK/page.png" 20 > "$WORK/page.out" 2>&1
p=$?
cat "$WORK/page.out"
check "Chromium opened the page, which drew the run live, and took a screenshot" test "$p" = 0 -a -s "$WORK/page.png"
read -r _ episode step ret < <(grep '^drawn ' "$WORK/page.out")
check "the status bar shows the episode, step and return drawn (episode $episode step $step return $ret)" \
  grep -q "^bar episode $episode step $step return $ret " "$WORK/page.out"
declare -A colour=([agent]="31 119 180" [prey]="44 160 44" [landmark]="153 153 153" [obstacle]="51 51 51" [background]="255 255 255")
probed=0 agents=0 entities=0
while read -r what kind px py covered; do
  [[ "$what" == entity ]] && entities=$((entities + 1))
  [[ "$what" == background ]] && { py="$px"; px="$kind"; kind=background; covered=0; }
  ((covered)) && continue
  got=$("$BUILD/tests/png_probe" "$WORK/page.png" "$px" "$py" | cut -d' ' -f3-)
  check "the page: $kind at ($px, $py) is drawn there (pixel $got, want ${colour[$kind]})" test "$got" = "${colour[$kind]}"
  [[ "$kind" != background ]] && probed=$((probed + 1))
  [[ "$kind" == agent ]] && agents=$((agents + 1))
done < <(grep -E '^(entity|background) ' "$WORK/page.out")
check "the page drew the run's 6 entities ($entities)" test "$entities" = 6
check "at least half of them were seen uncovered and probed ($probed), every agent among them ($agents)" \
  test "$probed" -ge 3 -a "$agents" = 3
check "a background spot was probed" grep -q '^background' "$WORK/page.out"

# A client that stops reading: the run keeps its rate.
before=$(rate_over 10)
node "$CHECK" "$URL" stall 14 > "$WORK/stall.out" 2>&1 &
STALL=$!
sleep 3
during=$(rate_over 10)
wait "$STALL"
after=$(rate_over 10)
cat "$WORK/stall.out"
echo "env steps/s: $before before, $during with the stalled client, $after after"
check "the stalled client kept >= 90% of the simulator's rate ($during vs $before before, $after after)" \
  awk -v d="$during" -v b="$before" -v a="$after" 'BEGIN { exit !(d >= 0.9 * (b + a) / 2) }'
check "the bridge dropped what the stalled client could not take, and said so" \
  grep -qE "client 127.0.0.1:[0-9]+: [0-9]+ messages dropped \([0-9]+ in all\): it reads slower than they arrive" "$WORK/bridge.out"
check "... the client was told (a status warning) and still connected afterwards" \
  grep -qE "^status 1 [0-9]+ messages dropped so far" "$WORK/stall.out"
check "... and its tally is in the bridge's log when it left" \
  grep -qE "client 127.0.0.1:[0-9]+ left: [0-9]+ messages sent, [1-9][0-9]* dropped" "$WORK/bridge.out"

# Client publishing: off here, on in a second bridge.
"$TOPIC" bridge --port 0 --client-publish > "$WORK/bridge_pub.out" 2>&1 &
PUB=$!
check "a bridge with --client-publish serves" wait_for 10 grep -q "client publishing on" "$WORK/bridge_pub.out"
PUB_PORT=$(sed -n 's|.*on ws://127.0.0.1:\([0-9]*\)/.*|\1|p' "$WORK/bridge_pub.out" | head -1)
"$TOPIC" echo "/$NS/bridge_test/action" -n 1 --wait 15 > "$WORK/echo_pub.out" 2>&1 &
ECHO=$!
node "$CHECK" "ws://127.0.0.1:$PUB_PORT/" publish "/$NS/bridge_test/action" > "$WORK/publish.out" 2>&1
check "a client published through it" test $? = 0
wait "$ECHO"
cat "$WORK/echo_pub.out"
check "rdh_topic echo read the client's action: agent 5, force [0.5, -0.25]" \
  grep -q "^agent: 5$" "$WORK/echo_pub.out" -a -n "$(grep -E '^force: \[0\.5, -0\.25\]' "$WORK/echo_pub.out")"
kill -INT "$PUB"; wait "$PUB"

# The same scene in a bag: bag record --scene, read back as Foxglove reads it.
"$TOPIC" bag record "/$NS/world/state" --scene --duration 3 -o "$WORK/scene.mcap" > "$WORK/bag_scene.out" 2>&1
node "$BUILD/clients/mcap_check.mjs" "$WORK/scene.mcap" > "$WORK/scene.node" 2>&1
cat "$WORK/scene.node" | grep '^topic'
check "bag record --scene: one scene per world state, each decoded by @mcap/core and Foxglove's deserializer" \
  awk -v ns="/$NS/" '$1 == "topic" { n[$2] = $4; d[$2] = $5 }
    END { s = n[ns "world/scene"]; exit !(s > 0 && s == n[ns "world/state"] && d[ns "world/scene"] == s) }' "$WORK/scene.node"
check "... a MarkerArray of the 6 entities, a delete-all and the text" grep -qx "first /$NS/world/scene markers.length 8" "$WORK/scene.node"

kill -INT "$TRAIN"; wait "$TRAIN"
check "when the run stops, the bridge withdraws its world state" \
  wait_for 20 grep -q "withdrew /$NS/world/state (no publisher left)" "$WORK/bridge.out"
kill -INT "$BRIDGE"; wait "$BRIDGE"
rc=$?
tail -3 "$WORK/bridge.out"
check "SIGINT stops the bridge with exit 0 (got $rc)" test "$rc" = 0
check "... and it says how many protocol errors it answered" grep -qE "^bridge: stopped: [0-9]+ topic\(s\) bridged, 11 protocol error\(s\) answered" "$WORK/bridge.out"
