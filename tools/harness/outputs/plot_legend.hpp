#pragma once
/// @file Where a plot's legend goes (harness/outputs/plot.hpp): inside a corner of the plot area
/// that covers no drawn data, else outside the plot area. Pure geometry in image pixels (x right,
/// y down), so that it can be tested without drawing.

#include <vector>

namespace armsight::harness {

/// Pixels [x, x + width) x [y, y + height).
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
};

/// What a series draws: a segment from (x0, y0) to (x1, y1) (a marker: both ends the same) and
/// everything within `radius` pixels of it (half the line width, a marker's radius).
struct PixelSegment {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double radius = 0;
};

struct LegendPlacement {
  PixelRect box;
  /// The box lies right of the plot area: the image must be widened (and made taller when the
  /// box reaches below it) to hold it.
  bool outside = false;
};

/// Whether anything `s` draws may fall on a pixel of `r`: the segment against `r` grown by the
/// segment's radius and one pixel of antialiasing on every side (so it errs on the side of
/// "touches").
bool SegmentTouchesRect(const PixelSegment& s, const PixelRect& r);

/// The legend's box, `width` x `height` pixels: the first of the plot area's inside corners
/// (top right, top left, bottom right, bottom left; `margin` pixels in from the area's edges)
/// whose box no drawn segment touches. When none is free (or the box does not fit inside the
/// area), outside: `margin` pixels right of the area, level with its top.
LegendPlacement PlaceLegend(const std::vector<PixelSegment>& drawn, const PixelRect& area,
                            int width, int height, int margin = 8);

}  // namespace armsight::harness
