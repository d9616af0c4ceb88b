#pragma once
// The fused greedy path: RDHNet's greedy CEM action computed on pre-packed float arrays, without
// autograd and without LibTorch's per-operation cost (~60 small operations per action), for the
// agent processes and evaluation. The LibTorch path (RdhNetImpl::Encode/Evaluate and
// Cem::Greedy) stays the reference the learner trains with; this one is equal to it within float
// rounding (tests/policy/fused_rdhnet_test.cc), drawing the same random numbers from the same
// generators.
//
// Packing folds everything linear after the pair-embedding sum into one matrix per class: the
// hypernetwork's output layer, the softmax merger of the heads and the observation half of the
// head's first layer. Q's observation part for a reference is then one product of the summed
// outer products [f, 1] x [h, 1] (650 values per class on cn3) with a [650, 64] matrix, instead
// of [650, 256] followed by the merger and [64, 64]: a quarter of the multiply-adds. With the
// authors' compatibility quirks (a ReLU on the merged embedding) that fold does not hold and the
// pack keeps the three steps.
#include <torch/types.h>

#include <memory>
#include <vector>

#include "policy/cem.h"
#include "policy/fused_cem.h"
#include "policy/rdhnet.h"

namespace rdh::policy {

class FusedRdhNet {
 public:
  // Whether `net` can take the fused path: an RDHNet with float32 weights, maximised by a CEM
  // over 2-D actions.
  static bool Supports(UtilityNet& net, const CemConfig& cem);

  explicit FusedRdhNet(RdhNetImpl& net);  // packs the current weights

  // True while the network's weights are the packed ones (no parameter written or replaced).
  bool Current() const;
  void Pack();  // reads the weights again

  // Q [B, S] of candidates [B, S, 2] for float observations [B]: Evaluate(Encode(obs), actions),
  // the references drawn as Encode draws them (kRandom: from the network's generator).
  torch::Tensor Q(const ObsBatch& obs, const torch::Tensor& actions);

  // Cem::Greedy(net, obs, frame), with the same draws from the network's and the CEM's
  // generators.
  CemResult Greedy(const ObsBatch& obs, Cem& cem, const torch::Tensor& frame = {});

  // One Greedy call's observations (as float arrays) and random draws.
  struct Inputs {
    torch::Tensor pos_t, vel_t, mask_t, own_t;  // contiguous copies, kept alive
    const float* pos = nullptr;                 // [B, E, 2]
    const float* vel = nullptr;                 // [B, E, 2]
    const float* mask = nullptr;                // [B, E] or null
    const float* own = nullptr;                 // [B, 2] or null
    int b = 0, e = 0;
  };
  struct Call {
    Inputs in;
    std::vector<std::vector<int>> refs;  // per row
    std::vector<torch::Tensor> z;        // per CEM iteration [B, S, 2]
    torch::Tensor frame;                 // [B, 2] contiguous, or undefined
    CemConfig cem;
    int64_t rows() const { return in.b; }
  };
  // Greedy in two halves, for several batches on several threads: Begin makes every random
  // draw of one Greedy call (in Greedy's order); Finish computes rows [begin, end) of it into
  // actions [B, 2] and q [B] (either may be null). Finish touches no LibTorch state and may run
  // concurrently on different calls or rows.
  std::unique_ptr<Call> Begin(const ObsBatch& obs, Cem& cem, const torch::Tensor& frame = {});
  void Finish(const Call& call, int64_t begin, int64_t end, float* actions, float* q) const;

 private:
  struct Row;  // one observation's encoding: Q's observation part per reference
  struct Scratch;
  Inputs Read(const ObsBatch& obs) const;
  void EncodeRow(const Inputs& in, int b, const std::vector<int>& refs, Row& row,
                 Scratch& scratch) const;
  void Score(const Row& row, const float* actions, int samples, float* q, Scratch& scratch) const;
  std::vector<std::vector<int>> References(const Inputs& in);

  RdhNetImpl& net_;
  RdhNetConfig config_;
  PackedFrom packed_from_;

  struct ClassBlock {
    int begin = 0, end = 0;     // entities [begin, end)
    std::vector<float> w_in_t;  // [F, H]: the hypernetwork's first layer, transposed
    std::vector<float> b_in;    // [H]
  };
  std::vector<ClassBlock> classes_;  // the classes that have entities, in order
  int f_ = 0, hyper_ = 0, hidden_ = 0, padded_hidden_ = 0, outer_ = 0;
  std::vector<float> centres_;  // RBF centres [R]
  // Without compat: rows of every class stacked, [classes * outer_, padded_hidden_].
  // With compat: the hypernetworks' output layers [classes * outer_, padded_width_].
  std::vector<float> packed_;
  int width_ = 0, padded_width_ = 0;
  std::vector<float> merge_;    // compat: softmax of the merge weight [heads * embed]
  std::vector<float> w_obs_t_;  // compat: [embed, padded_hidden_]
  std::vector<float> b1_;       // [padded_hidden_] (zero padded)
  std::vector<float> w_norm_, w_sin_, w_cos_, w2_;  // [hidden_]
  float b2_ = 0;
};

}  // namespace rdh::policy
