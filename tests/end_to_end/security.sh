# DDS Security with real processes (docs/security.md): a keystore from keystore.sh; a secure
# train.sh run that ends as an open one does, while outsiders and insiders try what they must
# not: a participant without certificates and one from another keystore read and write nothing;
# agent 1's identity cannot read agent 0's observation, act for agent 0 or publish weights; a
# captured weights blob republished by anyone but the learner is never applied; an expired or
# foreign-CA certificate is refused with a message naming the file, before anything starts.
source "$(dirname "$0")/lib.sh"
cd "$SRC"
KS="$WORK/keystore"
check "keystore.sh creates a keystore for 3 agents" "$SRC/launch_scripts/keystore.sh" "$KS" --agents 3
"$SRC/launch_scripts/keystore.sh" "$KS" --agents 3 > "$WORK/again.out" 2>&1
check "keystore.sh refuses to overwrite it" grep -q "refusing to overwrite" "$WORK/again.out"
for e in sim learner agent_0 agent_1 agent_2 viewer; do
  check "enclave $e is SROS2's layout" test -s "$KS/enclaves/rdh/$e/cert.pem" -a -s "$KS/enclaves/rdh/$e/key.pem" \
    -a -s "$KS/enclaves/rdh/$e/permissions.p7s" -a -s "$KS/enclaves/rdh/$e/governance.p7s" \
    -a -s "$KS/enclaves/rdh/$e/identity_ca.cert.pem" -a -s "$KS/enclaves/rdh/$e/permissions_ca.cert.pem"
done
OTHER="$WORK/other_keystore"  # a valid keystore of another CA: its holders are strangers here
"$SRC/launch_scripts/keystore.sh" "$OTHER" --agents 3 > /dev/null || fail "second keystore"

# as IDENTITY COMMAND...: runs the command (or function) authenticated as /rdh/IDENTITY of $KS;
# stranger IDENTITY COMMAND...: the same identity of the other keystore, whose own permissions
# allow what it tries; anon IDENTITY COMMAND...: with no security (IDENTITY unused).
as() { ( export ROS_SECURITY_ENABLE=true ROS_SECURITY_KEYSTORE="$KS" ROS_SECURITY_ENCLAVE_OVERRIDE="/rdh/$1"; shift; "$@" ); }
stranger() { ( export ROS_SECURITY_ENABLE=true ROS_SECURITY_KEYSTORE="$OTHER" ROS_SECURITY_ENCLAVE_OVERRIDE="/rdh/$1"; shift; "$@" ); }
anon() { ( unset ROS_SECURITY_ENABLE; shift; "$@" ); }
# stall_counts: what readers on the transitions, agent 0's observations and the weights took in
# 12 s, as "T O W" (empty if the reader never printed: on a loaded machine a 6 s window once
# ended before the process had started).
stall_counts() {
  timeout -s INT 12 "$FAULT" stall "$NS" | tail -1 |
    sed -n 's/stall: \([0-9]*\) transitions, \([0-9]*\) observations, \([0-9]*\) weight chunks/\1 \2 \3/p'
}

# While a secure run trains: what every kind of participant can and cannot do.
start_train --secure "$KS" "${SMALL[@]}" --set learner.t_max=1000000 --out "$WORK/attacked"
check "the secure run says so" wait_for 30 grep -q "DDS Security on: 5 enclaves" "$WORK/train.out"
check "the secure run trains" wait_for 180 grep -q "steps [0-9]*/" "$WORK/train.out"

read -r t o w <<< "$(as viewer stall_counts)"
check "the viewer identity reads transitions, observations and weights ($t $o $w)" test "${t:-0}" -gt 0 -a "${o:-0}" -gt 0 -a "${w:-0}" -gt 0
# The positive controls of the absence checks below: what the run's own identities see.
as viewer "$TOPIC" list --wait 3 > "$WORK/list_viewer.out" 2>&1
check "the viewer identity discovers the run's topics ($(grep -c "$NS" "$WORK/list_viewer.out"))" \
  test "$(grep -c "$NS" "$WORK/list_viewer.out")" -gt 0
as agent_0 "$FAULT" action "rt/$NS/agent_0/action" --agent 0 --readers 1 > "$WORK/action_agent_0.out" 2>&1
check "agent_0's identity: its action writer matches the simulator's reader (it writes a NaN force, which the simulator rejects)" \
  grep -q "to 1 matched readers" "$WORK/action_agent_0.out"
