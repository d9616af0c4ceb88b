// The learn loop both trainers share: one gradient step per episode once a batch is buffered,
// log rows over what was added since the previous row, checkpoints that resume every counter.
#include "nodes/run/training_loop.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "nodes/run/agent_factory.h"
#include "tests/nodes/run/small_run.h"
#include "tests/test_files.h"

namespace rdh::nodes {
namespace {

RunConfig Config() { return SmallRun(/*checkpoint_interval=*/50); }

std::filesystem::path Fresh(const std::string& name) {
  return tests::ScratchDir("training_loop_" + name);
}

TEST(TrainingLoopTest, OneGradientStepPerEpisodeOnceABatchIsBuffered) {
  torch::set_num_threads(1);
  const RunConfig config = Config();
  const sim::Env env(config.env);
  TrainingLoop loop(config, env, Fresh("steps"), false);
  loop.BeginSession();
  const learner::EpisodeBatch episode = learner::EpisodeBatch::Zeros(EpisodeSpecOf(env), 1);
  EXPECT_FALSE(loop.AddEpisode(episode, -10.0));  // 1 episode buffered < batch of 2
  EXPECT_TRUE(loop.AddEpisode(episode, -20.0));
  EXPECT_TRUE(loop.AddEpisode(episode, -30.0));
  EXPECT_EQ(loop.algorithm().gradient_steps(), 2);
  EXPECT_EQ(loop.env_steps(), 3 * env.config().episode_limit);
  EXPECT_EQ(loop.episodes(), 3);
  const LogRow row = loop.AppendRow(loop.env_steps(), loop.episodes(), -1.0, 0.5);
  EXPECT_DOUBLE_EQ(row.train_return, -20.0);  // the mean over the episodes since the last row
  EXPECT_EQ(row.env_steps, 75);
  EXPECT_DOUBLE_EQ(row.test_return_mean, -1.0);
  EXPECT_TRUE(std::isnan(loop.AppendRow(75, 3, 0, 0).train_return));  // nothing since
}

// The lines of a run's log.csv after its header.
std::vector<std::string> LogRows(const TrainingLoop& loop) {
  std::ifstream in(loop.folder().log());
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);) rows.push_back(line);
  if (!rows.empty()) rows.erase(rows.begin());
  return rows;
}

// A restarted simulator evaluates again at the learner's env steps when the lost one had
// already done so (SimNode::Run): the log keeps one row per evaluation, the newer one.
TEST(TrainingLoopTest, AnEvaluationAtStepsAlreadyLoggedReplacesTheirRows) {
  torch::set_num_threads(1);
  const RunConfig config = Config();
  const sim::Env env(config.env);
  TrainingLoop loop(config, env, Fresh("again"), false);
  loop.BeginSession();
  loop.AppendRow(0, 0, -1.0, 0);
  loop.AppendRow(25, 1, -2.0, 0);
  loop.AppendRow(50, 2, -3.0, 0);
  loop.AppendRow(25, 1, -4.0, 0);  // evaluated again at 25
  const std::vector<std::string> rows = LogRows(loop);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].rfind("0,0,-1.0000,", 0), 0u) << rows[0];
  EXPECT_EQ(rows[1].rfind("25,1,-4.0000,", 0), 0u) << rows[1];
  loop.AppendRow(50, 2, -5.0, 0);
  EXPECT_EQ(LogRows(loop).size(), 3u);
}

TEST(TrainingLoopTest, ACheckpointResumesTheCountersAndTheRowSums) {
  torch::set_num_threads(1);
  const RunConfig config = Config();
  const sim::Env env(config.env);
  const auto dir = Fresh("resume");
  const learner::EpisodeBatch episode = learner::EpisodeBatch::Zeros(EpisodeSpecOf(env), 1);
  {
    TrainingLoop loop(config, env, dir, false);
    loop.BeginSession();
    // Checkpoints fall due at 0 and 50 env steps: after episodes 1 and 2 (25 steps each).
    for (double r : {-4.0, -8.0}) loop.AddEpisode(episode, r);
  }
  TrainingLoop resumed(config, env, dir, true);
  EXPECT_EQ(resumed.env_steps(), 50);
  EXPECT_EQ(resumed.episodes(), 2);
  EXPECT_EQ(resumed.algorithm().gradient_steps(), 1);
  resumed.BeginSession();
  EXPECT_DOUBLE_EQ(resumed.AppendRow(50, 2, 0, 0).train_return, -6.0);
}

}  // namespace
}  // namespace rdh::nodes
