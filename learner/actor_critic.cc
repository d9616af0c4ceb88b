#include "learner/actor_critic.h"

#include <torch/torch.h>

#include <sstream>
#include <stdexcept>

#include "policy/check.h"

namespace rdh::learner {
policy::ActorConfig AgentActorConfig(const ActorCriticConfig& c, int num_agents, int obs_dim,
                                     int action_dim) {
  c.Validate();
  policy::ActorConfig a;
  a.obs_dim = obs_dim;
  a.num_agents = num_agents;  // one-hot id, as the COMIX utility
  a.action_dim = action_dim;
  a.hidden = c.hidden;
  a.rdhnet = c.rdhnet_actor;
  a.disk = c.actor_disk;
  return a;
}

std::string_view ActorCriticKindName(ActorCriticKind kind) {
  switch (kind) {
    case ActorCriticKind::kFacmac:
      return "facmac";
    case ActorCriticKind::kMaddpg:
      return "maddpg";
    case ActorCriticKind::kIddpg:
      return "iddpg";
  }
  return "unknown";
}

void ActorCriticConfig::Validate() const {
  policy::Require(actor_lr > 0, "ActorCriticConfig.actor_lr must be > 0", actor_lr);
  policy::Require(critic_lr > 0, "ActorCriticConfig.critic_lr must be > 0", critic_lr);
  policy::Require(adam_eps > 0, "ActorCriticConfig.adam_eps must be > 0", adam_eps);
  policy::Require(gamma >= 0 && gamma <= 1, "ActorCriticConfig.gamma must be in [0, 1]", gamma);
  policy::Require(grad_clip > 0, "ActorCriticConfig.grad_clip must be > 0", grad_clip);
  policy::Require(action_reg >= 0, "ActorCriticConfig.action_reg must be >= 0", action_reg);
  policy::Require(tau > 0 && tau <= 1, "ActorCriticConfig.tau must be in (0, 1]", tau);
  policy::Require(target_update_interval >= 1,
                  "ActorCriticConfig.target_update_interval must be >= 1", target_update_interval);
  policy::Require(!hidden.empty(), "ActorCriticConfig.hidden must name at least one layer", 0);
}

ActorCritic::ActorCritic(const ActorCriticConfig& config, int num_agents, int obs_dim,
                         int state_dim, int action_dim)
    : config_(config),
      num_agents_(num_agents),
      action_dim_(action_dim),
      actor_(AgentActorConfig(config, num_agents, obs_dim, action_dim)),
      target_actor_(AgentActorConfig(config, num_agents, obs_dim, action_dim)),
      policy_(actor_) {
  if (config_.kind == ActorCriticKind::kMaddpg) {
    central_ = policy::CentralCritic(state_dim, num_agents, action_dim, config_.hidden);
    target_central_ = policy::CentralCritic(state_dim, num_agents, action_dim, config_.hidden);
  } else if (config_.rdhnet_critic) {
    critic_ = std::make_shared<policy::RdhNetImpl>(*config_.rdhnet_critic);
    target_critic_ = std::make_shared<policy::RdhNetImpl>(*config_.rdhnet_critic);
  } else {
    policy::MlpUtilityConfig c;
    c.obs_dim = obs_dim;
    c.num_agents = 0;  // Q_i(o_i, a_i): [obs, action] (docs/configuration.md)
    c.action_dim = action_dim;
    c.hidden = config_.hidden;
    critic_ = std::make_shared<policy::MlpUtilityImpl>(c);
    target_critic_ = std::make_shared<policy::MlpUtilityImpl>(c);
  }
  if (config_.kind == ActorCriticKind::kFacmac) {
    mixer_ = MakeMixer(MixerKind::kQmix1, num_agents, state_dim, config_.mixer_embed);
    target_mixer_ = MakeMixer(MixerKind::kQmix1, num_agents, state_dim, config_.mixer_embed);
  }
  for (auto& p : actor_->parameters()) actor_params_.push_back(p);
  for (torch::nn::Module* m : critic_modules()) {
    for (auto& p : m->parameters()) critic_params_.push_back(p);
  }
  for (const Network& n : Networks()) CopyWeights(*n.online, *n.target);
  actor_opt_ = std::make_unique<torch::optim::Adam>(
      actor_params_, torch::optim::AdamOptions(config_.actor_lr).eps(config_.adam_eps));
  critic_opt_ = std::make_unique<torch::optim::Adam>(
      critic_params_, torch::optim::AdamOptions(config_.critic_lr).eps(config_.adam_eps));
}

std::vector<ActorCritic::Network> ActorCritic::Networks() {
  std::vector<Network> n = {{"actor", actor_.get(), target_actor_.get(), actor_->random_generator(),
                             target_actor_->random_generator()}};
  if (critic_)
    n.push_back({"critic", critic_.get(), target_critic_.get(), critic_->random_generator(),
                 target_critic_->random_generator()});
  if (central_) n.push_back({"central_critic", central_.get(), target_central_.get()});
  if (mixer_) n.push_back({"mixer", mixer_.get(), target_mixer_.get()});
  return n;
}

std::vector<torch::nn::Module*> ActorCritic::critic_modules() {
  std::vector<torch::nn::Module*> out;
  for (const Network& n : Networks()) {
    if (n.online != actor_.get()) out.push_back(n.online);
  }
  return out;
}

torch::Tensor ActorCritic::Value(bool target, const policy::ObsBatch& obs,
                                 const torch::Tensor& actions, const torch::Tensor& state,
                                 int64_t b, int64_t t) {
  const int64_t n = num_agents_;
  switch (config_.kind) {
    case ActorCriticKind::kFacmac: {
      policy::UtilityNet& q_net = target ? *target_critic_ : *critic_;
      MixerImpl& mix = target ? *target_mixer_ : *mixer_;
      const torch::Tensor q = q_net.Forward(obs, actions).view({b * t, n});
      return mix.Mix(q, state).view({b, t});
    }
    case ActorCriticKind::kMaddpg: {
      policy::CentralCriticImpl& q_net = target ? *target_central_ : *central_;
      return q_net.forward(state, actions.view({b * t, n, action_dim_})).view({b, t});
    }
    case ActorCriticKind::kIddpg: {
      policy::UtilityNet& q_net = target ? *target_critic_ : *critic_;
      return q_net.Forward(obs, actions).view({b, t, n});
    }
  }
  throw std::logic_error("unknown actor-critic kind");
}

torch::Tensor ActorCritic::Targets(const EpisodeBatch& batch) {
  torch::NoGradGuard no_grad;
  const int64_t b = batch.size(), t = batch.reward.size(1);
  const policy::ObsBatch next = batch.Observations(1, t);
  const torch::Tensor a_next = target_actor_->forward(next);
  const torch::Tensor s_next = batch.state.narrow(1, 1, t).reshape({b * t, -1});
  torch::Tensor v = Value(/*target=*/true, next, a_next, s_next, b, t);
  torch::Tensor r = batch.reward, live = 1.0 - batch.terminal;
  if (config_.kind == ActorCriticKind::kIddpg) {  // every agent's critic on the team reward
    r = r.unsqueeze(2);
    live = live.unsqueeze(2);
  }
  return r + config_.gamma * live * v;
}

torch::Tensor ActorCritic::CriticLoss(const EpisodeBatch& batch, torch::Tensor* mean_q) {
  const int64_t b = batch.size(), t = batch.reward.size(1), n = num_agents_;
  const torch::Tensor y = Targets(batch);
  const policy::ObsBatch now = batch.Observations(0, t);
  const torch::Tensor actions = batch.actions.reshape({b * t * n, action_dim_});
  const torch::Tensor s = batch.state.narrow(1, 0, t).reshape({b * t, -1});
  const torch::Tensor q = Value(/*target=*/false, now, actions, s, b, t);
  torch::Tensor mask = batch.filled;
  if (q.dim() == 3) mask = mask.unsqueeze(2);
  if (mean_q) *mean_q = MaskedMean(q.detach(), mask);
  return MaskedMean((q - y).pow(2), mask);
}

torch::Tensor ActorCritic::ActorLoss(const EpisodeBatch& batch) {
  const int64_t b = batch.size(), t = batch.reward.size(1), n = num_agents_;
  const policy::ObsBatch now = batch.Observations(0, t);
  const torch::Tensor mu = actor_->forward(now);  // [b t n, A]
  const torch::Tensor s = batch.state.narrow(1, 0, t).reshape({b * t, -1});
  torch::Tensor mask = batch.filled;  // [b, t]
  torch::Tensor q;
  if (config_.kind == ActorCriticKind::kMaddpg) {
    // One critic call per agent i: its slot holds mu_i, every other slot the buffer's action.
    const torch::Tensor taken = batch.actions.reshape({1, b * t, n, action_dim_});
    const torch::Tensor mine = mu.view({1, b * t, n, action_dim_});
    const torch::Tensor own_slot =
        torch::eye(n, torch::TensorOptions().dtype(torch::kBool)).view({n, 1, n, 1});
    const torch::Tensor joint = torch::where(own_slot, mine, taken);  // [n, b t, n, A]
    q = central_->forward(s.repeat({n, 1}), joint.reshape({n * b * t, n, action_dim_}))
            .view({n, b, t});
    mask = mask.unsqueeze(0);
  } else {
    q = Value(/*target=*/false, now, mu, s, b, t);  // [b, t] (FACMAC) or [b, t, n] (IDDPG)
    if (q.dim() == 3) mask = mask.unsqueeze(2);
  }
  const torch::Tensor reg =
      MaskedMean(mu.pow(2).mean(-1).view({b, t, n}), batch.filled.unsqueeze(2));
  return -MaskedMean(q, mask) + config_.action_reg * reg;
}

TrainStats ActorCritic::TrainCritic(const EpisodeBatch& batch) {
  torch::Tensor mean_q;
  const torch::Tensor loss = CriticLoss(batch, &mean_q);
  critic_opt_->zero_grad();
  loss.backward();
  TrainStats s;
  s.grad_norm = torch::nn::utils::clip_grad_norm_(critic_params_, config_.grad_clip);
  critic_opt_->step();
  s.loss = loss.item<double>();
  s.mean_q = mean_q.item<double>();
  return s;
}

double ActorCritic::TrainActor(const EpisodeBatch& batch) {
  const torch::Tensor loss = ActorLoss(batch);
  actor_opt_->zero_grad();
  loss.backward();
  torch::nn::utils::clip_grad_norm_(actor_params_, config_.grad_clip);
  actor_opt_->step();
  critic_opt_->zero_grad();  // the actor's backward pass left gradients on the critic
  return loss.item<double>();
}

TrainStats ActorCritic::Train(const EpisodeBatch& batch) {
  TrainStats s = TrainCritic(batch);
  s.actor_loss = TrainActor(batch);
  ++steps_;
  UpdateTargets();
  return s;
}

void ActorCritic::UpdateTargets() {
  const bool soft = config_.target_update == TargetUpdate::kSoft;
  if (!soft && steps_ % config_.target_update_interval != 0) return;
  auto update = [&](const torch::nn::Module& from, torch::nn::Module& to) {
    if (soft) {
      SoftUpdate(from, to, config_.tau);
    } else {
      CopyWeights(from, to);
    }
  };
  for (const Network& n : Networks()) update(*n.online, *n.target);
}

void ActorCritic::Save(torch::serialize::OutputArchive& archive) const {
  for (const Network& n : const_cast<ActorCritic*>(this)->Networks()) {
    WriteModule(archive, n.name + ".", *n.online);
    WriteModule(archive, "target_" + n.name + ".", *n.target);
  }
  torch::serialize::OutputArchive actor_opt, critic_opt;
  actor_opt_->save(actor_opt);
  critic_opt_->save(critic_opt);
  archive.write("actor_optimizer", actor_opt);
  archive.write("critic_optimizer", critic_opt);
  archive.write("learner.steps", torch::tensor({steps_}));
  // RDHNet's actor and critic draw random references (policy.references: random) from their own
  // generators; reading a generator's state changes nothing.
  for (const Network& n : const_cast<ActorCritic*>(this)->Networks()) {
    if (n.online_rng) archive.write(n.name + ".rng", n.online_rng->get_state());
    if (n.target_rng) archive.write("target_" + n.name + ".rng", n.target_rng->get_state());
  }
}

void ActorCritic::Load(torch::serialize::InputArchive& archive) {
  for (const Network& n : Networks()) {
    ReadModule(archive, n.name + ".", *n.online);
    ReadModule(archive, "target_" + n.name + ".", *n.target);
  }
  torch::serialize::InputArchive actor_opt, critic_opt;
  archive.read("actor_optimizer", actor_opt);
  archive.read("critic_optimizer", critic_opt);
  actor_opt_->load(actor_opt);
  critic_opt_->load(critic_opt);
  steps_ = ReadTensor(archive, "learner.steps")[0].item<int64_t>();
  for (const Network& n : Networks()) {
    if (n.online_rng) n.online_rng->set_state(ReadTensor(archive, n.name + ".rng"));
    if (n.target_rng) n.target_rng->set_state(ReadTensor(archive, "target_" + n.name + ".rng"));
  }
}

}  // namespace rdh::learner
