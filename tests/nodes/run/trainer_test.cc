#include "nodes/run/trainer.h"

#include <gtest/gtest.h>
#include <torch/torch.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "nodes/base/input_error.h"
#include "nodes/run/agent_factory.h"
#include "tests/test_files.h"

namespace rdh::nodes {
namespace {

// The columns of log.csv that must reproduce exactly (everything but the timings), row by row.
std::vector<std::vector<std::string>> DeterministicColumns(const std::filesystem::path& log) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(tests::ReadFile(log));
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> cols;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) cols.push_back(c);
    cols.resize(8);  // env_steps .. grad_norm
    rows.push_back(std::move(cols));
  }
  return rows;
}

// The same, each row joined into one string.
std::vector<std::string> Deterministic(const std::filesystem::path& log) {
  std::vector<std::string> rows;
  for (const auto& cols : DeterministicColumns(log)) {
    std::string joined;
    for (const auto& x : cols) joined += x + ",";
    rows.push_back(joined);
  }
  return rows;
}

std::filesystem::path Fresh(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("rdh_trainer_test_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

// `what`: a network (rdhnet, mlp, hpn: trained by COMIX) or an actor-critic algorithm (facmac,
// maddpg, iddpg: an MLP actor; facmac_rdhnet, maddpg_rdhnet: RDHNet's actor; facmac_rdhnet_critic,
// iddpg_rdhnet_critic: RDHNet's actor and critic).
RunConfig Small(const std::string& what, int64_t t_max) {
  const std::string algorithm = what.substr(0, what.find('_'));
  const bool actor_critic = algorithm == "facmac" || algorithm == "maddpg" || algorithm == "iddpg";
  const bool rdhnet_critic = what.ends_with("_rdhnet_critic");
  const bool rdhnet_actor = what.ends_with("_rdhnet") || rdhnet_critic;
  return LoadRunConfig(
      RDH_SOURCE_DIR "/config/cn3.yaml",
      {"policy.network=" + std::string(rdhnet_actor   ? "rdhnet"
                                       : actor_critic ? "mlp"
                                                      : what),
       "learner.algorithm=" + std::string(actor_critic ? algorithm : "comix"),
       "learner.critic=" + std::string(rdhnet_critic ? "rdhnet" : "mlp"),
       "learner.t_max=" + std::to_string(t_max), "learner.batch_size=4", "learner.buffer_size=50",
       "learner.eval_interval=100", "learner.eval_episodes=2", "learner.checkpoint_interval=100",
       "policy.references=random", "policy.num_references=2", "seed=3"});
}

class TrainerResumeTest : public ::testing::TestWithParam<std::string> {};

TEST_P(TrainerResumeTest, AResumedRunReproducesTheUninterruptedRun) {
  torch::set_num_threads(1);
  const std::string net = GetParam();
  std::atomic<bool> stop{false};
  const auto whole = Fresh(net + "_whole"), split = Fresh(net + "_split");
  {
    Trainer t(Small(net, 400), whole, false);
    t.Run(stop);
  }
  {
    Trainer t(Small(net, 200), split, false);
    t.Run(stop);
  }
  {
    Trainer t(LoadRunConfig((split / "config.yaml").string(), {"learner.t_max=400"}), split, true);
    EXPECT_EQ(t.env_steps(), 200);
    t.Run(stop);
  }
  EXPECT_EQ(tests::ReadFile(whole / "model.rdhw"), tests::ReadFile(split / "model.rdhw"));
  std::vector<std::string> a = Deterministic(whole / "log.csv"),
                           b = Deterministic(split / "log.csv");
  // Every evaluation row (steps 0, 100, ..., 400) is the same, losses and test returns included.
  ASSERT_EQ(a.size(), 5u);
  EXPECT_EQ(a, b);
}

// Every algorithm of Table 1 and the ablation trains in-process, and resumes exactly.
INSTANTIATE_TEST_SUITE_P(Algorithms, TrainerResumeTest,
                         ::testing::Values("mlp", "rdhnet", "hpn", "facmac", "maddpg", "iddpg",
                                           "facmac_rdhnet", "maddpg_rdhnet", "facmac_rdhnet_critic",
                                           "iddpg_rdhnet_critic"));

// A run checkpointed by a build of checkpoint format 1 (before the TrainingLoop: counters under
// the trainer's own keys) resumes as if it had never stopped. data/format1_mlp was written by
// such a build (rdh_train, 200 of these env steps); the uninterrupted run is this build's. Its
// first 200 steps ran on the machine that wrote the checkpoint, whose BLAS kernels may round
// differently from this machine's: the logs agree (below) at their printed precision and the
// weights to float rounding, not bit for bit (a resume that lost the optimizer's or a generator's
// state moves them by ~1e-2: 0.013 without the optimizer's). Both runs take the LibTorch target
// CEM, as that build did (its fused MLP path came later and rounds differently).
TEST(TrainerTest, ResumesACheckpointOfFormatOne) {
  torch::set_num_threads(1);
  const auto data = std::filesystem::path(RDH_SOURCE_DIR) / "tests/nodes/run/data/format1_mlp";
  const auto whole = Fresh("format1_whole"), split = Fresh("format1_split");
  std::filesystem::copy(data, split);
  std::atomic<bool> stop{false};
  const std::vector<std::string> longer = {"learner.t_max=400", "learner.fused_targets=false"};
  {
    Trainer t(LoadRunConfig((data / "config.yaml").string(), longer), whole, false);
    t.Run(stop);
  }
  {
    Trainer t(LoadRunConfig((split / "config.yaml").string(), longer), split, true);
    EXPECT_EQ(t.env_steps(), 200);
    t.Run(stop);
  }
  // The training columns agree at their printed precision. The greedy test episodes may flip
  // between two CEM candidates whose Q differs by less than the weights' rounding (3e-4 of one
  // test return on this machine), so the test return mean and std agree within 0.01.
  const auto a = DeterministicColumns(whole / "log.csv"),
             b = DeterministicColumns(split / "log.csv");
  ASSERT_EQ(a.size(), 5u);
  ASSERT_EQ(b.size(), 5u);
  for (size_t r = 0; r < a.size(); ++r) {
    const std::vector<std::string>&ca = a[r], &cb = b[r];
    for (size_t c = 0; c < ca.size(); ++c) {
      if (c == 2 || c == 3) {  // test_return_mean, test_return_std
        EXPECT_NEAR(std::stod(ca[c]), std::stod(cb[c]), 0.01) << "row " << r << " column " << c;
      } else {
        EXPECT_EQ(ca[c], cb[c]) << "row " << r << " column " << c;
      }
    }
  }
  const RunConfig config = LoadRunConfig((data / "config.yaml").string(), longer);
  const auto pw = LoadRunPolicy(config, whole / "model.rdhw"),
             ps = LoadRunPolicy(config, split / "model.rdhw");
  const auto wp = pw->module().parameters(), sp = ps->module().parameters();
  ASSERT_EQ(wp.size(), sp.size());
  ASSERT_FALSE(wp.empty());
  double worst = 0;
  for (size_t i = 0; i < wp.size(); ++i) {
    worst = std::max(worst, (wp[i] - sp[i]).abs().max().item<double>());
  }
  EXPECT_LT(worst, 1e-6);  // 3e-8 between an AMD and an Intel machine
}

// A run killed after its last checkpoint has logged rows the resumed run writes again: they are
// dropped, so the log holds each evaluation once, as the uninterrupted run's.
TEST(TrainerTest, AResumeDropsTheRowsLoggedAfterTheCheckpoint) {
  torch::set_num_threads(1);
  std::atomic<bool> stop{false};
  const auto whole = Fresh("drop_whole"), split = Fresh("drop_split");
  {
    Trainer t(Small("mlp", 400), whole, false);
    t.Run(stop);
  }
  {
    Trainer t(Small("mlp", 200), split, false);
    t.Run(stop);
  }
  const auto at200 = split / "checkpoint_200.pt";
  std::filesystem::copy_file(split / "checkpoint.pt", at200);
  const auto config = [&](int64_t t_max) {
    return LoadRunConfig((split / "config.yaml").string(),
                         {"learner.t_max=" + std::to_string(t_max)});
  };
  {
    Trainer t(config(300), split, true);
    t.Run(stop);
  }
  // As if killed after logging 300 with the checkpoint still at 200.
  std::filesystem::copy_file(at200, split / "checkpoint.pt",
                             std::filesystem::copy_options::overwrite_existing);
  ASSERT_EQ(Deterministic(split / "log.csv").size(), 4u);  // 0, 100, 200, 300
  {
    Trainer t(config(400), split, true);
    EXPECT_EQ(t.env_steps(), 200);
    t.Run(stop);
  }
  EXPECT_EQ(Deterministic(whole / "log.csv"), Deterministic(split / "log.csv"));
}

TEST(TrainerTest, WritesTheRunFolder) {
  std::atomic<bool> stop{false};
  const auto dir = Fresh("folder");
  Trainer t(Small("mlp", 100), dir, false);
  t.Run(stop);
  EXPECT_TRUE(std::filesystem::exists(dir / "config.yaml"));
  EXPECT_TRUE(std::filesystem::exists(dir / "checkpoint.pt"));
  EXPECT_TRUE(std::filesystem::exists(dir / "model.rdhw"));
  const std::string log = tests::ReadFile(dir / "log.csv");
  EXPECT_EQ(log.substr(0, log.find('\n')), RunFolder::CsvHeader());
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 3);  // header, step 0, step 100
  // The resolved config loads back.
  EXPECT_EQ(LoadRunConfig((dir / "config.yaml").string()).learner.t_max, 100);
  // A second run into the same folder without --resume is refused.
  EXPECT_THROW(Trainer(Small("mlp", 100), dir, false), std::runtime_error);
}

TEST(TrainerTest, ARunBeingTrainedIsNotTrainedTwice) {
  std::atomic<bool> stop{false};
  const auto dir = Fresh("locked");
  {
    Trainer t(Small("mlp", 100), dir, false);
    t.Run(stop);
    // While `t` holds the folder, a resume of it is refused, naming who trains it.
    try {
      Trainer second(LoadRunConfig((dir / "config.yaml").string(), {"learner.t_max=200"}), dir,
                     true);
      FAIL() << "a second trainer of a held folder";
    } catch (const RunFolderError& e) {
      EXPECT_NE(
          std::string(e.what()).find("pid " + std::to_string(::getpid()) + " is training this run"),
          std::string::npos)
          << e.what();
    }
  }
  // Once it is gone the resume goes on, and the log has no row twice.
  Trainer resumed(LoadRunConfig((dir / "config.yaml").string(), {"learner.t_max=200"}), dir, true);
  resumed.Run(stop);
  const std::string log = tests::ReadFile(dir / "log.csv");
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 4);  // header, steps 0, 100, 200
}

