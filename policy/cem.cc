#include "policy/cem.h"

#include <ATen/CPUGeneratorImpl.h>
#include <torch/torch.h>

#include "policy/check.h"

namespace rdh::policy {

void CemConfig::Validate() const {
  Require(elites >= 2, "CemConfig.elites must be >= 2 (the std refit needs two)", elites);
  Require(samples >= elites, "CemConfig.samples must be >= elites", samples);
  Require(iterations >= 1, "CemConfig.iterations must be >= 1", iterations);
  Require(init_std > 0, "CemConfig.init_std must be > 0", init_std);
  Require(explore_std >= 0, "CemConfig.explore_std must be >= 0", explore_std);
  Require(action_dim >= 1, "CemConfig.action_dim must be >= 1", action_dim);
  Require(squash == CemSquash::kBox || action_dim == 2,
          "CemConfig.action_dim must be 2 with the disk squash", action_dim);
}

Cem::Cem(CemConfig config, uint64_t seed)
    : config_(config), generator_(at::detail::createCPUGenerator(seed)) {
  config_.Validate();
}

torch::Tensor Cem::Squash(const torch::Tensor& pre) const {
  if (config_.squash == CemSquash::kBox) return torch::tanh(pre);
  const torch::Tensor len = pre.norm(2, -1, true);
  return pre * (torch::tanh(len) / len.clamp_min(1e-12));
}

std::vector<torch::Tensor> Cem::Draw(int64_t rows, torch::Dtype dtype) {
  std::vector<torch::Tensor> out;
  const auto opts = torch::TensorOptions().dtype(dtype);
  for (int it = 0; it < config_.iterations; ++it) {
    out.push_back(torch::randn({rows, config_.samples, config_.action_dim}, generator_, opts));
  }
  return out;
}

CemResult Cem::Maximize(const Objective& objective, int64_t rows, const torch::Tensor& frame,
                        std::vector<CemIteration>* trace, torch::Dtype dtype,
                        const std::vector<torch::Tensor>* draws) {
  Require(!draws || static_cast<int>(draws->size()) == config_.iterations,
          "Cem::Maximize needs one draw per iteration", draws ? draws->size() : 0);
  torch::NoGradGuard no_grad;
  const int64_t s = config_.samples, a = config_.action_dim;
  const auto opts = torch::TensorOptions().dtype(dtype);
  torch::Tensor mean = torch::zeros({rows, a}, opts);
  torch::Tensor std = torch::full({rows, a}, config_.init_std, opts);
  for (int it = 0; it < config_.iterations; ++it) {
    // Sample pre-squash values, squash, express in the caller's axes, score.
    const torch::Tensor z = draws ? (*draws)[it] : torch::randn({rows, s, a}, generator_, opts);
    const torch::Tensor pre = mean.unsqueeze(1) + std.unsqueeze(1) * z;
    torch::Tensor act = Squash(pre);  // [B, S, A]
    if (frame.defined()) {
      const torch::Tensor c = frame.select(1, 0).view({rows, 1}),
                          sn = frame.select(1, 1).view({rows, 1});
      const torch::Tensor x = act.select(2, 0), y = act.select(2, 1);
      act = torch::stack({c * x - sn * y, sn * x + c * y}, 2);
    }
    const torch::Tensor q = objective(act);  // [B, S]
    if (trace) trace->push_back({mean, std, pre, act, q});
    if (it + 1 == config_.iterations) {
      const torch::Tensor best = q.argmax(1, true);  // [B, 1]
      return {act.gather(1, best.unsqueeze(-1).expand({rows, 1, a})).squeeze(1),
              q.gather(1, best).squeeze(1)};
    }
    // Refit mean and unbiased std of the elites' pre-squash values.
    const torch::Tensor elite = std::get<1>(q.topk(config_.elites, 1));  // [B, N]
    const torch::Tensor chosen = pre.gather(1, elite.unsqueeze(-1).expand({rows, -1, a}));
    mean = chosen.mean(1);
    std = chosen.std(1, /*unbiased=*/true);
  }
  throw std::logic_error("unreachable: CemConfig.iterations >= 1");
}

CemResult Cem::Greedy(UtilityNet& net, const ObsBatch& obs, const torch::Tensor& frame) {
  torch::NoGradGuard no_grad;
  const Encoding enc = net.Encode(obs);
  const torch::Dtype dtype = enc.hidden.scalar_type();
  return Maximize([&](const torch::Tensor& c) { return net.Evaluate(enc, c); }, obs.size(), frame,
                  nullptr, dtype);
}

torch::Tensor Cem::Explore(const torch::Tensor& actions) {
  torch::NoGradGuard no_grad;
  const torch::Tensor noise = torch::randn(actions.sizes(), generator_, actions.options());
  return (actions + config_.explore_std * noise).clamp(-1.0, 1.0);
}

}  // namespace rdh::policy
