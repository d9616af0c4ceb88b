#include "policy/fused_rdhnet.h"

#include <ATen/CPUGeneratorImpl.h>
#include <ATen/core/DistributionsHelper.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <numeric>

#include "policy/check.h"
#include "policy/fused_kernels.h"
#include "policy/hypernet.h"

namespace rdh::policy {
namespace {

constexpr float kLeakySlope = 0.01f;  // torch::nn::functional::leaky_relu's default

const float* FloatData(const torch::Tensor& t, const char* what) {
  Require(t.scalar_type() == torch::kFloat32 && t.is_contiguous(),
          "the fused RDHNet path takes contiguous float32 tensors", what);
  return t.data_ptr<float>();
}

}  // namespace

struct FusedRdhNet::Row {
  int k = 0;
  std::vector<float> hidden;  // [k, padded_hidden_]: head1's observation part per reference
  std::vector<float> ref_cos, ref_sin, weight;  // [k]
};

// Working arrays, reused from row to row and call to call of one Finish or Q.
struct FusedRdhNet::Scratch {
  std::vector<float> outer, h, embed, merged;
  std::vector<float> vel, cos_t, sin_t, cos_a, sin_a, rbf, f;  // EncodeRow, per entity
  std::vector<float> norm, ux, uy, sn, cs;                     // Score, per candidate
};

bool FusedRdhNet::Supports(UtilityNet& net, const CemConfig& cem) {
  if (cem.action_dim != 2 || dynamic_cast<RdhNetImpl*>(&net) == nullptr) return false;
  return FloatCpuParameters(net.parameters());
}

FusedRdhNet::FusedRdhNet(RdhNetImpl& net) : net_(net), config_(net.config()) { Pack(); }

bool FusedRdhNet::Current() const { return packed_from_.Current(); }

void FusedRdhNet::Pack() {
  torch::NoGradGuard no_grad;
  const auto named = net_.named_parameters(/*recurse=*/true);
  auto param = [&](const std::string& name) {
    const torch::Tensor* t = named.find(name);
    if (t == nullptr) throw std::logic_error("FusedRdhNet: RDHNet has no parameter " + name);
    return *t;
  };
  packed_from_.Record(net_.parameters());

  const RdhNetConfig& c = config_;
  f_ = c.pair_features();
  hyper_ = c.hyper_hidden;
  hidden_ = c.head_hidden;
  padded_hidden_ = kernels::PaddedColumns(hidden_);
  outer_ = (f_ + 1) * (hyper_ + 1);
  width_ = c.heads * c.embed;
  padded_width_ = kernels::PaddedColumns(width_);
  centres_ = Floats(torch::linspace(0.0, c.rbf_max, c.rbf_count, torch::kFloat32));

  const torch::Tensor head1_w = param("head1.weight").to(torch::kFloat64);  // [H, embed + 3]
  const torch::Tensor w_obs = head1_w.narrow(1, 0, c.embed);                // [H, embed]
  const torch::Tensor merge = torch::softmax(param("merge_weight").to(torch::kFloat64), 0);
  // fold[h * embed + e, o] = softmax(merge)[h, e] * W_obs[o, e]: the merger then head1's half.
  const torch::Tensor fold =
      (merge.unsqueeze(-1) * w_obs.t().unsqueeze(0)).reshape({width_, hidden_});

  classes_.clear();
  std::vector<torch::Tensor> blocks;
  const auto ranges = ClassRanges(c.entity_classes, c.num_classes());
  for (size_t k = 0; k < ranges.size(); ++k) {
    if (ranges[k].first < 0) continue;
    const std::string name = "hyper_" + std::to_string(k);
    ClassBlock block;
    block.begin = static_cast<int>(ranges[k].first);
    block.end = static_cast<int>(ranges[k].second);
    block.w_in_t = Floats(param(name + ".in.weight").t());
    block.b_in = Floats(param(name + ".in.bias"));
    classes_.push_back(std::move(block));
    // The output layer as one [(F+1)(H+1), width] matrix, row (i, q) = i * (H+1) + q, the layout
    // of the outer products (ClassHypernetImpl::SumEmbedding).
    const torch::Tensor w = param(name + ".out.weight").to(torch::kFloat64);
    const torch::Tensor b = param(name + ".out.bias").to(torch::kFloat64);
    const torch::Tensor full =
        torch::cat({w.view({f_ + 1, width_, hyper_}), b.view({f_ + 1, width_, 1})}, 2)
            .permute({0, 2, 1})
            .reshape({outer_, width_});
    blocks.push_back(c.authors_compat ? full : full.mm(fold));
  }
  const torch::Tensor stacked = torch::cat(blocks, 0);
  if (c.authors_compat) {
    packed_ = PaddedMatrix(stacked, stacked.size(0), padded_width_);
    merge_ = Floats(merge.reshape({-1}));
    w_obs_t_ = PaddedMatrix(w_obs.t(), w_obs.size(1), padded_hidden_);
  } else {
    packed_ = PaddedMatrix(stacked, stacked.size(0), padded_hidden_);
  }
  b1_.assign(padded_hidden_, 0.0f);
  const std::vector<float> b1 = Floats(param("head1.bias"));
  std::copy(b1.begin(), b1.end(), b1_.begin());
  w_norm_ = Floats(head1_w.select(1, c.embed));
  w_sin_ = Floats(head1_w.select(1, c.embed + 1));
  w_cos_ = Floats(head1_w.select(1, c.embed + 2));
  w2_ = Floats(param("head2.weight").reshape({-1}));
  b2_ = param("head2.bias").item<float>();
}

std::vector<std::vector<int>> FusedRdhNet::References(const Inputs& in) {
  const int b = in.b, e = in.e;
  const int k = std::min(config_.num_references, e);
  std::vector<std::vector<int>> refs(b);
  std::vector<int> order(e);
  switch (config_.references) {
    case ReferenceMode::kAll:
      for (auto& r : refs) {
        r.resize(e);
        std::iota(r.begin(), r.end(), 0);
      }
      return refs;
    case ReferenceMode::kNearest:
      for (int row = 0; row < b; ++row) {
        std::vector<float> d(e);
        for (int j = 0; j < e; ++j) {
          const float* p = in.pos + (static_cast<long>(row) * e + j) * 2;
          d[j] = in.mask && in.mask[row * e + j] <= 0 ? INFINITY
                                                      : std::sqrt(p[0] * p[0] + p[1] * p[1]);
        }
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return d[x] < d[y]; });
        refs[row].assign(order.begin(), order.begin() + k);
      }
      return refs;
    case ReferenceMode::kRandom: {
      // The very draw RdhNetImpl::References makes with torch::rand({b, e}, generator), taken
      // straight from the generator: LibTorch's CPU uniform kernel is this distribution applied
      // element by element in order under the generator's lock (ATen/native/cpu/
      // DistributionTemplates.h), and going through the operator costs more than the rest of a
      // reference draw. FusedRdhNetTest compares the two paths' generators after every call.
      std::vector<float> v(e);
      auto* gen = at::check_generator<at::CPUGeneratorImpl>(net_.generator());
      std::lock_guard<std::mutex> lock(gen->mutex_);
      at::uniform_real_distribution<float> uniform(0.0f, 1.0f);
      for (int row = 0; row < b; ++row) {
        for (int j = 0; j < e; ++j) {
          v[j] = static_cast<float>(uniform(gen));
          if (in.mask && in.mask[row * e + j] <= 0) v[j] = -1.0f;
        }
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return v[x] > v[y]; });
        refs[row].assign(order.begin(), order.begin() + k);
      }
      return refs;
    }
  }
  throw std::logic_error("unknown reference mode");
}

