#include "harness/jobs/run_job.hpp"

#include "harness/outputs/cramer_rao_outputs.hpp"
#include "harness/outputs/closed_loop_outputs.hpp"
#include "harness/outputs/output_dir.hpp"
#include "harness/outputs/overlay.hpp"
#include "harness/pipeline/host_info.hpp"
#include "harness/outputs/provenance.hpp"
#include "harness/outputs/resources_csv.hpp"
#include "harness/outputs/run_outputs.hpp"
#include "harness/outputs/run_report.hpp"
#include "harness/outputs/camera_frame_files.hpp"
#include "harness/pipeline/sim_frame_source.hpp"
#include "harness/pipeline/sim_frames.hpp"
#include "harness/pipeline/tracking_loop.hpp"
#include "tracker/tracker_factory.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

namespace armsight::harness {
namespace fs = std::filesystem;

namespace {

// One record into the bag: the frames as the cameras delivered them (with the true intrinsics:
// the belief's are what the tracker was told), the truth it is scored against, the estimate.
void WriteToBag(BagExport& bag, const Scenario& s, const FrameRecord& r,
                const tracker::FrameSet* set) {
  if (set) {
    for (const tracker::DepthFrame& d : set->frames) {
      const auto c = std::find_if(s.cameras.begin(), s.cameras.end(),
                                  [&](const sim::CameraConfig& k) { return k.name == d.camera; });
      bag.writer().WriteDepth(d.camera, d.time, c != s.cameras.end() ? c->intrinsics : d.intrinsics,
                              d.depth, bag.encoding());
    }
  }
  if (r.q_true)
    bag.writer().WriteJointState(bags::kJointStatesTopic, r.t, bag.joint_names(), *r.q_true);
  bag.writer().WriteJointState(bags::kEstimateTopic, r.t, bag.joint_names(), r.q_est);
}

/// The joint encoders' seeded noise (one stream over the run).
struct EncoderNoise {
  explicit EncoderNoise(std::uint64_t seed) : rng(seed * 0x9E3779B97F4A7C15ull + 77) {}
  std::mt19937_64 rng;
  std::normal_distribution<double> normal{0.0, 1.0};
};

/// The tracking loop's settings for a simulated run: timing, the truth each record is scored
/// against, and the joint encoders as the tracker's prior (truth + bias + seeded noise).
LoopOptions SimulatedLoopOptions(const Scenario& s, SimFrameSource& source, const RobotModel& robot,
                                 EncoderNoise& encoders) {
  LoopOptions loop;
  loop.realtime = s.timing.realtime;
  loop.slowdown = s.timing.slowdown;
  // A latency (belief.time.latency_s) delays when an estimate can be used: realtime, the loop
  // holds it back; lockstep, it is scored against the truth that much after its frame.
  const double score_delay = s.timing.realtime ? 0.0 : s.belief.latency_s;
  loop.latency_s = s.timing.realtime ? s.belief.latency_s : 0.0;
  loop.predict = s.timing.predict;
  loop.use_delay_s = score_delay;
  loop.lower = robot.LowerLimits();
  loop.upper = robot.UpperLimits();
  loop.truth = [&s, &source, score_delay](long index, double) {
    return std::optional<Eigen::VectorXd>(
        score_delay > 0 ? source.TruthAt(source.FrameTime(index) + score_delay)
                        : WithSag(s, source.truth().q));
  };
  if (s.tracker.prior.enabled) {
    const int dof = robot.dof();
    loop.prior = [&s, &encoders, dof](const std::optional<Eigen::VectorXd>& q_true) {
      tracker::Prior prior;
      prior.q = WithoutSag(s, *q_true);  // encoders read the motors, not the sagged links
      if (s.belief.robot.HasEncoderOffset()) prior.q += s.belief.robot.encoder_offset;
      for (int j = 0; j < dof; ++j)
        prior.q[j] +=
            s.tracker.prior.bias_rad + s.tracker.prior.std_rad * encoders.normal(encoders.rng);
      prior.std = Eigen::VectorXd::Constant(dof, s.tracker.prior.std_rad);
      return std::optional<tracker::Prior>(prior);
    };
  }
  return loop;
}

/// What a simulated run does with each record as the loop makes it: the bag, the cameras'
/// coverage, timing.csv, the overlays, the closed loop's cycle, resources.csv and the progress.
class RunRecorder {
 public:
  RunRecorder(const fs::path& out, const Scenario& s, const RobotModel& robot,
              const RunOptions& options, const SimFrameSource& source,
              const std::string& tracker_name, BagExport* bag, ClosedLoop* closed)
      : out_(out), s_(s), robot_(robot), options_(options), source_(source),
        tracker_name_(tracker_name), bag_(bag), closed_(closed),
        resources_((out / "resources.csv").string(),
                   std::max(1L, std::lround(s.cameras.front().rate_hz))),
        timing_(out / "timing.csv"), frames_(source.frames()) {
    if (options.overlays > 0) overlay_models_ = OverlayModels(robot);
    // Frame indices wanted (the first tracked frame at or after each).
    for (int i = 0; i < options.overlays; ++i) {
      overlay_at_.push_back(options.overlays == 1 ? 0 : i * (frames_ - 1) / (options.overlays - 1));
    }
    timing_ << "t,tracker_ms,iterations,points\n";
  }

