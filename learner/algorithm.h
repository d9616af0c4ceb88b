#pragma once
// What every training algorithm offers the trainer and the DDS learner: one gradient step on a
// batch of episodes, the decentralised policy the agents act with (its online weights), and a
// checkpoint. COMIX/COVDN (learner/comix.h) and FACMAC/MADDPG/IDDPG (learner/actor_critic.h)
// implement it.
#include <torch/nn/module.h>
#include <torch/serialize/archive.h>

#include <cstdint>
#include <memory>
#include <string>

#include "learner/replay_buffer.h"
#include "policy/agent_policy.h"

namespace rdh::learner {

enum class TargetUpdate {
  kSoft,  // Polyak: target <- (1 - tau) target + tau online after every gradient step (authors)
  kHard,  // copy every target_update_interval gradient steps (the paper's "every 200")
};

struct TrainStats {
  double loss = 0;        // masked mean squared TD error (the critic's, for actor-critic)
  double mean_q = 0;      // masked mean of Qtot(s_t, a_t) (or of the critic's Q)
  double grad_norm = 0;   // global gradient norm of the TD loss before clipping
  double actor_loss = 0;  // actor-critic only: the policy loss before its step
};

class Algorithm {
 public:
  virtual ~Algorithm() = default;
  // One gradient step on a batch (critic and actor for actor-critic), then the target update.
  virtual TrainStats Train(const EpisodeBatch& batch) = 0;
  // The policy every agent runs, with the online weights.
  virtual policy::AgentPolicy& policy() = 0;
  virtual int64_t gradient_steps() const = 0;
  virtual void Save(torch::serialize::OutputArchive& archive) const = 0;
  virtual void Load(torch::serialize::InputArchive& archive) = 0;
};

// Copies every parameter and buffer of `from` into `to` (same architecture).
void CopyWeights(const torch::nn::Module& from, torch::nn::Module& to);
// to <- (1 - tau) to + tau from.
void SoftUpdate(const torch::nn::Module& from, torch::nn::Module& to, double tau);
// Every parameter and buffer of `module` under `prefix` in a checkpoint archive, and back (the read
// checks each shape and names the tensor that does not fit).
void WriteModule(torch::serialize::OutputArchive& archive, const std::string& prefix,
                 const torch::nn::Module& module);
void ReadModule(torch::serialize::InputArchive& archive, const std::string& prefix,
                torch::nn::Module& module);
// A fresh tensor per read (reading into a defined tensor would resize its storage).
torch::Tensor ReadTensor(torch::serialize::InputArchive& archive, const std::string& key);
// Masked mean of `x` over the cells where `mask` (same shape or broadcastable) is 1.
torch::Tensor MaskedMean(const torch::Tensor& x, const torch::Tensor& mask);

}  // namespace rdh::learner