FusedRdhNet::Inputs FusedRdhNet::Read(const ObsBatch& obs) const {
  const int64_t e = static_cast<int64_t>(config_.entity_classes.size());
  Require(obs.entity_pos.dim() == 3 && obs.entity_pos.size(1) == e && obs.entity_pos.size(2) == 2,
          "ObsBatch.entity_pos must be [B, E, 2] with one row per entity of the network's classes",
          obs.entity_pos.sizes());
  Require(obs.entity_vel.sizes() == obs.entity_pos.sizes(),
          "ObsBatch.entity_vel must have the shape of entity_pos", obs.entity_vel.sizes());
  Inputs in;
  in.b = static_cast<int>(obs.entity_pos.size(0));
  in.e = static_cast<int>(e);
  in.pos_t = obs.entity_pos.contiguous();
  in.vel_t = obs.entity_vel.contiguous();
  in.pos = FloatData(in.pos_t, "ObsBatch.entity_pos");
  in.vel = FloatData(in.vel_t, "ObsBatch.entity_vel");
  if (obs.entity_mask.defined()) {
    in.mask_t = obs.entity_mask.contiguous();
    in.mask = FloatData(in.mask_t, "ObsBatch.entity_mask");
  }
  if (config_.static_velocity != StaticVelocity::kZero) {
    Require(obs.own_vel.defined() && obs.own_vel.dim() == 2 && obs.own_vel.size(0) == in.b &&
                obs.own_vel.size(1) == 2,
            "ObsBatch.own_vel must be [B, 2] for static_velocity relative or direction",
            obs.own_vel.defined() ? obs.own_vel.sizes() : torch::IntArrayRef{});
    in.own_t = obs.own_vel.contiguous();
    in.own = FloatData(in.own_t, "ObsBatch.own_vel");
  }
  return in;
}

