#pragma once
// The actor-critic baselines of the paper (paper section 5.1; docs/configuration.md), all
// with one deterministic actor mu(o_i) shared by the agents (tanh output, one-hot agent id) and
// Gaussian exploration:
//   FACMAC: per-agent critics Q_i(o_i, a_i) mixed by QMIX with one-layer hypernetworks; the actor
//           loss is -Qtot(s, mu(o_1), ..., mu(o_n)), its gradient flows through the mixer.
//   MADDPG: one centralised critic Q(s, a_1..a_n); agent i's actor loss puts mu(o_i) in its slot
//           and keeps the buffer's actions for the others.
//   IDDPG:  per-agent critics Q_i(o_i, a_i) trained on the team reward, no mixer.
// Each adds action_reg * mean(mu^2) to the actor loss. Every Train() is one critic step on the TD
// error, then one actor step through the updated critic (the order of FACMAC's code), then a soft
// (or hard) update of every target network. RDHNet can be the actor (rdhnet_actor: equivariant,
// the force in each reference's frame turned back) and FACMAC's and IDDPG's per-agent critic
// (rdhnet_critic: the invariant utility COMIX maximises, here followed along its gradient).
#include <torch/optim/adam.h>

#include <memory>
#include <string>
#include <vector>

#include "learner/algorithm.h"
#include "learner/mixer.h"
#include "policy/mlp.h"

namespace rdh::learner {

enum class ActorCriticKind { kFacmac, kMaddpg, kIddpg };
std::string_view ActorCriticKindName(ActorCriticKind kind);

struct ActorCriticConfig {
  ActorCriticKind kind = ActorCriticKind::kFacmac;
  double actor_lr = 0.01;    // > 0
  double critic_lr = 0.01;   // > 0 (critic and mixer)
  double adam_eps = 0.01;    // > 0
  double gamma = 0.85;       // [0, 1]
  double grad_clip = 0.5;    // max global gradient norm of each step, > 0
  double action_reg = 1e-3;  // weight of mean(mu^2) in the actor loss, >= 0
  TargetUpdate target_update = TargetUpdate::kSoft;
  double tau = 0.001;  // (0, 1]
  int target_update_interval = 200;
  int mixer_embed = 64;                    // FACMAC's mixing width
  std::vector<int64_t> hidden = {64, 64};  // actor and critic hidden widths
  // With it the actor is RDHNet's, equivariant (policy::ActorImpl).
  std::optional<policy::RdhNetConfig> rdhnet_actor;
  // With it the per-agent critic (FACMAC, IDDPG) is RDHNet's invariant utility, not an MLP.
  std::optional<policy::RdhNetConfig> rdhnet_critic;
  bool actor_disk = false;  // the MLP actor squashes into the unit disk (policy::ActorConfig)
  void Validate() const;    // throws std::invalid_argument
};

// The actor every agent runs for this configuration (the learner's own, for the agent processes).
policy::ActorConfig AgentActorConfig(const ActorCriticConfig& config, int num_agents, int obs_dim,
                                     int action_dim = 2);

class ActorCritic : public Algorithm {
 public:
  // `obs_dim`: the flat observation width; `state_dim`: the mixer's / central critic's state.
  ActorCritic(const ActorCriticConfig& config, int num_agents, int obs_dim, int state_dim,
              int action_dim = 2);

  TrainStats Train(const EpisodeBatch& batch) override;
  policy::AgentPolicy& policy() override { return policy_; }
  int64_t gradient_steps() const override { return steps_; }
  void Save(torch::serialize::OutputArchive& archive) const override;
  void Load(torch::serialize::InputArchive& archive) override;

  // The two halves of Train() (tests): each steps only its own optimiser.
  TrainStats TrainCritic(const EpisodeBatch& batch);
  double TrainActor(const EpisodeBatch& batch);
  // The losses Train() descends, on the online networks (graphs attached).
  torch::Tensor CriticLoss(const EpisodeBatch& batch, torch::Tensor* mean_q = nullptr);
  torch::Tensor ActorLoss(const EpisodeBatch& batch);
  // y_t = r_t + gamma (1 - terminal_t) Q'(s_{t+1}, mu'(o_{t+1})): [B, T] (FACMAC: Qtot', MADDPG:
  // the central critic), [B, T, n] per agent for IDDPG.
  torch::Tensor Targets(const EpisodeBatch& batch);
  void UpdateTargets();

  const ActorCriticConfig& config() const { return config_; }
  policy::ActorImpl& actor() { return *actor_; }
  // The critic's modules: per-agent critic (FACMAC, IDDPG) or central critic (MADDPG), and the
  // mixer (FACMAC).
  std::vector<torch::nn::Module*> critic_modules();
  MixerImpl* mixer() { return mixer_.get(); }
  policy::UtilityNet* agent_critic() { return critic_ ? critic_.get() : nullptr; }
  policy::CentralCriticImpl* central_critic() { return central_ ? central_.get() : nullptr; }

 private:
  // Q of (observations, actions) for rows (b, t, agent) under the given networks: [B, T] for
  // FACMAC and MADDPG (mixed / central), [B, T, n] for IDDPG.
  torch::Tensor Value(bool target, const policy::ObsBatch& obs, const torch::Tensor& actions,
                      const torch::Tensor& state, int64_t b, int64_t t);
  // Every network with its target, under its checkpoint name ("target_" + name for the target):
  // the actor, then the critic's modules. `*_rng`: the generators of RDHNet's random references
  // (actor, per-agent critic), null for networks that draw none; the checkpoint keeps them.
  struct Network {
    std::string name;
    torch::nn::Module *online, *target;
    at::Generator *online_rng = nullptr, *target_rng = nullptr;
  };
  std::vector<Network> Networks();

  ActorCriticConfig config_;
  int num_agents_, action_dim_;
  policy::Actor actor_{nullptr}, target_actor_{nullptr};
  std::shared_ptr<policy::UtilityNet> critic_, target_critic_;        // FACMAC, IDDPG
  policy::CentralCritic central_{nullptr}, target_central_{nullptr};  // MADDPG
  std::shared_ptr<MixerImpl> mixer_, target_mixer_;                   // FACMAC
  std::vector<torch::Tensor> actor_params_, critic_params_;
  std::unique_ptr<torch::optim::Adam> actor_opt_, critic_opt_;
  policy::AgentPolicy policy_;
  int64_t steps_ = 0;
};

}  // namespace rdh::learner
