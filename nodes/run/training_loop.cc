#include "nodes/run/training_loop.h"

#include <torch/torch.h>

#include "nodes/base/process.h"
#include "nodes/run/agent_factory.h"
#include "nodes/run/checkpoint.h"
#include "nodes/run/seeds.h"

namespace rdh::nodes {
namespace {

// The loop's checkpoint keys. Checkpoints of format 1 kept the same values under the in-process
// trainer's keys (with its next evaluation) or the DDS learner's (without the row sums).
constexpr const char* kCounters = "loop.counters";  // env_steps, episodes, next_checkpoint, and
                                                    // the row's episodes, updates, env_steps
constexpr const char* kSums = "loop.sums";  // the row's return, loss, Q, grad sums; wall time

}  // namespace

TrainingLoop::TrainingLoop(const RunConfig& config, const sim::Env& env,
                           const std::filesystem::path& out, bool resume, CheckpointExtras extras)
    : config_(config),
      layout_(MakePolicyLayout(env)),
      episode_limit_(env.config().episode_limit),
      buffer_(EpisodeSpecOf(env), config.learner.buffer_size, seeds::Replay(config.seed)),
      algorithm_(MakeAlgorithm(config, layout_, env)),
      folder_(out, resume),
      extras_(std::move(extras)) {
  torch::set_num_threads(config_.learner.threads);
  if (resume) {
    LoadCheckpoint();
  } else {
    folder_.WriteConfig(ToYaml(config_));
  }
}

double TrainingLoop::WallTime() const {
  return start_ < 0 ? wall_offset_ : wall_offset_ + MonotonicSeconds() - start_;
}

void TrainingLoop::BeginSession() {
  wall_offset_ = WallTime();
  start_ = MonotonicSeconds();
  rows_.start = start_;
}

bool TrainingLoop::AddEpisode(const learner::EpisodeBatch& episode, double train_return) {
  buffer_.Add(episode);
  env_steps_ += episode_limit_;
  ++episodes_;
  rows_.AddEpisode(train_return, episode_limit_);
  bool trained = false;
  if (buffer_.size() >= config_.learner.batch_size) {
    const learner::TrainStats s = algorithm_->Train(buffer_.Sample(config_.learner.batch_size));
    rows_.AddUpdate(s.loss, s.mean_q, s.grad_norm);
    trained = true;
  }
  if (env_steps_ >= next_checkpoint_) {
    SaveCheckpoint();
    next_checkpoint_ += config_.learner.checkpoint_interval;
  }
  return trained;
}

LogRow TrainingLoop::AppendRow(int64_t env_steps, int64_t episodes, double test_mean,
                               double test_std) {
  if (env_steps <= last_row_steps_) {
    const int n = folder_.DropRowsFrom(env_steps);
    NodeLog("log", "%s: evaluated again at env step %lld: replaced %d log rows from there on",
            folder_.log().string().c_str(), static_cast<long long>(env_steps), n);
  }
  last_row_steps_ = env_steps;
  const LogRow row =
      rows_.Take(env_steps, episodes, test_mean, test_std, MonotonicSeconds(), WallTime());
  folder_.Append(row);
  return row;
}

void TrainingLoop::DropRowsFrom(int64_t first_stale) {
  const int n = folder_.DropRowsFrom(first_stale);
  if (n > 0) {
    NodeLog("resume", "%s: dropped %d log rows from env step %lld on, written after the checkpoint",
            folder_.log().string().c_str(), n, static_cast<long long>(first_stale));
  }
}

void TrainingLoop::Finish() {
  SaveCheckpoint();
  WriteModel(folder_.model(), algorithm_->policy());
}

void TrainingLoop::SaveCheckpoint() {
  torch::serialize::OutputArchive a;
  algorithm_->Save(a);
  buffer_.Save(a);
  a.write(kCounters, torch::tensor({env_steps_, episodes_, next_checkpoint_, rows_.episodes,
                                    rows_.updates, rows_.env_steps}));
  a.write(kSums,
          torch::tensor({rows_.return_sum, rows_.loss_sum, rows_.q_sum, rows_.grad_sum, WallTime()},
                        torch::TensorOptions().dtype(torch::kFloat64)));
  if (extras_.save) extras_.save(a);
  WriteArchive(folder_.checkpoint(), a);
}

void TrainingLoop::LoadCheckpoint() {
  LoadCheckpointFile(folder_.checkpoint(), [this](torch::serialize::InputArchive& a) {
    algorithm_->Load(a);
    buffer_.Load(a);
    torch::Tensor c, s;
    if (a.try_read(kCounters, c)) {
      s = learner::ReadTensor(a, kSums);
    } else if (a.try_read("trainer.counters", c)) {  // format 1, in-process trainer
      c = c.index({torch::tensor({0, 1, 3, 4, 5, 6})});
      s = learner::ReadTensor(a, "trainer.sums");
    } else {  // format 1, DDS learner: no row sums
      const torch::Tensor l = learner::ReadTensor(a, "learner_node.counters");
      c = torch::cat({l, torch::zeros({3}, torch::kInt64)});
      s = torch::cat(
          {torch::zeros({4}, torch::kFloat64), learner::ReadTensor(a, "learner_node.wall")});
    }
    env_steps_ = c[0].item<int64_t>();
    episodes_ = c[1].item<int64_t>();
    next_checkpoint_ = c[2].item<int64_t>();
    rows_.episodes = c[3].item<int64_t>();
    rows_.updates = c[4].item<int64_t>();
    rows_.env_steps = c[5].item<int64_t>();
    rows_.return_sum = s[0].item<double>();
    rows_.loss_sum = s[1].item<double>();
    rows_.q_sum = s[2].item<double>();
    rows_.grad_sum = s[3].item<double>();
    wall_offset_ = s[4].item<double>();
    if (extras_.load) extras_.load(a);
  });
}

}  // namespace rdh::nodes
