#pragma once
// The fused greedy path of the MLP utility (COMIX, COVDN): Cem::Greedy(net, obs) on pre-packed
// float arrays, one observation row at a time, equal to the LibTorch path within float rounding
// (tests/policy/fused_mlp_test.cc) with the same draws from the CEM's generator. The LibTorch
// path evaluates every candidate of a block at once, a [rows x samples, 64] tensor per layer and
// ReLU (tens of MB on the learner's target batch) streamed through memory six times per CEM
// iteration; here one row's candidates ([64, 64] floats, stored unit by unit so every loop runs
// along the candidates) stay in the first-level cache from the first layer to Q.
#include <torch/types.h>

#include <memory>
#include <vector>

#include "policy/cem.h"
#include "policy/fused_cem.h"
#include "policy/mlp.h"

namespace rdh::policy {

class FusedMlp {
 public:
  // Whether `net` can take this path: an MLP utility with float32 weights and 2-D actions,
  // maximised by a CEM over 2-D actions.
  static bool Supports(UtilityNet& net, const CemConfig& cem);

  explicit FusedMlp(MlpUtilityImpl& net);  // packs the current weights
  bool Current() const { return packed_from_.Current(); }
  void Pack();

  // Q [B, S] of candidates [B, S, 2]: Evaluate(Encode(obs), actions).
  torch::Tensor Q(const ObsBatch& obs, const torch::Tensor& actions) const;
  // Cem::Greedy(net, obs, frame), with the same draws from the CEM's generator.
  CemResult Greedy(const ObsBatch& obs, Cem& cem, const torch::Tensor& frame = {});

  // One Greedy call's inputs and draws (Begin, in Greedy's order), then rows [begin, end) of
  // it (Finish, touching no LibTorch state: several may run at once on different threads).
  struct Call {
    torch::Tensor flat, ids, frame;  // [B, D] float, [B] int64, [B, 2] float or undefined
    std::vector<torch::Tensor> z;    // per CEM iteration [B, S, 2]
    CemConfig cem;
    int64_t rows() const { return flat.size(0); }
  };
  std::unique_ptr<Call> Begin(const ObsBatch& obs, Cem& cem, const torch::Tensor& frame = {});
  void Finish(const Call& call, int64_t begin, int64_t end, float* actions, float* q) const;

 private:
  struct Scratch;
  // The first layer's observation part of row b: bias + W_obs [obs, one-hot id], padded.
  void EncodeRow(const float* flat, int64_t id, float* hidden) const;
  // Q of `samples` candidates [S, 2] of a row encoded as `hidden`.
  void Score(const float* hidden, const float* actions, int samples, float* q,
             Scratch& scratch) const;

  MlpUtilityImpl& net_;
  MlpUtilityConfig config_;
  PackedFrom packed_from_;
  struct Layer {
    int in = 0, out = 0;
    std::vector<float> w, b;  // [out, in] as torch's Linear, [out]
  };
  int obs_in_ = 0, first_ = 0;               // D (+ n); width of the first layer
  std::vector<float> w_obs_;                 // [first_, obs_in_]: W's observation columns
  std::vector<float> w_act0_, w_act1_, b0_;  // [first_]: W's two action columns, the bias
  std::vector<Layer> hidden_;                // the hidden layers after the first
  std::vector<float> w_out_;                 // [last width]: the output layer
  float b_out_ = 0;
};

}  // namespace rdh::policy
