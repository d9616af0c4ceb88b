#include "nodes/learner_node.h"

#include <torch/torch.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <thread>

#include "nodes/agent_factory.h"
#include "nodes/checkpoint.h"
#include "policy/weights.h"

namespace rdh::nodes {
namespace {

bool AllFinite(const dds_sequence_float& s) {
  for (uint32_t i = 0; i < s._length; ++i) {
    if (!std::isfinite(s._buffer[i])) return false;
  }
  return true;
}

void CopyInto(const torch::Tensor& dst, const dds_sequence_float& src) {
  std::memcpy(dst.data_ptr<float>(), src._buffer, src._length * sizeof(float));
}

// Chunks of this run's weights blob: the weights writer's history holds exactly the newest blob.
int32_t WeightsChunks(learner::Algorithm& algorithm) {
  const policy::AgentPolicy& p = algorithm.policy();
  const size_t bytes = policy::SaveWeights(p.module(), p.Architecture()).size();
  return static_cast<int32_t>(
      std::max<size_t>(1, (bytes + kWeightsChunkBytes - 1) / kWeightsChunkBytes));
}

}  // namespace

LearnerNode::LearnerNode(const RunConfig& config, const std::filesystem::path& out, bool resume)
    : config_(config),
      topics_{config.runtime.ns},
      env_(config.env),
      layout_(MakePolicyLayout(env_)),
      spec_(EpisodeSpecOf(env_)),
      buffer_(spec_, config.learner.buffer_size, config.seed + 1),
      algorithm_(MakeAlgorithm(config, layout_, env_)),
      folder_(out, resume),
      participant_("learner", dds::DomainFromEnvironment()),
      transitions_(participant_, topics_.Transitions(), dds::Profile::kLossless),
      evaluations_(participant_, topics_.Evaluation(), dds::Profile::kLossless),
      sim_status_(participant_, topics_.Status("sim"), dds::Profile::kLatched),
      weights_(participant_, topics_.Weights(), dds::Profile::kWeights, WeightsChunks(*algorithm_)),
      waitset_(participant_),
      status_(participant_, topics_, "learner"),
      progress_(0, config.learner.t_max) {
  torch::set_num_threads(config_.learner.threads);
  if (resume) {
    LoadCheckpoint();
    progress_ = Progress(env_steps_, config.learner.t_max);
  } else {
    folder_.WriteConfig(ToYaml(config_));
  }
  waitset_.Attach(transitions_.handle());
  waitset_.Attach(evaluations_.handle());
  waitset_.Attach(sim_status_.handle());
}

bool LearnerNode::Valid(const msg::Transition& m, std::string* why) const {
  const uint32_t n = spec_.num_agents, e = spec_.num_entities;
  auto size_is = [&](const auto& seq, uint32_t want, const char* field) {
    if (seq._length == want) return true;
    *why = std::string(field) + " has " + std::to_string(seq._length) + " values, expected " +
           std::to_string(want);
    return false;
  };
  if (m.step > static_cast<uint32_t>(spec_.episode_limit) ||
      m.last != (m.step == static_cast<uint32_t>(spec_.episode_limit))) {
    *why =
        "step " + std::to_string(m.step) + (m.last ? " marked last" : "") + " outside the episode";
    return false;
  }
  if (!size_is(m.state, spec_.state_dim, "state") ||
      !size_is(m.entity_pos, n * e * 2, "entity_pos") ||
      !size_is(m.entity_vel, n * e * 2, "entity_vel") || !size_is(m.own_vel, n * 2, "own_vel") ||
      !size_is(m.own_pos, n * 2, "own_pos") || !size_is(m.flat, n * spec_.flat_dim, "flat")) {
    return false;
  }
  if (!m.last && (!size_is(m.actions, n * spec_.action_dim, "actions") ||
                  !size_is(m.versions, n, "versions") || !size_is(m.missed, n, "missed"))) {
    return false;
  }
  for (const dds_sequence_float* s :
       {&m.state, &m.entity_pos, &m.entity_vel, &m.own_vel, &m.own_pos, &m.flat, &m.actions}) {
    if (!AllFinite(*s)) {
      *why = "a non-finite value";
      return false;
    }
  }
  if (!std::isfinite(m.reward)) {
    *why = "a non-finite reward";
    return false;
  }
  return true;
}

void LearnerNode::Store(const msg::Transition& m) {
  auto it = partial_.find(m.episode);
  if (it == partial_.end()) {
    Partial p{learner::EpisodeBatch::Zeros(spec_, 1), std::vector<bool>(spec_.episode_limit + 1),
              0};
    it = partial_.emplace(m.episode, std::move(p)).first;
  }
  Partial& p = it->second;
  const int t = static_cast<int>(m.step);
  learner::EpisodeBatch& d = p.data;
  CopyInto(d.state[0][t], m.state);
  CopyInto(d.entity_pos[0][t], m.entity_pos);
  CopyInto(d.entity_vel[0][t], m.entity_vel);
  CopyInto(d.own_vel[0][t], m.own_vel);
  CopyInto(d.own_pos[0][t], m.own_pos);
  CopyInto(d.flat[0][t], m.flat);
  if (!m.last) {
    CopyInto(d.actions[0][t], m.actions);
    d.reward[0][t] = m.reward;
    d.terminal[0][t] = m.terminal ? 1.0 : 0.0;
    d.filled[0][t] = 1.0;
    // The oldest weights among the agents that acted.
    uint64_t version = UINT64_MAX;
    for (uint32_t i = 0; i < m.versions._length; ++i) {
      if (!m.missed._buffer[i]) version = std::min(version, m.versions._buffer[i]);
    }
    d.version[0][t] = static_cast<int64_t>(version == UINT64_MAX ? 0 : version);
    ++slots_;
  }
  if (!p.got[t]) {
    p.got[t] = true;
    ++p.have;
  }
  if (p.have == spec_.episode_limit + 1) {
    learner::EpisodeBatch data = std::move(p.data);
    partial_.erase(it);
    Learn(m.episode, data);
  }
}

void LearnerNode::TakeTransitions() {
  std::vector<uint32_t> seen;
  transitions_.Take([&](const msg::Transition& m) {
    std::string why;
    if (!Valid(m, &why)) {
      ++rejected_;
      NodeLog("learner", "rejected a transition (episode %u step %u): %s", m.episode, m.step,
              why.c_str());
      return;
    }
    Store(m);
    seen.push_back(m.episode);
  });
  // An episode older than the newest by more than two can no longer complete (a restart lost
  // part of it): drop it.
  if (!seen.empty()) {
    const uint32_t newest = *std::max_element(seen.begin(), seen.end());
    for (auto it = partial_.begin(); it != partial_.end();) {
      if (it->first + 2 < newest) {
        ++dropped_;
        NodeLog("learner", "dropped episode %u: %d of %d slots arrived", it->first, it->second.have,
                spec_.episode_limit + 1);
        it = partial_.erase(it);
      } else {
        ++it;
      }
    }
  }
}

void LearnerNode::Learn(uint32_t episode, learner::EpisodeBatch& data) {
  buffer_.Add(data);
  const int64_t t = spec_.episode_limit;
  env_steps_ += t;
  ++episodes_;
  last_episode_ = episode;
  rows_.AddEpisode(data.reward.sum().item<double>(), t);
  const LearnerSection& l = config_.learner;
  if (buffer_.size() >= l.batch_size) {
    const learner::TrainStats s = algorithm_->Train(buffer_.Sample(l.batch_size));
    rows_.AddUpdate(s.loss, s.mean_q, s.grad_norm);
    if (algorithm_->gradient_steps() % config_.runtime.weights_interval == 0) Publish();
  }
  if (env_steps_ >= next_checkpoint_) {
    SaveCheckpoint();
    next_checkpoint_ += l.checkpoint_interval;
  }
  UpdateStatus();
  progress_.Tick(env_steps_);
}

void LearnerNode::Publish() {
  const std::vector<uint8_t> blob =
      policy::SaveWeights(algorithm_->policy().module(), algorithm_->policy().Architecture());
  PublishWeights(weights_, static_cast<uint64_t>(algorithm_->gradient_steps()),
                 algorithm_->policy().Architecture(), blob);
  ++published_;
}

void LearnerNode::TakeEvaluations() {
  evaluations_.Take([&](const msg::Evaluation& m) {
    const double now = MonotonicSeconds();
    const LogRow row =
        rows_.Take(static_cast<int64_t>(m.env_steps), static_cast<int64_t>(m.episodes), m.mean,
                   m.std, now, wall_offset_ + now - start_);
    folder_.Append(row);
    progress_.Row(row);
  });
}

void LearnerNode::UpdateStatus() {
  msg::NodeStatus& s = status_.status();
  s.policy_version = static_cast<uint64_t>(algorithm_->gradient_steps());
  s.episode = last_episode_;
  s.env_steps = static_cast<uint64_t>(env_steps_);
  s.received = slots_;
  s.rejected = rejected_;
  s.missed = dropped_;
  s.gradient_steps = static_cast<uint64_t>(algorithm_->gradient_steps());
  status_.Publish();
}

void LearnerNode::SaveCheckpoint() {
  torch::serialize::OutputArchive a;
  algorithm_->Save(a);
  buffer_.Save(a);
  a.write("learner_node.counters", torch::tensor({env_steps_, episodes_, next_checkpoint_}));
  a.write("learner_node.wall", torch::tensor({wall_offset_ + MonotonicSeconds() - start_},
                                             torch::TensorOptions().dtype(torch::kFloat64)));
  WriteArchive(folder_.checkpoint(), a);
}

void LearnerNode::LoadCheckpoint() {
  LoadCheckpointFile(folder_.checkpoint(), [this](torch::serialize::InputArchive& a) {
    algorithm_->Load(a);
    buffer_.Load(a);
    const torch::Tensor t = ReadTensor(a, "learner_node.counters");
    env_steps_ = t[0].item<int64_t>();
    episodes_ = t[1].item<int64_t>();
    next_checkpoint_ = t[2].item<int64_t>();
    wall_offset_ = ReadTensor(a, "learner_node.wall")[0].item<double>();
  });
}

void LearnerNode::Finish() {
  SaveCheckpoint();
  WriteModel(folder_.model(), algorithm_->policy());
  progress_.Done();
  NodeLog("learner",
          "%s at %lld env steps: %llu transitions, %lld gradient steps, %llu weight versions "
          "published, "
          "%llu rejected, %llu episodes dropped",
          StopRequested() ? "stopped" : "done", static_cast<long long>(env_steps_),
          static_cast<unsigned long long>(slots_),
          static_cast<long long>(algorithm_->gradient_steps()),
          static_cast<unsigned long long>(published_), static_cast<unsigned long long>(rejected_),
          static_cast<unsigned long long>(dropped_));
  UpdateStatus();
  status_.SetState(StopRequested() ? "stopping" : "done");
}

void LearnerNode::Run() {
  start_ = MonotonicSeconds();
  rows_.start = start_;
  Publish();  // the initial (or resumed) weights, latched for agents that join later
  UpdateStatus();
  status_.SetState("ready");
  NodeLog("learner", "ready: %s, %lld env steps so far, weights v%lld on %s",
          algorithm_->policy().Architecture().c_str(), static_cast<long long>(env_steps_),
          static_cast<long long>(algorithm_->gradient_steps()), topics_.Weights().c_str());
  double done_at = -1;
  while (!StopRequested()) {
    waitset_.Wait(std::chrono::milliseconds(100));
    TakeTransitions();
    TakeEvaluations();
    sim_status_.Take([&](const msg::NodeStatus& s) { sim_state_ = s.state ? s.state : ""; });
    if (sim_state_ == "done" && done_at < 0) done_at = MonotonicSeconds();
    // The simulator is done: take what is still in flight, then finish.
    if (done_at >= 0 && MonotonicSeconds() - done_at > 0.5) break;
    status_.Tick();
  }
  Finish();
}

}  // namespace rdh::nodes
