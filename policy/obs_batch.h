#pragma once
// What the policy networks consume: a batch of agents' observations as tensors. The leading
// dimension B is any flattening of [episodes x time x agents]; padding is carried by masks.
#include <torch/types.h>

#include <string>
#include <vector>

namespace rdh::policy {

struct ObsBatch {
  torch::Tensor entity_pos;   // [B, E, 2] float: each other entity's position relative to the agent
  torch::Tensor entity_vel;   // [B, E, 2] float: each other entity's velocity
  torch::Tensor entity_mask;  // [B, E] float in {0, 1}, 1 = present; undefined = all present
  torch::Tensor own_vel;      // [B, 2] float: the agent's own velocity
  torch::Tensor own_pos;      // [B, 2] float: the agent's absolute position (baselines only)
  torch::Tensor flat;         // [B, D] float: the authors' flat layout (MLP baselines)
  torch::Tensor agent_id;     // [B] int64: the agent's index (one-hot input of the MLP baselines)

  int64_t size() const;                               // B, from whichever field is defined
  ObsBatch Index(const torch::Tensor& rows) const;    // the rows `rows` [R] int64
  ObsBatch Rows(int64_t begin, int64_t count) const;  // rows [begin, begin + count), views
  ObsBatch RepeatEach(int64_t times) const;           // every row `times` times in a row
  ObsBatch To(torch::Dtype dtype) const;              // float fields converted (tests in double)
};

// [B, 2] unit vector from the agent to its nearest (unmasked) entity: a frame that turns with the
// world, for rotation-equivariant CEM sampling (Cem::Maximize's `frame`).
torch::Tensor NearestEntityFrame(const ObsBatch& obs, double eps = 1e-6);

// The action-independent part of a utility for a batch: computed once per agent and step, then
// reused for every candidate action (CEM) and every target evaluation.
struct Encoding {
  torch::Tensor hidden;      // [B, K, H] (RDHNet: one row per reference entity) or [B, 1, H]
  torch::Tensor ref_cos;     // [B, K] direction of each reference entity (RDHNet only)
  torch::Tensor ref_sin;     // [B, K]
  torch::Tensor ref_weight;  // [B, K] weight of each reference in the mean (rows sum to 1)
};

}  // namespace rdh::policy
