// Fuzz entries for the harness's files: scenarios (with extends and --set) and sweeps.
#include "fuzz_entries.hpp"
#include "scratch_dir.hpp"

#include "harness/scenario/scenario.hpp"
#include "harness/sweep/sweep_file.hpp"

#include <sstream>

namespace armsight::fuzz {
namespace {

/// Writes `text` to `relative`, or removes the file when `text` is empty (so that a part left
/// out of the input is absent, not an empty file).
void WriteOrRemove(const std::string& relative, const std::string& text) {
  if (text.empty()) {
    RemoveScratch(relative);
  } else {
    WriteScratch(relative, text);
  }
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) lines.push_back(line);
  }
  return lines;
}

}  // namespace

void Scenario(const std::uint8_t* data, std::size_t size) {
  const auto parts = SplitInput(data, size, 3);
  const std::string path = WriteScratch("scenarios/fuzz.yaml", parts[0]);
  WriteOrRemove("scenarios/base.yaml", parts[1]);
  harness::LoadScenario(path, Lines(parts[2]));
}

void Sweep(const std::uint8_t* data, std::size_t size) {
  const auto parts = SplitInput(data, size, 2);
  const std::string path = WriteScratch("scenarios/sweeps/fuzz.yaml", parts[0]);
  WriteOrRemove("scenarios/base.yaml", parts[1]);
  const harness::SweepSpec spec = harness::LoadSweep(path);
  harness::ExpandGrid(spec);
}

}  // namespace armsight::fuzz
