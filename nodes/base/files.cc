#include "nodes/base/files.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <thread>

#include "nodes/base/input_error.h"

namespace rdh::nodes {

void WriteFileAtomically(const std::filesystem::path& path, const std::string& bytes) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (out) out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) {
      throw InputError(path.string() + ": cannot be written (" + std::strerror(errno) + ")");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw InputError(path.string() + ": cannot be written (" + ec.message() + ")");
}

std::optional<FileLock> FileLock::TryAcquire(const std::filesystem::path& path, std::string* holder,
                                             std::chrono::milliseconds patience) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(path.string() + ": cannot be opened (" + std::strerror(errno) + ")");
  const auto give_up = std::chrono::steady_clock::now() + patience;
  int locked = ::flock(fd, LOCK_EX | LOCK_NB);
  while (locked != 0 && errno == EWOULDBLOCK && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    locked = ::flock(fd, LOCK_EX | LOCK_NB);
  }
  if (locked != 0) {
    const int err = errno;
    if (err != EWOULDBLOCK) {
      ::close(fd);
      throw InputError(path.string() + ": cannot be locked (" + std::strerror(err) + ")");
    }
    if (holder) {
      char text[64] = {};
      const ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
      holder->assign(text, n > 0 ? static_cast<size_t>(n) : 0);
      while (!holder->empty() && (holder->back() == '\n' || holder->back() == ' '))
        holder->pop_back();
      if (holder->empty()) *holder = "another process";
    }
    ::close(fd);
    return std::nullopt;
  }
  const std::string text = "pid " + std::to_string(::getpid()) + "\n";
  // The text only names the holder in a refusal; the lock holds whether or not it is written.
  [[maybe_unused]] const bool named =
      ::ftruncate(fd, 0) == 0 &&
      ::pwrite(fd, text.data(), text.size(), 0) == static_cast<ssize_t>(text.size());
  return FileLock(fd);
}

FileLock& FileLock::operator=(FileLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

FileLock::~FileLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the last descriptor releases the lock
}

}  // namespace rdh::nodes