TEST(TrainerTest, StopsBetweenEpisodesAndLeavesACheckpoint) {
  std::atomic<bool> stop{true};
  const auto dir = Fresh("stop");
  Trainer t(Small("mlp", 1000), dir, false);
  t.Run(stop);
  EXPECT_EQ(t.env_steps(), 0);
  EXPECT_TRUE(std::filesystem::exists(dir / "checkpoint.pt"));
}

}  // namespace
}  // namespace rdh::nodes

namespace rdh::nodes {
namespace {

// RDHNet on cn3 (the preset, fused paths) for 10k env steps (400 episodes, ~75 s on one core), with
// soft targets at tau 0.05: with the authors' 0.001, 3 of 10 seeds collapsed to -144 .. -197 at
// this budget, and COMIX with tau 0.05 ended at a median of -80, random play's level (-82).
// Recorded over seeds 0-9 (bench/results/learning_bars/, bench/learning_bars.sh): the mean of
// the last three tests -69.4 .. -78.7. The bar is -80: above random play, below every recorded
// seed. Seed 5, whose untrained policy scores -127.8 (seed 0's scores -61.5 by luck, so a
// learner that learnt nothing would pass there), ends at -69.8 in process (deterministic).
TEST(TrainerLearningTest, RdhNetOnCn3BeatsRandomPlay) {
  torch::set_num_threads(1);
  std::atomic<bool> stop{false};
  const auto dir = Fresh("learning");
  Trainer t(LoadRunConfig(RDH_SOURCE_DIR "/config/cn3.yaml",
                          {"seed=5", "learner.t_max=10000", "learner.tau=0.05",
                           "learner.eval_interval=1000"}),
            dir, false);
  t.Run(stop);
  std::vector<double> tests;
  std::istringstream in(tests::ReadFile(dir / "log.csv"));
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    const auto c1 = line.find(','), c2 = line.find(',', c1 + 1), c3 = line.find(',', c2 + 1);
    tests.push_back(std::stod(line.substr(c2 + 1, c3 - c2 - 1)));
  }
  ASSERT_EQ(tests.size(), 11u);
  const double untrained = tests.front(), trained = (tests[8] + tests[9] + tests[10]) / 3;
  RecordProperty("untrained", std::to_string(untrained));
  RecordProperty("trained", std::to_string(trained));
  EXPECT_GT(trained, -80.0) << "random play scores -82";
  EXPECT_GT(trained, untrained + 15.0);
}

}  // namespace
}  // namespace rdh::nodes
