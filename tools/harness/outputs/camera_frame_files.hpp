#pragma once
/// @file Files a person or a ROS tool can open: depth and label PNGs, colourised previews,
/// camera_info YAML and labelled point clouds.

#include "robots/camera.hpp"

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace armsight::harness {

/// 16-bit PNG, depth in millimetres (rounded), 0 = invalid (and for depth beyond 65.535 m).
void WriteDepthPng(const std::string& path, const std::vector<float>& depth_m, int width,
                   int height);
/// 16-bit PNG of labels.
void WriteLabelPng(const std::string& path, const std::vector<std::uint16_t>& labels, int width,
                   int height);
/// (Read back with sources::ReadDepthPngMm, sources/depth_png.hpp.)

/// 16-bit PNG of a physical-path image (infrared or ToF amplitude), in the imager's digital
/// numbers as it read them out (CapturedFrame::ir).
void WriteIrPng(const std::string& path, const std::vector<std::uint16_t>& ir, int width,
                int height);
/// 8-bit preview of the same for a person: black to the image's 99th percentile, with a title.
void WriteIrPreview(const std::string& path, const std::vector<std::uint16_t>& ir, int width,
                    int height, const std::string& title);

/// Colourised depth (turbo colour map over [near_m, far_m], invalid black) beside the labels
/// (one colour per label), with a title and a depth scale bar. RGB PNG.
void WriteDepthPreview(const std::string& path, const std::vector<float>& depth_m,
                       const std::vector<std::uint16_t>& labels, int width, int height,
                       const std::string& title, double near_m, double far_m);

/// camera_info in the ROS camera_calibration YAML format (plumb_bob distortion).
void WriteCameraInfo(const std::string& path, const std::string& camera_name,
                     const CameraIntrinsics& K);

struct LabelledPoint {
  Eigen::Vector3f p;        ///< m, world frame
  std::uint16_t label = 0;  ///< what the point is on (ground truth)
  std::uint8_t camera = 0;  ///< which camera saw it
};
/// Binary PCD with fields x y z (float) label camera (uint); PCL reads it as a custom point type.
void WriteLabelledPcd(const std::string& path, const std::vector<LabelledPoint>& points);

}  // namespace armsight::harness
