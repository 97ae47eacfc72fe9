#include "harness/pipeline/run_health.hpp"

#include <algorithm>
#include <cmath>

namespace armsight::harness {

void CoverageCounter::Add(const tracker::FrameSet& set, const std::vector<long>& robot_pixels) {
  for (size_t i = 0; i < set.frames.size(); ++i) {
    const tracker::DepthFrame& d = set.frames[i];
    auto it = std::find_if(cameras_.begin(), cameras_.end(),
                           [&](const CameraCoverage& c) { return c.camera == d.camera; });
    if (it == cameras_.end()) {
      cameras_.push_back({d.camera});
      it = cameras_.end() - 1;
    }
    ++it->frames;
    const bool any_valid = std::any_of(d.depth.begin(), d.depth.end(),
                                       [](float z) { return z > 0 && std::isfinite(z); });
    if (!any_valid) ++it->no_valid_pixel;
    if (i < robot_pixels.size()) {
      it->robot_known = true;
      if (robot_pixels[i] == 0) ++it->no_robot_pixel;
    }
  }
}

RunHealth AssessRun(const std::vector<CameraCoverage>& cameras, const RunSummary& s) {
  RunHealth h;
  const auto of = [](long n, long total) {
    return n == total ? "any of its " + std::to_string(total) + " frame(s)"
                      : std::to_string(n) + " of its " + std::to_string(total) + " frames";
  };
  for (const auto& c : cameras) {
    if (c.frames == 0) continue;
    if (c.no_valid_pixel > 0) {
      h.warnings.push_back("camera '" + c.camera + "': no valid depth pixel in " +
                           of(c.no_valid_pixel, c.frames));
      if (c.no_valid_pixel == c.frames) h.status = "degraded";
    }
    if (c.robot_known && c.no_robot_pixel > c.no_valid_pixel) {
      h.warnings.push_back("camera '" + c.camera + "': no robot pixel in " +
                           of(c.no_robot_pixel, c.frames) +
                           (c.no_robot_pixel == c.frames ? " (it never sees the robot)" : ""));
      if (c.no_robot_pixel == c.frames) h.status = "degraded";
    }
  }
  if (s.frames_tracked > 0 && s.frames_no_observation == s.frames_tracked) {
    h.warnings.push_back("the tracker had no observation of the robot in any of its " +
                         std::to_string(s.frames_tracked) + " tracked frame(s)");
    h.status = "degraded";
  } else if (s.frames > 0 && s.frames_lost == s.frames) {
    h.warnings.push_back("the track was lost in every one of the " + std::to_string(s.frames) +
                         " frame(s)");
    h.status = "degraded";
  } else if (s.frames > 0 && s.frames_lost * 10 >= s.frames) {
    h.warnings.push_back("the track was lost in " + std::to_string(s.frames_lost) + " of the " +
                         std::to_string(s.frames) + " frames (" + std::to_string(s.lost_events) +
                         " lost event(s))");
    if (s.frames_lost * 2 >= s.frames) h.status = "degraded";
  }
  return h;
}

}  // namespace armsight::harness
