#include "bags/bag_types.hpp"

namespace armsight::bags {

const char* EncodingName(DepthEncoding e) {
  return e == DepthEncoding::kMono16Mm ? "16UC1" : "32FC1";
}

std::string DepthTopic(const std::string& camera) { return "/" + camera + "/depth/image_raw"; }
std::string CameraInfoTopic(const std::string& camera) {
  return "/" + camera + "/depth/camera_info";
}
std::string OpticalFrame(const std::string& camera) { return camera + "_depth_optical_frame"; }

std::string SiblingCameraInfoTopic(const std::string& image_topic) {
  const size_t slash = image_topic.rfind('/');
  return (slash == std::string::npos ? std::string() : image_topic.substr(0, slash + 1)) +
         "camera_info";
}

}  // namespace armsight::bags
