#pragma once
/// @file One frame set as the articulated tracker sees it: the back-projected, thinned world
/// cloud (for observation→model pairs), and the depth images for projective association of
/// model points (model→observation pairs: the observed surface along the model point's pixel
/// ray, which also tells whether something nearer hides it).

#include "tracker/articulated_config.hpp"
#include "tracker/depth_frame.hpp"

#include <Eigen/Core>

#include <vector>

namespace armsight::tracker {

class Observation {
 public:
  /// Back-projects `frames` (config.back_projection) and thins uniformly to
  /// config.max_observed_points, or with config.link_balanced_thinning to kCandidateFactor times
  /// that, for ThinBalanced. Keeps a reference to `frames`, which must outlive this object.
  /// Never throws for bad frames. With `pool`, the back-projection runs on its threads (the same
  /// points).
  Observation(const FrameSet& frames, const ArticulatedConfig& config, WorkerPool* pool = nullptr);
  /// A temporary frame set would be gone before the projective association reads it.
  Observation(FrameSet&& frames, const ArticulatedConfig& config,
              WorkerPool* pool = nullptr) = delete;
  static constexpr size_t kCandidateFactor = 4;
  /// Stratified thinning to at most `budget` points: `group[k]` (>= 0) is point k's stratum (the
  /// link whose box holds it); each stratum keeps an equal share, a stratum smaller than its
  /// share keeps all its points and leaves the rest to the others (water-filling); uniform within
  /// a stratum, in point order (deterministic). A small link (the wrist) so keeps every point
  /// while a large one is thinned. Stratum `proportional` (>= 0; the points no link explains)
  /// instead keeps its proportional share, budget x its size / size(), so that the fraction of
  /// such points (what the lost and occlusion checks measure) is that of the whole cloud.
  /// Throws std::invalid_argument when group.size() != size() or a group is negative.
  void ThinBalanced(size_t budget, const std::vector<int>& group, int proportional = -1);
  Observation(const Observation&) = delete;
  Observation& operator=(const Observation&) = delete;

  const std::vector<Eigen::Vector3f>& points() const { return points_; }
  /// Per point: the centre of the camera that saw it (world), for front-facing tests.
  const std::vector<Eigen::Vector3f>& viewpoints() const { return viewpoints_; }
  /// Per point: the unit direction of the ray it was seen along, (point - viewpoint) normalised.
  const std::vector<Eigen::Vector3f>& rays() const { return rays_; }
  size_t size() const { return points_.size(); }
  /// Projective association of the model point `p` with outward normal `n` (world): for each
  /// camera it faces and projects into, the depth at its pixel; a pixel without depth cannot
  /// tell; one nearer than p by more than `occlusion_margin` means another surface hides p.
  /// Otherwise the pixel's 3D point (world) is p's partner when within `max_distance`: returns
  /// kMatched and sets `partner` (the first camera that gives one). kMissed: some camera sees
  /// that pixel unhidden but its surface is further than max_distance from p (the model is
  /// where the data is not); kUnknown: no camera can tell (back-facing, outside, no depth, hidden).
  /// With back_projection.smooth_depth the pixel's depth is SmoothedDepth's, as the cloud's is.
  enum class Match { kUnknown, kMatched, kMissed };
  Match ProjectiveMatch(const Eigen::Vector3f& p, const Eigen::Vector3f& n, float occlusion_margin,
                        float max_distance, Eigen::Vector3f& partner) const;

 private:
  struct Camera {
    const DepthFrame* frame;
    Eigen::Matrix3f R_camera_world;
    Eigen::Vector3f t_camera_world;
    Eigen::Matrix3f R_world_camera;
    Eigen::Vector3f centre_world;
    bool distorted;
  };
  bool smooth_depth_ = false;  ///< config.back_projection.smooth_depth, for the partners' depth too
  float smooth_band_ = 0;
  std::vector<Eigen::Vector3f> points_;
  std::vector<Eigen::Vector3f> viewpoints_;
  std::vector<Eigen::Vector3f> rays_;
  std::vector<Camera> cameras_;
};

}  // namespace armsight::tracker
