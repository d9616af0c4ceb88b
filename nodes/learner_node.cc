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
      assembler_(spec_),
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

void LearnerNode::TakeTransitions() {
  std::optional<uint32_t> newest;
  std::vector<EpisodeAssembler::Complete> complete;
  transitions_.Take([&](const msg::Transition& m) {
    const uint64_t rejected = assembler_.rejected();
    std::optional<EpisodeAssembler::Complete> done = assembler_.Add(m);
    if (assembler_.rejected() != rejected) {
      NodeLog("learner", "rejected a transition (episode %u step %u): %s", m.episode, m.step,
              assembler_.last_error().c_str());
      return;
    }
    newest = std::max(newest.value_or(0), m.episode);
    if (done) complete.push_back(std::move(*done));
  });
  for (EpisodeAssembler::Complete& c : complete) Learn(c.episode, c.data);
  // An episode older than the newest by more than two can no longer complete (a restart lost
  // part of it): drop it.
  if (newest) {
    for (const std::string& d : assembler_.DropStale(*newest)) {
      NodeLog("learner", "dropped %s", d.c_str());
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
  s.received = assembler_.slots();
  s.rejected = assembler_.rejected();
  s.missed = assembler_.dropped();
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
          static_cast<unsigned long long>(assembler_.slots()),
          static_cast<long long>(algorithm_->gradient_steps()),
          static_cast<unsigned long long>(published_),
          static_cast<unsigned long long>(assembler_.rejected()),
          static_cast<unsigned long long>(assembler_.dropped()));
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
