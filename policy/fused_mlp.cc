#include "policy/fused_mlp.h"

#include <torch/torch.h>

#include <algorithm>
#include <string>

#include "policy/check.h"
#include "policy/fused_kernels.h"

namespace rdh::policy {

struct FusedMlp::Scratch {
  std::vector<float> x, y, a, b, q;  // the candidates' actions; layers [width, cols]; Q [cols]
};

bool FusedMlp::Supports(UtilityNet& net, const CemConfig& cem) {
  auto* mlp = dynamic_cast<MlpUtilityImpl*>(&net);
  if (cem.action_dim != 2 || mlp == nullptr || mlp->config().action_dim != 2) return false;
  return FloatCpuParameters(net.parameters());
}

FusedMlp::FusedMlp(MlpUtilityImpl& net) : net_(net), config_(net.config()) { Pack(); }

void FusedMlp::Pack() {
  torch::NoGradGuard no_grad;
  const auto named = net_.named_parameters(/*recurse=*/true);
  auto param = [&](const std::string& name) {
    const torch::Tensor* t = named.find(name);
    if (t == nullptr) throw std::logic_error("FusedMlp: the MLP utility has no parameter " + name);
    return t->detach();
  };
  packed_from_.Record(net_.parameters());
  obs_in_ = config_.obs_dim + config_.num_agents;
  const torch::Tensor w = param("first.weight");  // [h0, obs_in_ + 2]
  first_ = static_cast<int>(w.size(0));
  w_obs_ = Floats(w.narrow(1, 0, obs_in_));
  w_act0_ = Floats(w.select(1, obs_in_));
  w_act1_ = Floats(w.select(1, obs_in_ + 1));
  b0_ = Floats(param("first.bias"));
  hidden_.clear();
  const int layers = static_cast<int>(config_.hidden.size());  // rest: hidden[1:], then 1
  int in = first_;
  for (int i = 0; i + 1 < layers; ++i) {
    const std::string name = "rest.layers." + std::to_string(i);
    const torch::Tensor wi = param(name + ".weight");  // [out, in]
    Layer l;
    l.in = in;
    l.out = static_cast<int>(wi.size(0));
    l.w = Floats(wi);
    l.b = Floats(param(name + ".bias"));
    in = l.out;
    hidden_.push_back(std::move(l));
  }
  const std::string last = "rest.layers." + std::to_string(layers - 1);
  w_out_ = Floats(param(last + ".weight").reshape({-1}));
  b_out_ = param(last + ".bias").item<float>();
}

void FusedMlp::EncodeRow(const float* flat, int64_t id, float* hidden) const {
  const int d = config_.obs_dim;
  for (int j = 0; j < first_; ++j) {
    const float* w = w_obs_.data() + static_cast<long>(j) * obs_in_;
    float h = b0_[j];
    for (int i = 0; i < d; ++i) h += w[i] * flat[i];
    if (config_.num_agents > 0) h += w[d + id];
    hidden[j] = h;
  }
}

void FusedMlp::Score(const float* hidden, const float* actions, int samples, float* q,
                     Scratch& scratch) const {
  const int cols = kernels::PaddedColumns(samples);  // the padding scores action (0, 0)
  scratch.x.assign(cols, 0.0f);
  scratch.y.assign(cols, 0.0f);
  for (int s = 0; s < samples; ++s) {
    scratch.x[s] = actions[2 * s];
    scratch.y[s] = actions[2 * s + 1];
  }
  scratch.a.resize(static_cast<size_t>(first_) * cols);
  kernels::ActionLayerRelu(hidden, w_act0_.data(), w_act1_.data(), first_, scratch.x.data(),
                           scratch.y.data(), cols, scratch.a.data());
  for (const Layer& l : hidden_) {
    scratch.b.resize(static_cast<size_t>(l.out) * cols);
    kernels::DenseLayerRelu(l.w.data(), l.b.data(), l.out, l.in, scratch.a.data(), cols,
                            scratch.b.data());
    std::swap(scratch.a, scratch.b);
  }
  scratch.q.resize(cols);
  kernels::OutputUnit(w_out_.data(), b_out_, static_cast<int>(w_out_.size()), scratch.a.data(),
                      cols, scratch.q.data());
  std::copy_n(scratch.q.begin(), samples, q);
}

torch::Tensor FusedMlp::Q(const ObsBatch& obs, const torch::Tensor& actions) const {
  const torch::Tensor flat = obs.flat.to(torch::kFloat32).contiguous();
  const torch::Tensor ids =
      config_.num_agents > 0 ? obs.agent_id.to(torch::kInt64).contiguous() : torch::Tensor();
  const torch::Tensor a = actions.to(torch::kFloat32).contiguous();
  Require(a.dim() == 3 && a.size(0) == flat.size(0) && a.size(2) == 2,
          "FusedMlp::Q needs actions [B, S, 2]", a.sizes());
  const int samples = static_cast<int>(a.size(1));
  torch::Tensor q = torch::empty({a.size(0), a.size(1)}, torch::kFloat32);
  std::vector<float> hidden(first_);
  Scratch scratch;
  for (int64_t b = 0; b < flat.size(0); ++b) {
    EncodeRow(flat.data_ptr<float>() + b * config_.obs_dim,
              ids.defined() ? ids.data_ptr<int64_t>()[b] : 0, hidden.data());
    Score(hidden.data(), a.data_ptr<float>() + b * samples * 2, samples,
          q.data_ptr<float>() + b * samples, scratch);
  }
  return q;
}

CemResult FusedMlp::Greedy(const ObsBatch& obs, Cem& cem, const torch::Tensor& frame) {
  return FusedGreedy(*this, obs, cem, frame);
}

std::unique_ptr<FusedMlp::Call> FusedMlp::Begin(const ObsBatch& obs, Cem& cem,
                                                const torch::Tensor& frame) {
  torch::NoGradGuard no_grad;
  Require(cem.config().action_dim == 2, "FusedMlp::Greedy needs CemConfig.action_dim 2",
          cem.config().action_dim);
  Require(obs.flat.defined() && obs.flat.dim() == 2 && obs.flat.size(1) == config_.obs_dim,
          "ObsBatch.flat must be [B, obs_dim]",
          obs.flat.defined() ? obs.flat.sizes() : c10::IntArrayRef{});
  auto call = std::make_unique<Call>();
  const int64_t rows = obs.flat.size(0);
  call->flat = obs.flat.to(torch::kFloat32).contiguous();
  if (config_.num_agents > 0) {
    Require(obs.agent_id.defined() && obs.agent_id.numel() == rows,
            "ObsBatch.agent_id must be [B] for an MLP utility with agent ids",
            obs.agent_id.defined() ? obs.agent_id.numel() : 0);
    call->ids = obs.agent_id.to(torch::kInt64).contiguous();
    const int64_t* id = call->ids.data_ptr<int64_t>();
    for (int64_t b = 0; b < rows; ++b) {
      Require(id[b] >= 0 && id[b] < config_.num_agents, "ObsBatch.agent_id out of range", id[b]);
    }
  }
  call->cem = cem.config();
  call->z = cem.Draw(rows, torch::kFloat32);  // Cem::Maximize's draw per iteration
  if (frame.defined()) call->frame = frame.to(torch::kFloat32).contiguous();
  return call;
}

void FusedMlp::Finish(const Call& call, int64_t begin, int64_t end, float* out_actions,
                      float* out_q) const {
  const float* fr = call.frame.defined() ? call.frame.data_ptr<float>() : nullptr;
  const float* flat = call.flat.data_ptr<float>();
  const int64_t* ids = call.ids.defined() ? call.ids.data_ptr<int64_t>() : nullptr;
  std::vector<float> hidden(first_);
  Scratch scratch;
  CemRowScratch cem_scratch;
  for (int64_t b = begin; b < end; ++b) {
    EncodeRow(flat + b * config_.obs_dim, ids ? ids[b] : 0, hidden.data());
    CemRow(
        call.cem, call.z, b, fr ? fr + 2 * b : nullptr, cem_scratch,
        [&](const float* act, float* q) {
          Score(hidden.data(), act, call.cem.samples, q, scratch);
        },
        out_actions ? out_actions + 2 * b : nullptr, out_q ? out_q + b : nullptr);
  }
}

}  // namespace rdh::policy
