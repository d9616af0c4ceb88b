// `rdh_topic bridge`: the domain live in Foxglove, Lichtblick or a plain browser. A Foxglove
// WebSocket server (nodes/bridge/foxglove_server.h) that advertises every topic with a
// publisher as discovery finds it (ROS 2 name, cdr, the .msg definition of the project's types,
// as bag record writes it), forwards the samples of the subscribed ones as they arrive, withdraws
// a topic whose publishers all left, offers beside each world state its 3-D scene
// (nodes/inspect/scene.h), and serves a live view of the team at http://ADDRESS:PORT/.
#include <arpa/inet.h>
#include <dds/ddsi/ddsi_serdata.h>

#include <chrono>
#include <cstdio>
#include <deque>
#include <map>
#include <mutex>
#include <thread>

#include "nodes/base/input_error.h"
#include "nodes/base/process.h"
#include "nodes/bridge/foxglove_server.h"
#include "nodes/bridge/page.h"
#include "nodes/inspect/interfaces.h"
#include "nodes/inspect/raw.h"
#include "nodes/inspect/scene.h"
#include "nodes/tools/topic/verb.h"

namespace rdh::nodes::topic {
namespace {

using inspect::Endpoint;

void Say(const std::string& line) {
  std::printf("bridge: %s\n", line.c_str());
  std::fflush(stdout);
}

// The writers a client publishes through (with --client-publish), one per topic, made on its
// first message. Called on the server's thread.
class ClientPublishers {
 public:
  explicit ClientPublishers(dds::Participant& p) : p_(p) {}
  void Publish(const bridge::ClientMessage& m) {
    const std::string topic = inspect::DdsTopicOf(m.topic);
    std::lock_guard<std::mutex> lock(mu_);
    auto it = writers_.find(topic);
    if (it == writers_.end()) {
      it = writers_
               .emplace(topic,
                        inspect::CreateRawWriter(p_, topic, inspect::DdsTypeName(m.schema_name),
                                                 dds::Profile::kRos2Default, 10))
               .first;
      Say("a client publishes on " + m.topic + " (" + m.schema_name + ")");
    }
    dds::Check(inspect::WriteRaw(it->second, m.data), "write on " + topic);
  }

 private:
  dds::Participant& p_;
  std::mutex mu_;
  std::map<std::string, dds_entity_t> writers_;  // by DDS topic
};

class Bridge : public Verb {
 public:
  CLI::App* Add(CLI::App& app) override {
    CLI::App* c = app.add_subcommand(
        "bridge",
        "serve the domain live to Foxglove or Lichtblick (Foxglove WebSocket protocol, as "
        "foxglove_bridge) and to a browser (a live view of the team at http://ADDRESS:PORT/)");
    c->add_option("--port", port_, "the TCP port (0: any free one)")->capture_default_str();
    c->add_option("--address", address_,
                  "where to listen: loopback unless another address is given (0.0.0.0: every "
                  "interface)")
        ->capture_default_str();
    c->add_option("--client-queue", queue_mib_,
                  "MiB waiting to be sent to one client past which its samples are dropped "
                  "(counted), so a slow client never slows the run")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    c->add_flag("--client-publish", client_publish_,
                "let clients publish on topics (the protocol's clientPublish; off by default)");
    c->add_option("-x,--exclude", exclude_,
                  "leave out the topics this regular expression finds in their ROS 2 or DDS name");
    return c;
  }

  void Prepare() override {
    in6_addr any;
    if (inet_pton(AF_INET, address_.c_str(), &any) != 1 &&
        inet_pton(AF_INET6, address_.c_str(), &any) != 1) {
      throw InputError("bridge --address '" + address_ +
                       "': not an IPv4 or IPv6 address (127.0.0.1, 0.0.0.0, ::1)");
    }
    filter_ = inspect::TopicFilter("bridge --exclude", exclude_);
  }

