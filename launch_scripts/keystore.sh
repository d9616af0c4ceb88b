#!/usr/bin/env bash
# Creates a DDS Security keystore for a run (docs/security.md): an identity CA and a permissions
# CA, one certificate and key per identity, the governance document and one permissions document
# per identity, each signed by the permissions CA. The layout is SROS2's, so ROS 2 nodes can be
# enrolled with the same CAs (`ros2 security create_enclave KEYSTORE /my_node`).
#   ./launch_scripts/keystore.sh KEYSTORE [--config config/<preset>.yaml | --agents N]
#                                [--agents-per-process K] [--protection sign|encrypt] [--days N]
# Identities (enclaves): /rdh/sim, /rdh/learner, /rdh/agent_0 .. /rdh/agent_<N-1>, /rdh/viewer;
# with --agents-per-process K also /rdh/agents_<first>-<last>, one per process of train.sh
# --agents-per-process K for any number of agents up to N (Cyclone's access control keeps one
# set of permissions per process and domain, so composed agents share their process's).
#   sim       publishes every agent's observation, the world state, episode summaries,
#             evaluations and transitions; reads the actions and the learner's status
#   learner   publishes the weights; reads transitions, evaluations and the simulator's status
#   agent_i   publishes agent i's action and status only; reads agent i's observation and the weights
#   agents_i-j  what agent_i .. agent_j may, together
#   viewer    reads every topic, publishes nothing (rdh_topic, dashboards)
# --protection sign (default) signs every sample and the discovery and liveliness traffic;
# encrypt also encrypts them (for networks you do not trust). No unauthenticated participant is
# let in. Certificates last --days (default 365). It refuses to touch an existing KEYSTORE.
# Needs only openssl.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

usage() { sed -n '2,21p' "$0"; }
keystore="" config="" agents="" per_process=1 protection=sign days=365
while (($#)); do
  case "$1" in
    --config) config="$2"; shift 2 ;;
    --agents) agents="$2"; shift 2 ;;
    --agents-per-process) per_process="${2:-}"; shift 2 ;;
    --protection) protection="$2"; shift 2 ;;
    --days) days="$2"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    -*) echo "keystore.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
    *) [[ -z "$keystore" ]] || { echo "keystore.sh: one KEYSTORE only ('$keystore', '$1')" >&2; exit 2; }
       keystore="$1"; shift ;;
  esac
done
[[ -n "$keystore" ]] || { usage >&2; exit 2; }
[[ ! -e "$keystore" ]] || { echo "keystore.sh: $keystore exists; refusing to overwrite a keystore (choose another path or remove it)" >&2; exit 2; }
case "$protection" in
  sign) kind=SIGN ;;
  encrypt) kind=ENCRYPT ;;
  *) echo "keystore.sh: --protection must be sign or encrypt, not '$protection'" >&2; exit 2 ;;
esac
[[ "$per_process" =~ ^[1-9][0-9]*$ ]] || { echo "keystore.sh: --agents-per-process must be an integer >= 1, not '$per_process'" >&2; exit 2; }
[[ "$days" =~ ^[1-9][0-9]*$ ]] || { echo "keystore.sh: --days must be a positive whole number, not '$days'" >&2; exit 2; }
if [[ -z "$agents" ]]; then
  config="${config:-$ROOT/config/cn3.yaml}"
  [[ -f "$config" ]] || { echo "keystore.sh: config $config not found" >&2; exit 2; }
  sim="${RDH_BUILD_DIR:-$ROOT/build}/nodes/sim_node"
  [[ -x "$sim" ]] || { echo "keystore.sh: $sim not built; run ./launch_scripts/setup.sh or give --agents N" >&2; exit 2; }
  agents="$("$sim" --config "$config" --num-agents)"
fi
[[ "$agents" =~ ^[1-9][0-9]*$ ]] || { echo "keystore.sh: --agents must be a positive whole number, not '$agents'" >&2; exit 2; }
command -v openssl >/dev/null || { echo "keystore.sh: openssl not found (apt-get install openssl)" >&2; exit 2; }

