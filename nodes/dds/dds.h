#pragma once
// A thin C++ layer over Cyclone DDS's C API: RAII entities, the project's QoS profiles, typed
// writers and readers over the idlc-generated types, and waiting with a timeout. Nothing here runs
// on Cyclone's threads: nodes take samples in their own loop.
#include <dds/dds.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <functional>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "nodes/base/ros_names.h"
#include "nodes/dds/msgs.h"

namespace rdh::nodes::dds {

class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws DdsError naming `what` when `rc` is a negative DDS return code; returns `rc` otherwise.
dds_entity_t Check(dds_entity_t rc, const std::string& what);

// The domain every process joins: $ROS_DOMAIN_ID (as in ROS 2) or 0. Throws on a bad value.
uint32_t DomainFromEnvironment();

// The QoS of each stream (docs/runtime.md explains each choice).
enum class Profile {
  kLockstep,     // observations, actions: reliable, keep-last 8, volatile, liveliness 1 s
  kLossless,     // transitions, evaluations: reliable, keep-all (the writer blocks, never drops)
  kLatched,      // status: reliable, transient-local, keep-last 1
  kWeights,      // weights chunks: reliable, transient-local, keep-last kWeightsHistory (keyless,
                 // as ROS 2 messages are: the history holds every chunk of the newest blob)
  kSensorData,   // world state, episode summaries: best effort, keep-last 5 (ROS 2 sensor data)
  kRos2Default,  // what a ROS 2 node uses unless told otherwise: reliable, keep-last 10, volatile,
                 // infinite liveliness lease (for tools and tests that act as a ROS 2 peer)
  kRos2Latched,  // the same, transient-local (a ROS 2 subscription to a latched topic)
  kRosGraph,     // ros_discovery_info, as rmw has it: reliable, transient-local, infinite lease;
                 // keep-last 1 writing (each participant's newest), keep-all reading (every one's)
};
// The ROS 2 graph topic (rmw names it without the rt/ prefix: avoid_ros_namespace_conventions).
inline constexpr const char* kRosDiscoveryTopic = "ros_discovery_info";

// Chunks of one weights blob the weights topic's history holds: blobs up to 16 x 512 KiB.
inline constexpr int32_t kWeightsHistory = 16;

// Which end a QoS is for. Writers offer a 1 s liveliness lease so that a dead process is noticed
// within about a second; readers request an infinite one, so that they match any writer,
// including ROS 2 publishers, whose default lease is infinite (a reader requesting 1 s would
// refuse them). A reader still follows each writer's own offered lease.
enum class Endpoint { kWriter, kReader };

class Qos {
 public:
  // `depth` > 0 overrides the profile's keep-last depth.
  explicit Qos(Profile profile, Endpoint endpoint = Endpoint::kWriter, int32_t depth = 0);
  ~Qos();
  // Announces the ROS 2 type hash of `dds_type_name` (one of idl/'s wire types; others get none)
  // in USER_DATA, as rmw does ("typehash=RIHS01_...;"): ROS 2 tools show it, and rmw warns for
  // every endpoint it discovers without one.
  void SetTypeHash(const char* dds_type_name);
  // A reader that matches no writer of its own participant (a node's check of its namespace
  // beside its own status writer).
  void IgnoreLocal();
  Qos(const Qos&) = delete;
  Qos& operator=(const Qos&) = delete;
  const dds_qos_t* get() const { return qos_; }

 private:
  dds_qos_t* qos_;
};

// Owns a participant and, through it, every entity created from it.
class Participant {
 public:
  // `name` appears in the discovery data (`rdh_topic info`). With DDS Security on
  // (nodes/dds/security.h) the participant authenticates as `enclave`, by default /rdh/<name>,
  // after its files are checked. Every secure participant of a process on one domain must use
  // the same enclave (Cyclone's access control keeps one set of local permissions there): another
  // one throws DdsError before anything is created.
  Participant(const std::string& name, uint32_t domain, const std::string& enclave = "");
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;
  dds_entity_t handle() const { return handle_; }
  const std::string& name() const { return name_; }
  dds_entity_t Topic(const dds_topic_descriptor_t* type, const std::string& name);

  // Writes of this participant's writers that timed out and were skipped (see Writer::Write).
  uint64_t write_failures() const { return write_failures_; }

  // Makes this participant ROS 2 node `ns`/`name` (ns "/rdh", name "sim") in the ROS 2 graph, as
  // rmw does: it publishes ros_discovery_info (rmw_dds_common's ParticipantEntitiesInfo, Jazzy's
  // layout; reliable, transient-local, keep-last 1) with its GUID and its endpoints' GUIDs, and
  // again whenever an endpoint is added. `ros2 node list` and `ros2 node info` read it.
  void AnnounceNode(const std::string& ns, const std::string& name);
  // Called by Writer and Reader for every endpoint they create (the node's entities), and when
  // one is deleted before its participant (Reader::Close).
  void AddEndpoint(dds_entity_t endpoint, bool writer);
  void RemoveEndpoint(dds_entity_t endpoint, bool writer);
  // Counts a skipped write; logs "[name] ..." on stderr at most once per 10 s.
  void WriteFailed(const std::string& topic, dds_return_t rc);

