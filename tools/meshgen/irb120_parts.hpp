#pragma once
/// @file Parametric shapes of the ABB IRB 120 links and of a two-finger gripper, at the real
/// robot's size. Each part is given in its URDF link frame: origin on the joint axis, axes
/// parallel to base_link at the home pose (ROS-Industrial convention).

#include "meshgen/solid.hpp"

#include <string>
#include <vector>

namespace armsight::meshgen {

struct NamedPart {
  std::string link;
  Part part;
};

/// base_link, link_1, ..., link_6.
std::vector<NamedPart> Irb120Parts();

/// The same robot "as built": what a real IRB 120 has and the plain model lacks, for belief
/// tests (docs/reality_gap.md). Same kinematics; the castings a little different (a wider
/// axis-1 housing, a thicker forearm tube, a longer elbow housing), filleted edges on the upper
/// arm and the shoulder housing, bolt heads on the foot and the joint-2 motor cover, and cable
/// hoses along the upper arm and over the elbow.
std::vector<NamedPart> Irb120AsBuiltParts();

/// The gripper body (palm, two fingers, a camera bracket that breaks its symmetry about the
/// flange axis), in the tool0 frame (z out of the flange).
Part GripperPart();

}  // namespace armsight::meshgen
