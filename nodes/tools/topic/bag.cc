// `rdh_topic bag record TOPIC... / -a`, `bag info FILE`, `bag play FILE`, `bag recover FILE`:
// record topics to an MCAP file, describe one, play one again, like `ros2 bag` with its mcap
// storage, and save what a recording cut short holds.
#include <dds/ddsi/ddsi_serdata.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <deque>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <thread>

#include "nodes/base/input_error.h"
#include "nodes/base/process.h"
#include "nodes/inspect/interfaces.h"
#include "nodes/inspect/mcap.h"
#include "nodes/inspect/raw.h"
#include "nodes/inspect/scene.h"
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
        "types, into an indexed, compressed MCAP file that ros2 bag, Foxglove and PlotJuggler "
        "open");
    CLI::Option* topics = record_->add_option(
        "topics", topics_,
        "rt/world/state (DDS) or /world/state (ROS 2); one with no publisher yet is waited for "
        "(up to --wait when given)");
    CLI::Option* all = record_->add_flag(
        "-a,--all", all_, "every topic that has a publisher, and those that appear later");
    all->excludes(topics);
    record_->callback([this] {
      if (topics_.empty() && !all_) throw CLI::ValidationError("bag record", "name topics or -a");
    });
    record_
        ->add_option("-x,--exclude", exclude_,
                     "with -a: leave out the topics this regular expression finds in their "
                     "ROS 2 or DDS name (e.g. policy_weights)")
        ->needs(all);
    record_->add_flag("--scene", scene_,
                      "also record each world state as a 3-D scene on <ns>/world/scene "
                      "(visualization_msgs/msg/MarkerArray, as the bridge offers it), which "
                      "Foxglove's and RViz's 3D panels draw");
    record_->add_option("-o,--output", file_, "the file (default: rdh_<date>-<time>.mcap)");
    record_->add_option("--duration", duration_, "stop after this many seconds");
    record_->add_option("--compression", compression_, "of each chunk: zstd, lz4 or none")
        ->capture_default_str();
    record_
        ->add_option("--chunk-size", chunk_size_,
                     "uncompressed bytes per chunk (a chunk is also written after 1 s: what a "
                     "killed recording loses)")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    info_ = c->add_subcommand(
        "info",
        "the topics, types and message counts of a file (from its summary when it has one)");
    info_->add_option("file", file_, "an .mcap file")->required();
    play_ = c->add_subcommand(
        "play", "publish a file's messages again on their topics, spaced as they were recorded");
    play_->add_option("file", file_, "an .mcap file")->required();
    play_->add_option("-r,--rate", rate_, "play this many times faster")
        ->check(CLI::PositiveNumber);
    recover_ = c->add_subcommand(
        "recover",
        "write the complete messages of a file that was cut short (a recording killed, a full "
        "disk), or of an unindexed one, to a new indexed file");
    recover_->add_option("file", file_, "an .mcap file")->required();
    recover_->add_option("-o,--output", output_, "the new file (default: FILE.recovered.mcap)");
    recover_->add_option("--compression", compression_, "of each chunk: zstd, lz4 or none")
        ->capture_default_str();
    for (CLI::App* s : {record_, play_}) AddDiscovering(s, d_);
    return c;
  }

  void Prepare() override {
    inspect::ParseMcapCompression(compression_);  // a bad name fails before anything starts
    filter_ = inspect::TopicFilter("bag record --exclude", exclude_);
  }

  bool UsesDds() const override { return !*info_ && !*recover_; }

  int Run(dds::Participant* p) override {
    if (*info_) return Info();
    if (*recover_) return Recover();
    if (*play_) return Play(*p);
    return Record(*p);
  }

 private:
  // `ros2 bag record -s mcap`: every sample of the topics as received, into one MCAP file, until
  // the duration is up or Ctrl-C. Topics that appear later are added as they are discovered
  // (every second): any with -a, the named ones not found yet.
  int Record(dds::Participant& p) {
    if (file_.empty()) {
      char name[64];
      const std::time_t now = std::time(nullptr);
      std::strftime(name, sizeof name, "rdh_%Y%m%d-%H%M%S.mcap", std::localtime(&now));
      file_ = name;
    }
    const std::vector<TopicArg> wanted(topics_.begin(), topics_.end());
    // The first discovery: the whole wait for -a, else until each named one has a writer.
    const std::vector<Endpoint> found =
        all_ ? inspect::Discover(p, d_.wait).endpoints
             : inspect::Discover(p, d_.wait, [&wanted](const std::vector<Endpoint>& all) {
                 return std::all_of(wanted.begin(), wanted.end(), [&all](const TopicArg& arg) {
                   return !inspect::Select(arg, all, /*writers_only=*/true).endpoints.empty();
                 });
               }).endpoints;
    inspect::McapWriterOptions options;
    options.compression = inspect::ParseMcapCompression(compression_);
    options.chunk_size = chunk_size_;
    inspect::McapWriter bag(file_, options);
    struct Recorded {
      inspect::Subscription sub;
      uint16_t channel = 0;
      uint32_t sequence = 0;
      std::optional<uint16_t> scene;  // with --scene, for a world state topic
    };
    std::deque<Recorded> topics;  // stable: the take loop holds indexes into it
    std::vector<dds_entity_t> readers;
    std::set<std::string> recorded;  // DDS names
    std::vector<bool> named(wanted.size(), false);
    const auto add = [&](const std::string& topic, const std::vector<Endpoint>& writers) {
      Recorded& r = topics.emplace_back();
      r.sub = inspect::ReaderFor(p, topic, writers, {true, ""});  // the bytes, whatever the type
      std::vector<inspect::OfferedQos> offered;  // its writers' QoS, for the channel's metadata
      for (const Endpoint& e : writers) offered.push_back(e.qos);
      r.channel =
          bag.AddChannel(inspect::Ros2TopicName(r.sub.topic), inspect::Ros2TypeName(r.sub.type),
                         inspect::Ros2MsgSchema(r.sub.type), inspect::Rosbag2QosProfiles(offered));
      if (scene_ && inspect::InterfaceName(r.sub.type) == "WorldState") {
        r.scene = bag.AddChannel(inspect::Ros2TopicName(inspect::SceneTopic(r.sub.topic)),
                                 inspect::kSceneType, inspect::SceneSchema(),
                                 inspect::Rosbag2QosProfiles(offered));
      }
      readers.push_back(r.sub.reader);
      recorded.insert(topic);
    };
    // What `endpoints` add to the recording; the topics added.
    const auto discover = [&](const std::vector<Endpoint>& endpoints) {
      std::vector<std::string> added;
      if (all_) {  // every topic with a publisher (DDS names, so each resolves exactly)
        std::set<std::string> names;
        for (const Endpoint& e : endpoints) {
          // ros_discovery_info is the ROS 2 graph, discovery data that ros2 bag leaves out too.
          if (e.writer && e.topic != dds::kRosDiscoveryTopic && !recorded.count(e.topic) &&
              !filter_.Excludes(e.topic)) {
            names.insert(e.topic);
          }
        }
        for (const std::string& t : names) {
          add(t, inspect::Select(TopicArg(t), endpoints, /*writers_only=*/true).endpoints);
          added.push_back(t);
        }
      }
      for (size_t i = 0; i < wanted.size(); ++i) {
        if (named[i]) continue;
        const auto [topic, writers] = inspect::Select(wanted[i], endpoints, /*writers_only=*/true);
        if (writers.empty()) continue;
        named[i] = true;
        if (recorded.count(topic)) continue;  // named twice
        add(topic, writers);
        added.push_back(topic);
      }
      return added;
    };
    const auto missing = [&] {
      std::vector<std::string> m;
      for (size_t i = 0; i < wanted.size(); ++i)
        if (!named[i]) m.push_back(wanted[i].Sought());
      return m;
    };
    discover(found);
    std::printf("recording %zu topic(s) to %s (%s chunks; Ctrl-C to stop)\n", topics.size(),
                file_.c_str(), compression_.c_str());
    for (const std::string& m : missing())
      std::printf("waiting for %s (no publisher yet)\n", m.c_str());
    if (all_ && topics.empty()) std::printf("waiting for topics (none has a publisher yet)\n");
    std::fflush(stdout);
    const bool wait_limited = record_->count("--wait") > 0;
    const inspect::DiscoveryWatch watch(p);  // the topics that appear later
    const double start = MonotonicSeconds();
    std::string failure;
    while (!StopRequested()) {
      const double elapsed = MonotonicSeconds() - start;
      double slice = 1.0;
      if (duration_ > 0) {
        if (elapsed >= duration_) break;
        slice = std::min(slice, duration_ - elapsed);
      }
      if (readers.empty()) {
        std::this_thread::sleep_for(std::chrono::duration<double>(std::min(slice, 0.1)));
      } else {
        inspect::TakeSerialized(
            readers, slice,
            [&](size_t k, const dds_sample_info_t& info, const ddsi_serdata* d) {
              Recorded& r = topics[k];
              const uint64_t now = static_cast<uint64_t>(dds_time());
              const uint64_t stamp = static_cast<uint64_t>(info.source_timestamp);
              const std::vector<uint8_t> bytes = inspect::SerializedBytes(d);
              bag.Write(r.channel, r.sequence, now, stamp, bytes);
              if (r.scene) {
                if (const auto w = inspect::DecodeWorldState(bytes)) {
                  bag.Write(*r.scene, r.sequence, now, stamp, inspect::SceneMarkers(*w, stamp));
                }
              }
              ++r.sequence;
              return true;
            },
            [&bag] { bag.Tick(); });
      }
      bag.Tick();
      if (all_ || !missing().empty()) {
        for (const std::string& t : discover(watch.Endpoints())) {
          std::printf("recording %s too (its publisher appeared)\n",
                      inspect::Ros2TopicName(t).c_str());
          std::fflush(stdout);
        }
      }
      if (wait_limited && MonotonicSeconds() - start >= d_.wait &&
          (!missing().empty() || topics.empty())) {
        const std::vector<std::string> m = missing();
        failure = m.empty() ? std::string("no topic has a publisher")
                            : "topic " + m.front() + " has no publisher";
        char after[64];
        std::snprintf(after, sizeof after, " in the domain after --wait %g s", d_.wait);
        failure += after;
        break;
      }
    }
    bag.Close();  // whatever was recorded is kept, in a whole file
    std::printf("recorded %llu messages on %zu topic(s) to %s (%.1f MiB)\n",
                static_cast<unsigned long long>(bag.messages()), topics.size(), file_.c_str(),
                bag.bytes() / 1048576.0);
    if (!failure.empty()) throw InputError("bag record: " + failure);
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
      const std::string topic = inspect::DdsTopicOf(ch.topic);
      writers[ch.id] = {inspect::CreateRawWriter(p, topic, inspect::DdsTypeName(ch.type),
                                                 dds::Profile::kRos2Latched, 100),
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

  // `ros2 bag info`: what a recording holds, topic by topic: from its summary when it has one (a
  // few reads, whatever its size), else read whole; a file cut short says what it still holds.
  int Info() const {
    std::optional<inspect::McapInfo> summary = inspect::ReadMcapSummary(file_);
    uint64_t cut_at = 0;
    if (!summary) {
      inspect::McapFile whole = inspect::ReadMcap(file_, /*recover=*/true);
      cut_at = whole.cut_at;
      summary = std::move(whole.info);
    }
    const inspect::McapInfo& info = *summary;
    const double span = (info.last_log_time - info.first_log_time) / 1e9;
    std::string compression;
    for (const std::string& c : info.compressions) {
      compression += (compression.empty() ? "" : ", ") + (c.empty() ? std::string("none") : c);
    }
    std::printf(
        "Files:             %s\nBag size:          %.1f KiB\nStorage id:        mcap\n"
        "Profile:           %s\nDuration:          %.3fs\nMessages:          %llu\n"
        "Chunks:            %llu (%s)\nIndexed:           %s\nTopic information:\n",
        file_.c_str(), std::filesystem::file_size(file_) / 1024.0, info.profile.c_str(), span,
        static_cast<unsigned long long>(info.messages),
        static_cast<unsigned long long>(info.chunks),
        compression.empty() ? "-" : compression.c_str(),
        info.from_summary ? "yes (read from the summary)" : "no (read whole)");
    for (const inspect::McapChannelInfo& ch : info.channels) {
      std::printf("  Topic: %s | Type: %s | Count: %llu | Serialization Format: %s | Schema: %s\n",
                  ch.topic.c_str(), ch.type.empty() ? "?" : ch.type.c_str(),
                  static_cast<unsigned long long>(ch.messages), ch.message_encoding.c_str(),
                  ch.schema_encoding.empty() ? "none" : ch.schema_encoding.c_str());
    }
    if (cut_at > 0) {
      std::fprintf(stderr,
                   "bag info: %s is cut short at byte %llu (its recording was stopped before it "
                   "ended): it holds the %llu complete messages above; `rdh_topic bag recover %s` "
                   "writes them to an indexed file\n",
                   file_.c_str(), static_cast<unsigned long long>(cut_at),
                   static_cast<unsigned long long>(info.messages), file_.c_str());
    }
    return 0;
  }

  // `bag recover`: the complete messages of a file cut short (or of any file, to index it) into
  // a new, whole, indexed file; the original is left as it is.
  int Recover() {
    std::string out = output_.empty() ? file_ + ".recovered.mcap" : output_;
    if (std::filesystem::exists(out) && std::filesystem::equivalent(out, file_)) {
      throw InputError("bag recover: -o " + out + " is the file read; name another");
    }
    const inspect::McapFile in = inspect::ReadMcap(file_, /*recover=*/true);
    inspect::McapWriterOptions options;
    options.compression = inspect::ParseMcapCompression(compression_);
    inspect::McapWriter bag(out, options);
    std::map<uint16_t, uint16_t> channel;  // old id -> new
    for (const inspect::McapChannelInfo& ch : in.info.channels) {
      channel[ch.id] =
          bag.AddChannel(ch.topic, ch.type, ch.schema, ch.offered_qos_profiles, ch.schema_encoding);
    }
    for (const inspect::McapMessage& m : in.messages) {
      bag.Write(channel.at(m.channel), m.sequence, m.log_time, m.publish_time, in.Data(m));
    }
    bag.Close();
    std::printf("recovered %llu messages on %zu topic(s) from %s (%s) to %s\n",
                static_cast<unsigned long long>(bag.messages()), in.info.channels.size(),
                file_.c_str(),
                in.cut_at ? ("cut short at byte " + std::to_string(in.cut_at)).c_str() : "whole",
                out.c_str());
    return 0;
  }

  Discovering d_;
  CLI::App *record_ = nullptr, *info_ = nullptr, *play_ = nullptr, *recover_ = nullptr;
  std::vector<std::string> topics_;
  bool all_ = false;
  bool scene_ = false;   // record --scene
  std::string exclude_;  // record -x
  inspect::TopicFilter filter_;
  std::string compression_ = "zstd";
  size_t chunk_size_ = 4 << 20;
  std::string output_;   // recover -o
  std::string file_;     // record: the file to write; info, play, recover: to read
  double duration_ = 0;  // [s] record: 0 until Ctrl-C
  double rate_ = 1.0;    // play: how many times faster
};

}  // namespace

std::unique_ptr<Verb> MakeBag() { return std::make_unique<Bag>(); }

}  // namespace rdh::nodes::topic
