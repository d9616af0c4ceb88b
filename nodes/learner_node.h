#pragma once
// The central learner process: reassembles the simulator's transitions into episodes
// (EpisodeAssembler: malformed slots rejected, incomplete episodes dropped, both counted), fills
// the replay buffer, takes one gradient step per training episode as the in-process trainer does,
// publishes versioned weights every runtime.weights_interval steps, logs the simulator's
// evaluations, checkpoints, and writes the same run folder as rdh_train.
#include <filesystem>
#include <memory>
#include <optional>

#include "learner/algorithm.h"
#include "learner/replay_buffer.h"
#include "nodes/episode_assembler.h"
#include "nodes/policy_input.h"
#include "nodes/progress.h"
#include "nodes/run_config.h"
#include "nodes/run_folder.h"
#include "nodes/runtime.h"

namespace rdh::nodes {

class LearnerNode {
 public:
  LearnerNode(const RunConfig& config, const std::filesystem::path& out, bool resume);
  // Until the simulator reports done (or a stop signal); ends with a checkpoint and the model.
  void Run();

  int64_t env_steps() const { return env_steps_; }
  uint64_t transitions() const { return assembler_.slots(); }

 private:
  void TakeTransitions();
  void Learn(uint32_t episode, learner::EpisodeBatch& data);
  void TakeEvaluations();
  void Publish();
  void UpdateStatus();
  void SaveCheckpoint();
  void LoadCheckpoint();
  void Finish();

  RunConfig config_;
  Topics topics_;
  sim::Env env_;
  PolicyLayout layout_;
  learner::EpisodeSpec spec_;
  learner::ReplayBuffer buffer_;
  EpisodeAssembler assembler_;
  std::unique_ptr<learner::Algorithm> algorithm_;
  RunFolder folder_;
  dds::Participant participant_;
  dds::Reader<msg::Transition> transitions_;
  dds::Reader<msg::Evaluation> evaluations_;
  dds::Reader<msg::NodeStatus> sim_status_;
  dds::Writer<msg::PolicyWeights> weights_;
  dds::WaitSet waitset_;
  StatusPublisher status_;
  Progress progress_;
  std::string sim_state_;

  int64_t env_steps_ = 0, episodes_ = 0, next_checkpoint_ = 0, last_episode_ = -1;
  uint64_t published_ = 0;
  double start_ = 0, wall_offset_ = 0;
  RowAccumulator rows_;
};

}  // namespace rdh::nodes
