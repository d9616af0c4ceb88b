#include "nodes/analysis/report.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <set>
#include <sstream>

#include "nodes/run/run_config.h"
#include "tests/test_files.h"

namespace rdh::nodes {
namespace {

namespace fs = std::filesystem;

void Write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

// A run folder as rdh_train leaves it: the resolved config and a log whose test returns go from
// `first` to `last` over three evaluations.
fs::path Run(const fs::path& root, const std::string& preset, int seed, double first, double last) {
  const fs::path dir = root / (preset + "_s" + std::to_string(seed));
  Write(dir / "config.yaml", ToYaml(LoadRunConfig(RDH_SOURCE_DIR "/config/" + preset + ".yaml",
                                                  {"seed=" + std::to_string(seed)})));
  std::ostringstream log;
  log << "env_steps,episodes,test_return_mean,test_return_std,train_return,loss,mean_q,grad_norm,"
         "updates_per_s,env_steps_per_s,wall_time\n";
  log << "0,0," << first << ",1,nan,nan,nan,nan,0,0,0.0\n";
  log << "1000,40," << (first + last) / 2 << ",1,-90,1,1,1,10,100,12.5\n";
  log << "2000,80," << last << ",1,-80,1,1,1,10,100,30.0\n";
  Write(dir / "log.csv", log.str());
  return dir;
}

// PNG: the 8-byte signature, then the IHDR chunk with the width and height (big-endian).
void ExpectPng(const fs::path& p, uint32_t width, uint32_t height) {
  const std::string b = tests::ReadFile(p);
  ASSERT_GT(b.size(), 1000u) << p;
  EXPECT_EQ(b.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << p;
  EXPECT_EQ(b.substr(12, 4), "IHDR") << p;
  auto be32 = [&](size_t at) {
    return (uint32_t(uint8_t(b[at])) << 24) | (uint32_t(uint8_t(b[at + 1])) << 16) |
           (uint32_t(uint8_t(b[at + 2])) << 8) | uint32_t(uint8_t(b[at + 3]));
  };
  EXPECT_EQ(be32(16), width) << p;
  EXPECT_EQ(be32(20), height) << p;
}

// Each test its own folder: ctest runs the tests of this file in parallel.
fs::path Fixture() {
  const fs::path root = tests::ScratchDir("report_test");
  Run(root / "runs", "cn3_comix", 0, -150, -40);
  Run(root / "runs", "cn3_comix", 1, -160, -42);
  Run(root / "runs", "cn3", 0, -140, -35);
  const fs::path r1 = Run(root / "runs", "cn3", 1, -150, -37);
  Run(root / "runs", "cn3_hpn", 0, -150, -45);
  Run(root / "runs", "pp3_facmac", 0, 0, 20);
  Write(
      r1 / "rotation.tsv",
      "condition\tepisodes\tmean\tstd\tchange\nworld\t5\t-36.0\t1\t0\nrotated\t5\t-36.5\t1\t-0.5\n"
      "body\t5\t-37.0\t1\t-1\nrotated_body\t5\t-36.0\t1\t0\n");
  Write(r1 / "transfer_pp3.tsv",  // not a transfer rdh_evaluate allows; only the table is tested
        "condition\tepisodes\tmean\tstd\tchange\ntransferred\t5\t7.5\t1\t0\n"
        "untrained\t5\t1.5\t1\t-6\n");
  return root;
}

TEST(ReportTest, TableOneHoldsMeanAndStdOverSeedsBesideThePaper) {
  const fs::path root = Fixture();
  const auto runs = FindRuns({root / "runs"});
  ASSERT_EQ(runs.size(), 6u);
  ReportOptions o;
  o.out = root / "report";
  o.budget = 2000;
  const std::string md = WriteReport(runs, o);
  EXPECT_EQ(md, tests::ReadFile(o.out / "report.md"));
  // Header in Table 1's order, the HPN ablation last.
  EXPECT_NE(md.find("| task | RDHNet | COMIX | FACMAC | HPN |"), std::string::npos) << md;
  // cn3: RDHNet -35/-37 -> -36.00 ± 1.00 (divisor n), COMIX -40/-42 -> -41.00 ± 1.00.
  EXPECT_NE(md.find("| cn3 | -36.00 ± 1.00 (n=2)<br>(paper -36.50 ± 0.80) | "
                    "-41.00 ± 1.00 (n=2)<br>(paper -49.48 ± 3.19) | (paper -172.66 ± 36.52) | "
                    "-45.00 (n=1) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| pp3 | (paper 115.41 ± 17.23) | (paper 74.64 ± 56.78) | "
                    "20.00 (n=1)<br>(paper 22.26 ± 23.88) |  |"),
            std::string::npos)
      << md;
  // Every seed, with its budget and wall time.
  EXPECT_NE(md.find("| cn3 | COMIX | 1 | -42.00 | -101.00 | 2000 | 30 | runs/cn3_comix_s1 |"),
            std::string::npos)
      << md;
  // The mean of the last 5 tests (here all 3): RDHNet -87.5 and -93.5, COMIX -95 and -101.
  EXPECT_NE(md.find("| cn3 | -90.50 ± 3.00 | -98.00 ± 3.00 |  | -97.50 |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("6 runs, 2000 env steps each"), std::string::npos);
  EXPECT_NE(md.find("total training wall time 3.0 min"), std::string::npos) << md;
  // The ablation row and the rotation row of the one run that has it.
  EXPECT_NE(md.find("| cn3 | -41.00 ± 1.00 | -45.00 | -36.00 ± 1.00 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| cn3 | RDHNet | -36.00 | -36.50 | -37.00 | -36.00 | 0.00 |"),
            std::string::npos)
      << md;
  // The transfer row: trained, untrained, and no RDHNet run on pp3 to compare with.
  EXPECT_NE(md.find("| cn3 | RDHNet | pp3 | 7.50 | 1.50 |  |"), std::string::npos) << md;
  ExpectPng(o.out / "curves_cn3.png", 900, 560);
  ExpectPng(o.out / "curves_pp3.png", 900, 560);
  ExpectPng(o.out / "ablation.png", 560, 460);
  // The curve data: the mean over seeds at each evaluation.
  EXPECT_NE(tests::ReadFile(o.out / "data" / "cn3_COMIX.dat").find("\n2000 -41 1\n"),
            std::string::npos);
}

// table1.md, the README's table: one decimal, the best of each task in bold, the paper's row under
// a task the paper has figures for (cn3), and none under a task it has no figure for (cn10).
TEST(ReportTest, CompactTableHasThePapersRowOnlyWhereThePaperHasFigures) {
  const fs::path root = tests::ScratchDir("report_test_table1");
  nodes::Run(root / "runs", "cn3", 0, -140, -35);
  nodes::Run(root / "runs", "cn3", 1, -150, -37);
  nodes::Run(root / "runs", "cn10", 0, -180, -80);
  nodes::Run(root / "runs", "cn10_covdn", 0, -190, -140);
  ReportOptions o;
  o.out = root / "report";
  o.budget = 2000;
  WriteReport(FindRuns({root / "runs"}), o);
  const std::string t = tests::ReadFile(o.out / "table1.md");
  EXPECT_NE(t.find("| cn3 | **-36.0 ± 1.0** |  |\n| cn3, paper | -36.50 ± 0.80 |"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find("| cn10 | **-80.0** | -140.0 |\n"), std::string::npos) << t;
  EXPECT_EQ(t.find("cn10, paper"), std::string::npos) << t;
}

TEST(ReportTest, EmbedsTheEpisodeOfRdhnetsMedianSeed) {
  const fs::path root = Fixture();
  nodes::Run(root / "runs", "cn3", 2, -150, -50);  // RDHNet's finals: -35, -37, -50 -> seed 1
  for (const char* run : {"cn3_s0", "cn3_s1", "cn3_s2", "cn3_comix_s0", "pp3_facmac_s0"}) {
    Write(root / "runs" / run / "episode.svg", std::string("<svg><!-- ") + run + " --></svg>\n");
  }
  ReportOptions o;
  o.out = root / "report";
  const std::string md = WriteReport(FindRuns({root / "runs"}), o);
  EXPECT_NE(md.find("![cn3 RDHNet seed 1, final test -37.00](episode_cn3.svg)"), std::string::npos)
      << md;
  EXPECT_EQ(tests::ReadFile(o.out / "episode_cn3.svg"), "<svg><!-- cn3_s1 --></svg>\n");
  // No RDHNet run on pp3 has one: the algorithm that does stands in.
  EXPECT_NE(md.find("![pp3 FACMAC seed 0, final test 20.00](episode_pp3.svg)"), std::string::npos)
      << md;
  // A report written above its run folders links their files instead of copying them.
  o.out = root;
  const std::string linked = WriteReport(FindRuns({root / "runs"}), o);
  EXPECT_NE(linked.find("![cn3 RDHNet seed 1, final test -37.00](runs/cn3_s1/episode.svg)"),
            std::string::npos)
      << linked;
  EXPECT_FALSE(fs::exists(root / "episode_cn3.svg"));
}

TEST(ReportTest, AMalformedLogIsNamedWithItsLine) {
  const fs::path root = Fixture();
  const fs::path bad = root / "runs" / "cn3_s0" / "log.csv";
  std::string text = tests::ReadFile(bad);
  text.replace(text.find("-87.5"), 5, "abc");  // test_return_mean of the 1000-step row
  Write(bad, text);
  try {
    FindRuns({root / "runs"});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cn3_s0/log.csv:3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(FindRuns({root / "nothing_here"}), std::runtime_error);
}

}  // namespace
}  // namespace rdh::nodes

namespace rdh::nodes {
namespace {

// Run's helper, out of reach of testing::Test::Run inside a TEST.
fs::path MakeRun(const fs::path& root, const std::string& preset, int seed, double first,
                 double last) {
  return Run(root, preset, seed, first, last);
}

RunConfig Config(const std::string& preset, const std::vector<std::string>& sets = {}) {
  return LoadRunConfig(RDH_SOURCE_DIR "/config/" + preset + ".yaml", sets);
}

// The row table: each preset's row, its paper key and its place in the ablation; RDHNet's other
// inputs are rows of their own; colours differ.
TEST(ReportRowTest, EachPresetHasItsRow) {
  EXPECT_EQ(ReportRowOf(Config("cn3")).label, "RDHNet");
  EXPECT_TRUE(ReportRowOf(Config("cn3")).rdhnet);
  EXPECT_EQ(ReportRowOf(Config("cn3")).ablation, ReportRow::Ablation::kRdhNet);
  EXPECT_EQ(ReportRowOf(Config("cn3_comix")).ablation, ReportRow::Ablation::kComix);
  const ReportRow hpn = ReportRowOf(Config("pp3_hpn"));
  EXPECT_EQ(hpn.label, "HPN");
  EXPECT_EQ(hpn.plot_label, "COMIX+HPN");
  EXPECT_EQ(hpn.paper, "");  // the paper's Table 1 has no HPN row
  EXPECT_EQ(hpn.ablation, ReportRow::Ablation::kHpn);
  for (const char* a : {"covdn", "facmac", "maddpg", "iddpg"}) {
    const ReportRow row = ReportRowOf(Config(std::string("cn5_") + a));
    EXPECT_EQ(row.paper, row.label) << a;
    EXPECT_FALSE(row.rdhnet) << a;
  }
  const ReportRow relative = ReportRowOf(Config("cn3", {"policy.static_velocity=relative"}));
  EXPECT_EQ(relative.label, "RDHNet (relative vel.)");
  EXPECT_FALSE(relative.rdhnet);
  EXPECT_EQ(relative.ablation, ReportRow::Ablation::kNone);
  EXPECT_EQ(ReportRowOf(Config("cn3", {"policy.static_velocity=direction",
                                       "policy.static_velocity_scale=0.5"}))
                .label,
            "RDHNet (direction x0.5 vel.)");
  EXPECT_EQ(ReportRowOf(Config("cn3", {"learner.algorithm=covdn"})).label, "covdn+rdhnet");
  // RDHNet's actor is a row of its own beside the MLP actor of the same algorithm.
  for (const char* a : {"facmac", "maddpg", "iddpg"}) {
    const ReportRow mlp = ReportRowOf(Config(std::string("pp6_") + a));
    const ReportRow actor = ReportRowOf(Config(std::string("pp6_") + a + "_rdhnet"));
    EXPECT_EQ(actor.label, mlp.label + " (RDHNet actor)") << a;
    EXPECT_EQ(actor.paper, "") << a;  // the paper leaves it as future work
    EXPECT_NE(actor.color, mlp.color) << a;
    EXPECT_FALSE(actor.rdhnet) << a;
  }
  // And RDHNet as the critic too: a third row.
  for (const char* a : {"facmac", "iddpg"}) {
    const ReportRow both = ReportRowOf(Config(std::string("pp6_") + a + "_rdhnet_critic"));
    const ReportRow actor = ReportRowOf(Config(std::string("pp6_") + a + "_rdhnet"));
    EXPECT_EQ(both.label, actor.label.substr(0, actor.label.size() - 1) + ", critic)") << a;
    EXPECT_NE(both.color, actor.color) << a;
  }
  EXPECT_EQ(ReportRowOf(Config("cn3_facmac", {"learner.critic=rdhnet"})).label,
            "facmac+mlp (rdhnet critic)");
  // The MLP actor squashed into the unit disk: the control for RDHNet's actor.
  const ReportRow disk = ReportRowOf(Config("pp3_maddpg", {"policy.actor_squash=disk"}));
  EXPECT_EQ(disk.label, "MADDPG (MLP actor, disk)");
  EXPECT_NE(disk.label, ReportRowOf(Config("pp3_maddpg")).label);
}

TEST(ReportModelTest, TasksByScenarioAndTeamRowsByOrderColoursDistinct) {
  const fs::path root = tests::ScratchDir("report_model_test");
  MakeRun(root, "pp3", 0, 0, 10);
  MakeRun(root, "cn5_covdn", 0, -90, -80);
  MakeRun(root, "cn3_obstacles", 0, -90, -80);
  MakeRun(root, "cn3", 0, -90, -40);
  MakeRun(root, "cn3_hpn", 0, -90, -60);
  const fs::path variant = root / "cn3_direction_s0";
  fs::copy(MakeRun(root, "cn3", 1, -90, -50), variant);
  Write(variant / "config.yaml", ToYaml(Config("cn3", {"policy.static_velocity=direction",
                                                       "policy.static_velocity_scale=2"})));
  Write(root / "x" / "config.yaml", ToYaml(Config("cn3", {"learner.algorithm=covdn"})));
  fs::copy(variant / "log.csv", root / "x" / "log.csv");
  const std::vector<RunRecord> runs = FindRuns({root});
  const ReportModel m = BuildModel(runs);
  EXPECT_EQ(m.tasks, (std::vector<std::string>{"cn3", "cn3_obst2", "cn5", "pp3"}));
  std::vector<std::string> labels;
  std::set<int> colors;
  for (const ReportRow& row : m.rows) labels.push_back(row.label), colors.insert(row.color);
  EXPECT_EQ(labels, (std::vector<std::string>{"RDHNet", "RDHNet (direction x2 vel.)", "COVDN",
                                              "HPN", "covdn+rdhnet"}));
  EXPECT_EQ(colors.size(), labels.size());
  EXPECT_EQ(m.Runs("cn3", "RDHNet").size(), 2u);  // cn3 seeds 0 and 1 (its copy is the variant)
  EXPECT_EQ(m.Runs("cn3", "COMIX").size(), 0u);
  EXPECT_EQ(m.RowFor(ReportRow::Ablation::kComix), nullptr);
  ASSERT_NE(m.RowFor(ReportRow::Ablation::kHpn), nullptr);
  EXPECT_EQ(m.budget, 2000);
}

}  // namespace
}  // namespace rdh::nodes
