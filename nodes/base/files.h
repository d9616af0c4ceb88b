#pragma once
// Every file the project writes goes through here: a reader (a resumed run, rdh_report, a browser
// polling an SVG) never sees half a file, and a file that cannot be written is an input error
// naming it (exit 2).
#include <chrono>
#include <filesystem>
#include <optional>
#include <string>

namespace rdh::nodes {

// Writes `bytes` to `path` atomically (a temporary file in the same folder, then rename);
// InputError naming the path when it cannot be written.
void WriteFileAtomically(const std::filesystem::path& path, const std::string& bytes);

// An exclusive advisory lock (flock(2)) on a file, held until it is destroyed. The kernel drops it
// when its process ends, however it ends, so a crash leaves no stale lock behind; flock(1) sees
// the same lock (`flock -n FILE true` fails while it is held).
class FileLock {
 public:
  // The lock on `path` (created if missing; this process's pid is written into it), or nullopt
  // when another holder still has it after `patience` (tried again every 10 ms, so that a probe
  // holding it for an instant, `flock -n FILE true`, is waited out), with `holder` set to what
  // that holder wrote ("pid 1234"). The descriptor is close-on-exec: a child process never
  // inherits the lock. InputError naming the path when the file cannot be opened.
  static std::optional<FileLock> TryAcquire(const std::filesystem::path& path, std::string* holder,
                                            std::chrono::milliseconds patience = {});

  FileLock(FileLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  FileLock& operator=(FileLock&& other) noexcept;
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;
  ~FileLock();

 private:
  explicit FileLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace rdh::nodes
