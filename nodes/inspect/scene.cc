#include "nodes/inspect/scene.h"

#include <algorithm>
#include <cstdio>

#include "nodes/base/palette.h"
#include "nodes/inspect/cdr.h"

namespace rdh::nodes::inspect {
namespace {

// visualization_msgs/msg/Marker's type and action constants used here.
constexpr int32_t kCylinder = 3, kTextViewFacing = 9;
constexpr int32_t kAdd = 0, kDeleteAll = 3;
constexpr double kDiskHeight = 0.02;  // [m] how thick a disk is drawn

const char* KindName(uint8_t kind) {
  switch (kind) {
    case 0:
      return "agent";
    case 1:
      return "prey";
    case 2:
      return "landmark";
    case 3:
      return "obstacle";
  }
  return "other";
}

struct Colour {
  float r, g, b, a;
};

struct MarkerSpec {
  std::string ns;
  int32_t id = 0, type = kCylinder, action = kAdd;
  double x = 0, y = 0, z = 0;
  double sx = 0, sy = 0, sz = 0;
  Colour colour{0, 0, 0, 0};
  std::string text;
};

void PutTime(CdrWriter& w, uint64_t time_ns) {  // builtin_interfaces/Time
  w.Put<int32_t>(static_cast<int32_t>(time_ns / 1000000000ull));
  w.Put<uint32_t>(static_cast<uint32_t>(time_ns % 1000000000ull));
}

// One visualization_msgs/msg/Marker, every field in its order of the Jazzy definition.
void PutMarker(CdrWriter& w, const MarkerSpec& m, uint64_t time_ns) {
  PutTime(w, time_ns);  // header
  w.PutString(kSceneFrame);
  w.PutString(m.ns);
  w.Put<int32_t>(m.id);
  w.Put<int32_t>(m.type);
  w.Put<int32_t>(m.action);
  for (double v : {m.x, m.y, m.z, 0.0, 0.0, 0.0, 1.0}) w.Put<double>(v);  // pose
  for (double v : {m.sx, m.sy, m.sz}) w.Put<double>(v);                   // scale
  for (float v : {m.colour.r, m.colour.g, m.colour.b, m.colour.a}) w.Put<float>(v);
  w.Put<int32_t>(0);  // lifetime: forever (the next scene deletes it)
  w.Put<uint32_t>(0);
  w.PutBool(false);  // frame_locked
  w.PutLength(0);    // points
  w.PutLength(0);    // colors
  w.PutString("");   // texture_resource
  PutTime(w, 0);     // texture: sensor_msgs/CompressedImage, empty
  w.PutString("");
  w.PutString("");
  w.PutLength(0);
  w.PutLength(0);       // uv_coordinates
  w.PutString(m.text);  // text
  w.PutString("");      // mesh_resource
  w.PutString("");      // mesh_file: visualization_msgs/msg/MeshFile, empty
  w.PutLength(0);
  w.PutBool(false);  // mesh_use_embedded_materials
}

}  // namespace

std::optional<WorldSnapshot> DecodeWorldState(std::span<const uint8_t> bytes) {
  CdrReader r(bytes);
  WorldSnapshot w;
  w.episode = r.Get<uint32_t>();
  w.step = r.Get<uint32_t>();
  w.test = r.GetBool();
  w.reward = r.Get<double>();
  w.episode_return = r.Get<double>();
  const uint32_t n = r.GetLength(/*kind, then 5 doubles:*/ 41);
  w.entities.resize(n);
  for (WorldEntity& e : w.entities) {
    e.kind = r.Get<uint8_t>();
    e.x = r.Get<double>();
    e.y = r.Get<double>();
    e.vx = r.Get<double>();
    e.vy = r.Get<double>();
    e.radius = r.Get<double>();
  }
  if (!r.ok()) return std::nullopt;
  return w;
}

std::vector<uint8_t> SceneMarkers(const WorldSnapshot& w, uint64_t time_ns) {
  std::vector<MarkerSpec> markers;
  MarkerSpec clear;
  clear.action = kDeleteAll;
  markers.push_back(clear);
  double lo_x = 0, hi_x = 0, hi_y = 0;
  for (size_t i = 0; i < w.entities.size(); ++i) {
    const WorldEntity& e = w.entities[i];
    const Rgb rgb = KindRgb(e.kind);
    MarkerSpec m;
    m.ns = KindName(e.kind);
    m.id = static_cast<int32_t>(i);
    m.x = e.x, m.y = e.y;
    // Agents and prey over landmarks and obstacles where they overlap, as rdh_render layers them.
    m.z = e.kind <= 1 ? kDiskHeight : kDiskHeight / 2;
    m.sx = m.sy = 2 * e.radius;
    m.sz = kDiskHeight;
    m.colour = {rgb.r / 255.f, rgb.g / 255.f, rgb.b / 255.f, 1.f};
    markers.push_back(m);
    lo_x = i == 0 ? e.x - e.radius : std::min(lo_x, e.x - e.radius);
    hi_x = i == 0 ? e.x + e.radius : std::max(hi_x, e.x + e.radius);
    hi_y = i == 0 ? e.y + e.radius : std::max(hi_y, e.y + e.radius);
  }
  MarkerSpec text;
  text.ns = "status";
  text.type = kTextViewFacing;
  text.x = (lo_x + hi_x) / 2;
  text.y = hi_y + 0.3;
  text.sz = 0.15;  // a text marker's height
  text.colour = {0.2f, 0.2f, 0.2f, 1.f};
  char line[128];
  std::snprintf(line, sizeof line, "%s %u  step %u  return %.1f",
                w.test ? "test episode" : "episode", w.episode, w.step, w.episode_return);
  text.text = line;
  markers.push_back(text);

  CdrWriter out;
  out.PutLength(markers.size());
  for (const MarkerSpec& m : markers) PutMarker(out, m, time_ns);
  return out.Take();
}

const std::string& SceneSchema() {
  static const std::string schema = [] {
    const std::string bar = "\n" + std::string(80, '=') + "\n";
    return std::string("Marker[] markers\n") + bar +
           "MSG: visualization_msgs/Marker\n"
           "int32 ARROW=0\nint32 CUBE=1\nint32 SPHERE=2\nint32 CYLINDER=3\nint32 LINE_STRIP=4\n"
           "int32 LINE_LIST=5\nint32 CUBE_LIST=6\nint32 SPHERE_LIST=7\nint32 POINTS=8\n"
           "int32 TEXT_VIEW_FACING=9\nint32 MESH_RESOURCE=10\nint32 TRIANGLE_LIST=11\n"
           "int32 ARROW_STRIP=12\nint32 ADD=0\nint32 MODIFY=0\nint32 DELETE=2\nint32 DELETEALL=3\n"
           "std_msgs/Header header\nstring ns\nint32 id\nint32 type\nint32 action\n"
           "geometry_msgs/Pose pose\ngeometry_msgs/Vector3 scale\nstd_msgs/ColorRGBA color\n"
           "builtin_interfaces/Duration lifetime\nbool frame_locked\n"
           "geometry_msgs/Point[] points\nstd_msgs/ColorRGBA[] colors\nstring texture_resource\n"
           "sensor_msgs/CompressedImage texture\nUVCoordinate[] uv_coordinates\nstring text\n"
           "string mesh_resource\nMeshFile mesh_file\nbool mesh_use_embedded_materials\n" +
           bar + "MSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n" + bar +
           "MSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n" + bar +
           "MSG: geometry_msgs/Pose\nPoint position\nQuaternion orientation\n" + bar +
           "MSG: geometry_msgs/Point\nfloat64 x\nfloat64 y\nfloat64 z\n" + bar +
           "MSG: geometry_msgs/Quaternion\nfloat64 x 0\nfloat64 y 0\nfloat64 z 0\n"
           "float64 w 1\n" +
           bar + "MSG: geometry_msgs/Vector3\nfloat64 x\nfloat64 y\nfloat64 z\n" + bar +
           "MSG: std_msgs/ColorRGBA\nfloat32 r\nfloat32 g\nfloat32 b\nfloat32 a\n" + bar +
           "MSG: builtin_interfaces/Duration\nint32 sec\nuint32 nanosec\n" + bar +
           "MSG: sensor_msgs/CompressedImage\nstd_msgs/Header header\nstring format\n"
           "uint8[] data\n" +
           bar + "MSG: visualization_msgs/UVCoordinate\nfloat32 u\nfloat32 v\n" + bar +
           "MSG: visualization_msgs/MeshFile\nstring filename\nuint8[] data\n";
  }();
  return schema;
}

std::string SceneTopic(const std::string& topic) {
  static const std::string suffix = "world/state";
  if (topic.size() < suffix.size() ||
      topic.compare(topic.size() - suffix.size(), suffix.size(), suffix) != 0 ||
      (topic.size() > suffix.size() && topic[topic.size() - suffix.size() - 1] != '/')) {
    return "";
  }
  return topic.substr(0, topic.size() - suffix.size()) + "world/scene";
}

}  // namespace rdh::nodes::inspect
