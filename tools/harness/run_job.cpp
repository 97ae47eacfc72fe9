#include "harness/run_job.hpp"

#include "harness/bound_outputs.hpp"
#include "harness/closed_loop_outputs.hpp"
#include "harness/output_dir.hpp"
#include "harness/overlay.hpp"
#include "harness/host_info.hpp"
#include "harness/provenance.hpp"
#include "harness/resource_log.hpp"
#include "harness/run_outputs.hpp"
#include "harness/sim_frame_source.hpp"
#include "harness/sim_frames.hpp"
#include "harness/tracking_loop.hpp"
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

void WriteRunReport(const fs::path& out, const Scenario& s, const std::vector<CameraBelief>& resolved, const RunSummary& sum,
                    const std::string& tracker, double rate, const std::vector<std::string>& overlay_files, const RunHealth& health,
                    const nlohmann::ordered_json& bound, const nlohmann::ordered_json& stale, const std::string& closed_loop,
                    int tracker_threads) {
  std::ofstream f(out / "report.md");
  f << "# " << s.name << " — " << tracker << " tracker, " << (s.timing.realtime ? "realtime" : "lockstep") << " (seed "
    << s.seed << ")\n\n";
  f << "Scenario: `" << s.file << "`. " << s.cameras.size() << " camera(s):";
  for (const auto& c : s.cameras) f << " " << c.name << " (" << c.sensor.preset << ")";
  f << ". " << sum.frames << " frames at " << rate << " Hz, " << sum.frames_tracked << " tracked, " << sum.frames_dropped
    << " dropped, " << sum.frames_lost << " with the track lost (" << sum.lost_events << " lost event(s)), "
    << sum.frames_unconfirmed << " with a joint the data did not confirm; " << sum.frames_wrong_unflagged
    << " confidently wrong (a scored joint more than " << kWrongDeg << "° off without a flag).\n\n";
  if (!s.belief.IsTruth()) {
    // The gap between the truth and what the tracker was told (the scenario's belief: section).
    f << "The tracker was not told the truth (`belief:`):";
    for (size_t i = 0; i < resolved.size(); ++i) {
      const CameraIntrinsics& K = s.cameras[i].intrinsics;
      f << (i ? ";" : "") << " " << s.cameras[i].name << " pose " << FixedOrNan(resolved[i].pose_error_m * 1e3, 2) << " mm / "
        << FixedOrNan(resolved[i].pose_error_rad * 180 / M_PI, 3) << "° off, fx " << FixedOrNan((resolved[i].intrinsics.fx / K.fx - 1) * 100, 2)
        << " %, principal point " << FixedOrNan(std::hypot(resolved[i].intrinsics.cx - K.cx, resolved[i].intrinsics.cy - K.cy), 2)
        << " px, captures " << FixedOrNan(resolved[i].capture_delay_s * 1e3, 1) << " ms late";
      if (!resolved[i].calibration.empty()) f << " (pose from " << resolved[i].calibration << ")";
    }
    f << "; capture jitter " << FixedOrNan(s.belief.jitter_s * 1e3, 1) << " ms, latency " << FixedOrNan(s.belief.latency_s * 1e3, 1)
      << " ms, stamp jitter " << FixedOrNan(s.belief.stamp_jitter_s * 1e3, 1) << " ms.\n\n";
    if (const RobotBelief& rb = s.belief.robot; !rb.IsTruth()) {
      f << "The tracker's robot model: `" << (rb.model_path.empty() ? s.robot.source : rb.model_path) << "`, every joint origin "
        << FixedOrNan(rb.link_error_m * 1e3, 2) << " mm and every revolute joint's zero " << FixedOrNan(rb.joint_zero_error_rad * 180 / M_PI, 3)
        << "° off the true robot's";
      if (rb.joint_stiffness > 0) f << "; its joints compliant (" << FixedOrNan(rb.joint_stiffness, 0) << " N m/rad): the links sag under gravity";
      for (size_t i = 0; i < rb.unmodelled.size(); ++i) {
        f << (i ? ", " : "; not in it: ") << rb.unmodelled[i].name << " (on " << rb.unmodelled[i].link << ")";
      }
      f << ".\n\n";
    }
  }
  if (health.degraded()) f << "**Degraded: this result cannot be trusted as a whole.**\n\n";
  for (const auto& w : health.warnings) f << "- warning: " << w << "\n";
  if (!health.warnings.empty()) f << "\n";
  f << "| joint | RMS error [deg] | max error [deg] | Cramér–Rao bound, one frame set [deg] | RMS / bound | the bound's RMS over the run [deg] | RMS / that | "
       "that RMS over the pixels returned [deg] | scored |\n"
       "|---|---|---|---|---|---|---|---|---|\n";
  const auto cell = [](const nlohmann::ordered_json& v, int digits) {
    return v.is_null() ? std::string("unobservable") : FixedOrNan(v.get<double>(), digits);
  };
  for (size_t j = 0; j < sum.joint_rms_deg.size(); ++j) {
    const bool sc = std::find(s.scored_joints.begin(), s.scored_joints.end(), static_cast<int>(j)) != s.scored_joints.end();
    f << "| " << j + 1 << " | " << FixedOrNan(sum.joint_rms_deg[j], 3) << " | " << FixedOrNan(sum.joint_max_deg[j], 3) << " | "
      << cell(bound["per_frame_set_deg"][j], 4) << " | " << (bound["rms_over_bound"][j].is_null() ? std::string("-") : cell(bound["rms_over_bound"][j], 2))
      << " | " << cell(bound["rms_deg"][j], 4) << " | "
      << (bound["rms_over_rms_bound"][j].is_null() ? std::string("-") : cell(bound["rms_over_rms_bound"][j], 2)) << " | "
      << cell(bound["returned_rms_deg"][j], 4) << " | " << (sc ? "yes" : "no (not observable in this scenario)") << " |\n";
  }
  f << "\nThe bound (`sim/cramer_rao.hpp`, median over " << bound["frame_sets_sampled"].get<size_t>()
    << " sampled frame sets): the smallest standard deviation any unbiased estimate from one frame set can have, from the "
       "visible geometry and the sensor's per-pixel depth noise. A still scene averaged over N frames can reach bound / sqrt(N). "
       "Its RMS over the sampled frame sets is the RMS error the best estimate from each frame set alone would have over the run: "
       "on a moving robot it shows the poses where a joint is hardly seen, which the median hides (per frame set: `cramer_rao.csv`). "
       "The bound models the random dropouts by their probability; over the pixels that returned a depth (the next column) it "
       "is what the frames as captured allowed, with the exposure's smear and the depth edges' dropout as they fell.\n\n";
  if (fs::exists(out / "plots" / "cramer_rao.png")) f << "![Cramér–Rao bound](plots/cramer_rao.png)\n\n";
  f << "\nMean joint RMS over scored joints: **" << FixedOrNan(sum.joint_rms_deg_mean, 3) << " deg**; TCP RMS **"
    << FixedOrNan(sum.tcp_rms_mm, 2) << " mm** (max " << FixedOrNan(sum.tcp_max_mm, 2) << " mm); tracker median "
    << FixedOrNan(sum.tracker_ms_median, 2) << " ms, p95 " << FixedOrNan(sum.tracker_ms_p95, 2)
    << " ms per update on this machine" << ThreadsNote(tracker_threads) << ".\n\n";
  if (stale["age_ms_mean"].get<double>() > 0) {
    // Realtime (or a latency): the estimate is used later than its frame was captured.
    f << "Estimates are used on average " << FixedOrNan(stale["age_ms_mean"].get<double>(), 1) << " ms after their frames; ";
    if (stale["predicted"].get<bool>()) {
      f << "scored predicted to that time by the tracker's motion model. As they finished (`stale_estimate`): mean joint RMS "
        << FixedOrNan(stale["joint_rms_deg_mean"].get<double>(), 3) << " deg, TCP RMS " << FixedOrNan(stale["tcp_rms_mm"].get<double>(), 2)
        << " mm.\n\n";
    } else {
      f << "scored as they finished (`timing.predict: false`).\n\n";
    }
  }
  f << "![joint error](plots/joint_error.png)\n\n![TCP error](plots/tcp_error.png)\n\n";
  if (fs::exists(out / "plots" / "tracker_ms.png")) f << "![tracker time](plots/tracker_ms.png)\n\n";
  f << closed_loop;
  f << "## Overlays (model at the estimate over the captured depth, as the paper's Fig. 1)\n\n";
  for (const auto& o : overlay_files) f << "![" << o << "](" << o << ")\n";
  if (!f) throw std::runtime_error("cannot write " + (out / "report.md").string());
}

