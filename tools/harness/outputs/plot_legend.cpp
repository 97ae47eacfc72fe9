#include "harness/outputs/plot_legend.hpp"

#include <algorithm>

namespace armsight::harness {

bool SegmentTouchesRect(const PixelSegment& s, const PixelRect& r) {
  // Liang–Barsky: clip the segment's parameter range t in [0, 1] against the four half-planes
  // of the grown box; it touches when something of [0, 1] survives.
  const double grow = s.radius + 1.0;
  const double x_min = r.x - grow, x_max = r.x + r.width - 1 + grow;
  const double y_min = r.y - grow, y_max = r.y + r.height - 1 + grow;
  const double dx = s.x1 - s.x0, dy = s.y1 - s.y0;
  double t0 = 0, t1 = 1;
  // One half-plane p * t <= q.
  const auto clip = [&](double p, double q) {
    if (p == 0) return q >= 0;  // parallel: inside or outside as a whole
    const double t = q / p;
    if (p < 0) {
      if (t > t1) return false;
      t0 = std::max(t0, t);
    } else {
      if (t < t0) return false;
      t1 = std::min(t1, t);
    }
    return true;
  };
  return clip(-dx, s.x0 - x_min) && clip(dx, x_max - s.x0) && clip(-dy, s.y0 - y_min) &&
         clip(dy, y_max - s.y0) && t0 <= t1;
}

LegendPlacement PlaceLegend(const std::vector<PixelSegment>& drawn, const PixelRect& area,
                            int width, int height, int margin) {
  const int left = area.x + margin, right = area.x + area.width - margin - width;
  const int top = area.y + margin, bottom = area.y + area.height - margin - height;
  if (left <= right && top <= bottom) {
    const int corners[4][2] = {{right, top}, {left, top}, {right, bottom}, {left, bottom}};
    for (const auto& c : corners) {
      const PixelRect box{c[0], c[1], width, height};
      if (std::none_of(drawn.begin(), drawn.end(),
                       [&](const PixelSegment& s) { return SegmentTouchesRect(s, box); })) {
        return {box, false};
      }
    }
  }
  return {PixelRect{area.x + area.width + margin, area.y, width, height}, true};
}

}  // namespace armsight::harness
