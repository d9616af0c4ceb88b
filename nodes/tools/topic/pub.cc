// `rdh_topic pub TOPIC VALUES`: publish an agent's observation or action written as YAML, like
// `ros2 topic pub`.
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cstdio>
#include <optional>
#include <thread>

#include "nodes/base/input_error.h"
#include "nodes/base/process.h"
#include "nodes/inspect/samples.h"
#include "nodes/tools/topic/verb.h"

namespace rdh::nodes::topic {
namespace {

class Pub : public Verb {
 public:
  CLI::App* Add(CLI::App& app) override {
    CLI::App* c = app.add_subcommand(
        "pub", "publish an agent's observation or action given as YAML, like `ros2 topic pub`");
    c->add_option("-r,--rate", rate_, "samples per second")->check(CLI::PositiveNumber);
    c->add_option("-t,--times", count_, "stop after this many samples");
    c->add_flag("-1,--once", once_, "publish one sample, wait for a subscriber's ack, exit");
    AddTopic(c, topic_);
    c->add_option("values", values_,
                  "the sample, e.g. '{agent: 0, test: true, others: [{kind: 1, x: 0.5}]}' "
                  "(missing fields are 0)")
        ->required();
    AddDiscovering(c, d_);
    return c;
  }

  // The sample is parsed (and refused) before any DDS entity exists.
  void Prepare() override {
    if (once_) count_ = 1;
    dds_topic_ = inspect::DdsTopicName(topic_);
    YAML::Node node;
    try {
      node = YAML::Load(values_);
    } catch (const YAML::Exception& e) {
      throw InputError("pub: VALUES is not YAML ('" + values_ + "'): " + e.msg);
    }
    const auto ends = [&](const std::string& tail) {
      return dds_topic_.size() > tail.size() &&
             dds_topic_.compare(dds_topic_.size() - tail.size(), tail.size(), tail) == 0;
    };
    if (ends("/observation")) {
      observation_ = inspect::ParseObservation(node);
    } else if (ends("/action")) {
      action_ = inspect::ParseAction(node);
    } else {
      throw InputError("pub: " + dds_topic_ +
                       ": pub writes agents' observations (rt/agent_<i>/observation) and actions "
                       "(rt/agent_<i>/action)");
    }
  }

  int Run(dds::Participant* p) override {
    if (observation_) return Publish(*p, observation_->Bind());
    return Publish(*p, *action_);
  }

 private:
  // Writes `sample` with the project's QoS for the topic, once (after a reader matched, and until
  // it acknowledged) or at the rate until stopped.
  template <typename T>
  int Publish(dds::Participant& p, const T& sample) {
    const dds::Writer<T> writer = [&] {
      try {
        return dds::Writer<T>(p, dds_topic_, dds::Profile::kLockstep);
      } catch (const dds::DdsError& e) {
        if (std::string(e.what()).find("Not Allowed By Security") == std::string::npos) throw;
        throw dds::DdsError(
            std::string(e.what()) +
            " (with DDS Security rdh_topic is the viewer, /rdh/viewer, which writes nothing; "
            "ROS_SECURITY_ENCLAVE_OVERRIDE=/rdh/sim lets it write observations, "
            "/rdh/agent_<i> agent i's action)");
      }
    }();
    const double start = MonotonicSeconds();
    while (writer.Matched() == 0 && MonotonicSeconds() - start < d_.wait && !StopRequested())
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (writer.Matched() == 0) {
      std::fprintf(stderr, "pub: no subscriber of %s matched in %.1f s; publishing anyway\n",
                   dds_topic_.c_str(), d_.wait);
    }
    for (int sent = 0; !StopRequested();) {
      writer.Write(sample);
      std::printf("publishing #%d: %s\n", ++sent, values_.c_str());
      std::fflush(stdout);
      if (count_ > 0 && sent >= count_) break;
      const double next = start + sent / rate_;
      while (MonotonicSeconds() < next && !StopRequested())
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    dds_wait_for_acks(writer.handle(), DDS_SECS(2));  // a reliable reader has it before we leave
    return 0;
  }

  Discovering d_;
  std::string topic_, dds_topic_, values_;
  double rate_ = 1.0;  // [Hz]
  int count_ = 0;      // 0: until Ctrl-C
  bool once_ = false;
  std::optional<inspect::ObservationSample> observation_;
  std::optional<msg::Action> action_;
};

}  // namespace

std::unique_ptr<Verb> MakePub() { return std::make_unique<Pub>(); }

}  // namespace rdh::nodes::topic
