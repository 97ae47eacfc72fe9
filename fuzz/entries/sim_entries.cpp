// Fuzz entry for the simulator's camera rig files.
#include "fuzz_entries.hpp"
#include "scratch_dir.hpp"

#include "sim/cameras/camera_rig.hpp"

namespace armsight::fuzz {

void Rig(const std::uint8_t* data, std::size_t size) {
  const std::string path = WriteScratch("scenarios/rigs_fuzz.yaml",
                                        std::string(reinterpret_cast<const char*>(data), size));
  sim::LoadRig(path);
}

}  // namespace armsight::fuzz
