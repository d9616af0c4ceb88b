#include "policy/fast_cem.h"

namespace rdh::policy {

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
