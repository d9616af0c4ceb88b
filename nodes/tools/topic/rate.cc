// `rdh_topic hz / bw / delay TOPIC`: the publishing rate (from the samples' source timestamps),
// the bandwidth (serialized bytes per second) and each sample's age on arrival, of any type.
#include <dds/ddsi/ddsi_serdata.h>

#include <cstdio>

#include "nodes/base/process.h"
#include "nodes/inspect/window.h"
#include "nodes/tools/topic/verb.h"

namespace rdh::nodes::topic {
namespace {

using inspect::Measure;

class Rate : public Verb {
 public:
  explicit Rate(Measure measure) : measure_(measure) {}

  CLI::App* Add(CLI::App& app) override {
    CLI::App* c = measure_ == Measure::kRate ? app.add_subcommand("hz", "measure a topic's rate")
                  : measure_ == Measure::kBandwidth
                      ? app.add_subcommand("bw", "measure a topic's bandwidth")
                      : app.add_subcommand("delay",
                                           "measure each sample's age on arrival (from its "
                                           "source timestamp: the publisher's clock must "
                                           "agree with this host's, as on one host or with "
                                           "NTP/PTP)");
    c->add_option("--window", window_, "samples in the window")->check(CLI::Range(2, 1000000));
    AddReading(c, r_);
    AddDiscovering(c, d_);
    return c;
  }

  // Prints the window's figures once a second, or "no new messages" when none arrived since the
  // last print (a publisher that stopped shows no stale rate).
  int Run(dds::Participant* p) override {
    const dds_entity_t reader = SubscribeTo(*p, r_, d_, /*raw=*/false).reader;
    inspect::ArrivalWindow window(static_cast<size_t>(window_));
    double last_print = MonotonicSeconds();
    uint64_t taken = 0, taken_at_print = 0;
    inspect::TakeSerialized(
        {&reader, 1}, r_.duration,
        [&](size_t, const dds_sample_info_t& info, const ddsi_serdata* d) {
          const double stamp = static_cast<double>(info.source_timestamp) / 1e9;
          window.Add({stamp, ddsi_serdata_size(d), static_cast<double>(dds_time()) / 1e9 - stamp});
          ++taken;
          return true;
        },
        [&] {
          const double now = MonotonicSeconds();
          if (now - last_print < 1.0) return;
          last_print = now;
          const bool fresh = taken > taken_at_print;
          taken_at_print = taken;
          const std::string text = fresh ? window.Text(measure_) : "";
          std::printf("%s", text.empty() ? "no new messages\n" : text.c_str());
          std::fflush(stdout);
        });
    return 0;
  }

 private:
  Measure measure_;
  Discovering d_;
  Reading r_;
  int window_ = 10000;
};

}  // namespace

std::unique_ptr<Verb> MakeRate(inspect::Measure measure) { return std::make_unique<Rate>(measure); }

}  // namespace rdh::nodes::topic