umask 077
tmp="$keystore.partial"
[[ ! -e "$tmp" ]] || { echo "keystore.sh: $tmp exists (an interrupted run?); remove it first" >&2; exit 2; }
mkdir -p "$tmp"/{public,private,enclaves}
trap 'rm -rf "$tmp"' EXIT
log="$tmp/openssl.log"
ssl() { openssl "$@" >>"$log" 2>&1 || { cat "$log" >&2; echo "keystore.sh: openssl $1 failed" >&2; exit 1; }; }

# Everything is valid from a day ago (hosts whose clocks differ by less than that accept each
# other) until --days from now, in the forms openssl and the permissions documents take (UTC).
start="$(date -u -d '-1 day' +%Y%m%d%H%M%SZ)"
end="$(date -u -d "+$days days" +%Y%m%d%H%M%SZ)"
not_before="$(date -u -d '-1 day' +%Y-%m-%dT%H:%M:%S)"
not_after="$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)"

# A minimal `openssl ca` set-up (it alone sets a start date). EC P-256 keys, SHA-256, as SROS2.
mkdir "$tmp/ca"
: > "$tmp/ca/index"
cat > "$tmp/ca/openssl.cnf" <<EOF
[ ca ]
default_ca = rdh_ca
[ rdh_ca ]
database = $tmp/ca/index
new_certs_dir = $tmp/ca
serial = $tmp/ca/serial
default_md = sha256
policy = rdh_policy
unique_subject = no
email_in_dn = no
[ rdh_policy ]
commonName = supplied
[ ca_ext ]
basicConstraints = critical, CA:true
keyUsage = critical, digitalSignature, keyCertSign, cRLSign
subjectKeyIdentifier = hash
[ identity_ext ]
basicConstraints = critical, CA:false
keyUsage = critical, digitalSignature, keyAgreement
subjectKeyIdentifier = hash
authorityKeyIdentifier = keyid
EOF
# certify SUBJECT KEY CERT EXTENSIONS [CA]: a new key and its certificate, signed by the key of
# CA (identity_ca, permissions_ca) or, without CA, by itself.
certify() {
  openssl rand -hex 16 > "$tmp/ca/serial"
  ssl req -new -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -sha256 -subj "$1" \
    -keyout "$2" -out "$tmp/ca/req.pem"
  local by=(-selfsign -keyfile "$2")
  [[ -z "${5:-}" ]] || by=(-cert "$tmp/public/$5.cert.pem" -keyfile "$tmp/private/$5.key.pem")
  ssl ca -batch -notext -config "$tmp/ca/openssl.cnf" "${by[@]}" -extensions "$4" \
    -startdate "$start" -enddate "$end" -in "$tmp/ca/req.pem" -out "$3"
}
for ca in identity permissions; do
  certify "/CN=rdhnet $ca CA" "$tmp/private/${ca}_ca.key.pem" "$tmp/public/${ca}_ca.cert.pem" ca_ext
done

# Every domain id Cyclone's access control takes (0..230; ROS 2 allows up to 232).
domains='<domains><id_range><min>0</min><max>230</max></id_range></domains>'
# Topic rules apply in order, first match. World state, episode summaries and status: anyone
# authenticated reads them, only their owner writes. Everything else (observations, actions,
# weights, transitions, evaluations): read and write access control.
topic_rule() {  # topic_rule EXPRESSION READ_AC
  cat <<EOF
        <topic_rule>
          <topic_expression>$1</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>$2</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>$kind</metadata_protection_kind>
          <data_protection_kind>$kind</data_protection_kind>
        </topic_rule>
EOF
}
{
  cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<!-- rdhnet governance ($protection): see launch_scripts/keystore.sh -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      $domains
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>$kind</discovery_protection_kind>
      <liveliness_protection_kind>$kind</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
EOF
  for t in 'rt/*world/state' 'rt/*sim/episodes' 'rt/*/status'; do topic_rule "$t" false; done
  topic_rule '*' true
  cat <<EOF
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
} > "$tmp/enclaves/governance.xml"
sign() {  # sign XML P7S: S/MIME signature by the permissions CA, as DDS Security expects
  ssl smime -sign -text -in "$1" -out "$2" \
    -signer "$tmp/public/permissions_ca.cert.pem" -inkey "$tmp/private/permissions_ca.key.pem"
}
sign "$tmp/enclaves/governance.xml" "$tmp/enclaves/governance.p7s"

