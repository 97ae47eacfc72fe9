#include "harness/jobs/track_job.hpp"
#include "harness/pipeline/bag_truth.hpp"

#include "harness/scenario/joint_args.hpp"
#include "harness/outputs/output_dir.hpp"
#include "harness/outputs/overlay.hpp"
#include "harness/pipeline/host_info.hpp"
#include "harness/outputs/provenance.hpp"
#include "harness/pipeline/run_health.hpp"
#include "harness/scenario/robot_args.hpp"
#include "harness/outputs/run_outputs.hpp"
#include "harness/scenario/scenario.hpp"
#include "harness/scenario/scenario_tree.hpp"
#include "harness/scenario/yaml_json.hpp"
#include "harness/scenario/tracker_yaml.hpp"
#include "harness/pipeline/tracking_loop.hpp"
#include "harness/pipeline/truth_csv.hpp"
#include "sim/cameras/camera_rig.hpp"
#include "config/safe_name.hpp"
#include "tracker/tracker_factory.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace armsight::harness {
namespace fs = std::filesystem;

namespace {

std::unique_ptr<sources::FrameSource> OpenSources(const TrackOptions& o, const RobotModel& robot) {
  if (o.sources.empty()) throw std::runtime_error("no --source given");
  sources::SourceOptions options = o.source;
  options.world_frame =
      robot.links.front().name;  // a bag's /tf_static: the robot's base frame is the world
  std::vector<std::unique_ptr<sources::FrameSource>> sources;
  for (const auto& uri : o.sources) sources.push_back(sources::OpenFrameSource(uri, options));
  std::unique_ptr<sources::FrameSource> source = sources::CombineSources(std::move(sources));
  for (const auto& [name, file] : o.source.camera_info) {
    const auto& cams = source->Cameras();
    if (std::none_of(cams.begin(), cams.end(),
                     [&n = name](const sources::SourceCamera& c) { return c.name == n; })) {
      std::string names;
      for (const auto& c : cams) names += (names.empty() ? "" : ", ") + c.name;
      throw std::runtime_error("--camera-info " + name + "=" + file + ": the source " +
                               source->Describe() + " has no camera '" + name +
                               "' (its cameras: " + names + ")");
    }
  }
  if (!o.rig_path.empty()) {
    std::vector<sources::CameraExtrinsics> rig;
    for (const auto& c : sim::LoadRig(o.rig_path)) rig.push_back({c.name, c.T_world_camera});
    return sources::ApplyExtrinsics(std::move(source), rig, "rig " + o.rig_path);
  }
  for (const auto& c : source->Cameras()) {
    if (!c.has_extrinsics) {
      throw std::runtime_error(
          source->Describe() + ": camera '" + c.name +
          "' has no extrinsics: give --rig FILE (a rig file, as `armsight calibrate` writes it)");
    }
  }
  return source;
}

/// What the `bag:` sources say besides their frames, each bag read once for it: the joints its
/// armsight run scored (the first bag with /armsight/info) and, when `with_truth`, the true
/// joints (the first bag with the joint topic).
struct BagExtras {
  std::optional<std::vector<int>> scored;
  std::optional<BagJointTruth> truth;
};
BagExtras ReadBagExtras(const TrackOptions& o, const RobotModel& robot, bool with_truth) {
  BagExtras x;
  for (const auto& uri : o.sources) {
    if (uri.rfind("bag:", 0) != 0) continue;
    const bags::BagReader reader(uri.substr(4));
    if (!x.scored) x.scored = BagScoredJoints(reader, robot.dof());
    if (with_truth && !o.joint_topic.empty() && !x.truth)
      x.truth = BagJointTruth::Load(reader, o.joint_topic, robot);
  }
  return x;
}

/// The truth file that comes with the first `dir:` source, if any.
std::string DefaultTruth(const TrackOptions& o) {
  for (const auto& uri : o.sources) {
    if (uri.rfind("dir:", 0) == 0 && fs::exists(fs::path(uri.substr(4)) / "truth.csv"))
      return (fs::path(uri.substr(4)) / "truth.csv").string();
  }
  return "";
}

void WriteTrackReport(const fs::path& out, const TrackOptions& o,
                      const sources::FrameSource& source, const TrackSummary& t,
                      const std::string& tracker, const std::vector<int>& scored,
                      const std::vector<std::string>& overlays, int tracker_threads) {
  const RunSummary& s = t.scores;
  std::ofstream f(out / "report.md");
  f << "# " << source.Describe() << " — " << tracker << " tracker\n\n";
  f << source.Cameras().size() << " camera(s):";
  for (const auto& c : source.Cameras())
    f << " " << c.name << " (" << c.intrinsics.width << "x" << c.intrinsics.height << ")";
  f << "; extrinsics from " << (o.rig_path.empty() ? "the source" : "`" + o.rig_path + "`")
    << "; start pose from " << t.start_from << ".\n\n";
  f << s.frames << " frames, " << s.frames_tracked << " tracked, " << s.frames_no_observation
    << " without observation, " << s.frames_lost << " with the track lost (" << s.lost_events
    << " lost event(s)); tracker median " << FixedOrNan(s.tracker_ms_median, 2) << " ms, p95 "
    << FixedOrNan(s.tracker_ms_p95, 2) << " ms per update on this machine"
    << ThreadsNote(tracker_threads) << ".\n\n";
  for (const auto& n : source.Notes()) f << "Source: " << n << ".\n\n";
  if (!t.error.empty()) f << "**The run failed part-way:** " << t.error << "\n\n";
  if (t.health.degraded()) f << "**Degraded: this result cannot be trusted as a whole.**\n\n";
  for (const auto& w : t.health.warnings) f << "- warning: " << w << "\n";
  if (!t.health.warnings.empty()) f << "\n";
  if (t.stopped) f << "**Stopped on request** (Ctrl-C); everything up to then is here.\n\n";
  if (t.has_truth) {
    f << "Scored against `" << t.truth_path << "` (" << s.frames_scored
      << " frames):\n\n| joint | RMS error [deg] | max error [deg] | scored |\n|---|---|---|---|\n";
    for (size_t j = 0; j < s.joint_rms_deg.size(); ++j) {
      const bool sc = std::find(scored.begin(), scored.end(), static_cast<int>(j)) != scored.end();
      f << "| " << j + 1 << " | " << FixedOrNan(s.joint_rms_deg[j], 3) << " | "
        << FixedOrNan(s.joint_max_deg[j], 3) << " | " << (sc ? "yes" : "no") << " |\n";
    }
    f << "\nMean joint RMS over scored joints: **" << FixedOrNan(s.joint_rms_deg_mean, 3)
      << " deg**; TCP RMS **" << FixedOrNan(s.tcp_rms_mm, 2) << " mm** (max "
      << FixedOrNan(s.tcp_max_mm, 2) << " mm).\n\n";
    f << "![joint error](plots/joint_error.png)\n\n![TCP error](plots/tcp_error.png)\n\n";
  } else {
    f << "No ground truth: the figures below are the tracker's own.\n\n";
  }
  f << "![joint estimates](plots/joint_estimates.png)\n\n![per-joint std](plots/joint_std.png)\n\n";
  if (fs::exists(out / "plots" / "tracker_ms.png"))
    f << "![tracker time](plots/tracker_ms.png)\n\n";
  if (!overlays.empty()) {
    f << "## Overlays (model at the estimate over the captured depth)\n\n";
    for (const auto& p : overlays) f << "![" << p << "](" << p << ")\n";
  }
  if (!f) throw std::runtime_error("cannot write " + (out / "report.md").string());
}

/// What `track` is told before it opens a source: the `tracker:` and `scoring:` settings after
/// `--set`, the robot, the truth to score against. Read first: a mistake should not wait for a
/// device.
struct TrackSettings {
  YAML::Node root{YAML::NodeType::Map};
  TrackerSection section;
  RobotModel robot;
  std::vector<int> scored;
  std::string truth_path;
  BagExtras bag;
};

TrackSettings ReadTrackSettings(const TrackOptions& o) {
  TrackSettings s;
  config::YamlReader reader("track");
  s.root["tracker"]["method"] = o.tracker_method;
  for (const auto& a : o.set) ApplyOverride(s.root, a, reader);
  reader.CheckKeys(s.root, "", {"tracker", "scoring"});
  s.section = TrackerFromYaml(s.root["tracker"], reader);
  if (s.section.prior.enabled)
    throw std::runtime_error(
        "tracker.prior: simulated encoders need the simulator's truth; not available in track");
  s.robot = LoadRobotWithTool(o.robot_path.empty() ? BundledRobotPath() : o.robot_path, o.tool_path,
                              true);
  s.scored = ScoredJointsFromYaml(s.root["scoring"], reader, s.robot.dof());
  s.truth_path = o.truth_path.empty() ? DefaultTruth(o) : o.truth_path;
  // A bag's joint states are looked up by time: real cameras and encoders have their own clocks.
  s.bag = ReadBagExtras(o, s.robot, s.truth_path.empty());
  // A bag armsight wrote says which joints its run scored: tracking it scores the same ones.
  if (!(s.root["scoring"] && s.root["scoring"]["joints"]) && s.bag.scored) s.scored = *s.bag.scored;
  return s;
}

/// Where the tracker starts: --start-q, else the truth at the first frame (a bag's by time, a
/// truth.csv's by frame), else home; `summary.start_from` says which.
Eigen::VectorXd StartPose(const TrackOptions& o, const RobotModel& robot,
                          const sources::FrameSource& source,
                          const std::optional<BagJointTruth>& bag_truth,
                          const std::optional<TruthCsv>& truth, TrackSummary& summary) {
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(robot.dof());
  summary.start_from = "home";
  if (!o.start_q.empty()) {
    q0 = ParseJointValues(o.start_q, robot, "--start-q");
    summary.start_from = "--start-q";
  } else if (bag_truth && source.PeekTime()) {
    if (const auto q = bag_truth->At(*source.PeekTime())) {
      q0 = *q;
      summary.start_from = "the truth at t = " + FixedOrNan(*source.PeekTime(), 3) + " s";
    }
  } else if (truth && truth->size() > 0) {
    const long first = o.source.start_frame;
    if (truth->At(first)) {
      q0 = *truth->At(first);
      summary.start_from = "the truth at frame " + std::to_string(first);
    }
  }
  return q0;
}

/// What `track` does with each record as the loop makes it: estimates.csv (flushed row by row),
/// the cameras' coverage, the overlays (the first set's, and the last one's when more are
/// asked for) and the progress line.
class TrackRecorder {
 public:
  TrackRecorder(const fs::path& out, const TrackOptions& o, const RobotModel& robot,
                const sources::FrameSource& source, const std::string& tracker_name)
      : out_(out), o_(o), robot_(robot), tracker_name_(tracker_name),
        estimates_((out / "estimates.csv").string(), robot.dof()),
        total_(source.Cameras().empty() ? -1 : source.Cameras().front().frames),  // -1: live
        start_(std::chrono::steady_clock::now()) {
    if (o.overlays > 0) overlay_models_ = OverlayModels(robot);
  }

