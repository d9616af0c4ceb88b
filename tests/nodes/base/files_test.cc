// Atomic writes: the whole new content or the old one, and a path that cannot be written named.
// File locks: one holder at a time, named to the one refused, a probe waited out, and gone with a
// killed holder.
#include "nodes/base/files.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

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

std::filesystem::path FreshDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(FileLockTest, OneHolderAtATimeAndTheRefusedOneLearnsWho) {
  const auto path = FreshDir("rdh_lock_test") / "run.lock";
  std::string holder;
  {
    auto first = FileLock::TryAcquire(path, &holder);
    ASSERT_TRUE(first.has_value());
    // A second open of the file, even in this process, is refused and told the holder's pid.
    EXPECT_FALSE(FileLock::TryAcquire(path, &holder).has_value());
    EXPECT_EQ(holder, "pid " + std::to_string(::getpid()));
    // flock(1), which reproduce.sh --status uses, sees the same lock.
    const std::string probe = "flock -n '" + path.string() + "' true";
    EXPECT_NE(std::system(probe.c_str()), 0);
    FileLock moved = std::move(*first);  // a moved lock is still held
    EXPECT_FALSE(FileLock::TryAcquire(path, &holder).has_value());
  }
  EXPECT_TRUE(FileLock::TryAcquire(path, &holder).has_value());  // released with its holder
}

TEST(FileLockTest, AKilledHolderLeavesNoStaleLock) {
  const auto path = FreshDir("rdh_lock_kill_test") / "run.lock";
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    auto lock = FileLock::TryAcquire(path, nullptr);
    const char c = lock ? 'y' : 'n';
    [[maybe_unused]] const ssize_t n = ::write(ready[1], &c, 1);
    ::pause();  // held until killed
    ::_exit(0);
  }
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  ASSERT_EQ(c, 'y');
  std::string holder;
  EXPECT_FALSE(FileLock::TryAcquire(path, &holder).has_value());
  EXPECT_EQ(holder, "pid " + std::to_string(child));
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  EXPECT_TRUE(FileLock::TryAcquire(path, nullptr).has_value());
  ::close(ready[0]);
  ::close(ready[1]);
}

TEST(FileLockTest, AHolderThatLetsGoWithinThePatienceIsWaitedOut) {
  const auto path = FreshDir("rdh_lock_patience_test") / "run.lock";
  auto probe = FileLock::TryAcquire(path, nullptr);  // a probe, such as `flock -n FILE true`
  ASSERT_TRUE(probe.has_value());
  std::string holder;
  EXPECT_FALSE(FileLock::TryAcquire(path, &holder).has_value());  // no patience: refused at once
  std::thread let_go([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    probe.reset();
  });
  const auto start = std::chrono::steady_clock::now();
  auto lock = FileLock::TryAcquire(path, &holder, std::chrono::milliseconds(2000));
  const auto waited = std::chrono::steady_clock::now() - start;
  let_go.join();
  EXPECT_TRUE(lock.has_value());
  EXPECT_LT(waited, std::chrono::milliseconds(2000));  // taken when let go, not at the deadline
  // A holder that keeps it past the patience still refuses, naming itself.
  EXPECT_FALSE(FileLock::TryAcquire(path, &holder, std::chrono::milliseconds(30)).has_value());
  EXPECT_EQ(holder, "pid " + std::to_string(::getpid()));
}

TEST(FileLockTest, AnUnopenablePathIsAnInputErrorNamingIt) {
  try {
    FileLock::TryAcquire("/nonexistent_rdh_dir/run.lock", nullptr);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_rdh_dir/run.lock: cannot be opened"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace rdh::nodes
