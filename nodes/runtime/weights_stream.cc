#include "nodes/runtime/weights_stream.h"

#include <algorithm>
#include <stdexcept>

namespace rdh::nodes {

void PublishWeights(const dds::Writer<msg::PolicyWeights>& writer, uint64_t version,
                    const std::string& architecture, const std::vector<uint8_t>& blob) {
  const uint32_t total = static_cast<uint32_t>(blob.size());
  const uint32_t n = std::max<uint32_t>(1, (total + kWeightsChunkBytes - 1) / kWeightsChunkBytes);
  if (n > static_cast<uint32_t>(dds::kWeightsHistory)) {
    throw std::invalid_argument("a weights blob of " + std::to_string(total) + " bytes needs " +
                                std::to_string(n) + " chunks; the weights topic holds at most " +
                                std::to_string(dds::kWeightsHistory));
  }
  for (uint32_t c = 0; c < n; ++c) {
    msg::PolicyWeights m{};
    m.version = version;
    m.architecture = const_cast<char*>(architecture.c_str());
    m.chunk = c;
    m.num_chunks = n;
    m.total_size = total;
    const uint32_t begin = c * kWeightsChunkBytes;
    const uint32_t len = std::min(kWeightsChunkBytes, total - begin);
    m.data._buffer = const_cast<uint8_t*>(blob.data() + begin);
    m.data._length = m.data._maximum = len;
    m.data._release = false;
    writer.Write(m);
  }
}

void WeightsAssembler::Reject(const std::string& why) {
  ++rejected_;
  last_error_ = why;
}

std::optional<WeightsAssembler::Complete> WeightsAssembler::Add(const msg::PolicyWeights& m,
                                                                std::optional<uint64_t> current) {
  // The version in use: nothing to do. Any other version is taken, older ones too: a learner
  // restarted from its checkpoint publishes the checkpoint's (lower) version, and that is the
  // network it trains from now on.
  if (current && m.version == *current) return std::nullopt;
  if (!m.architecture || architecture_ != m.architecture) {
    Reject("weights v" + std::to_string(m.version) + " for another network: '" +
           std::string(m.architecture ? m.architecture : "") + "'");
    return std::nullopt;
  }
  const uint64_t max_chunks =
      (m.total_size + uint64_t{kWeightsChunkBytes} - 1) / kWeightsChunkBytes;
  const bool shape_ok = m.num_chunks >= 1 && m.num_chunks == std::max<uint64_t>(1, max_chunks) &&
                        m.chunk < m.num_chunks;
  const uint32_t expected_len =
      shape_ok ? std::min(kWeightsChunkBytes, m.total_size - m.chunk * kWeightsChunkBytes) : 0;
  if (!shape_ok || m.data._length != expected_len) {
    Reject("weights v" + std::to_string(m.version) + " chunk " + std::to_string(m.chunk) + "/" +
           std::to_string(m.num_chunks) + " of " + std::to_string(m.data._length) +
           " bytes does not fit a " + std::to_string(m.total_size) + "-byte blob");
    return std::nullopt;
  }
  Partial& p = partial_[m.version];
  if (p.chunks.empty()) {
    p.num_chunks = m.num_chunks;
    p.total_size = m.total_size;
    p.chunks.resize(m.num_chunks);
    p.got.assign(m.num_chunks, false);
  } else if (p.num_chunks != m.num_chunks || p.total_size != m.total_size) {
    Reject("weights v" + std::to_string(m.version) + ": chunks disagree on the blob size");
    partial_.erase(m.version);
    return std::nullopt;
  }
  if (!p.got[m.chunk]) {
    p.got[m.chunk] = true;
    ++p.have;
  }
  p.chunks[m.chunk].assign(m.data._buffer, m.data._buffer + m.data._length);
  if (p.have < p.num_chunks) {
    // Keep a bounded number of incomplete versions (the newest few).
    while (partial_.size() > 4) partial_.erase(partial_.begin());
    return std::nullopt;
  }
  Complete done{m.version, {}};
  done.blob.reserve(p.total_size);
  for (auto& c : p.chunks) done.blob.insert(done.blob.end(), c.begin(), c.end());
  partial_.erase(m.version);
  return done;
}

std::string WeightsAssembler::Pending() const {
  std::string out;
  for (const auto& [version, p] : partial_) {
    if (!out.empty()) out += ", ";
    out.append("v").append(std::to_string(version)).append(": ").append(std::to_string(p.have));
    out.append(" of ").append(std::to_string(p.num_chunks)).append(" chunks");
  }
  return out;
}

}  // namespace rdh::nodes