void FusedRdhNet::EncodeRow(const Inputs& in, int b, const std::vector<int>& refs, Row& row,
                            Scratch& scratch) const {
  const RdhNetConfig& c = config_;
  const int e = in.e, r_count = c.rbf_count;
  const float eps = static_cast<float>(c.eps), gamma = static_cast<float>(c.rbf_gamma);
  const float* pos = in.pos + static_cast<long>(b) * e * 2;
  const float* obs_vel = in.vel + static_cast<long>(b) * e * 2;
  const float* mask = in.mask ? in.mask + static_cast<long>(b) * e : nullptr;

  // Per entity: its velocity (for static classes: relative to the agent, or only its direction,
  // as RdhNetImpl::EntityVelocity), the directions of its position and velocity, and the RBFs of
  // its distance.
  std::vector<float>& vel = scratch.vel;
  vel.assign(obs_vel, obs_vel + 2 * e);
  if (in.own) {
    float ox = in.own[2 * b], oy = in.own[2 * b + 1];
    if (c.static_velocity == StaticVelocity::kDirection) {
      const float n = std::sqrt(ox * ox + oy * oy) + eps;
      ox /= n;
      oy /= n;
    }
    if (c.static_velocity_scale != 1.0) {
      const auto scale = static_cast<float>(c.static_velocity_scale);
      ox *= scale;
      oy *= scale;
    }
    for (int k : c.static_classes) {
      for (int j = 0; j < e; ++j) {
        if (c.entity_classes[j] != k) continue;
        vel[2 * j] -= ox;
        vel[2 * j + 1] -= oy;
      }
    }
  }
  for (auto* v : {&scratch.cos_t, &scratch.sin_t, &scratch.cos_a, &scratch.sin_a}) v->resize(e);
  scratch.rbf.resize(static_cast<size_t>(e) * r_count);
  float *cos_t = scratch.cos_t.data(), *sin_t = scratch.sin_t.data();
  float *cos_a = scratch.cos_a.data(), *sin_a = scratch.sin_a.data(), *rbf = scratch.rbf.data();
  for (int j = 0; j < e; ++j) {
    const float px = pos[2 * j], py = pos[2 * j + 1], vx = vel[2 * j], vy = vel[2 * j + 1];
    const float d = std::sqrt(px * px + py * py), vn = std::sqrt(vx * vx + vy * vy);
    cos_t[j] = px / (d + eps);
    sin_t[j] = py / (d + eps);
    cos_a[j] = vx / (vn + eps);
    sin_a[j] = vy / (vn + eps);
    for (int r = 0; r < r_count; ++r) {
      const float x = d - centres_[r];
      rbf[j * r_count + r] = std::exp(-gamma * (x * x));
    }
  }

  const int k = static_cast<int>(refs.size());
  const int n = static_cast<int>(classes_.size()) * outer_;
  scratch.outer.assign(static_cast<size_t>(k) * n, 0.0f);
  scratch.f.resize(f_);
  float* f = scratch.f.data();
  scratch.h.resize(hyper_);
  row.k = k;
  row.ref_cos.resize(k);
  row.ref_sin.resize(k);
  row.weight.resize(k);
  float valid = 0;
  for (int kk = 0; kk < k; ++kk) {
    const int ref = refs[kk];
    const float ck = cos_t[ref], sk = sin_t[ref];
    row.ref_cos[kk] = ck;
    row.ref_sin[kk] = sk;
    row.weight[kk] = mask ? mask[ref] : 1.0f;
    valid += row.weight[kk];
    for (size_t cl = 0; cl < classes_.size(); ++cl) {
      const ClassBlock& block = classes_[cl];
      float* outer = scratch.outer.data() + static_cast<long>(kk) * n + cl * outer_;
      for (int j = block.begin; j < block.end; ++j) {
        // The pair features f(k, j) (RdhNetImpl::PairFeatures).
        for (int r = 0; r < r_count; ++r) f[r] = rbf[j * r_count + r];
        float* tail = f + r_count;
        tail[RdhNetConfig::kSinBearing] = sin_t[j] * ck - cos_t[j] * sk;
        tail[RdhNetConfig::kCosBearing] = cos_t[j] * ck + sin_t[j] * sk;
        tail[RdhNetConfig::kSinVelocity] = sin_a[j] * ck - cos_a[j] * sk;
        tail[RdhNetConfig::kCosVelocity] = cos_a[j] * ck + sin_a[j] * sk;
        const float rx = vel[2 * j] - vel[2 * ref], ry = vel[2 * j + 1] - vel[2 * ref + 1];
        tail[RdhNetConfig::kRelVelX] = c.authors_compat ? rx : rx * ck + ry * sk;
        tail[RdhNetConfig::kRelVelY] = c.authors_compat ? ry : ry * ck - rx * sk;
        kernels::AddPairEmbedding(f, f_, block.w_in_t.data(), block.b_in.data(), hyper_,
                                  kLeakySlope, mask ? mask[j] : 1.0f, scratch.h.data(), outer);
      }
    }
  }
  for (float& w : row.weight) w = mask ? w / std::max(valid, 1.0f) : 1.0f / static_cast<float>(k);

  row.hidden.resize(static_cast<size_t>(k) * padded_hidden_);
  for (int kk = 0; kk < k; ++kk) {
    std::copy(b1_.begin(), b1_.end(), row.hidden.begin() + static_cast<long>(kk) * padded_hidden_);
  }
  if (!c.authors_compat) {
    kernels::AccumulateProduct(scratch.outer.data(), k, n, packed_.data(), padded_hidden_,
                               row.hidden.data());
    return;
  }
  // Compat: the embedding, the merger, the ReLU the authors apply to it, then head1's half.
  scratch.embed.assign(static_cast<size_t>(k) * padded_width_, 0.0f);
  kernels::AccumulateProduct(scratch.outer.data(), k, n, packed_.data(), padded_width_,
                             scratch.embed.data());
  scratch.merged.assign(static_cast<size_t>(k) * c.embed, 0.0f);
  for (int kk = 0; kk < k; ++kk) {
    const float* e_row = scratch.embed.data() + static_cast<long>(kk) * padded_width_;
    float* m = scratch.merged.data() + static_cast<long>(kk) * c.embed;
    for (int h = 0; h < c.heads; ++h) {
      for (int q = 0; q < c.embed; ++q) m[q] += merge_[h * c.embed + q] * e_row[h * c.embed + q];
    }
    for (int q = 0; q < c.embed; ++q) m[q] = std::max(m[q], 0.0f);
  }
  kernels::AccumulateProduct(scratch.merged.data(), k, c.embed, w_obs_t_.data(), padded_hidden_,
                             row.hidden.data());
}

