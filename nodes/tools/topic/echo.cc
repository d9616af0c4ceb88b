// `rdh_topic echo TOPIC`: print samples of the project's types readably (any other type, or
// --raw: its serialized bytes), a field of them or each as a CSV line.
#include <dds/ddsi/ddsi_serdata.h>

#include <cstdio>

#include "nodes/base/input_error.h"
#include "nodes/inspect/raw.h"
#include "nodes/inspect/text.h"
#include "nodes/tools/topic/verb.h"

namespace rdh::nodes::topic {
namespace {

class Echo : public Verb {
 public:
  CLI::App* Add(CLI::App& app) override {
    CLI::App* c = app.add_subcommand("echo", "print a topic's samples");
    c->add_option("-n,--count", count_, "stop after this many samples");
    c->add_flag("--once", once_, "print one sample and exit (-n 1)");
    c->add_flag("--full", full_, "print every value of long sequences (--raw: every byte)");
    CLI::Option* raw = c->add_flag(
        "--raw", raw_,
        "print the serialized bytes (CDR, as hex), as for a type rdh_topic does not know");
    c->add_option("--field", field_, "print only this top-level field, e.g. step")->excludes(raw);
    c->add_flag("--csv", csv_,
                "print each sample as one line of comma-separated values (every value, in "
                "order; like ros2 topic echo --csv)")
        ->excludes(raw);
    AddReading(c, r_);
    AddDiscovering(c, d_);
    return c;
  }

  int Run(dds::Participant* p) override {
    if (once_) count_ = 1;
    const inspect::Subscription sub = SubscribeTo(*p, r_, d_, raw_);
    if (sub.known == nullptr && (!field_.empty() || csv_)) {
      throw InputError(std::string("echo ") + (csv_ ? "--csv" : "--field") + ": " + sub.topic +
                       " is shown as raw bytes (type " + sub.type + ", not one of rdhnet's), " +
                       (csv_ ? "which have no values to list" : "which have no fields"));
    }
    int shown = 0;
    inspect::TakeSerialized(
        {&sub.reader, 1}, r_.duration,
        [&](size_t, const dds_sample_info_t&, const ddsi_serdata* d) {
          std::printf("%s%s", Print(sub, d).c_str(), csv_ ? "" : "---\n");
          return count_ == 0 || ++shown < count_;
        },
        [] { std::fflush(stdout); });
    return 0;
  }

 private:
  // One sample as text: decoded, or a type rdh_topic cannot decode (or --raw) as its bytes.
  std::string Print(const inspect::Subscription& sub, const ddsi_serdata* d) const {
    if (sub.known == nullptr)
      return inspect::PrintRaw(sub.type, inspect::SerializedBytes(d), full_ ? 0 : 256);
    const dds_topic_descriptor_t* desc = sub.known->descriptor;
    void* sample = dds_alloc(desc->m_size);  // zeroed, as deserializing into it expects
    const bool ok = ddsi_serdata_to_sample(d, sample, nullptr, nullptr);
    std::string text = ok ? sub.known->print(sample, full_ || csv_)
                          : "# a sample that does not deserialize as " + sub.type + "\n";
    dds_sample_free(sample, desc, DDS_FREE_ALL);
    if (!field_.empty()) text = inspect::FieldOf(text, field_);
    return ok && csv_ ? inspect::CsvLine(text) : text;
  }

  Discovering d_;
  Reading r_;
  int count_ = 0;  // 0: unlimited
  bool once_ = false, full_ = false, raw_ = false, csv_ = false;
  std::string field_;
};

}  // namespace

std::unique_ptr<Verb> MakeEcho() { return std::make_unique<Echo>(); }

}  // namespace rdh::nodes::topic
