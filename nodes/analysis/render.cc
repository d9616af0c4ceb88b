#include "nodes/analysis/render.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "nodes/base/palette.h"

namespace rdh::nodes {

double Viewport::X(double x) const { return (x - (cx - half)) * Scale(); }
double Viewport::Y(double y) const { return kBand + ((cy + half) - y) * Scale(); }

Viewport FitViewport(const Rendering& r, int size) {
  double lo_x = -1, hi_x = 1, lo_y = -1, hi_y = 1;
  for (const RenderFrame& f : r.frames) {
    for (size_t j = 0; j < f.pos.size() && j < r.entities.size(); ++j) {
      const double rad = r.entities[j].radius;
      lo_x = std::min(lo_x, f.pos[j].x() - rad), hi_x = std::max(hi_x, f.pos[j].x() + rad);
      lo_y = std::min(lo_y, f.pos[j].y() - rad), hi_y = std::max(hi_y, f.pos[j].y() + rad);
    }
  }
  Viewport v;
  v.cx = (lo_x + hi_x) / 2, v.cy = (lo_y + hi_y) / 2;
  v.half = 1.05 * std::max(hi_x - lo_x, hi_y - lo_y) / 2;  // 5% margin
  v.size = size;
  return v;
}

const char* KindColour(sim::EntityKind kind) { return KindRgb(static_cast<int>(kind)).hex; }

namespace {

std::string Num(double v, int digits = 1) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// Draw order: landmarks and obstacles under the movers, agents on top.
int Layer(sim::EntityKind k) {
  switch (k) {
    case sim::EntityKind::kLandmark:
      return 0;
    case sim::EntityKind::kObstacle:
      return 1;
    case sim::EntityKind::kPrey:
      return 2;
    case sim::EntityKind::kAgent:
      return 3;
  }
  return 4;
}

void Frame(std::ostringstream& s, const Rendering& r, const Viewport& v, const SvgOptions& o,
           size_t index, bool animated) {
  const RenderFrame& f = r.frames[index];
  s << "<g id=\"frame" << index << "\"";
  if (animated)
    s << " class=\"f\" style=\"animation-delay:" << Num(index * o.step_seconds, 3) << "s\"";
  s << ">\n";
  // Trails: the movers' positions over the last `trail` steps of this episode.
  size_t first = index;
  while (first > 0 && index - first < static_cast<size_t>(o.trail) &&
         r.frames[first - 1].episode == f.episode) {
    --first;
  }
  if (first < index) {
    for (size_t j = 0; j < r.entities.size(); ++j) {
      if (!r.entities[j].movable) continue;
      s << "<polyline fill=\"none\" stroke=\"" << KindColour(r.entities[j].kind)
        << "\" stroke-opacity=\"0.35\" stroke-width=\"2\" points=\"";
      for (size_t t = first; t <= index; ++t) {
        s << Num(v.X(r.frames[t].pos[j].x())) << "," << Num(v.Y(r.frames[t].pos[j].y())) << " ";
      }
      s << "\"/>\n";
    }
  }
  std::vector<size_t> order(r.entities.size());
  for (size_t j = 0; j < order.size(); ++j) order[j] = j;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return Layer(r.entities[a].kind) < Layer(r.entities[b].kind);
  });
  for (size_t j : order) {
    s << "<circle cx=\"" << Num(v.X(f.pos[j].x())) << "\" cy=\"" << Num(v.Y(f.pos[j].y()))
      << "\" r=\"" << Num(std::max(1.5, r.entities[j].radius * v.Scale())) << "\" fill=\""
      << KindColour(r.entities[j].kind) << "\"/>\n";
  }
  char text[160];
  std::snprintf(text, sizeof text, "episode %d  step %d  return %.2f", f.episode + 1, f.step,
                f.episode_return);
  s << "<text x=\"8\" y=\"26\" font-family=\"sans-serif\" font-size=\"16\">" << text << "</text>\n";
  s << "</g>\n";
}

}  // namespace

std::string RenderSvg(const Rendering& r, const SvgOptions& o) {
  const Viewport v = FitViewport(r, o.size);
  const int width = o.size, height = o.size + Viewport::kBand;
  std::ostringstream s;
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
    << "\" viewBox=\"0 0 " << width << " " << height << "\">\n"
    << "<title>" << r.title << "</title>\n";
  const bool animated = o.still < 0;
  const size_t n = r.frames.size();
  if (animated && n > 0) {
    // Every frame is hidden but during its own slot of the loop: visible from its delay for one
    // step, hidden for the rest of the cycle.
    const double total = n * o.step_seconds;
    s << "<style>.f{visibility:hidden;animation:show " << Num(total, 3)
      << "s step-end infinite}@keyframes show{0%{visibility:visible}" << Num(100.0 / n, 4)
      << "%{visibility:hidden}100%{visibility:hidden}}</style>\n";
  }
  s << "<rect width=\"" << width << "\" height=\"" << height << "\" fill=\"#ffffff\"/>\n"
    << "<text x=\"" << width - 8 << "\" y=\"26\" text-anchor=\"end\" font-family=\"sans-serif\" "
    << "font-size=\"14\" fill=\"#666666\">" << r.title << "</text>\n"
    << "<rect x=\"0.5\" y=\"" << Viewport::kBand + 0.5 << "\" width=\"" << width - 1
    << "\" height=\"" << o.size - 1 << "\" fill=\"none\" stroke=\"#dddddd\"/>\n";
  if (animated) {
    for (size_t i = 0; i < n; ++i) Frame(s, r, v, o, i, true);
  } else if (static_cast<size_t>(o.still) < n) {
    Frame(s, r, v, o, static_cast<size_t>(o.still), false);
  }
  s << "</svg>\n";
  return s.str();
}

std::string PositionsTsv(const Rendering& r, const SvgOptions& o) {
  const Viewport v = FitViewport(r, o.size);
  std::ostringstream s;
  s << "frame\tepisode\tstep\tentity\tkind\tx\ty\tpx\tpy\tpr\n";
  for (size_t i = 0; i < r.frames.size(); ++i) {
    const RenderFrame& f = r.frames[i];
    for (size_t j = 0; j < r.entities.size(); ++j) {
      s << i << "\t" << f.episode << "\t" << f.step << "\t" << j << "\t"
        << sim::EntityKindName(r.entities[j].kind) << "\t" << f.pos[j].x() << "\t" << f.pos[j].y()
        << "\t" << Num(v.X(f.pos[j].x())) << "\t" << Num(v.Y(f.pos[j].y())) << "\t"
        << Num(std::max(1.5, r.entities[j].radius * v.Scale())) << "\n";
    }
  }
  return s.str();
}

}  // namespace rdh::nodes
