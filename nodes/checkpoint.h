#pragma once
// The run folder's torch files, shared by the in-process trainer and the DDS learner: checkpoint
// archives (written atomically) and the final model blob.
#include <torch/serialize/archive.h>

#include <filesystem>
#include <string>

#include "policy/agent_policy.h"

namespace rdh::nodes {

void WriteArchive(const std::filesystem::path& path, torch::serialize::OutputArchive& archive);
// Throws std::runtime_error naming the file when there is no checkpoint to resume from.
void ReadArchive(const std::filesystem::path& path, torch::serialize::InputArchive& archive);
// A fresh tensor per read: reading into a defined tensor would try to resize its storage.
torch::Tensor ReadTensor(torch::serialize::InputArchive& archive, const std::string& key);
// The network as a weights blob (policy/weights.h), written atomically.
void WriteModel(const std::filesystem::path& path, const policy::AgentPolicy& policy);

}  // namespace rdh::nodes
