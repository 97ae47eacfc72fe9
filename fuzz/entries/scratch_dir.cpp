#include "scratch_dir.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace armsight::fuzz {
namespace fs = std::filesystem;
namespace {

void Link(const fs::path& target, const fs::path& link) {
  std::error_code ec;
  fs::create_symlink(target, link, ec);
  if (ec)
    throw std::runtime_error("fuzz scratch: cannot link " + link.string() + ": " + ec.message());
}

// Mirrors the source tree's scenarios/ (real folders, linked files) so that relative paths in
// fuzzed scenarios and sweeps (../robots/irb120_cad, rigs/..., ../paper_2xr200.yaml) and URDFs
// (package://irb120/..., meshes/...) resolve.
void Populate(const fs::path& dir) {
  const fs::path src = ARMSIGHT_SOURCE_DIR;
  Link(src / "robots", dir / "robots");
  fs::create_directories(dir / "scenarios" / "sweeps");
  for (const auto& e : fs::directory_iterator(src / "scenarios")) {
    if (e.path().filename() == "sweeps") continue;
    Link(e.path(), dir / "scenarios" / e.path().filename());
  }
  for (const auto& e : fs::directory_iterator(src / "scenarios" / "sweeps")) {
    Link(e.path(), dir / "scenarios" / "sweeps" / e.path().filename());
  }
  // urdf/: package://irb120 and package://abb_irb120_support resolve above the URDF; meshes/
  // holds the bundled meshes (the IRB 120's and the gripper's) for relative paths.
  fs::create_directories(dir / "urdf" / "meshes");
  Link(src / "robots" / "irb120", dir / "urdf" / "irb120");
  Link(src / "tests" / "data" / "abb_irb120_support", dir / "urdf" / "abb_irb120_support");
  for (const fs::path& meshes :
       {src / "robots" / "irb120" / "meshes",
        src / "robots" / "end_effectors" / "two_finger_gripper" / "meshes"}) {
    for (const auto& e : fs::directory_iterator(meshes)) {
      Link(e.path(), dir / "urdf" / "meshes" / e.path().filename());
    }
  }
}

struct Scratch {
  Scratch() {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/armsight-fuzz-XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr)
      throw std::runtime_error("fuzz scratch: mkdtemp failed");
    path = pattern;
    Populate(path);
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string path;
};

}  // namespace

const std::string& ScratchDir() {
  static const Scratch scratch;
  return scratch.path;
}

std::string WriteScratch(const std::string& relative, const std::string& text) {
  const fs::path path = fs::path(ScratchDir()) / relative;
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out) throw std::runtime_error("fuzz scratch: cannot write " + path.string());
  return path.string();
}

void RemoveScratch(const std::string& relative) {
  std::error_code ec;
  fs::remove_all(fs::path(ScratchDir()) / relative, ec);
}

}  // namespace armsight::fuzz
