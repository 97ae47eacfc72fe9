#pragma once
/// @file OpenNI2 initialised once per process while any session lives (reference-counted; the
/// last one to go shuts it down). Every tracker use of OpenNI2 holds one. Internal to tracker/.

#include <string>

namespace armsight::sources {

class OpenNI2Session {
 public:
  /// Initialises OpenNI2 if no other session does. Throws std::runtime_error with OpenNI2's
  /// extended error when it cannot initialise.
  OpenNI2Session();
  ~OpenNI2Session();
  OpenNI2Session(const OpenNI2Session&) = delete;
  OpenNI2Session& operator=(const OpenNI2Session&) = delete;
};

/// The folder OpenNI2 loads drivers from: <folder of libOpenNI2.so.0 as loaded>/OpenNI2/Drivers
/// (LD_LIBRARY_PATH=build/openni2 selects the build's, with the simulated device).
std::string OpenNI2DriversDir();

}  // namespace armsight::sources
