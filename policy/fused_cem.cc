#include "policy/fused_cem.h"

#include <algorithm>

namespace rdh::policy {

std::vector<float> Floats(const torch::Tensor& t) {
  const torch::Tensor c = t.detach().to(torch::kFloat32).contiguous();
  return std::vector<float>(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
}

bool FloatCpuParameters(const std::vector<torch::Tensor>& params) {
  return std::all_of(params.begin(), params.end(), [](const torch::Tensor& p) {
    return p.scalar_type() == torch::kFloat32 && p.device().is_cpu();
  });
}

std::vector<float> PaddedMatrix(const torch::Tensor& t, int64_t padded_rows, int64_t padded_cols) {
  const torch::Tensor c = t.detach().to(torch::kFloat32).contiguous();
  const int64_t rows = c.size(0), cols = c.size(1);
  std::vector<float> out(static_cast<size_t>(padded_rows * padded_cols), 0.0f);
  const float* src = c.data_ptr<float>();
  for (int64_t r = 0; r < std::min(rows, padded_rows); ++r) {
    std::copy_n(src + r * cols, std::min(cols, padded_cols), out.data() + r * padded_cols);
  }
  return out;
}

void PackedFrom::Record(const std::vector<torch::Tensor>& params) {
  params_ = params;
  versions_.clear();
  storage_.clear();
  for (const torch::Tensor& p : params_) {
    versions_.push_back(p._version());
    storage_.push_back(p.data_ptr());
  }
}

bool PackedFrom::Current() const {
  for (size_t i = 0; i < params_.size(); ++i) {
    if (params_[i]._version() != versions_[i] || params_[i].data_ptr() != storage_[i] ||
        params_[i].scalar_type() != torch::kFloat32) {
      return false;
    }
  }
  return !params_.empty();
}

}  // namespace rdh::policy
