#pragma once
// The split interface every agent utility Q_i(o_i, a_i) implements: Encode() does everything that
// does not depend on the action, once; Evaluate() scores S candidate actions on an encoding.
#include <ATen/core/Generator.h>
#include <torch/nn/module.h>

#include <string>

#include "policy/obs_batch.h"

namespace rdh::policy {

class UtilityNet : public torch::nn::Module {
 public:
  // [B] observations -> their encoding.
  virtual Encoding Encode(const ObsBatch& obs) = 0;
  // encoding of B observations, actions [B, S, 2] -> Q [B, S].
  virtual torch::Tensor Evaluate(const Encoding& enc, const torch::Tensor& actions) = 0;
  // A canonical text of the architecture: weights load only into the same architecture.
  virtual std::string Architecture() const = 0;
  // The generator of the network's own random draws (RDHNet's random references), if any: part
  // of a checkpoint.
  virtual at::Generator* random_generator() { return nullptr; }

  // obs [B], actions [B, 2] -> Q [B]: Encode + Evaluate of one candidate each.
  torch::Tensor Forward(const ObsBatch& obs, const torch::Tensor& actions) {
    return Evaluate(Encode(obs), actions.unsqueeze(1)).squeeze(1);
  }
};

}  // namespace rdh::policy
