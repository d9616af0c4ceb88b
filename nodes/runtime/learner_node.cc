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
      guard_(participant_, topics_, {"learner"}),
      transitions_(participant_, topics_.Transitions(), dds::Profile::kLossless),
      evaluations_(participant_, topics_.Evaluation(), dds::Profile::kLatched),
      sim_status_(participant_, topics_.Status("sim"), dds::Profile::kLatched),
      weights_(participant_, topics_.Weights(), dds::Profile::kWeights,
               WeightsChunks(loop_.algorithm())),
      waitset_(participant_),
      status_(participant_, topics_, "learner"),
      progress_(loop_.env_steps(), config.learner.t_max) {
  // Every episode and evaluation accepted goes to the journal before it counts; a resumed
  // learner first replays what its predecessor accepted after the checkpoint.
  const TrainingLoop::JournalReplay r = loop_.OpenJournal();
  if (resume) {
    NodeLog("resume",
            "journal: replayed %lld episodes and %lld evaluations accepted after the checkpoint; "
            "at %lld env steps, episode %lld%s",
            static_cast<long long>(r.episodes), static_cast<long long>(r.rows),
            static_cast<long long>(loop_.env_steps()),
            static_cast<long long>(loop_.last_source_id()),
            r.discarded_bytes > 0
                ? (", " + std::to_string(r.discarded_bytes) + " bytes cut short discarded").c_str()
                : "");
    if (r.dropped_rows > 0) {
      NodeLog("resume", "%s: dropped %lld log rows the replayed state does not account for",
              loop_.folder().log().string().c_str(), static_cast<long long>(r.dropped_rows));
    }
  }
  assembler_.SetLastComplete(loop_.last_source_id());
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
  if (loop_.AddEpisode(data, data.reward.sum().item<double>(), episode) &&
      loop_.algorithm().gradient_steps() % config_.runtime.weights_interval == 0) {
    Publish();
  }
  // Ready until the first episode accepted: the simulator sends a restarted learner, ready,
  // what its predecessor had not acknowledged (SetState publishes only a change).
  status_.SetState(node_state::kRunning);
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
    // A restarted learner gets the latched last evaluation, which it may have logged already.
    if (loop_.IsLastRow(static_cast<int64_t>(m.env_steps), m.mean, m.std)) return;
    progress_.Row(loop_.AppendRow(static_cast<int64_t>(m.env_steps),
                                  static_cast<int64_t>(m.episodes), m.mean, m.std));
  });
}

void LearnerNode::UpdateStatus() {
  msg::NodeStatus& s = status_.status();
  s.policy_version = static_cast<uint64_t>(loop_.algorithm().gradient_steps());
  s.episode = loop_.last_source_id();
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
          "%llu rejected, %llu episodes dropped, %llu slots of accepted episodes sent again, "
          "%llu steps of an unfinished episode played again",
          StopRequested() ? "stopped" : "done", static_cast<long long>(loop_.env_steps()),
          static_cast<unsigned long long>(assembler_.slots()),
          static_cast<long long>(loop_.algorithm().gradient_steps()),
          static_cast<unsigned long long>(published_),
          static_cast<unsigned long long>(assembler_.rejected()),
          static_cast<unsigned long long>(assembler_.dropped()),
          static_cast<unsigned long long>(assembler_.duplicates()),
          static_cast<unsigned long long>(assembler_.replaced()));
  UpdateStatus();
  status_.SetState(StopRequested() ? node_state::kStopping : node_state::kDone);
}

void LearnerNode::Run() {
  guard_.WaitSettled();  // one run per namespace: exit 2 beside a live one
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
