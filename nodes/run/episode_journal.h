#pragma once
// The DDS learner's append-only record of what it accepted since its last checkpoint
// (journal.bin in the run folder): every training episode it took into the replay buffer and
// every evaluation it logged, in order. A learner that dies between checkpoints loses none of
// them: the resumed one loads the checkpoint and replays the journal through the same learn loop
// (TrainingLoop), so its buffer, counters, row sums and, the loop being deterministic, its
// weights are those of the learner that died. Each checkpoint empties the journal.
//
// Layout: a 48-byte header (magic, format, the episode shape, the loop's episode count at the
// checkpoint the journal follows), then records: u32 kind, u32 payload bytes, the payload, and a
// CRC-32 of all three. Each record goes to the file in one write(2), so a process killed at any
// instant leaves whole records and at most one cut short, which reading discards and counts.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "learner/replay_buffer.h"

namespace rdh::nodes {

struct JournalRecord {
  enum class Kind : uint32_t { kEpisode = 1, kRow = 2 };
  Kind kind = Kind::kEpisode;
  int64_t index = 0;  // the loop's accepted-episode count before this record
  // kEpisode: the episode, its id on the simulator, its training return.
  learner::EpisodeBatch episode;
  int64_t source_id = -1;
  double train_return = 0;
  // kRow: the evaluation logged.
  int64_t env_steps = 0, episodes = 0;
  double test_mean = 0, test_std = 0;
};

struct JournalContents {
  int64_t base_index = 0;  // the loop's episode count when the journal was last emptied
  std::vector<JournalRecord> records;
  int64_t discarded_bytes = 0;  // a record cut short (or damaged) at the end, and what followed
};

class EpisodeJournal {
 public:
  // Opens `path` for appending, creating it (empty, from `base_index`) when missing.
  EpisodeJournal(std::filesystem::path path, const learner::EpisodeSpec& spec, int64_t base_index);
  ~EpisodeJournal();
  EpisodeJournal(const EpisodeJournal&) = delete;
  EpisodeJournal& operator=(const EpisodeJournal&) = delete;

  // The whole records of the journal at `path` (none when it is missing or holds only a header
  // cut short). RunFolderError naming the file when it is another kind of file or was written for
  // another episode shape. With `repair`, a damaged tail is cut off the file.
  static JournalContents Read(const std::filesystem::path& path, const learner::EpisodeSpec& spec,
                              bool repair);

  void AppendEpisode(int64_t index, const learner::EpisodeBatch& episode, int64_t source_id,
                     double train_return);
  void AppendRow(int64_t index, int64_t env_steps, int64_t episodes, double test_mean,
                 double test_std);
  // Empties the journal: what it held is in the checkpoint just written.
  void Reset(int64_t base_index);

  const std::filesystem::path& path() const { return path_; }
  int64_t bytes() const { return bytes_; }

 private:
  void WriteHeader(int64_t base_index);
  void Write(const std::string& bytes);

  std::filesystem::path path_;
  learner::EpisodeSpec spec_;
  int fd_ = -1;
  int64_t bytes_ = 0;
};

}  // namespace rdh::nodes
