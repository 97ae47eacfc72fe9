#include "harness/outputs/bag_export.hpp"

#include <nlohmann/json.hpp>
#include <unistd.h>

#include <filesystem>
#include <system_error>

namespace armsight::harness {
namespace fs = std::filesystem;

void CheckBagPath(const std::string& path, bool force) {
  if (path.empty()) return;
  const fs::path p(path);
  if (fs::is_directory(p))
    throw std::runtime_error("--bag '" + path +
                             "' is a folder; expected a file name (e.g. out/run.bag)");
  if (fs::exists(p) && !force)
    throw std::runtime_error("--bag '" + path + "' exists; pass --force to replace it");
  const fs::path parent = p.parent_path();
  if (!parent.empty() && !fs::is_directory(parent)) {
    throw std::runtime_error("--bag '" + path + "': no such folder '" + parent.string() + "'");
  }
}

std::string BagInfo(const std::string& command, const Scenario& s) {
  nlohmann::ordered_json info;
  info["armsight"] = command;
  info["scenario"] = s.name;
  info["seed"] = s.seed;
  std::vector<int> scored;
  for (int j : s.scored_joints) scored.push_back(j + 1);
  info["scored_joints"] = scored;
  return info.dump();
}

BagExport::BagExport(const BagExportOptions& o, const RobotModel& robot,
                     const std::vector<sim::CameraConfig>& cameras, double t0,
                     const std::string& info)
    : options_(o), partial_(o.path + ".partial-" + std::to_string(getpid())) {
  for (int i = 0; i < robot.dof(); ++i) joint_names_.push_back(robot.JointName(i));
  writer_ = std::make_unique<bags::BagWriter>(partial_);
  std::vector<bags::FrameTransform> tf;
  for (const sim::CameraConfig& c : cameras)
    tf.push_back({robot.links.front().name, bags::OpticalFrame(c.name), c.T_world_camera});
  writer_->WriteStaticTransforms(t0, tf);
  writer_->WriteString(bags::kInfoTopic, t0, info);
}

BagExport::~BagExport() {
  if (done_) return;
  try {
    writer_->Close();
    std::error_code ec;
    fs::rename(partial_, options_.path + ".failed", ec);
  } catch (...) {  // a destructor must not throw: the partial file stays
  }
}

void BagExport::Commit() {
  writer_->Close();
  std::error_code ec;
  fs::rename(partial_, options_.path, ec);
  if (ec) throw std::runtime_error("cannot write bag " + options_.path + ": " + ec.message());
  std::error_code ignore;
  fs::remove(options_.path + ".failed", ignore);  // as a successful run removes OUT.failed/
  done_ = true;
}

}  // namespace armsight::harness
