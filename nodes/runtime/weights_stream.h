#pragma once
// The chunked weights stream: the learner's publisher and the agents' reassembly, which rejects
// anything malformed.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "nodes/dds/dds.h"

namespace rdh::nodes {

// Splits a weights blob into chunks of at most kWeightsChunkBytes (samples around 1-2 MiB or less
// stay fast on loopback; 10 MiB ones overflow socket buffers) and writes them in order, at most
// dds::kWeightsHistory of them.
inline constexpr uint32_t kWeightsChunkBytes = 512 * 1024;
void PublishWeights(const dds::Writer<msg::PolicyWeights>& writer, uint64_t version,
                    const std::string& architecture, const std::vector<uint8_t>& blob);

// Reassembles chunks into complete blobs. Chunks of the version in use are ignored; chunks that
// contradict their version's header (size, count, index) or the expected architecture are
// rejected and counted. A few incomplete versions are kept at a time.
class WeightsAssembler {
 public:
  explicit WeightsAssembler(std::string architecture) : architecture_(std::move(architecture)) {}
  // A complete blob of a version other than `current` (if this chunk completed one).
  struct Complete {
    uint64_t version;
    std::vector<uint8_t> blob;
  };
  std::optional<Complete> Add(const msg::PolicyWeights& chunk, std::optional<uint64_t> current);
  uint64_t rejected() const { return rejected_; }
  // The reason of the last rejection (for the log).
  const std::string& last_error() const { return last_error_; }
  void Reject(const std::string& why);
  // The versions begun and not complete, as "v3: 1 of 3 chunks, ..." (empty if none).
  std::string Pending() const;

 private:
  struct Partial {
    uint32_t num_chunks = 0, total_size = 0;
    std::vector<std::vector<uint8_t>> chunks;
    std::vector<bool> got;
    uint32_t have = 0;
  };
  std::string architecture_;
  std::map<uint64_t, Partial> partial_;
  uint64_t rejected_ = 0;
  std::string last_error_;
};

}  // namespace rdh::nodes
