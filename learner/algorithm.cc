#include "learner/algorithm.h"

#include <torch/torch.h>

#include <sstream>
#include <stdexcept>

namespace rdh::learner {

void CopyWeights(const torch::nn::Module& from, torch::nn::Module& to) {
  torch::NoGradGuard no_grad;
  const auto src = from.named_parameters(true);
  for (auto& p : to.named_parameters(true)) p.value().copy_(src[p.key()]);
  const auto src_b = from.named_buffers(true);
  for (auto& b : to.named_buffers(true)) b.value().copy_(src_b[b.key()]);
}

void SoftUpdate(const torch::nn::Module& from, torch::nn::Module& to, double tau) {
  torch::NoGradGuard no_grad;
  const auto src = from.named_parameters(true);
  for (auto& p : to.named_parameters(true)) p.value().mul_(1.0 - tau).add_(src[p.key()], tau);
}

void WriteModule(torch::serialize::OutputArchive& a, const std::string& prefix,
                 const torch::nn::Module& m) {
  for (const auto& p : m.named_parameters(true)) a.write(prefix + p.key(), p.value());
  for (const auto& b : m.named_buffers(true)) a.write(prefix + b.key(), b.value(), true);
}

void ReadModule(torch::serialize::InputArchive& a, const std::string& prefix,
                torch::nn::Module& m) {
  torch::NoGradGuard no_grad;
  for (auto& p : m.named_parameters(true)) {
    torch::Tensor t;
    a.read(prefix + p.key(), t);
    if (t.sizes() != p.value().sizes()) {
      throw std::invalid_argument("checkpoint " + prefix + p.key() + " has shape " +
                                  c10::str(t.sizes()) + ", the network " +
                                  c10::str(p.value().sizes()));
    }
    p.value().copy_(t);
  }
}

torch::Tensor ReadTensor(torch::serialize::InputArchive& a, const std::string& key) {
  torch::Tensor t;
  a.read(key, t);
  return t;
}

torch::Tensor MaskedMean(const torch::Tensor& x, const torch::Tensor& mask) {
  const torch::Tensor m = mask.expand_as(x);
  return (x * m).sum() / m.sum().clamp_min(1.0);
}

}  // namespace rdh::learner
