#include "nodes/base/input_error.h"

#include <unistd.h>

#include <filesystem>

namespace rdh::nodes {
namespace fs = std::filesystem;

void RequireReadableFile(const std::string& path, const std::string& what) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (path.empty()) throw ConfigError(what + " is empty: give a file");
  if (!fs::exists(st)) throw ConfigError(what + " " + path + ": no such file");
  if (fs::is_directory(st)) throw ConfigError(what + " " + path + ": is a directory, not a file");
  if (!fs::is_regular_file(st)) throw ConfigError(what + " " + path + ": is not a regular file");
  if (::access(path.c_str(), R_OK) != 0) {
    throw ConfigError(what + " " + path + ": cannot be read (permission denied)");
  }
}

void RequireDirectory(const std::string& path, const std::string& what) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (path.empty()) throw ConfigError(what + " is empty: give a folder");
  if (!fs::exists(st)) throw ConfigError(what + " " + path + ": no such folder");
  if (!fs::is_directory(st)) throw ConfigError(what + " " + path + ": is not a folder");
}

}  // namespace rdh::nodes
