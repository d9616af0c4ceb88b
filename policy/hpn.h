#pragma once
// The HPN utility of the paper's PI-only ablation: permutation-invariant per-class hypernetworks on
// raw entity features in world axes (so NOT rotation-invariant), plus the agent's own embedding.
#include <torch/nn/modules/linear.h>

#include <vector>

#include "policy/hypernet.h"
#include "policy/utility.h"

namespace rdh::policy {

struct HpnConfig {
  std::vector<int> entity_classes;  // class of each observed entity [E], grouped ascending
  std::vector<int> class_dims;      // per class: 4 = relative position + velocity (agents, prey),
                                    // 2 = relative position only (landmarks, obstacles)
  int own_dim = 4;                  // own [vel, pos]
  int hyper_hidden = 64;
  int embed = 64;
  int heads = 4;
  int head_hidden = 64;
  int num_classes() const { return static_cast<int>(class_dims.size()); }
  void Validate() const;  // throws std::invalid_argument
};

class HpnUtilityImpl : public UtilityNet {
 public:
  explicit HpnUtilityImpl(HpnConfig config);
  Encoding Encode(const ObsBatch& obs) override;
  torch::Tensor Evaluate(const Encoding& enc, const torch::Tensor& actions) override;
  std::string Architecture() const override;

 private:
  HpnConfig config_;
  std::vector<std::pair<int64_t, int64_t>> class_ranges_;
  torch::nn::Linear own_{nullptr};        // Linear(own_dim, embed)
  std::vector<ClassHypernet> hypernets_;  // per class: d -> hyper_hidden -> (d+1) x heads*embed
  torch::Tensor merge_weight_;            // [heads, embed]
  torch::nn::Linear head1_{nullptr};      // Linear(embed + 2, head_hidden)
  torch::nn::Linear head2_{nullptr};      // Linear(head_hidden, 1)
};
TORCH_MODULE(HpnUtility);

}  // namespace rdh::policy
