#pragma once
/// @file The intrinsics as a rig file spells them (`intrinsics: {width, height, fx, fy, cx, cy}`;
/// `distortion` is read as a list): key, member and range of each (config/field.hpp), for
/// reading and for CameraIntrinsics::ValidateOrThrow alike.

#include "config/field.hpp"
#include "robots/camera.hpp"

#include <vector>

namespace armsight {

const std::vector<config::Field<CameraIntrinsics>>& IntrinsicsFields();

}  // namespace armsight