// One record into the bag: the frames as the cameras delivered them (with the true intrinsics:
// the belief's are what the tracker was told), the truth it is scored against, the estimate.
void WriteToBag(BagExport& bag, const Scenario& s, const FrameRecord& r, const tracker::FrameSet* set) {
  if (set) {
    for (const tracker::DepthFrame& d : set->frames) {
      const auto c = std::find_if(s.cameras.begin(), s.cameras.end(), [&](const sim::CameraConfig& k) { return k.name == d.camera; });
      bag.writer().WriteDepth(d.camera, d.time, c != s.cameras.end() ? c->intrinsics : d.intrinsics, d.depth, bag.encoding());
    }
  }
  if (r.q_true) bag.writer().WriteJointState(bags::kJointStatesTopic, r.t, bag.joint_names(), *r.q_true);
  bag.writer().WriteJointState(bags::kEstimateTopic, r.t, bag.joint_names(), r.q_est);
}

}  // namespace

RunSummary RunScenario(const Scenario& s, const std::string& out_dir, const RunOptions& options) {
  const fs::path out(out_dir);
  fs::create_directories(out / "plots");
  fs::create_directories(out / "overlays");
  const RobotModel& robot = s.tracker_robot;  // what the tracker believes (the truth is s.robot)
  const int dof = robot.dof();

  tracker::TrackerConfig tracker_config = s.tracker.config;
  tracker_config.articulated.threads = TrackerThreadsPerRun(tracker_config.articulated.threads);  // a sweep's share
  std::unique_ptr<tracker::Tracker> tracker = tracker::MakeTracker(robot, tracker_config);
  // servo: / safety: close a loop through the tracker: the world follows what it streams.
  std::unique_ptr<ClosedLoop> closed = s.ClosedLoop() ? std::make_unique<ClosedLoop>(s) : nullptr;
  SimFrameSource source(s, {}, closed ? closed->Reference() : sim::ReferenceFn{});
  if (closed) closed->Observe(&source.truth());
  // The joints' Cramér–Rao bound on about 20 frame sets of the run (sim/cramer_rao.hpp).
  source.SampleBoundEvery(std::max(1L, source.frames() / 20));
  const std::vector<SurfaceCloud> overlay_models = options.overlays > 0 ? OverlayModels(robot) : std::vector<SurfaceCloud>{};
  const long n = source.frames();
  std::vector<long> overlay_at;  // frame indices wanted (the first tracked frame at or after each)
  for (int i = 0; i < options.overlays; ++i) overlay_at.push_back(options.overlays == 1 ? 0 : i * (n - 1) / (options.overlays - 1));

  // The known start pose, as in the paper; a servoed robot starts the tracker where its
  // encoders say it is (as on a real cell: the offset is what the cameras must find).
  const Eigen::VectorXd q0 = closed && closed->servo() ? closed->StartEncoders() : Eigen::VectorXd(source.truth().q);
  tracker->Reset(q0);

  std::unique_ptr<BagExport> bag;
  if (!options.bag.path.empty()) {
    bag = std::make_unique<BagExport>(options.bag, s.robot, s.cameras, 0.0, BagInfo("run", s));
  }

  CoverageCounter coverage;
  ResourceLog resources((out / "resources.csv").string(), std::max(1L, std::lround(s.cameras.front().rate_hz)));
  std::ofstream timing(out / "timing.csv");
  timing << "t,tracker_ms,iterations,points\n";
  size_t next_overlay = 0;
  std::vector<std::string> overlay_files;
  // Encoder prior: truth + bias + seeded noise.
  std::mt19937_64 encoder_rng(s.seed * 0x9E3779B97F4A7C15ull + 77);
  std::normal_distribution<double> encoder_noise(0.0, 1.0);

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
  loop.truth = [&](long index, double) {
    return std::optional<Eigen::VectorXd>(score_delay > 0 ? source.TruthAt(source.FrameTime(index) + score_delay)
                                                          : WithSag(s, source.truth().q));
  };
  if (s.tracker.prior.enabled) {
    loop.prior = [&](const std::optional<Eigen::VectorXd>& q_true) {
      tracker::Prior prior;
      prior.q = WithoutSag(s, *q_true);  // encoders read the motors, not the sagged links
      if (s.belief.robot.HasEncoderOffset()) prior.q += s.belief.robot.encoder_offset;
      for (int j = 0; j < dof; ++j) prior.q[j] += s.tracker.prior.bias_rad + s.tracker.prior.std_rad * encoder_noise(encoder_rng);
      prior.std = Eigen::VectorXd::Constant(dof, s.tracker.prior.std_rad);
      return std::optional<tracker::Prior>(prior);
    };
  }
  loop.on_record = [&](const FrameRecord& r, const tracker::FrameSet* set, const tracker::TrackResult* result) {
    if (bag) WriteToBag(*bag, s, r, set);
    if (set) {
      coverage.Add(*set, source.robot_pixels());
      timing << FixedOrNan(r.t, 6) << "," << FixedOrNan(*r.tracker_ms, 3) << "," << r.iterations << "," << r.points << "\n";
      if (next_overlay < overlay_at.size() && r.index >= overlay_at[next_overlay]) {
        while (next_overlay < overlay_at.size() && r.index >= overlay_at[next_overlay]) ++next_overlay;
        for (const auto& d : set->frames) {
          char index[32];
          std::snprintf(index, sizeof index, "overlay_%06ld_", r.index);
          const std::string name = index + d.camera + ".png";
          std::ostringstream title;
          title << d.camera << "  t=" << FixedOrNan(r.t, 2) << " s  " << tracker->name() << " estimate" << (result->lost ? "  LOST" : "");
          WriteOverlay(SafeJoin(out / "overlays", name, "camera '" + d.camera + "' overlay").string(), d, robot, overlay_models, result->q, title.str());
          overlay_files.push_back(std::string("overlays/") + name);
        }
      }
    }
    if (closed) closed->Cycle(r, set, result);
    resources.Add(r);
    if (options.progress) options.progress(static_cast<int>(r.index + 1), static_cast<int>(n));
  };
  const LoopResult result = RunTrackingLoop(source, *tracker, q0, loop);
  if (!result.error.empty()) throw std::runtime_error(result.error);
  if (!timing) throw std::runtime_error("cannot write " + (out / "timing.csv").string());
  resources.Finish();

  RunSummary sum = ScoreRecords(result.records, s.robot, robot, s.scored_joints);
  const RunSummary stale = ScoreRecords(StaleRecords(result.records), s.robot, robot, s.scored_joints);
  WriteFramesCsv((out / "frames.csv").string(), result.records, sum, s.timing.realtime, &stale);
  WriteJointsRadCsv((out / "joints_rad.csv").string(), result.records, robot, true);
  // The TCP as scoring takes it: the true robot's at the truth, the tracker's model's at the estimate.
  const std::string tcp = s.robot.links[TcpLink(s.robot)].name;
  WriteTcpTum((out / "tcp_true.tum").string(), result.records, s.robot, tcp, TcpPoses::kTruth);
  WriteTcpTum((out / "tcp_est.tum").string(), result.records, robot, tcp, TcpPoses::kEstimate);
  nlohmann::ordered_json j;
  j["scenario"] = s.name;
  j["tracker"] = tracker->name();
  j["timing"] = s.timing.realtime ? "realtime" : "lockstep";
  j["slowdown"] = s.timing.slowdown;
  j["seed"] = s.seed;
  const std::vector<CameraBelief>& resolved = source.beliefs();
  if (!s.belief.IsTruth()) {
    j["belief"] = BeliefSummary(s.belief, s.cameras, resolved);
    if (!s.belief.robot.IsTruth()) {
      j["belief"]["robot"] = RobotBeliefSummary(s.belief.robot, s.robot, robot);
      if (s.belief.robot.joint_stiffness > 0) {
        // The largest sag of each joint over the scored frames: what encoders miss.
        std::vector<double> sag_max(static_cast<size_t>(dof), 0.0);
        for (const FrameRecord& r : result.records) {
          if (!r.q_true) continue;
          const Eigen::VectorXd sag = *r.q_true - WithoutSag(s, *r.q_true);
          for (int k = 0; k < dof; ++k) sag_max[static_cast<size_t>(k)] = std::max(sag_max[static_cast<size_t>(k)], std::abs(sag[k]) * 180 / M_PI);
        }
        j["belief"]["robot"]["sag_max_deg"] = sag_max;
      }
    }
  }
  AppendScores(j, sum, s.scored_joints, true, s.timing.realtime);
  j["stale_estimate"] = StaleSummary(result.records, stale, s.timing.predict);
  // Measured, so only in realtime mode (lockstep summaries are byte-identical); resources.csv has them always.
  const auto measured = [&](double v) { return s.timing.realtime ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr); };
  j["rss_growth_mb"] = measured(resources.RssGrowthMb());
  j["frame_ms_slope_per_min"] = measured(resources.FrameMsSlopePerMin());
  j["cramer_rao"] = BoundSummary(source.bounds(), sum, s.scored_joints);
  std::vector<ClosedLoopRow> open_loop;
  nlohmann::ordered_json servo_j, safety_j;
  if (closed) {
    if (closed->servo()) {
      open_loop = OpenLoopBaseline(s);
      servo_j = ServoSummary(s, *closed, open_loop);
      j["servo"] = servo_j;
      // Flat copies for sweep.csv (which takes top-level numbers only).
      j["servo_final_tcp_error_mm"] = servo_j["servoed"]["final_tcp_error_mm"];
      j["servo_rms_tcp_error_mm"] = servo_j["servoed"]["rms_tcp_error_mm"];
      j["servo_settling_time_s"] = servo_j["servoed"]["settling_time_s"];
      j["open_loop_final_tcp_error_mm"] = servo_j["open_loop"]["final_tcp_error_mm"];
    }
    if (closed->safety()) {
      safety_j = SafetySummary(s, *closed, source.contact_onsets());
      j["safety"] = safety_j;
      j["safety_protective_stops"] = safety_j["protective_stops"];
      j["safety_false_stops"] = safety_j["false_stops"];
      j["safety_min_separation_true_m"] = safety_j["min_separation_m"]["true"];
      j["safety_contacts_with_people"] = safety_j["contacts_with_people"];
    }
  }
  const RunHealth health = AssessRun(coverage.cameras(), sum);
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
  WriteBoundPlot((out / "plots").string(), source.bounds(), result.records, s.scored_joints, labels);
  if (closed) WriteClosedLoopFiles(out.string(), s, *closed, open_loop);
  WriteRunReport(out, s, resolved, sum, tracker->name(), s.cameras.front().rate_hz, overlay_files, health, j["cramer_rao"], j["stale_estimate"],
                 closed ? ClosedLoopReport(s, servo_j, safety_j) : std::string(), tracker->threads());
  if (options.health) *options.health = health;
  if (bag) bag->Commit();
  sum.report_path = (out / "report.md").string();
  return sum;
}

}  // namespace armsight::harness
