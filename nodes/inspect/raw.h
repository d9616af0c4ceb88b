#pragma once
// Samples of any type as their serialized bytes: a Cyclone sertype that keeps what arrives
// verbatim (the CDR stream with its 4-byte encapsulation header) and never decodes it. With it,
// hz, bw and `echo --raw` read topics whose type the project does not know: a ROS 2 node's
// rt/rosout, another vendor's sensor topic. Type matching is by type name, as between vendors
// that do not exchange XTypes type objects.
#include <dds/dds.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "nodes/dds/dds.h"

struct ddsi_serdata;

namespace rdh::nodes::inspect {

// A topic `name` of type `type_name` on `participant` whose readers deliver raw bytes: read them
// with dds_takecdr and SerializedBytes. `keyed` as the writers' type (readers and writers match
// only when both have a key or neither has); a keyed type's instances are not told apart.
// Throws std::runtime_error naming the topic on failure.
dds_entity_t CreateRawTopic(dds_entity_t participant, const std::string& name,
                            const std::string& type_name, bool keyed);

// A writer of raw samples on `topic` (a DDS name) of type `type_name` (a DDS type name), with a
// QoS of `profile` and history `depth`, matching readers by type name as CreateRawTopic's do:
// what bag play and the bridge's client publishing write through. Throws naming the topic.
dds_entity_t CreateRawWriter(dds::Participant& p, const std::string& topic,
                             const std::string& type_name, dds::Profile profile, int depth);

// Writes `bytes` (a serialized sample, encapsulation header included, as SerializedBytes gives
// them) with a writer on a raw topic. Returns what dds_write returns.
dds_return_t WriteRaw(dds_entity_t writer, std::span<const uint8_t> bytes);

// The serialized form of any sample (this sertype's or a typed one's), header included.
std::vector<uint8_t> SerializedBytes(const ddsi_serdata* d);

// The encapsulation named by a stream's first two bytes (CDR_LE, PL_CDR2_BE, ...), "?" if none.
std::string EncapsulationName(const std::vector<uint8_t>& bytes);

// `echo --raw`'s text of one sample: type, size, encapsulation and a hex dump (offset, 16 bytes,
// their printable ASCII) of at most `max_bytes` bytes (0: all), YAML-readable.
std::string PrintRaw(const std::string& type_name, const std::vector<uint8_t>& bytes,
                     size_t max_bytes);

}  // namespace rdh::nodes::inspect
