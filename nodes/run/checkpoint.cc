#include "nodes/run/checkpoint.h"

#include <torch/torch.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "nodes/base/input_error.h"
#include "nodes/run/run_folder.h"
#include "policy/weights.h"

namespace rdh::nodes {
namespace {

// The first line of a LibTorch message, without its C++ frames.
std::string Short(const c10::Error& e) {
  std::string m = e.what_without_backtrace();
  const size_t nl = m.find('\n');
  return nl == std::string::npos ? m : m.substr(0, nl);
}

// Why a file that LibTorch could not open is not a checkpoint, from its size and first bytes.
std::string WhyUnreadable(const std::filesystem::path& path) {
  std::error_code ec;
  const uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return "cannot be read";
  if (size == 0) return "is empty (0 bytes)";
  char magic[4] = {};
  std::ifstream in(path, std::ios::binary);
  in.read(magic, 4);
  if (in.gcount() < 4 || std::string(magic, 4) != std::string("PK\x03\x04", 4)) {
    return "is not a checkpoint (not a LibTorch archive)";
  }
  return "is truncated or damaged (" + std::to_string(size) + " bytes; its archive cannot be read)";
}

}  // namespace

void WriteArchive(const std::filesystem::path& path, torch::serialize::OutputArchive& archive) {
  archive.write("checkpoint.format", torch::tensor({kCheckpointFormat}));
  std::ostringstream bytes;
  archive.save_to(bytes);
  WriteFileAtomically(path, bytes.str());
}

void LoadCheckpointFile(const std::filesystem::path& path,
                        const std::function<void(torch::serialize::InputArchive&)>& load) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw RunFolderError(name + ": no checkpoint to resume from");
  if (!std::filesystem::is_regular_file(path, ec))
    throw RunFolderError(name + ": is not a regular file");
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(name);
  } catch (const c10::Error& e) {
    throw RunFolderError(name + ": " + WhyUnreadable(path), Short(e));
  }
  torch::Tensor format;
  if (archive.try_read("checkpoint.format", format) && format.numel() == 1 &&
      format.item<int64_t>() > kCheckpointFormat) {
    throw RunFolderError(name + ": is from a newer checkpoint format (" +
                         std::to_string(format.item<int64_t>()) + "; this build reads up to " +
                         std::to_string(kCheckpointFormat) + ")");
  }
  try {
    load(archive);
  } catch (const c10::Error& e) {
    const std::string m = Short(e);
    const bool missing = m.find("No such serialized") != std::string::npos ||
                         m.find("not found") != std::string::npos;
    throw RunFolderError(name + (missing ? ": lacks a tensor this run needs, so it was written by "
                                           "another algorithm or network"
                                         : ": does not fit this run's networks"),
                         m);
  } catch (const std::invalid_argument& e) {
    throw RunFolderError(name + ": was written for another network or task", e.what());
  }
}

void WriteModel(const std::filesystem::path& path, const policy::AgentPolicy& policy) {
  const std::vector<uint8_t> blob = policy::SaveWeights(policy.module(), policy.Architecture());
  WriteFileAtomically(path, std::string(blob.begin(), blob.end()));
}

std::vector<uint8_t> ReadModelFile(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw RunFolderError(name + ": no such model file");
  if (!std::filesystem::is_regular_file(path, ec))
    throw RunFolderError(name + ": is not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RunFolderError(name + ": cannot be read");
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)),
                              std::istreambuf_iterator<char>());
}

void LoadModel(const std::filesystem::path& path, policy::AgentPolicy& policy) {
  const std::string name = path.string();
  const std::vector<uint8_t> blob = ReadModelFile(path);
  try {
    policy::LoadWeights(policy.module(), policy.Architecture(), blob);
  } catch (const policy::WeightsError& e) {
    throw RunFolderError(name + ": " + e.what());
  }
}

}  // namespace rdh::nodes
