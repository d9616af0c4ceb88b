#pragma once
// The decentralised policy one agent runs, whatever trained it: a utility Q_i(o_i, a) maximised by
// CEM (COMIX, COVDN, RDHNet, HPN) or a deterministic actor mu(o_i) (FACMAC, MADDPG, IDDPG). Either
// way it is one torch module whose weights travel as one blob (policy/weights.h).
#include <functional>
#include <memory>
#include <string>

#include "policy/cem.h"
#include "policy/fused_mlp.h"
#include "policy/fused_rdhnet.h"
#include "policy/mlp.h"
#include "policy/utility.h"

namespace rdh::policy {

class AgentPolicy {
 public:
  explicit AgentPolicy(std::shared_ptr<UtilityNet> utility, bool nearest_frame = false);
  explicit AgentPolicy(Actor actor);

  // Greedy actions [B, action_dim] for B observations, without gradients. `cem` maximises a
  // utility (an actor ignores it). An RDHNet or MLP utility of float weights takes the fused
  // path (policy/fused_rdhnet.h, policy/fused_mlp.h, repacked whenever the weights change), unless
  // it is switched off.
  torch::Tensor Greedy(const ObsBatch& obs, Cem& cem);
  // The same through LibTorch's Encode/Evaluate always: the reference the fused path is tested
  // against, and what the in-process trainer's exploring episodes act with.
  torch::Tensor GreedyLibTorch(const ObsBatch& obs, Cem& cem);

  // Whether Greedy may take the fused path (default true), and whether it would for `cem`.
  void set_fused(bool on) { fused_allowed_ = on; }
  bool fused(const Cem& cem);

  torch::nn::Module& module();
  const torch::nn::Module& module() const;
  std::string Architecture() const;
  bool is_actor() const { return !utility_; }
  UtilityNet* utility() { return utility_.get(); }  // null for an actor

 private:
  std::shared_ptr<UtilityNet> utility_;
  Actor actor_{nullptr};
  bool nearest_frame_ = false;
  bool fused_allowed_ = true;
  std::unique_ptr<FusedRdhNet> fused_rdhnet_;  // packed on first use (RDHNet)
  std::unique_ptr<FusedMlp> fused_mlp_;        // packed on first use (the MLP utility)
};

// Each call returns a freshly initialised policy (weights from torch's global generator).
using PolicyFactory = std::function<std::shared_ptr<AgentPolicy>()>;

}  // namespace rdh::policy
