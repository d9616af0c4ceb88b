#pragma once
// The central learner process: reassembles the simulator's transitions into episodes
// (EpisodeAssembler: malformed slots rejected, incomplete episodes dropped, both counted), feeds
// them to the TrainingLoop the in-process trainer also uses (replay buffer, one gradient step per
// training episode, log rows, checkpoints, the same run folder as rdh_train), publishes versioned
// weights every runtime.weights_interval gradient steps and logs the simulator's evaluations.
// What it accepts goes to the episode journal first: restarted with --resume after a crash, it
// replays the journal onto the checkpoint and is where it was, and the simulator sends it again
// the episodes its status had not acknowledged (SimNode::TrackLearner).
#include <filesystem>
#include <memory>
#include <optional>

#include "nodes/base/process.h"
#include "nodes/dds/topics.h"
#include "nodes/run/policy_input.h"
#include "nodes/run/progress.h"
#include "nodes/run/run_config.h"
#include "nodes/run/training_loop.h"
#include "nodes/runtime/episode_assembler.h"
#include "nodes/runtime/status.h"
#include "nodes/runtime/weights_stream.h"

namespace rdh::nodes {

class LearnerNode {
 public:
  LearnerNode(const RunConfig& config, const std::filesystem::path& out, bool resume);
  // Until the simulator reports done (or a stop signal); ends with a checkpoint and the model.
  void Run();

  int64_t env_steps() const { return loop_.env_steps(); }
  uint64_t transitions() const { return assembler_.slots(); }

 private:
  void TakeTransitions();
  void Learn(uint32_t episode, learner::EpisodeBatch& data);
  void TakeEvaluations();
  void Publish();
  void UpdateStatus();
  void Finish();

  RunConfig config_;
  Topics topics_;
  sim::Env env_;
  EpisodeAssembler assembler_;
  TrainingLoop loop_;
  dds::Participant participant_;
  NamespaceGuard guard_;
  dds::Reader<msg::Transition> transitions_;
  dds::Reader<msg::Evaluation> evaluations_;
  dds::Reader<msg::NodeStatus> sim_status_;
  dds::Writer<msg::PolicyWeights> weights_;
  dds::WaitSet waitset_;
  StatusPublisher status_;
  Progress progress_;
  std::string sim_state_;

  uint64_t published_ = 0;
};

}  // namespace rdh::nodes
