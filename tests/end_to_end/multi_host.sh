# Several hosts for real: the learner, the simulator and the agents in three network namespaces
# the test creates, each with a differently named interface (eth0, enp3s0, wlan0) and a
# link-local address, joined by a bridge in a fourth; nothing leaves the namespaces. Every process
# uses one copy of config/cyclonedds_hosts.xml with the network's address. A run trains to the
# end; a second one has the agents' link cut for 5 s: the simulator gives them a zero force, takes
# them back when the link returns, and the run ends; the test reports the zero-force steps.
source "$(dirname "$0")/lib.sh"
cd "$SRC"
[[ -n "${RDH_TEST_NETNS:-}" ]] || fail "needs root and network namespaces (unshare, ip netns)"
P="rdh$$"
hosts=(learner sim agents)
ifnames=(eth0 enp3s0 wlan0)
netns_cleanup() { for h in br "${hosts[@]}"; do ip netns del "${P}_$h" 2>/dev/null; done; cleanup; }
trap netns_cleanup EXIT
ip netns add "${P}_br"
ip -n "${P}_br" link add br0 type bridge
ip -n "${P}_br" link set br0 up
for k in 0 1 2; do
  h=${hosts[k]} n="${P}_${hosts[k]}"
  ip netns add "$n"
  ip link add "v$k" type veth peer name "w$k"
  ip link set "v$k" netns "${P}_br"
  ip link set "w$k" netns "$n"
  ip -n "${P}_br" link set "v$k" master br0 up
  ip -n "$n" link set "w$k" name "${ifnames[k]}"
  ip -n "$n" addr add "169.254.10.$((k + 1))/16" dev "${ifnames[k]}"
  ip -n "$n" link set "${ifnames[k]}" up
  ip -n "$n" link set lo up
done
sed 's|<NetworkInterface address="192.168.1.0"/>|<NetworkInterface address="169.254.0.0"/>|' \
  config/cyclonedds_hosts.xml > "$WORK/hosts.xml"
check "the config names the test's network" grep -q 'address="169.254.0.0"' "$WORK/hosts.xml"
export CYCLONEDDS_URI="file://$WORK/hosts.xml"
on() { local h="$1"; shift; ip netns exec "${P}_$h" "$@"; }

# run NAME T_MAX: the three hosts' processes; logs in $WORK/NAME/logs.
run() {
  local out="$WORK/$1" args=("${SMALL[@]}" --config config/cn3.yaml --set "learner.t_max=$2"
                             --set learner.eval_interval=100000)
  mkdir -p "$out/logs"
  on learner "$NODES/learner_node" "${args[@]}" --out "$out" 2> "$out/logs/learner.log" &
  LEARNER=$!
  for i in 0 1 2; do on agents "$NODES/agent_node" "${args[@]}" --agent "$i" > "$out/logs/agent_$i.log" 2>&1 & done
  on sim "$NODES/sim_node" "${args[@]}" > "$out/logs/sim.log" 2>&1 &
}
run run 500
check "the simulator on its host finds the agents on theirs" wait_for 90 grep -q "running: 3 agents" "$WORK/run/logs/sim.log"
check "the first run trains to the end" wait_for 150 grep -q "done at 500 env steps" "$WORK/run/logs/sim.log"
wait "$LEARNER"
check "the learner on its host received all 500 steps" grep -q "\[learner\] done at 500 env steps: 500 transitions" "$WORK/run/logs/learner.log"
check "no zero-force step without a fault" grep -q "0 missed actions, 0 rejected" "$WORK/run/logs/sim.log"
wait_for 15 none_left

# Long enough that the agents rejoin before the run ends: the simulator runs as fast as the
# learner lets it while they are away (~110 env steps/s with an RDHNet cn3 gradient step of
# ~0.2 s), and rediscovery after the cut took 11-26 s here.
CUT=6000
run cut "$CUT"
S="$WORK/cut/logs/sim.log"
check "the second run runs" wait_for 90 grep -q "running: 3 agents" "$S"
sleep 3
ip -n "${P}_br" link set v2 down  # the agents' host loses its link
sleep 5
ip -n "${P}_br" link set v2 up
check "the simulator noticed the cut-off agents" grep -q "agent_0 lost" "$S"
check "they rejoin when the link returns" wait_for 60 at_least 2 "$S" "agent_0 joined"
check "the run ends" wait_for 300 grep -q "done at $CUT env steps" "$S"
wait "$LEARNER"
missed=$(sed -n "s/.*done at $CUT env steps; \([0-9]*\) missed actions.*/\1/p" "$S")
echo "link cut 5 s: $missed agent actions replaced by a zero force (of $((3 * CUT)))"
# How many steps the cut costs depends on how fast the simulator runs with no agent to wait for
# (as fast as the learner lets it) until they rejoin: 1842 on a quiet machine, 4275 beside a
# training run. What must hold: some steps, and the agents acting again for the rest of the run.
check "the cut cost some steps and not the run (missed $missed)" \
  test "${missed:-0}" -gt 0 -a "${missed:-0}" -lt $((3 * CUT * 95 / 100))
check "the learner received all $CUT steps" \
  grep -q "\[learner\] done at $CUT env steps: $CUT transitions" "$WORK/cut/logs/learner.log"