  int Run(dds::Participant* participant) override {
    dds::Participant& p = *participant;
    ClientPublishers publishers(p);
    bridge::ServerOptions o;
    o.address = address_;
    o.port = port_;
    o.client_queue_bytes = static_cast<size_t>(queue_mib_ * 1048576.0);
    o.client_publish = client_publish_;
    o.page = bridge::LivePage();
    o.metadata = {{"ROS_DOMAIN_ID", std::to_string(dds::DomainFromEnvironment())}};
    o.log = Say;
    o.on_client_message = [&publishers](const bridge::ClientMessage& m) { publishers.Publish(m); };
    bridge::FoxgloveServer server(o);
    const std::string at =
        (address_.find(':') != std::string::npos ? "[" + address_ + "]" : address_) + ":" +
        std::to_string(server.port());
    Say("serving foxglove.websocket.v1 on ws://" + at + "/ and the live view on http://" + at +
        "/ (client publishing " + (client_publish_ ? "on" : "off") + "; Ctrl-C to stop)");

    struct Bridged {
      inspect::Subscription sub;
      uint32_t channel = 0, scene = 0;  // 0: not advertised now / no scene
      bool latched = false;
      std::string name;  // ROS 2
    };
    std::deque<Bridged> topics;           // stable: the take loop holds indexes into it
    std::map<std::string, size_t> index;  // DDS topic -> its place in topics
    std::vector<dds_entity_t> readers;
    uint32_t next_id = 1;
    const auto advertise = [&](Bridged& b) {
      b.channel = next_id++;
      bridge::Channel ch;
      ch.id = b.channel;
      ch.topic = b.name;
      ch.schema_name = inspect::Ros2TypeName(b.sub.type);
      ch.schema = inspect::Ros2MsgSchema(b.sub.type);
      server.Advertise(ch);
      std::string line = "advertised " + b.name + " (" + ch.schema_name + ")";
      if (inspect::InterfaceName(b.sub.type) == "WorldState") {
        b.scene = next_id++;
        ch.id = b.scene;
        ch.topic = inspect::Ros2TopicName(inspect::SceneTopic(b.sub.topic));
        ch.schema_name = inspect::kSceneType;
        ch.schema = inspect::SceneSchema();
        server.Advertise(ch);
        line += " and its scene " + ch.topic;
      }
      Say(line);
    };
    const inspect::DiscoveryWatch watch(p);
    while (!StopRequested()) {
      std::map<std::string, std::vector<Endpoint>> writers;  // what has a publisher now
      for (const Endpoint& e : watch.Endpoints()) {
        if (e.writer && e.topic != dds::kRosDiscoveryTopic && !filter_.Excludes(e.topic)) {
          writers[e.topic].push_back(e);
        }
      }
      for (const auto& [topic, ws] : writers) {
        auto it = index.find(topic);
        if (it == index.end()) {
          Bridged& b = topics.emplace_back();
          // The bytes, whatever the type: forwarded as they came.
          b.sub = inspect::ReaderFor(p, topic, ws, {true, ""});
          b.latched = inspect::ReaderProfile(ws, "") == dds::Profile::kRos2Latched;
          b.name = inspect::Ros2TopicName(topic);
          readers.push_back(b.sub.reader);
          it = index.emplace(topic, topics.size() - 1).first;
        }
        Bridged& b = topics[it->second];
        if (b.channel == 0) advertise(b);
      }
      for (Bridged& b : topics) {
        if (b.channel == 0 || writers.count(b.sub.topic)) continue;
        server.Unadvertise(b.channel);
        if (b.scene) server.Unadvertise(b.scene);
        b.channel = b.scene = 0;
        Say("withdrew " + b.name + " (no publisher left)");
      }
      if (readers.empty()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        continue;
      }
      inspect::TakeSerialized(
          readers, 1.0, [&](size_t k, const dds_sample_info_t&, const ddsi_serdata* d) {
            const Bridged& b = topics[k];
            if (b.channel == 0) return true;  // withdrawn: its publishers left
            const bool scene = b.scene != 0 && server.Subscribed(b.scene);
            if (!b.latched && !scene && !server.Subscribed(b.channel)) return true;
            const uint64_t now = static_cast<uint64_t>(dds_time());
            const std::vector<uint8_t> bytes = inspect::SerializedBytes(d);
            server.Publish(b.channel, now, bytes.data(), bytes.size(), b.latched);
            if (scene) {
              if (const auto w = inspect::DecodeWorldState(bytes)) {
                const std::vector<uint8_t> markers = inspect::SceneMarkers(*w, now);
                server.Publish(b.scene, now, markers.data(), markers.size());
              }
            }
            return true;
          });
    }
    for (const bridge::ClientCounts& c : server.Clients()) {
      Say("client " + c.remote + ": " + std::to_string(c.sent) + " messages sent, " +
          std::to_string(c.dropped) + " dropped");
    }
    Say("stopped: " + std::to_string(topics.size()) + " topic(s) bridged, " +
        std::to_string(server.protocol_errors()) + " protocol error(s) answered");
    return 0;
  }

 private:
  uint16_t port_ = 8765;
  std::string address_ = "127.0.0.1";
  double queue_mib_ = 8;
  bool client_publish_ = false;
  std::string exclude_;
  inspect::TopicFilter filter_;
};

}  // namespace

std::unique_ptr<Verb> MakeBridge() { return std::make_unique<Bridge>(); }

}  // namespace rdh::nodes::topic
