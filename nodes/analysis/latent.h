#pragma once
// Latent compactness (the paper's appendix C as a number and a picture): how far the
// representation a utility's head reads moves when the world turns, against how far it moves
// between observations. RDHNet's is rotation-invariant by construction (the ratio is at float
// precision); the MLP and HPN utilities have no such property.
#include <array>
#include <string>
#include <vector>

#include "nodes/run/run_config.h"
#include "policy/agent_policy.h"

namespace rdh::nodes {

struct LatentOptions {
  int observations = 20;  // agent 0's observations from greedy episodes, one every 5 steps
  int angles = 36;        // turns of the world about the origin per observation, evenly spaced
};

struct LatentResult {
  int observations = 0, angles = 0, dims = 0;  // dims: width of the representation
  double within = 0;   // mean squared distance of a turned observation's representation to the
                       // mean over its turns (averaged over observations)
  double between = 0;  // mean squared distance of the observations' representations at one angle
                       // to their mean (averaged over angles)
  double ratio = 0;    // sqrt(within / between): 0 for an invariant representation
  // Every point on the first two principal components: [observation, angle, pc1, pc2].
  std::vector<std::array<double, 4>> pca;
};

// The representation is Encoding::hidden, the action-independent part the head combines with
// the action: RDHNet's W m_k + b for every reference (the same references in every turn), HPN's
// merged embedding, and for the MLP utility (whose action enters at its first layer) that layer's
// observation part. Needs a utility (a deterministic actor has no such split: ConfigError).
LatentResult LatentCompactness(const RunConfig& config, policy::AgentPolicy& policy,
                               const LatentOptions& options = {});

// TSV: one header line and one row (observations, angles, dims, within, between, ratio), and the
// PCA points as "observation angle pc1 pc2" lines.
std::string LatentTable(const LatentResult& r);
std::string LatentPoints(const LatentResult& r);

}  // namespace rdh::nodes
