// rdh_fault: publishes what a broken or hostile peer would, for the DDS tests.
//   weights TOPIC --version V --architecture A [--bytes N] [--bad-size] [--readers N]
//       one chunk of garbage weights (fails the blob checksum), or with --bad-size a chunk whose
//       length contradicts its header; --readers: first wait (up to 5 s) for N matched readers
//   action TOPIC --agent I [--ros2-qos] [--readers N]   an action with a NaN force; --ros2-qos
//   publishes it
//       with ROS 2's default QoS (reliable, keep-last 10, volatile, infinite liveliness lease)
//   world TOPIC --rate HZ --duration S [--age A]   WorldState samples at a fixed rate (for
//       `rdh_topic hz`); --age: each stamped A seconds before it is written (for `rdh_topic delay`)
//   capture TOPIC FILE   waits for one complete weights blob on TOPIC and saves it (version,
//       architecture, bytes) to FILE
//   replay TOPIC FILE [--version-offset N]   republishes a captured blob on TOPIC as version
//       + N (default 1000000, newer than any the learner has), the way a hostile peer would
//   stall NAMESPACE   what `ros2 topic echo` on reliable topics is: reliable readers with ROS 2's
//       default QoS (transient-local for the weights) on the transitions, agent 0's observations
//       and the weights; it takes samples until stopped and prints the counts each second. Sent
//       SIGSTOP, it stops acknowledging while its participant stays known for its lease.
//   deaf NAMESPACE --agent I --duration S [--mute]   plays agent I but drops the first
//       observation it gets, as an agent whose reader matched the simulator after that one was
//       written does; it answers every later one with a zero force, for S seconds. --mute: it
//       answers none (joined but silent, as an agent rejecting every observation is)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <optional>
#include <thread>

#include "nodes/base/main_guard.h"
#include "nodes/base/process.h"
#include "nodes/dds/dds.h"
#include "nodes/dds/topics.h"
#include "nodes/run/cli.h"
#include "nodes/runtime/weights_stream.h"

