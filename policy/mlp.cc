#include "policy/mlp.h"

#include <torch/torch.h>

#include <sstream>

#include "policy/check.h"

namespace rdh::policy {
namespace {

std::string Widths(const std::vector<int64_t>& hidden) {
  std::ostringstream s;
  for (size_t i = 0; i < hidden.size(); ++i) s << (i ? "," : "") << hidden[i];
  return s.str();
}

// u [.., 2] -> u tanh(|u|) / |u|: the length squashed into [0, 1), the direction kept (the unit
// disk); 1e-12 keeps the norm's gradient finite at 0.
torch::Tensor DiskSquash(const torch::Tensor& u) {
  const torch::Tensor norm = (u.pow(2).sum(-1, true) + 1e-12).sqrt();
  return u * (torch::tanh(norm) / norm);
}

}  // namespace

torch::Tensor OneHot(const torch::Tensor& ids, int64_t n, const torch::TensorOptions& options) {
  return torch::one_hot(ids, n).to(options);
}

MlpImpl::MlpImpl(int64_t in, std::vector<int64_t> hidden, int64_t out) : in_(in) {
  layers_ = register_module("layers", torch::nn::ModuleList());
  int64_t width = in;
  for (int64_t h : hidden) {
    layers_->push_back(torch::nn::Linear(width, h));
    width = h;
  }
  layers_->push_back(torch::nn::Linear(width, out));
}

torch::Tensor MlpImpl::forward(const torch::Tensor& x) {
  torch::Tensor y = x;
  for (size_t i = 0; i < layers_->size(); ++i) {
    y = layers_[i]->as<torch::nn::Linear>()->forward(y);
    if (i + 1 < layers_->size()) y = torch::relu(y);
  }
  return y;
}

void MlpUtilityConfig::Validate() const {
  Require(obs_dim >= 1, "MlpUtilityConfig.obs_dim must be >= 1", obs_dim);
  Require(num_agents >= 0, "MlpUtilityConfig.num_agents must be >= 0", num_agents);
  Require(action_dim >= 1, "MlpUtilityConfig.action_dim must be >= 1", action_dim);
  Require(!hidden.empty(), "MlpUtilityConfig.hidden must have at least one layer", hidden.size());
}

MlpUtilityImpl::MlpUtilityImpl(MlpUtilityConfig config) : config_(std::move(config)) {
  config_.Validate();
  first_ = register_module(
      "first", torch::nn::Linear(config_.obs_dim + config_.num_agents + config_.action_dim,
                                 config_.hidden[0]));
  rest_ = register_module(
      "rest", Mlp(config_.hidden[0],
                  std::vector<int64_t>(config_.hidden.begin() + 1, config_.hidden.end()), 1));
}

std::string MlpUtilityImpl::Architecture() const {
  std::ostringstream s;
  s << "mlp_utility/1 obs=" << config_.obs_dim << " ids=" << config_.num_agents
    << " act=" << config_.action_dim << " hidden=" << Widths(config_.hidden);
  return s.str();
}

torch::Tensor MlpUtilityImpl::Input(const ObsBatch& obs) const {
  Require(obs.flat.defined() && obs.flat.dim() == 2 && obs.flat.size(1) == config_.obs_dim,
          "ObsBatch.flat must be [B, obs_dim]",
          obs.flat.defined() ? obs.flat.sizes() : c10::IntArrayRef{});
  if (config_.num_agents == 0) return obs.flat;
  return torch::cat({obs.flat, OneHot(obs.agent_id, config_.num_agents, obs.flat.options())}, -1);
}

Encoding MlpUtilityImpl::Encode(const ObsBatch& obs) {
  const int64_t in = config_.obs_dim + config_.num_agents;
  Encoding enc;
  enc.hidden =
      torch::linear(Input(obs), first_->weight.narrow(1, 0, in), first_->bias).unsqueeze(1);
  return enc;
}

torch::Tensor MlpUtilityImpl::Evaluate(const Encoding& enc, const torch::Tensor& actions) {
  const int64_t in = config_.obs_dim + config_.num_agents;
  const torch::Tensor w_act = first_->weight.narrow(1, in, config_.action_dim);
  const torch::Tensor hidden = torch::relu(enc.hidden + torch::matmul(actions, w_act.t()));
  return rest_->forward(hidden).squeeze(-1);  // [B, S]
}

void ActorConfig::Validate() const {
  Require(obs_dim >= 1, "ActorConfig.obs_dim must be >= 1", obs_dim);
  Require(num_agents >= 0, "ActorConfig.num_agents must be >= 0", num_agents);
  Require(action_dim >= 1, "ActorConfig.action_dim must be >= 1", action_dim);
}

ActorImpl::ActorImpl(ActorConfig config) : config_(std::move(config)) {
  config_.Validate();
  if (config_.rdhnet) {
    Require(config_.action_dim == 2, "ActorConfig.action_dim must be 2 for the RDHNet actor",
            config_.action_dim);
    encoder_ = register_module("rdhnet", RdhNet(*config_.rdhnet));
    force_ = register_module("force", torch::nn::Linear(config_.rdhnet->head_hidden, 2));
    return;
  }
  mlp_ = register_module(
      "mlp", Mlp(config_.obs_dim + config_.num_agents, config_.hidden, config_.action_dim));
}

torch::Tensor ActorImpl::forward(const ObsBatch& obs) {
  if (encoder_) {
    const Encoding enc = encoder_->Encode(obs);  // invariant, per reference [B, K, ...]
    const torch::Tensor u = force_->forward(torch::relu(enc.hidden));  // [B, K, 2] in k's frame
    const torch::Tensor along = u.select(-1, 0), across = u.select(-1, 1);
    const torch::Tensor c = enc.ref_cos, s = enc.ref_sin, w = enc.ref_weight;  // [B, K]
    const torch::Tensor world = torch::stack(
        {((c * along - s * across) * w).sum(1), ((s * along + c * across) * w).sum(1)}, -1);
    return DiskSquash(world);
  }
  torch::Tensor x = obs.flat;
  if (config_.num_agents > 0) {
    x = torch::cat({x, OneHot(obs.agent_id, config_.num_agents, x.options())}, -1);
  }
  if (config_.disk) return DiskSquash(mlp_->forward(x));
  return torch::tanh(mlp_->forward(x));
}

std::string ActorImpl::Architecture() const {
  std::ostringstream s;
  if (encoder_) {
    s << "actor/rdhnet " << encoder_->Architecture() << " force=" << config_.rdhnet->head_hidden;
    return s.str();
  }
  s << "actor/1 obs=" << config_.obs_dim << " ids=" << config_.num_agents
    << " act=" << config_.action_dim << " hidden=" << Widths(config_.hidden);
  if (config_.disk) s << " squash=disk";
  return s.str();
}

CentralCriticImpl::CentralCriticImpl(int state_dim, int num_agents, int action_dim,
                                     std::vector<int64_t> hidden)
    : state_dim_(state_dim), num_agents_(num_agents), action_dim_(action_dim) {
  Require(state_dim >= 1, "CentralCritic.state_dim must be >= 1", state_dim);
  Require(num_agents >= 1, "CentralCritic.num_agents must be >= 1", num_agents);
  mlp_ = register_module("mlp", Mlp(state_dim + num_agents * action_dim, std::move(hidden), 1));
}

torch::Tensor CentralCriticImpl::forward(const torch::Tensor& state, const torch::Tensor& actions) {
  return mlp_->forward(torch::cat({state, actions.flatten(1)}, -1)).squeeze(-1);
}

std::string CentralCriticImpl::Architecture() const {
  std::ostringstream s;
  s << "central_critic/1 state=" << state_dim_ << " agents=" << num_agents_
    << " act=" << action_dim_;
  return s.str();
}

}  // namespace rdh::policy
