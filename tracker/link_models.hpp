#pragma once
/// @file The articulated tracker's link models: per link, surface points with outward normals
/// in the link frame (SampleLinkCloud), a thinned subset for model→observation residuals, and a
/// nearest-model-point search (a voxel distance field or a k-d tree) in the link frame, so that
/// posing the robot never rebuilds anything: a query is transformed into the link frame instead.

#include "robots/robot_model.hpp"
#include "tracker/articulated_config.hpp"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace armsight::tracker {

struct LinkModel {
  int link = -1;                         ///< index into RobotModel::links
  bool moving = false;                   ///< some non-fixed joint lies between it and the root
  std::vector<Eigen::Vector3f> points;   ///< m, link frame
  std::vector<Eigen::Vector3f> normals;  ///< unit, outward, link frame
  std::vector<int> sparse;               ///< indices of the model→observation subset
  Eigen::AlignedBox3f bounds;            ///< of the points, grown by the search margin
  /// How far the surface may sit from the robot's, m: config model_accuracy_m for every point,
  /// or per point (`accuracy`, when not empty) what refinement measured. The fit's std counts
  /// it as a misplacement of each patch of surface (ArticulatedSolver, SolveResult::q_std_model).
  double accuracy_m = 0;
  std::vector<float> accuracy;
};

class LinkModels {
 public:
  /// Samples every link with a visual mesh and builds its search structure (config fields
  /// model_*, search, field_voxel_m, max_correspondence_m). About a second for the IRB 120.
  /// With `pool`, the links are sampled and their fields filled on its threads (the same models).
  LinkModels(const RobotModel& robot, const ArticulatedConfig& config, WorkerPool* pool = nullptr);
  ~LinkModels();
  LinkModels(const LinkModels&) = delete;
  LinkModels& operator=(const LinkModels&) = delete;

  const std::vector<LinkModel>& models() const { return models_; }
  /// Index (into models()[m].points) of the model point nearest `p_link` (link frame), or -1 when
  /// none is within the margin (max_correspondence_m); -1 for any p outside the model's bounds.
  /// The distance field answers the nearest point to the centre of p's voxel: at most a voxel
  /// diagonal (twice the half-diagonal from p to that centre) further than the nearest point,
  /// never -1 where a point is within the margin, and possibly an answer up to a voxel diagonal
  /// beyond it (tests/tracker/link_models_test.cpp checks both against brute force).
  int Nearest(int m, const Eigen::Vector3f& p_link) const;
  CorrespondenceSearch search() const { return search_; }
  /// Some point has a non-zero accuracy (the fit then computes its model term).
  bool inaccurate() const;
  /// Replaces model `index`'s surface (link frame; unit outward normals) and rebuilds its
  /// model→observation subset, bounds and search structure, with each point's accuracy (m): what online
  /// refinement
  /// (model_refinement.hpp) learned. Throws std::invalid_argument for a bad index, an empty
  /// surface or sizes that differ.
  void SetSurface(size_t index, std::vector<Eigen::Vector3f> points,
                  std::vector<Eigen::Vector3f> normals, std::vector<float> accuracy,
                  WorkerPool* pool = nullptr);
  size_t total_points() const;

 private:
  struct Field;   // voxel grid of nearest indices
  struct KdTree;  // nanoflann over the link's points
  std::vector<LinkModel> models_;
  std::vector<std::unique_ptr<Field>> fields_;
  std::vector<std::unique_ptr<KdTree>> trees_;
  void BuildSearch(size_t index, WorkerPool* pool);
  CorrespondenceSearch search_;
  float margin_;
  float field_voxel_;
  double sparse_spacing_;
};

}  // namespace armsight::tracker
