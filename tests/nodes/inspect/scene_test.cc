// The bridge's scene (nodes/inspect/scene.h): a world state read from the bytes Cyclone writes
// for the project's type, turned into a MarkerArray whose CDR reads back field by field in
// Jazzy's Marker layout, and bytes that are not a world state refused.
#include "nodes/inspect/scene.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <vector>

#include "nodes/base/palette.h"
#include "nodes/dds/dds.h"
#include "nodes/inspect/cdr.h"
#include "nodes/inspect/raw.h"
#include "tests/nodes/inspect/raw_sample.h"

namespace rdh::nodes::inspect {
namespace {

// A world state of 3 entities written by the project's typed writer and read raw: its CDR bytes.
std::vector<uint8_t> CycloneWorldState() {
  const uint32_t domain = 140 + static_cast<uint32_t>(getpid() % 40);
  dds::Participant writer_side("scene_test_writer", domain),
      reader_side("scene_test_reader", domain);
  const std::string topic = "rt/scene_test/world/state";
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  const dds_entity_t reader = dds_create_reader(
      reader_side.handle(),
      CreateRawTopic(reader_side.handle(), topic, "rdhnet_msgs::msg::dds_::WorldState_", false), q,
      nullptr);
  const dds_entity_t writer = dds_create_writer(
      writer_side.handle(), writer_side.Topic(dds::MsgType<msg::WorldState>::descriptor(), topic),
      q, nullptr);
  dds_delete_qos(q);
  EXPECT_EQ(AwaitMatch(writer), 1u);
  std::vector<msg::Entity> entities(3);
  entities[0] = {0, 0.25, -0.5, 0.1, 0.2, 0.15};  // agent
  entities[1] = {2, -1.0, 0.75, 0.0, 0.0, 0.05};  // landmark
  entities[2] = {3, 0.125, 0.5, 0.0, 0.0, 0.3};   // obstacle
  msg::WorldState w{};
  w.episode = 12, w.step = 7, w.test = true, w.reward = -1.5, w.episode_return = -9.25;
  dds::Borrow(w.entities, entities);
  EXPECT_EQ(dds_write(writer, &w), DDS_RETCODE_OK);
  return TakeRawBytes(reader);
}

TEST(Scene, ReadsTheWorldStateCycloneWrites) {
  const std::vector<uint8_t> bytes = CycloneWorldState();
  ASSERT_FALSE(bytes.empty());
  const std::optional<WorldSnapshot> w = DecodeWorldState(bytes);
  ASSERT_TRUE(w.has_value());
  EXPECT_EQ(w->episode, 12u);
  EXPECT_EQ(w->step, 7u);
  EXPECT_TRUE(w->test);
  EXPECT_EQ(w->reward, -1.5);
  EXPECT_EQ(w->episode_return, -9.25);
  ASSERT_EQ(w->entities.size(), 3u);
  EXPECT_EQ(w->entities[0].kind, 0);
  EXPECT_EQ(w->entities[0].x, 0.25);
  EXPECT_EQ(w->entities[0].vy, 0.2);
  EXPECT_EQ(w->entities[1].kind, 2);
  EXPECT_EQ(w->entities[1].y, 0.75);
  EXPECT_EQ(w->entities[2].radius, 0.3);

  // Cut short anywhere, or with another encapsulation, it is refused, never read past its end.
  for (size_t n = 0; n + 1 < bytes.size(); n += 3) {
    EXPECT_FALSE(DecodeWorldState({bytes.data(), n}).has_value()) << "cut at " << n;
  }
  std::vector<uint8_t> big_endian = bytes;
  big_endian[1] = 0x00;
  EXPECT_FALSE(DecodeWorldState(big_endian).has_value());
  // A sequence length no buffer could hold is refused before anything is allocated.
  std::vector<uint8_t> huge = bytes;
  const uint32_t n = 0x7fffffff;
  std::memcpy(&huge[4 + 32], &n, 4);  // entities' length, after 2 x uint32, bool, 2 x float64
  EXPECT_FALSE(DecodeWorldState(huge).has_value());
}

// One Marker read back in Jazzy's field order.
struct MarkerRead {
  int32_t sec = 0;
  uint32_t nanosec = 0;
  std::string frame, ns, text;
  int32_t id = 0, type = 0, action = 0;
  double pose[7] = {}, scale[3] = {};
  float colour[4] = {};
};

MarkerRead ReadMarker(CdrReader& r) {
  MarkerRead m;
  m.sec = r.Get<int32_t>();
  m.nanosec = r.Get<uint32_t>();
  m.frame = r.GetString();
  m.ns = r.GetString();
  m.id = r.Get<int32_t>();
  m.type = r.Get<int32_t>();
  m.action = r.Get<int32_t>();
  for (double& v : m.pose) v = r.Get<double>();
  for (double& v : m.scale) v = r.Get<double>();
  for (float& v : m.colour) v = r.Get<float>();
  EXPECT_EQ(r.Get<int32_t>(), 0);  // lifetime
  EXPECT_EQ(r.Get<uint32_t>(), 0u);
  EXPECT_FALSE(r.GetBool());            // frame_locked
  EXPECT_EQ(r.GetLength(24), 0u);       // points
  EXPECT_EQ(r.GetLength(16), 0u);       // colors
  EXPECT_EQ(r.GetString(), "");         // texture_resource
  r.Get<int32_t>(), r.Get<uint32_t>();  // texture's header
  EXPECT_EQ(r.GetString(), "");
  EXPECT_EQ(r.GetString(), "");   // its format
  EXPECT_EQ(r.GetLength(1), 0u);  // its data
  EXPECT_EQ(r.GetLength(8), 0u);  // uv_coordinates
  m.text = r.GetString();
  EXPECT_EQ(r.GetString(), "");  // mesh_resource
  EXPECT_EQ(r.GetString(), "");  // mesh_file
  EXPECT_EQ(r.GetLength(1), 0u);
  EXPECT_FALSE(r.GetBool());  // mesh_use_embedded_materials
  return m;
}

TEST(Scene, MarkersOfEveryEntityInItsColourAtItsPlace) {
  const std::optional<WorldSnapshot> w = DecodeWorldState(CycloneWorldState());
  ASSERT_TRUE(w.has_value());
  const uint64_t stamp = 1700000000123456789ull;
  const std::vector<uint8_t> bytes = SceneMarkers(*w, stamp);
  CdrReader r(bytes);
  ASSERT_EQ(r.GetLength(100), 5u);  // delete-all, 3 disks, the text
  const MarkerRead clear = ReadMarker(r);
  EXPECT_EQ(clear.action, 3);  // DELETEALL
  for (size_t i = 0; i < 3; ++i) {
    const MarkerRead m = ReadMarker(r);
    const WorldEntity& e = w->entities[i];
    EXPECT_EQ(m.sec, 1700000000);
    EXPECT_EQ(m.nanosec, 123456789u);
    EXPECT_EQ(m.frame, "world");
    EXPECT_EQ(m.ns, i == 0 ? "agent" : i == 1 ? "landmark" : "obstacle");
    EXPECT_EQ(m.id, static_cast<int32_t>(i));
    EXPECT_EQ(m.type, 3);  // CYLINDER
    EXPECT_EQ(m.action, 0);
    EXPECT_EQ(m.pose[0], e.x);
    EXPECT_EQ(m.pose[1], e.y);
    EXPECT_EQ(m.pose[6], 1.0);  // orientation w: upright
    EXPECT_EQ(m.scale[0], 2 * e.radius);
    EXPECT_EQ(m.scale[1], 2 * e.radius);
    const Rgb rgb = KindRgb(e.kind);
    EXPECT_FLOAT_EQ(m.colour[0], rgb.r / 255.f);
    EXPECT_FLOAT_EQ(m.colour[1], rgb.g / 255.f);
    EXPECT_FLOAT_EQ(m.colour[2], rgb.b / 255.f);
    EXPECT_EQ(m.colour[3], 1.f);
  }
  const MarkerRead text = ReadMarker(r);
  EXPECT_EQ(text.type, 9);  // TEXT_VIEW_FACING
  EXPECT_EQ(text.text, "test episode 12  step 7  return -9.2");
  EXPECT_TRUE(r.ok());
  EXPECT_TRUE(r.AtEnd());
}

TEST(Scene, TopicAndSchema) {
  EXPECT_EQ(SceneTopic("rt/lab/world/state"), "rt/lab/world/scene");
  EXPECT_EQ(SceneTopic("/world/state"), "/world/scene");
  EXPECT_EQ(SceneTopic("rt/lab/underworld/state"), "");
  EXPECT_EQ(SceneTopic("rt/lab/world/status"), "");
  const std::string& s = SceneSchema();
  EXPECT_EQ(s.rfind("Marker[] markers\n", 0), 0u);
  for (const char* dep : {"visualization_msgs/Marker", "std_msgs/Header", "builtin_interfaces/Time",
                          "geometry_msgs/Pose", "geometry_msgs/Point", "geometry_msgs/Quaternion",
                          "geometry_msgs/Vector3", "std_msgs/ColorRGBA",
                          "builtin_interfaces/Duration", "sensor_msgs/CompressedImage",
                          "visualization_msgs/UVCoordinate", "visualization_msgs/MeshFile"}) {
    EXPECT_NE(s.find(std::string(80, '=') + "\nMSG: " + dep + "\n"), std::string::npos) << dep;
  }
}

}  // namespace
}  // namespace rdh::nodes::inspect
