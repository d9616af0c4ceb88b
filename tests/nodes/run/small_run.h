#pragma once
// The run the learn-loop tests train: cn3 with the MLP utility, batches of 2 episodes and a
// buffer of 8, so that a gradient step and a checkpoint come within a few episodes.
#include <cstdint>
#include <string>

#include "nodes/run/run_config.h"

namespace rdh::nodes {

inline RunConfig SmallRun(int64_t checkpoint_interval) {
  return LoadRunConfig(
      RDH_SOURCE_DIR "/config/cn3.yaml",
      {"policy.network=mlp", "learner.batch_size=2", "learner.buffer_size=8",
       "learner.checkpoint_interval=" + std::to_string(checkpoint_interval), "seed=5"});
}

}  // namespace rdh::nodes
