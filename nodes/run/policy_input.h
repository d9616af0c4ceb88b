#pragma once
// The boundary between the simulator and the policy networks: which class each observed entity
// belongs to, and the conversion of agents' observations into ObsBatch rows.
#include <vector>

#include "policy/obs_batch.h"
#include "sim/env.h"

namespace rdh::nodes {

// What every agent of one task sees (the same for all agents: entities come in canonical order).
struct PolicyLayout {
  int num_agents = 0;
  int num_entities = 0;             // other entities an agent observes (E)
  int flat_dim = 0;                 // the authors' flat layout (D)
  std::vector<int> entity_classes;  // [E] class of each entity: the kinds present, in the order
                                    // ally, prey, landmark, obstacle (cn3: {0,0,1,1,1})
  std::vector<int> class_dims;      // per class, HPN feature width: 4 moving, 2 static
  std::vector<sim::EntityKind> class_kinds;  // per class, the entity kind
};
PolicyLayout MakePolicyLayout(const sim::Env& env);

// Preallocated float tensors for up to `capacity` rows; Set() writes one agent's observation.
class ObsBatchBuilder {
 public:
  ObsBatchBuilder(const PolicyLayout& layout, int64_t capacity);
  void Set(int64_t row, const sim::Env& env, int agent);
  void Set(int64_t row, const sim::Observation& obs, std::span<const float> flat, int agent);
  // The first `rows` rows: views of the builder's storage, overwritten by the next Set().
  policy::ObsBatch Batch(int64_t rows) const;
  int64_t capacity() const { return capacity_; }

 private:
  PolicyLayout layout_;
  int64_t capacity_;
  policy::ObsBatch full_;
  std::vector<float> flat_scratch_;
  sim::Observation obs_scratch_;
};

}  // namespace rdh::nodes
