#include "sources/openni2_session.hpp"

#include <OpenNI.h>
#include <dlfcn.h>

#include <filesystem>
#include <mutex>
#include <stdexcept>

namespace armsight::sources {
namespace {

std::mutex g_mutex;
int g_sessions = 0;

}  // namespace

OpenNI2Session::OpenNI2Session() {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (g_sessions == 0) {
    if (openni::OpenNI::initialize() != openni::STATUS_OK) {
      throw std::runtime_error(std::string("OpenNI2 does not initialise: ") +
                               openni::OpenNI::getExtendedError());
    }
  }
  ++g_sessions;
}

OpenNI2Session::~OpenNI2Session() {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (--g_sessions == 0) openni::OpenNI::shutdown();
}

std::string OpenNI2DriversDir() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&oniInitialize), &info) == 0 || info.dli_fname == nullptr)
    return "OpenNI2/Drivers";
  return (std::filesystem::path(info.dli_fname).parent_path() / "OpenNI2" / "Drivers").string();
}

}  // namespace armsight::sources
