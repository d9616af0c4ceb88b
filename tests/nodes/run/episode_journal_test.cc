// The learner's episode journal: whole records back in order, a record cut short at any byte
// discarded and counted (and cut off with repair), a file of another kind or task refused by
// name; and a TrainingLoop killed between checkpoints resumes, through the journal, to the state
// of one that was never killed: counters, row sums, buffer and weights alike.
#include "nodes/run/episode_journal.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "nodes/base/input_error.h"
#include "nodes/run/agent_factory.h"
#include "nodes/run/training_loop.h"
#include "policy/weights.h"
#include "tests/nodes/run/small_run.h"
#include "tests/test_files.h"

namespace rdh::nodes {
namespace {

RunConfig Config() { return SmallRun(/*checkpoint_interval=*/100); }

std::filesystem::path Fresh(const std::string& name) {
  return tests::ScratchDir("episode_journal_" + name, /*create=*/true);
}

// Episode `k` of a made-up stream: every field random under seed k, steps all filled.
learner::EpisodeBatch Episode(const learner::EpisodeSpec& spec, int k) {
  torch::manual_seed(1000 + k);
  learner::EpisodeBatch e = learner::EpisodeBatch::Zeros(spec, 1);
  for (torch::Tensor* t : e.Fields()) {
    if (t->scalar_type() == torch::kFloat32) t->uniform_(-1, 1);
  }
  e.filled.fill_(1);
  e.terminal.zero_();
  e.version.fill_(k);
  return e;
}

bool Same(const learner::EpisodeBatch& a, const learner::EpisodeBatch& b) {
  learner::EpisodeBatch x = a, y = b;
  const auto fx = x.Fields(), fy = y.Fields();
  for (int i = 0; i < learner::EpisodeBatch::kFields; ++i) {
    if (!torch::equal(*fx[i], *fy[i])) return false;
  }
  return true;
}

TEST(EpisodeJournalTest, RecordsComeBackInOrderAndACutShortTailIsDiscardedAtAnyByte) {
  const RunConfig config = Config();
  const sim::Env env(config.env);
  const learner::EpisodeSpec spec = EpisodeSpecOf(env);
  const auto path = Fresh("records") / "journal.bin";
  int64_t before_last = 0;
  {
    EpisodeJournal j(path, spec, 7);
    j.AppendEpisode(7, Episode(spec, 1), 40, -3.5);
    j.AppendRow(8, 200, 8, -12.25, 1.5);
    before_last = j.bytes();
    j.AppendEpisode(8, Episode(spec, 2), 42, -4.5);
  }
  JournalContents c = EpisodeJournal::Read(path, spec, false);
  EXPECT_EQ(c.base_index, 7);
  EXPECT_EQ(c.discarded_bytes, 0);
  ASSERT_EQ(c.records.size(), 3u);
  EXPECT_EQ(c.records[0].kind, JournalRecord::Kind::kEpisode);
  EXPECT_EQ(c.records[0].index, 7);
  EXPECT_EQ(c.records[0].source_id, 40);
  EXPECT_DOUBLE_EQ(c.records[0].train_return, -3.5);
  EXPECT_TRUE(Same(c.records[0].episode, Episode(spec, 1)));
  EXPECT_EQ(c.records[1].kind, JournalRecord::Kind::kRow);
  EXPECT_EQ(c.records[1].env_steps, 200);
  EXPECT_EQ(c.records[1].episodes, 8);
  EXPECT_DOUBLE_EQ(c.records[1].test_mean, -12.25);
  EXPECT_DOUBLE_EQ(c.records[1].test_std, 1.5);
  EXPECT_TRUE(Same(c.records[2].episode, Episode(spec, 2)));

  // A process killed mid-write leaves the last record cut short at some byte: every cut keeps
  // the two records before it. (Every 97th byte, and the last few, of the last record.)
  const auto full = std::filesystem::file_size(path);
  std::string bytes(full, '\0');
  std::ifstream(path, std::ios::binary).read(bytes.data(), static_cast<std::streamsize>(full));
  const auto cut = Fresh("cut") / "journal.bin";
  for (int64_t at = before_last; at < static_cast<int64_t>(full);
       at += (static_cast<int64_t>(full) - at > 8 ? 97 : 1)) {
    std::ofstream(cut, std::ios::binary).write(bytes.data(), at);
    const JournalContents k = EpisodeJournal::Read(cut, spec, false);
    ASSERT_EQ(k.records.size(), 2u) << "cut at byte " << at;
    ASSERT_EQ(k.discarded_bytes, at - before_last) << "cut at byte " << at;
  }
  // A flipped byte inside the last record fails its CRC: the same two records.
  bytes[bytes.size() - 100] ^= 0x40;
  std::ofstream(cut, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(full));
  JournalContents k = EpisodeJournal::Read(cut, spec, true);
  EXPECT_EQ(k.records.size(), 2u);
  EXPECT_EQ(std::filesystem::file_size(cut), static_cast<uintmax_t>(before_last));  // repaired
  // Appending after the repair continues from the last whole record.
  { EpisodeJournal(cut, spec, 0).AppendEpisode(8, Episode(spec, 3), 43, 0.0); }
  k = EpisodeJournal::Read(cut, spec, false);
  ASSERT_EQ(k.records.size(), 3u);
  EXPECT_EQ(k.records[2].source_id, 43);

  // Reset empties it.
  {
    EpisodeJournal j(cut, spec, 0);
    j.Reset(9);
  }
  k = EpisodeJournal::Read(cut, spec, false);
  EXPECT_EQ(k.base_index, 9);
  EXPECT_TRUE(k.records.empty());
}

TEST(EpisodeJournalTest, AnotherKindOfFileOrAnotherTaskIsRefusedNamingTheFile) {
  const RunConfig config = Config();
  const sim::Env env(config.env);
  const learner::EpisodeSpec spec = EpisodeSpecOf(env);
  const auto dir = Fresh("refused");
  EXPECT_TRUE(EpisodeJournal::Read(dir / "missing.bin", spec, false).records.empty());
  { std::ofstream(dir / "other.bin") << std::string(100, 'x'); }
  try {
    EpisodeJournal::Read(dir / "other.bin", spec, false);
    FAIL() << "read a file that is not a journal";
  } catch (const RunFolderError& e) {
    EXPECT_NE(std::string(e.what()).find("other.bin: is not an episode journal"), std::string::npos)
        << e.what();
  }
  { EpisodeJournal(dir / "cn3.bin", spec, 0); }
  learner::EpisodeSpec other = spec;
  other.num_agents += 1;
  try {
    EpisodeJournal::Read(dir / "cn3.bin", other, false);
    FAIL() << "read a journal of another task";
  } catch (const RunFolderError& e) {
    EXPECT_NE(std::string(e.what()).find("cn3.bin: written for another task"), std::string::npos)
        << e.what();
  }
}

std::vector<uint8_t> Weights(TrainingLoop& loop) {
  const policy::AgentPolicy& p = loop.algorithm().policy();
  return policy::SaveWeights(p.module(), p.Architecture());
}

// Feeds episodes [from, to) of the stream, with an evaluation logged after episode 6.
void Feed(TrainingLoop& loop, const learner::EpisodeSpec& spec, int from, int to) {
  for (int k = from; k < to; ++k) {
    loop.AddEpisode(Episode(spec, k), -1.0 * k, 10 + 2 * k);
    if (k == 6) loop.AppendRow(loop.env_steps(), loop.episodes(), -30.0, 2.0);
  }
}

TEST(EpisodeJournalTest, ALoopKilledBetweenCheckpointsResumesToTheStateOfOneNeverKilled) {
  torch::set_num_threads(1);
  const RunConfig config = Config();
  const sim::Env env(config.env);
  const learner::EpisodeSpec spec = EpisodeSpecOf(env);
  // Checkpoints fall due at 0, 100 and 200 env steps: after episodes 1, 4 and 8 (25 steps each).
  const auto whole_dir = Fresh("whole"), killed_dir = Fresh("killed");
  TrainingLoop whole(config, env, whole_dir, false);
  whole.OpenJournal();
  whole.BeginSession();
  Feed(whole, spec, 0, 10);
  const LogRow whole_row = whole.AppendRow(whole.env_steps(), whole.episodes(), -20.0, 1.0);
  {
    TrainingLoop killed(config, env, killed_dir, false);
    killed.OpenJournal();
    killed.BeginSession();
    Feed(killed, spec, 0, 7);  // killed after episode 6 and its evaluation: 2 past the checkpoint
  }                            // (no Finish: the process died)
  TrainingLoop resumed(config, env, killed_dir, true);
  EXPECT_EQ(resumed.episodes(), 4);  // the checkpoint alone
  const TrainingLoop::JournalReplay r = resumed.OpenJournal();
  EXPECT_EQ(r.episodes, 3);  // episodes 4, 5, 6
  EXPECT_EQ(r.rows, 1);
  EXPECT_EQ(r.skipped, 0);
  EXPECT_EQ(r.dropped_rows, 0);
  EXPECT_EQ(resumed.episodes(), 7);
  EXPECT_EQ(resumed.env_steps(), 175);
  EXPECT_EQ(resumed.last_source_id(), 10 + 2 * 6);
  EXPECT_TRUE(resumed.IsLastRow(175, -30.0, 2.0));  // the evaluation sent again is a copy
  resumed.BeginSession();
  Feed(resumed, spec, 7, 10);
  const LogRow row = resumed.AppendRow(resumed.env_steps(), resumed.episodes(), -20.0, 1.0);
  EXPECT_EQ(resumed.algorithm().gradient_steps(), whole.algorithm().gradient_steps());
  EXPECT_EQ(resumed.env_steps(), whole.env_steps());
  EXPECT_DOUBLE_EQ(row.train_return, whole_row.train_return);  // the row's sums
  EXPECT_DOUBLE_EQ(row.loss, whole_row.loss);
  EXPECT_DOUBLE_EQ(row.grad_norm, whole_row.grad_norm);
  EXPECT_EQ(Weights(resumed), Weights(whole));  // bit for bit: the loop is deterministic
  // Both logs hold the same two rows, but for the rates and the wall time (columns 9-11).
  auto rows = [](const std::filesystem::path& dir) {
    std::ifstream in(dir / "log.csv");
    std::vector<std::string> out;
    for (std::string line; std::getline(in, line);) {
      size_t at = 0;
      for (int comma = 0; comma < 8 && at != std::string::npos; ++comma)
        at = line.find(',', at + 1);
      out.push_back(line.substr(0, at));
    }
    return out;
  };
  EXPECT_EQ(rows(killed_dir), rows(whole_dir));
}

TEST(EpisodeJournalTest, RecordsTheCheckpointHoldsAreSkippedAndAGapIsRefused) {
  torch::set_num_threads(1);
  const RunConfig config = Config();
  const sim::Env env(config.env);
  const learner::EpisodeSpec spec = EpisodeSpecOf(env);
  const auto dir = Fresh("skip");
  const auto journal = dir / "journal.bin";
  {
    TrainingLoop loop(config, env, dir, false);
    loop.OpenJournal();
    Feed(loop, spec, 0, 3);  // checkpoint after episode 1; the journal holds episodes 1 and 2
    std::filesystem::copy_file(journal, dir / "before.bin");
    Feed(loop, spec, 3, 4);  // checkpoint after episode 4 (index 3): the journal emptied
  }
  // Killed between writing the checkpoint and emptying the journal: the old journal is back.
  std::filesystem::copy_file(dir / "before.bin", journal,
                             std::filesystem::copy_options::overwrite_existing);
  {
    TrainingLoop resumed(config, env, dir, true);
    const TrainingLoop::JournalReplay r = resumed.OpenJournal();
    EXPECT_EQ(r.skipped, 2);
    EXPECT_EQ(r.episodes, 0);
    EXPECT_EQ(resumed.episodes(), 4);
  }
  // A journal that starts past the checkpoint (a record after 6 episodes, the checkpoint holds 4).
  {
    EpisodeJournal j(journal, spec, 6);
    j.Reset(6);
    j.AppendEpisode(6, Episode(spec, 6), 22, 0.0);
  }
  TrainingLoop again(config, env, dir, true);
  try {
    again.OpenJournal();
    FAIL() << "replayed a journal that does not follow the checkpoint";
  } catch (const RunFolderError& e) {
    EXPECT_NE(std::string(e.what()).find("journal.bin: does not follow the checkpoint"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace rdh::nodes
