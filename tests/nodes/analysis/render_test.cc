#include "nodes/analysis/render.h"

#include <gtest/gtest.h>

#include <regex>
#include <string>

namespace rdh::nodes {
namespace {

Rendering TwoEntities() {
  Rendering r{"render test", {}, {}};
  sim::EntityDef agent, landmark;
  landmark.kind = sim::EntityKind::kLandmark;
  landmark.movable = false;
  r.entities = {agent, landmark};
  for (int t = 0; t < 4; ++t) {
    r.frames.push_back({0, t, -0.5 * t, {sim::Vec2(-2.0 + t, 0.5), sim::Vec2(1.0, -1.0)}});
  }
  return r;
}

int Count(const std::string& s, const std::string& what) {
  int n = 0;
  for (size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

TEST(Render, ViewportHoldsEveryEntityWithYUp) {
  const Rendering r = TwoEntities();
  const Viewport v = FitViewport(r, 600);
  for (const RenderFrame& f : r.frames) {
    for (const sim::Vec2& p : f.pos) {
      EXPECT_GT(v.X(p.x()), 0);
      EXPECT_LT(v.X(p.x()), 600);
      EXPECT_GT(v.Y(p.y()), Viewport::kBand);
      EXPECT_LT(v.Y(p.y()), Viewport::kBand + 600);
    }
  }
  EXPECT_LT(v.Y(1.0), v.Y(0.0));                      // up on screen
  EXPECT_NEAR(v.X(1.0) - v.X(0.0), v.Scale(), 1e-9);  // one scale on both axes
  EXPECT_NEAR(v.Y(0.0) - v.Y(1.0), v.Scale(), 1e-9);
}

TEST(Render, OneAnimatedFramePerRecordedStep) {
  const Rendering r = TwoEntities();
  const std::string svg = RenderSvg(r, SvgOptions{});
  EXPECT_EQ(Count(svg, "class=\"f\""), 4);
  EXPECT_EQ(Count(svg, "<circle"), 8);
  EXPECT_NE(svg.find("animation-delay:0.360s"), std::string::npos);  // frame 3 at 3 x 0.12 s
  EXPECT_NE(svg.find("step 3  return -1.50"), std::string::npos);
  // Trails only behind the mover, and none in the first frame.
  EXPECT_EQ(Count(svg, "<polyline"), 3);
}

TEST(Render, StillFrameIsThatFrameOnlyAtTheTsvsPixels) {
  const Rendering r = TwoEntities();
  SvgOptions o;
  o.still = 2;
  const std::string svg = RenderSvg(r, o);
  EXPECT_EQ(Count(svg, "class=\"f\""), 0);
  EXPECT_EQ(Count(svg, "<circle"), 2);
  EXPECT_NE(svg.find("step 2  return -1.00"), std::string::npos);
  const Viewport v = FitViewport(r, o.size);
  char cx[64];
  std::snprintf(cx, sizeof cx, "cx=\"%.1f\" cy=\"%.1f\"", v.X(0.0),
                v.Y(0.5));  // the agent at step 2
  EXPECT_NE(svg.find(cx), std::string::npos) << cx;
  const std::string tsv = PositionsTsv(r, o);
  EXPECT_EQ(Count(tsv, "\n"), 1 + 4 * 2);
}

}  // namespace
}  // namespace rdh::nodes
