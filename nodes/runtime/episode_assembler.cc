#include "nodes/runtime/episode_assembler.h"

#include <torch/torch.h>

#include <cmath>
#include <cstring>

namespace rdh::nodes {
namespace {

bool AllFinite(const dds_sequence_float& s) {
  for (uint32_t i = 0; i < s._length; ++i) {
    if (!std::isfinite(s._buffer[i])) return false;
  }
  return true;
}

void CopyInto(const torch::Tensor& dst, const dds_sequence_float& src) {
  std::memcpy(dst.data_ptr<float>(), src._buffer, src._length * sizeof(float));
}

}  // namespace

EpisodeAssembler::EpisodeAssembler(learner::EpisodeSpec spec) : spec_(spec) { spec_.Validate(); }

std::string EpisodeAssembler::Check(const msg::Transition& m) const {
  const uint32_t n = spec_.num_agents, e = spec_.num_entities;
  const auto limit = static_cast<uint32_t>(spec_.episode_limit);
  if (m.step > limit || m.last != (m.step == limit)) {
    return "step " + std::to_string(m.step) + (m.last ? " marked last" : "") +
           " outside the episode";
  }
  struct Field {
    const char* name;
    uint32_t length, want;
  };
  // The last three only for a step slot: the last observation carries no action.
  const Field fields[] = {{"state", m.state._length, static_cast<uint32_t>(spec_.state_dim)},
                          {"entity_pos", m.entity_pos._length, n * e * 2},
                          {"entity_vel", m.entity_vel._length, n * e * 2},
                          {"own_vel", m.own_vel._length, n * 2},
                          {"own_pos", m.own_pos._length, n * 2},
                          {"flat", m.flat._length, n * spec_.flat_dim},
                          {"actions", m.actions._length, n * spec_.action_dim},
                          {"versions", m.versions._length, n},
                          {"missed", m.missed._length, n}};
  for (size_t k = 0; k < (m.last ? 6u : 9u); ++k) {
    const Field& f = fields[k];
    if (f.length != f.want) {
      return std::string(f.name) + " has " + std::to_string(f.length) + " values, expected " +
             std::to_string(f.want);
    }
  }
  for (const dds_sequence_float* s :
       {&m.state, &m.entity_pos, &m.entity_vel, &m.own_vel, &m.own_pos, &m.flat, &m.actions}) {
    if (!AllFinite(*s)) return "a non-finite value";
  }
  if (!std::isfinite(m.reward)) return "a non-finite reward";
  return {};
}

std::optional<EpisodeAssembler::Complete> EpisodeAssembler::Add(const msg::Transition& m) {
  std::string why = Check(m);
  if (!why.empty()) {
    ++rejected_;
    last_error_ = std::move(why);
    return std::nullopt;
  }
  if (static_cast<int64_t>(m.episode) <= last_complete_) {
    ++duplicates_;
    return std::nullopt;
  }
  auto it = partial_.find(m.episode);
  if (it == partial_.end()) {
    Partial p{learner::EpisodeBatch::Zeros(spec_, 1), std::vector<bool>(spec_.episode_limit + 1),
              0};
    it = partial_.emplace(m.episode, std::move(p)).first;
  }
  Partial& p = it->second;
  const int t = static_cast<int>(m.step);
  learner::EpisodeBatch& d = p.data;
  CopyInto(d.state[0][t], m.state);
  CopyInto(d.entity_pos[0][t], m.entity_pos);
  CopyInto(d.entity_vel[0][t], m.entity_vel);
  CopyInto(d.own_vel[0][t], m.own_vel);
  CopyInto(d.own_pos[0][t], m.own_pos);
  CopyInto(d.flat[0][t], m.flat);
  if (!m.last) {
    CopyInto(d.actions[0][t], m.actions);
    d.reward[0][t] = m.reward;
    d.terminal[0][t] = m.terminal ? 1.0 : 0.0;
    d.filled[0][t] = 1.0;
    // The oldest weights among the agents that acted.
    uint64_t version = UINT64_MAX;
    for (uint32_t i = 0; i < m.versions._length; ++i) {
      if (!m.missed._buffer[i]) version = std::min(version, m.versions._buffer[i]);
    }
    d.version[0][t] = static_cast<int64_t>(version == UINT64_MAX ? 0 : version);
    ++slots_;
  }
  if (!p.got[t]) {
    p.got[t] = true;
    ++p.have;
  } else if (!m.last) {
    ++replaced_;
  }
  if (p.have < spec_.episode_limit + 1) return std::nullopt;
  Complete done{m.episode, std::move(p.data)};
  partial_.erase(it);
  last_complete_ = std::max<int64_t>(last_complete_, m.episode);
  return done;
}

std::vector<std::string> EpisodeAssembler::DropStale(uint32_t newest) {
  std::vector<std::string> drops;
  for (auto it = partial_.begin(); it != partial_.end();) {
    if (it->first + 2 < newest) {
      ++dropped_;
      drops.push_back("episode " + std::to_string(it->first) + ": " +
                      std::to_string(it->second.have) + " of " +
                      std::to_string(spec_.episode_limit + 1) + " slots arrived");
      it = partial_.erase(it);
    } else {
      ++it;
    }
  }
  return drops;
}

}  // namespace rdh::nodes
