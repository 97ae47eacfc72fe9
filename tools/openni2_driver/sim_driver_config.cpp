#include "openni2_driver/sim_driver_config.hpp"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace armsight::openni2_driver {
namespace {

std::string Env(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::string(v) : std::string();
}

// OpenNI2 changes the working directory while it loads drivers, so a relative path is resolved
// against $PWD (the shell's directory), else against the directory current at that moment.
std::string Absolute(const std::string& path) {
  if (path.empty() || std::filesystem::path(path).is_absolute()) return path;
  const char* pwd = std::getenv("PWD");
  const std::filesystem::path base =
      pwd && *pwd ? std::filesystem::path(pwd) : std::filesystem::current_path();
  return (base / path).lexically_normal().string();
}

}  // namespace

SimDriverConfig ConfigFromEnvironment() {
  SimDriverConfig c;
  c.scenario = Absolute(Env("ARMSIGHT_SIM_SCENARIO"));
  c.dir = Absolute(Env("ARMSIGHT_SIM_DIR"));
  const std::string set = Env("ARMSIGHT_SIM_SET");
  size_t begin = 0;
  while (begin <= set.size()) {
    const size_t end = set.find(';', begin);
    const std::string item =
        set.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
    if (!item.empty()) {
      if (item.find('=') == std::string::npos) {
        throw std::invalid_argument("ARMSIGHT_SIM_SET: expected key=value, got '" + item + "'");
      }
      c.overrides.push_back(item);
    }
    if (end == std::string::npos) break;
    begin = end + 1;
  }
  const std::string fail = Env("ARMSIGHT_SIM_FAIL_AFTER");
  if (!fail.empty()) {
    size_t used = 0;
    long n = -1;
    try {
      n = std::stol(fail, &used);
    } catch (const std::exception&) { used = 0; }
    if (used != fail.size() || n < 0) {
      throw std::invalid_argument(
          "ARMSIGHT_SIM_FAIL_AFTER: expected a non-negative integer, got '" + fail + "'");
    }
    c.fail_after = n;
  }
  const std::string format = Env("ARMSIGHT_SIM_PIXEL_FORMAT");
  if (format == "shift") {
    c.shift_format = true;
  } else if (format == "depth_100_um") {
    c.format_100um = true;
  } else if (!format.empty() && format != "depth_1_mm") {
    throw std::invalid_argument(
        "ARMSIGHT_SIM_PIXEL_FORMAT: expected depth_1_mm, depth_100_um or shift, got '" + format +
        "'");
  }
  return c;
}

}  // namespace armsight::openni2_driver
