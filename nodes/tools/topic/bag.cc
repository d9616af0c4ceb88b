// `rdh_topic bag record TOPIC... / -a`, `bag info FILE`, `bag play FILE`: record topics to an
// MCAP file, describe one, play one again, like `ros2 bag` with its mcap storage.
#include <dds/ddsi/ddsi_serdata.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <set>
#include <thread>

#include "nodes/base/input_error.h"
#include "nodes/base/process.h"
#include "nodes/inspect/interfaces.h"
#include "nodes/inspect/mcap.h"
#include "nodes/inspect/raw.h"
#include "nodes/tools/topic/verb.h"

namespace rdh::nodes::topic {
namespace {

using inspect::Endpoint;
using inspect::TopicArg;

class Bag : public Verb {
 public:
  CLI::App* Add(CLI::App& app) override {
    CLI::App* c = app.add_subcommand(
        "bag",
        "record topics to an MCAP file, describe one, play one, like `ros2 bag` (mcap storage)");
    c->require_subcommand(1);
    record_ = c->add_subcommand(
        "record",
        "every sample of the topics, as received (CDR), with the .msg schemas of the project's "
        "types: a file ros2 bag, Foxglove and PlotJuggler open");
    CLI::Option* topics =
        record_->add_option("topics", topics_, "rt/world/state (DDS) or /world/state (ROS 2)");
    record_->add_flag("-a,--all", all_, "every topic that has a publisher when it starts")
        ->excludes(topics);
    record_->callback([this] {
      if (topics_.empty() && !all_) throw CLI::ValidationError("bag record", "name topics or -a");
    });
    record_->add_option("-o,--output", file_, "the file (default: rdh_<date>-<time>.mcap)");
    record_->add_option("--duration", duration_, "stop after this many seconds");
    info_ = c->add_subcommand("info", "the topics, types and message counts of a file");
    info_->add_option("file", file_, "an .mcap file")->required();
    play_ = c->add_subcommand(
        "play", "publish a file's messages again on their topics, spaced as they were recorded");
    play_->add_option("file", file_, "an .mcap file")->required();
    play_->add_option("-r,--rate", rate_, "play this many times faster")
        ->check(CLI::PositiveNumber);
    for (CLI::App* s : {record_, play_}) AddDiscovering(s, d_);
    return c;
  }

  bool UsesDds() const override { return !*info_; }

  int Run(dds::Participant* p) override {
    if (*info_) return Info();
    if (*play_) return Play(*p);
    return Record(*p);
  }

 private:
  // `ros2 bag record -s mcap`: every sample of the topics as received, into one MCAP file, until
  // the duration is up or Ctrl-C.
  int Record(dds::Participant& p) {
    if (file_.empty()) {
      char name[64];
      const std::time_t now = std::time(nullptr);
      std::strftime(name, sizeof name, "rdh_%Y%m%d-%H%M%S.mcap", std::localtime(&now));
      file_ = name;
    }
    std::vector<TopicArg> wanted(topics_.begin(), topics_.end());
    // One discovery for all of them: the whole wait for -a, else until each named one has a
    // writer.
    const std::vector<Endpoint> found =
        all_ ? inspect::Discover(p, d_.wait).endpoints
             : inspect::Discover(p, d_.wait, [&wanted](const std::vector<Endpoint>& all) {
                 return std::all_of(wanted.begin(), wanted.end(), [&all](const TopicArg& arg) {
                   return !inspect::Select(arg, all, /*writers_only=*/true).endpoints.empty();
                 });
               }).endpoints;
    if (all_) {  // every topic with a publisher now (DDS names, so each resolves exactly)
      std::set<std::string> names;
      for (const Endpoint& e : found) {
        // ros_discovery_info is the ROS 2 graph, discovery data that ros2 bag leaves out too.
        if (e.writer && e.topic != dds::kRosDiscoveryTopic) names.insert(e.topic);
      }
      for (const std::string& t : names) wanted.emplace_back(t);
      if (wanted.empty()) throw InputError("bag record -a: no topic has a publisher");
    }
    struct Recorded {
      inspect::Subscription sub;
      std::vector<inspect::OfferedQos> offered;  // its writers' QoS, for the channel's metadata
      uint16_t channel = 0;
      uint32_t sequence = 0;
    };
    std::vector<Recorded> topics;
    std::vector<dds_entity_t> readers;
    for (const TopicArg& arg : wanted) {  // every topic found before the file exists
      const auto [topic, writers] = inspect::Select(arg, found, /*writers_only=*/true);
      if (writers.empty()) inspect::ThrowNotFound(arg, d_.wait, "has no publisher in");
      // The bytes as received, whatever the type.
      Recorded& r = topics.emplace_back();
      r.sub = inspect::ReaderFor(p, topic, writers, {true, ""});
      for (const Endpoint& e : writers) r.offered.push_back(e.qos);
      readers.push_back(r.sub.reader);
    }
    inspect::McapWriter bag(file_);
    for (Recorded& r : topics) {
      r.channel = bag.AddChannel(
          inspect::Ros2TopicName(r.sub.topic), inspect::Ros2TypeName(r.sub.type),
          inspect::Ros2MsgSchema(r.sub.type), inspect::Rosbag2QosProfiles(r.offered));
    }
    std::printf("recording %zu topic(s) to %s (Ctrl-C to stop)\n", topics.size(), file_.c_str());
    std::fflush(stdout);
    uint64_t messages = 0;
    inspect::TakeSerialized(
        readers, duration_, [&](size_t k, const dds_sample_info_t& info, const ddsi_serdata* d) {
          Recorded& r = topics[k];
          bag.Write(r.channel, r.sequence++, static_cast<uint64_t>(dds_time()),
                    static_cast<uint64_t>(info.source_timestamp), inspect::SerializedBytes(d));
          ++messages;
          return true;
        });
    bag.Close();
    std::printf("recorded %llu messages on %zu topic(s) to %s\n",
                static_cast<unsigned long long>(messages), topics.size(), file_.c_str());
    return 0;
  }

