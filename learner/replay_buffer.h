#pragma once
// Episode replay: a ring of whole episodes stored as preallocated tensors, sampled uniformly
// without replacement. Step t of an episode holds the observations before its action; index T
// holds the observations after the last action (for the bootstrap).
#include <ATen/core/Generator.h>
#include <torch/types.h>

#include <array>

#include "policy/obs_batch.h"

namespace torch::serialize {
class InputArchive;
class OutputArchive;
}  // namespace torch::serialize

namespace rdh::learner {

struct EpisodeSpec {
  int num_agents = 0;     // n >= 1
  int episode_limit = 0;  // T >= 1 steps
  int state_dim = 0;      // S >= 1 (the mixer's input)
  int num_entities = 0;   // E >= 1 entities each agent observes
  int flat_dim = 0;       // D >= 1 flat observation width
  int action_dim = 2;
  void Validate() const;  // throws std::invalid_argument
};

// B episodes. Shapes with T1 = T + 1 observation slots.
struct EpisodeBatch {
  torch::Tensor state;       // [B, T1, S]
  torch::Tensor entity_pos;  // [B, T1, n, E, 2]
  torch::Tensor entity_vel;  // [B, T1, n, E, 2]
  torch::Tensor own_vel;     // [B, T1, n, 2]
  torch::Tensor own_pos;     // [B, T1, n, 2]
  torch::Tensor flat;        // [B, T1, n, D]
  torch::Tensor actions;     // [B, T, n, A] the actions applied (after exploration and clamping)
  torch::Tensor reward;      // [B, T] team reward
  torch::Tensor terminal;    // [B, T] 1 if the state after step t is terminal
  torch::Tensor filled;      // [B, T] 1 for a real step, 0 for padding
  torch::Tensor version;     // [B, T] int64 policy version that chose the actions

  int64_t size() const { return state.size(0); }
  // Every field, in the order of kFieldNames (checkpoint keys, the learner's episode journal).
  static constexpr int kFields = 11;
  static constexpr const char* kFieldNames[kFields] = {
      "state",   "entity_pos", "entity_vel", "own_vel", "own_pos", "flat",
      "actions", "reward",     "terminal",   "filled",  "version"};
  std::array<torch::Tensor*, kFields> Fields() {
    return {&state,   &entity_pos, &entity_vel, &own_vel, &own_pos, &flat,
            &actions, &reward,     &terminal,   &filled,  &version};
  }
  // The observations of time slots [t0, t0 + len) of every agent as rows ordered (b, t, agent).
  policy::ObsBatch Observations(int64_t t0, int64_t len) const;
  // An all-zero batch of `b` episodes.
  static EpisodeBatch Zeros(const EpisodeSpec& spec, int64_t b);
};

class ReplayBuffer {
 public:
  ReplayBuffer(const EpisodeSpec& spec, int capacity, uint64_t seed);

  // Copies episode 0 of `episode` into the next slot (overwriting the oldest when full).
  void Add(const EpisodeBatch& episode);
  // `batch` distinct episodes drawn uniformly from those stored; throws if fewer are stored.
  EpisodeBatch Sample(int batch);

  int size() const { return size_; }
  int capacity() const { return capacity_; }
  int64_t episodes_added() const { return added_; }
  const EpisodeSpec& spec() const { return spec_; }
  // The stored episode in ring slot `slot` (tests).
  EpisodeBatch Slot(int slot) const;

  void Save(torch::serialize::OutputArchive& archive) const;
  void Load(torch::serialize::InputArchive& archive);

 private:
  EpisodeSpec spec_;
  int capacity_;
  int size_ = 0;
  int next_ = 0;
  int64_t added_ = 0;
  EpisodeBatch data_;
  at::Generator generator_;
};

}  // namespace rdh::learner
