#pragma once
/// @file The simulator as a FrameSource: a scenario's cameras rendered with their sensor models
/// at the frame clock, the scene posed at the ground truth. `armsight run` tracks it; the
/// simulated OpenNI2 device (tools/openni2_driver) serves it one camera per device.
///
/// Frame clock: the scenario's first camera's rate, as `armsight run` uses
/// (harness/jobs/run_job.cpp), whichever cameras are served; every served camera captures at each
/// frame instant t_k = k / rate, k = 0 .. floor(duration * rate). Frame k of camera i is seeded by
/// sim::FrameSeed(scenario.seed, i, k), i the camera's index in the scenario, so a device serving
/// one camera gives the very frames `run` tracks. The scenario's belief
/// (harness/scenario/belief.hpp): camera i captures at t_k + its delay + jitter, and the frames
/// carry the believed pose and intrinsics and the stamp t_k + stamp error.

#include "harness/pipeline/bound_sample.hpp"
#include "harness/pipeline/parallel_capture.hpp"
#include "harness/scenario/scenario.hpp"
#include "sim/cameras/camera_capture.hpp"
#include "sim/render/scene.hpp"
#include "sim/physics/world_playback.hpp"
#include "sim/sensors/error_correlation.hpp"
#include "sources/frame_source.hpp"

#include <memory>
#include <vector>

namespace armsight::harness {

class SimFrameSource : public sources::FrameSource {
 public:
  /// `cameras`: indices into scenario.cameras to serve (empty: all). `scenario` must outlive the
  /// source. Throws std::invalid_argument for an index out of range. `reference`: what the
  /// world's motors follow (empty: the trajectory, TrajectoryReference); a closed loop streams
  /// it while the source runs (harness/pipeline/sim_robot.hpp).
  explicit SimFrameSource(const Scenario& scenario, std::vector<int> cameras = {},
                          sim::ReferenceFn reference = {});
  ~SimFrameSource() override;
  SimFrameSource(const SimFrameSource&) = delete;  // the poser holds the address of state_
  SimFrameSource& operator=(const SimFrameSource&) = delete;

  std::string Describe() const override;
  const std::vector<sources::SourceCamera>& Cameras() const override { return cameras_; }
  std::optional<tracker::FrameSet> Next() override;
  std::optional<double> PeekTime() const override;
  bool Skip() override;

  /// Number of frame sets the scenario has.
  long frames() const { return frames_; }
  /// At most this many frame sets (12 days at 10 Hz; a run keeps a record of each).
  static constexpr long kMaxFrames = 10000000;
  /// The same, before a source is made: floor(duration * rate of the first camera) + 1.
  /// Throws std::invalid_argument for more than kMaxFrames.
  static long FrameCount(const Scenario& scenario);
  /// The ground truth (world joint state: the motors) at the last set produced or skipped.
  const sim::JointState& truth() const { return state_; }
  /// Every contact Bullet found between the robot and anything (itself, the table, obstacles,
  /// occluders) up to the last set produced or skipped: the onsets in order (a pair's first
  /// physics step in contact), and how many physics-step events there were in all.
  const std::vector<sim::ContactEvent>& contact_onsets() const { return contacts_; }
  long contact_events() const { return contact_events_; }
  /// The nominal instant of frame set k (k / rate), before any belief's stamp error.
  double FrameTime(long k) const { return static_cast<double>(k) / rate_; }
  /// The true joint positions at sim time t (near the last set: dynamic mode extrapolates).
  Eigen::VectorXd TruthAt(double t) const;
  /// Per served camera, the pixels of the last set produced that see a robot link with a valid
  /// depth (the renderer's labels): 0 = that camera did not see the robot.
  const std::vector<long>& robot_pixels() const { return robot_pixels_; }
  /// Every camera's belief (the scenario's cameras' order; ResolveCameraBeliefs).
  const std::vector<CameraBelief>& beliefs() const { return beliefs_; }
  /// Captures the served cameras of a frame set on this many threads (the calling one included;
  /// 0, the default: CaptureThreads). Set before the first Next(); the frames do not change.
  void SetCaptureThreads(int threads) { capture_threads_ = threads; }
  /// Computes the joints' Cramér–Rao bound (sim/sensors/cramer_rao.hpp) from the served cameras'
  /// truth views on every `stride`-th frame set Next() makes (frame 0 included); 0 = never.
  void SampleBoundEvery(long stride) { bound_stride_ = stride; }
  /// The bound per sampled frame set, in frame order.
  const std::vector<BoundSample>& bounds() const { return bounds_; }
  /// The depth error the cameras produced on the robot in those sampled sets: its variance
  /// against the bound's model and its spatial correlation (sim/sensors/error_correlation.hpp).
  const sim::DepthErrorStats& depth_errors() const { return depth_errors_; }
  /// Each served camera's first physical-path image (infrared, or ToF amplitude), in serving
  /// order: what its matcher saw (empty pixels: a parametric camera).
  struct IrImage {
    std::string camera;
    int width = 0, height = 0, bits = 0;
    std::vector<std::uint16_t> pixels;
  };
  const std::vector<IrImage>& first_ir() const { return first_ir_; }
  /// Makes Next()/Skip() throw after `n` sets, as a camera that stops delivering (tests; the
  /// simulated device's fail_after). -1 = never.
  void FailAfter(long n) { fail_after_ = n; }

 private:
  bool Advance();  // steps the world to the next frame instant; false at the end
  long bound_stride_ = 0;
  std::vector<BoundSample> bounds_;
  sim::DepthErrorStats depth_errors_;
  std::vector<IrImage> first_ir_;
  const Scenario& s_;
  std::vector<int> served_;
  std::vector<sources::SourceCamera> cameras_;
  std::vector<const sim::CameraConfig*> all_;
  std::vector<CameraBelief> beliefs_;  ///< per scenario camera
  double rate_ = 30;
  long frames_ = 0, next_ = 0, fail_after_ = -1;
  sim::Scene scene_;
  sim::ReferenceFn reference_;
  std::unique_ptr<sim::WorldPlayback> playback_;
  std::vector<sim::ContactEvent> contacts_;
  long contact_events_ = 0;
  sim::JointState state_;
  sim::ScenePoser pose_;
  int capture_threads_ = 0;
  std::unique_ptr<ParallelCapture> capture_;  ///< a renderer and a scene per capture thread
  std::vector<long> robot_pixels_;
};

}  // namespace armsight::harness
