#include "nodes/trainer.h"

#include <torch/torch.h>

#include <chrono>
#include <cmath>
#include <cstring>

#include "nodes/agent_factory.h"
#include "nodes/checkpoint.h"
#include "nodes/evaluation.h"
#include "policy/weights.h"

namespace rdh::nodes {
namespace {

double Now() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

torch::Tensor RngTensor(const sim::Rng& rng) {
  torch::Tensor t = torch::empty({4}, torch::TensorOptions().dtype(torch::kInt64));
  std::memcpy(t.data_ptr(), rng.state().data(), sizeof(sim::Rng::State));
  return t;
}

void SetRng(sim::Rng& rng, const torch::Tensor& t) {
  sim::Rng::State s;
  std::memcpy(s.data(), t.contiguous().data_ptr(), sizeof s);
  rng.set_state(s);
}

}  // namespace

Trainer::Trainer(const RunConfig& config, const std::filesystem::path& out, bool resume)
    : config_(config),
      env_(config.env),
      eval_env_(EvaluationEnvConfig(config)),
      layout_(MakePolicyLayout(env_)),
      builder_(layout_, env_.num_agents()),
      buffer_(EpisodeSpecOf(env_), config.learner.buffer_size, config.seed + 1),
      algorithm_(MakeAlgorithm(config, layout_, env_)),
      acting_(config.policy.cem, config.seed + 3),
      episode_(learner::EpisodeBatch::Zeros(EpisodeSpecOf(env_), 1)),
      folder_(out, resume),
      state_(env_.state_dim()),
      actions_(env_.num_agents()) {
  torch::set_num_threads(config_.learner.threads);
  if (resume) {
    LoadCheckpoint();
  } else {
    folder_.WriteConfig(ToYaml(config_));
  }
}

double Trainer::PlayEpisode(sim::Env& env, bool explore, learner::EpisodeBatch* record) {
  torch::NoGradGuard no_grad;
  const int n = env.num_agents();
  policy::AgentPolicy& agent_policy = algorithm_->policy();
  env.Reset();
  double ret = 0;
  auto record_obs = [&](int t) {
    if (!record) return;
    env.State(state_);
    std::memcpy(record->state[0][t].data_ptr<float>(), state_.data(),
                state_.size() * sizeof(float));
    const policy::ObsBatch obs = builder_.Batch(n);
    record->entity_pos[0][t].copy_(obs.entity_pos);
    record->entity_vel[0][t].copy_(obs.entity_vel);
    record->own_vel[0][t].copy_(obs.own_vel);
    record->own_pos[0][t].copy_(obs.own_pos);
    record->flat[0][t].copy_(obs.flat);
  };
  for (int t = 0; !env.done(); ++t) {
    for (int i = 0; i < n; ++i) builder_.Set(i, env, i);
    record_obs(t);
    torch::Tensor a = agent_policy.Greedy(builder_.Batch(n), acting_);  // [n, 2]
    if (explore) a = acting_.Explore(a);
    a = a.contiguous();  // keep the storage alive while reading it
    const float* ap = a.data_ptr<float>();
    for (int i = 0; i < n; ++i) actions_[i] = sim::Vec2(ap[2 * i], ap[2 * i + 1]);
    const sim::StepResult r = env.Step(actions_);
    ret += r.reward;
    if (record) {
      record->actions[0][t].copy_(a.clamp(-1.0, 1.0));
      record->reward[0][t] = r.reward;
      record->terminal[0][t] = r.terminal ? 1.0 : 0.0;
      record->filled[0][t] = 1.0;
      record->version[0][t] = algorithm_->gradient_steps();
    }
  }
  for (int i = 0; i < n; ++i) builder_.Set(i, env, i);
  record_obs(env.config().episode_limit);
  return ret;
}

std::pair<double, double> Trainer::Evaluate(int episodes) {
  if (episodes <= 0) return {NAN, NAN};
  double sum = 0, sq = 0;
  for (int e = 0; e < episodes; ++e) {
    const double r = GreedyEpisode(eval_env_, algorithm_->policy(), acting_, builder_);
    sum += r;
    sq += r * r;
  }
  const double mean = sum / episodes;
  return {mean, std::sqrt(std::max(0.0, sq / episodes - mean * mean))};
}

LogRow Trainer::MakeRow(double test_mean, double test_std) {
  const double now = Now();
  return rows_.Take(env_steps_, episodes_, test_mean, test_std, now, wall_offset_ + now);
}

void Trainer::Run(const std::atomic<bool>& stop, const std::function<void(const LogRow&)>& on_row,
                  const std::function<void(int64_t)>& on_episode) {
  const LearnerSection& l = config_.learner;
  const double start = Now();
  wall_offset_ -= start;  // wall_time = earlier sessions + time since this start
  rows_.start = start;
  while (env_steps_ < l.t_max && !stop.load()) {
    if (env_steps_ >= next_eval_) {
      const auto [mean, std] = Evaluate(l.eval_episodes);
      const LogRow row = MakeRow(mean, std);
      folder_.Append(row);
      if (on_row) on_row(row);
      next_eval_ += l.eval_interval;
    }
    const double ret = PlayEpisode(env_, /*explore=*/true, &episode_);
    buffer_.Add(episode_);
    env_steps_ += env_.config().episode_limit;
    ++episodes_;
    rows_.AddEpisode(ret, env_.config().episode_limit);
    if (buffer_.size() >= l.batch_size) {
      const learner::TrainStats s = algorithm_->Train(buffer_.Sample(l.batch_size));
      rows_.AddUpdate(s.loss, s.mean_q, s.grad_norm);
    }
    if (env_steps_ >= next_checkpoint_) {
      SaveCheckpoint();
      next_checkpoint_ += l.checkpoint_interval;
    }
    if (on_episode) on_episode(env_steps_);
  }
  // The final test at t_max, also off the evaluation schedule (the last row holds the result).
  if (env_steps_ >= l.t_max && next_eval_ - l.eval_interval < env_steps_) {
    const auto [mean, std] = Evaluate(l.eval_episodes);
    const LogRow row = MakeRow(mean, std);
    folder_.Append(row);
    if (on_row) on_row(row);
    next_eval_ = env_steps_ + l.eval_interval;
  }
  SaveCheckpoint();
  WriteModel(folder_.model(), algorithm_->policy());
  wall_offset_ += Now();
}

void Trainer::SaveCheckpoint() {
  torch::serialize::OutputArchive a;
  algorithm_->Save(a);
  buffer_.Save(a);
  a.write("trainer.env_rng", RngTensor(env_.rng()));
  a.write("trainer.eval_env_rng", RngTensor(eval_env_.rng()));
  a.write("trainer.env_frame_rng", RngTensor(env_.frame_rng()));
  a.write("trainer.eval_env_frame_rng", RngTensor(eval_env_.frame_rng()));
  a.write("trainer.acting_rng", acting_.generator().get_state());
  a.write("trainer.counters", torch::tensor({env_steps_, episodes_, next_eval_, next_checkpoint_,
                                             rows_.episodes, rows_.updates, rows_.env_steps}));
  a.write("trainer.sums", torch::tensor({rows_.return_sum, rows_.loss_sum, rows_.q_sum,
                                         rows_.grad_sum, wall_offset_ + Now()},
                                        torch::TensorOptions().dtype(torch::kFloat64)));
  WriteArchive(folder_.checkpoint(), a);
}

void Trainer::LoadCheckpoint() {
  LoadCheckpointFile(folder_.checkpoint(), [this](torch::serialize::InputArchive& a) {
    algorithm_->Load(a);
    buffer_.Load(a);
    auto read = [&a](const char* key) { return ReadTensor(a, key); };
    SetRng(env_.rng(), read("trainer.env_rng"));
    SetRng(eval_env_.rng(), read("trainer.eval_env_rng"));
    SetRng(env_.frame_rng(), read("trainer.env_frame_rng"));
    SetRng(eval_env_.frame_rng(), read("trainer.eval_env_frame_rng"));
    acting_.generator().set_state(read("trainer.acting_rng"));
    torch::Tensor t = read("trainer.counters");
    env_steps_ = t[0].item<int64_t>();
    episodes_ = t[1].item<int64_t>();
    next_eval_ = t[2].item<int64_t>();
    next_checkpoint_ = t[3].item<int64_t>();
    rows_.episodes = t[4].item<int64_t>();
    rows_.updates = t[5].item<int64_t>();
    rows_.env_steps = t[6].item<int64_t>();
    t = read("trainer.sums");
    rows_.return_sum = t[0].item<double>();
    rows_.loss_sum = t[1].item<double>();
    rows_.q_sum = t[2].item<double>();
    rows_.grad_sum = t[3].item<double>();
    wall_offset_ = t[4].item<double>();
  });
}

}  // namespace rdh::nodes
