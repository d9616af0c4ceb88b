#include "policy/agent_policy.h"

#include <torch/torch.h>

namespace rdh::policy {

AgentPolicy::AgentPolicy(std::shared_ptr<UtilityNet> utility, bool nearest_frame)
    : utility_(std::move(utility)), nearest_frame_(nearest_frame) {
  if (!utility_) throw std::invalid_argument("AgentPolicy: no utility network");
}

AgentPolicy::AgentPolicy(Actor actor) : actor_(std::move(actor)) {
  if (!actor_) throw std::invalid_argument("AgentPolicy: no actor network");
}

bool AgentPolicy::fused(const Cem& cem) {
  if (!fused_allowed_ || !utility_ || cem.config().action_dim != 2) return false;
  // The common case: a few version counters read.
  if ((fused_rdhnet_ && fused_rdhnet_->Current()) || (fused_mlp_ && fused_mlp_->Current()))
    return true;
  if (FusedRdhNet::Supports(*utility_, cem.config())) {
    if (!fused_rdhnet_)
      fused_rdhnet_ = std::make_unique<FusedRdhNet>(static_cast<RdhNetImpl&>(*utility_));
    fused_rdhnet_->Pack();
    return true;
  }
  if (FusedMlp::Supports(*utility_, cem.config())) {
    if (!fused_mlp_)
      fused_mlp_ = std::make_unique<FusedMlp>(static_cast<MlpUtilityImpl&>(*utility_));
    fused_mlp_->Pack();
    return true;
  }
  fused_rdhnet_.reset();
  fused_mlp_.reset();
  return false;
}

torch::Tensor AgentPolicy::Greedy(const ObsBatch& obs, Cem& cem) {
  torch::NoGradGuard no_grad;
  const torch::Tensor& input = obs.entity_pos.defined() ? obs.entity_pos : obs.flat;
  if (utility_ && input.scalar_type() == torch::kFloat32 && fused(cem)) {
    const torch::Tensor frame = nearest_frame_ ? NearestEntityFrame(obs) : torch::Tensor();
    return fused_rdhnet_ ? fused_rdhnet_->Greedy(obs, cem, frame).actions
                         : fused_mlp_->Greedy(obs, cem, frame).actions;
  }
  return GreedyLibTorch(obs, cem);
}

torch::Tensor AgentPolicy::GreedyLibTorch(const ObsBatch& obs, Cem& cem) {
  torch::NoGradGuard no_grad;
  if (!utility_) return actor_->forward(obs);
  const torch::Tensor frame = nearest_frame_ ? NearestEntityFrame(obs) : torch::Tensor();
  return cem.Greedy(*utility_, obs, frame).actions;
}

torch::nn::Module& AgentPolicy::module() {
  if (utility_) return *utility_;
  return *actor_;
}

const torch::nn::Module& AgentPolicy::module() const {
  if (utility_) return *utility_;
  return *actor_;
}

std::string AgentPolicy::Architecture() const {
  return utility_ ? utility_->Architecture() : actor_->Architecture();
}

}  // namespace rdh::policy
