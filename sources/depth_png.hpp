#pragma once
/// @file 16-bit depth PNGs as every folder source reads them (`dir:` render folders, TUM RGB-D).

#include <string>
#include <vector>

namespace armsight::sources {

/// Reads a 16-bit depth PNG of `metres_per_unit` (1e-3: millimetres; TUM RGB-D: 1/5000) into
/// metres (0 = invalid; DepthSampleToMetres). Throws std::runtime_error naming the file for an
/// unreadable image, another bit depth or channel count ("expected a 16-bit single-channel depth
/// PNG (UNIT), got ..."), or (when width/height > 0) another size.
std::vector<float> ReadDepthPng(const std::string& path, double metres_per_unit,
                                const std::string& unit, int width = 0, int height = 0);

/// ReadDepthPng of a render's millimetres.
std::vector<float> ReadDepthPngMm(const std::string& path, int width = 0, int height = 0);

}  // namespace armsight::sources
