#pragma once
/// @file Online refinement of the articulated tracker's link models from the data: the model a
/// tracker holds is never exactly the robot (another CAD revision, a simplified mesh, a cable
/// or a hose), and a surface a few centimetres off biases every fit that uses it. Where the
/// joints are well known (the start pose, then fits whose std is small), the observed points
/// are put into the link frames and collected in cells (a sparse voxel map per link, as the
/// DART-like trackers learn their models, here without a signed distance field):
///
///  - a cell where points fell in at least min_frames frames becomes model surface (its
///    points' centroid, the normal of a plane fitted to the neighbouring cells, turned to face
///    the cameras that saw it);
///  - a model cell the cameras judge (in view, facing, not hidden) is dropped when its data sits
///    further than max_offset along its normal on average, or when most judgements found no
///    data near it (a part the robot does not have, or a learned surface that left: a hand).
///
/// A surface is learned only where the pose puts it to within max_point_std_m (the joints' std
/// through the chain), so a wrong fit cannot teach the model its own error; the gauge that a link's
/// shape could otherwise absorb (its surface turned by δ about its joint, the joint by -δ) is
/// fixed by the start pose and by the links further down the chain. Deterministic: the cells
/// are kept in key order.

#include "robots/robot_model.hpp"
#include "tracker/articulated_config.hpp"
#include "tracker/link_models.hpp"
#include "tracker/observation.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <map>
#include <vector>

namespace armsight::tracker {

class ModelRefiner {
 public:
  /// Keeps references to `robot`, `models` (which it rebuilds) and `config`.
  ModelRefiner(const RobotModel& robot, LinkModels& models, const ArticulatedConfig& config);

  /// The evidence of `obs` seen with the robot at `q` (rad; `q_std` each joint's std): only
  /// where the pose is known well enough (config.refine.max_point_std_m). `frames`: how
  /// many frames this one counts for (the start pose, known exactly: min_frames). The models
  /// are rebuilt on every refine.every-th call, or now with `rebuild`. Returns whether they were.
  bool Learn(const Observation& obs, const Eigen::VectorXd& q, const Eigen::VectorXd& q_std,
             int frames, bool rebuild, WorkerPool* pool);

 private:
  struct Cell {
    Eigen::Vector3d sum_p = Eigen::Vector3d::Zero();     ///< observed points, link frame
    Eigen::Vector3d sum_view = Eigen::Vector3d::Zero();  ///< unit directions to the camera
    int points = 0;                                      ///< how many
    double sum_pose_var = 0;  ///< Σ over them of the pose's variance at the point, m²
    int frames = 0;           ///< frames with points in the cell (weighted)
    int last_frame = -1;
    bool original_dropped = false;  ///< the model's own points here were judged wrong
    bool from_reset = false;        ///< learned at the start pose
    bool promoted = false;          ///< model surface now (Promotable at a rebuild)
    /// Over the frames its points came from: each neighbour joint's (Link::neighbours) least
    /// and greatest value, rad.
    std::vector<float> q_lo, q_hi;
    /// Judgements of the cell's current model surface, once per frame: how many (weighted),
    /// how many matched, and exponential averages (over about min_frames) of whether it was
    /// missed and of the matched ones' offsets n·(data − model), m.
    int judged = 0, matched = 0;
    double miss = 0, offset = 0;
    int last_judged = -1;
  };
  struct Link {
    std::vector<Eigen::Vector3f> points, normals;  ///< the model's own surface, link frame
    std::vector<std::int64_t> point_cell;          ///< each own point's cell
    std::map<std::int64_t, Cell> cells;
    std::vector<int> joints;  ///< q indices that move the link
    /// The joints next to the link (its own and its children's): q index, and the axis (a
    /// point on it and its direction) in the link frame; and each one's range over all the
    /// frames learned from since the start, rad.
    std::vector<int> neighbours;
    std::vector<Eigen::Vector3d> axis_point, axis_dir;
    std::vector<double> range_lo, range_hi;
    bool changed = false;
  };
  std::int64_t Key(const Eigen::Vector3f& p) const;
  /// Judgement of the cell's surface: dropped when its data is elsewhere.
  bool Contradicted(const Cell& c) const;
  /// A cell learned after the start becomes model surface only once its points stayed put in
  /// the link frame while each neighbouring joint moved enough to tell (its lever at the cell
  /// times its range over the cell's frames at least two cells), unless that joint has not
  /// moved so far: a point of the next link, learned here because the model lacks that part of
  /// it, would have left the cell.
  bool Promotable(const Link& L, std::int64_t key, const Cell& c) const;
  /// The accuracy (m) of a learned cell.
  double LearnedAccuracy(const Cell& c) const;
  void Rebuild(size_t m, WorkerPool* pool);

  const RobotModel& robot_;
  LinkModels& models_;
  const ArticulatedConfig& config_;
  std::vector<Link> links_;  ///< per link model
  int frame_ = 0, calls_ = 0;
};

}  // namespace armsight::tracker
