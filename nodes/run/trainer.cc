#include "nodes/run/trainer.h"

#include <torch/torch.h>

#include <cstring>

#include "nodes/base/stats.h"
#include "nodes/run/agent_factory.h"
#include "nodes/run/checkpoint.h"
#include "nodes/run/evaluation.h"
#include "nodes/run/seeds.h"

namespace rdh::nodes {
namespace {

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
      acting_(config.policy.cem, seeds::Acting(config.seed)),
      loop_(config, env_, out, resume, Extras()),
      builder_(loop_.layout(), env_.num_agents()),
      episode_(learner::EpisodeBatch::Zeros(EpisodeSpecOf(env_), 1)),
      state_(env_.state_dim()),
      actions_(env_.num_agents()) {
  // The next evaluation rewrites its row and every later one.
  if (resume) loop_.DropRowsFrom(next_eval_);
}

CheckpointExtras Trainer::Extras() {
  CheckpointExtras e;
  e.save = [this](torch::serialize::OutputArchive& a) {
    a.write("trainer.env_rng", RngTensor(env_.rng()));
    a.write("trainer.eval_env_rng", RngTensor(eval_env_.rng()));
    a.write("trainer.env_frame_rng", RngTensor(env_.frame_rng()));
    a.write("trainer.eval_env_frame_rng", RngTensor(eval_env_.frame_rng()));
    a.write("trainer.acting_rng", acting_.generator().get_state());
    a.write("trainer.next_eval", torch::tensor({next_eval_}));
  };
  e.load = [this](torch::serialize::InputArchive& a) {
    SetRng(env_.rng(), learner::ReadTensor(a, "trainer.env_rng"));
    SetRng(eval_env_.rng(), learner::ReadTensor(a, "trainer.eval_env_rng"));
    SetRng(env_.frame_rng(), learner::ReadTensor(a, "trainer.env_frame_rng"));
    SetRng(eval_env_.frame_rng(), learner::ReadTensor(a, "trainer.eval_env_frame_rng"));
    acting_.generator().set_state(learner::ReadTensor(a, "trainer.acting_rng"));
    torch::Tensor t;
    next_eval_ = a.try_read("trainer.next_eval", t)
                     ? t[0].item<int64_t>()
                     : learner::ReadTensor(a, "trainer.counters")[2].item<int64_t>();  // format 1
  };
  return e;
}

double Trainer::PlayEpisode(bool explore, learner::EpisodeBatch& record) {
  torch::NoGradGuard no_grad;
  const int n = env_.num_agents();
  learner::Algorithm& algorithm = loop_.algorithm();
  policy::AgentPolicy& agent_policy = algorithm.policy();
  env_.Reset();
  double ret = 0;
  auto record_obs = [&](int t) {
    env_.State(state_);
    std::memcpy(record.state[0][t].data_ptr<float>(), state_.data(), state_.size() * sizeof(float));
    const policy::ObsBatch obs = builder_.Batch(n);
    record.entity_pos[0][t].copy_(obs.entity_pos);
    record.entity_vel[0][t].copy_(obs.entity_vel);
    record.own_vel[0][t].copy_(obs.own_vel);
    record.own_pos[0][t].copy_(obs.own_pos);
    record.flat[0][t].copy_(obs.flat);
  };
  for (int t = 0; !env_.done(); ++t) {
    for (int i = 0; i < n; ++i) builder_.Set(i, env_, i);
    record_obs(t);
    // LibTorch's path: the exploring episodes act as they did before the fused path existed.
    torch::Tensor a = agent_policy.GreedyLibTorch(builder_.Batch(n), acting_);  // [n, 2]
    if (explore) a = acting_.Explore(a);
    a = a.contiguous();  // keep the storage alive while reading it
    const float* ap = a.data_ptr<float>();
    for (int i = 0; i < n; ++i) actions_[i] = sim::Vec2(ap[2 * i], ap[2 * i + 1]);
    const sim::StepResult r = env_.Step(actions_);
    ret += r.reward;
    record.actions[0][t].copy_(a.clamp(-1.0, 1.0));
    record.reward[0][t] = r.reward;
    record.terminal[0][t] = r.terminal ? 1.0 : 0.0;
    record.filled[0][t] = 1.0;
    record.version[0][t] = algorithm.gradient_steps();
  }
  for (int i = 0; i < n; ++i) builder_.Set(i, env_, i);
  record_obs(env_.config().episode_limit);
  return ret;
}

void Trainer::Evaluate(const std::function<void(const LogRow&)>& on_row) {
  std::vector<double> returns;
  for (int e = 0; e < config_.learner.eval_episodes; ++e) {
    returns.push_back(GreedyEpisode(eval_env_, loop_.algorithm().policy(), acting_, builder_));
  }
  const MeanStd r = MeanAndStd(returns);
  const LogRow row = loop_.AppendRow(loop_.env_steps(), loop_.episodes(), r.mean, r.std);
  if (on_row) on_row(row);
}

void Trainer::Run(const std::atomic<bool>& stop, const std::function<void(const LogRow&)>& on_row,
                  const std::function<void(int64_t)>& on_episode) {
  const LearnerSection& l = config_.learner;
  loop_.BeginSession();
  while (loop_.env_steps() < l.t_max && !stop.load()) {
    if (loop_.env_steps() >= next_eval_) {
      Evaluate(on_row);
      next_eval_ += l.eval_interval;
    }
    const double ret = PlayEpisode(/*explore=*/true, episode_);
    loop_.AddEpisode(episode_, ret);
    if (on_episode) on_episode(loop_.env_steps());
  }
  // The final test at t_max, also off the evaluation schedule (the last row holds the result).
  if (loop_.env_steps() >= l.t_max && next_eval_ - l.eval_interval < loop_.env_steps()) {
    Evaluate(on_row);
    next_eval_ = loop_.env_steps() + l.eval_interval;
  }
  loop_.Finish();
}

}  // namespace rdh::nodes
