// rdh_fault: publishes what a broken or hostile peer would, for the DDS tests.
//   weights TOPIC --version V --architecture A [--bytes N] [--bad-size]
//       one chunk of garbage weights (fails the blob checksum), or with --bad-size a chunk whose
//       length contradicts its header
//   action TOPIC --agent I [--ros2-qos]   an action with a NaN force; --ros2-qos publishes it
//       with ROS 2's default QoS (reliable, keep-last 10, volatile, infinite liveliness lease)
//   world TOPIC --rate HZ --duration S   WorldState samples at a fixed rate (for `rdh_topic hz`)
//   stall NAMESPACE   what `ros2 topic echo` on reliable topics is: reliable readers with ROS 2's
//       default QoS (transient-local for the weights) on the transitions, agent 0's observations
//       and the weights; it takes samples until stopped and prints the counts each second. Sent
//       SIGSTOP, it stops acknowledging while its participant stays known for its lease.
#include <chrono>
#include <cstdio>
#include <cmath>
#include <thread>

#include "nodes/cli.h"
#include "nodes/dds.h"
#include "nodes/main_guard.h"
#include "nodes/runtime.h"

int main(int argc, char** argv) {
  using namespace rdh::nodes;
  CLI::App app{"Publish malformed or synthetic samples (tests)."};
  app.require_subcommand(1);
  std::string topic, architecture;
  uint64_t version = 0;
  uint32_t bytes = 100, agent = 0;
  bool bad_size = false, ros2_qos = false;
  double rate = 50, duration = 2;
  auto* w = app.add_subcommand("weights");
  w->add_option("--version", version)->required();
  w->add_option("--architecture", architecture)->required();
  w->add_option("--bytes", bytes);
  w->add_flag("--bad-size", bad_size);
  auto* a = app.add_subcommand("action");
  a->add_option("--agent", agent)->required();
  a->add_flag("--ros2-qos", ros2_qos);
  auto* world = app.add_subcommand("world");
  world->add_option("--rate", rate);
  world->add_option("--duration", duration);
  for (auto* c : {w, a, world}) c->add_option("topic", topic)->required();
  auto* stall = app.add_subcommand("stall");
  std::string ns;
  stall->add_option("namespace", ns)->required();
  RDH_PARSE(app, argc, argv);
  return RunMain([&] {
    dds::Participant p("rdh_fault", dds::DomainFromEnvironment());
    if (*stall) {
      InstallStopHandlers();
      const Topics t{ns};
      dds::Reader<msg::Transition> transitions(p, t.Transitions(), dds::Profile::kRos2Default);
      dds::Reader<msg::Observation> observations(p, t.Observation(0), dds::Profile::kRos2Default);
      dds::Reader<msg::PolicyWeights> weights(p, t.Weights(), dds::Profile::kRos2Latched);
      uint64_t n[3] = {};
      while (!StopRequested()) {
        n[0] += transitions.Take([](const msg::Transition&) {});
        n[1] += observations.Take([](const msg::Observation&) {});
        n[2] += weights.Take([](const msg::PolicyWeights&) {});
        std::printf("stall: %llu transitions, %llu observations, %llu weight chunks\n",
                    static_cast<unsigned long long>(n[0]), static_cast<unsigned long long>(n[1]),
                    static_cast<unsigned long long>(n[2]));
        std::fflush(stdout);
        std::this_thread::sleep_for(std::chrono::seconds(1));
      }
      return 0;
    }
    auto wait_matched = [](const auto& writer) {
      for (int i = 0; i < 100 && writer.Matched() == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
    };
    if (*w) {
      dds::Writer<msg::PolicyWeights> writer(p, topic, dds::Profile::kWeights);
      wait_matched(writer);
      std::vector<uint8_t> data(bytes);
      for (uint32_t i = 0; i < bytes; ++i) data[i] = static_cast<uint8_t>(i * 31 + 7);
      msg::PolicyWeights m{};
      m.version = version;
      m.architecture = architecture.data();
      m.chunk = 0;
      m.num_chunks = 1;
      m.total_size = bad_size ? bytes + 10 : bytes;
      dds::Borrow(m.data, data);
      writer.Write(m);
    } else if (*a) {
      dds::Writer<msg::Action> writer(p, topic, ros2_qos ? dds::Profile::kRos2Default : dds::Profile::kLockstep);
      wait_matched(writer);
      msg::Action m{};
      m.agent = agent;
      m.force[0] = NAN;
      m.force[1] = 0.5f;
      writer.Write(m);
    } else {
      dds::Writer<msg::WorldState> writer(p, topic, dds::Profile::kSensorData);
      const auto period = std::chrono::duration<double>(1.0 / rate);
      auto next = std::chrono::steady_clock::now();
      const auto end = next + std::chrono::duration<double>(duration);
      for (uint32_t k = 0; std::chrono::steady_clock::now() < end; ++k) {
        msg::WorldState m{};
        m.step = k;
        writer.Write(m);
        next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
        std::this_thread::sleep_until(next);
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));  // let reliable samples out
    return 0;
  });
}
