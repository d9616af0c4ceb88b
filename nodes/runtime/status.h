#pragma once
// A node's heartbeat on its status topic (rt/<ns>/<node>/status, latched): what rdh_topic echo and
// the launch scripts read to see each process's state, version and counters.
#include <string>
#include <utility>
#include <vector>

#include "nodes/dds/dds.h"
#include "nodes/dds/topics.h"

namespace rdh::nodes {

// NodeStatus.state's values (the message's STATE_ constants): starting until set up, then ready,
// running while stepping or training (the simulator; the learner once it has accepted an
// episode), stopping on a signal, done at the budget.
namespace node_state {
inline constexpr const char* kStarting = rdhnet_msgs_msg_NodeStatus_Constants_STATE_STARTING;
inline constexpr const char* kReady = rdhnet_msgs_msg_NodeStatus_Constants_STATE_READY;
inline constexpr const char* kRunning = rdhnet_msgs_msg_NodeStatus_Constants_STATE_RUNNING;
inline constexpr const char* kStopping = rdhnet_msgs_msg_NodeStatus_Constants_STATE_STOPPING;
inline constexpr const char* kDone = rdhnet_msgs_msg_NodeStatus_Constants_STATE_DONE;
}  // namespace node_state

// The run this process serves: RDH_RUN, which train.sh and evaluate.sh set to the run folder
// for every process they start (empty when started by hand). It goes in every status (run).
std::string RunOfProcess();

// One run per namespace. A node, before it acts, looks at the latched statuses of the nodes it
// must not run beside (other participants' only): a live process in its own role (the same
// agent, a second simulator or learner), or a live simulator or learner of another run (both
// runs known and different). Live: its status writer alive and its state neither stopping nor
// done. It throws InputError (exit 2) naming the namespace, the other node, its run folder and
// state. RDH_JOIN=1 (the launch scripts' --join) skips it.
class NamespaceGuard {
 public:
  // `roles`: this process's status topics (sim, learner, agent_0, ...).
  NamespaceGuard(dds::Participant& p, const Topics& topics, const std::vector<std::string>& roles);
  // Throws on a conflict seen so far.
  void Check();
  // Checks until discovery has had time to bring a live node's latched status (kSettleSeconds
  // since construction); then never again, so a run that was there first is never the one to
  // go, and the readers are deleted.
  void WaitSettled();
  static constexpr double kSettleSeconds = 1.5;

 private:
  struct Watch {
    Watch(std::string r, bool o, dds::Reader<msg::NodeStatus> rd)
        : role(std::move(r)), own(o), reader(std::move(rd)) {}
    std::string role;
    bool own;  // one of this process's roles
    dds::Reader<msg::NodeStatus> reader;
    bool seen = false;  // the newest status taken
    std::string state, run;
    uint64_t env_steps = 0;
  };
  dds::Participant* participant_;
  std::string ns_, run_;
  std::vector<Watch> watches_;
  double start_;
  bool skip_, done_ = false;
};

// Publish() on every change, Tick() at most 1 Hz.
class StatusPublisher {
 public:
  StatusPublisher(dds::Participant& p, const Topics& topics, const std::string& node);
  msg::NodeStatus& status() { return status_; }
  void SetState(const std::string& state);
  const std::string& state() const { return state_; }
  void Publish();
  void Tick();

 private:
  dds::Participant* participant_;
  dds::Writer<msg::NodeStatus> writer_;
  std::string node_, state_, run_;
  msg::NodeStatus status_{};
  double start_, last_ = -1e9;
};

}  // namespace rdh::nodes