int main(int argc, char** argv) {
  using namespace rdh::nodes;
  CLI::App app{"Publish malformed or synthetic samples (tests)."};
  app.require_subcommand(1);
  std::string topic, architecture;
  uint64_t version = 0;
  uint32_t bytes = 100, agent = 0, readers = 1;
  bool bad_size = false, ros2_qos = false, mute = false;
  double rate = 50, duration = 2, age = 0;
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
  world->add_option("--age", age);
  for (auto* c : {w, a, world}) c->add_option("topic", topic)->required();
  for (auto* c : {w, a}) c->add_option("--readers", readers, "wait for this many matched readers");
  std::string file;
  uint64_t version_offset = 1000000;
  auto* capture = app.add_subcommand("capture");
  auto* replay = app.add_subcommand("replay");
  replay->add_option("--version-offset", version_offset);
  for (auto* c : {capture, replay}) {
    c->add_option("topic", topic)->required();
    c->add_option("file", file)->required();
  }
  auto* stall = app.add_subcommand("stall");
  std::string ns;
  stall->add_option("namespace", ns)->required();
  auto* deaf = app.add_subcommand("deaf");
  deaf->add_option("namespace", ns)->required();
  deaf->add_option("--agent", agent)->required();
  deaf->add_option("--duration", duration);
  deaf->add_flag("--mute", mute);
  RDH_PARSE(app, argc, argv);
  return RunMain([&] {
    dds::Participant p("rdh_fault", dds::DomainFromEnvironment(), "/rdh/viewer");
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
    if (*deaf) {
      InstallStopHandlers();
      const Topics t{ns};
      dds::Reader<msg::Observation> observations(p, t.Observation(agent), dds::Profile::kLockstep);
      dds::Writer<msg::Action> actions(p, t.Action(agent), dds::Profile::kLockstep);
      bool dropped = false;
      uint64_t answered = 0;
      const double end = MonotonicSeconds() + duration;
      while (!StopRequested() && MonotonicSeconds() < end) {
        observations.Take([&](const msg::Observation& o) {
          if (!dropped) {
            dropped = true;
            std::printf("deaf: dropped episode %u step %u\n", o.episode, o.step);
            return;
          }
          if (mute) return;
          msg::Action m{};
          m.agent = agent;
          m.episode = o.episode;
          m.step = o.step;
          actions.Write(m);
          if (answered++ == 0)
            std::printf("deaf: answered episode %u step %u\n", o.episode, o.step);
        });
        std::fflush(stdout);
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
      std::printf("deaf: %llu answers\n", static_cast<unsigned long long>(answered));
      return 0;
    }
    // Up to 5 s for `readers` matched readers (a writer security refuses matches none), then a
    // moment for the match to settle on both sides.
    auto wait_matched = [&readers](const auto& writer) {
      for (int i = 0; i < 100 && writer.Matched() < readers; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
    };
    if (*capture) {
      dds::Reader<msg::PolicyWeights> reader(p, topic, dds::Profile::kWeights);
      std::optional<WeightsAssembler> assembler;
      std::string arch;
      for (int i = 0; i < 600; ++i) {
        std::optional<WeightsAssembler::Complete> done;
        reader.Take([&](const msg::PolicyWeights& m) {
          if (!assembler) assembler.emplace(arch = m.architecture);
          if (!done) done = assembler->Add(m, std::nullopt);
        });
        if (done) {
          std::ofstream out(file, std::ios::binary);
          out << done->version << "\n" << arch << "\n";
          out.write(reinterpret_cast<const char*>(done->blob.data()),
                    static_cast<std::streamsize>(done->blob.size()));
          std::printf("captured weights v%llu (%zu bytes) from %s\n",
                      static_cast<unsigned long long>(done->version), done->blob.size(),
                      topic.c_str());
          return 0;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
      std::printf("captured nothing from %s in 60 s\n", topic.c_str());
      return 1;
    }
    if (*replay) {
      std::ifstream in(file, std::ios::binary);
      uint64_t captured = 0;
      std::string arch;
      in >> captured;
      in.ignore(1);
      std::getline(in, arch);
      const std::vector<uint8_t> blob((std::istreambuf_iterator<char>(in)),
                                      std::istreambuf_iterator<char>());
      if (arch.empty() || blob.empty()) throw std::runtime_error(file + ": not a captured blob");
      dds::Writer<msg::PolicyWeights> writer(p, topic, dds::Profile::kWeights);
      std::printf("replay: writer created on %s\n", topic.c_str());
      wait_matched(writer);
      const uint64_t version = captured + version_offset;
      PublishWeights(writer, version, arch, blob);
      std::printf("replayed weights v%llu as v%llu (%zu bytes) to %u matched readers\n",
                  static_cast<unsigned long long>(captured),
                  static_cast<unsigned long long>(version), blob.size(), writer.Matched());
      std::fflush(stdout);
      std::this_thread::sleep_for(std::chrono::seconds(3));  // transient-local: late joiners too
      return 0;
    }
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
      dds::Writer<msg::Action> writer(
          p, topic, ros2_qos ? dds::Profile::kRos2Default : dds::Profile::kLockstep);
      wait_matched(writer);
      msg::Action m{};
      m.agent = agent;
      m.force[0] = NAN;
      m.force[1] = 0.5f;
      writer.Write(m);
      std::printf("wrote one action to %u matched readers\n", writer.Matched());
    } else {
      dds::Writer<msg::WorldState> writer(p, topic, dds::Profile::kSensorData);
      const auto period = std::chrono::duration<double>(1.0 / rate);
      auto next = std::chrono::steady_clock::now();
      const auto end = next + std::chrono::duration<double>(duration);
      const auto step = std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
      for (uint32_t k = 0; std::chrono::steady_clock::now() < end; ++k) {
        msg::WorldState m{};
        m.step = k;
        dds::Check(
            dds_write_ts(writer.handle(), &m, dds_time() - static_cast<dds_time_t>(age * 1e9)),
            "write " + topic);
        // On a fixed schedule (the rate), but never sooner than half a period after this write:
        // a write delayed by the machine's load is not followed by one a few ms later.
        next = std::max(next + step, std::chrono::steady_clock::now() + step / 2);
        std::this_thread::sleep_until(next);
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));  // let reliable samples out
    return 0;
  });
}
