#pragma once
// Reading any topic as rdh_topic does: a reader whose QoS matches what the topic's writers offer,
// decoding the project's types and keeping any other type's samples as their bytes, and the take
// loop of echo, hz, bw, delay and bag record.
#include <dds/dds.h>

#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "nodes/dds/dds.h"
#include "nodes/inspect/discovery.h"
#include "nodes/inspect/samples.h"

struct ddsi_serdata;

namespace rdh::nodes::inspect {

// A reader on a topic, and what it reads: one of the project's types (decoded), or any other
// type's serialized bytes (`known` null).
struct Subscription {
  dds_entity_t reader = 0;
  const KnownType* known = nullptr;
  std::string topic, type;
};

// How a reader is made: `raw` keeps even the project's types as bytes; `reliability` is
// "reliable", "best_effort" or "" (what the writers offer).
struct ReaderChoice {
  bool raw = false;
  std::string reliability;
};

// The reader's profile for `writers`: reliable and transient-local when they all are (so echo of
// a latched topic shows its last sample), reliable or best-effort as chosen otherwise. Readers
// keep the newest 1000 samples.
dds::Profile ReaderProfile(const std::vector<Endpoint>& writers, const std::string& reliability);

// A reader on `topic` for `writers`, its writers (at least one).
Subscription ReaderFor(dds::Participant& p, const std::string& topic,
                       const std::vector<Endpoint>& writers, const ReaderChoice& choice);

// Every valid sample's serialized form, each reader's 64 at a time in turn, given to `each` with
// the reader's index in `readers`, until `duration` seconds (0: no limit), Ctrl-C, or `each`
// returns false. `round` runs after every round of takes, and at least every 50 ms; when every
// reader was empty the loop sleeps until a sample arrives, so a sample is taken as soon as it is
// there (delay measures its age at that moment).
using EachSample = std::function<bool(size_t, const dds_sample_info_t&, const ddsi_serdata*)>;
void TakeSerialized(std::span<const dds_entity_t> readers, double duration, const EachSample& each,
                    const std::function<void()>& round = {});

}  // namespace rdh::nodes::inspect
