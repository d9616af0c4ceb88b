#include "nodes/runtime/status.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <thread>

#include "nodes/base/input_error.h"
#include "nodes/base/process.h"

namespace rdh::nodes {

std::string RunOfProcess() {
  const char* run = std::getenv("RDH_RUN");
  return run ? run : "";
}

NamespaceGuard::NamespaceGuard(dds::Participant& p, const Topics& topics,
                               const std::vector<std::string>& roles)
    : participant_(&p), ns_(topics.ns), run_(RunOfProcess()), start_(MonotonicSeconds()) {
  const char* join = std::getenv("RDH_JOIN");
  skip_ = join && std::string(join) == "1";
  if (skip_) return;
  std::vector<std::string> watched = roles;
  for (const char* r : {"sim", "learner"}) {
    if (std::find(watched.begin(), watched.end(), r) == watched.end()) watched.push_back(r);
  }
  for (const std::string& r : watched) {
    const bool own = std::find(roles.begin(), roles.end(), r) != roles.end();
    watches_.emplace_back(r, own,
                          dds::Reader<msg::NodeStatus>(p, topics.Status(r), dds::Profile::kLatched,
                                                       0, /*others_only=*/true));
  }
}

void NamespaceGuard::Check() {
  if (skip_ || done_) return;
  for (Watch& w : watches_) {
    w.reader.Take([&](const msg::NodeStatus& s) {
      w.state = s.state ? s.state : "";
      w.run = s.run ? s.run : "";
      w.env_steps = s.env_steps;
      w.seen = true;
    });
    if (!w.seen || w.reader.AliveWriters() == 0) continue;
    if (w.state == node_state::kStopping || w.state == node_state::kDone) continue;
    const std::string& run = w.run;
    const bool other_run = !run.empty() && !run_.empty() && run != run_;
    if (!w.own && !other_run) continue;
    const std::string where = ns_.empty() ? "the root namespace" : "namespace '" + ns_ + "'";
    throw InputError(
        where + " (ROS_DOMAIN_ID " + std::to_string(dds::DomainFromEnvironment()) +
        ") already has a live " + w.role + (other_run ? " of another run" : "") + ": run folder " +
        (run.empty() ? "(none: started by hand)" : run) + ", " + w.state + " at " +
        std::to_string(w.env_steps) +
        " env steps. Stop it, or use another namespace (--set runtime.namespace=NAME); "
        "--join starts this one beside it");
  }
}

void NamespaceGuard::WaitSettled() {
  if (skip_ || done_) return;
  for (;;) {
    Check();
    if (MonotonicSeconds() - start_ >= kSettleSeconds) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  done_ = true;
  for (Watch& w : watches_) w.reader.Close(*participant_);
  watches_.clear();
}

StatusPublisher::StatusPublisher(dds::Participant& p, const Topics& topics, const std::string& node)
    : participant_(&p),
      writer_(p, topics.Status(node), dds::Profile::kLatched),
      node_(node),
      state_(node_state::kStarting),
      run_(RunOfProcess()),
      start_(MonotonicSeconds()) {
  status_.episode = -1;
}

void StatusPublisher::SetState(const std::string& state) {
  if (state == state_) return;
  state_ = state;
  Publish();
}

void StatusPublisher::Publish() {
  status_.node = const_cast<char*>(node_.c_str());
  status_.state = const_cast<char*>(state_.c_str());
  status_.run = const_cast<char*>(run_.c_str());
  last_ = MonotonicSeconds();
  status_.uptime = last_ - start_;
  status_.write_failures = participant_->write_failures();
  writer_.Write(status_);
}

void StatusPublisher::Tick() {
  if (MonotonicSeconds() - last_ >= 1.0) Publish();
}

}  // namespace rdh::nodes
