#pragma once
// The MLP networks of the baselines: the COMIX utility and per-agent critic (one split MLP), the
// deterministic actor, and MADDPG's centralised critic.
#include <torch/nn/modules/container/modulelist.h>
#include <torch/nn/modules/linear.h>

#include <optional>
#include <vector>

#include "policy/rdhnet.h"
#include "policy/utility.h"

namespace rdh::policy {

// A plain MLP with ReLU between layers: in -> hidden... -> out.
class MlpImpl : public torch::nn::Module {
 public:
  MlpImpl(int64_t in, std::vector<int64_t> hidden, int64_t out);
  torch::Tensor forward(const torch::Tensor& x);  // [.., in] -> [.., out]
  int64_t in_features() const { return in_; }
  torch::nn::ModuleList& layers() { return layers_; }

 private:
  int64_t in_;
  torch::nn::ModuleList layers_;
};
TORCH_MODULE(Mlp);

struct MlpUtilityConfig {
  int obs_dim = 0;     // flat observation width D, >= 1
  int num_agents = 0;  // one-hot agent id width (COMIX utility); 0 = no id (per-agent critic)
  int action_dim = 2;
  std::vector<int64_t> hidden = {64, 64};
  void Validate() const;
};

// Q([obs, one-hot id, action]); its first layer splits into an observation and an action part.
class MlpUtilityImpl : public UtilityNet {
 public:
  explicit MlpUtilityImpl(MlpUtilityConfig config);
  Encoding Encode(const ObsBatch& obs) override;  // hidden [B, 1, hidden0] (pre-activation)
  torch::Tensor Evaluate(const Encoding& enc, const torch::Tensor& actions) override;
  std::string Architecture() const override;
  const MlpUtilityConfig& config() const { return config_; }

 private:
  torch::Tensor Input(const ObsBatch& obs) const;  // [B, D (+ n)]
  MlpUtilityConfig config_;
  torch::nn::Linear first_{nullptr};  // Linear(D + n + action_dim, hidden[0])
  Mlp rest_{nullptr};                 // hidden[0] -> ... -> 1
};
TORCH_MODULE(MlpUtility);

struct ActorConfig {
  int obs_dim = 0;     // >= 1
  int num_agents = 0;  // one-hot agent id width; 0 = none
  int action_dim = 2;
  std::vector<int64_t> hidden = {64, 64};
  // The MLP actor's squash: tanh of each component (the box, the paper's) or, with it, tanh of
  // the length with the direction kept (the unit disk, as RDHNet's actor).
  bool disk = false;
  // With it, the actor is RDHNet's (see ActorImpl) and the MLP fields above are not used.
  std::optional<RdhNetConfig> rdhnet;
  void Validate() const;
};

// The deterministic policy of FACMAC, MADDPG and IDDPG, one of two:
// - mu(o) = tanh(MLP([obs, one-hot id])), each action component in (-1, 1) (the paper's), or
//   with `disk` the MLP's output u squashed as u tanh(|u|) / |u| into the unit disk;
// - RDHNet's actor, equivariant by construction: RDHNet's invariant encoding of o for each
//   reference entity k (RdhNetImpl::Encode, the utility's own encoder), a linear force head on
//   it giving the force in k's frame (along and across the direction to k), each turned back
//   into the world frame by k's bearing and averaged with the references' weights. Turning the
//   world turns the force by the same angle. Its length is squashed by tanh (the direction
//   kept), so the force lies in the unit disk, the largest set of forces inside the action box
//   that turns with the world. The agents share it with no agent id, as the RDHNet utility.
class ActorImpl : public torch::nn::Module {
 public:
  explicit ActorImpl(ActorConfig config);
  torch::Tensor forward(const ObsBatch& obs);  // -> [B, action_dim], in the action box
  std::string Architecture() const;
  bool is_rdhnet() const { return static_cast<bool>(encoder_); }
  // The generator of the RDHNet actor's random references (a checkpoint's part), else null.
  at::Generator* random_generator() { return encoder_ ? &encoder_->generator() : nullptr; }

 private:
  ActorConfig config_;
  Mlp mlp_{nullptr};
  RdhNet encoder_{nullptr};           // the RDHNet actor: encoder and force head
  torch::nn::Linear force_{nullptr};  // Linear(head_hidden, 2)
};
TORCH_MODULE(Actor);

// MADDPG's critic Q(s, a_1..a_n): [state, every agent's action] -> 64 -> 64 -> 1.
class CentralCriticImpl : public torch::nn::Module {
 public:
  CentralCriticImpl(int state_dim, int num_agents, int action_dim = 2,
                    std::vector<int64_t> hidden = {64, 64});
  // state [B, S], actions [B, n, action_dim] -> [B]
  torch::Tensor forward(const torch::Tensor& state, const torch::Tensor& actions);
  std::string Architecture() const;

 private:
  int state_dim_, num_agents_, action_dim_;
  Mlp mlp_{nullptr};
};
TORCH_MODULE(CentralCritic);

// One-hot rows of `ids` [B] with `n` columns.
torch::Tensor OneHot(const torch::Tensor& ids, int64_t n, const torch::TensorOptions& options);

}  // namespace rdh::policy
