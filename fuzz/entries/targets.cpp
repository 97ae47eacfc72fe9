#include "fuzz_entries.hpp"

namespace armsight::fuzz {

const std::vector<Target>& Targets() {
  static const std::vector<Target> targets = {
      {"scenario", Scenario}, {"sweep", Sweep},        {"rig", Rig},          {"urdf", Urdf},
      {"mesh_stl", MeshStl},  {"mesh_obj", MeshObj},   {"mesh_dae", MeshDae}, {"dh", DhTable},
      {"pcd", Pcd},           {"depth_dir", DepthDir}, {"bag", Bag},
  };
  return targets;
}

}  // namespace armsight::fuzz
