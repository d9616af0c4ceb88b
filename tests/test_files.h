#pragma once
// Files for tests: what a program wrote, and a scratch folder per test (ctest runs the tests of
// one binary in parallel, so no two share a folder).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace rdh::tests {

// The whole content of `path` ("" if it cannot be read).
inline std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// <tmp>/rdh_<prefix>_<test name>, with nothing in it: absent, or empty with `create`.
inline std::filesystem::path ScratchDir(const std::string& prefix, bool create = false) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("rdh_" + prefix + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(dir);
  if (create) std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace rdh::tests
