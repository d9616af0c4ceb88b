#pragma once
// The world as a 3-D scene that the 3D panels of Foxglove, Lichtblick and RViz draw with no
// set-up: a visualization_msgs/msg/MarkerArray (ROS 2 Jazzy's definition) holding each entity of
// a world state as a flat cylinder, a disk from above, at its radius and in its kind's colour (as
// rdh_render draws it; nodes/base/palette.h), plus a line of text over the world with the
// episode, step and return. The frame is "world": x and y are the world's axes, z is up.
// `rdh_topic bridge` offers it beside every world state topic, `bag record --scene` records it.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace rdh::nodes::inspect {

// A world state's fields (rdhnet_msgs/msg/WorldState), read from its serialized bytes.
struct WorldEntity {
  uint8_t kind = 0;
  double x = 0, y = 0, vx = 0, vy = 0, radius = 0;
};
struct WorldSnapshot {
  uint32_t episode = 0, step = 0;
  bool test = false;
  double reward = 0, episode_return = 0;
  std::vector<WorldEntity> entities;
};

// A serialized world state (CDR_LE, with its encapsulation header, as it comes over DDS);
// nullopt for bytes that are not one.
std::optional<WorldSnapshot> DecodeWorldState(std::span<const uint8_t> bytes);

// The scene of `w`, serialized as ROS 2 would (CDR_LE with its header), its markers stamped
// `time_ns` (ns since the epoch). The first marker deletes every marker drawn before, so a
// panel shows only this state.
std::vector<uint8_t> SceneMarkers(const WorldSnapshot& w, uint64_t time_ns);

inline constexpr const char* kSceneType = "visualization_msgs/msg/MarkerArray";
inline constexpr const char* kSceneFrame = "world";
// The scene type's definition as a ros2msg schema: MarkerArray, then each message it uses, each
// named as the field that uses it writes it (MSG: std_msgs/Header), as rosbag2 writes them.
const std::string& SceneSchema();

// Where the scene of a world state topic goes: rt/lab/world/state -> rt/lab/world/scene (DDS
// names; a ROS 2 name maps the same way). Empty when `topic` is not a world state topic.
std::string SceneTopic(const std::string& topic);

}  // namespace rdh::nodes::inspect
