// A ROS 2 node that takes one rdhnet agent's place, written as a ROS 2 user would write it: rclcpp,
// the rosidl-generated rdhnet_msgs, ROS 2 default QoS for its observation and action (the weights
// topic is latched, so it subscribes to it transient-local, as to any latched ROS 2 topic). It
// answers each observation with a force towards the nearest landmark, reassembles the learner's
// weights blobs from /learner/policy_weights, checks each blob's size against its header, and
// "installs" the newest one (keeps it, stamps its version on every action, and writes it to
// --blob FILE so the test can load it as an rdhnet model). At exit it prints what it did:
//   ros2 run rdh_rclcpp_agent rclcpp_agent --ros-args -p ns:=NS -p agent:=0 -p blob:=FILE
//     [-p probe:=TOPIC] [--enclave /rdh/agent_0]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "rclcpp/rclcpp.hpp"
#include "rdhnet_msgs/msg/action.hpp"
#include "rdhnet_msgs/msg/observation.hpp"
#include "rdhnet_msgs/msg/policy_weights.hpp"

using rdhnet_msgs::msg::Action;
using rdhnet_msgs::msg::Observation;
using rdhnet_msgs::msg::PolicyWeights;

class RclcppAgent : public rclcpp::Node {
 public:
  // With DDS Security an enclave's permissions name the topics it may use: the node keeps to its
  // own (no parameter services, parameter events or /rosout), as a node in a restricted enclave
  // does; run it with -p start_type_description_service:=false there too.
  RclcppAgent()
      : Node("rclcpp_agent", rclcpp::NodeOptions()
                                 .start_parameter_services(false)
                                 .start_parameter_event_publisher(false)
                                 .enable_rosout(false)) {
    const std::string ns = declare_parameter<std::string>("ns", "");
    agent_ = static_cast<uint32_t>(declare_parameter<int>("agent", 0));
    blob_path_ = declare_parameter<std::string>("blob", "");
    // A topic to try to read besides its own: "probe <topic>: allowed" or "... denied".
    const std::string probe = declare_parameter<std::string>("probe", "");
    const std::string prefix = ns.empty() ? "/" : "/" + ns + "/";
    const std::string me = prefix + "agent_" + std::to_string(agent_);
    action_topic_ = me + "/action";
    observations_ = create_subscription<Observation>(
        me + "/observation", rclcpp::QoS(10), [this](const Observation& o) { OnObservation(o); });
    weights_ = create_subscription<PolicyWeights>(prefix + "learner/policy_weights",
                                                  rclcpp::QoS(16).reliable().transient_local(),
                                                  [this](const PolicyWeights& c) { OnChunk(c); });
    if (!probe.empty()) {
      try {
        probe_ =
            create_subscription<Observation>(probe, rclcpp::QoS(10), [](const Observation&) {});
        std::printf("probe %s: allowed\n", probe.c_str());
      } catch (const std::exception& e) {
        std::printf("probe %s: denied (%s)\n", probe.c_str(), e.what());
      }
      std::fflush(stdout);
    }
  }

  ~RclcppAgent() override {
    std::printf("observations: %llu\nactions: %llu\nchunks: %llu\nblobs: %llu\nbad: %llu\n",
                ull(observations_seen_), ull(actions_sent_), ull(chunks_), ull(blobs_), ull(bad_));
    std::printf("installed: v%llu, %zu bytes\n", ull(version_), installed_.size());
    std::fflush(stdout);
  }

 private:
  static unsigned long long ull(uint64_t v) { return static_cast<unsigned long long>(v); }

  void OnChunk(const PolicyWeights& c) {
    ++chunks_;
    if (c.num_chunks == 0 || c.chunk >= c.num_chunks || c.data.size() > c.total_size) {
      ++bad_;
      return;
    }
    Partial& p = partial_[c.version];
    p.total_size = c.total_size;
    p.num_chunks = c.num_chunks;
    p.chunks[c.chunk] = c.data;
    if (p.chunks.size() < p.num_chunks) return;
    std::vector<uint8_t> blob;
    for (const auto& [index, data] : p.chunks) blob.insert(blob.end(), data.begin(), data.end());
    const bool whole = blob.size() == p.total_size;
    partial_.erase(c.version);
    if (!whole) {
      ++bad_;
      return;
    }
    ++blobs_;
    if (!installed_.empty() && c.version <= version_) return;  // an older blob arrived late
    installed_ = std::move(blob);
    version_ = c.version;
    if (!blob_path_.empty()) {
      std::ofstream(blob_path_, std::ios::binary)
          .write(reinterpret_cast<const char*>(installed_.data()),
                 static_cast<std::streamsize>(installed_.size()));
    }
    if (!actions_) actions_ = create_publisher<Action>(action_topic_, rclcpp::QoS(10));
    RCLCPP_INFO(get_logger(), "installed weights v%llu (%zu bytes)", ull(version_),
                installed_.size());
  }

  void OnObservation(const Observation& o) {
    ++observations_seen_;
    if (!actions_ || o.agent != agent_) return;  // acts once it holds weights, as rdhnet's agents
    // Towards the nearest landmark (kind 2), in the agent's own frame.
    float fx = 0, fy = 0, best = INFINITY;
    for (const auto& e : o.others) {
      const float d = std::hypot(e.x, e.y);
      if (e.kind == 2 && d < best) best = d, fx = e.x, fy = e.y;
    }
    Action a;
    a.agent = agent_;
    a.episode = o.episode;
    a.step = o.step;
    a.policy_version = version_;
    a.force = {std::clamp(2 * fx, -1.0f, 1.0f), std::clamp(2 * fy, -1.0f, 1.0f)};
    actions_->publish(a);
    ++actions_sent_;
  }

  struct Partial {
    uint32_t total_size = 0, num_chunks = 0;
    std::map<uint32_t, std::vector<uint8_t>> chunks;
  };
  uint32_t agent_ = 0;
  std::string blob_path_, action_topic_;
  rclcpp::Subscription<Observation>::SharedPtr observations_;
  rclcpp::Subscription<PolicyWeights>::SharedPtr weights_;
  rclcpp::Subscription<Observation>::SharedPtr probe_;
  rclcpp::Publisher<Action>::SharedPtr actions_;
  std::map<uint64_t, Partial> partial_;
  std::vector<uint8_t> installed_;
  uint64_t version_ = 0, observations_seen_ = 0, actions_sent_ = 0, chunks_ = 0, blobs_ = 0,
           bad_ = 0;
};

int main(int argc, char** argv) {
  rclcpp::init(argc, argv);
  {
    auto node = std::make_shared<RclcppAgent>();
    rclcpp::spin(node);
  }
  rclcpp::shutdown();
  return 0;
}