  void Record(const FrameRecord& r, const tracker::FrameSet* set,
              const tracker::TrackResult* result) {
    if (bag_) WriteToBag(*bag_, s_, r, set);
    if (set) {
      coverage_.Add(*set, source_.robot_pixels());
      timing_ << FixedOrNan(r.t, 6) << "," << FixedOrNan(*r.tracker_ms, 3) << "," << r.iterations
              << "," << r.points << "\n";
      if (next_overlay_ < overlay_at_.size() && r.index >= overlay_at_[next_overlay_]) {
        while (next_overlay_ < overlay_at_.size() && r.index >= overlay_at_[next_overlay_])
          ++next_overlay_;
        WriteOverlays(r, *set, *result);
      }
    }
    if (closed_) closed_->Cycle(r, set, result);
    resources_.Add(r);
    if (options_.progress)
      options_.progress(static_cast<int>(r.index + 1), static_cast<int>(frames_));
  }

  /// After the loop: timing.csv and resources.csv complete.
  void Finish() {
    if (!timing_) throw std::runtime_error("cannot write " + (out_ / "timing.csv").string());
    resources_.Finish();
  }

  const CoverageCounter& coverage() const { return coverage_; }
  const ResourceLog& resources() const { return resources_; }
  const std::vector<std::string>& overlay_files() const { return overlay_files_; }

 private:
  void WriteOverlays(const FrameRecord& r, const tracker::FrameSet& set,
                     const tracker::TrackResult& result) {
    for (const auto& d : set.frames) {
      char index[32];
      std::snprintf(index, sizeof index, "overlay_%06ld_", r.index);
      const std::string name = index + d.camera + ".png";
      std::ostringstream title;
      title << d.camera << "  t=" << FixedOrNan(r.t, 2) << " s  " << tracker_name_ << " estimate"
            << (result.lost ? "  LOST" : "");
      WriteOverlay(SafeJoin(out_ / "overlays", name, "camera '" + d.camera + "' overlay").string(),
                   d, robot_, overlay_models_, result.q, title.str());
      overlay_files_.push_back(std::string("overlays/") + name);
    }
  }