 private:
  dds_entity_t handle_;
  std::string name_;
  uint32_t domain_;
  // The DDS Security enclave (claimed on domain_), empty when security is off.
  std::string enclave_;
  uint64_t write_failures_ = 0;
  double last_log_ = -1e9;
  // The ROS 2 graph: the node this participant is (empty until AnnounceNode) and its endpoints.
  void PublishGraph();
  std::string node_ns_, node_name_;
  std::vector<dds_guid_t> readers_, writers_;
  dds_entity_t graph_writer_ = 0;
};

template <typename T>
class Writer {
 public:
  Writer() = default;
  Writer(Participant& p, const std::string& topic, Profile profile, int32_t depth = 0)
      : participant_(&p) {
    Qos qos(profile, Endpoint::kWriter, depth);
    qos.SetTypeHash(MsgType<T>::descriptor()->m_typename);
    handle_ = Check(
        dds_create_writer(p.handle(), p.Topic(MsgType<T>::descriptor(), topic), qos.get(), nullptr),
        "create writer " + topic);
    topic_ = topic;
    p.AddEndpoint(handle_, true);
  }
  // Writes a sample. A reliable write blocks while a matched reader holds the writer's history
  // full (it stopped acknowledging: a suspended tool, a host asleep) for at most the QoS's max
  // blocking time, until that reader's participant lease ends. A write that still times out is
  // skipped and counted in the participant's write_failures (logged at most once per 10 s) and
  // Write returns false: no write ends the process. Any other error throws.
  bool Write(const T& sample) const {
    const dds_return_t rc = dds_write(handle_, &sample);
    if (rc == DDS_RETCODE_TIMEOUT || rc == DDS_RETCODE_OUT_OF_RESOURCES) {
      participant_->WriteFailed(topic_, rc);
      return false;
    }
    Check(rc, "write " + topic_);
    return true;
  }
  // Readers currently matched (discovered and compatible).
  uint32_t Matched() const {
    dds_publication_matched_status_t s;
    Check(dds_get_publication_matched_status(handle_, &s), "matched status " + topic_);
    return s.current_count;
  }
  dds_entity_t handle() const { return handle_; }
  const std::string& topic() const { return topic_; }

 private:
  Participant* participant_ = nullptr;
  dds_entity_t handle_ = 0;
  std::string topic_;
};

template <typename T>
class Reader {
 public:
  Reader() = default;
  // `others_only`: writers of other participants only (Qos::IgnoreLocal).
  Reader(Participant& p, const std::string& topic, Profile profile, int32_t depth = 0,
         bool others_only = false) {
    Qos qos(profile, Endpoint::kReader, depth);
    qos.SetTypeHash(MsgType<T>::descriptor()->m_typename);
    if (others_only) qos.IgnoreLocal();
    handle_ = Check(
        dds_create_reader(p.handle(), p.Topic(MsgType<T>::descriptor(), topic), qos.get(), nullptr),
        "create reader " + topic);
    topic_ = topic;
    p.AddEndpoint(handle_, false);
  }
  // Deletes the reader before its participant (it leaves the node's ROS 2 graph entry too).
  void Close(Participant& p) {
    if (handle_ == 0) return;
    p.RemoveEndpoint(handle_, false);
    dds_delete(handle_);
    handle_ = 0;
  }
  // Takes every available sample, calling `f` on each valid one (the sample is a loan: copy what
  // you keep). Returns the number of valid samples.
  int Take(const std::function<void(const T&)>& f) const {
    int taken = 0;
    constexpr int kBatch = 32;
    void* buf[kBatch] = {};
    dds_sample_info_t info[kBatch];
    for (;;) {
      std::fill(buf, buf + kBatch, nullptr);  // null: ask Cyclone to loan its own buffers
      const dds_return_t n = dds_take(handle_, buf, info, kBatch, kBatch);
      Check(n, "take " + topic_);
      for (int i = 0; i < n; ++i) {
        if (info[i].valid_data) {
          f(*static_cast<const T*>(buf[i]));
          ++taken;
        }
      }
      if (n > 0) dds_return_loan(handle_, buf, n);
      if (n < kBatch) return taken;
    }
  }
  // Writers alive on this topic (liveliness): 0 once every writer died or left.
  uint32_t AliveWriters() const {
    dds_liveliness_changed_status_t s;
    Check(dds_get_liveliness_changed_status(handle_, &s), "liveliness " + topic_);
    return s.alive_count;
  }
  dds_entity_t handle() const { return handle_; }
  const std::string& topic() const { return topic_; }

 private:
  dds_entity_t handle_ = 0;
  std::string topic_;
};

// Sets USER_DATA to the ROS 2 type hash of `dds_type_name` ("typehash=RIHS01_...;", as rmw
// announces it) when it is one of idl/'s wire types, and clears USER_DATA otherwise (a foreign
// type's hash is not known). Qos does it for the typed endpoints; the topic tools' raw ones call
// it directly.
void SetTypeHash(dds_qos_t* qos, const std::string& dds_type_name);

// Blocks the calling thread until one of the attached readers has data or the timeout passes.
class WaitSet {
 public:
  explicit WaitSet(Participant& p);
  WaitSet();  // for entities of any participant of this process
  ~WaitSet();
  WaitSet(const WaitSet&) = delete;
  WaitSet& operator=(const WaitSet&) = delete;
  void Attach(dds_entity_t reader);
  // True when something became available before `timeout`.
  bool Wait(std::chrono::milliseconds timeout);

 private:
  dds_entity_t handle_;
};

// A sequence field that borrows `v`'s storage for a write (the vector must outlive the write; a
// write only reads it, so a const vector lends it too).
template <typename Seq, typename V>
void Borrow(Seq& seq, const V& v) {
  using E = std::remove_pointer_t<decltype(seq._buffer)>;
  seq._maximum = seq._length = static_cast<uint32_t>(v.size());
  seq._buffer = const_cast<E*>(v.data());
  seq._release = false;
}

template <typename Seq>
auto View(const Seq& seq) {
  using E = std::remove_pointer_t<decltype(seq._buffer)>;
  return std::span<const E>(seq._buffer, seq._length);
}

}  // namespace rdh::nodes::dds
