#include "learner/replay_buffer.h"

#include <ATen/CPUGeneratorImpl.h>
#include <torch/torch.h>

#include <stdexcept>
#include <string>

namespace rdh::learner {
namespace {

template <typename Fn>
void ForEachField(EpisodeBatch& b, Fn fn) {
  for (torch::Tensor* t : b.Fields()) fn(*t);
}

constexpr const auto& kFieldNames = EpisodeBatch::kFieldNames;

void Check(bool ok, const std::string& what, int64_t got) {
  if (!ok) throw std::invalid_argument(what + ", got " + std::to_string(got));
}

}  // namespace

void EpisodeSpec::Validate() const {
  Check(num_agents >= 1, "EpisodeSpec.num_agents must be >= 1", num_agents);
  Check(episode_limit >= 1, "EpisodeSpec.episode_limit must be >= 1", episode_limit);
  Check(state_dim >= 1, "EpisodeSpec.state_dim must be >= 1", state_dim);
  Check(num_entities >= 1, "EpisodeSpec.num_entities must be >= 1", num_entities);
  Check(flat_dim >= 1, "EpisodeSpec.flat_dim must be >= 1", flat_dim);
  Check(action_dim >= 1, "EpisodeSpec.action_dim must be >= 1", action_dim);
}

EpisodeBatch EpisodeBatch::Zeros(const EpisodeSpec& s, int64_t b) {
  const auto f = torch::TensorOptions().dtype(torch::kFloat32);
  const int64_t t1 = s.episode_limit + 1, t = s.episode_limit, n = s.num_agents;
  EpisodeBatch e;
  e.state = torch::zeros({b, t1, s.state_dim}, f);
  e.entity_pos = torch::zeros({b, t1, n, s.num_entities, 2}, f);
  e.entity_vel = torch::zeros({b, t1, n, s.num_entities, 2}, f);
  e.own_vel = torch::zeros({b, t1, n, 2}, f);
  e.own_pos = torch::zeros({b, t1, n, 2}, f);
  e.flat = torch::zeros({b, t1, n, s.flat_dim}, f);
  e.actions = torch::zeros({b, t, n, s.action_dim}, f);
  e.reward = torch::zeros({b, t}, f);
  e.terminal = torch::zeros({b, t}, f);
  e.filled = torch::zeros({b, t}, f);
  e.version = torch::zeros({b, t}, torch::TensorOptions().dtype(torch::kInt64));
  return e;
}

policy::ObsBatch EpisodeBatch::Observations(int64_t t0, int64_t len) const {
  const int64_t b = state.size(0), n = own_vel.size(2), e = entity_pos.size(3);
  const int64_t rows = b * len * n;
  auto slots = [&](const torch::Tensor& x) { return x.narrow(1, t0, len); };
  policy::ObsBatch o;
  o.entity_pos = slots(entity_pos).reshape({rows, e, 2});
  o.entity_vel = slots(entity_vel).reshape({rows, e, 2});
  o.own_vel = slots(own_vel).reshape({rows, 2});
  o.own_pos = slots(own_pos).reshape({rows, 2});
  o.flat = slots(flat).reshape({rows, flat.size(3)});
  o.agent_id = torch::arange(n, torch::TensorOptions().dtype(torch::kInt64)).repeat({b * len});
  return o;
}

ReplayBuffer::ReplayBuffer(const EpisodeSpec& spec, int capacity, uint64_t seed)
    : spec_(spec), capacity_(capacity), generator_(at::detail::createCPUGenerator(seed)) {
  spec_.Validate();
  Check(capacity >= 1, "ReplayBuffer.capacity must be >= 1", capacity);
  data_ = EpisodeBatch::Zeros(spec_, capacity);
}

void ReplayBuffer::Add(const EpisodeBatch& episode) {
  EpisodeBatch src = episode;
  std::vector<torch::Tensor> from;
  ForEachField(src, [&](torch::Tensor& t) { from.push_back(t); });
  size_t i = 0;
  ForEachField(data_, [&](torch::Tensor& dst) {
    const torch::Tensor& s = from[i++];
    if (!s.defined() || s.size(0) < 1 || s.sizes().slice(1) != dst.sizes().slice(1)) {
      throw std::invalid_argument(std::string("ReplayBuffer::Add episode.") + kFieldNames[i - 1] +
                                  " must be [1, " + c10::str(dst.sizes().slice(1)) + "], got " +
                                  (s.defined() ? c10::str(s.sizes()) : std::string("undefined")));
    }
    dst[next_].copy_(s[0]);
  });
  next_ = (next_ + 1) % capacity_;
  size_ = std::min(size_ + 1, capacity_);
  ++added_;
}

EpisodeBatch ReplayBuffer::Sample(int batch) {
  if (batch < 1 || batch > size_) {
    throw std::invalid_argument("ReplayBuffer::Sample batch must be in [1, " +
                                std::to_string(size_) + "] (episodes stored), got " +
                                std::to_string(batch));
  }
  const torch::Tensor idx =
      torch::randperm(size_, generator_, torch::TensorOptions().dtype(torch::kInt64))
          .narrow(0, 0, batch);
  EpisodeBatch out = data_;
  ForEachField(out, [&](torch::Tensor& t) { t = t.index_select(0, idx); });
  return out;
}

EpisodeBatch ReplayBuffer::Slot(int slot) const {
  EpisodeBatch out = data_;
  ForEachField(out, [&](torch::Tensor& t) { t = t.narrow(0, slot, 1); });
  return out;
}

void ReplayBuffer::Save(torch::serialize::OutputArchive& archive) const {
  EpisodeBatch stored = data_;
  size_t i = 0;
  ForEachField(stored, [&](torch::Tensor& t) {
    archive.write(std::string("replay.") + kFieldNames[i++], t.narrow(0, 0, size_).clone());
  });
  archive.write("replay.counters", torch::tensor({int64_t{size_}, int64_t{next_}, added_}));
  archive.write("replay.rng", generator_.get_state());
}

void ReplayBuffer::Load(torch::serialize::InputArchive& archive) {
  torch::Tensor counters, rng;
  archive.read("replay.counters", counters);
  archive.read("replay.rng", rng);
  const int size = static_cast<int>(counters[0].item<int64_t>());
  if (size > capacity_) {
    throw std::invalid_argument("checkpoint replay holds " + std::to_string(size) +
                                " episodes, more than the buffer's capacity " +
                                std::to_string(capacity_));
  }
  size_t i = 0;
  ForEachField(data_, [&](torch::Tensor& dst) {
    torch::Tensor src;
    archive.read(std::string("replay.") + kFieldNames[i++], src);
    if (src.sizes().slice(1) != dst.sizes().slice(1) || src.size(0) != size) {
      throw std::invalid_argument(std::string("checkpoint replay.") + kFieldNames[i - 1] +
                                  " has shape " + c10::str(src.sizes()) +
                                  ", which does not fit this task");
    }
    dst.narrow(0, 0, size).copy_(src);
  });
  size_ = size;
  next_ = static_cast<int>(counters[1].item<int64_t>());
  added_ = counters[2].item<int64_t>();
  generator_.set_state(rng);
}

}  // namespace rdh::learner
