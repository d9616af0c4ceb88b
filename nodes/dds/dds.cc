#include "nodes/dds/dds.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <optional>
#include <utility>

#include "nodes/base/process.h"
#include "nodes/dds/security.h"
#include "type_hashes.h"

namespace rdh::nodes::dds {

dds_entity_t Check(dds_entity_t rc, const std::string& what) {
  if (rc < 0) throw DdsError("DDS: " + what + ": " + dds_strretcode(rc));
  return rc;
}

uint32_t DomainFromEnvironment() {
  const char* v = std::getenv("ROS_DOMAIN_ID");
  if (!v || !*v) return 0;
  char* end = nullptr;
  const long d = std::strtol(v, &end, 10);
  if (*end != '\0' || d < 0 || d > 232) {
    throw std::invalid_argument(std::string("ROS_DOMAIN_ID='") + v + "': expected 0..232");
  }
  return static_cast<uint32_t>(d);
}

Qos::Qos(Profile profile, Endpoint endpoint, int32_t depth) : qos_(dds_create_qos()) {
  switch (profile) {
    case Profile::kLockstep:
      dds_qset_reliability(qos_, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
      dds_qset_history(qos_, DDS_HISTORY_KEEP_LAST, 8);
      dds_qset_durability(qos_, DDS_DURABILITY_VOLATILE);
      dds_qset_liveliness(qos_, DDS_LIVELINESS_AUTOMATIC, DDS_SECS(1));
      break;
    case Profile::kLossless:
      dds_qset_reliability(qos_, DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
      dds_qset_history(qos_, DDS_HISTORY_KEEP_ALL, 0);
      dds_qset_durability(qos_, DDS_DURABILITY_VOLATILE);
      dds_qset_liveliness(qos_, DDS_LIVELINESS_AUTOMATIC, DDS_SECS(1));
      break;
    case Profile::kLatched:
      dds_qset_reliability(qos_, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
      dds_qset_history(qos_, DDS_HISTORY_KEEP_LAST, 1);
      dds_qset_durability(qos_, DDS_DURABILITY_TRANSIENT_LOCAL);
      dds_qset_liveliness(qos_, DDS_LIVELINESS_AUTOMATIC, DDS_SECS(1));
      break;
    case Profile::kWeights:
      dds_qset_reliability(qos_, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
      dds_qset_history(qos_, DDS_HISTORY_KEEP_LAST, kWeightsHistory);
      dds_qset_durability(qos_, DDS_DURABILITY_TRANSIENT_LOCAL);
      dds_qset_liveliness(qos_, DDS_LIVELINESS_AUTOMATIC, DDS_SECS(1));
      break;
    case Profile::kRos2Default:
    case Profile::kRos2Latched:
      dds_qset_reliability(qos_, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
      dds_qset_history(qos_, DDS_HISTORY_KEEP_LAST, 10);
      dds_qset_durability(qos_, profile == Profile::kRos2Latched ? DDS_DURABILITY_TRANSIENT_LOCAL
                                                                 : DDS_DURABILITY_VOLATILE);
      dds_qset_liveliness(qos_, DDS_LIVELINESS_AUTOMATIC, DDS_INFINITY);
      break;
    case Profile::kRosGraph:
      dds_qset_reliability(qos_, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
      if (endpoint == Endpoint::kWriter) {
        dds_qset_history(qos_, DDS_HISTORY_KEEP_LAST, 1);
      } else {
        dds_qset_history(qos_, DDS_HISTORY_KEEP_ALL, 0);
      }
      dds_qset_durability(qos_, DDS_DURABILITY_TRANSIENT_LOCAL);
      dds_qset_liveliness(qos_, DDS_LIVELINESS_AUTOMATIC, DDS_INFINITY);
      break;
    case Profile::kSensorData:
      dds_qset_reliability(qos_, DDS_RELIABILITY_BEST_EFFORT, 0);
      dds_qset_history(qos_, DDS_HISTORY_KEEP_LAST, 5);
      dds_qset_durability(qos_, DDS_DURABILITY_VOLATILE);
      break;
  }
  if (depth > 0) dds_qset_history(qos_, DDS_HISTORY_KEEP_LAST, depth);
  // What a late-joining reader gets from a transient-local writer is set by the durability
  // service history, not the writer's own history, and Cyclone defaults it to keep-last 1: a
  // reader that matched after the learner published got only the last chunk of the weights and
  // never a whole blob. Keep as much history for late joiners as for live readers.
  dds_durability_kind_t durability;
  dds_history_kind_t history;
  int32_t kept = 1;
  if (endpoint == Endpoint::kWriter && dds_qget_durability(qos_, &durability) &&
      durability == DDS_DURABILITY_TRANSIENT_LOCAL && dds_qget_history(qos_, &history, &kept)) {
    dds_qset_durability_service(qos_, 0, history, kept, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED,
                                DDS_LENGTH_UNLIMITED);
  }
  if (endpoint == Endpoint::kReader) {
    dds_qset_liveliness(qos_, DDS_LIVELINESS_AUTOMATIC, DDS_INFINITY);
  }
}

Qos::~Qos() { dds_delete_qos(qos_); }

void Qos::IgnoreLocal() { dds_qset_ignorelocal(qos_, DDS_IGNORELOCAL_PARTICIPANT); }

void Qos::SetTypeHash(const char* dds_type_name) { dds::SetTypeHash(qos_, dds_type_name); }

void SetTypeHash(dds_qos_t* qos, const std::string& dds_type_name) {
  for (const auto& [type, hash] : msgs::kTypeHashes) {
    if (type == dds_type_name) {
      const std::string data = "typehash=" + std::string(hash) + ";";
      dds_qset_userdata(qos, data.data(), data.size());
      return;
    }
  }
  dds_qset_userdata(qos, nullptr, 0);
}

namespace {

// The enclave of this process's secure participants on each domain, and how many there are.
// Cyclone's access control plugin keeps one set of local permissions per domain and process:
// a second participant with another enclave would act under the first one's permissions.
std::mutex enclaves_mutex;
std::map<uint32_t, std::pair<std::string, int>> enclaves_in_use;

void ClaimEnclave(uint32_t domain, const std::string& enclave, const std::string& participant) {
  const std::lock_guard lock(enclaves_mutex);
  auto [it, first] = enclaves_in_use.try_emplace(domain, enclave, 0);
  if (!first && it->second.first != enclave) {
    throw DdsError("DDS Security: participant '" + participant + "' would authenticate as " +
                   enclave + ", but this process already has a participant on domain " +
                   std::to_string(domain) + " authenticated as " + it->second.first +
                   ": Cyclone's access control holds one set of permissions per process and "
                   "domain, so every participant of a process uses one enclave (composed "
                   "agents: /rdh/agents_<first>-<last>, from keystore.sh --agents-per-process)");
  }
  ++it->second.second;
}

void ReleaseEnclave(uint32_t domain) {
  const std::lock_guard lock(enclaves_mutex);
  const auto it = enclaves_in_use.find(domain);
  if (it != enclaves_in_use.end() && --it->second.second == 0) enclaves_in_use.erase(it);
}

}  // namespace

Participant::Participant(const std::string& name, uint32_t domain, const std::string& enclave)
    : name_(name), domain_(domain) {
  const std::optional<Enclave> secure =
      EnclaveFromEnvironment(enclave.empty() ? "/rdh/" + name : enclave);
  if (secure) {
    CheckEnclave(*secure);
    ClaimEnclave(domain, secure->name, name);
    enclave_ = secure->name;
  }
  dds_qos_t* qos = dds_create_qos();
  dds_qset_entity_name(qos, name.c_str());
  // As rmw announces a participant's enclave (the DDS Security identity it would use).
  const std::string user_data = "enclave=" +
                                (secure            ? secure->name
                                 : enclave.empty() ? "/rdh/" + name
                                                   : enclave) +
                                ";";
  dds_qset_userdata(qos, user_data.data(), user_data.size());
  if (secure) SetSecurityProperties(*secure, qos);
  handle_ = dds_create_participant(domain, qos, nullptr);
  dds_delete_qos(qos);
  if (handle_ < 0 && secure) {
    ReleaseEnclave(domain);
    throw DdsError(
        "DDS: create participant '" + name + "' with DDS Security (enclave " + secure->name + ", " +
        secure->dir + "): " + dds_strretcode(handle_) +
        "; Cyclone's reason is above (are the security plugins installed: libddsc0debian?)");
  }
  Check(handle_, "create participant '" + name + "' on domain " + std::to_string(domain) +
                     " (is CYCLONEDDS_URI a valid config file?)");
}

Participant::~Participant() {
  dds_delete(handle_);
  if (!enclave_.empty()) ReleaseEnclave(domain_);  // a secure participant holds its claim
}

void Participant::WriteFailed(const std::string& topic, dds_return_t rc) {
  ++write_failures_;
  const double now = MonotonicSeconds();
  if (now - last_log_ < 10.0) return;
  last_log_ = now;
  std::fprintf(stderr,
               "[%s] write to %s skipped (%s): a matched reader does not acknowledge; %llu "
               "writes skipped so far, going on\n",
               name_.c_str(), topic.c_str(), dds_strretcode(rc),
               static_cast<unsigned long long>(write_failures_));
}

dds_entity_t Participant::Topic(const dds_topic_descriptor_t* type, const std::string& name) {
  const dds_entity_t topic = dds_create_topic(handle_, type, name.c_str(), nullptr, nullptr);
  if (topic == DDS_RETCODE_NOT_ALLOWED_BY_SECURITY) {
    throw DdsError("DDS: create topic " + name + ": " + dds_strretcode(topic) + " (enclave " +
                   enclave_ + "'s permissions grant no publication or subscription of it)");
  }
  return Check(topic, "create topic " + name);
}

void Participant::AnnounceNode(const std::string& ns, const std::string& name) {
  // rmw_dds_common bounds both names to 256 characters.
  if (ns.empty() || ns.size() > 256 || name.empty() || name.size() > 256) {
    throw std::invalid_argument("ROS 2 node namespace and name must be 1..256 characters, got '" +
                                ns + "' and '" + name + "'");
  }
  node_ns_ = ns;
  node_name_ = name;
  if (graph_writer_ == 0) {
    dds_entity_t topic = 0;
    try {
      topic = Topic(MsgType<msg::ParticipantEntitiesInfo>::descriptor(), kRosDiscoveryTopic);
    } catch (const DdsError&) {
      if (enclave_.empty()) throw;
      // A keystore made before the graph was announced grants no ros_discovery_info: run on,
      // unannounced, and say how to get it.
      std::fprintf(stderr,
                   "[%s] not in the ROS 2 graph (ros2 node list): enclave %s may not publish "
                   "%s; a keystore from launch_scripts/keystore.sh grants it (or set "
                   "runtime.ros_graph: false)\n",
                   name_.c_str(), enclave_.c_str(), kRosDiscoveryTopic);
      return;
    }
    Qos qos(Profile::kRosGraph);
    qos.SetTypeHash(MsgType<msg::ParticipantEntitiesInfo>::descriptor()->m_typename);
    graph_writer_ = Check(dds_create_writer(handle_, topic, qos.get(), nullptr),
                          "create writer " + std::string(kRosDiscoveryTopic));
  }
  PublishGraph();
}

void Participant::AddEndpoint(dds_entity_t endpoint, bool writer) {
  dds_guid_t guid;
  Check(dds_get_guid(endpoint, &guid), "get endpoint GUID");
  (writer ? writers_ : readers_).push_back(guid);
  if (graph_writer_ != 0) PublishGraph();
}

void Participant::RemoveEndpoint(dds_entity_t endpoint, bool writer) {
  dds_guid_t guid;
  Check(dds_get_guid(endpoint, &guid), "get endpoint GUID");
  std::vector<dds_guid_t>& list = writer ? writers_ : readers_;
  std::erase_if(list, [&](const dds_guid_t& g) { return std::memcmp(g.v, guid.v, 16) == 0; });
  if (graph_writer_ != 0) PublishGraph();
}

void Participant::PublishGraph() {
  // [n] GUIDs -> Gids (the same 16 bytes; rmw_cyclonedds copies the GUID into the Gid too).
  const auto gids = [](const std::vector<dds_guid_t>& guids) {
    std::vector<msg::Gid> out(guids.size());
    for (size_t i = 0; i < guids.size(); ++i) std::memcpy(out[i].data, guids[i].v, 16);
    return out;
  };
  std::vector<msg::Gid> readers = gids(readers_), writers = gids(writers_);
  msg::NodeEntitiesInfo node{};
  std::snprintf(node.node_namespace, sizeof node.node_namespace, "%s", node_ns_.c_str());
  std::snprintf(node.node_name, sizeof node.node_name, "%s", node_name_.c_str());
  Borrow(node.reader_gid_seq, readers);
  Borrow(node.writer_gid_seq, writers);
  msg::ParticipantEntitiesInfo info{};
  dds_guid_t self;
  Check(dds_get_guid(handle_, &self), "get participant GUID");
  std::memcpy(info.gid.data, self.v, 16);
  info.node_entities_info_seq._maximum = info.node_entities_info_seq._length = 1;
  info.node_entities_info_seq._buffer = &node;
  info.node_entities_info_seq._release = false;
  Check(dds_write(graph_writer_, &info), "write " + std::string(kRosDiscoveryTopic));
}

WaitSet::WaitSet(Participant& p)
    : handle_(Check(dds_create_waitset(p.handle()), "create waitset")) {}

WaitSet::WaitSet() : handle_(Check(dds_create_waitset(DDS_CYCLONEDDS_HANDLE), "create waitset")) {}

WaitSet::~WaitSet() { dds_delete(handle_); }  // (already gone if its participant went first)

void WaitSet::Attach(dds_entity_t reader) {
  const dds_entity_t cond =
      Check(dds_create_readcondition(reader, DDS_ANY_STATE), "read condition");
  Check(dds_waitset_attach(handle_, cond, cond), "waitset attach");
}

bool WaitSet::Wait(std::chrono::milliseconds timeout) {
  const dds_return_t n = dds_waitset_wait(handle_, nullptr, 0, DDS_MSECS(timeout.count()));
  Check(n, "waitset wait");
  return n > 0;
}

}  // namespace rdh::nodes::dds
