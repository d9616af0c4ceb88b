// fastdds_peer: a Fast DDS participant set up as ROS 2's localhost mode sets up a node (UDPv4 on
// 127.0.0.1 only, no multicast, initial peer 127.0.0.1) with ROS 2's default QoS, for the
// cross-vendor test. Types come from idl/dds/ through fastddsgen. It takes agent 0's place: it
// answers each of agent 0's observations with an action, and it reads what a viewer reads (the
// world state, the episode summaries, the evaluations), the weights (transient-local) and the
// learner's status, checking what it decodes. Like a ROS 2 talker, it also publishes
// std_msgs/String "Hello World: <n>" on rt/chatter at 10 Hz: a type rdhnet does not know.
//   fastdds_peer NAMESPACE --entities N --duration S --blob FILE
// Prints one summary line per topic at the end; exits 1 if any decoded value was wrong.
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "ActionPubSubTypes.h"
#include "EpisodeSummaryPubSubTypes.h"
#include "EvaluationPubSubTypes.h"
#include "NodeStatusPubSubTypes.h"
#include "ObservationPubSubTypes.h"
#include "PolicyWeightsPubSubTypes.h"
#include "StringPubSubTypes.h"
#include "WorldStatePubSubTypes.h"

using namespace eprosima::fastdds::dds;
namespace rm = rdhnet_msgs::msg::dds_;

namespace {

volatile std::sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }

// ROS 2's localhost mode: loopback only, no multicast, the initial peer 127.0.0.1.
DomainParticipantQos LocalhostQos() {
  DomainParticipantQos q;
  q.name("fastdds_peer");
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.push_back("127.0.0.1");
  q.transport().user_transports.push_back(udp);
  q.transport().use_builtin_transports = false;
  eprosima::fastrtps::rtps::Locator_t local;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(local, "127.0.0.1");
  q.wire_protocol().builtin.metatrafficUnicastLocatorList.push_back(local);  // and no multicast
  q.wire_protocol().builtin.initialPeersList.push_back(local);
  return q;
}

// ROS 2's default QoS (rmw_qos_profile_default), transient-local for latched topics, best effort
// for sensor data.
DataReaderQos Ros2ReaderQos(bool latched, bool best_effort) {
  DataReaderQos q = DATAREADER_QOS_DEFAULT;
  q.reliability().kind = best_effort ? BEST_EFFORT_RELIABILITY_QOS : RELIABLE_RELIABILITY_QOS;
  q.durability().kind = latched ? TRANSIENT_LOCAL_DURABILITY_QOS : VOLATILE_DURABILITY_QOS;
  q.history().kind = KEEP_LAST_HISTORY_QOS;
  q.history().depth = 10;
  return q;
}

