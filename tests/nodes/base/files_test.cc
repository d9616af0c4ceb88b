// Atomic writes: the whole new content or the old one, and a path that cannot be written named.
#include "nodes/base/files.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "nodes/base/input_error.h"
#include "tests/test_files.h"

namespace rdh::nodes {
namespace {

TEST(FilesTest, ReplacesTheWholeFileAndLeavesNoTemporary) {
  const auto dir = std::filesystem::temp_directory_path() / "rdh_files_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  WriteFileAtomically(dir / "a.txt", "a long first version\n");
  WriteFileAtomically(dir / "a.txt", "short\n");
  EXPECT_EQ(tests::ReadFile(dir / "a.txt"), "short\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "a.txt.tmp"));
  std::filesystem::remove_all(dir);
}

TEST(FilesTest, AnUnwritablePathIsAnInputErrorNamingIt) {
  try {
    WriteFileAtomically("/nonexistent_rdh_dir/x.svg", "x");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_rdh_dir/x.svg: cannot be written"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace rdh::nodes
