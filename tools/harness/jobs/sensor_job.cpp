#include "harness/jobs/sensor_job.hpp"

#include "harness/outputs/plot.hpp"
#include "sim/sensors/sensor_figures.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace armsight::harness {

namespace {

namespace fs = std::filesystem;
constexpr double kDeg = M_PI / 180;

struct Row {
  std::string kind;  ///< distance, angle, albedo
  double x = 0;      ///< m, deg, 1
  sim::PlaneFigures parametric, physical, fitted;
  double published = std::numeric_limits<double>::quiet_NaN();
};

double Median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

/// The lag at which an exponential correlation exp(-lag / l) falls to rho(3 px): l = -3 / ln rho.
double CorrelationLength(double rho3) {
  return rho3 > 0 && rho3 < 1 ? -3.0 / std::log(rho3) : std::numeric_limits<double>::quiet_NaN();
}

std::string Num(double v, int digits) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

/// The parametric model fitted to the physical rows: structured light its disparity sigma (the
/// median subpixel s of the distance rows) and its oblique and dark-surface dropout thresholds
/// (least squares on the fill); ToF its noise scale (the median ratio).
sim::SensorModel Fit(const sim::SensorModel& parametric, const std::vector<Row>& rows,
                     double focal_px) {
  sim::SensorModel fit = parametric;
  if (fit.type == sim::SensorType::kStructuredLight) {
    sim::StructuredLightParams& p = fit.structured_light;
    std::vector<double> s;
    for (const Row& r : rows)
      if (r.kind == "distance" && r.physical.fill > 0.5)
        s.push_back(r.physical.rms_m * focal_px * p.baseline_m / (r.x * r.x));
    if (!s.empty()) {
      p.noise_model = sim::StructuredLightNoise::kDisparity;
      p.disparity_sigma_px = Median(s);
      p.noise_scale = 1;
    }
    // The dropout thresholds by least squares on the fill: the parametric drop probability is
    // linear in cos(theta) between its two angles, and linear in the albedo between its two.
    double best = 1e300;
    for (double t0 = 0; t0 <= 85; t0 += 2.5)
      for (double t1 = t0 + 2.5; t1 <= 90; t1 += 2.5) {
        double e = 0;
        for (const Row& r : rows) {
          if (r.kind != "angle") continue;
          const double c0 = std::cos(t0 * kDeg), c1 = std::cos(t1 * kDeg), c = std::cos(r.x * kDeg);
          const double drop = std::clamp((c0 - c) / (c0 - c1), 0.0, 1.0);
          e += std::pow(1 - drop - r.physical.fill, 2);
        }
        if (e < best) best = e, p.oblique_start_rad = t0 * kDeg, p.oblique_full_rad = t1 * kDeg;
      }
    best = 1e300;
    for (double a0 = 0; a0 <= 0.5; a0 += 0.01)
      for (double a1 = a0 + 0.01; a1 <= 0.8; a1 += 0.01) {
        double e = 0;
        for (const Row& r : rows) {
          if (r.kind != "albedo") continue;
          const double drop = std::clamp((a1 - r.x) / (a1 - a0), 0.0, 1.0);
          e += std::pow(1 - drop - r.physical.fill, 2);
        }
        if (e < best) best = e, p.albedo_full_drop = a0, p.albedo_no_drop = a1;
      }
  } else if (fit.type == sim::SensorType::kTof) {
    std::vector<double> ratio;
    for (const Row& r : rows)
      if (r.kind == "distance" && r.parametric.rms_m > 0 && r.physical.fill > 0.5)
        ratio.push_back(r.physical.rms_m / r.parametric.rms_m);
    if (!ratio.empty()) fit.tof.noise_scale = Median(ratio);
  }
  return fit;
}

void WriteFitYaml(const fs::path& path, const sim::SensorModel& fit) {
  std::ofstream f(path);
  f << std::setprecision(6);
  f << "# The parametric (fast) path fitted to the physical path by `armsight sensor "
    << fit.preset << "`: paste as a scenario's `sensor:` block.\nsensor:\n  preset: " << fit.preset
    << "\n";
  if (fit.type == sim::SensorType::kStructuredLight) {
    const sim::StructuredLightParams& p = fit.structured_light;
    f << "  noise_model: disparity\n  structured_light:\n    disparity_sigma_px: "
      << p.disparity_sigma_px << "\n    oblique_start_deg: " << p.oblique_start_rad / kDeg
      << "\n    oblique_full_deg: " << p.oblique_full_rad / kDeg
      << "\n    albedo_full_drop: " << p.albedo_full_drop
      << "\n    albedo_no_drop: " << p.albedo_no_drop << "\n";
  } else {
    f << "  noise_scale: " << fit.tof.noise_scale << "\n";
  }
  if (!f) throw std::runtime_error("cannot write " + path.string());
}

void WriteCsv(const fs::path& path, const std::vector<Row>& rows) {
  std::ofstream f(path);
  f << "kind,x,published_rms_mm,parametric_rms_mm,physical_rms_mm,fitted_rms_mm,"
       "parametric_fill,physical_fill,fitted_fill,physical_bias_mm,parametric_rho1,"
       "physical_rho1,physical_rho3\n"
    << std::setprecision(6);
  for (const Row& r : rows)
    f << r.kind << "," << r.x << "," << r.published * 1e3 << "," << r.parametric.rms_m * 1e3 << ","
      << r.physical.rms_m * 1e3 << "," << r.fitted.rms_m * 1e3 << "," << r.parametric.fill << ","
      << r.physical.fill << "," << r.fitted.fill << "," << r.physical.bias_m * 1e3 << ","
      << r.parametric.correlation_1px << "," << r.physical.correlation_1px << ","
      << r.physical.correlation_3px << "\n";
  if (!f) throw std::runtime_error("cannot write " + path.string());
}

void Plots(const fs::path& dir, const std::vector<Row>& rows, const std::string& preset) {
  fs::create_directories(dir);
  auto series = [&](const std::string& kind, const std::string& name, auto get) {
    PlotSeries s;
    s.name = name;
    for (const Row& r : rows)
      if (r.kind == kind) {
        s.x.push_back(r.x);
        s.y.push_back(get(r));
      }
    return s;
  };
  PlotOptions o;
  o.title = preset + ": plane depth RMS facing the camera";
  o.x_label = "distance [m]";
  o.y_label = "depth RMS [mm]";
  o.y_log = true;
  WriteLinePlot((dir / "rms_vs_distance.png").string(),
                {series("distance", "published", [](const Row& r) { return r.published * 1e3; }),
                 series("distance", "parametric (fast path)",
                        [](const Row& r) { return r.parametric.rms_m * 1e3; }),
                 series("distance", "physical", [](const Row& r) { return r.physical.rms_m * 1e3; }),
                 series("distance", "parametric fitted to physical",
                        [](const Row& r) { return r.fitted.rms_m * 1e3; })},
                o);
  for (const char* kind : {"angle", "albedo"}) {
    PlotOptions f;
    f.title = preset + std::string(": pixels returned, plane ") +
              (std::string(kind) == "angle" ? "at 1.5 m turned away" : "at 2 m of albedo");
    f.x_label = std::string(kind) == "angle" ? "incidence [deg]" : "albedo";
    f.y_label = "fill";
    WriteLinePlot((dir / (std::string("fill_vs_") + kind + ".png")).string(),
                  {series(kind, "parametric", [](const Row& r) { return r.parametric.fill; }),
                   series(kind, "physical", [](const Row& r) { return r.physical.fill; }),
                   series(kind, "parametric fitted", [](const Row& r) { return r.fitted.fill; })},
                  f);
  }
}

}  // namespace

