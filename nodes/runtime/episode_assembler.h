#pragma once
// Reassembles the simulator's transitions into whole episodes for the learner: one Transition
// sample per step of an episode (state, observations, actions, reward) plus its last observation
// (step T, `last`). Malformed samples are rejected and counted, never stored; an episode that can
// no longer complete (a restart lost part of it) is dropped and counted, never stored half.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "learner/replay_buffer.h"
#include "nodes/dds/msgs.h"

namespace rdh::nodes {

class EpisodeAssembler {
 public:
  explicit EpisodeAssembler(learner::EpisodeSpec spec);

  struct Complete {
    uint32_t episode;
    learner::EpisodeBatch data;  // one episode
  };
  // Stores `m` in its episode; the episode if `m` completed it. A malformed sample is rejected:
  // nullopt, counted, and its reason in last_error(). A slot that arrives again overwrites the
  // first and does not count twice towards completing its episode (counted in replaced(): the
  // steps a lost simulator sent of the episode it left unfinished, which its successor plays
  // again). A slot of an episode no newer
  // than the last completed is a copy (the simulator sends a restarted learner what it had not
  // acknowledged): ignored and counted in duplicates().
  std::optional<Complete> Add(const msg::Transition& m);
  // The last episode completed before this assembler (a resumed learner's last accepted).
  void SetLastComplete(int64_t episode) { last_complete_ = episode; }

  // Drops every episode begun and older than `newest` by more than two, which can no longer
  // complete; returns "episode E: K of T+1 slots arrived" per drop (for the log).
  std::vector<std::string> DropStale(uint32_t newest);

  // Why `m` would be rejected, or empty.
  std::string Check(const msg::Transition& m) const;

  uint64_t slots() const { return slots_; }  // step samples stored (not the last observations)
  uint64_t rejected() const { return rejected_; }
  uint64_t dropped() const { return dropped_; }
  uint64_t duplicates() const { return duplicates_; }
  uint64_t replaced() const { return replaced_; }
  const std::string& last_error() const { return last_error_; }
  size_t pending() const { return partial_.size(); }

 private:
  struct Partial {
    learner::EpisodeBatch data;
    std::vector<bool> got;
    int have = 0;
  };
  learner::EpisodeSpec spec_;
  std::map<uint32_t, Partial> partial_;
  int64_t last_complete_ = -1;
  uint64_t slots_ = 0, rejected_ = 0, dropped_ = 0, duplicates_ = 0, replaced_ = 0;
  std::string last_error_;
};

}  // namespace rdh::nodes
