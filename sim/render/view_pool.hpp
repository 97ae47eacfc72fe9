#pragma once
/// @file The views a renderer fills again (Renderer::Recycle). A new view is zeroed whole; a
/// Kinect v2 exposure sub-view is 44 MB and most of it sees nothing. A view handed back keeps
/// its storage, and only the pixels it had hit (DepthView::hit_span) are cleared.
/// Internal to the renderer.

#include "sim/render/depth_view.hpp"

#include <cstddef>
#include <vector>

namespace armsight::sim::detail {

class ViewPool {
 public:
  /// A view of K's size, all "nothing hit", its hit spans empty for each of K's rows: a pooled
  /// one when there is one of that size, else a new one.
  DepthView Take(const CameraIntrinsics& K);
  /// Keeps `view` for a later Take, its hit pixels cleared. A view whose images or hit spans do
  /// not match its size is dropped. The oldest view goes when the pool is full.
  void Give(DepthView&& view);

 private:
  static constexpr size_t kMaxViews = 8;
  std::vector<DepthView> views_;  // each all "nothing hit"
};

}  // namespace armsight::sim::detail
