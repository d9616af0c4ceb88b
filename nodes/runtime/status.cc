#include "nodes/runtime/status.h"

#include "nodes/base/process.h"

namespace rdh::nodes {

StatusPublisher::StatusPublisher(dds::Participant& p, const Topics& topics, const std::string& node)
    : participant_(&p),
      writer_(p, topics.Status(node), dds::Profile::kLatched),
      node_(node),
      state_(node_state::kStarting),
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
  last_ = MonotonicSeconds();
  status_.uptime = last_ - start_;
  status_.write_failures = participant_->write_failures();
  writer_.Write(status_);
}

void StatusPublisher::Tick() {
  if (MonotonicSeconds() - last_ >= 1.0) Publish();
}

}  // namespace rdh::nodes
