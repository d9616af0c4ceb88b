#pragma once
// COMIX: per-agent utilities Q_i(o_i, a_i) with shared parameters, CEM for the maximum over
// continuous actions, and a mixer (QMIX or VDN) trained on the masked TD error of Qtot. The whole
// batch [episodes x time x agents] goes through each network call at once.
#include <torch/optim/adam.h>

#include <atomic>
#include <functional>
#include <memory>

#include "learner/algorithm.h"
#include "learner/mixer.h"
#include "learner/replay_buffer.h"
#include "policy/cem.h"
#include "policy/fused_mlp.h"
#include "policy/fused_rdhnet.h"
#include "policy/utility.h"

namespace rdh::learner {

struct ComixConfig {
  double lr = 0.01;        // Adam learning rate, > 0
  double adam_eps = 0.01;  // Adam epsilon, > 0
  double gamma = 0.85;     // discount in [0, 1] (paper 0.99; authors' code and runs 0.85)
  double grad_clip = 0.5;  // max global gradient norm over utility and mixer, > 0
  TargetUpdate target_update = TargetUpdate::kSoft;
  double tau = 0.001;                // soft update rate in (0, 1]
  int target_update_interval = 200;  // gradient steps between hard copies, >= 1
  MixerKind mixer = MixerKind::kQmix;
  int mixer_embed = 64;
  policy::CemConfig cem;       // the target's maximisation (no exploration noise)
  bool nearest_frame = false;  // draw CEM candidates in the nearest entity's frame
  // The targets' CEM on the fused paths (policy/fused_rdhnet.h, policy/fused_mlp.h) where they
  // apply: the same draws, equal within float rounding. false: LibTorch, which replays runs
  // recorded before them.
  bool fused_targets = true;
  void Validate() const;  // throws std::invalid_argument
};

using UtilityFactory = std::function<std::shared_ptr<policy::UtilityNet>()>;

class Comix : public Algorithm {
 public:
  Comix(const ComixConfig& config, const UtilityFactory& make_utility, int num_agents,
        int state_dim, uint64_t seed);

  // One gradient step on a batch; then the target update.
  TrainStats Train(const EpisodeBatch& batch) override;
  // y_t = r_t + gamma * (1 - terminal_t) * Qtot_target(s_{t+1}, a*_{t+1}) [B, T], a* by CEM on the
  // target utility.
  torch::Tensor Targets(const EpisodeBatch& batch);
  void UpdateTargets();

  policy::UtilityNet& utility() { return *utility_; }
  policy::UtilityNet& target_utility() { return *target_utility_; }
  MixerImpl& mixer() { return *mixer_; }
  MixerImpl& target_mixer() { return *target_mixer_; }
  policy::AgentPolicy& policy() override { return policy_; }
  int64_t gradient_steps() const override { return steps_; }
  const ComixConfig& config() const { return config_; }

  void Save(torch::serialize::OutputArchive& archive) const override;
  void Load(torch::serialize::InputArchive& archive) override;

 private:
  static constexpr int64_t kTargetBlockRows = 256;  // rows per CEM block of the targets
  torch::Tensor Frame(const policy::ObsBatch& obs) const;
  // The fused target CEM in two halves: BeginFusedTargets makes every block's random draws (in
  // the LibTorch path's order); Run computes the blocks not yet taken from `next_block` into q,
  // touching no LibTorch state, so several threads may run it on one FusedTargets.
  struct FusedTargets {
    std::vector<std::function<void(float* q)>> blocks;  // block c's Q into q + starts[c]
    std::vector<int64_t> starts;
    torch::Tensor q;  // [rows] float
    std::atomic<size_t> next_block{0};
    void Run();
  };
  // The fused target CEM over these rows, or null where no fused path applies (fused_targets
  // off, HPN, weights or rows not float32).
  std::unique_ptr<FusedTargets> BeginFusedTargets(const policy::ObsBatch& next);
  template <class Packed>
  std::unique_ptr<FusedTargets> BeginFusedTargets(Packed& fast, const policy::ObsBatch& next);
  // y from the target utility's Q of every (b, t + 1, agent) row [B * T * n].
  torch::Tensor TargetsFromQ(const EpisodeBatch& batch, const torch::Tensor& q_next);
  ComixConfig config_;
  int num_agents_;
  std::shared_ptr<policy::UtilityNet> utility_, target_utility_;
  std::shared_ptr<MixerImpl> mixer_, target_mixer_;
  std::vector<torch::Tensor> params_;
  std::unique_ptr<torch::optim::Adam> optimizer_;
  policy::Cem cem_;
  policy::AgentPolicy policy_;
  // The packed target utility, if fused: RDHNet's or the MLP's.
  std::unique_ptr<policy::FusedRdhNet> fused_rdhnet_;
  std::unique_ptr<policy::FusedMlp> fused_mlp_;
  int64_t steps_ = 0;
};

}  // namespace rdh::learner