  void Record(const FrameRecord& r, const tracker::FrameSet* set,
              const tracker::TrackResult* result) {
    estimates_.Write(r);
    if (set) coverage_.Add(*set);
    ++n_;
    lost_ += r.lost;
    if (set && o_.overlays > 0) {
      if (overlay_files_.empty())
        WriteOverlays(*set, *result, r.index);
      else if (o_.overlays > 1)
        last_set_ = *set, last_result_ = *result, last_index_ = r.index;
    }
    if (o_.progress) Progress(r);
  }

  /// After the loop: the last overlay asked for.
  void Finish() {
    if (last_set_ && last_index_ >= 0) WriteOverlays(*last_set_, last_result_, last_index_);
  }

  long frames() const { return n_; }
  const CoverageCounter& coverage() const { return coverage_; }
  const std::vector<std::string>& overlay_files() const { return overlay_files_; }

 private:
  void WriteOverlays(const tracker::FrameSet& set, const tracker::TrackResult& r, long index) {
    for (const auto& d : set.frames) {
      char prefix[32];
      std::snprintf(prefix, sizeof prefix, "overlay_%06ld_", index);
      const std::string name = prefix + d.camera + ".png";
      std::ostringstream title;
      title << d.camera << "  t=" << FixedOrNan(set.time, 2) << " s  " << tracker_name_
            << " estimate" << (r.lost ? "  LOST" : "");
      WriteOverlay(SafeJoin(out_ / "overlays", name, "camera '" + d.camera + "' overlay").string(),
                   d, robot_, overlay_models_, r.q, title.str());
      overlay_files_.push_back(std::string("overlays/") + name);
    }
  }