for who in anon stranger; do
  read -r t o w <<< "$($who viewer stall_counts)"
  check "$who participant: 0 samples of transitions, observations, weights (got '$t $o $w')" test "$t $o $w" = "0 0 0"
  $who viewer "$TOPIC" list --wait 3 > "$WORK/list_$who.out" 2>&1
  check "$who participant: discovers none of the run's topics" test "$(grep -c "$NS" "$WORK/list_$who.out")" = 0
  # Waiting up to 5 s for a match, as agent_0's identity above got one.
  $who agent_0 "$FAULT" action "rt/$NS/agent_0/action" --agent 0 --readers 1 > "$WORK/action_$who.out" 2>&1
  check "$who participant: its action writer matches no reader" grep -q "to 0 matched readers" "$WORK/action_$who.out"
done
as viewer "$TOPIC" echo "rt/$NS/world/state" -n 1 --duration 10 > "$WORK/world.out" 2>&1
check "any identity reads the world state" grep -q "^step: " "$WORK/world.out"

# refused TOPIC FILE: the program in FILE was refused an entity on TOPIC by its own access
# control (Cyclone checks the permissions when the topic, writer or reader is created).
refused() { grep -Eqi "create (topic|writer|reader) *$1.*not allowed by security" "$2"; }
as agent_1 "$FAULT" action "rt/$NS/agent_0/action" --agent 0 > "$WORK/impostor.out" 2>&1
check "agent_1's identity cannot create a writer of agent_0's action" refused "rt/$NS/agent_0/action" "$WORK/impostor.out"
as agent_1 "$FAULT" weights "rt/$NS/learner/policy_weights" --version 99999999 --architecture x > "$WORK/forged.out" 2>&1
check "agent_1's identity cannot create a weights writer" refused "rt/$NS/learner/policy_weights" "$WORK/forged.out"
as agent_1 "$FAULT" world "rt/$NS/world/state" --duration 1 > "$WORK/world_forged.out" 2>&1
check "agent_1's identity cannot publish the world state" refused "rt/$NS/world/state" "$WORK/world_forged.out"
as agent_1 "$TOPIC" echo "rt/$NS/agent_0/observation" -n 1 --duration 5 > "$WORK/peek.out" 2>&1
check "agent_1's identity cannot read agent_0's observation" refused "rt/$NS/agent_0/observation" "$WORK/peek.out"

as viewer "$FAULT" capture "rt/$NS/learner/policy_weights" "$WORK/blob" > "$WORK/capture.out" 2>&1
check "a reader captures a weights blob" grep -q "captured weights v" "$WORK/capture.out"
for who in agent_1 viewer sim; do
  as "$who" "$FAULT" replay "rt/$NS/learner/policy_weights" "$WORK/blob" > "$WORK/replay_$who.out" 2>&1
  check "replay as $who: its weights writer is refused" refused "rt/$NS/learner/policy_weights" "$WORK/replay_$who.out"
done
for who in anon stranger; do
  $who learner "$FAULT" replay "rt/$NS/learner/policy_weights" "$WORK/blob" > "$WORK/replay_$who.out" 2>&1
  check "replay by the $who participant reaches no reader" grep -q "to 0 matched readers" "$WORK/replay_$who.out"
done
sleep 2
kill -INT "$TRAIN"
wait "$TRAIN"
check "the attacked run stops cleanly" grep -q "\[learner\] stopped at" "$WORK/attacked/logs/learner.log"
check "the simulator got no action from anyone else: it rejected only the malformed one agent_0's own identity sent above (1 rejected)" \
  grep -q "missed actions, 1 rejected" "$WORK/attacked/logs/sim.log"
for i in 0 1 2; do
  v=$(agent_version "$WORK/attacked" "$i")
  check "agent_$i acted with the learner's weights, never the replayed blob (v$v)" test -n "$v" -a "${v:-0}" -lt 1000000
  check "agent_$i rejected nothing: nothing forged reached it" grep -q " 0 messages rejected" "$WORK/attacked/logs/agent_$i.log"
done
check "no process left after the attacked run" none_left

# A secure run to its end ends as an open one does.
train_within 150 --secure "$KS" "${SMALL[@]}" --set learner.t_max=500 --set learner.eval_interval=250 \
  --out "$WORK/run" > "$WORK/train_full.out" 2>&1
rc=$?
check "the secure train.sh run finishes (exit $rc)" test "$rc" = 0
check_trained "$WORK/run" 500 3
"$SRC/launch_scripts/evaluate.sh" "$WORK/run" --secure "$KS" --episodes 2 --set "runtime.namespace=$NS" > "$WORK/evaluate.out" 2>&1
check "evaluate.sh --secure runs the trained model" grep -Eq "^mean return over 2 greedy episodes: -?[0-9]" "$WORK/evaluate.out"
check "no process left after the runs" none_left

