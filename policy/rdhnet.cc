#include "policy/rdhnet.h"

#include <ATen/CPUGeneratorImpl.h>
#include <torch/nn.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "policy/check.h"

namespace rdh::policy {
namespace F = torch::nn::functional;
using torch::indexing::Slice;

std::string_view ReferenceModeName(ReferenceMode m) {
  switch (m) {
    case ReferenceMode::kAll:
      return "all";
    case ReferenceMode::kNearest:
      return "nearest";
    case ReferenceMode::kRandom:
      return "random";
  }
  return "unknown";
}

std::string_view StaticVelocityName(StaticVelocity v) {
  switch (v) {
    case StaticVelocity::kZero:
      return "zero";
    case StaticVelocity::kRelative:
      return "relative";
    case StaticVelocity::kDirection:
      return "direction";
  }
  return "unknown";
}

int RdhNetConfig::num_classes() const {
  int n = 0;
  for (int c : entity_classes) n = std::max(n, c + 1);
  return n;
}

void RdhNetConfig::Validate() const {
  Require(!entity_classes.empty(), "RdhNetConfig.entity_classes must not be empty", "[]");
  for (size_t i = 0; i < entity_classes.size(); ++i) {
    Require(entity_classes[i] >= 0, "RdhNetConfig.entity_classes must be >= 0", entity_classes[i]);
    Require(i == 0 || entity_classes[i] >= entity_classes[i - 1],
            "RdhNetConfig.entity_classes must be grouped in ascending class order",
            entity_classes[i]);
  }
  for (int c : static_classes) {
    Require(c >= 0 && c < num_classes(),
            "RdhNetConfig.static_classes must name classes of entity_classes", c);
  }
  Require(std::isfinite(static_velocity_scale) && static_velocity_scale > 0,
          "RdhNetConfig.static_velocity_scale must be > 0", static_velocity_scale);
  Require(static_velocity != StaticVelocity::kZero || static_velocity_scale == 1.0,
          "RdhNetConfig.static_velocity_scale must be 1 with static_velocity zero",
          static_velocity_scale);
  Require(rbf_count >= 1, "RdhNetConfig.rbf_count must be >= 1", rbf_count);
  Require(rbf_max >= 0, "RdhNetConfig.rbf_max must be >= 0", rbf_max);
  Require(rbf_gamma > 0, "RdhNetConfig.rbf_gamma must be > 0", rbf_gamma);
  Require(hyper_hidden >= 1, "RdhNetConfig.hyper_hidden must be >= 1", hyper_hidden);
  Require(embed >= 1, "RdhNetConfig.embed must be >= 1", embed);
  Require(heads >= 1, "RdhNetConfig.heads must be >= 1", heads);
  Require(head_hidden >= 1, "RdhNetConfig.head_hidden must be >= 1", head_hidden);
  Require(num_references >= 1, "RdhNetConfig.num_references must be >= 1", num_references);
  Require(eps > 0, "RdhNetConfig.eps must be > 0", eps);
}

struct RdhNetImpl::Geometry {
  torch::Tensor ref_cos, ref_sin;  // [B, K]
  torch::Tensor pair;              // [B, K, E, F]
  torch::Tensor mask;              // [B, E] or undefined
  torch::Tensor ref_weight;        // [B, K]
};

RdhNetImpl::RdhNetImpl(RdhNetConfig config)
    : config_(std::move(config)), generator_(at::detail::createCPUGenerator(config_.seed)) {
  config_.Validate();
  const int64_t f = config_.pair_features();
  const int64_t width = config_.heads * config_.embed;
  class_ranges_ = ClassRanges(config_.entity_classes, config_.num_classes());
  for (int c = 0; c < config_.num_classes(); ++c) {
    hypernets_.push_back(register_module("hyper_" + std::to_string(c),
                                         ClassHypernet(f, config_.hyper_hidden, width)));
  }
  merge_weight_ = register_parameter("merge_weight", torch::ones({config_.heads, config_.embed}));
  head1_ = register_module("head1", torch::nn::Linear(config_.embed + 3, config_.head_hidden));
  head2_ = register_module("head2", torch::nn::Linear(config_.head_hidden, 1));
  if (config_.static_velocity != StaticVelocity::kZero) {
    std::vector<float> is_static(config_.entity_classes.size(), 0.0f);
    for (size_t j = 0; j < is_static.size(); ++j) {
      for (int c : config_.static_classes) is_static[j] += config_.entity_classes[j] == c ? 1 : 0;
    }
    // Derived from the config, so not a buffer: blobs and checkpoints keep their format.
    static_mask_ = torch::tensor(is_static).view({static_cast<int64_t>(is_static.size()), 1});
  }
}

std::string RdhNetImpl::Architecture() const {
  std::ostringstream s;
  s << "rdhnet/1 classes=[";
  for (size_t i = 0; i < config_.entity_classes.size(); ++i) {
    s << (i ? "," : "") << config_.entity_classes[i];
  }
  s << "] rbf=" << config_.rbf_count << ":" << config_.rbf_max << ":" << config_.rbf_gamma
    << " hyper=" << config_.hyper_hidden << " embed=" << config_.embed << "x" << config_.heads
    << " head=" << config_.head_hidden << " refs=" << ReferenceModeName(config_.references);
  if (config_.references != ReferenceMode::kAll) s << ":" << config_.num_references;
  // Zero, the original input, adds nothing: blobs written before the option existed still load.
  if (config_.static_velocity != StaticVelocity::kZero) {
    s << " static_vel=" << StaticVelocityName(config_.static_velocity);
    if (config_.static_velocity_scale != 1.0) s << "*" << config_.static_velocity_scale;
  }
  s << (config_.authors_compat ? " compat" : "");
  return s.str();
}

torch::Tensor RdhNetImpl::References(const ObsBatch& obs) {
  const int64_t b = obs.entity_pos.size(0), e = obs.entity_pos.size(1);
  const int64_t k = std::min<int64_t>(config_.num_references, e);
  const auto long_opts = torch::TensorOptions().dtype(torch::kInt64);
  switch (config_.references) {
    case ReferenceMode::kAll:
      return torch::arange(e, long_opts).unsqueeze(0).expand({b, e});
    case ReferenceMode::kNearest: {
      torch::Tensor d = obs.entity_pos.norm(2, -1);  // [B, E]
      if (obs.entity_mask.defined()) d = d.masked_fill(obs.entity_mask <= 0, INFINITY);
      return std::get<1>(d.topk(k, 1, /*largest=*/false, /*sorted=*/true));
    }
    case ReferenceMode::kRandom: {
      torch::Tensor r =
          torch::rand({b, e}, generator_, torch::TensorOptions().dtype(torch::kFloat32));
      if (obs.entity_mask.defined()) r = r.masked_fill(obs.entity_mask <= 0, -1.0);
      return std::get<1>(r.topk(k, 1, /*largest=*/true, /*sorted=*/false));
    }
  }
  throw std::logic_error("unknown reference mode");
}

torch::Tensor RdhNetImpl::EntityVelocity(const ObsBatch& obs) const {
  if (config_.static_velocity == StaticVelocity::kZero) return obs.entity_vel;
  Require(obs.own_vel.defined() && obs.own_vel.dim() == 2 &&
              obs.own_vel.size(0) == obs.entity_vel.size(0) && obs.own_vel.size(1) == 2,
          "ObsBatch.own_vel must be [B, 2] for static_velocity relative or direction",
          obs.own_vel.defined() ? obs.own_vel.sizes() : torch::IntArrayRef{});
  // v_j - own_vel for the static entities: a landmark moves towards an agent flying away from it.
  torch::Tensor own = obs.own_vel;  // [B, 2]
  if (config_.static_velocity == StaticVelocity::kDirection) {
    own = own / (own.norm(2, -1, /*keepdim=*/true) + config_.eps);
  }
  if (config_.static_velocity_scale != 1.0) own = own * config_.static_velocity_scale;
  const torch::Tensor mask = static_mask_.to(obs.entity_vel.dtype());  // [E, 1]
  return obs.entity_vel - mask * own.unsqueeze(1);                     // [B, E, 2]
}

RdhNetImpl::Geometry RdhNetImpl::Prepare(const ObsBatch& obs, const torch::Tensor& refs) const {
  Require(obs.entity_pos.dim() == 3 && obs.entity_pos.size(2) == 2,
          "ObsBatch.entity_pos must be [B, E, 2]", obs.entity_pos.sizes());
  Require(obs.entity_pos.size(1) == static_cast<int64_t>(config_.entity_classes.size()),
          "ObsBatch.entity_pos must have one row per entity of RdhNetConfig.entity_classes",
          obs.entity_pos.sizes());
  Require(obs.entity_vel.sizes() == obs.entity_pos.sizes(),
          "ObsBatch.entity_vel must have the shape of entity_pos", obs.entity_vel.sizes());
  const double eps = config_.eps;
  const torch::Tensor& pos = obs.entity_pos;      // [B, E, 2]
  const torch::Tensor vel = EntityVelocity(obs);  // [B, E, 2]
  // Directions as unit vectors built from coordinates (no atan2): theta_j, alpha_j.
  const torch::Tensor dist = pos.norm(2, -1);                  // [B, E]
  const torch::Tensor dir = pos / (dist + eps).unsqueeze(-1);  // [B, E, 2]
  const torch::Tensor vdir = vel / (vel.norm(2, -1) + eps).unsqueeze(-1);
  const torch::Tensor cos_t = dir.select(-1, 0), sin_t = dir.select(-1, 1);
  const torch::Tensor cos_a = vdir.select(-1, 0), sin_a = vdir.select(-1, 1);

  Geometry g;
  g.ref_cos = cos_t.gather(1, refs);  // [B, K]
  g.ref_sin = sin_t.gather(1, refs);
  const torch::Tensor ck = g.ref_cos.unsqueeze(2), sk = g.ref_sin.unsqueeze(2);  // [B, K, 1]
  auto minus_ref = [&](const torch::Tensor& c, const torch::Tensor& s) {         // angle - theta_k
    const torch::Tensor cj = c.unsqueeze(1), sj = s.unsqueeze(1);                // [B, 1, E]
    return std::pair{sj * ck - cj * sk, cj * ck + sj * sk};  // sin, cos [B, K, E]
  };
  const auto [sin_jt, cos_jt] = minus_ref(cos_t, sin_t);
  const auto [sin_ja, cos_ja] = minus_ref(cos_a, sin_a);
  // Relative velocity v_j - v_k, rotated into k's frame (raw in compat mode).
  const torch::Tensor vk = vel.gather(1, refs.unsqueeze(-1).expand({-1, -1, 2}));  // [B, K, 2]
  const torch::Tensor rel = vel.unsqueeze(1) - vk.unsqueeze(2);                    // [B, K, E, 2]
  torch::Tensor rel_x = rel.select(-1, 0), rel_y = rel.select(-1, 1);
  if (!config_.authors_compat) {
    const torch::Tensor rx = rel_x * ck + rel_y * sk, ry = rel_y * ck - rel_x * sk;
    rel_x = rx;
    rel_y = ry;
  }
  // Gaussian RBFs of the distance, shared by every reference.
  const torch::Tensor centres =
      torch::linspace(0.0, config_.rbf_max, config_.rbf_count, pos.options());
  const torch::Tensor rbf =
      torch::exp(-config_.rbf_gamma * (dist.unsqueeze(-1) - centres).pow(2));  // [B, E, R]
  const int64_t k = refs.size(1);
  std::vector<torch::Tensor> parts(1 + RdhNetConfig::kPairTail);  // the RBFs, then the tail
  parts[0] = rbf.unsqueeze(1).expand({-1, k, -1, -1});
  parts[1 + RdhNetConfig::kSinBearing] = sin_jt.unsqueeze(-1);
  parts[1 + RdhNetConfig::kCosBearing] = cos_jt.unsqueeze(-1);
  parts[1 + RdhNetConfig::kSinVelocity] = sin_ja.unsqueeze(-1);
  parts[1 + RdhNetConfig::kCosVelocity] = cos_ja.unsqueeze(-1);
  parts[1 + RdhNetConfig::kRelVelX] = rel_x.unsqueeze(-1);
  parts[1 + RdhNetConfig::kRelVelY] = rel_y.unsqueeze(-1);
  g.pair = torch::cat(parts, -1);  // [B, K, E, F]
  g.mask = obs.entity_mask;
  if (g.mask.defined()) {
    const torch::Tensor valid = g.mask.gather(1, refs);  // [B, K]
    g.ref_weight = valid / valid.sum(1, true).clamp_min(1.0);
  } else {
    g.ref_weight = torch::full({pos.size(0), k}, 1.0 / static_cast<double>(k), pos.options());
  }
  return g;
}

torch::Tensor RdhNetImpl::PairFeatures(const ObsBatch& obs, const torch::Tensor& refs) const {
  return Prepare(obs, refs).pair;
}

torch::Tensor RdhNetImpl::ObservationPart(const torch::Tensor& merged) const {
  // The head's first layer on [m_k, action features] splits into W_m m_k + b and W_a action.
  const torch::Tensor m = config_.authors_compat ? torch::relu(merged) : merged;
  const torch::Tensor w_obs = head1_->weight.narrow(1, 0, config_.embed);  // [H, embed]
  return torch::linear(m, w_obs, head1_->bias);
}

Encoding RdhNetImpl::Encode(const ObsBatch& obs) {
  return EncodeWith(obs, References(obs), /*direct=*/false);
}

Encoding RdhNetImpl::EncodeWith(const ObsBatch& obs, const torch::Tensor& refs, bool direct) {
  const Geometry g = Prepare(obs, refs);
  const int64_t b = g.pair.size(0), k = g.pair.size(1), f = config_.pair_features();
  // Folding costs one [650, 256] x [256, 64] product per class: worth it from a few hundred rows.
  constexpr int64_t kFoldRows = 256;
  const bool fold = config_.fold_head && !config_.authors_compat && !direct &&
                    torch::GradMode::is_enabled() && b * k >= kFoldRows;
  torch::Tensor fold_matrix;  // [heads * embed, head_hidden]: the merger, then head1's half
  if (fold) {
    const torch::Tensor w_obs = head1_->weight.narrow(1, 0, config_.embed);  // [H, embed]
    fold_matrix = (torch::softmax(merge_weight_, 0).unsqueeze(-1) * w_obs.t().unsqueeze(0))
                      .reshape({config_.heads * config_.embed, config_.head_hidden});
  }
  // Summed over every class: the pair embeddings [B, K, heads * embed], or folded, head1's
  // observation part without its bias [B, K, head_hidden].
  torch::Tensor heads_sum;
  for (size_t c = 0; c < class_ranges_.size(); ++c) {
    const auto [begin, end] = class_ranges_[c];
    if (begin < 0) continue;
    const int64_t ec = end - begin;
    const torch::Tensor fc = g.pair.narrow(2, begin, ec).reshape({b * k, ec, f});  // [BK, Ec, F]
    torch::Tensor mask;
    if (g.mask.defined()) mask = g.mask.narrow(1, begin, ec).repeat_interleave(k, 0);  // [BK, Ec]
    ClassHypernet& net = hypernets_[c];
    torch::Tensor e;
    if (fold) {
      e = net->OuterSum(fc, mask).mm(net->FullWeight().mm(fold_matrix));
    } else {
      e = direct ? net->SumEmbeddingDirect(fc, mask) : net->SumEmbedding(fc, mask);
    }
    e = e.view({b, k, -1});
    heads_sum = heads_sum.defined() ? heads_sum + e : e;
  }
  Encoding enc;
  enc.hidden = fold ? heads_sum + head1_->bias  // [B, K, head_hidden]
                    : ObservationPart(MergeHeads(heads_sum, merge_weight_));
  enc.ref_cos = g.ref_cos;
  enc.ref_sin = g.ref_sin;
  enc.ref_weight = g.ref_weight;
  return enc;
}

torch::Tensor RdhNetImpl::Evaluate(const Encoding& enc, const torch::Tensor& actions) {
  Require(actions.dim() == 3 && actions.size(2) == 2, "RdhNet::Evaluate actions must be [B, S, 2]",
          actions.sizes());
  const double eps = config_.eps;
  const torch::Tensor norm = actions.norm(2, -1);  // [B, S]
  const torch::Tensor unit = actions / (norm + eps).unsqueeze(-1);
  const torch::Tensor cb = unit.select(-1, 0).unsqueeze(1), sb = unit.select(-1, 1).unsqueeze(1);
  const torch::Tensor ck = enc.ref_cos.unsqueeze(2), sk = enc.ref_sin.unsqueeze(2);  // [B, K, 1]
  // |a|, sin(beta - theta_k), cos(beta - theta_k)                                   [B, K, S, 3]
  torch::Tensor feat = torch::stack(
      {norm.unsqueeze(1).expand({-1, ck.size(1), -1}), sb * ck - cb * sk, cb * ck + sb * sk}, -1);
  if (config_.authors_compat) feat = torch::relu(feat);
  const torch::Tensor w_act = head1_->weight.narrow(1, config_.embed, 3);  // [H, 3]
  const torch::Tensor hidden =
      torch::relu(enc.hidden.unsqueeze(2) + torch::matmul(feat, w_act.t()));
  const torch::Tensor q = head2_->forward(hidden).squeeze(-1);  // [B, K, S]
  return (q * enc.ref_weight.unsqueeze(2)).sum(1);              // mean over references -> [B, S]
}

torch::Tensor RdhNetImpl::ForwardPerCandidate(const ObsBatch& obs, const torch::Tensor& actions) {
  const int64_t b = actions.size(0), s = actions.size(1);
  // Every candidate gets its own copy of the observation and the whole network, as in the
  // authors' CEM, with each pair's hypernetwork weights built explicitly.
  const torch::Tensor refs = References(obs).repeat_interleave(s, 0);
  const Encoding enc = EncodeWith(obs.RepeatEach(s), refs, /*direct=*/true);
  return Evaluate(enc, actions.reshape({b * s, 1, 2})).view({b, s});
}

}  // namespace rdh::policy
