#pragma once
// The building blocks RDHNet and HPN share: a per-class hypernetwork embedding x.W(x) + b(x),
// summed over a class's entities, and the softmax merger of the embedding heads.
#include <torch/nn/module.h>
#include <torch/nn/modules/linear.h>

#include <utility>
#include <vector>

namespace rdh::policy {

// One class's hypernetwork: [W(x); b(x)] = out(leaky_relu(in(x))) viewed as [d + 1, width].
class ClassHypernetImpl : public torch::nn::Module {
 public:
  ClassHypernetImpl(int64_t in_dim, int64_t hidden, int64_t width);

  // x [N, Ec, d] (mask [N, Ec] in {0,1} or undefined) -> sum_j (x_j W(x_j) + b(x_j)) [N, width].
  // The embedding is bilinear in [x, 1] and h = leaky_relu(in(x)), so the sum over j is out's
  // weights applied once to sum_j [x_j, 1] (x) [h_j, 1]: one pass over out's weights per row
  // instead of one per entity, and no [d, width] matrix per entity. Without gradients the
  // rearranged weights are cached until the parameters change.
  torch::Tensor SumEmbedding(const torch::Tensor& x, const torch::Tensor& mask);

  // sum_j [x_j, 1] (x) [h_j, 1] flattened [N, (d+1)*(H+1)]: SumEmbedding is this times
  // FullWeight().
  torch::Tensor OuterSum(const torch::Tensor& x, const torch::Tensor& mask);
  // out's weight and bias as one [(d+1)*(H+1), width] matrix, row (i, q) = i * (H+1) + q; part of
  // the autograd graph when gradients are on, cached otherwise.
  torch::Tensor FullWeight();

  // The same sum computed the direct way (each entity's W(x_j) built explicitly): the reference
  // the fast form is tested against, and the authors' cost in benchmarks.
  torch::Tensor SumEmbeddingDirect(const torch::Tensor& x, const torch::Tensor& mask);

 private:
  static constexpr int64_t kMaxMatVecRows = 8;
  const torch::Tensor& FullWeightTransposed();  // [width, (d+1)*(H+1)], inference only
  void RefreshCache();
  int64_t in_dim_, hidden_, width_;
  torch::nn::Linear in_{nullptr}, out_{nullptr};
  torch::Tensor cached_, cached_t_;
  int64_t cached_weight_version_ = -1, cached_bias_version_ = -1;
  const void* cached_ptr_ = nullptr;
};
TORCH_MODULE(ClassHypernet);

// [begin, end) of each class's entities in `classes` (grouped ascending); (-1, -1) for a class
// with no entity.
std::vector<std::pair<int64_t, int64_t>> ClassRanges(const std::vector<int>& classes,
                                                     int num_classes);

// heads_sum [.., heads * embed], weight [heads, embed] -> sum_h softmax(weight)[h] * head_h [..,
// embed]
torch::Tensor MergeHeads(const torch::Tensor& heads_sum, const torch::Tensor& weight);

}  // namespace rdh::policy