  // `ros2 bag play`: a recording's messages published again on their topics, in the file's
  // order, spaced as their publishers wrote them (source timestamps; the receive times bunch up
  // where a take got several) or `rate_` times faster, by raw writers that match the project's
  // readers (reliable and transient-local, so latched readers match too).
  int Play(dds::Participant& p) {
    const inspect::McapFile bag =
        inspect::ReadMcap(file_);  // a bad file fails before anything is published
    const inspect::McapInfo& info = bag.info;
    struct Player {
      dds_entity_t writer;
      std::string topic;
    };
    std::map<uint16_t, Player> writers;  // by channel id
    for (const inspect::McapChannelInfo& ch : info.channels) {
      if (ch.type.empty()) {
        std::fprintf(stderr, "bag play: %s has no type in the file: not played\n",
                     ch.topic.c_str());
        continue;
      }
      // A ROS 2 name goes back to its DDS name; a plain DDS topic was recorded as it is.
      const std::string topic =
          ch.topic.rfind('/', 0) == 0 ? inspect::DdsTopicName(ch.topic) : ch.topic;
      const std::string type = inspect::DdsTypeName(ch.type);
      const dds_entity_t t = inspect::CreateRawTopic(p.handle(), topic, type, false);
      dds::Qos qos(dds::Profile::kRos2Latched, dds::Endpoint::kWriter, 100);
      qos.SetTypeHash(type.c_str());
      writers[ch.id] = {
          dds::Check(dds_create_writer(p.handle(), t, qos.get(), nullptr), "writer on " + topic),
          topic};
    }
    // Discovery first, so that readers already running match before the first sample.
    const double until = MonotonicSeconds() + d_.wait;
    while (MonotonicSeconds() < until && !StopRequested())
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::printf("playing %llu messages on %zu topic(s) from %s at %gx\n",
                static_cast<unsigned long long>(info.messages), writers.size(), file_.c_str(),
                rate_);
    std::fflush(stdout);
    const double start = MonotonicSeconds();
    uint64_t played = 0;
    for (const inspect::McapMessage& m : bag.messages) {
      const auto w = writers.find(m.channel);
      if (w == writers.end()) continue;
      const double due = start + (m.publish_time - info.first_publish_time) / 1e9 / rate_;
      while (MonotonicSeconds() < due && !StopRequested())
        std::this_thread::sleep_for(std::chrono::microseconds(
            std::min<int64_t>(20000, static_cast<int64_t>((due - MonotonicSeconds()) * 1e6) + 1)));
      if (StopRequested()) break;
      dds::Check(inspect::WriteRaw(w->second.writer, bag.Data(m)), "write on " + w->second.topic);
      ++played;
    }
    for (const auto& [id, w] : writers) dds_wait_for_acks(w.writer, DDS_SECS(2));
    std::printf("played %llu messages\n", static_cast<unsigned long long>(played));
    return 0;
  }

  // `ros2 bag info`: what a recording holds, topic by topic.
  int Info() const {
    const inspect::McapInfo info = inspect::ReadMcap(file_).info;
    const double span = (info.last_log_time - info.first_log_time) / 1e9;
    std::printf(
        "Files:             %s\nBag size:          %.1f KiB\nStorage id:        mcap\n"
        "Profile:           %s\nDuration:          %.3fs\nMessages:          %llu\n"
        "Topic information:\n",
        file_.c_str(), std::filesystem::file_size(file_) / 1024.0, info.profile.c_str(), span,
        static_cast<unsigned long long>(info.messages));
    for (const inspect::McapChannelInfo& ch : info.channels) {
      std::printf("  Topic: %s | Type: %s | Count: %llu | Serialization Format: %s | Schema: %s\n",
                  ch.topic.c_str(), ch.type.empty() ? "?" : ch.type.c_str(),
                  static_cast<unsigned long long>(ch.messages), ch.message_encoding.c_str(),
                  ch.schema_encoding.empty() ? "none" : ch.schema_encoding.c_str());
    }
    return 0;
  }

  Discovering d_;
  CLI::App *record_ = nullptr, *info_ = nullptr, *play_ = nullptr;
  std::vector<std::string> topics_;
  bool all_ = false;
  std::string file_;     // record: the file to write; info, play: to read
  double duration_ = 0;  // [s] record: 0 until Ctrl-C
  double rate_ = 1.0;    // play: how many times faster
};

}  // namespace

std::unique_ptr<Verb> MakeBag() { return std::make_unique<Bag>(); }

}  // namespace rdh::nodes::topic