# Bad certificates, made from agent_0's key with the keystore's own identity CA (expired) and
# with a CA of nobody's (foreign), each in a copy of the keystore.
cnf="$WORK/ca.cnf"
: > "$WORK/ca.index"
printf '[ca]\ndefault_ca=c\n[c]\ndatabase=%s\nnew_certs_dir=%s\nserial=%s/serial\ndefault_md=sha256\npolicy=p\nunique_subject=no\n[p]\ncommonName=supplied\n' \
  "$WORK/ca.index" "$WORK" "$WORK" > "$cnf"
openssl req -new -key "$KS/enclaves/rdh/agent_0/key.pem" -subj "/CN=\/rdh\/agent_0" -out "$WORK/req.pem" 2>/dev/null
for bad in expired foreign; do
  cp -r "$KS" "$WORK/$bad"
  cert="$WORK/$bad/enclaves/rdh/agent_0/cert.pem"
  if [[ "$bad" == expired ]]; then
    ca=(-cert "$KS/public/identity_ca.cert.pem" -keyfile "$KS/private/identity_ca.key.pem" -startdate 20200101000000Z -enddate 20200201000000Z)
  else
    openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -subj "/CN=nobody CA" -days 30 \
      -keyout "$WORK/foreign_ca.key" -out "$WORK/foreign_ca.pem" 2>/dev/null
    ca=(-cert "$WORK/foreign_ca.pem" -keyfile "$WORK/foreign_ca.key" -days 30)
  fi
  openssl rand -hex 8 > "$WORK/serial"
  openssl ca -batch -notext -config "$cnf" -name c "${ca[@]}" -in "$WORK/req.pem" -out "$cert" 2>"$WORK/ca_$bad.err" ||
    fail "openssl ca ($bad): $(cat "$WORK/ca_$bad.err")"
  "$SRC/launch_scripts/train.sh" --secure "$WORK/$bad" "${SMALL[@]}" --out "$WORK/run_$bad" > "$WORK/train_$bad.out" 2>&1
  rc=$?
  check "$bad certificate: train.sh stops with exit 2 (got $rc)" test "$rc" = 2
  check "$bad certificate: before any process starts" test ! -e "$WORK/run_$bad/logs"
  want="certificate expired on"
  [[ "$bad" == foreign ]] && want="not accepted by the identity CA"
  check "$bad certificate: the message names the file ($(head -c 300 "$WORK/train_$bad.out"))" \
    grep -q "DDS Security: $cert: $want" "$WORK/train_$bad.out"
  env ROS_SECURITY_ENABLE=true ROS_SECURITY_KEYSTORE="$WORK/$bad" "$NODES/agent_node" --config config/cn3.yaml \
    "${SMALL[@]}" --agent 0 > "$WORK/agent_$bad.out" 2>&1
  rc=$?
  check "$bad certificate: agent_node alone exits 2 naming the file (got $rc)" \
    test "$rc" = 2 -a "$(grep -c "DDS Security: $cert: $want" "$WORK/agent_$bad.out")" = 1
done
# Other broken enclaves, each in a copy of the keystore, checked as train.sh checks them.
broken() {  # broken NAME EDIT EXPECTED: EDIT runs in the copy's enclave of agent_0
  local d="$WORK/$1"
  cp -r "$KS" "$d"
  (cd "$d/enclaves/rdh/agent_0" && eval "$2")
  ROS_SECURITY_KEYSTORE="$d" "$BUILD/nodes/rdh_security" check /rdh/agent_0 > "$WORK/$1.out" 2>&1
  local rc=$?
  check "$1: refused (exit $rc) with '$3' ($(cat "$WORK/$1.out"))" test "$rc" = 2 -a "$(grep -c -- "$3" "$WORK/$1.out")" = 1
}
broken wrong_key 'cp ../agent_1/key.pem key.pem' "agent_0/key.pem: not the private key of"
broken other_grant 'rm permissions.p7s && cp ../agent_1/permissions.p7s .' "agent_0/permissions.p7s: grants 'CN=/rdh/agent_1'"
broken forged_grant 'sed "s/agent_1/agent_0/g" ../agent_1/permissions.p7s > permissions.p7s' \
  "agent_0/permissions.p7s: not signed by the permissions CA"
broken forged_governance 'rm governance.p7s && sed "s/>true</>false</" ../../governance.p7s > governance.p7s' \
  "agent_0/governance.p7s: not signed by the permissions CA"
broken no_key 'rm key.pem' "agent_0/key.pem: missing"
ROS_SECURITY_KEYSTORE="$KS" "$BUILD/nodes/rdh_security" check /rdh/agent_7 > "$WORK/absent.out" 2>&1
check "an enclave the keystore lacks is named" grep -q "enclave /rdh/agent_7 not found" "$WORK/absent.out"
check "no process left" none_left
