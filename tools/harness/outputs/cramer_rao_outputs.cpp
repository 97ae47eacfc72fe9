#include "harness/outputs/cramer_rao_outputs.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace armsight::harness {

namespace {

constexpr double kDeg = 180 / M_PI;

nlohmann::ordered_json Rounded(double v, double scale) {
  return std::isfinite(v) ? nlohmann::ordered_json(std::round(v * scale) / scale)
                          : nlohmann::ordered_json(nullptr);
}

/// The record of frame set `frame` (records are in frame order, one per frame set), or null.
const FrameRecord* RecordOf(const std::vector<FrameRecord>& records, long frame, size_t& at) {
  const auto it = std::lower_bound(records.begin(), records.end(), frame,
                                   [](const FrameRecord& r, long f) { return r.index < f; });
  if (it == records.end() || it->index != frame) return nullptr;
  at = static_cast<size_t>(it - records.begin());
  return &*it;
}

}  // namespace

nlohmann::ordered_json BoundSummary(const std::vector<BoundSample>& bounds, const RunSummary& sum,
                                    const std::vector<int>& scored_joints,
                                    const sim::DepthErrorStats* errors) {
  nlohmann::ordered_json b;
  b["frame_sets_sampled"] = bounds.size();
  std::vector<nlohmann::ordered_json> per_joint, ratio, rms, rms_ratio, returned_rms;
  const size_t dof = sum.joint_rms_deg.size();
  for (size_t k = 0; k < dof; ++k) {
    std::vector<double> v;
    for (const BoundSample& sample : bounds) {
      if (static_cast<size_t>(sample.sigma.size()) == dof)
        v.push_back(sample.sigma[static_cast<Eigen::Index>(k)] * kDeg);
    }
    double sum2 = 0;  // Σ σ² (+inf once a sampled set leaves the joint unobservable)
    for (double x : v) sum2 += x * x;
    const double rms_bound = v.empty() ? std::numeric_limits<double>::infinity()
                                       : std::sqrt(sum2 / static_cast<double>(v.size()));
    std::sort(v.begin(), v.end());
    const double median =
        v.empty() ? std::numeric_limits<double>::infinity() : v[(v.size() - 1) / 2];
    const bool scored = std::find(scored_joints.begin(), scored_joints.end(),
                                  static_cast<int>(k)) != scored_joints.end();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    per_joint.push_back(Rounded(median, 1e6));
    auto over = [&](double bound) {
      return scored && std::isfinite(bound) && bound > 0 ? sum.joint_rms_deg[k] / bound : nan;
    };
    ratio.push_back(Rounded(over(median), 1e3));
    rms.push_back(Rounded(rms_bound, 1e6));
    rms_ratio.push_back(Rounded(over(rms_bound), 1e3));
    // The same RMS over the pixels that returned a depth, where every sampled set has that bound.
    double returned2 = 0;
    size_t n_returned = 0;
    for (const BoundSample& sample : bounds) {
      if (static_cast<size_t>(sample.sigma_returned.size()) != dof) continue;
      const double x = sample.sigma_returned[static_cast<Eigen::Index>(k)] * kDeg;
      returned2 += x * x;
      ++n_returned;
    }
    returned_rms.push_back(Rounded(n_returned > 0 && n_returned == bounds.size()
                                       ? std::sqrt(returned2 / static_cast<double>(n_returned))
                                       : std::numeric_limits<double>::infinity(),
                                   1e6));
  }
  b["per_frame_set_deg"] = per_joint;
  b["rms_over_bound"] = ratio;
  b["rms_deg"] = rms;
  b["rms_over_rms_bound"] = rms_ratio;
  b["returned_rms_deg"] = returned_rms;
  // (3) of error_correlation.hpp: the bound from the errors as produced.
  const double kappa = errors ? errors->VarianceRatio() : std::numeric_limits<double>::quiet_NaN();
  const double area = errors ? errors->CorrelationArea() : std::numeric_limits<double>::quiet_NaN();
  nlohmann::ordered_json m;
  m["pixels"] = errors ? errors->pixels() : 0;
  m["error_sigma_mm"] = Rounded(errors ? errors->ErrorSigma() * 1e3 : NAN, 1e4);
  m["variance_ratio"] = Rounded(kappa, 1e4);
  m["correlation_area_px"] = Rounded(area, 1e3);
  m["correlation_1px"] = Rounded(errors ? errors->Correlation(1, 0) : NAN, 1e4);
  m["correlation_3px"] = Rounded(errors ? errors->Correlation(3, 0) : NAN, 1e4);
  b["measured_noise"] = m;
  std::vector<nlohmann::ordered_json> measured, measured_ratio;
  const double factor = std::sqrt(kappa * area);
  for (size_t k = 0; k < dof; ++k) {
    const nlohmann::ordered_json& r = b["rms_deg"][k];
    const double bound = r.is_null() ? NAN : r.get<double>() * factor;
    const bool scored = std::find(scored_joints.begin(), scored_joints.end(),
                                  static_cast<int>(k)) != scored_joints.end();
    measured.push_back(Rounded(bound, 1e6));
    measured_ratio.push_back(Rounded(
        scored && std::isfinite(bound) && bound > 0 ? sum.joint_rms_deg[k] / bound : NAN, 1e3));
  }
  b["measured_rms_deg"] = measured;
  b["rms_over_measured_bound"] = measured_ratio;
  return b;
}

