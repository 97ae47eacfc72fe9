#pragma once
// Helpers shared by the tests: paths, temporary folders, running the CLI.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace armsight::test {

inline std::string SourceDir() { return ARMSIGHT_SOURCE_DIR; }
inline std::string BinDir() { return ARMSIGHT_BIN_DIR; }
inline std::string BundledRobot() { return SourceDir() + "/robots/irb120"; }
/// The bundled paper scenarios, the usual bases of scenario-level tests.
inline std::string PaperScenario() { return SourceDir() + "/scenarios/paper_2xr200.yaml"; }
inline std::string PaperStaticScenario() {
  return SourceDir() + "/scenarios/paper_2xr200_static.yaml";
}
inline std::string ThirdPartyUrdf() {
  return SourceDir() + "/tests/data/abb_irb120_support/urdf/irb120_3_58.urdf";
}

/// A fresh folder under the system temp dir, removed when the object dies.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    // Outside a test (a suite's set-up, shared by the tests of one process): named by the process,
    // since ctest runs each test in its own, in parallel.
    std::string name =
        std::string("armsight_") + (info ? info->test_suite_name() + std::string("_") + info->name()
                                         : "suite_" + std::to_string(::getpid()));
    for (char& c : name)
      if (c == '/') c = '_';
    path_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }
  std::string operator/(const std::string& rel) const { return (path_ / rel).string(); }

 private:
  std::filesystem::path path_;
};

inline void WriteText(const std::string& path, const std::string& text) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream(path) << text;
}

inline std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct CommandResult {
  int exit_code = -1;
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

/// Runs a shell command, capturing stdout and stderr separately.
inline CommandResult RunCommand(const std::string& command) {
  static int counter = 0;
  const auto dir = std::filesystem::temp_directory_path();
  const std::string tag = std::to_string(::getpid()) + "_" + std::to_string(counter++);
  const std::string out = (dir / ("armsight_out_" + tag)).string();
  const std::string err = (dir / ("armsight_err_" + tag)).string();
  const int status = std::system((command + " >" + out + " 2>" + err).c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = ReadText(out);
  r.err = ReadText(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

inline std::string Armsight() { return BinDir() + "/armsight"; }

#ifndef ARMSIGHT_TEST_TIMEOUT_SCALE
#define ARMSIGHT_TEST_TIMEOUT_SCALE 1
#endif
/// A wall-clock allowance of `seconds` in this build: x ARMSIGHT_TEST_TIMEOUT_SCALE (5 under the
/// sanitizers, tools/sanitize.sh), for the timeouts a test hands to the code (a device that
/// stops delivering), never for a bound on speed.
inline double Allowance(double seconds) { return seconds * ARMSIGHT_TEST_TIMEOUT_SCALE; }
/// The same as a command-line value ("5").
inline std::string AllowanceArg(double seconds) {
  std::ostringstream s;
  s << Allowance(seconds);
  return s.str();
}

/// The message of the exception `f` throws, or "(no error)".
inline std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) { return e.what(); }
  return "(no error)";
}

/// The message of the exception `f` throws (a test failure when it throws none).
inline std::string ExpectThrow(const std::function<void()>& f) {
  const std::string e = ErrorOf(f);
  EXPECT_NE(e, "(no error)");
  return e;
}

/// A whitespace-separated file (a TUM trajectory: t x y z qx qy qz qw) as numbers, one row a line.
inline std::vector<std::vector<double>> ReadTum(const std::string& path) {
  std::ifstream f(path);
  EXPECT_TRUE(f.good()) << path;
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(f, line);) {
    std::istringstream s(line);
    rows.emplace_back();
    for (double v; s >> v;) rows.back().push_back(v);
  }
  return rows;
}

/// A CSV file as rows of cells (no quoting: armsight's CSVs have none).
inline std::vector<std::vector<std::string>> ReadCsv(const std::string& path) {
  std::ifstream f(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(f, line)) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    std::string c;
    while (std::getline(s, c, ',')) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

}  // namespace armsight::test
