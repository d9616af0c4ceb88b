#include "nodes/run/checkpoint.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <filesystem>
#include <fstream>

#include "learner/algorithm.h"
#include "nodes/base/input_error.h"
#include "tests/test_files.h"

namespace rdh::nodes {
namespace {
namespace fs = std::filesystem;

fs::path Scratch() {
  const fs::path dir = tests::ScratchDir("checkpoint_test");
  fs::create_directories(dir);
  return dir;
}

// A checkpoint with one tensor "a.b" = [1, 2, 3], written the way every run writes them.
fs::path Good(const fs::path& dir) {
  torch::serialize::OutputArchive out;
  out.write("a.b", torch::tensor({1.0f, 2.0f, 3.0f}));
  WriteArchive(dir / "checkpoint.pt", out);
  return dir / "checkpoint.pt";
}

// The message of the RunFolderError that loading `path` (reading "a.b") raises, "" if none.
std::string ErrorOf(const fs::path& path, const std::string& key = "a.b") {
  try {
    LoadCheckpointFile(path,
                       [&](torch::serialize::InputArchive& a) { learner::ReadTensor(a, key); });
  } catch (const RunFolderError& e) {
    return e.what();
  }
  return "";
}

void Write(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

TEST(CheckpointTest, AGoodCheckpointLoads) {
  const fs::path p = Good(Scratch());
  EXPECT_EQ(ErrorOf(p), "");
  LoadCheckpointFile(p, [](torch::serialize::InputArchive& a) {
    EXPECT_TRUE(learner::ReadTensor(a, "a.b").equal(torch::tensor({1.0f, 2.0f, 3.0f})));
  });
}

TEST(CheckpointTest, EveryDamageIsOneLineNamingTheFileAndTheReason) {
  const fs::path dir = Scratch();
  const fs::path p = Good(dir);
  std::ifstream in(p, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 200u);

  EXPECT_EQ(ErrorOf(dir / "none.pt"),
            (dir / "none.pt").string() + ": no checkpoint to resume from");
  EXPECT_EQ(ErrorOf(dir), dir.string() + ": is not a regular file");
  Write(dir / "empty.pt", "");
  EXPECT_EQ(ErrorOf(dir / "empty.pt"), (dir / "empty.pt").string() + ": is empty (0 bytes)");
  Write(dir / "text.pt", "seed: 3\nsim:\n  num_agents: 3\n");
  EXPECT_EQ(ErrorOf(dir / "text.pt"),
            (dir / "text.pt").string() + ": is not a checkpoint (not a LibTorch archive)");
  Write(dir / "cut.pt", bytes.substr(0, bytes.size() / 2));
  EXPECT_EQ(ErrorOf(dir / "cut.pt"), (dir / "cut.pt").string() + ": is truncated or damaged (" +
                                         std::to_string(bytes.size() / 2) +
                                         " bytes; its archive cannot be read)");
  EXPECT_EQ(ErrorOf(p, "learner.steps"),
            p.string() +
                ": lacks a tensor this run needs, so it was written by another "
                "algorithm or network");
  for (const std::string& m : {ErrorOf(dir / "cut.pt"), ErrorOf(p, "learner.steps")}) {
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    EXPECT_EQ(m.find("frame #"), std::string::npos) << m;
  }
}

TEST(CheckpointTest, ANewerFormatIsRefusedByName) {
  const fs::path dir = Scratch();
  torch::serialize::OutputArchive out;
  out.write("a.b", torch::tensor({1.0f}));
  std::ostringstream bytes;
  out.write("checkpoint.format", torch::tensor({kCheckpointFormat + 1}));
  out.save_to(bytes);
  Write(dir / "new.pt", bytes.str());
  EXPECT_EQ(ErrorOf(dir / "new.pt"),
            (dir / "new.pt").string() + ": is from a newer checkpoint format (" +
                std::to_string(kCheckpointFormat + 1) + "; this build reads up to " +
                std::to_string(kCheckpointFormat) + ")");
}

TEST(CheckpointTest, AShapeMismatchSaysAnotherNetwork) {
  const fs::path p = Good(Scratch());
  try {
    LoadCheckpointFile(p, [](torch::serialize::InputArchive&) {
      throw std::invalid_argument("checkpoint utility.w has shape [3], the network [4]");
    });
    FAIL() << "no error";
  } catch (const RunFolderError& e) {
    EXPECT_EQ(std::string(e.what()), p.string() + ": was written for another network or task");
    EXPECT_EQ(e.detail(), "checkpoint utility.w has shape [3], the network [4]");
  }
}

}  // namespace
}  // namespace rdh::nodes
