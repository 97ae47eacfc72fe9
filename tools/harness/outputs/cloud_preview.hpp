#pragma once
/// @file Pictures of point clouds for people: orthographic, shaded, coloured per part.

#include "robots/surface_cloud.hpp"

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

namespace armsight::harness {

struct ColouredCloud {
  std::string label;
  SurfaceCloud cloud;  ///< in the picture's world frame
  std::array<unsigned char, 3> rgb;
};

/// A distinct, readable colour for part `i`.
std::array<unsigned char, 3> PartColour(size_t i);

/// Writes a PNG with four orthographic views (front: looking along +y, side: along -x, top, and
/// an oblique view), points splatted with a z-buffer and Lambert shading from their normals, a
/// legend and a `title`. Throws std::runtime_error when the file cannot be written.
void WriteCloudPreview(const std::vector<ColouredCloud>& parts, const std::string& title,
                       const std::string& png_path, int panel_px = 420);

}  // namespace armsight::harness
