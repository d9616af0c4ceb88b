#include "policy/hpn.h"

#include <torch/torch.h>

#include <sstream>

#include "policy/check.h"
#include "policy/hypernet.h"

namespace rdh::policy {

void HpnConfig::Validate() const {
  Require(!entity_classes.empty(), "HpnConfig.entity_classes must not be empty", "[]");
  for (size_t i = 0; i < entity_classes.size(); ++i) {
    Require(entity_classes[i] >= 0 && entity_classes[i] < num_classes(),
            "HpnConfig.entity_classes must index class_dims", entity_classes[i]);
    Require(i == 0 || entity_classes[i] >= entity_classes[i - 1],
            "HpnConfig.entity_classes must be grouped in ascending class order", entity_classes[i]);
  }
  for (int d : class_dims) Require(d == 2 || d == 4, "HpnConfig.class_dims must be 2 or 4", d);
  Require(own_dim == 4, "HpnConfig.own_dim must be 4 (own velocity and position)", own_dim);
  Require(hyper_hidden >= 1 && embed >= 1 && heads >= 1 && head_hidden >= 1,
          "HpnConfig widths must be >= 1", hyper_hidden);
}

HpnUtilityImpl::HpnUtilityImpl(HpnConfig config) : config_(std::move(config)) {
  config_.Validate();
  class_ranges_ = ClassRanges(config_.entity_classes, config_.num_classes());
  const int64_t width = config_.heads * config_.embed;
  own_ = register_module("own", torch::nn::Linear(config_.own_dim, config_.embed));
  for (int c = 0; c < config_.num_classes(); ++c) {
    const int64_t d = config_.class_dims[c];
    hypernets_.push_back(register_module("hyper_" + std::to_string(c),
                                         ClassHypernet(d, config_.hyper_hidden, width)));
  }
  merge_weight_ = register_parameter("merge_weight", torch::ones({config_.heads, config_.embed}));
  head1_ = register_module("head1", torch::nn::Linear(config_.embed + 2, config_.head_hidden));
  head2_ = register_module("head2", torch::nn::Linear(config_.head_hidden, 1));
}

std::string HpnUtilityImpl::Architecture() const {
  std::ostringstream s;
  s << "hpn/1 classes=[";
  for (size_t i = 0; i < config_.entity_classes.size(); ++i) {
    s << (i ? "," : "") << config_.entity_classes[i];
  }
  s << "] dims=[";
  for (size_t i = 0; i < config_.class_dims.size(); ++i)
    s << (i ? "," : "") << config_.class_dims[i];
  s << "] hyper=" << config_.hyper_hidden << " embed=" << config_.embed << "x" << config_.heads
    << " head=" << config_.head_hidden;
  return s.str();
}

Encoding HpnUtilityImpl::Encode(const ObsBatch& obs) {
  // own [vel, pos] -> 64; per class: hypernet embeddings of raw entity features, summed; merged.
  const torch::Tensor own = own_->forward(torch::cat({obs.own_vel, obs.own_pos}, -1));  // [B, E]
  torch::Tensor heads_sum;
  for (size_t c = 0; c < class_ranges_.size(); ++c) {
    const auto [begin, end] = class_ranges_[c];
    if (begin < 0) continue;
    const int64_t ec = end - begin;
    torch::Tensor x = obs.entity_pos.narrow(1, begin, ec);  // [B, Ec, 2]
    if (config_.class_dims[c] == 4) x = torch::cat({x, obs.entity_vel.narrow(1, begin, ec)}, -1);
    torch::Tensor mask;
    if (obs.entity_mask.defined()) mask = obs.entity_mask.narrow(1, begin, ec);
    const torch::Tensor e = hypernets_[c]->SumEmbedding(x, mask);
    heads_sum = heads_sum.defined() ? heads_sum + e : e;
  }
  const torch::Tensor z = torch::relu(MergeHeads(heads_sum, merge_weight_) + own);  // [B, embed]
  Encoding enc;
  const torch::Tensor w_obs = head1_->weight.narrow(1, 0, config_.embed);
  enc.hidden = torch::linear(z, w_obs, head1_->bias).unsqueeze(1);  // [B, 1, head_hidden]
  return enc;
}

torch::Tensor HpnUtilityImpl::Evaluate(const Encoding& enc, const torch::Tensor& actions) {
  const torch::Tensor w_act = head1_->weight.narrow(1, config_.embed, 2);  // [H, 2]
  const torch::Tensor hidden = torch::relu(enc.hidden + torch::matmul(actions, w_act.t()));
  return head2_->forward(hidden).squeeze(-1);  // [B, S]
}

}  // namespace rdh::policy
