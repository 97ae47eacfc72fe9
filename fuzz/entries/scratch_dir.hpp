#pragma once
/// @file The fuzz entries' private scratch folder: a fresh temporary folder per process, laid
/// out like the source tree where the inputs refer to bundled files (scenarios/ with the
/// bundled scenarios, rigs and sweeps linked in, robots/ linked), removed at exit.

#include <string>

namespace armsight::fuzz {

/// The folder (created on first use).
const std::string& ScratchDir();
/// Writes `text` to ScratchDir()/relative (creating folders); returns the full path.
std::string WriteScratch(const std::string& relative, const std::string& text);
/// Removes ScratchDir()/relative (file or folder) if it exists.
void RemoveScratch(const std::string& relative);

}  // namespace armsight::fuzz
