#include "policy/hypernet.h"

#include <torch/torch.h>

namespace rdh::policy {
namespace F = torch::nn::functional;

ClassHypernetImpl::ClassHypernetImpl(int64_t in_dim, int64_t hidden, int64_t width)
    : in_dim_(in_dim), hidden_(hidden), width_(width) {
  in_ = register_module("in", torch::nn::Linear(in_dim, hidden));
  out_ = register_module("out", torch::nn::Linear(hidden, (in_dim + 1) * width));
}

torch::Tensor ClassHypernetImpl::FullWeight() {
  // out's weight [(d+1)*W, H] and bias [(d+1)*W] as one [(d+1)*(H+1), W] matrix, row (i, q).
  if (torch::GradMode::is_enabled()) {  // part of the graph: rebuilt every call
    return torch::cat({out_->weight.view({in_dim_ + 1, width_, hidden_}),
                       out_->bias.view({in_dim_ + 1, width_, 1})},
                      2)
        .permute({0, 2, 1})
        .reshape({(in_dim_ + 1) * (hidden_ + 1), width_});
  }
  RefreshCache();
  return cached_;
}

const torch::Tensor& ClassHypernetImpl::FullWeightTransposed() {
  RefreshCache();
  return cached_t_;
}

void ClassHypernetImpl::RefreshCache() {
  const int64_t wv = out_->weight._version(), bv = out_->bias._version();
  if (cached_.defined() && wv == cached_weight_version_ && bv == cached_bias_version_ &&
      cached_ptr_ == out_->weight.data_ptr()) {
    return;
  }
  cached_ = torch::cat({out_->weight.view({in_dim_ + 1, width_, hidden_}),
                        out_->bias.view({in_dim_ + 1, width_, 1})},
                       2)
                .permute({0, 2, 1})
                .reshape({(in_dim_ + 1) * (hidden_ + 1), width_})
                .contiguous();
  cached_t_ = cached_.t().contiguous();
  cached_weight_version_ = wv;
  cached_bias_version_ = bv;
  cached_ptr_ = out_->weight.data_ptr();
}

torch::Tensor ClassHypernetImpl::OuterSum(const torch::Tensor& x, const torch::Tensor& mask) {
  const int64_t n = x.size(0);
  const torch::Tensor h = F::leaky_relu(in_->forward(x));                        // [N, Ec, H]
  torch::Tensor x1 = torch::cat({x, torch::ones_like(x.narrow(-1, 0, 1))}, -1);  // [N, Ec, d+1]
  if (mask.defined()) x1 = x1 * mask.unsqueeze(-1);
  const torch::Tensor h1 =
      torch::cat({h, torch::ones_like(h.narrow(-1, 0, 1))}, -1);  // [N, Ec, H+1]
  return torch::bmm(x1.transpose(1, 2), h1).view({n, -1});        // [N, (d+1)(H+1)]
}

torch::Tensor ClassHypernetImpl::SumEmbedding(const torch::Tensor& x, const torch::Tensor& mask) {
  const int64_t n = x.size(0);
  const torch::Tensor outer = OuterSum(x, mask);
  if (torch::GradMode::is_enabled() || n > kMaxMatVecRows) return torch::mm(outer, FullWeight());
  // Acting: a few rows. OpenBLAS's sgemm repacks the whole weight per call (~4x slower than a
  // matrix-vector product for one row), so multiply each row against the cached transpose.
  const torch::Tensor& wt = FullWeightTransposed();  // [W, (d+1)(H+1)]
  if (n == 1) return torch::mv(wt, outer[0]).unsqueeze(0);
  std::vector<torch::Tensor> rows;
  rows.reserve(n);
  for (int64_t r = 0; r < n; ++r) rows.push_back(torch::mv(wt, outer[r]));
  return torch::stack(rows);
}

torch::Tensor ClassHypernetImpl::SumEmbeddingDirect(const torch::Tensor& x,
                                                    const torch::Tensor& mask) {
  const int64_t d = in_dim_, width = width_;
  const torch::Tensor params = out_->forward(F::leaky_relu(in_->forward(x)));  // [N, Ec, (d+1)*W]
  const torch::Tensor w = params.narrow(-1, 0, d * width).unflatten(-1, {d, width});
  const torch::Tensor b = params.narrow(-1, d * width, width);
  torch::Tensor e = torch::matmul(x.unsqueeze(-2), w).squeeze(-2) + b;  // [N, Ec, W]
  if (mask.defined()) e = e * mask.unsqueeze(-1);
  return e.sum(1);
}

std::vector<std::pair<int64_t, int64_t>> ClassRanges(const std::vector<int>& classes,
                                                     int num_classes) {
  std::vector<std::pair<int64_t, int64_t>> ranges(num_classes, {-1, -1});
  for (size_t i = 0; i < classes.size(); ++i) {
    auto& [begin, end] = ranges.at(classes[i]);
    if (begin < 0) begin = static_cast<int64_t>(i);
    end = static_cast<int64_t>(i) + 1;
  }
  return ranges;
}

torch::Tensor MergeHeads(const torch::Tensor& heads_sum, const torch::Tensor& weight) {
  auto sizes = heads_sum.sizes().vec();
  sizes.back() = weight.size(0);
  sizes.push_back(weight.size(1));
  return (heads_sum.view(sizes) * torch::softmax(weight, 0)).sum(-2);
}

}  // namespace rdh::policy
