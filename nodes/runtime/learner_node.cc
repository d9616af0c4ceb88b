#include "nodes/runtime/learner_node.h"

#include <torch/torch.h>

#include <cstdio>

#include "nodes/run/agent_factory.h"
#include "nodes/run/checkpoint.h"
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
      assembler_(EpisodeSpecOf(env_)),
      loop_(config, env_, out, resume),
      participant_("learner", dds::DomainFromEnvironment()),
      transitions_(participant_, topics_.Transitions(), dds::Profile::kLossless),
      evaluations_(participant_, topics_.Evaluation(), dds::Profile::kLossless),
      sim_status_(participant_, topics_.Status("sim"), dds::Profile::kLatched),
      weights_(participant_, topics_.Weights(), dds::Profile::kWeights,
               WeightsChunks(loop_.algorithm())),
      waitset_(participant_),
      status_(participant_, topics_, "learner"),
      progress_(loop_.env_steps(), config.learner.t_max) {
  if (resume) {
    // The simulator resumes its count at the checkpoint's env steps (SimNode::Run): its next
    // evaluation's row and every later one come again, and so does the final test of a run
    // resumed at t_max.
    const int64_t env = loop_.env_steps();
    loop_.DropRowsFrom(
        env >= config.learner.t_max ? env : FirstEvaluationFrom(env, config.learner.eval_interval));
  }
  waitset_.Attach(transitions_.handle());
  waitset_.Attach(evaluations_.handle());
  waitset_.Attach(sim_status_.handle());
  if (config.runtime.ros_graph) {
    participant_.AnnounceNode(NodeNamespace(config.runtime.ns), "learner");
  }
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
  last_episode_ = episode;
  if (loop_.AddEpisode(data, data.reward.sum().item<double>()) &&
      loop_.algorithm().gradient_steps() % config_.runtime.weights_interval == 0) {
    Publish();
  }
  UpdateStatus();
  progress_.Tick(loop_.env_steps());
}

void LearnerNode::Publish() {
  const policy::AgentPolicy& p = loop_.algorithm().policy();
  PublishWeights(weights_, static_cast<uint64_t>(loop_.algorithm().gradient_steps()),
                 p.Architecture(), policy::SaveWeights(p.module(), p.Architecture()));
  ++published_;
}

void LearnerNode::TakeEvaluations() {
  evaluations_.Take([&](const msg::Evaluation& m) {
    progress_.Row(loop_.AppendRow(static_cast<int64_t>(m.env_steps),
                                  static_cast<int64_t>(m.episodes), m.mean, m.std));
  });
}

void LearnerNode::UpdateStatus() {
  msg::NodeStatus& s = status_.status();
  s.policy_version = static_cast<uint64_t>(loop_.algorithm().gradient_steps());
  s.episode = last_episode_;
  s.env_steps = static_cast<uint64_t>(loop_.env_steps());
  s.received = assembler_.slots();
  s.rejected = assembler_.rejected();
  s.missed = assembler_.dropped();
  s.gradient_steps = static_cast<uint64_t>(loop_.algorithm().gradient_steps());
  status_.Publish();
}

void LearnerNode::Finish() {
  loop_.Finish();
  progress_.Done();
  NodeLog("learner",
          "%s at %lld env steps: %llu transitions, %lld gradient steps, %llu weight versions "
          "published, "
          "%llu rejected, %llu episodes dropped",
          StopRequested() ? "stopped" : "done", static_cast<long long>(loop_.env_steps()),
          static_cast<unsigned long long>(assembler_.slots()),
          static_cast<long long>(loop_.algorithm().gradient_steps()),
          static_cast<unsigned long long>(published_),
          static_cast<unsigned long long>(assembler_.rejected()),
          static_cast<unsigned long long>(assembler_.dropped()));
  UpdateStatus();
  status_.SetState(StopRequested() ? node_state::kStopping : node_state::kDone);
}

void LearnerNode::Run() {
  loop_.BeginSession();
  Publish();  // the initial (or resumed) weights, latched for agents that join later
  UpdateStatus();
  status_.SetState(node_state::kReady);
  NodeLog("learner", "ready: %s, %lld env steps so far, weights v%lld on %s",
          loop_.algorithm().policy().Architecture().c_str(),
          static_cast<long long>(loop_.env_steps()),
          static_cast<long long>(loop_.algorithm().gradient_steps()), topics_.Weights().c_str());
  double done_at = -1;
  while (!StopRequested()) {
    waitset_.Wait(std::chrono::milliseconds(100));
    TakeTransitions();
    TakeEvaluations();
    sim_status_.Take([&](const msg::NodeStatus& s) { sim_state_ = s.state ? s.state : ""; });
    if (sim_state_ == node_state::kDone && done_at < 0) done_at = MonotonicSeconds();
    // The simulator is done: take what is still in flight, then finish.
    if (done_at >= 0 && MonotonicSeconds() - done_at > 0.5) break;
    status_.Tick();
  }
  Finish();
}

}  // namespace rdh::nodes
