#pragma once
// For the tests that write one sample with the project's typed writer and read its bytes
// through a raw topic (nodes/inspect/raw.h): waiting for the match, and taking the bytes.
#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>

#include <chrono>
#include <cstdint>
#include <thread>
#include <vector>

#include "nodes/inspect/raw.h"

namespace rdh::nodes::inspect {

// The number of readers `writer` matched within 5 s.
inline uint32_t AwaitMatch(dds_entity_t writer) {
  dds_publication_matched_status_t matched{};
  for (int i = 0; i < 500 && matched.current_count == 0; ++i) {
    dds_get_publication_matched_status(writer, &matched);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return matched.current_count;
}

// The serialized bytes of the first valid sample `reader` (on a raw topic) gets within 5 s;
// empty if none.
inline std::vector<uint8_t> TakeRawBytes(dds_entity_t reader) {
  std::vector<uint8_t> bytes;
  for (int i = 0; i < 500 && bytes.empty(); ++i) {
    ddsi_serdata* d = nullptr;
    dds_sample_info_t info;
    if (dds_takecdr(reader, &d, 1, &info, 0) == 1) {
      if (info.valid_data) bytes = SerializedBytes(d);
      ddsi_serdata_unref(d);
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  return bytes;
}

}  // namespace rdh::nodes::inspect
