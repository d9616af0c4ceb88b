#pragma once
// Episodes drawn as an animated SVG that any browser plays with no dependency (rdh_render):
// agents, prey, landmarks and obstacles at their radii, short trails behind the movers, and the
// episode, step and return so far. One frame per step plus the start; CSS animations show each
// frame in turn and loop. No LibTorch here: the frames are recorded by the caller.
#include <string>
#include <vector>

#include "sim/world.h"

namespace rdh::nodes {

struct RenderFrame {
  int episode = 0;
  int step = 0;                // 0: the state after reset
  double episode_return = 0;   // sum of the team rewards up to this step
  std::vector<sim::Vec2> pos;  // [m] every entity, world axes
};

struct Rendering {
  std::string title;  // e.g. "cn3 rdhnet seed 0"
  std::vector<sim::EntityDef> entities;
  std::vector<RenderFrame> frames;
};

struct SvgOptions {
  int size = 600;              // [px] width and height of the world square
  double step_seconds = 0.12;  // [s] each frame's time on screen
  int trail = 8;               // steps of trail behind each moving entity
  int still = -1;              // >= 0: only that frame, with no animation (screenshots, tests)
};

// World coordinates -> SVG pixels: a square that holds every entity of every frame (and at least
// [-1, 1]^2), y pointing up, below a text band.
struct Viewport {
  double cx = 0, cy = 0, half = 1;  // [m] centre and half-width of the drawn square
  int size = 600;                   // [px]
  static constexpr int kBand = 40;  // [px] text band above the world
  double X(double x) const;
  double Y(double y) const;
  double Scale() const { return size / (2 * half); }  // [px/m]
};
Viewport FitViewport(const Rendering& r, int size);

// The fill colour of each kind (also what the screenshot test looks for).
const char* KindColour(sim::EntityKind kind);

std::string RenderSvg(const Rendering& r, const SvgOptions& options);

// TSV of where every entity is in every frame: frame, episode, step, entity, kind, x, y [m],
// px, py, pr [px] (the pixel centre and radius in the SVG).
std::string PositionsTsv(const Rendering& r, const SvgOptions& options);

}  // namespace rdh::nodes