void FusedRdhNet::Score(const Row& row, const float* actions, int samples, float* q,
                        Scratch& scratch) const {
  const float eps = static_cast<float>(config_.eps);
  const bool compat = config_.authors_compat;
  for (auto* v : {&scratch.norm, &scratch.ux, &scratch.uy, &scratch.sn, &scratch.cs}) {
    v->resize(samples);
  }
  float *norm = scratch.norm.data(), *ux = scratch.ux.data(), *uy = scratch.uy.data();
  float *sn = scratch.sn.data(), *cs = scratch.cs.data();
  for (int s = 0; s < samples; ++s) {
    const float x = actions[2 * s], y = actions[2 * s + 1];
    norm[s] = std::sqrt(x * x + y * y);
    ux[s] = x / (norm[s] + eps);
    uy[s] = y / (norm[s] + eps);
    q[s] = 0;
  }
  for (int kk = 0; kk < row.k; ++kk) {
    const float ck = row.ref_cos[kk], sk = row.ref_sin[kk];
    for (int s = 0; s < samples; ++s) {
      sn[s] = uy[s] * ck - ux[s] * sk;  // sin(beta - theta_k)
      cs[s] = ux[s] * ck + uy[s] * sk;  // cos(beta - theta_k)
      if (compat) {
        sn[s] = std::max(sn[s], 0.0f);
        cs[s] = std::max(cs[s], 0.0f);
      }
    }
    kernels::AddHeadScores(row.hidden.data() + static_cast<long>(kk) * padded_hidden_,
                           w_norm_.data(), w_sin_.data(), w_cos_.data(), w2_.data(), b2_, hidden_,
                           norm, sn, cs, samples, row.weight[kk], q);
  }
}

