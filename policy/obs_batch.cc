#include "policy/obs_batch.h"

#include <torch/torch.h>

#include <functional>
#include <stdexcept>

namespace rdh::policy {
namespace {

ObsBatch Map(const ObsBatch& b, const std::function<torch::Tensor(const torch::Tensor&)>& fn) {
  auto apply = [&fn](const torch::Tensor& t) { return t.defined() ? fn(t) : t; };
  return {apply(b.entity_pos), apply(b.entity_vel), apply(b.entity_mask), apply(b.own_vel),
          apply(b.own_pos),    apply(b.flat),       apply(b.agent_id)};
}

}  // namespace

int64_t ObsBatch::size() const {
  for (const torch::Tensor* t : {&entity_pos, &flat, &own_vel, &own_pos, &agent_id}) {
    if (t->defined()) return t->size(0);
  }
  throw std::invalid_argument("ObsBatch has no defined field");
}

ObsBatch ObsBatch::Index(const torch::Tensor& rows) const {
  return Map(*this, [&rows](const torch::Tensor& t) { return t.index_select(0, rows); });
}

ObsBatch ObsBatch::Rows(int64_t begin, int64_t count) const {
  return Map(*this, [=](const torch::Tensor& t) { return t.narrow(0, begin, count); });
}

ObsBatch ObsBatch::RepeatEach(int64_t times) const {
  return Map(*this, [times](const torch::Tensor& t) { return t.repeat_interleave(times, 0); });
}

ObsBatch ObsBatch::To(torch::Dtype dtype) const {
  return Map(*this,
             [dtype](const torch::Tensor& t) { return t.is_floating_point() ? t.to(dtype) : t; });
}

torch::Tensor NearestEntityFrame(const ObsBatch& obs, double eps) {
  torch::Tensor d = obs.entity_pos.norm(2, -1);  // [B, E]
  if (obs.entity_mask.defined()) d = d.masked_fill(obs.entity_mask <= 0, INFINITY);
  const torch::Tensor nearest = d.argmin(1, true);  // [B, 1]
  const torch::Tensor p =
      obs.entity_pos.gather(1, nearest.unsqueeze(-1).expand({-1, 1, 2})).squeeze(1);
  return p / (p.norm(2, -1, true) + eps);
}

}  // namespace rdh::policy
