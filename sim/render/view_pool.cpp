#include "sim/render/view_pool.hpp"

#include <algorithm>

namespace armsight::sim::detail {

DepthView ViewPool::Take(const CameraIntrinsics& K) {
  DepthView view;
  const auto it = std::find_if(views_.begin(), views_.end(), [&](const DepthView& v) {
    return v.intrinsics.width == K.width && v.intrinsics.height == K.height;
  });
  if (it == views_.end()) {
    view.Resize(K);
  } else {
    view = std::move(*it);
    views_.erase(it);
    view.intrinsics = K;
  }
  view.hit_span.assign(static_cast<size_t>(K.height), Eigen::Vector2i(K.width, 0));
  return view;
}

void ViewPool::Give(DepthView&& view) {
  const int w = std::max(view.intrinsics.width, 0);
  const size_t h = static_cast<size_t>(std::max(view.intrinsics.height, 0));
  const size_t n = static_cast<size_t>(w) * h;
  if (view.hit_span.size() != h || view.depth.size() != n || view.normal.size() != n ||
      view.label.size() != n || view.albedo.size() != n) {
    return;  // not as a renderer made it
  }
  for (size_t v = 0; v < h; ++v) {
    const size_t a = v * w + static_cast<size_t>(std::clamp(view.hit_span[v].x(), 0, w));
    const size_t b = v * w + static_cast<size_t>(std::clamp(view.hit_span[v].y(), 0, w));
    if (a >= b) continue;
    std::fill(view.depth.begin() + a, view.depth.begin() + b, 0.0f);
    std::fill(view.normal.begin() + a, view.normal.begin() + b, Eigen::Vector3f::Zero());
    std::fill(view.label.begin() + a, view.label.begin() + b, kNoLabel);
    std::fill(view.albedo.begin() + a, view.albedo.begin() + b, 0.0f);
  }
  view.hit_span.clear();
  if (views_.size() == kMaxViews) views_.erase(views_.begin());
  views_.push_back(std::move(view));
}

}  // namespace armsight::sim::detail
