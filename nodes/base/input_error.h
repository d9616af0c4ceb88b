#pragma once
// A user's input that cannot be used: a mistake in a configuration, a path that is not what the
// option needs, a run folder whose files are missing, damaged or from another run. Processes
// print one line naming the file and exit 2 (nodes/base/main_guard.h); `detail` keeps the library's
// own message for --verbose.
#include <stdexcept>
#include <string>

namespace rdh::nodes {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what, std::string detail = {})
      : std::runtime_error(what), detail_(std::move(detail)) {}
  const std::string& detail() const { return detail_; }

 private:
  std::string detail_;
};

// A mistake in a configuration file or a --set override.
class ConfigError : public InputError {
 public:
  using InputError::InputError;
};

// A run folder file (config.yaml, log.csv, checkpoint.pt, model.rdhw) that cannot be read.
class RunFolderError : public InputError {
 public:
  using InputError::InputError;
};

// `path` is an existing regular file that this process may read; otherwise ConfigError naming
// `what` (e.g. "--config") and the reason (missing, a directory, not a regular file, unreadable).
void RequireReadableFile(const std::string& path, const std::string& what);
// `path` is an existing directory; otherwise ConfigError naming `what` and the reason.
void RequireDirectory(const std::string& path, const std::string& what);

}  // namespace rdh::nodes
