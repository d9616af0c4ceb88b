#include "nodes/checkpoint.h"

#include <torch/torch.h>

#include <sstream>
#include <stdexcept>

#include "nodes/run_folder.h"
#include "policy/weights.h"

namespace rdh::nodes {

void WriteArchive(const std::filesystem::path& path, torch::serialize::OutputArchive& archive) {
  std::ostringstream bytes;
  archive.save_to(bytes);
  WriteFileAtomically(path, bytes.str());
}

void ReadArchive(const std::filesystem::path& path, torch::serialize::InputArchive& archive) {
  if (!std::filesystem::exists(path)) {
    throw std::runtime_error(path.string() + ": no checkpoint to resume from");
  }
  archive.load_from(path.string());
}

torch::Tensor ReadTensor(torch::serialize::InputArchive& archive, const std::string& key) {
  torch::Tensor t;
  archive.read(key, t);
  return t;
}

void WriteModel(const std::filesystem::path& path, const policy::AgentPolicy& policy) {
  const std::vector<uint8_t> blob = policy::SaveWeights(policy.module(), policy.Architecture());
  WriteFileAtomically(path, std::string(blob.begin(), blob.end()));
}

}  // namespace rdh::nodes
