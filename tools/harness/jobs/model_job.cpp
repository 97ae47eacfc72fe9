#include "harness/jobs/model_job.hpp"

#include "harness/outputs/output_dir.hpp"
#include "harness/outputs/cloud_preview.hpp"
#include "harness/outputs/fk_json.hpp"
#include "robots/kinematics.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace armsight::harness {
namespace fs = std::filesystem;

std::string WriteModelReport(const RobotModel& model, const ModelReportOptions& options,
                             const std::string& out_dir) {
  const fs::path out(out_dir);
  fs::create_directories(out / "link_clouds");
  const LinkPoses poses = ForwardKinematics(model, options.q);
  {
    std::ofstream f(out / "fk.json");
    f << FkJson(model, poses).dump(2) << "\n";
    if (!f) throw std::runtime_error("cannot write " + (out / "fk.json").string());
  }
  std::ostringstream md;
  md << std::fixed;
  md << "# Robot model: " << model.name << "\n\n"
     << "Source: `" << model.source << "`  \n"
     << "Joints: " << model.dof() << " moving, " << model.joints.size() << " in all; total mass "
     << std::setprecision(2) << model.TotalMass() << " kg  \n"
     << "Link clouds: resolution " << std::setprecision(1) << options.cloud.resolution * 1e3
     << " mm, "
     << (options.cloud.view_subdivisions == 0   ? 12
         : options.cloud.view_subdivisions == 1 ? 42
                                                : 162)
     << "+ views\n\n"
     << "![preview](preview.png)\n\n"
     << "| link | triangles | closed, outward | mesh volume (l) | mass (kg) | cloud points |\n"
     << "|---|---:|:---:|---:|---:|---:|\n";
  std::vector<ColouredCloud> parts;
  SurfaceCloud all;
  for (size_t i = 0; i < model.links.size(); ++i) {
    const Link& link = model.links[i];
    const SurfaceCloud cloud = SampleLinkCloud(link.visual, options.cloud);
    if (!link.visual.empty()) {
      WritePcd(cloud,
               SafeJoin(out / "link_clouds", link.name + ".pcd", "link '" + link.name + "' cloud")
                   .string());
      ColouredCloud posed{link.name, {}, PartColour(parts.size())};
      for (size_t k = 0; k < cloud.size(); ++k) {
        posed.cloud.points.push_back(poses[i] * cloud.points[k]);
        posed.cloud.normals.push_back(poses[i].linear() * cloud.normals[k]);
      }
      all.points.insert(all.points.end(), posed.cloud.points.begin(), posed.cloud.points.end());
      all.normals.insert(all.normals.end(), posed.cloud.normals.begin(), posed.cloud.normals.end());
      parts.push_back(std::move(posed));
    }
    md << "| " << link.name << " | " << link.visual.triangles.size() << " | "
       << (link.visual.empty()
               ? "-"
               : (IsClosedAndConsistent(link.visual) && SignedVolume(link.visual) > 0 ? "yes"
                                                                                      : "**no**"))
       << " | " << std::setprecision(3) << SignedVolume(link.visual) * 1e3 << " | "
       << link.inertial.mass << " | " << cloud.size() << " |\n";
  }
  WritePcd(all, (out / "robot_cloud.pcd").string());
  std::ostringstream title;
  title << model.name << "  q = [";
  for (int i = 0; i < model.dof(); ++i) {
    title << (i ? ", " : "") << std::setprecision(0) << std::fixed << options.q[i] * 180.0 / M_PI;
  }
  title << "] deg";
  WriteCloudPreview(parts, title.str(), (out / "preview.png").string());

  const int tool = model.FindLink("tool0");
  if (tool >= 0) {
    const Eigen::Vector3d p = poses[tool].translation() * 1e3;
    md << "\ntool0 at (" << std::setprecision(1) << p.x() << ", " << p.y() << ", " << p.z()
       << ") mm in the base frame.\n";
  }
  md << "\nFiles: `fk.json` (all frames), `link_clouds/*.pcd` (link frames), `robot_cloud.pcd` "
        "(base frame, posed).\n";
  const fs::path report = out / "report.md";
  std::ofstream f(report);
  f << md.str();
  if (!f) throw std::runtime_error("cannot write " + report.string());
  return report.string();
}

}  // namespace armsight::harness