struct Bad {
  int count = 0;
  void operator()(bool ok, const char* what) {
    if (!ok && count++ < 5) std::fprintf(stderr, "fastdds_peer: wrong value: %s\n", what);
  }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: fastdds_peer NAMESPACE --entities N --duration S --blob FILE\n");
    return 2;
  }
  const std::string ns = argv[1];
  uint32_t entities = 0;
  double duration = 60;
  std::string blob_path;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--entities")
      entities = std::stoul(argv[i + 1]);
    else if (k == "--duration")
      duration = std::stod(argv[i + 1]);
    else if (k == "--blob")
      blob_path = argv[i + 1];
  }
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  const char* d = std::getenv("ROS_DOMAIN_ID");
  const int domain = d && *d ? std::atoi(d) : 0;

  DomainParticipant* p =
      DomainParticipantFactory::get_instance()->create_participant(domain, LocalhostQos());
  if (!p) {
    std::fprintf(stderr, "fastdds_peer: cannot create the participant\n");
    return 1;
  }
  TypeSupport obs_t(new rm::Observation_PubSubType()), act_t(new rm::Action_PubSubType()),
      world_t(new rm::WorldState_PubSubType()), weights_t(new rm::PolicyWeights_PubSubType()),
      status_t(new rm::NodeStatus_PubSubType()), episode_t(new rm::EpisodeSummary_PubSubType()),
      eval_t(new rm::Evaluation_PubSubType()),
      string_t(new std_msgs::msg::dds_::String_PubSubType());
  for (TypeSupport* t :
       {&obs_t, &act_t, &world_t, &weights_t, &status_t, &episode_t, &eval_t, &string_t}) {
    t->register_type(p);
  }
  const std::string rt = "rt/" + ns + "/";
  Topic* obs_topic =
      p->create_topic(rt + "agent_0/observation", obs_t.get_type_name(), TOPIC_QOS_DEFAULT);
  Topic* act_topic =
      p->create_topic(rt + "agent_0/action", act_t.get_type_name(), TOPIC_QOS_DEFAULT);
  Topic* world_topic =
      p->create_topic(rt + "world/state", world_t.get_type_name(), TOPIC_QOS_DEFAULT);
  Topic* weights_topic =
      p->create_topic(rt + "learner/policy_weights", weights_t.get_type_name(), TOPIC_QOS_DEFAULT);
  Topic* status_topic =
      p->create_topic(rt + "learner/status", status_t.get_type_name(), TOPIC_QOS_DEFAULT);
  Topic* episode_topic =
      p->create_topic(rt + "sim/episodes", episode_t.get_type_name(), TOPIC_QOS_DEFAULT);
  Topic* eval_topic =
      p->create_topic(rt + "sim/evaluation", eval_t.get_type_name(), TOPIC_QOS_DEFAULT);
  Topic* chatter_topic = p->create_topic("rt/chatter", string_t.get_type_name(), TOPIC_QOS_DEFAULT);
  Subscriber* sub = p->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
  Publisher* pub = p->create_publisher(PUBLISHER_QOS_DEFAULT);
  DataReader* obs_r = sub->create_datareader(obs_topic, Ros2ReaderQos(false, false));
  DataReader* world_r = sub->create_datareader(world_topic, Ros2ReaderQos(false, true));
  DataReader* weights_r = sub->create_datareader(weights_topic, Ros2ReaderQos(true, false));
  DataReader* status_r = sub->create_datareader(status_topic, Ros2ReaderQos(true, false));
  DataReader* episode_r = sub->create_datareader(episode_topic, Ros2ReaderQos(false, true));
  DataReader* eval_r = sub->create_datareader(eval_topic, Ros2ReaderQos(false, false));
  DataWriterQos wq = DATAWRITER_QOS_DEFAULT;  // reliable, volatile, keep-last 10, infinite lease
  wq.reliability().kind = RELIABLE_RELIABILITY_QOS;
  wq.durability().kind = VOLATILE_DURABILITY_QOS;
  wq.history().kind = KEEP_LAST_HISTORY_QOS;
  wq.history().depth = 10;
  DataWriter* act_w = pub->create_datawriter(act_topic, wq);
  DataWriter* chatter_w = pub->create_datawriter(chatter_topic, wq);
  if (!obs_r || !world_r || !weights_r || !status_r || !episode_r || !eval_r || !act_w ||
      !chatter_w) {
    std::fprintf(stderr, "fastdds_peer: cannot create the readers and writer\n");
    return 1;
  }

  Bad bad;
  uint64_t observations = 0, actions = 0, worlds = 0, chunks = 0, statuses = 0, blobs = 0;
  uint64_t summaries = 0, evaluations = 0, chatter = 0;
  auto next_chatter = std::chrono::steady_clock::now();
  uint32_t last_episode = 0, last_step = 0, episodes = 0;
  uint64_t last_version = 0, learner_steps = 0;
  size_t blob_bytes = 0;
  std::map<uint64_t, std::map<uint32_t, std::vector<uint8_t>>> partial;  // version -> chunks
  std::map<uint64_t, uint32_t> sizes;
  SampleInfo info;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(duration);
  while (!g_stop && std::chrono::steady_clock::now() < end) {
    bool any = false;
    if (std::chrono::steady_clock::now() >= next_chatter) {
      next_chatter += std::chrono::milliseconds(100);
      std_msgs::msg::dds_::String_ hello;
      hello.data_("Hello World: " + std::to_string(chatter + 1));
      if (chatter_w->write(&hello)) ++chatter;
    }
    rm::Observation_ o;
    while (obs_r->take_next_sample(&o, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      any = true;
      ++observations;
      bad(o.agent() == 0, "observation for another agent");
      bad(o.others().size() == entities - 1, "observation: number of other entities");
      if (o.episode() != last_episode || observations == 1) {
        ++episodes;
      } else {
        bad(o.step() > last_step, "observation steps out of order within an episode");
      }
      last_episode = o.episode();
      last_step = o.step();
      rm::Action_ a;
      a.agent(0);
      a.episode(o.episode());
      a.step(o.step());
      a.policy_version(0);
      a.force({0.3f, -0.2f});
      if (act_w->write(&a)) ++actions;
    }
    rm::WorldState_ w;
    while (world_r->take_next_sample(&w, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      any = true;
      ++worlds;
      bad(w.entities().size() == entities, "world state: number of entities");
    }
    rm::PolicyWeights_ c;
    while (weights_r->take_next_sample(&c, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      any = true;
      ++chunks;
      bad(c.chunk() < c.num_chunks() && c.data().size() <= 512u * 1024u, "weights chunk header");
      partial[c.version()][c.chunk()] = c.data();
      sizes[c.version()] = c.total_size();
      auto& got = partial[c.version()];
      if (got.size() == c.num_chunks()) {
        std::vector<uint8_t> blob;
        for (auto& [k, part] : got) blob.insert(blob.end(), part.begin(), part.end());
        bad(blob.size() == sizes[c.version()], "weights chunks add up to total_size");
        if (c.version() >= last_version || blobs == 0) {
          last_version = c.version();
          blob_bytes = blob.size();
          std::ofstream(blob_path, std::ios::binary)
              .write(reinterpret_cast<const char*>(blob.data()), blob.size());
        }
        ++blobs;
        partial.erase(c.version());
      }
    }
    rm::NodeStatus_ s;
    while (status_r->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      any = true;
      ++statuses;
      bad(s.node() == "learner", "learner status: node name");
      learner_steps = s.env_steps();
    }
    rm::EpisodeSummary_ e;
    while (episode_r->take_next_sample(&e, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      any = true;
      ++summaries;
      bad(e.episode_return() < 0, "episode summary: a navigation return is negative");
    }
    rm::Evaluation_ v;
    while (eval_r->take_next_sample(&v, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      any = true;
      ++evaluations;
      double sum = 0;
      for (double r : v.returns()) sum += r;
      bad(!v.returns().empty() && std::abs(sum / v.returns().size() - v.mean()) < 1e-9,
          "evaluation: mean of its returns");
    }
    if (!any) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  std::printf("observations: %llu in %u episodes\n", static_cast<unsigned long long>(observations),
              episodes);
  std::printf("actions: %llu\n", static_cast<unsigned long long>(actions));
  std::printf("world states: %llu\n", static_cast<unsigned long long>(worlds));
  std::printf("weights: %llu chunks, %llu complete blobs, newest v%llu of %zu bytes\n",
              static_cast<unsigned long long>(chunks), static_cast<unsigned long long>(blobs),
              static_cast<unsigned long long>(last_version), blob_bytes);
  std::printf("learner status: %llu samples, last env_steps %llu\n",
              static_cast<unsigned long long>(statuses),
              static_cast<unsigned long long>(learner_steps));
  std::printf("episode summaries: %llu\n", static_cast<unsigned long long>(summaries));
  std::printf("evaluations: %llu\n", static_cast<unsigned long long>(evaluations));
  std::printf("chatter: %llu\n", static_cast<unsigned long long>(chatter));
  std::printf("wrong values: %d\n", bad.count);
  std::fflush(stdout);
  p->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(p);
  return bad.count ? 1 : 0;
}
