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

torch::Tensor AgentPolicy::Greedy(const ObsBatch& obs, Cem& cem) {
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
