#pragma once
/// @file `--bag FILE.bag` and `--bag-depth` of `armsight render` and `armsight run`
/// (harness/outputs/bag_export.hpp).

#include "harness/outputs/bag_export.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace armsight::cli {

struct BagArgs {
  std::string path;
  std::string depth = "16UC1";
};

/// `what`: what the bag holds besides the depth, for --help.
inline void AddBagOptions(CLI::App* cmd, BagArgs& a, const std::string& what) {
  cmd->add_option("--bag", a.path,
                  "also write a ROS 1 bag: " + what +
                      ", with CameraInfo and /tf_static; written as FILE.partial-PID, renamed onto "
                      "FILE when complete "
                      "(an existing FILE needs --force)");
  cmd->add_option("--bag-depth", a.depth,
                  "the bag's depth encoding: 16UC1 (mm, as real drivers) or 32FC1 (m, the exact "
                  "float depth)")
      ->capture_default_str()
      ->check(CLI::IsMember({"16UC1", "32FC1"}));
}

/// The export options; throws before any work for an existing FILE without --force.
inline harness::BagExportOptions BagOptions(const BagArgs& a, bool force) {
  harness::CheckBagPath(a.path, force);
  harness::BagExportOptions o;
  o.path = a.path;
  o.encoding = a.depth == "32FC1" ? bags::DepthEncoding::kFloat32M : bags::DepthEncoding::kMono16Mm;
  return o;
}

}  // namespace armsight::cli
