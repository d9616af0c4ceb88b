#include "nodes/run/policy_input.h"

#include <torch/types.h>

#include <stdexcept>
#include <string>

namespace rdh::nodes {

PolicyLayout MakePolicyLayout(const sim::Env& env) {
  PolicyLayout l;
  l.num_agents = env.num_agents();
  l.num_entities = env.num_entities() - 1;
  l.flat_dim = env.flat_obs_dim();
  const sim::Observation obs = env.Observe(0);
  int class_of_kind[sim::kNumEntityKinds];
  std::fill(std::begin(class_of_kind), std::end(class_of_kind), -1);
  for (const auto& e : obs.others) {
    const int k = static_cast<int>(e.kind);
    if (class_of_kind[k] < 0) {
      class_of_kind[k] = static_cast<int>(l.class_kinds.size());
      l.class_kinds.push_back(e.kind);
      const bool moving = e.kind == sim::EntityKind::kAgent || e.kind == sim::EntityKind::kPrey;
      l.class_dims.push_back(moving ? 4 : 2);
    }
    l.entity_classes.push_back(class_of_kind[k]);
  }
  return l;
}

ObsBatchBuilder::ObsBatchBuilder(const PolicyLayout& layout, int64_t capacity)
    : layout_(layout), capacity_(capacity), flat_scratch_(layout.flat_dim) {
  if (capacity < 1)
    throw std::invalid_argument("ObsBatchBuilder.capacity must be >= 1, got " +
                                std::to_string(capacity));
  const auto f = torch::TensorOptions().dtype(torch::kFloat32);
  const int64_t e = layout.num_entities;
  full_.entity_pos = torch::zeros({capacity, e, 2}, f);
  full_.entity_vel = torch::zeros({capacity, e, 2}, f);
  full_.own_vel = torch::zeros({capacity, 2}, f);
  full_.own_pos = torch::zeros({capacity, 2}, f);
  full_.flat = torch::zeros({capacity, layout.flat_dim}, f);
  full_.agent_id = torch::zeros({capacity}, torch::TensorOptions().dtype(torch::kInt64));
}

void ObsBatchBuilder::Set(int64_t row, const sim::Env& env, int agent) {
  env.Observe(agent, &obs_scratch_);
  env.FlatObservation(agent, flat_scratch_);
  Set(row, obs_scratch_, flat_scratch_, agent);
}

void ObsBatchBuilder::Set(int64_t row, const sim::Observation& obs, std::span<const float> flat,
                          int agent) {
  if (row < 0 || row >= capacity_) {
    throw std::out_of_range("ObsBatchBuilder row " + std::to_string(row) + " outside [0, " +
                            std::to_string(capacity_) + ")");
  }
  if (static_cast<int>(obs.others.size()) != layout_.num_entities ||
      static_cast<int>(flat.size()) != layout_.flat_dim) {
    throw std::invalid_argument("ObsBatchBuilder observation does not match the layout (" +
                                std::to_string(obs.others.size()) + " entities, " +
                                std::to_string(flat.size()) + " flat values)");
  }
  const int64_t e = layout_.num_entities;
  float* pos = full_.entity_pos.data_ptr<float>() + row * e * 2;
  float* vel = full_.entity_vel.data_ptr<float>() + row * e * 2;
  for (int64_t j = 0; j < e; ++j) {
    pos[2 * j] = static_cast<float>(obs.others[j].pos.x());
    pos[2 * j + 1] = static_cast<float>(obs.others[j].pos.y());
    vel[2 * j] = static_cast<float>(obs.others[j].vel.x());
    vel[2 * j + 1] = static_cast<float>(obs.others[j].vel.y());
  }
  float* own_vel = full_.own_vel.data_ptr<float>() + row * 2;
  float* own_pos = full_.own_pos.data_ptr<float>() + row * 2;
  own_vel[0] = static_cast<float>(obs.own_vel.x());
  own_vel[1] = static_cast<float>(obs.own_vel.y());
  own_pos[0] = static_cast<float>(obs.own_pos.x());
  own_pos[1] = static_cast<float>(obs.own_pos.y());
  std::copy(flat.begin(), flat.end(), full_.flat.data_ptr<float>() + row * layout_.flat_dim);
  full_.agent_id.data_ptr<int64_t>()[row] = agent;
}

policy::ObsBatch ObsBatchBuilder::Batch(int64_t rows) const {
  if (rows < 0 || rows > capacity_) {
    throw std::out_of_range("ObsBatchBuilder.Batch(" + std::to_string(rows) + "): outside [0, " +
                            std::to_string(capacity_) + "]");
  }
  // All rows: the tensors themselves (an agent process asks for its one row every step, and six
  // narrow() calls through LibTorch's dispatcher cost more than the rest of building it).
  if (rows == capacity_) return full_;
  auto first = [rows](const torch::Tensor& t) { return t.narrow(0, 0, rows); };
  policy::ObsBatch b;
  b.entity_pos = first(full_.entity_pos);
  b.entity_vel = first(full_.entity_vel);
  b.own_vel = first(full_.own_vel);
  b.own_pos = first(full_.own_pos);
  b.flat = first(full_.flat);
  b.agent_id = first(full_.agent_id);
  return b;
}

}  // namespace rdh::nodes