  void Progress(const FrameRecord& r) {
    const double el =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (!(el - last_line_ >= 0.25 || last_line_ < 0)) return;
    last_line_ = el;
    std::ostringstream line;
    line << "track: frame " << r.index << ", t = " << FixedOrNan(r.t, 2) << " s, " << n_
         << " frames in " << FixedOrNan(el, 0) << " s (" << FixedOrNan(n_ / std::max(el, 1e-9), 1)
         << "/s), " << lost_ << " lost";
    if (total_ > n_)
      line << ", " << total_ - n_ << " to go, eta "
           << FixedOrNan(std::ceil(el * (total_ - n_) / n_), 0) << " s";
    o_.progress(line.str(), false);
  }

  const fs::path out_;
  const TrackOptions& o_;
  const RobotModel& robot_;
  const std::string tracker_name_;
  EstimatesCsv estimates_;
  const long total_;
  const std::chrono::steady_clock::time_point start_;
  std::vector<SurfaceCloud> overlay_models_;
  std::vector<std::string> overlay_files_;
  std::optional<tracker::FrameSet> last_set_;
  tracker::TrackResult last_result_;
  long last_index_ = -1;
  double last_line_ = -1;
  long n_ = 0, lost_ = 0;
  CoverageCounter coverage_;
};

/// track's summary.json (docs/architecture.md "Outputs").
nlohmann::ordered_json TrackSummaryJson(const TrackOptions& o, const TrackSettings& settings,
                                        const sources::FrameSource& source,
                                        const tracker::Tracker& tracker,
                                        const TrackSummary& summary,
                                        const std::string& truth_name) {
  nlohmann::ordered_json j;
  j["source"] = source.Describe();
  j["tracker"] = tracker.name();
  j["rig"] =
      o.rig_path.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(o.rig_path);
  j["truth"] =
      summary.has_truth ? nlohmann::ordered_json(truth_name) : nlohmann::ordered_json(nullptr);
  j["source_notes"] = source.Notes();
  j["start"] = summary.start_from;
  j["ended"] = summary.stopped ? "stopped" : summary.error.empty() ? "end of source" : "error";
  j["error"] = summary.error.empty() ? nlohmann::ordered_json(nullptr)
                                     : nlohmann::ordered_json(summary.error);
  AppendScores(j, summary.scores, settings.scored, summary.has_truth, true);
  j["status"] = !summary.error.empty() ? "failed"
                : summary.stopped      ? "interrupted"
                                       : summary.health.status;
  j["warnings"] = summary.health.warnings;
  // Where and how it ran: the settings after --set, and the sources as given.
  j["provenance"] = BaseProvenance();
  j["provenance"]["tracker_threads"] = tracker.threads();
  j["provenance"]["settings_resolved"] = YamlToJson(settings.root);
  j["provenance"]["sources"] = o.sources;
  return j;
}

/// joints_rad.csv, the TCP trajectories, and with records frames.csv (with truth) and the plots.
void WriteTrackFiles(const fs::path& out, const RobotModel& robot, const std::vector<int>& scored,
                     const LoopResult& result, const TrackSummary& summary,
                     const PlotLabels& labels) {
  WriteJointsRadCsv((out / "joints_rad.csv").string(), result.records, robot, summary.has_truth);
  const std::string tcp = robot.links[TcpLink(robot)].name;
  if (summary.has_truth)
    WriteTcpTum((out / "tcp_true.tum").string(), result.records, robot, tcp, TcpPoses::kTruth);
  WriteTcpTum((out / "tcp_est.tum").string(), result.records, robot, tcp, TcpPoses::kEstimate);
  if (result.records.empty()) return;
  if (summary.has_truth) {
    const RunSummary stale = ScoreRecords(StaleRecords(result.records), robot, scored);
    WriteFramesCsv((out / "frames.csv").string(), result.records, summary.scores, true, &stale);
    WriteErrorPlots((out / "plots").string(), result.records, summary.scores, scored, labels);
  }
  WriteEstimatePlots((out / "plots").string(), result.records, labels);
  WriteTimingPlot((out / "plots").string(), result.records, labels);
}

}  // namespace

