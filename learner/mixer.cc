#include "learner/mixer.h"

#include <torch/torch.h>

#include <stdexcept>

namespace rdh::learner {

void QmixConfig::Validate() const {
  auto need = [](bool ok, const char* what, int got) {
    if (!ok) throw std::invalid_argument(std::string(what) + ", got " + std::to_string(got));
  };
  need(num_agents >= 1, "QmixConfig.num_agents must be >= 1", num_agents);
  need(state_dim >= 1, "QmixConfig.state_dim must be >= 1", state_dim);
  need(embed >= 1, "QmixConfig.embed must be >= 1", embed);
  need(hyper_hidden >= 1, "QmixConfig.hyper_hidden must be >= 1", hyper_hidden);
  need(hypernet_layers == 1 || hypernet_layers == 2, "QmixConfig.hypernet_layers must be 1 or 2",
       hypernet_layers);
}

QmixImpl::QmixImpl(QmixConfig config) : config_(config) {
  config_.Validate();
  const int64_t s = config_.state_dim, e = config_.embed, h = config_.hyper_hidden;
  const int64_t n = config_.num_agents;
  if (config_.hypernet_layers == 2) {
    hyper_w1_ = torch::nn::Sequential(torch::nn::Linear(s, h), torch::nn::ReLU(),
                                      torch::nn::Linear(h, e * n));
    hyper_w2_ =
        torch::nn::Sequential(torch::nn::Linear(s, h), torch::nn::ReLU(), torch::nn::Linear(h, e));
  } else {
    hyper_w1_ = torch::nn::Sequential(torch::nn::Linear(s, e * n));
    hyper_w2_ = torch::nn::Sequential(torch::nn::Linear(s, e));
  }
  register_module("hyper_w1", hyper_w1_);
  register_module("hyper_w2", hyper_w2_);
  hyper_b1_ = register_module("hyper_b1", torch::nn::Linear(s, e));
  value_ = register_module(
      "value",
      torch::nn::Sequential(torch::nn::Linear(s, e), torch::nn::ReLU(), torch::nn::Linear(e, 1)));
}

torch::Tensor QmixImpl::Mix(const torch::Tensor& q, const torch::Tensor& state) {
  const int64_t rows = q.size(0), n = config_.num_agents, e = config_.embed;
  // h = ELU(q . |w1(s)| + b1(s)); Qtot = h . |w2(s)| + V(s)
  const torch::Tensor w1 = torch::abs(hyper_w1_->forward(state)).view({rows, n, e});
  const torch::Tensor b1 = hyper_b1_->forward(state).view({rows, 1, e});
  const torch::Tensor hidden = torch::elu(torch::bmm(q.view({rows, 1, n}), w1) + b1);  // [N, 1, e]
  const torch::Tensor w2 = torch::abs(hyper_w2_->forward(state)).view({rows, e, 1});
  return (torch::bmm(hidden, w2).view({rows}) + value_->forward(state).view({rows}));
}

std::string QmixImpl::Architecture() const {
  return "qmix/1 agents=" + std::to_string(config_.num_agents) +
         " state=" + std::to_string(config_.state_dim) + " embed=" + std::to_string(config_.embed) +
         " layers=" + std::to_string(config_.hypernet_layers);
}

torch::Tensor VdnImpl::Mix(const torch::Tensor& q, const torch::Tensor&) { return q.sum(1); }

std::shared_ptr<MixerImpl> MakeMixer(MixerKind kind, int num_agents, int state_dim, int embed) {
  switch (kind) {
    case MixerKind::kQmix:
      return std::make_shared<QmixImpl>(QmixConfig{num_agents, state_dim, embed, 64, 2});
    case MixerKind::kQmix1:
      return std::make_shared<QmixImpl>(QmixConfig{num_agents, state_dim, embed, 64, 1});
    case MixerKind::kVdn:
      return std::make_shared<VdnImpl>();
  }
  throw std::logic_error("unknown mixer kind");
}

}  // namespace rdh::learner
