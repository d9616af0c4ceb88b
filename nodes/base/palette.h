#pragma once
// The colour of each kind of entity, wherever the world is drawn: rdh_render's SVG, the bridge's
// 3-D scene (MarkerArray) and its browser page, so that a team looks the same in each. Indexed
// by the entity kind of the world state (WorldState's Entity.kind: agent, prey, landmark,
// obstacle); any other kind is magenta.
#include <cstdint>

namespace rdh::nodes {

struct Rgb {
  uint8_t r, g, b;
  const char* hex;  // "#1f77b4"
};

constexpr Rgb KindRgb(int kind) {
  switch (kind) {
    case 0:
      return {31, 119, 180, "#1f77b4"};  // agent
    case 1:
      return {44, 160, 44, "#2ca02c"};  // prey
    case 2:
      return {153, 153, 153, "#999999"};  // landmark
    case 3:
      return {51, 51, 51, "#333333"};  // obstacle
  }
  return {255, 0, 255, "#ff00ff"};
}

}  // namespace rdh::nodes