void WriteBoundCsv(const std::string& path, const std::vector<BoundSample>& bounds,
                   const std::vector<FrameRecord>& records, const RunSummary& scores) {
  const size_t dof = records.empty()
                         ? (bounds.empty() ? 0 : static_cast<size_t>(bounds.front().sigma.size()))
                         : static_cast<size_t>(records.front().q_est.size());
  std::ofstream f(path);
  f << "t,frame,pixels";
  for (size_t j = 0; j < dof; ++j) f << ",bound_" << j + 1;
  for (size_t j = 0; j < dof; ++j) f << ",err_" << j + 1;
  f << ",returned_pixels";
  for (size_t j = 0; j < dof; ++j) f << ",returned_bound_" << j + 1;
  f << "\n";
  // A bound's cells, degrees ("inf": unobservable).
  const auto bound_cells = [&](const Eigen::VectorXd& sigma) {
    for (size_t j = 0; j < dof; ++j) {
      const double x = sigma[static_cast<Eigen::Index>(j)] * kDeg;
      f << "," << (std::isfinite(x) ? FixedOrNan(x, 6) : std::string("inf"));
    }
  };
  for (const BoundSample& b : bounds) {
    size_t at = 0;
    const FrameRecord* r = RecordOf(records, b.frame, at);
    if (!r || static_cast<size_t>(b.sigma.size()) != dof) continue;
    f << FixedOrNan(r->t, 6) << "," << b.frame << "," << b.pixels;
    bound_cells(b.sigma);
    const bool truth =
        at < scores.joint_err.size() && static_cast<size_t>(scores.joint_err[at].size()) == dof;
    for (size_t j = 0; j < dof; ++j)
      f << ","
        << (truth ? FixedOrNan(scores.joint_err[at][static_cast<Eigen::Index>(j)] * kDeg, 6) : "");
    if (static_cast<size_t>(b.sigma_returned.size()) == dof) {
      f << "," << b.pixels_returned;
      bound_cells(b.sigma_returned);
    } else {
      f << std::string(dof + 1, ',');  // not computed: empty cells
    }
    f << "\n";
  }
  if (!f) throw std::runtime_error("cannot write " + path);
}

bool WriteBoundPlot(const std::string& dir, const std::vector<BoundSample>& bounds,
                    const std::vector<FrameRecord>& records, const std::vector<int>& scored_joints,
                    const PlotLabels& l) {
  std::vector<PlotSeries> series;
  for (int j : scored_joints) {
    PlotSeries s{"joint " + std::to_string(j + 1), {}, {}, {}};
    for (const BoundSample& b : bounds) {
      size_t at = 0;
      const FrameRecord* r = RecordOf(records, b.frame, at);
      if (!r || j >= b.sigma.size()) continue;
      const double x = b.sigma[j] * kDeg;
      s.x.push_back(r->t);
      s.y.push_back(std::isfinite(x) ? x : std::numeric_limits<double>::quiet_NaN());
    }
    series.push_back(std::move(s));
  }
  if (series.empty() || series.front().x.size() < 2) return false;
  PlotOptions o;
  o.title = l.run + ": Cramer-Rao bound of one frame set, per joint (the data's limit)";
  o.x_label = "sim time [s]";
  o.y_label = "bound [deg]";
  o.y_log = true;
  WriteLinePlot(dir + "/cramer_rao.png", series, o);
  return true;
}

}  // namespace armsight::harness
