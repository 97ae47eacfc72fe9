#pragma once
/// @file `armsight run` with a loop closed through the tracker (a scenario's `servo:` or
/// `safety:`; docs/servo.md, docs/safety.md). At every frame instant t_k, after the tracking
/// loop made its record:
///  1. safety: the frame set's points the tracked robot does not explain are obstacles
///     (control/obstacle_detector.hpp); their distance to the posed robot drives the
///     separation monitor (control/separation_monitor.hpp), which gives a speed scale;
///  2. servo: the estimate in force (its age is the loop's latency) and the robot's encoders
///     go into the controller (control/servo_controller.hpp), whose reference is streamed to
///     the simulated robot (harness/pipeline/sim_robot.hpp) — or, without `servo:`, the
///     trajectory is played at the speed scale (its clock slowed, braking within stopping_time_s);
///  3. the world then runs to t_{k+1} under that reference.
/// In lockstep the estimate of frame k commands from t_k (sim time waits for the tracker); in
/// realtime it commands from when it finished (compute time x slowdown, + belief latency).

#include "control/obstacle_detector.hpp"
#include "control/separation_monitor.hpp"
#include "control/servo_controller.hpp"
#include "harness/pipeline/frame_record.hpp"
#include "harness/scenario/scenario.hpp"
#include "harness/pipeline/sim_robot.hpp"
#include "sim/physics/world_playback.hpp"
#include "tracker/depth_frame.hpp"
#include "tracker/tracker.hpp"

#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace armsight::harness {

/// One control cycle, as servo.csv / safety.csv write it.
struct ClosedLoopRow {
  double t = 0;
  // servo (or the trajectory's playback)
  std::string servo_state;      ///< ServoStateName, or "trajectory"
  double speed_scale = 1;       ///< applied
  Eigen::VectorXd q_reference;  ///< rad, encoder terms, as sent
  Eigen::VectorXd q_true;       ///< rad, the true (link) joints at t
  double tcp_error_m =
      std::numeric_limits<double>::quiet_NaN();  ///< servo: |true TCP - target TCP|
  double max_joint_speed = 0;                    ///< rad/s, the true motors' fastest joint
  // safety
  std::string safety_state;  ///< SafetyStateName; "" without safety
  double distance_m = std::numeric_limits<double>::infinity();  ///< measured, as acted on
  double raw_distance_m =
      std::numeric_limits<double>::infinity();  ///< this frame's, before confirm_frames
  double true_distance_m =
      std::numeric_limits<double>::infinity();  ///< true robot to the nearest moving occluder
  double protective_distance_m = 0;
  double time_to_contact_s = std::numeric_limits<double>::infinity();
  double robot_speed_m_s = 0;  ///< of the closest point towards the obstacle
  int obstacle_points = 0;
  std::string closest_link;
};

class ClosedLoop {
 public:
  /// Builds the controller, the detector and the monitor the scenario asks for (the tracker's
  /// model: `s.tracker_robot`; `s` must outlive it). The robot starts at rest with its encoders
  /// at the trajectory's start (the true motors at that minus the encoder offset).
  explicit ClosedLoop(const Scenario& s);
  ~ClosedLoop();

  /// What the world's motors follow (holds `this`).
  sim::ReferenceFn Reference();
  /// The world state feedback comes from (the source's truth()); set before the first Cycle.
  void Observe(const sim::JointState* state) { robot_.Observe(state); }
  /// The encoders at the start: where the tracker starts, as on a real robot.
  Eigen::VectorXd StartEncoders() const;
  /// One cycle at record `r`'s frame time; `set`, `result`: the frame set tracked at it (null
  /// when the tracker passed it over).
  void Cycle(const FrameRecord& r, const tracker::FrameSet* set,
             const tracker::TrackResult* result);

  const std::vector<ClosedLoopRow>& rows() const { return rows_; }
  bool servo() const { return controller_ != nullptr; }
  bool safety() const { return monitor_ != nullptr; }
  /// rad: the joint target (servo), the TCP target position in the base frame (true robot's FK
  /// at the joint target, or the TCP target itself).
  const Eigen::VectorXd& target() const;
  const Eigen::Vector3d& tcp_target() const { return tcp_target_; }
  int tcp_link() const { return tcp_link_; }

 private:
  sim::JointTarget PlaybackReference(double t) const;

  const Scenario& s_;
  SimRobot robot_;
  std::unique_ptr<control::ServoController> controller_;
  std::unique_ptr<control::ObstacleDetector> detector_;  ///< the tracker's model
  std::unique_ptr<control::ObstacleDetector>
      truth_surface_;  ///< the true robot, for true distances
  std::unique_ptr<control::SeparationMonitor> monitor_;
  control::Separation last_separation_;
  int tcp_link_ = -1;
  Eigen::Vector3d tcp_target_ = Eigen::Vector3d::Zero();
  // Trajectory playback at a speed scale: trajectory time tau_ at t_ moving at scale_.
  double tau_ = 0, t_ = 0, scale_ = 1;
  std::vector<ClosedLoopRow> rows_;
};

/// The servo scenario open loop: the same target and limits commanded through the encoders
/// alone (servo.enabled: false), the world stepped at the frame clock without rendering or
/// tracking. One row per frame instant (tcp_error_m, q_true, q_reference).
std::vector<ClosedLoopRow> OpenLoopBaseline(const Scenario& s);

/// Settling time: the first t after which tcp_error_m stays within `band` to the end; NaN when
/// it never does.
double SettlingTime(const std::vector<ClosedLoopRow>& rows, double band_m);

/// An environment object (an occluder at some instant) as a KnownObject (its shape and pose).
control::KnownObject KnownObjectOf(const sim::PlacedObject& object);

/// Known static objects the cell has (the table, environment.obstacles) as the detector takes them.
std::vector<control::KnownObject> KnownEnvironment(const sim::Environment& environment);

}  // namespace armsight::harness
