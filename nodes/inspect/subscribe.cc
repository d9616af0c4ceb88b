#include "nodes/inspect/subscribe.h"

#include <dds/ddsi/ddsi_serdata.h>

#include <algorithm>
#include <chrono>

#include "nodes/base/process.h"
#include "nodes/inspect/raw.h"

namespace rdh::nodes::inspect {

dds::Profile ReaderProfile(const std::vector<Endpoint>& writers, const std::string& reliability) {
  const bool latched = std::all_of(writers.begin(), writers.end(), [](const Endpoint& e) {
    return e.qos.transient_local && e.qos.reliable;
  });
  const bool reliable = reliability.empty() ? latched : reliability == "reliable";
  // Transient-local (the last sample of a latched topic) needs a reliable reader.
  if (!reliable) return dds::Profile::kSensorData;
  return latched ? dds::Profile::kRos2Latched : dds::Profile::kRos2Default;
}

Subscription ReaderFor(dds::Participant& p, const std::string& topic,
                       const std::vector<Endpoint>& writers, const ReaderChoice& choice) {
  Subscription sub;
  sub.topic = topic;
  sub.type = writers.at(0).type;
  const auto it = KnownTypes().find(sub.type);
  if (it != KnownTypes().end() && !choice.raw) sub.known = &it->second;
  dds::Qos qos(ReaderProfile(writers, choice.reliability), dds::Endpoint::kReader, 1000);
  qos.SetTypeHash(sub.type.c_str());
  const dds_entity_t t = sub.known != nullptr
                             ? p.Topic(sub.known->descriptor, topic)
                             : CreateRawTopic(p.handle(), topic, sub.type, writers[0].keyed);
  sub.reader =
      dds::Check(dds_create_reader(p.handle(), t, qos.get(), nullptr), "reader on " + topic);
  return sub;
}

void TakeSerialized(std::span<const dds_entity_t> readers, double duration, const EachSample& each,
                    const std::function<void()>& round) {
  const double start = MonotonicSeconds();
  const auto time_up = [&] {
    return StopRequested() || (duration > 0 && MonotonicSeconds() - start >= duration);
  };
  dds::WaitSet arrivals;
  for (const dds_entity_t r : readers) arrivals.Attach(r);
  ddsi_serdata* buf[64];
  dds_sample_info_t info[64];
  bool more = true;
  while (more && !time_up()) {
    bool any = false;
    for (size_t k = 0; k < readers.size(); ++k) {
      const dds_return_t n = dds::Check(dds_takecdr(readers[k], buf, 64, info, 0), "take");
      for (int i = 0; i < n; ++i) {
        if (more && info[i].valid_data) more = each(k, info[i], buf[i]);
        ddsi_serdata_unref(buf[i]);
      }
      any = any || n > 0;
    }
    if (round) round();
    if (!any) arrivals.Wait(std::chrono::milliseconds(50));
  }
}

}  // namespace rdh::nodes::inspect