torch::Tensor FusedRdhNet::Q(const ObsBatch& obs, const torch::Tensor& actions) {
  torch::NoGradGuard no_grad;
  Require(actions.dim() == 3 && actions.size(0) == obs.entity_pos.size(0) && actions.size(2) == 2,
          "FusedRdhNet::Q actions must be [B, S, 2]", actions.sizes());
  const Inputs in = Read(obs);
  const std::vector<std::vector<int>> refs = References(in);
  const torch::Tensor a = actions.contiguous();
  const int samples = static_cast<int>(a.size(1));
  torch::Tensor q = torch::empty({a.size(0), a.size(1)}, torch::kFloat32);
  Row row;
  Scratch scratch;
  for (int b = 0; b < in.b; ++b) {
    EncodeRow(in, b, refs[b], row, scratch);
    Score(row, FloatData(a, "actions") + b * samples * 2, samples,
          q.data_ptr<float>() + b * samples, scratch);
  }
  return q;
}

CemResult FusedRdhNet::Greedy(const ObsBatch& obs, Cem& cem, const torch::Tensor& frame) {
  return FusedGreedy(*this, obs, cem, frame);
}

std::unique_ptr<FusedRdhNet::Call> FusedRdhNet::Begin(const ObsBatch& obs, Cem& cem,
                                                      const torch::Tensor& frame) {
  torch::NoGradGuard no_grad;
  const CemConfig& cc = cem.config();
  Require(cc.action_dim == 2, "FusedRdhNet::Greedy needs CemConfig.action_dim 2", cc.action_dim);
  auto call = std::make_unique<Call>();
  call->in = Read(obs);
  call->cem = cc;
  call->refs = References(call->in);            // the network's generator (kRandom)
  for (int it = 0; it < cc.iterations; ++it) {  // Cem::Maximize's draw per iteration
    call->z.push_back(torch::randn({call->in.b, cc.samples, 2}, cem.generator(),
                                   torch::TensorOptions().dtype(torch::kFloat32)));
  }
  if (frame.defined()) {
    call->frame = frame.contiguous();
    FloatData(call->frame, "frame");
  }
  return call;
}

void FusedRdhNet::Finish(const Call& call, int64_t begin, int64_t end, float* out_actions,
                         float* out_q) const {
  const float* fr = call.frame.defined() ? call.frame.data_ptr<float>() : nullptr;
  Row row;
  Scratch scratch;
  CemRowScratch cem_scratch;
  for (int64_t b = begin; b < end; ++b) {
    EncodeRow(call.in, static_cast<int>(b), call.refs[b], row, scratch);
    CemRow(
        call.cem, call.z, b, fr ? fr + 2 * b : nullptr, cem_scratch,
        [&](const float* act, float* q) { Score(row, act, call.cem.samples, q, scratch); },
        out_actions ? out_actions + 2 * b : nullptr, out_q ? out_q + b : nullptr);
  }
}

}  // namespace rdh::policy
