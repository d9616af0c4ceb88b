#pragma once
// Network weights as bytes (for DDS and checkpoints) and back. A blob carries the architecture
// text, every named parameter and buffer, and a checksum; loading verifies all of it before
// touching the network, so a mismatched or corrupted blob leaves the current weights as they were.
//
// Layout (little-endian): "RDHW" | u32 format=1 | u32 len, architecture | u32 count |
//   count x (u32 len, name | u8 dtype (0 f32, 1 f64) | u32 ndim | ndim x i64 | raw data) |
//   u64 FNV-1a of every preceding byte.
#include <torch/nn/module.h>

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace rdh::policy {

class WeightsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::vector<uint8_t> SaveWeights(const torch::nn::Module& net, const std::string& architecture);

// Throws WeightsError (network untouched) on a truncated or corrupted blob, another architecture,
// a missing/extra/reshaped tensor, or a non-finite value.
void LoadWeights(torch::nn::Module& net, const std::string& architecture,
                 std::span<const uint8_t> blob);

// The architecture text a blob declares (after checking its header and checksum).
std::string BlobArchitecture(std::span<const uint8_t> blob);

}  // namespace rdh::policy
