#include "harness/outputs/run_outputs.hpp"

#include "harness/outputs/plot.hpp"
#include "robots/kinematics.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace armsight::harness {
namespace {

constexpr double kDeg = 180.0 / M_PI;

double Round(double v, int digits) {
  const double p = std::pow(10.0, digits);
  return std::isfinite(v) ? std::round(v * p) / p : v;
}

/// A std as written: "inf" when unbounded (a joint the data cannot fix), else `scale` x it.
std::string StdCell(double v, double scale) {
  return std::isinf(v) ? "inf" : FixedOrNan(v * scale);
}

}  // namespace

std::string FixedOrNan(double v, int digits) {
  if (!std::isfinite(v)) return "nan";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

std::string ThreadsNote(int threads) {
  return " (" + std::to_string(threads) + (threads == 1 ? " thread)" : " threads)");
}

std::vector<FrameRecord> StaleRecords(std::vector<FrameRecord> records) {
  for (FrameRecord& r : records) {
    if (r.q_stale.size() == r.q_est.size()) r.q_est = r.q_stale;
  }
  return records;
}

nlohmann::ordered_json StaleSummary(const std::vector<FrameRecord>& records,
                                    const RunSummary& stale, bool predicted) {
  double age = 0;
  int n = 0;
  for (const FrameRecord& r : records) {
    if (!r.q_true) continue;
    age += r.age_s;
    ++n;
  }
  nlohmann::ordered_json j;
  j["predicted"] = predicted;
  j["age_ms_mean"] = Round(n ? age / n * 1e3 : 0.0, 3);
  std::vector<double> rms;
  for (double v : stale.joint_rms_deg) rms.push_back(Round(v, 6));
  j["joint_rms_deg"] = rms;
  j["joint_rms_deg_mean"] = Round(stale.joint_rms_deg_mean, 6);
  j["tcp_rms_mm"] = Round(stale.tcp_rms_mm, 4);
  return j;
}

void WriteFramesCsv(const std::string& path, const std::vector<FrameRecord>& records,
                    const RunSummary& scores, bool with_times, const RunSummary* stale) {
  std::ofstream f(path);
  const int dof = records.empty() ? 0 : static_cast<int>(records.front().q_est.size());
  f << "t";
  for (const char* c : {"q_true_", "q_est_", "err_"}) {
    for (int j = 0; j < dof; ++j) f << "," << c << j + 1;
  }
  f << ",tcp_err_mm,tracker_ms,iterations,converged,dropped,lost,no_observation,unconfirmed";
  if (stale) {
    f << ",age_ms";
    for (int j = 0; j < dof; ++j) f << ",err_stale_" << j + 1;
  }
  for (int j = 0; j < dof; ++j) f << ",std_" << j + 1;
  f << ",residual_mm,inliers\n";
  for (size_t i = 0; i < records.size(); ++i) {
    const FrameRecord& r = records[i];
    if (!r.q_true) continue;
    f << FixedOrNan(r.t, 6);
    for (int j = 0; j < dof; ++j) f << "," << FixedOrNan((*r.q_true)[j] * kDeg);
    for (int j = 0; j < dof; ++j) f << "," << FixedOrNan(r.q_est[j] * kDeg);
    for (int j = 0; j < dof; ++j)
      f << "," << FixedOrNan(scores.joint_err[i][j] * kDeg);  // the shorter way round
    f << "," << FixedOrNan(scores.tcp_err_mm[i], 4) << ",";
    if (r.tracker_ms && with_times) f << FixedOrNan(*r.tracker_ms, 3);
    f << "," << r.iterations << "," << r.converged << "," << r.dropped << "," << r.lost << ","
      << r.no_observation << "," << r.unconfirmed;
    if (stale) {
      f << "," << FixedOrNan(r.age_s * 1e3, 3);
      for (int j = 0; j < dof; ++j) f << "," << FixedOrNan(stale->joint_err[i][j] * kDeg);
    }
    for (int j = 0; j < dof; ++j) f << "," << StdCell(r.q_std[j], kDeg);
    f << "," << FixedOrNan(r.residual_m * 1e3, 4) << "," << r.inliers << "\n";
  }
  if (!f) throw std::runtime_error("cannot write " + path);
}

void WriteJointsRadCsv(const std::string& path, const std::vector<FrameRecord>& records,
                       const RobotModel& robot, bool with_truth) {
  const int dof = robot.dof();
  std::ofstream f(path);
  f << "t,index";
  std::vector<const char*> prefixes{"q_est_", "q_std_"};
  if (with_truth) prefixes.insert(prefixes.begin(), "q_true_");
  for (const char* c : prefixes) {
    for (int j = 0; j < dof; ++j) {
      const std::string& name = robot.JointName(j);
      if (name.empty() || name.find_first_of(",\"\r\n") != std::string::npos) {
        throw std::runtime_error(path + ": joint " + std::to_string(j + 1) + " name '" + name +
                                 "' cannot be a CSV column");
      }
      f << "," << c << name;
    }
  }
  f << "\n";
  for (const FrameRecord& r : records) {
    f << FixedOrNan(r.t, 6) << "," << r.index;
    if (with_truth) {
      for (int j = 0; j < dof; ++j)
        f << "," << (r.q_true ? FixedOrNan((*r.q_true)[j], 9) : std::string("nan"));
    }
    for (int j = 0; j < dof; ++j) f << "," << FixedOrNan(r.q_est[j], 9);
    for (int j = 0; j < dof; ++j)
      f << "," << (std::isinf(r.q_std[j]) ? std::string("inf") : FixedOrNan(r.q_std[j], 9));
    f << "\n";
  }
  if (!f) throw std::runtime_error("cannot write " + path);
}

void WriteTcpTum(const std::string& path, const std::vector<FrameRecord>& records,
                 const RobotModel& robot, const std::string& tcp_link, TcpPoses which) {
  const int link = robot.LinkIndex(tcp_link);
  std::ofstream f(path);
  for (const FrameRecord& r : records) {
    if (which == TcpPoses::kTruth && !r.q_true) continue;
    const Eigen::Isometry3d T =
        ForwardKinematics(robot, which == TcpPoses::kTruth ? *r.q_true : r.q_est)[link];
    Eigen::Quaterniond q(T.rotation());
    q.normalize();
    if (q.w() < 0) q.coeffs() = -q.coeffs();  // q and -q are one rotation: the one with qw >= 0
    const Eigen::Vector3d& p = T.translation();
    f << FixedOrNan(r.t, 6);
    for (double v : {p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w()}) f << " " << FixedOrNan(v, 9);
    f << "\n";
  }
  if (!f) throw std::runtime_error("cannot write " + path);
}

void AppendScores(nlohmann::ordered_json& j, const RunSummary& s,
                  const std::vector<int>& scored_joints, bool with_truth, bool with_times) {
  j["frames"] = s.frames;
  j["frames_tracked"] = s.frames_tracked;
  j["frames_dropped"] = s.frames_dropped;
  j["frames_no_observation"] = s.frames_no_observation;
  j["frames_lost"] = s.frames_lost;
  j["frames_unconfirmed"] = s.frames_unconfirmed;
  if (with_truth) {
    std::vector<double> rms, mx;
    for (size_t k = 0; k < s.joint_rms_deg.size(); ++k)
      rms.push_back(Round(s.joint_rms_deg[k], 6)), mx.push_back(Round(s.joint_max_deg[k], 6));
    std::vector<int> scored;
    for (int k : scored_joints) scored.push_back(k + 1);
    j["joint_rms_deg"] = rms;
    j["joint_max_deg"] = mx;
    j["scored_joints"] = scored;
    j["joint_rms_deg_mean"] = Round(s.joint_rms_deg_mean, 6);
    j["tcp_rms_mm"] = Round(s.tcp_rms_mm, 4);
    j["tcp_max_mm"] = Round(s.tcp_max_mm, 4);
    j["frames_wrong_unflagged"] = s.frames_wrong_unflagged;
    nlohmann::ordered_json z = nlohmann::ordered_json::array();
    for (double v : s.joint_std_z_rms) {
      if (std::isfinite(v))
        z.push_back(Round(v, 3));
      else
        z.push_back(nullptr);  // no std to judge (the paper tracker, a joint never tracked)
    }
    j["joint_std_z_rms"] = z;
  }
  if (with_times && s.frames_tracked > 0) {
    j["tracker_ms_median"] = Round(s.tracker_ms_median, 3);
    j["tracker_ms_p95"] = Round(s.tracker_ms_p95, 3);
  } else {
    j["tracker_ms_median"] = nullptr;  // lockstep: measured times only in timing.csv (determinism)
    j["tracker_ms_p95"] = nullptr;
  }
  j["lost_events"] = s.lost_events;
}

void WriteJson(const std::string& path, const nlohmann::ordered_json& j) {
  std::ofstream f(path);
  f << j.dump(2) << "\n";
  if (!f) throw std::runtime_error("cannot write " + path);
}

EstimatesCsv::EstimatesCsv(const std::string& path, int dof) : path_(path), f_(path), dof_(dof) {
  if (!f_) throw std::runtime_error("cannot write " + path);
  f_ << "t,index";
  for (const char* c : {"q_est_", "q_std_"}) {
    for (int j = 0; j < dof; ++j) f_ << "," << c << j + 1;
  }
  f_ << ",iterations,residual_mm,inliers,points,converged,dropped,lost,no_observation,unconfirmed,"
        "tracker_ms\n";
  f_.flush();
}

void EstimatesCsv::Write(const FrameRecord& r) {
  f_ << FixedOrNan(r.t, 6) << "," << r.index;
  for (int j = 0; j < dof_; ++j) f_ << "," << FixedOrNan(r.q_est[j] * kDeg);
  // A joint the data cannot fix reports a huge or infinite std: written as given ("inf").
  for (int j = 0; j < dof_; ++j) f_ << "," << StdCell(r.q_std[j], kDeg);
  f_ << "," << r.iterations << "," << FixedOrNan(r.residual_m * 1e3, 4) << "," << r.inliers << ","
     << r.points << "," << r.converged << "," << r.dropped << "," << r.lost << ","
     << r.no_observation << "," << r.unconfirmed << ",";
  if (r.tracker_ms) f_ << FixedOrNan(*r.tracker_ms, 3);
  f_ << "\n";
  f_.flush();
  if (!f_) throw std::runtime_error("cannot write " + path_);
}

void WriteErrorPlots(const std::string& dir, const std::vector<FrameRecord>& records,
                     const RunSummary& scores, const std::vector<int>& scored_joints,
                     const PlotLabels& l) {
  const int dof = records.empty() ? 0 : static_cast<int>(records.front().q_est.size());
  std::vector<PlotSeries> joints(dof);
  PlotSeries tcp{"TCP", {}, {}, {}};
  for (int j = 0; j < dof; ++j) joints[j].name = "joint " + std::to_string(j + 1);
  for (size_t i = 0; i < records.size(); ++i) {
    const FrameRecord& r = records[i];
    if (!r.q_true) continue;
    for (int j = 0; j < dof; ++j) {
      joints[j].x.push_back(r.t);
      joints[j].y.push_back(scores.joint_err[i][j] * kDeg);
    }
    tcp.x.push_back(r.t);
    tcp.y.push_back(scores.tcp_err_mm[i]);
  }
  std::vector<PlotSeries> scored;
  for (int j : scored_joints) scored.push_back(joints[j]);
  PlotOptions o;
  o.title = l.run + ": joint error (estimate - truth), " + l.tracker + ", " + l.mode;
  o.x_label = "sim time [s]";
  o.y_label = "error [deg]";
  WriteLinePlot(dir + "/joint_error.png", scored, o);
  o.title = l.run + ": TCP position error, " + l.tracker;
  o.y_label = "error [mm]";
  WriteLinePlot(dir + "/tcp_error.png", {tcp}, o);
}

bool WriteTimingPlot(const std::string& dir, const std::vector<FrameRecord>& records,
                     const PlotLabels& l) {
  PlotSeries ms{l.tracker, {}, {}, {}};
  for (const FrameRecord& r : records) {
    if (r.tracker_ms) ms.x.push_back(r.t), ms.y.push_back(*r.tracker_ms);
  }
  if (ms.x.empty()) return false;
  PlotOptions o;
  o.title = l.run + ": tracker compute time per update (this machine)";
  o.x_label = "sim time [s]";
  o.y_label = "time [ms]";
  WriteLinePlot(dir + "/tracker_ms.png", {ms}, o);
  return true;
}

void WriteEstimatePlots(const std::string& dir, const std::vector<FrameRecord>& records,
                        const PlotLabels& l) {
  const int dof = records.empty() ? 0 : static_cast<int>(records.front().q_est.size());
  std::vector<PlotSeries> q(dof), sd(dof);
  for (int j = 0; j < dof; ++j) q[j].name = sd[j].name = "joint " + std::to_string(j + 1);
  constexpr double kCapDeg = 1e3;  // std above this: the joint is unobservable; drawn at the cap
  for (const FrameRecord& r : records) {
    for (int j = 0; j < dof; ++j) {
      q[j].x.push_back(r.t);
      q[j].y.push_back(r.q_est[j] * kDeg);
      if (r.dropped) continue;
      sd[j].x.push_back(r.t);
      sd[j].y.push_back(std::min(r.q_std[j] * kDeg, kCapDeg));
    }
  }
  PlotOptions o;
  o.title = l.run + ": joint estimates, " + l.tracker;
  o.x_label = "time [s]";
  o.y_label = "joint angle [deg]";
  WriteLinePlot(dir + "/joint_estimates.png", q, o);
  o.title = l.run + ": the tracker's per-joint std (1000 = unobservable)";
  o.y_label = "std [deg]";
  o.y_log = true;
  WriteLinePlot(dir + "/joint_std.png", sd, o);
}

}  // namespace armsight::harness
