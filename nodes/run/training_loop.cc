#include "nodes/run/training_loop.h"

#include <torch/torch.h>

#include "nodes/base/input_error.h"
#include "nodes/base/process.h"
#include "nodes/run/agent_factory.h"
#include "nodes/run/checkpoint.h"
#include "nodes/run/seeds.h"
#include "policy/allocator.h"

namespace rdh::nodes {
namespace {

// The loop's checkpoint keys. Checkpoints of format 1 kept the same values under the in-process
// trainer's keys (with its next evaluation) or the DDS learner's (without the row sums).
constexpr const char* kCounters = "loop.counters";  // env_steps, episodes, next_checkpoint, the
                                                    // row's episodes, updates, env_steps; then
                                                    // (since the journal) the last source id and
                                                    // the last row's env steps
constexpr const char* kSums = "loop.sums";  // the row's return, loss, Q, grad sums; wall time; then
                                            // (since the journal) the last row's mean and std

}  // namespace

TrainingLoop::TrainingLoop(const RunConfig& config, const sim::Env& env,
                           const std::filesystem::path& out, bool resume, CheckpointExtras extras)
    : config_(config),
      layout_(MakePolicyLayout(env)),
      episode_limit_(env.config().episode_limit),
      buffer_(EpisodeSpecOf(env), config.learner.buffer_size, seeds::Replay(config.seed)),
      algorithm_(MakeAlgorithm(config, layout_, env)),
      folder_(out, resume),
      extras_(std::move(extras)),
      resumed_(resume) {
  torch::set_num_threads(config_.learner.threads);
  if (resume) {
    LoadCheckpoint();
  } else {
    folder_.WriteConfig(ToYaml(config_));
  }
}

TrainingLoop::~TrainingLoop() = default;

TrainingLoop::JournalReplay TrainingLoop::OpenJournal() {
  JournalReplay r;
  const std::filesystem::path path = folder_.journal();
  if (resumed_) {
    const JournalContents j = EpisodeJournal::Read(path, buffer_.spec(), /*repair=*/true);
    r.discarded_bytes = j.discarded_bytes;
    replaying_ = true;
    for (const JournalRecord& rec : j.records) {
      if (rec.index < episodes_) {  // the checkpoint holds it: killed before emptying the journal
        ++r.skipped;
        continue;
      }
      if (rec.index > episodes_) {
        throw RunFolderError(path.string() + ": does not follow the checkpoint: a record after " +
                             std::to_string(rec.index) + " accepted episodes, the checkpoint " +
                             "holds " + std::to_string(episodes_));
      }
      if (rec.kind == JournalRecord::Kind::kEpisode) {
        AddEpisode(rec.episode, rec.train_return, rec.source_id);
        ++r.episodes;
      } else {
        rows_.Take(rec.env_steps, rec.episodes, rec.test_mean, rec.test_std, MonotonicSeconds(),
                   WallTime());
        last_row_steps_ = rec.env_steps;
        last_row_mean_ = rec.test_mean;
        last_row_std_ = rec.test_std;
        ++r.rows;
      }
    }
    replaying_ = false;
    // Rows the state does not account for (written after its last journalled record, or by a
    // run from before the journal after its checkpoint) come again from the simulator.
    r.dropped_rows = folder_.DropRowsFrom(FirstStaleRow(r.rows > 0));
    journal_ = std::make_unique<EpisodeJournal>(path, buffer_.spec(), episodes_);
  } else {
    journal_ = std::make_unique<EpisodeJournal>(path, buffer_.spec(), episodes_);
    journal_->Reset(episodes_);
  }
  if (checkpoint_owed_) {
    checkpoint_owed_ = false;
    SaveCheckpoint();
  }
  return r;
}

int64_t TrainingLoop::FirstStaleRow(bool replayed_rows) const {
  // The last row is known (the checkpoint's, or one replayed): every row after it is stale.
  if (rows_known_ || replayed_rows) return last_row_steps_ + 1;
  // A checkpoint from before the journal: rows from the next evaluation due (the final one at
  // t_max, if the run got there).
  if (env_steps_ >= config_.learner.t_max) return env_steps_;
  return FirstEvaluationFrom(env_steps_, config_.learner.eval_interval);
}

bool TrainingLoop::IsLastRow(int64_t env_steps, double test_mean, double test_std) const {
  return env_steps == last_row_steps_ && test_mean == last_row_mean_ && test_std == last_row_std_;
}

double TrainingLoop::WallTime() const {
  return start_ < 0 ? wall_offset_ : wall_offset_ + MonotonicSeconds() - start_;
}

void TrainingLoop::BeginSession() {
  wall_offset_ = WallTime();
  start_ = MonotonicSeconds();
  rows_.start = start_;
}

bool TrainingLoop::AddEpisode(const learner::EpisodeBatch& episode, double train_return,
                              int64_t source_id) {
  if (journal_ && !replaying_) journal_->AppendEpisode(episodes_, episode, source_id, train_return);
  buffer_.Add(episode);
  env_steps_ += episode_limit_;
  ++episodes_;
  if (source_id >= 0) last_source_id_ = source_id;
  rows_.AddEpisode(train_return, episode_limit_);
  bool trained = false;
  if (buffer_.size() >= config_.learner.batch_size) {
    const learner::TrainStats s = algorithm_->Train(buffer_.Sample(config_.learner.batch_size));
    rows_.AddUpdate(s.loss, s.mean_q, s.grad_norm);
    trained = true;
  }
  if (env_steps_ >= next_checkpoint_) {
    if (replaying_) {
      checkpoint_owed_ = true;
    } else {
      SaveCheckpoint();
    }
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
  const LogRow row =
      rows_.Take(env_steps, episodes, test_mean, test_std, MonotonicSeconds(), WallTime());
  folder_.Append(row);
  if (journal_) journal_->AppendRow(episodes_, env_steps, episodes, test_mean, test_std);
  last_row_steps_ = env_steps;
  last_row_mean_ = test_mean;
  last_row_std_ = test_std;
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
  a.write(kCounters,
          torch::tensor({env_steps_, episodes_, next_checkpoint_, rows_.episodes, rows_.updates,
                         rows_.env_steps, last_source_id_, last_row_steps_}));
  a.write(kSums, torch::tensor({rows_.return_sum, rows_.loss_sum, rows_.q_sum, rows_.grad_sum,
                                WallTime(), last_row_mean_, last_row_std_},
                               torch::TensorOptions().dtype(torch::kFloat64)));
  if (extras_.save) extras_.save(a);
  WriteArchive(folder_.checkpoint(), a);
  // What the journal held is in the checkpoint now.
  if (journal_) journal_->Reset(episodes_);
  policy::ReleaseFreedMemory();  // the archive's copy of the buffer, freed with it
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
    rows_known_ = c.numel() >= 8;
    if (rows_known_) {  // written since the journal
      last_source_id_ = c[6].item<int64_t>();
      last_row_steps_ = c[7].item<int64_t>();
      last_row_mean_ = s[5].item<double>();
      last_row_std_ = s[6].item<double>();
    }
    if (extras_.load) extras_.load(a);
  });
  policy::ReleaseFreedMemory();  // the file's bytes and the archive's copies, freed with them
}

}  // namespace rdh::nodes
