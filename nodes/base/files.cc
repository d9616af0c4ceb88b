#include "nodes/base/files.h"

#include <cerrno>
#include <cstring>
#include <fstream>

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

}  // namespace rdh::nodes
