#pragma once
/// @file The fuzz entry points: one per parser that takes user or recorded input. Each writes
/// the input where the parser expects a file (a private scratch folder) and calls the parser's
/// public API. An entry returns (the input was accepted) or throws std::exception (it was
/// rejected); anything else is a defect. The libFuzzer targets (fuzz/fuzzer_main.cpp, built with
/// -DARMSIGHT_FUZZ=ON) and the regression test (tests/fuzz_regressions_test.cpp) call the same
/// functions. Inputs with several files hold them separated by NUL bytes (SplitInput).

#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <vector>

namespace armsight::fuzz {

using Entry = void (*)(const std::uint8_t* data, std::size_t size);

/// `scenario NUL base NUL sets`: scenario -> scenarios/fuzz.yaml, base -> scenarios/base.yaml
/// (the scenario may `extends: base.yaml`, or any bundled scenario), one `--set` per line of
/// sets; then harness::LoadScenario.
void Scenario(const std::uint8_t* data, std::size_t size);
/// `sweep NUL scenario`: sweep -> scenarios/sweeps/fuzz.yaml, scenario -> scenarios/base.yaml;
/// harness::LoadSweep, ExpandGrid.
void Sweep(const std::uint8_t* data, std::size_t size);
/// A rig file -> scenarios/rigs_fuzz.yaml; sim::LoadRig.
void Rig(const std::uint8_t* data, std::size_t size);
/// `urdf NUL mesh`: urdf -> urdf/robot.urdf; mesh -> urdf/m.stl, m.obj, m.dae (the bundled
/// IRB 120 meshes are at urdf/meshes/); LoadRobot, then the checks a tracked robot needs and
/// forward kinematics at zero.
void Urdf(const std::uint8_t* data, std::size_t size);
/// A mesh file of that format; LoadMesh.
void MeshStl(const std::uint8_t* data, std::size_t size);
void MeshObj(const std::uint8_t* data, std::size_t size);
void MeshDae(const std::uint8_t* data, std::size_t size);
/// A DH table -> dh.yaml; LoadDhTable, DhForwardKinematics at zero.
void DhTable(const std::uint8_t* data, std::size_t size);
/// A PCD file; ReadPcd.
void Pcd(const std::uint8_t* data, std::size_t size);
/// `camera_info NUL timestamps NUL cameras NUL png`: a `dir:` render folder with camera `cam`
/// (cam/camera_info.yaml, cam/timestamps.csv, cameras.yaml when not empty, cam/depth_000000.png
/// and depth_000001.png); sources::OpenDirSource, then every frame.
void DepthDir(const std::uint8_t* data, std::size_t size);
/// A ROS 1 bag -> bag/fuzz.bag; sources::OpenBagSource, then up to three frame sets.
void Bag(const std::uint8_t* data, std::size_t size);

struct Target {
  const char* name;  ///< fuzz/regressions/<name>, the fuzzer binary fuzz_<name>
  Entry entry;
};
/// Every entry, by name.
const std::vector<Target>& Targets();

/// The input cut at its first `max_parts - 1` NUL bytes (missing parts are empty).
std::vector<std::string> SplitInput(const std::uint8_t* data, std::size_t size,
                                    std::size_t max_parts);

/// Whether a rejection says what was wrong in the user's terms: not a bare allocation failure,
/// a library's internal message ("vector::reserve", "stoi", "bad conversion", "map::at", a raw
/// "yaml-cpp: error at line ..." that names no file) or an empty one.
bool IsClearError(const std::exception& e);
/// IsClearError's reason for refusing `e` ("" when clear).
std::string UnclearReason(const std::exception& e);

}  // namespace armsight::fuzz