  const fs::path out_;
  const Scenario& s_;
  const RobotModel& robot_;
  const RunOptions& options_;
  const SimFrameSource& source_;
  const std::string tracker_name_;
  BagExport* bag_;
  ClosedLoop* closed_;
  CoverageCounter coverage_;
  ResourceLog resources_;
  std::ofstream timing_;
  const long frames_;
  std::vector<SurfaceCloud> overlay_models_;
  std::vector<long> overlay_at_;
  size_t next_overlay_ = 0;
  std::vector<std::string> overlay_files_;
};

/// summary.json's `belief` object: how the tracker's world differed from the truth, with the
/// robot part and, for compliant joints, the largest sag of each joint over the scored frames.
nlohmann::ordered_json RunBeliefJson(const Scenario& s, const std::vector<CameraBelief>& resolved,
                                     const RobotModel& robot,
                                     const std::vector<FrameRecord>& records) {
  nlohmann::ordered_json b = BeliefSummary(s.belief, s.cameras, resolved);
  if (s.belief.robot.IsTruth()) return b;
  b["robot"] = RobotBeliefSummary(s.belief.robot, s.robot, robot);
  if (s.belief.robot.joint_stiffness > 0) {
    // The largest sag of each joint over the scored frames: what encoders miss.
    const int dof = robot.dof();
    std::vector<double> sag_max(static_cast<size_t>(dof), 0.0);
    for (const FrameRecord& r : records) {
      if (!r.q_true) continue;
      const Eigen::VectorXd sag = *r.q_true - WithoutSag(s, *r.q_true);
      for (int k = 0; k < dof; ++k)
        sag_max[static_cast<size_t>(k)] =
            std::max(sag_max[static_cast<size_t>(k)], std::abs(sag[k]) * 180 / M_PI);
    }
    b["robot"]["sag_max_deg"] = sag_max;
  }
  return b;
}

/// summary.json's `servo` and `safety` objects, with flat copies of their headline numbers
/// (sweep.csv takes top-level numbers only).
void AddClosedLoopJson(nlohmann::ordered_json& j, const Scenario& s, const ClosedLoop& closed,
                       const SimFrameSource& source, std::vector<ClosedLoopRow>& open_loop,
                       nlohmann::ordered_json& servo_j, nlohmann::ordered_json& safety_j) {
  if (closed.servo()) {
    open_loop = OpenLoopBaseline(s);
    servo_j = ServoSummary(s, closed, open_loop);
    j["servo"] = servo_j;
    j["servo_final_tcp_error_mm"] = servo_j["servoed"]["final_tcp_error_mm"];
    j["servo_rms_tcp_error_mm"] = servo_j["servoed"]["rms_tcp_error_mm"];
    j["servo_settling_time_s"] = servo_j["servoed"]["settling_time_s"];
    j["open_loop_final_tcp_error_mm"] = servo_j["open_loop"]["final_tcp_error_mm"];
  }
  if (closed.safety()) {
    safety_j = SafetySummary(s, closed, source.contact_onsets());
    j["safety"] = safety_j;
    j["safety_protective_stops"] = safety_j["protective_stops"];
    j["safety_false_stops"] = safety_j["false_stops"];
    j["safety_min_separation_true_m"] = safety_j["min_separation_m"]["true"];
    j["safety_contacts_with_people"] = safety_j["contacts_with_people"];
  }
}

/// frames.csv, joints_rad.csv and the TCP trajectories; the TCP as scoring takes it: the true
/// robot's at the truth, the tracker's model's at the estimate.
void WriteRecordFiles(const fs::path& out, const Scenario& s, const RobotModel& robot,
                      const LoopResult& result, const RunSummary& sum, const RunSummary& stale) {
  WriteFramesCsv((out / "frames.csv").string(), result.records, sum, s.timing.realtime, &stale);
  WriteJointsRadCsv((out / "joints_rad.csv").string(), result.records, robot, true);
  const std::string tcp = s.robot.links[TcpLink(s.robot)].name;
  WriteTcpTum((out / "tcp_true.tum").string(), result.records, s.robot, tcp, TcpPoses::kTruth);
  WriteTcpTum((out / "tcp_est.tum").string(), result.records, robot, tcp, TcpPoses::kEstimate);
}

}  // namespace

RunSummary RunScenario(const Scenario& s, const std::string& out_dir, const RunOptions& options) {
  const fs::path out(out_dir);
  fs::create_directories(out / "plots");
  fs::create_directories(out / "overlays");
  const RobotModel& robot = s.tracker_robot;  // what the tracker believes (the truth is s.robot)

  tracker::TrackerConfig tracker_config = s.tracker.config;
  tracker_config.articulated.threads =
      TrackerThreadsPerRun(tracker_config.articulated.threads);  // a sweep's share
  std::unique_ptr<tracker::Tracker> tracker = tracker::MakeTracker(robot, tracker_config);
  // servo: / safety: close a loop through the tracker: the world follows what it streams.
  std::unique_ptr<ClosedLoop> closed = s.ClosedLoop() ? std::make_unique<ClosedLoop>(s) : nullptr;
  SimFrameSource source(s, {}, closed ? closed->Reference() : sim::ReferenceFn{});
  if (closed) closed->Observe(&source.truth());
  // The joints' Cramér–Rao bound on about 20 frame sets of the run (sim/sensors/cramer_rao.hpp).
  source.SampleBoundEvery(std::max(1L, source.frames() / 20));

  // The known start pose, as in the paper; a servoed robot starts the tracker where its
  // encoders say it is (as on a real cell: the offset is what the cameras must find).
  const Eigen::VectorXd q0 =
      closed && closed->servo() ? closed->StartEncoders() : Eigen::VectorXd(source.truth().q);
  tracker->Reset(q0);

  std::unique_ptr<BagExport> bag;
  if (!options.bag.path.empty()) {
    bag = std::make_unique<BagExport>(options.bag, s.robot, s.cameras, 0.0, BagInfo("run", s));
  }
  RunRecorder recorder(out, s, robot, options, source, tracker->name(), bag.get(), closed.get());
  EncoderNoise encoders(s.seed);
  LoopOptions loop = SimulatedLoopOptions(s, source, robot, encoders);
  loop.on_record = [&recorder](const FrameRecord& r, const tracker::FrameSet* set,
                               const tracker::TrackResult* result) {
    recorder.Record(r, set, result);
  };
  const LoopResult result = RunTrackingLoop(source, *tracker, q0, loop);
  if (!result.error.empty()) throw std::runtime_error(result.error);
  recorder.Finish();

  RunSummary sum = ScoreRecords(result.records, s.robot, robot, s.scored_joints);
  const RunSummary stale =
      ScoreRecords(StaleRecords(result.records), s.robot, robot, s.scored_joints);
  WriteRecordFiles(out, s, robot, result, sum, stale);
  nlohmann::ordered_json j;
  j["scenario"] = s.name;
  j["tracker"] = tracker->name();
  j["timing"] = s.timing.realtime ? "realtime" : "lockstep";
  j["slowdown"] = s.timing.slowdown;
  j["seed"] = s.seed;
  const std::vector<CameraBelief>& resolved = source.beliefs();
  if (!s.belief.IsTruth()) j["belief"] = RunBeliefJson(s, resolved, robot, result.records);
  AppendScores(j, sum, s.scored_joints, true, s.timing.realtime);
  j["stale_estimate"] = StaleSummary(result.records, stale, s.timing.predict);
  // Measured, so only in realtime mode (lockstep summaries are byte-identical); resources.csv has
  // them always.
  const auto measured = [&](double v) {
    return s.timing.realtime ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
  };
  j["rss_growth_mb"] = measured(recorder.resources().RssGrowthMb());
  j["frame_ms_slope_per_min"] = measured(recorder.resources().FrameMsSlopePerMin());
  j["cramer_rao"] = BoundSummary(source.bounds(), sum, s.scored_joints, &source.depth_errors());
  // The depth the cameras delivered on the robot, over the bound's sampled frame sets: the share
  // of the robot's pixels that returned a depth, and its RMS error against the truth.
  const auto finite_or_null = [](double v, double scale) {
    return std::isfinite(v) ? nlohmann::ordered_json(std::round(v * scale) / scale)
                            : nlohmann::ordered_json(nullptr);
  };
  j["robot_fill"] = finite_or_null(source.depth_errors().RobotFill(), 1e4);
  j["robot_depth_rms_mm"] = finite_or_null(source.depth_errors().ErrorSigma() * 1e3, 1e3);
  std::vector<ClosedLoopRow> open_loop;
  nlohmann::ordered_json servo_j, safety_j;
  if (closed) AddClosedLoopJson(j, s, *closed, source, open_loop, servo_j, safety_j);
  const RunHealth health = AssessRun(recorder.coverage().cameras(), sum);
  j["status"] = health.status;
  j["warnings"] = health.warnings;
  // Where and how it ran (a sweep's rows come from many machines): the one part of a lockstep
  // summary.json that differs between two runs of the same scenario and seed.
  j["provenance"] = BaseProvenance();
  j["provenance"]["tracker_threads"] = tracker->threads();
  j["provenance"]["scenario_resolved"] = s.resolved;
  WriteJson((out / "summary.json").string(), j);

  const PlotLabels labels{s.name, tracker->name(), s.timing.realtime ? "realtime" : "lockstep"};
  WriteErrorPlots((out / "plots").string(), result.records, sum, s.scored_joints, labels);
  WriteTimingPlot((out / "plots").string(), result.records, labels);
  WriteBoundCsv((out / "cramer_rao.csv").string(), source.bounds(), result.records, sum);
  WriteBoundPlot((out / "plots").string(), source.bounds(), result.records, s.scored_joints,
                 labels);
  if (closed) WriteClosedLoopFiles(out.string(), s, *closed, open_loop);
  for (const SimFrameSource::IrImage& ir : source.first_ir()) {
    if (ir.pixels.empty()) continue;
    fs::create_directories(out / "ir");
    const fs::path dir = out / "ir";
    WriteIrPng(SafeJoin(dir, ir.camera + ".png", "camera name").string(), ir.pixels, ir.width,
               ir.height);
    WriteIrPreview(SafeJoin(dir, ir.camera + "_preview.png", "camera name").string(), ir.pixels,
                   ir.width, ir.height, ir.camera + ": what the physical sensor's imager saw");
  }
  WriteRunReport(out, s, resolved, sum, tracker->name(), s.cameras.front().rate_hz,
                 recorder.overlay_files(), health, j["cramer_rao"], j["stale_estimate"],
                 closed ? ClosedLoopReport(s, servo_j, safety_j) : std::string(),
                 tracker->threads());
  if (options.health) *options.health = health;
  if (bag) bag->Commit();
  sum.report_path = (out / "report.md").string();
  return sum;
}

}  // namespace armsight::harness
