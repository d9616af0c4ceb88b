// rdh_topic's pieces: the DDS <-> ROS 2 name mapping, namespaces read from status topics, pub's
// YAML (defaults, refusals naming the field) and echo's printing of it, and the raw type that
// reads any type's samples as bytes (in one process, over Cyclone's local delivery).
#include <dds/ddsi/ddsi_serdata.h>
#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "nodes/base/input_error.h"
#include "nodes/dds/dds.h"
#include "nodes/inspect/discovery.h"
#include "nodes/inspect/interfaces.h"
#include "nodes/inspect/mcap.h"
#include "nodes/inspect/raw.h"
#include "nodes/inspect/samples.h"
#include "tests/nodes/inspect/raw_sample.h"

namespace rdh::nodes::inspect {
namespace {

TEST(Names, MapBetweenDdsAndRos2) {
  EXPECT_EQ(Ros2TopicName("rt/lab/agent_0/observation"), "/lab/agent_0/observation");
  EXPECT_EQ(DdsTopicName("/lab/agent_0/observation"), "rt/lab/agent_0/observation");
  EXPECT_EQ(DdsTopicName("rt/world/state"), "rt/world/state");
  EXPECT_EQ(Ros2TypeName("rdhnet_msgs::msg::dds_::Observation_"), "rdhnet_msgs/msg/Observation");
  EXPECT_EQ(Ros2TypeName("SomeVendorType"), "SomeVendorType");
  EXPECT_EQ(DdsTypeName("rdhnet_msgs/msg/Observation"), "rdhnet_msgs::msg::dds_::Observation_");
  EXPECT_EQ(DdsTypeName("std_msgs/msg/String"), "std_msgs::msg::dds_::String_");
  EXPECT_EQ(DdsTypeName("SomeVendorType"), "SomeVendorType");
  EXPECT_EQ(DdsTypeName("/msg/"), "/msg/");
}

TEST(Names, NamespaceComesFromTheNodesOwnStatusTopic) {
  Discovery d;
  for (const char* name : {"agent_0", "sim", "tool"}) {
    Node n;
    n.key = std::string(1, name[0]), n.name = name;
    d.nodes.push_back(n);
  }
  const auto writer = [](std::string key, std::string topic) {
    Endpoint e;
    e.writer = true, e.participant_key = std::move(key), e.topic = std::move(topic);
    return e;
  };
  d.endpoints = {writer("a", "rt/lab/run2/agent_0/action"),
                 writer("a", "rt/lab/run2/agent_0/status"), writer("s", "rt/sim/status"),
                 writer("t", "rt/other/agent_0/status")};
  SetNamespaces(d);
  EXPECT_EQ(d.nodes[0].FullName(), "/lab/run2/agent_0");
  EXPECT_EQ(d.nodes[1].FullName(), "/sim");
  EXPECT_EQ(d.nodes[2].FullName(), "/tool");  // another node's status is not its own
}

TEST(PubYaml, ObservationFieldsAndDefaults) {
  ObservationSample s = ParseObservation(YAML::Load(
      "{agent: 2, step: 3, test: true, own_velocity: [0.5, -1], others: [{kind: 2, x: 0.25}]}"));
  const msg::Observation& m = s.Bind();
  EXPECT_EQ(m.agent, 2u);
  EXPECT_EQ(m.step, 3u);
  EXPECT_EQ(m.episode, 0u);
  EXPECT_TRUE(m.test);
  EXPECT_FLOAT_EQ(m.own_velocity[1], -1.0f);
  ASSERT_EQ(m.others._length, 1u);
  EXPECT_EQ(m.others._buffer[0].kind, 2);
  EXPECT_FLOAT_EQ(m.others._buffer[0].x, 0.25f);
  EXPECT_FLOAT_EQ(m.others._buffer[0].vy, 0.0f);
  EXPECT_EQ(m.own_position._length, 0u);
  // echo prints what pub parsed
  const std::string text =
      KnownTypes().at(dds::MsgType<msg::Observation>::descriptor()->m_typename).print(&m, false);
  EXPECT_NE(text.find("- {kind: 2, x: 0.25, y: 0, vx: 0, vy: 0}"), std::string::npos) << text;
}

TEST(PubYaml, ActionFields) {
  const msg::Action a =
      ParseAction(YAML::Load("{agent: 1, policy_version: 9, force: [0.1, -0.2]}"));
  EXPECT_EQ(a.agent, 1u);
  EXPECT_EQ(a.policy_version, 9u);
  EXPECT_FLOAT_EQ(a.force[1], -0.2f);
}

// The message of the InputError `parse` throws.
template <typename F>
std::string Refusal(F parse) {
  try {
    parse();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(PubYaml, RefusesNamingTheField) {
  EXPECT_NE(Refusal([] {
              ParseObservation(YAML::Load("{agent: 0, speed: 1}"));
            }).find("Observation: unknown field 'speed'"),
            std::string::npos);
  EXPECT_NE(Refusal([] {
              ParseObservation(YAML::Load("{own_velocity: [1, 2, 3]}"));
            }).find("Observation.own_velocity: expected 2 numbers, got 3"),
            std::string::npos);
  EXPECT_NE(Refusal([] {
              ParseObservation(YAML::Load("{others: [{kind: 0, z: 1}]}"));
            }).find("Observation.others[0]: unknown field 'z'"),
            std::string::npos);
  EXPECT_NE(Refusal([] { ParseAction(YAML::Load("{step: -3}")); }).find("Action.step: cannot read"),
            std::string::npos);
  EXPECT_NE(Refusal([] { ParseAction(YAML::Load("[1, 2]")); }).find("Action: expected a mapping"),
            std::string::npos);
}

TEST(Raw, NamesTheEncapsulation) {
  EXPECT_EQ(EncapsulationName({0x00, 0x01, 0x00, 0x00}), "CDR_LE");
  EXPECT_EQ(EncapsulationName({0x00, 0x00, 0x00, 0x00}), "CDR_BE");
  EXPECT_EQ(EncapsulationName({0x00, 0x0b, 0x00, 0x00}), "PL_CDR2_LE");
  EXPECT_EQ(EncapsulationName({0x00, 0x0c, 0x00, 0x00}), "?");
  EXPECT_EQ(EncapsulationName({0x00, 0x01}), "?");  // shorter than a header
}

TEST(Raw, PrintsAHexDumpWithItsText) {
  // std_msgs/String "Hello World: 7" as a ROS 2 talker sends it (CDR, little-endian).
  std::vector<uint8_t> b = {0x00, 0x01, 0x00, 0x00, 0x0f, 0x00, 0x00, 0x00};
  for (char c : std::string("Hello World: 7")) b.push_back(static_cast<uint8_t>(c));
  b.push_back(0);  // the string's NUL (its length, 15, counts it)
  b.push_back(0);  // padding to a multiple of 4
  const std::string text = PrintRaw("std_msgs::msg::dds_::String_", b, 0);
  EXPECT_EQ(text,
            "type: std_msgs::msg::dds_::String_\nsize: 24\nencapsulation: CDR_LE\ndata: |\n"
            "  0000: 00 01 00 00 0f 00 00 00 48 65 6c 6c 6f 20 57 6f  |........Hello Wo|\n"
            "  0010: 72 6c 64 3a 20 37 00 00                          |rld: 7..|\n");
  EXPECT_NO_THROW(YAML::Load(text));  // what echo prints reads as YAML
  const std::string cut = PrintRaw("T", b, 16);
  EXPECT_NE(cut.find("|........Hello Wo|\n  ... 8 more bytes (--full shows all)\n"),
            std::string::npos)
      << cut;
}

// One Action written with the project's type in `representation` (XCDR1 or XCDR2), read through
// a raw topic of the same type name: the bytes of its CDR form, header included.
std::vector<uint8_t> RawRoundTrip(dds_data_representation_id_t representation) {
  const uint32_t domain = 180 + static_cast<uint32_t>(getpid() % 40);
  dds::Participant writer_side("raw_test_writer", domain), reader_side("raw_test_reader", domain);
  const std::string topic = "rt/raw_test/agent_3/action_" + std::to_string(representation);
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  const dds_entity_t raw_topic =
      CreateRawTopic(reader_side.handle(), topic, "rdhnet_msgs::msg::dds_::Action_", false);
  const dds_entity_t reader = dds_create_reader(reader_side.handle(), raw_topic, q, nullptr);
  dds_qset_data_representation(q, 1, &representation);
  const dds_entity_t writer = dds_create_writer(
      writer_side.handle(), writer_side.Topic(dds::MsgType<msg::Action>::descriptor(), topic), q,
      nullptr);
  dds_delete_qos(q);
  EXPECT_GT(reader, 0) << dds_strretcode(reader);
  EXPECT_GT(writer, 0) << dds_strretcode(writer);
  EXPECT_EQ(AwaitMatch(writer), 1u) << "the raw reader matches a typed writer by type name";

  msg::Action a{};
  a.agent = 3, a.episode = 11, a.step = 24, a.policy_version = 0x0102030405060708ull;
  a.force[0] = 0.5f, a.force[1] = -1.0f;
  EXPECT_EQ(dds_write(writer, &a), DDS_RETCODE_OK);
  return TakeRawBytes(reader);
}

// Checks the Action's fields in `bytes`, policy_version at `version_at`.
void ExpectAction(const std::vector<uint8_t>& bytes, size_t version_at) {
  ASSERT_EQ(bytes.size(), version_at + 8u + 8u);
  uint32_t agent = 0, episode = 0, step = 0;
  uint64_t version = 0;
  float force[2] = {};
  std::memcpy(&agent, &bytes[4], 4);
  std::memcpy(&episode, &bytes[8], 4);
  std::memcpy(&step, &bytes[12], 4);
  std::memcpy(&version, &bytes[version_at], 8);
  std::memcpy(force, &bytes[version_at + 8], 8);
  EXPECT_EQ(agent, 3u);
  EXPECT_EQ(episode, 11u);
  EXPECT_EQ(step, 24u);
  EXPECT_EQ(version, 0x0102030405060708ull);
  EXPECT_EQ(force[0], 0.5f);
  EXPECT_EQ(force[1], -1.0f);
}

TEST(Raw, ReadsAnotherTypesSamplesAsTheirBytes) {
  const std::vector<uint8_t> bytes = RawRoundTrip(DDS_DATA_REPRESENTATION_XCDR1);
  EXPECT_EQ(EncapsulationName(bytes), "CDR_LE");
  // Header, agent, episode, step (u32), padding: XCDR1 aligns policy_version (u64) to 8.
  ExpectAction(bytes, 4 + 12 + 4);
}

// XCDR2 (a writer may offer it instead of XCDR1) arrives as well.
TEST(Raw, ReadsXcdr2Writers) {
  const std::vector<uint8_t> bytes = RawRoundTrip(DDS_DATA_REPRESENTATION_XCDR2);
  EXPECT_EQ(EncapsulationName(bytes), "CDR2_LE");
  ExpectAction(bytes, 4 + 12);  // XCDR2 aligns 8-byte members to 4: no padding
}

// The members of the one struct of an IDL file, whitespace-normalised ("sequence<float> flat").
std::vector<std::string> IdlMembers(const std::filesystem::path& idl) {
  std::ifstream in(idl);
  std::string line;
  std::vector<std::string> members;
  bool inside = false;
  while (std::getline(in, line)) {
    line = line.substr(0, line.find("//"));
    if (line.find("struct ") != std::string::npos) {
      inside = true;
      continue;
    }
    if (!inside) continue;
    if (line.find("};") != std::string::npos) break;
    line = std::regex_replace(line, std::regex("\\s+"), " ");
    line = std::regex_replace(line, std::regex("^ | ?; ?$"), "");
    if (!line.empty()) members.push_back(line);
  }
  return members;
}

// The ROS 2 interface package (built by rosidl in the ros2 tests, Ros2.idl) and the IDL the
// runtime is built from must say the same: a ROS 2 node built from the .msg files reads the same
// bytes only if every field's rosidl IDL is the member the project's IDL declares, in the same
// order. (idl/dds/ also holds rmw_dds_common's graph message, which has no .msg here.)
TEST(Interfaces, EveryMsgMatchesItsIdl) {
  const std::filesystem::path dds = std::filesystem::path(RDH_SOURCE_DIR) / "idl" / "dds";
  size_t idl_files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dds)) {
    if (e.path().extension() != ".idl") continue;
    std::ifstream in(e.path());
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    idl_files += text.find("module rdhnet_msgs") != std::string::npos;
  }
  EXPECT_EQ(Interfaces().size(), idl_files) << "a .msg for every idl/dds file and back";
  for (const auto& [name, text] : Interfaces()) {
    const std::filesystem::path idl = dds / (name + ".idl");
    ASSERT_TRUE(std::filesystem::exists(idl)) << name << ".msg has no " << idl;
    std::vector<std::string> from_msg;
    for (const MsgField& f : MsgFields(text)) from_msg.push_back(IdlDeclaration(f));
    EXPECT_EQ(from_msg, IdlMembers(idl)) << name;
  }
}

TEST(Interfaces, MapFieldsAsRosidlDoes) {
  EXPECT_EQ(IdlDeclaration({"float32[2]", "force"}), "float force[2]");
  EXPECT_EQ(IdlDeclaration({"float64[]", "returns"}), "sequence<double> returns");
  EXPECT_EQ(IdlDeclaration({"bool", "test"}), "boolean test");
  EXPECT_EQ(IdlDeclaration({"uint8[<=16]", "id"}), "sequence<uint8, 16> id");
  EXPECT_EQ(IdlDeclaration({"string<=256", "node"}), "string<256> node");
  EXPECT_EQ(IdlDeclaration({"ObservedEntity[]", "others"}),
            "sequence<rdhnet_msgs::msg::dds_::ObservedEntity_> others");
  const auto fields = MsgFields("# c\nuint8 KIND_AGENT=0\nuint8 kind  # the kind\n\nfloat64 x\n");
  ASSERT_EQ(fields.size(), 2u);  // the constant and the comments are not fields
  EXPECT_EQ(fields[0].name, "kind");
  EXPECT_EQ(fields[1].type, "float64");
}

TEST(Interfaces, ShowExpandsNestedMessagesAsRos2Does) {
  const std::string text = ShowInterface("rdhnet_msgs/msg/Observation");
  EXPECT_NE(text.find("ObservedEntity[] others\n\t# "), std::string::npos) << text;
  EXPECT_NE(text.find("\n\tfloat32 vy\nfloat32[] flat\n"), std::string::npos) << text;
  EXPECT_EQ(ShowInterface("rdhnet_msgs::msg::dds_::Observation_"), text);
  EXPECT_EQ(ShowInterface("Observation"), text);
  EXPECT_THROW(ShowInterface("Obs"), InputError);
}

// The schema ros2 bag stores: the definition, then each message it uses once, under its
// "MSG:" line, at any depth.
TEST(Interfaces, Ros2MsgSchemaAppendsEachNestedMessageOnce) {
  const std::string s = Ros2MsgSchema("rdhnet_msgs/msg/Observation");
  ASSERT_EQ(s.rfind(Interfaces().at("Observation"), 0), 0u);
  const std::string sep = "\n" + std::string(80, '=') + "\nMSG: rdhnet_msgs/msg/ObservedEntity\n";
  ASSERT_NE(s.find(sep), std::string::npos) << s;
  EXPECT_EQ(s.find(sep), s.rfind(sep));
  EXPECT_EQ(s.substr(s.find(sep) + sep.size()), Interfaces().at("ObservedEntity"));
  EXPECT_EQ(Ros2MsgSchema("Action"), Interfaces().at("Action"));  // nothing nested
  EXPECT_EQ(Ros2MsgSchema("std_msgs/msg/String"), "");
}

std::filesystem::path TempFile(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("rdh_inspect_test_" + std::to_string(getpid()) + "_" + name);
}

// Each compression: what the writer wrote, the reader gets back, message by message; and the
// summary alone (read from the footer) says the same of channels, counts and times.
TEST(Mcap, WritesWhatItsReaderGetsBack) {
  for (const McapCompression compression :
       {McapCompression::kNone, McapCompression::kZstd, McapCompression::kLz4}) {
    SCOPED_TRACE(McapCompressionName(compression));
    const auto file = TempFile("a.mcap");
    const std::vector<uint8_t> bytes = {0, 1, 0, 0, 7, 7};
    uint16_t a = 0, c = 0;
    {
      McapWriterOptions o;
      o.compression = compression;
      McapWriter w(file, o);
      a = w.AddChannel("/agent_0/action", "rdhnet_msgs/msg/Action", Ros2MsgSchema("Action"),
                       "- history: keep_last\n");
      c = w.AddChannel("/chatter", "std_msgs/msg/String", "", "");  // no definition, no QoS
      w.Write(a, 0, 2000, 1000, bytes);
      w.Write(c, 0, 5000, 4000, bytes);
      w.Write(a, 1, 3000, 2500, std::vector<uint8_t>(40, 1));
    }  // closed by the destructor
    const McapFile read = ReadMcap(file);
    const McapInfo& info = read.info;
    EXPECT_EQ(info.profile, "ros2");
    EXPECT_EQ(info.messages, 3u);
    EXPECT_EQ(info.first_log_time, 2000u);
    EXPECT_EQ(info.last_log_time, 5000u);
    EXPECT_EQ(info.chunks, 1u);
    EXPECT_EQ(info.compressions, std::vector<std::string>{McapCompressionName(compression)});
    ASSERT_EQ(info.channels.size(), 2u);
    EXPECT_EQ(info.channels[0].topic, "/agent_0/action");
    EXPECT_EQ(info.channels[0].type, "rdhnet_msgs/msg/Action");
    EXPECT_EQ(info.channels[0].schema_encoding, "ros2msg");
    EXPECT_EQ(info.channels[0].schema, Interfaces().at("Action"));
    EXPECT_EQ(info.channels[0].message_encoding, "cdr");
    EXPECT_EQ(info.channels[0].messages, 2u);
    EXPECT_EQ(info.channels[0].bytes, 46u);
    EXPECT_EQ(info.channels[0].offered_qos_profiles, "- history: keep_last\n");
    EXPECT_EQ(info.channels[1].offered_qos_profiles, "");
    EXPECT_EQ(info.channels[1].type, "std_msgs/msg/String");  // named, with no definition
    EXPECT_EQ(info.channels[1].schema_encoding, "");
    EXPECT_EQ(info.channels[1].schema, "");
    EXPECT_EQ(info.channels[1].messages, 1u);
    // The messages in the order written, each with its times, sequence and bytes.
    ASSERT_EQ(read.messages.size(), 3u);
    EXPECT_EQ(read.messages[0].channel, a);
    EXPECT_EQ(read.messages[1].channel, c);
    EXPECT_EQ(read.messages[1].log_time, 5000u);
    EXPECT_EQ(read.messages[1].publish_time, 4000u);
    EXPECT_EQ(read.messages[2].sequence, 1u);
    EXPECT_EQ(info.first_publish_time, 1000u);
    const auto data = read.Data(read.messages[1]);
    EXPECT_EQ(std::vector<uint8_t>(data.begin(), data.end()), bytes);
    EXPECT_EQ(read.Data(read.messages[2]).size(), 40u);
    EXPECT_EQ(read.cut_at, 0u);

    const std::optional<McapInfo> summary = ReadMcapSummary(file);
    ASSERT_TRUE(summary);
    EXPECT_TRUE(summary->from_summary);
    EXPECT_EQ(summary->profile, "ros2");
    EXPECT_EQ(summary->messages, 3u);
    EXPECT_EQ(summary->first_log_time, 2000u);
    EXPECT_EQ(summary->last_log_time, 5000u);
    EXPECT_EQ(summary->chunks, 1u);
    EXPECT_EQ(summary->compressions, info.compressions);
    ASSERT_EQ(summary->channels.size(), 2u);
    for (size_t i = 0; i < 2; ++i) {
      EXPECT_EQ(summary->channels[i].topic, info.channels[i].topic);
      EXPECT_EQ(summary->channels[i].type, info.channels[i].type);
      EXPECT_EQ(summary->channels[i].schema, info.channels[i].schema);
      EXPECT_EQ(summary->channels[i].offered_qos_profiles, info.channels[i].offered_qos_profiles);
      EXPECT_EQ(summary->channels[i].messages, info.channels[i].messages);
    }

    // Cut short, or not MCAP at all: refused, naming the file; no summary to read.
    const auto size = std::filesystem::file_size(file);
    std::filesystem::resize_file(file, size - 20);
    try {
      ReadMcap(file);
      FAIL() << "a cut file was read";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(file.string() + ": not an MCAP file"), std::string::npos)
          << e.what();
    }
    EXPECT_FALSE(ReadMcapSummary(file));
    std::ofstream(file) << "not mcap";
    EXPECT_THROW(ReadMcap(file), InputError);
    EXPECT_THROW(ReadMcapSummary(file), InputError);
    std::filesystem::remove(file);
  }
  EXPECT_THROW(ParseMcapCompression("gzip"), InputError);
}

// Chunks close at their size, so a long recording is many; one cut short anywhere (a recording
// killed, a disk full) still gives every message of the chunks before the cut, and those alone.
TEST(Mcap, ACutFileGivesTheMessagesOfItsWholeChunks) {
  const auto file = TempFile("cut.mcap");
  McapWriterOptions o;
  o.compression = McapCompression::kNone;  // chunks of a known size: cuts inside each
  o.chunk_size = 1000;                     // about 9 messages of 100 bytes
  std::vector<uint64_t> chunk_ends;  // the file's size after each chunk, and its messages then
  std::vector<uint64_t> messages_then;
  {
    McapWriter w(file, o);
    const uint16_t ch =
        w.AddChannel("/world/state", "rdhnet_msgs/msg/WorldState", Ros2MsgSchema("WorldState"), "");
    uint64_t last = w.bytes();
    for (uint32_t i = 0; i < 100; ++i) {
      w.Write(ch, i, 1000 + i, 900 + i, std::vector<uint8_t>(100, static_cast<uint8_t>(i)));
      if (w.bytes() != last) {  // a chunk went out
        chunk_ends.push_back(w.bytes());
        messages_then.push_back(i + 1);
        last = w.bytes();
      }
    }
  }
  ASSERT_GE(chunk_ends.size(), 8u);
  // And one more at Close, unless the last message filled one.
  EXPECT_EQ(ReadMcapSummary(file)->chunks, chunk_ends.size() + (messages_then.back() < 100));
  const std::vector<uint8_t> whole = [&] {
    std::ifstream in(file, std::ios::binary);
    return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
  }();
  for (size_t k = 0; k + 1 < chunk_ends.size(); ++k) {  // cuts inside chunk k + 1
    for (const uint64_t cut : {chunk_ends[k], chunk_ends[k] + 7, chunk_ends[k] + 300}) {
      std::ofstream(file, std::ios::binary | std::ios::trunc)
          .write(reinterpret_cast<const char*>(whole.data()), static_cast<std::streamsize>(cut));
      EXPECT_THROW(ReadMcap(file), InputError) << "cut at " << cut;
      EXPECT_FALSE(ReadMcapSummary(file));
      const McapFile got = ReadMcap(file, /*recover=*/true);
      EXPECT_EQ(got.cut_at, chunk_ends[k]) << "cut at " << cut;
      ASSERT_EQ(got.messages.size(), messages_then[k]) << "cut at " << cut;
      EXPECT_EQ(got.info.messages, messages_then[k]);
      EXPECT_EQ(got.info.channels.at(0).messages, messages_then[k]);
      const McapMessage& m = got.messages.back();
      EXPECT_EQ(m.sequence, messages_then[k] - 1);
      EXPECT_EQ(got.Data(m)[0], static_cast<uint8_t>(messages_then[k] - 1));
    }
  }
  // A chunk whose bytes changed is damaged: its CRC (or its decompression) says so.
  std::vector<uint8_t> bad = whole;
  bad[chunk_ends[0] / 2] ^= 0xFF;  // inside the first chunk's records
  std::ofstream(file, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(bad.data()), static_cast<std::streamsize>(bad.size()));
  try {
    ReadMcap(file);
    FAIL() << "a damaged chunk was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is damaged"), std::string::npos) << e.what();
  }
  std::filesystem::remove(file);
}

