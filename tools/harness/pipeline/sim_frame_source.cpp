#include "harness/pipeline/sim_frame_source.hpp"

#include "harness/pipeline/belief_calibration.hpp"
#include "harness/pipeline/parallel_capture.hpp"
#include "harness/pipeline/sim_frames.hpp"
#include "sim/sensors/cramer_rao.hpp"
#include "sim/render/scene_builder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

namespace armsight::harness {

SimFrameSource::SimFrameSource(const Scenario& s, std::vector<int> cameras,
                               sim::ReferenceFn reference)
    : s_(s), served_(std::move(cameras)),
      reference_(reference ? std::move(reference) : TrajectoryReference(s)) {
  if (s.cameras.empty()) throw std::invalid_argument("scenario '" + s.name + "' has no camera");
  if (served_.empty()) {
    for (size_t i = 0; i < s.cameras.size(); ++i) served_.push_back(static_cast<int>(i));
  }
  beliefs_ = ResolveCameraBeliefs(s);
  for (int i : served_) {
    if (i < 0 || i >= static_cast<int>(s.cameras.size())) {
      throw std::invalid_argument("scenario '" + s.name + "': no camera #" + std::to_string(i));
    }
    const sim::CameraConfig& c = s.cameras[i];
    sources::SourceCamera sc;
    sc.name = c.name;
    sc.intrinsics = beliefs_[i].intrinsics;
    sc.rate_hz = c.rate_hz;
    sc.has_extrinsics = true;
    sc.T_world_camera = beliefs_[i].T_world_camera;
    cameras_.push_back(sc);
  }
  for (const auto& c : s.cameras) all_.push_back(&c);
  rate_ = s.cameras.front().rate_hz;  // run's frame clock, whichever cameras are served
  frames_ = FrameCount(s);
  for (auto& c : cameras_) c.frames = frames_;
  scene_ = sim::BuildScene(s.robot, s.environment);
  playback_ = std::make_unique<sim::WorldPlayback>(s.robot, s.environment, reference_, s.physics);
  pose_ = TruthPoser(s, reference_, state_);
  state_ = playback_->AdvanceTo(0.0);
}

SimFrameSource::~SimFrameSource() = default;

Eigen::VectorXd SimFrameSource::TruthAt(double t) const {
  return harness::TruthAt(s_, reference_, state_, t);
}

long SimFrameSource::FrameCount(const Scenario& s) {
  const double frames = std::floor(s.duration_s * s.cameras.front().rate_hz + 1e-9) + 1;
  if (!(frames <= kMaxFrames)) {  // also NaN; a run keeps a record per frame
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "scenario '%s': duration_s = %g s at %g Hz is %.3g frames; at most %.0f",
                  s.name.c_str(), s.duration_s, s.cameras.front().rate_hz, frames,
                  static_cast<double>(kMaxFrames));
    throw std::invalid_argument(buf);
  }
  return static_cast<long>(frames);
}

std::string SimFrameSource::Describe() const { return "sim:" + s_.file; }

std::optional<double> SimFrameSource::PeekTime() const {
  if (next_ >= frames_) return std::nullopt;
  return next_ / rate_;
}

bool SimFrameSource::Advance() {
  if (next_ >= frames_) return false;
  if (fail_after_ >= 0 && next_ >= fail_after_) {
    throw std::runtime_error(Describe() + ": stopped delivering frames after frame " +
                             std::to_string(next_ - 1) + " (fail_after " +
                             std::to_string(fail_after_) + ")");
  }
  state_ = playback_->AdvanceTo(next_ / rate_);
  for (sim::ContactEvent& e : playback_->TakeContacts()) {
    ++contact_events_;
    if (e.onset) contacts_.push_back(std::move(e));
  }
  return true;
}

bool SimFrameSource::Skip() {
  if (!Advance()) return false;
  ++next_;
  return true;
}

std::optional<tracker::FrameSet> SimFrameSource::Next() {
  if (!Advance()) return std::nullopt;
  // Created on the thread that renders (its renderers' OSMesa contexts live there).
  if (!capture_) {
    const int threads =
        capture_threads_ > 0 ? capture_threads_ : CaptureThreads(static_cast<int>(served_.size()));
    capture_ = std::make_unique<ParallelCapture>(
        scene_, std::min(threads, static_cast<int>(served_.size())));
  }
  const long k = next_++;
  tracker::FrameSet set;
  const double t_k = k / rate_;
  set.time = t_k + StampError(s_.belief, s_.seed, k);
  set.index = k;
  std::vector<sim::CapturedFrame> captured(served_.size());
  std::vector<ParallelCapture::Job> jobs;
  for (size_t j = 0; j < served_.size(); ++j) {
    jobs.push_back([this, j, k, t_k, &captured](sim::Renderer& renderer, sim::Scene& scene) {
      const int ci = served_[j];
      const double t_capture =
          t_k + beliefs_[ci].capture_delay_s + CaptureJitter(s_.belief, s_.seed, ci, k);
      captured[j] = sim::CaptureFrame(renderer, scene, pose_, s_.cameras[ci], t_capture,
                                      sim::FrameSeed(s_.seed, ci, k), all_);
    });
  }
  capture_->Run(jobs);
  robot_pixels_.clear();
  const bool bound = bound_stride_ > 0 && k % bound_stride_ == 0;
  std::vector<sim::DepthView> truths;
  for (size_t j = 0; j < served_.size(); ++j) {
    const int ci = served_[j];
    const sim::CameraConfig& c = s_.cameras[ci];
    sim::CapturedFrame& f = captured[j];
    long robot = 0;
    for (size_t i = 0; i < f.depth.size() && i < f.truth.label.size(); ++i) {
      robot += f.depth[i] > 0 && f.truth.label[i] >= sim::kFirstLinkLabel &&
               f.truth.label[i] < sim::kFirstObstacleLabel;
    }
    robot_pixels_.push_back(robot);
    set.frames.push_back(ToDepthFrame(c, f, beliefs_[ci], set.time));
    if (first_ir_.size() < served_.size()) first_ir_.resize(served_.size());
    if (first_ir_[j].pixels.empty() && !f.ir.empty())
      first_ir_[j] = {c.name, c.intrinsics.width, c.intrinsics.height, f.ir_bits, f.ir};
    if (bound) {
      depth_errors_.Add(f.truth, f.depth, c.sensor);
      truths.push_back(std::move(f.truth));  // f is done with
    }
  }
  if (bound) {
    std::vector<sim::BoundView> views;
    for (size_t i = 0; i < truths.size(); ++i)
      views.push_back({&truths[i], &s_.cameras[served_[i]].sensor, &captured[i].depth});
    sim::JointBound b =
        sim::JointCramerRao(s_.robot, state_.q, Eigen::Isometry3d::Identity(), views);
    bounds_.push_back(
        {k, b.pixels, std::move(b.sigma), std::move(b.sigma_returned), b.pixels_returned});
  }
  return set;
}

}  // namespace armsight::harness
