#pragma once
// The run folder's torch files, shared by the in-process trainer and the DDS learner: checkpoint
// archives (written atomically) and the final model blob.
#include <torch/serialize/archive.h>

#include <filesystem>
#include <functional>
#include <string>

#include "policy/agent_policy.h"

namespace rdh::nodes {

// The checkpoint format this build writes (its key "checkpoint.format"; absent = 1). It reads
// every format up to this one: 2 keeps the counters under the TrainingLoop's keys (loop.*), 1
// under the in-process trainer's or the DDS learner's own.
inline constexpr int64_t kCheckpointFormat = 2;

void WriteArchive(const std::filesystem::path& path, torch::serialize::OutputArchive& archive);
// Reads the checkpoint at `path` and hands it to `load`. Every failure, there or in `load`, is one
// RunFolderError naming the file and the reason: no checkpoint, empty, not a checkpoint,
// truncated or damaged, from a newer format, or written for another network or algorithm.
void LoadCheckpointFile(const std::filesystem::path& path,
                        const std::function<void(torch::serialize::InputArchive&)>& load);
// The network as a weights blob (policy/weights.h), written atomically.
void WriteModel(const std::filesystem::path& path, const policy::AgentPolicy& policy);
// The bytes of the weights blob file at `path`; RunFolderError naming it when it is missing, not a
// regular file or unreadable.
std::vector<uint8_t> ReadModelFile(const std::filesystem::path& path);
// Loads the weights blob at `path` into `policy` (a model.rdhw, or any blob file); RunFolderError
// naming the file and the reason (missing, truncated, another network, ...) leaves it untouched.
void LoadModel(const std::filesystem::path& path, policy::AgentPolicy& policy);

}  // namespace rdh::nodes