// Long (over ~80 lines) on purpose: the measurement plan, the fit and the report read in order.
std::string WriteSensorFigures(const SensorFiguresOptions& options, const std::string& out_dir) {
  const sim::SensorModel parametric = sim::SensorPreset(options.preset);
  if (parametric.type == sim::SensorType::kIdeal)
    throw std::invalid_argument("sensor preset '" + options.preset +
                                "': ideal has no noise to measure; expected a real device's");
  sim::SensorModel physical = parametric;
  physical.physical.enabled = true;
  const CameraIntrinsics K = sim::PresetIntrinsics(options.preset);
  const bool tof = parametric.type == sim::SensorType::kTof;
  const double lo = tof ? parametric.tof.min_range_m : std::max(0.6, parametric.structured_light.min_range_m);
  const double hi = tof ? parametric.tof.max_range_m : parametric.structured_light.max_range_m;
  std::vector<Row> rows;
  for (double z : {0.6, 0.8, 1.0, 1.25, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0})
    if (z >= lo && z <= hi * 0.95) rows.push_back({"distance", z, {}, {}, {}, sim::PublishedDepthRms(options.preset, z)});
  for (double a : {0.0, 30.0, 45.0, 60.0, 70.0, 80.0, 85.0}) rows.push_back({"angle", a, {}, {}, {}});
  for (double rho : {0.02, 0.05, 0.1, 0.2, 0.4, 0.8}) rows.push_back({"albedo", rho, {}, {}, {}});
  auto target = [](const Row& r) {
    if (r.kind == "distance") return sim::PlaneTarget{r.x};
    if (r.kind == "angle") return sim::PlaneTarget{1.5, r.x * kDeg};
    return sim::PlaneTarget{2.0, 0, static_cast<float>(r.x)};
  };
  const int total = static_cast<int>(rows.size()) * 3;
  int done = 0;
  for (Row& r : rows) {
    r.parametric = sim::MeasurePlane(parametric, K, target(r), options.frames);
    r.physical = sim::MeasurePlane(physical, K, target(r), options.frames);
    done += 2;
    if (options.progress) options.progress(done, total);
  }
  const sim::SensorModel fitted = Fit(parametric, rows, K.fx);
  for (Row& r : rows) {
    r.fitted = sim::MeasurePlane(fitted, K, target(r), options.frames);
    if (options.progress) options.progress(++done, total);
  }

  const fs::path out(out_dir);
  fs::create_directories(out);
  WriteCsv(out / "sensor_figures.csv", rows);
  WriteFitYaml(out / "fit.yaml", fitted);
  Plots(out / "plots", rows, options.preset);

  std::ofstream f(out / "report.md");
  f << "# " << options.preset << ": parametric and physical path against the real device\n\n"
    << "Measured as the published figures were: a plane facing the camera, the depth's plane-fit "
       "RMS over the central half of the image, "
    << options.frames << " seed(s) per point (`armsight sensor " << options.preset
    << "`). Published: " << sim::PublishedDepthRmsSource(options.preset) << ".\n\n"
    << "| distance [m] | published [mm] | parametric [mm] | physical [mm] | physical / published "
       "| fitted parametric [mm] | fitted / physical | physical fill | physical rho(1 px) | "
       "rho(3 px) | correlation length [px] |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::vector<double> after;
  for (const Row& r : rows) {
    if (r.kind != "distance") continue;
    after.push_back(r.physical.rms_m > 0 ? r.fitted.rms_m / r.physical.rms_m : NAN);
    f << "| " << Num(r.x, 2) << " | " << Num(r.published * 1e3, 2) << " | "
      << Num(r.parametric.rms_m * 1e3, 2) << " | " << Num(r.physical.rms_m * 1e3, 2) << " | "
      << Num(r.physical.rms_m / r.published, 2) << " | " << Num(r.fitted.rms_m * 1e3, 2) << " | "
      << Num(after.back(), 2) << " | " << Num(r.physical.fill, 3) << " | "
      << Num(r.physical.correlation_1px, 2) << " | " << Num(r.physical.correlation_3px, 2)
      << " | " << Num(CorrelationLength(r.physical.correlation_3px), 1) << " |\n";
  }
  f << "\n![RMS against distance](plots/rms_vs_distance.png)\n\n"
    << "## Holes by angle and albedo\n\n| kind | value | parametric fill | physical fill | fitted "
       "fill |\n|---|---|---|---|---|\n";
  for (const Row& r : rows)
    if (r.kind != "distance")
      f << "| " << r.kind << " | " << Num(r.x, 2) << " | " << Num(r.parametric.fill, 3) << " | "
        << Num(r.physical.fill, 3) << " | " << Num(r.fitted.fill, 3) << " |\n";
  f << "\n![fill against angle](plots/fill_vs_angle.png)\n![fill against "
       "albedo](plots/fill_vs_albedo.png)\n\n## The fast path fitted to the physical one\n\n"
       "`fit.yaml` holds the fitted parameters. After the fit the parametric RMS is "
    << Num(Median(after), 2)
    << " times the physical one (median over the distances). What no parametric setting "
       "reproduces: the physical path's error is correlated over the matching window (rho above; "
       "the correlation length is -3 px / ln rho(3 px), the reach of an exponential fall; the "
       "parametric path draws every pixel independently, rho ~ 0), its depth edges fatten, "
       "and a fronto-parallel plane's pixel-locking bias is shared by the whole plane.\n";
  if (!f) throw std::runtime_error("cannot write " + (out / "report.md").string());
  return (out / "report.md").string();
}

}  // namespace armsight::harness