TrackSummary TrackSources(const TrackOptions& o, const std::string& out_dir) {
  const fs::path out(out_dir);
  const TrackSettings settings = ReadTrackSettings(o);
  const RobotModel& robot = settings.robot;
  const std::vector<int>& scored = settings.scored;

  std::unique_ptr<sources::FrameSource> source = OpenSources(o, robot);
  for (const auto& c : source->Cameras()) {  // names become file names (overlays)
    if (!config::IsSafeName(c.name))
      throw std::runtime_error(source->Describe() +
                               ": camera name: " + config::UnsafeNameMessage(c.name));
  }
  std::optional<TruthCsv> truth;
  if (!settings.truth_path.empty())
    truth = TruthCsv::Load(settings.truth_path, robot.dof(), source->Cameras().front().name);
  const std::optional<BagJointTruth>& bag_truth = settings.bag.truth;
  const std::string truth_name = bag_truth ? "bag:" + bag_truth->describe() : settings.truth_path;

  TrackSummary summary;
  const Eigen::VectorXd q0 = StartPose(o, robot, *source, bag_truth, truth, summary);
  tracker::TrackerConfig tracker_config = settings.section.config;
  tracker_config.articulated.threads =
      TrackerThreadsPerRun(tracker_config.articulated.threads);  // a sweep's share
  std::unique_ptr<tracker::Tracker> tracker = tracker::MakeTracker(robot, tracker_config);
  tracker->Reset(q0);

  fs::create_directories(out / "plots");
  fs::create_directories(out / "overlays");
  TrackRecorder recorder(out, o, robot, *source, tracker->name());
  LoopOptions loop;
  if (truth) loop.truth = [&](long index, double) { return truth->At(index); };
  if (bag_truth) loop.truth = [&](long, double t) { return bag_truth->At(t); };
  loop.stop = o.stop;
  loop.lower = robot.LowerLimits();
  loop.upper = robot.UpperLimits();
  loop.on_record = [&recorder](const FrameRecord& r, const tracker::FrameSet* set,
                               const tracker::TrackResult* result) {
    recorder.Record(r, set, result);
  };
  LoopResult result = RunTrackingLoop(*source, *tracker, q0, loop);
  summary.error = result.error;
  summary.stopped = result.stopped;
  recorder.Finish();

  summary.has_truth = (truth.has_value() || bag_truth.has_value()) &&
                      std::any_of(result.records.begin(), result.records.end(),
                                  [](const FrameRecord& r) { return r.q_true.has_value(); });
  if (summary.has_truth) summary.truth_path = truth_name;
  summary.scores = ScoreRecords(result.records, robot, scored);
  summary.health = AssessRun(recorder.coverage().cameras(), summary.scores);
  WriteJson((out / "summary.json").string(),
            TrackSummaryJson(o, settings, *source, *tracker, summary, truth_name));
  const PlotLabels labels{source->Describe(), tracker->name(), "live"};
  WriteTrackFiles(out, robot, scored, result, summary, labels);
  WriteTrackReport(out, o, *source, summary, tracker->name(), scored, recorder.overlay_files(),
                   tracker->threads());
  summary.report_path = (out / "report.md").string();
  if (o.progress) {
    std::ostringstream line;
    line << "track: " << recorder.frames() << " frames, " << summary.scores.lost_events
         << " lost event(s), "
         << (summary.stopped         ? "stopped"
             : summary.error.empty() ? "end of source"
                                     : "source failed");
    o.progress(line.str(), true);
  }
  return summary;
}

}  // namespace armsight::harness