// Little-endian MCAP fields, for files written by hand (as other writers lay them out).
struct Le {
  std::vector<uint8_t> b;
  template <typename T>
  Le& I(T v) {
    for (size_t i = 0; i < sizeof(T); ++i) b.push_back(static_cast<uint8_t>(v >> (8 * i)));
    return *this;
  }
  Le& S(const std::string& s) {
    I(static_cast<uint32_t>(s.size()));
    b.insert(b.end(), s.begin(), s.end());
    return *this;
  }
  Le& Rec(uint8_t op, const Le& body) {
    I(op).I(static_cast<uint64_t>(body.b.size()));
    b.insert(b.end(), body.b.begin(), body.b.end());
    return *this;
  }
};

// ros2 bag record's default layout: schema, channel and messages inside an uncompressed chunk,
// then a summary section that repeats the schema and channel. Each message is read once, the
// channel once; a chunk of an unknown compression is refused by name rather than misread.
TEST(Mcap, ReadsUncompressedChunksAndASummaryOnce) {
  const auto file = TempFile("chunked.mcap");
  const auto write = [&](const std::string& compression) {
    Le schema, channel, metadata, inner, chunk, f;
    schema.I(uint16_t{1}).S("rdhnet_msgs/msg/Action").S("ros2msg").S("uint32 agent\n");
    metadata.S("offered_qos_profiles").S("- history: keep_last\n");
    channel.I(uint16_t{1}).I(uint16_t{1}).S("/agent_0/action").S("cdr");
    channel.I(static_cast<uint32_t>(metadata.b.size()));
    channel.b.insert(channel.b.end(), metadata.b.begin(), metadata.b.end());
    inner.Rec(0x03, schema).Rec(0x04, channel);
    for (uint64_t t : {100u, 200u}) {
      Le m;
      m.I(uint16_t{1}).I(uint32_t{0}).I(t).I(t - 50).I(uint32_t{0x01000000}).I(uint32_t(t));
      inner.Rec(0x05, m);
    }
    chunk.I(uint64_t{100}).I(uint64_t{200}).I(static_cast<uint64_t>(inner.b.size()));
    chunk.I(uint32_t{0}).S(compression).I(static_cast<uint64_t>(inner.b.size()));
    chunk.b.insert(chunk.b.end(), inner.b.begin(), inner.b.end());
    const uint8_t magic[] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
    f.b.assign(magic, magic + 8);
    f.Rec(0x01, Le().S("ros2").S("by hand")).Rec(0x06, chunk);
    f.Rec(0x0F, Le().I(uint32_t{0})).Rec(0x03, schema).Rec(0x04, channel);  // summary
    f.Rec(0x02, Le().I(uint64_t{0}).I(uint64_t{0}).I(uint32_t{0}));
    f.b.insert(f.b.end(), magic, magic + 8);
    std::ofstream(file, std::ios::binary)
        .write(reinterpret_cast<const char*>(f.b.data()), static_cast<std::streamsize>(f.b.size()));
  };
  write("");
  const McapFile read = ReadMcap(file);
  ASSERT_EQ(read.info.channels.size(), 1u) << "the summary's copy of the channel is not a second";
  EXPECT_EQ(read.info.channels[0].type, "rdhnet_msgs/msg/Action");
  EXPECT_EQ(read.info.channels[0].offered_qos_profiles, "- history: keep_last\n");
  EXPECT_EQ(read.info.messages, 2u);
  ASSERT_EQ(read.messages.size(), 2u);
  EXPECT_EQ(read.messages[1].log_time, 200u);
  EXPECT_EQ(read.messages[1].publish_time, 150u);
  const auto data = read.Data(read.messages[1]);
  ASSERT_EQ(data.size(), 8u);
  EXPECT_EQ(data[4], 200u);  // the message's own bytes, read inside the chunk
  write("bz2");
  try {
    ReadMcap(file);
    FAIL() << "a chunk of an unknown compression was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("compression 'bz2' is not zstd, lz4 or none"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove(file);
}

// rosbag2's offered_qos_profiles, as Jazzy's rosbag2_storage serializes a publisher's QoS
// (metadata version 9: policies by name); one list entry per writer of the topic.
TEST(Mcap, OfferedQosIsWrittenAsRosbag2WritesIt) {
  OfferedQos latched;  // the learner's status: reliable, transient-local, keep-last 1, lease 1 s
  latched.depth = 1;
  latched.transient_local = true;
  latched.lease = 1'000'000'000;
  OfferedQos sensor;  // the world state: best effort, keep-last 5, infinite lease
  sensor.depth = 5;
  sensor.reliable = false;
  EXPECT_EQ(Rosbag2QosProfiles(std::vector<OfferedQos>{latched}),
            "- history: keep_last\n"
            "  depth: 1\n"
            "  reliability: reliable\n"
            "  durability: transient_local\n"
            "  deadline:\n    sec: 9223372036\n    nsec: 854775807\n"
            "  lifespan:\n    sec: 9223372036\n    nsec: 854775807\n"
            "  liveliness: automatic\n"
            "  liveliness_lease_duration:\n    sec: 1\n    nsec: 0\n"
            "  avoid_ros_namespace_conventions: false\n");
  OfferedQos all;  // keep-all writes depth 0, as rmw reports it
  all.keep_all = true;
  all.depth = 64;
  all.deadline = 2'500'000'000;
  const std::string two = Rosbag2QosProfiles(std::vector<OfferedQos>{sensor, all});
  EXPECT_NE(two.find("- history: keep_last\n  depth: 5\n  reliability: best_effort\n"
                     "  durability: volatile\n"),
            std::string::npos)
      << two;
  EXPECT_NE(two.find("- history: keep_all\n  depth: 0\n"), std::string::npos) << two;
  EXPECT_NE(two.find("  deadline:\n    sec: 2\n    nsec: 500000000\n"), std::string::npos) << two;
  EXPECT_EQ(Rosbag2QosProfiles({}), "");
}

}  // namespace
}  // namespace rdh::nodes::inspect
