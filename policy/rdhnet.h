#pragma once
// RDHNet, the Relative Direction Hypernetwork utility Q_i(o_i, a_i). Every geometric input is
// expressed relative to a reference entity k (zero axis = the line from the agent to k), so Q is
// exactly invariant to rotating, translating and permuting the world.
#include <ATen/core/Generator.h>
#include <torch/nn/modules/linear.h>

#include <vector>

#include "policy/hypernet.h"
#include "policy/utility.h"

namespace rdh::policy {

enum class ReferenceMode {
  kAll,      // every other entity is a reference; Q is their mean (the paper's text)
  kNearest,  // the K nearest entities
  kRandom,   // K entities drawn at random on every Encode call (the authors' code)
};
std::string_view ReferenceModeName(ReferenceMode m);

// The velocity a static entity (landmark, obstacle) contributes to the pair features.
enum class StaticVelocity {
  kZero,       // its own velocity, 0: the agent's own motion never reaches the network
  kRelative,   // its velocity relative to the agent, 0 - own_vel (the authors' `_build_input`)
  kDirection,  // only the direction of that: -own_vel / |own_vel|, a unit vector (0 at rest)
};
std::string_view StaticVelocityName(StaticVelocity v);

struct RdhNetConfig {
  std::vector<int> entity_classes;  // class of each observed entity [E]; one hypernet per class,
                                    // entities of a class contiguous (e.g. {0,0,1,1,1} for cn3)
  int rbf_count = 3;                // Gaussian RBFs of the distance, centres evenly in [0, rbf_max]
  double rbf_max = 10.0;            // [m] last RBF centre
  double rbf_gamma = 0.02;          // [1/m^2] exp(-gamma * (d - c)^2)
  int hyper_hidden = 64;            // hidden width of each hypernetwork
  int embed = 64;                   // width of one head of the pair embedding
  int heads = 4;                    // embedding heads merged by a learnable softmax weight
  int head_hidden = 64;             // hidden width of the action head
  ReferenceMode references = ReferenceMode::kAll;
  int num_references = 3;           // K for kNearest / kRandom (clamped to E)
  std::vector<int> static_classes;  // classes whose entities never move (landmarks, obstacles)
  StaticVelocity static_velocity = StaticVelocity::kZero;  // what those entities' velocity is
  double static_velocity_scale = 1.0;  // multiplies it (kRelative, kDirection; 1 with kZero)
  bool authors_compat = false;  // the authors' two quirks: raw (unrotated) relative velocity,
                                // and a ReLU over the head's whole input (clips sin/cos at 0)
  // Large batches with gradients (the learner's online pass): the head merger and head1's
  // observation half folded into each hypernetwork's output layer, so the widest product is
  // [rows, 650] x [650, 64] instead of x [650, 256] (the same function, a quarter of its
  // multiply-adds, rounded differently). Not with authors_compat (its ReLU sits between them).
  bool fold_head = true;
  double eps = 1e-6;  // [m] added to norms before dividing (zero vectors -> 0)
  uint64_t seed = 0;  // generator of the random references

  // A pair feature vector f(k, j) of reference k and entity j: rbf_count Gaussian RBFs of their
  // distance, then these, in this order (both paths, RdhNetImpl::PairFeatures and FusedRdhNet,
  // index by them): 9 features with the default 3 RBFs.
  enum PairFeature : int {
    kSinBearing = 0,  // sin, cos of j's bearing minus k's
    kCosBearing,
    kSinVelocity,  // sin, cos of j's velocity direction minus k's bearing
    kCosVelocity,
    kRelVelX,  // v_j - v_k in k's frame (raw with authors_compat)
    kRelVelY,
    kPairTail,  // how many follow the RBFs
  };
  int pair_features() const { return rbf_count + kPairTail; }
  int num_classes() const;
  void Validate() const;  // throws std::invalid_argument
};

class RdhNetImpl : public UtilityNet {
 public:
  explicit RdhNetImpl(RdhNetConfig config);

  Encoding Encode(const ObsBatch& obs) override;
  torch::Tensor Evaluate(const Encoding& enc, const torch::Tensor& actions) override;
  std::string Architecture() const override;

  // The authors' way, kept as a reference: every pair's hypernetwork weights are built explicitly
  // (a [9, 256] matrix per pair) and the whole network runs for each candidate. obs [B],
  // actions [B, S, 2] -> Q [B, S]. Same result as Evaluate(Encode(obs), actions) for fixed
  // references.
  torch::Tensor ForwardPerCandidate(const ObsBatch& obs, const torch::Tensor& actions);

  // The pair features f(k, j) of `obs` [B, E] for the references `refs` [B, K] int64 ->
  // [B, K, E, F]: the RBFs of d_j, sin/cos(theta_j - theta_k), sin/cos(alpha_j - theta_k), and
  // v_j - v_k in k's frame (paper section 4.1). The input of the hypernetworks.
  torch::Tensor PairFeatures(const ObsBatch& obs, const torch::Tensor& refs) const;

  // The velocity every entity contributes [B, E, 2]: the observed one, or for static classes in
  // kRelative mode the velocity relative to the agent (entity_vel - own_vel).
  torch::Tensor EntityVelocity(const ObsBatch& obs) const;

  // The reference entities Encode would pick for `obs` [B, E] -> [B, K] int64 (draws for kRandom).
  torch::Tensor References(const ObsBatch& obs);
  const RdhNetConfig& config() const { return config_; }
  at::Generator& generator() { return generator_; }
  at::Generator* random_generator() override { return &generator_; }

 private:
  struct Geometry;  // per-batch directions and pair features
  Geometry Prepare(const ObsBatch& obs, const torch::Tensor& refs) const;
  Encoding EncodeWith(const ObsBatch& obs, const torch::Tensor& refs, bool direct);
  torch::Tensor ObservationPart(const torch::Tensor& merged) const;  // [.., embed] -> [.., hidden]

  RdhNetConfig config_;
  std::vector<std::pair<int64_t, int64_t>> class_ranges_;  // [begin, end) per class
  torch::Tensor static_mask_;  // [E, 1] float, 1 for entities of a static class (kRelative only)
  std::vector<ClassHypernet> hypernets_;  // per class: F -> hyper_hidden -> (F+1) x heads*embed
  torch::Tensor merge_weight_;            // [heads, embed], initialised to 1
  torch::nn::Linear head1_{nullptr};      // Linear(embed + 3, head_hidden)
  torch::nn::Linear head2_{nullptr};      // Linear(head_hidden, 1)
  at::Generator generator_;
};
TORCH_MODULE(RdhNet);

}  // namespace rdh::policy
