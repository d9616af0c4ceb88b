#pragma once
// What the fused greedy paths (policy/fused_rdhnet.h, policy/fused_mlp.h) share: Cem::Maximize for
// one observation row on float arrays, packing helpers, and the record of which weights a pack
// was made from.
#include <torch/types.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "policy/cem.h"
#include "policy/fused_kernels.h"

namespace rdh::policy {

// The parameters a pack was made from, with their version counters and storage: the pack is
// current while none of them was written in place or replaced.
class PackedFrom {
 public:
  void Record(const std::vector<torch::Tensor>& params);
  bool Current() const;

 private:
  std::vector<torch::Tensor> params_;
  std::vector<int64_t> versions_;
  std::vector<const void*> storage_;
};

// `t` as a contiguous float vector, and the [rows, cols] matrix `t` zero padded to
// [padded_rows, padded_cols], row-major: how the fused paths pack weights.
std::vector<float> Floats(const torch::Tensor& t);
std::vector<float> PaddedMatrix(const torch::Tensor& t, int64_t padded_rows, int64_t padded_cols);

// Whether every one of `params` is float32 on the CPU: what the fused paths can read.
bool FloatCpuParameters(const std::vector<torch::Tensor>& params);

// Greedy of a fused path (FusedRdhNet, FusedMlp) through its Begin and Finish, every row here.
template <class Fused>
CemResult FusedGreedy(Fused& fused, const ObsBatch& obs, Cem& cem, const torch::Tensor& frame) {
  const auto call = fused.Begin(obs, cem, frame);
  const int64_t rows = call->rows();
  CemResult result{torch::empty({rows, 2}, torch::kFloat32), torch::empty({rows}, torch::kFloat32)};
  fused.Finish(*call, 0, rows, result.actions.data_ptr<float>(), result.q.data_ptr<float>());
  return result;
}

// Working arrays of CemRow, reused from row to row.
struct CemRowScratch {
  std::vector<float> pre, act, len, tanh_len, q;
  std::vector<int> order;
};

// Cem::Maximize for row b of a batch, 2-D actions: z[it] are the [B, S, 2] standard-normal draws
// of iteration it (contiguous float), frame the row's [cos, sin] or null; score(actions [S, 2],
// q [S]) scores S candidates. Writes the best candidate of the last iteration and its Q (either
// pointer may be null).
template <class Score>
void CemRow(const CemConfig& cc, const std::vector<torch::Tensor>& z, int64_t b, const float* frame,
            CemRowScratch& s, Score&& score, float* action, float* q_out) {
  const int n = cc.samples, elites = cc.elites;
  s.pre.resize(2 * n);
  s.act.resize(2 * n);
  s.len.resize(n);
  s.tanh_len.resize(n);
  s.q.resize(n);
  s.order.resize(n);
  float mean[2] = {0.0f, 0.0f};
  float sd[2] = {static_cast<float>(cc.init_std), static_cast<float>(cc.init_std)};
  for (int it = 0; it < cc.iterations; ++it) {
    const float* zb = z[it].data_ptr<float>() + b * n * 2;
    for (int k = 0; k < n; ++k) {
      s.pre[2 * k] = mean[0] + sd[0] * zb[2 * k];
      s.pre[2 * k + 1] = mean[1] + sd[1] * zb[2 * k + 1];
    }
    // The squash: tanh of every component (box) or of every candidate's length (disk).
    if (cc.squash == CemSquash::kBox) {
      std::copy(s.pre.begin(), s.pre.end(), s.act.begin());
      kernels::TanhInPlace(s.act.data(), 2 * n);
    } else {
      for (int k = 0; k < n; ++k) {
        s.len[k] = std::sqrt(s.pre[2 * k] * s.pre[2 * k] + s.pre[2 * k + 1] * s.pre[2 * k + 1]);
      }
      std::copy(s.len.begin(), s.len.end(), s.tanh_len.begin());
      kernels::TanhInPlace(s.tanh_len.data(), n);
      for (int k = 0; k < n; ++k) {
        const float scale = s.tanh_len[k] / std::max(s.len[k], 1e-12f);
        s.act[2 * k] = s.pre[2 * k] * scale;
        s.act[2 * k + 1] = s.pre[2 * k + 1] * scale;
      }
    }
    if (frame) {
      const float c = frame[0], sn = frame[1];
      for (int k = 0; k < n; ++k) {
        const float x = s.act[2 * k], y = s.act[2 * k + 1];
        s.act[2 * k] = c * x - sn * y;
        s.act[2 * k + 1] = sn * x + c * y;
      }
    }
    score(s.act.data(), s.q.data());
    if (it + 1 == cc.iterations) {
      const int best = static_cast<int>(std::max_element(s.q.begin(), s.q.end()) - s.q.begin());
      if (action) {
        action[0] = s.act[2 * best];
        action[1] = s.act[2 * best + 1];
      }
      if (q_out) *q_out = s.q[best];
      return;
    }
    // Refit the mean and unbiased std of the elites' pre-squash values.
    std::iota(s.order.begin(), s.order.end(), 0);
    std::partial_sort(s.order.begin(), s.order.begin() + elites, s.order.end(),
                      [&](int x, int y) { return s.q[x] > s.q[y]; });
    for (int d = 0; d < 2; ++d) {
      float sum = 0;
      for (int i = 0; i < elites; ++i) sum += s.pre[2 * s.order[i] + d];
      const float m = sum / static_cast<float>(elites);
      float ss = 0;
      for (int i = 0; i < elites; ++i) {
        const float dev = s.pre[2 * s.order[i] + d] - m;
        ss += dev * dev;
      }
      mean[d] = m;
      sd[d] = std::sqrt(ss / static_cast<float>(elites - 1));
    }
  }
}

}  // namespace rdh::policy
