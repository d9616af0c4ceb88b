#pragma once
// Mixers: Qtot(s, q_1..q_n). QMIX is monotone in every q_i (its weights are absolute values of
// hypernetwork outputs); VDN is the sum.
#include <torch/nn/module.h>
#include <torch/nn/modules/container/sequential.h>
#include <torch/nn/modules/linear.h>

#include <memory>
#include <string>

namespace rdh::learner {

class MixerImpl : public torch::nn::Module {
 public:
  // q [N, n], state [N, S] -> Qtot [N]
  virtual torch::Tensor Mix(const torch::Tensor& q, const torch::Tensor& state) = 0;
  virtual std::string Architecture() const = 0;
};

struct QmixConfig {
  int num_agents = 0;     // n >= 1
  int state_dim = 0;      // S >= 1
  int embed = 64;         // mixing width
  int hyper_hidden = 64;  // hidden width of the two-layer hypernetworks
  int hypernet_layers =
      2;  // 2: QMIX of COMIX (paper section 4.3); 1: the single-layer variant of FACMAC
  void Validate() const;
};

class QmixImpl : public MixerImpl {
 public:
  explicit QmixImpl(QmixConfig config);
  torch::Tensor Mix(const torch::Tensor& q, const torch::Tensor& state) override;
  std::string Architecture() const override;

 private:
  QmixConfig config_;
  torch::nn::Sequential hyper_w1_{nullptr}, hyper_w2_{nullptr}, value_{nullptr};
  torch::nn::Linear hyper_b1_{nullptr};
};

class VdnImpl : public MixerImpl {
 public:
  torch::Tensor Mix(const torch::Tensor& q, const torch::Tensor& state) override;
  std::string Architecture() const override { return "vdn/1"; }
};

enum class MixerKind { kQmix, kQmix1, kVdn };
std::shared_ptr<MixerImpl> MakeMixer(MixerKind kind, int num_agents, int state_dim, int embed = 64);

}  // namespace rdh::learner