# A topic of the run with or without a namespace: rt/agent_0/action and rt/<ns>/agent_0/action.
topics() {  # topics "A B ...": split on spaces, never globbed
  local -a list
  read -ra list <<<"$1"
  for t in "${list[@]}"; do echo "<topic>rt/$t</topic><topic>rt/*/$t</topic>"; done
}
# Every identity also publishes and reads ros_discovery_info, the ROS 2 graph (each process
# announces its node there, docs/ros2.md), and the two topics every rclcpp or rclpy node uses,
# /rosout and /parameter_events, as SROS2's policies grant every node: a ROS 2 node can then run
# in one of these enclaves (Ros2.secure).
graph="<topic>ros_discovery_info</topic><topic>rt/parameter_events</topic>"
grant() {  # grant NAME "PUBLISHED..." "SUBSCRIBED..."
  local pub="" sub=""
  pub="<publish><topics>$graph<topic>rt/rosout</topic>${2:+$(topics "$2")}</topics></publish>"
  sub="<subscribe><topics>$graph${3:+$(topics "$3")}</topics></subscribe>"
  [[ "$3" != '*' ]] || sub="<subscribe><topics><topic>*</topic></topics></subscribe>"
  cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="/rdh/$1">
      <subject_name>CN=/rdh/$1</subject_name>
      <validity><not_before>$not_before</not_before><not_after>$not_after</not_after></validity>
      <allow_rule>
        $domains
        $pub
        $sub
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
}
enclave() {  # enclave NAME "PUBLISHED..." "SUBSCRIBED..."
  local dir="$tmp/enclaves/rdh/$1"
  mkdir -p "$dir"
  certify "/CN=\/rdh\/$1" "$dir/key.pem" "$dir/cert.pem" identity_ext identity_ca
  grant "$1" "$2" "$3" > "$dir/permissions.xml"
  sign "$dir/permissions.xml" "$dir/permissions.p7s"
  ln -s ../../governance.p7s "$dir/governance.p7s"
  ln -s ../../../public/identity_ca.cert.pem "$dir/identity_ca.cert.pem"
  ln -s ../../../public/permissions_ca.cert.pem "$dir/permissions_ca.cert.pem"
}
enclave sim "agent_*/observation world/state sim/episodes sim/evaluation learner/transitions sim/status" \
            "agent_*/action learner/status"
enclave learner "learner/policy_weights learner/status" "learner/transitions sim/evaluation sim/status"
for ((i = 0; i < agents; i++)); do
  enclave "agent_$i" "agent_$i/action agent_$i/status" "agent_$i/observation learner/policy_weights"
done
# The processes of K composed agents for every agent count up to N start at 0, K, 2K, ... and
# end anywhere in their K (the last one of a run can be shorter): each gets the union of its
# agents' grants.
groups=0
for ((first = 0; first < agents; first += per_process)); do
  for ((last = first + 1; last < first + per_process && last < agents; last++)); do
    pub="" sub="learner/policy_weights"
    for ((i = first; i <= last; i++)); do pub+=" agent_$i/action agent_$i/status"; sub+=" agent_$i/observation"; done
    enclave "agents_$first-$last" "${pub# }" "$sub"
    groups=$((groups + 1))
  done
done
enclave viewer "" '*'

rm -rf "$log" "$tmp/ca"
trap - EXIT
mv "$tmp" "$keystore"
composed=""
((groups == 0)) || composed=", $groups for composed agents (agents_<first>-<last>, up to $per_process per process)"
echo "keystore.sh: $keystore: identity and permissions CAs, $((agents + 3 + groups)) enclaves under enclaves/rdh/ (sim, learner, agent_0..agent_$((agents - 1))$composed, viewer), $protection"
echo "keystore.sh: keep $keystore/private/ off the robots; copy public/ and the enclaves a host runs"
