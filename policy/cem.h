#pragma once
// Cross-entropy-method action selection over any utility with the split interface, batched over
// any number of agents and steps: the utility is encoded once, candidates only touch Evaluate().
#include <ATen/core/Generator.h>
#include <torch/types.h>

#include <functional>
#include <vector>

#include "policy/utility.h"

namespace rdh::policy {

enum class CemSquash {
  kBox,   // tanh per component into (-1, 1)^2 (the authors' CEM)
  kDisk,  // tanh of the length into the open unit disk: commutes with rotations
};

struct CemConfig {
  int samples = 64;          // candidates per iteration, >= elites
  int elites = 6;            // best candidates the distribution is refit on, >= 2
  int iterations = 2;        // >= 1; the best candidate of the last iteration is returned
  double init_std = 1.0;     // std of the first iteration's pre-squash Gaussian (mean 0)
  double explore_std = 0.1;  // std of the Gaussian noise Explore() adds
  CemSquash squash = CemSquash::kBox;
  int action_dim = 2;
  void Validate() const;  // throws std::invalid_argument
};

struct CemResult {
  torch::Tensor actions;  // [B, action_dim] best squashed candidate of the last iteration
  torch::Tensor q;        // [B] its utility
};

// What one iteration did (filled only when a trace is asked for: tests and debugging).
struct CemIteration {
  torch::Tensor mean, std;  // [B, A] the pre-squash distribution sampled from
  torch::Tensor pre;        // [B, S, A] pre-squash samples
  torch::Tensor actions;    // [B, S, A] candidates evaluated (squashed, rotated by the frame)
  torch::Tensor q;          // [B, S]
};

class Cem {
 public:
  // candidates [B, S, A] -> Q [B, S]
  using Objective = std::function<torch::Tensor(const torch::Tensor&)>;

  Cem(CemConfig config, uint64_t seed);

  // Maximises `objective` for B rows. `frame` [B, 2] (unit vectors, optional): candidates are
  // drawn in that frame and rotated into the caller's axes; give an equivariant frame (e.g. the
  // direction of the nearest entity) and, with the same draws, the chosen action rotates with the
  // world exactly. Runs without gradients.
  // Candidates are of `dtype` (the utility's).
  CemResult Maximize(const Objective& objective, int64_t rows, const torch::Tensor& frame = {},
                     std::vector<CemIteration>* trace = nullptr,
                     torch::Dtype dtype = torch::kFloat32,
                     const std::vector<torch::Tensor>* draws = nullptr);
  // The standard-normal draws Maximize makes for `rows` rows, one [rows, samples, action_dim]
  // tensor per iteration, in its order. Passed back to Maximize (`draws`), they let several
  // maximisations run on other threads with the results a serial run would give.
  std::vector<torch::Tensor> Draw(int64_t rows, torch::Dtype dtype = torch::kFloat32);
  // Convenience: encodes `obs` once and maximises the utility over its candidates.
  CemResult Greedy(UtilityNet& net, const ObsBatch& obs, const torch::Tensor& frame = {});

  // actions + N(0, explore_std^2), clamped to [-1, 1].
  torch::Tensor Explore(const torch::Tensor& actions);

  const CemConfig& config() const { return config_; }
  at::Generator& generator() { return generator_; }

 private:
  torch::Tensor Squash(const torch::Tensor& pre) const;
  CemConfig config_;
  at::Generator generator_;
};

}  // namespace rdh::policy
