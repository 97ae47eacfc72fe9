// The fuzz entries (fuzz/entries) in the regular suite: every input the fuzzers found
// (fuzz/regressions/<target>/NAME, fixed since) must be rejected with exactly the message in
// NAME.expected, or accepted when that file says "accepted"; every seed (fuzz/seeds.txt) must be
// accepted. Same functions as the libFuzzer targets, built by gcc without sanitizers.
#include "fuzz_entries.hpp"
#include "scratch_dir.hpp"

#include <gtest/gtest.h>

#include <glob.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace armsight::fuzz {
namespace {
namespace fs = std::filesystem;

const fs::path kSource = ARMSIGHT_SOURCE_DIR;

struct Case {
  std::string target;
  fs::path file;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.target << " " << c.file.filename().string();
}

std::string ReadBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Entry EntryOf(const std::string& target) {
  for (const auto& t : Targets()) {
    if (t.name == target) return t.entry;
  }
  return nullptr;
}

/// "accepted", or the rejection's message with the scratch and source folders as <scratch>
/// and <source>.
std::string Outcome(const Case& c) {
  const Entry entry = EntryOf(c.target);
  if (entry == nullptr) return "no fuzz entry '" + c.target + "'";
  const std::string bytes = ReadBytes(c.file);
  try {
    entry(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  } catch (const std::exception& e) {
    const std::string reason = UnclearReason(e);
    if (!reason.empty()) return "UNCLEAR (" + reason + "): " + e.what();
    std::string what = e.what();
    for (const auto& [from, to] : {std::pair<std::string, std::string>{ScratchDir(), "<scratch>"},
                                   {kSource.string(), "<source>"}}) {
      for (size_t at; (at = what.find(from)) != std::string::npos;)
        what.replace(at, from.size(), to);
    }
    return what;
  }
  return "accepted";
}

std::string Name(const ::testing::TestParamInfo<Case>& info) {
  std::string name = info.param.target + "_" + info.param.file.filename().string();
  for (char& ch : name) {
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  }
  return name;
}

std::vector<Case> RegressionCases() {
  std::vector<Case> cases;
  const fs::path root = kSource / "fuzz" / "regressions";
  for (const auto& dir : fs::directory_iterator(root)) {
    for (const auto& file : fs::directory_iterator(dir.path())) {
      if (file.path().extension() != ".expected")
        cases.push_back({dir.path().filename().string(), file.path()});
    }
  }
  std::sort(cases.begin(), cases.end(),
            [](const Case& a, const Case& b) { return a.file < b.file; });
  return cases;
}

std::vector<Case> SeedCases() {
  std::vector<Case> cases;
  std::ifstream in(kSource / "fuzz" / "seeds.txt");
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string target, pattern;
    if (!(words >> target) || target[0] == '#') continue;
    while (words >> pattern) {
      glob_t g{};
      if (glob((kSource / pattern).c_str(), 0, nullptr, &g) == 0) {
        for (size_t i = 0; i < g.gl_pathc; ++i) cases.push_back({target, g.gl_pathv[i]});
      }
      globfree(&g);
    }
  }
  return cases;
}

class FuzzRegression : public ::testing::TestWithParam<Case> {};

TEST_P(FuzzRegression, GivesTheExpectedOutcome) {
  const fs::path expected_file = GetParam().file.string() + ".expected";
  // For a new regression input: ARMSIGHT_FUZZ_WRITE_EXPECTED=1 writes what it gives now (to
  // review).
  if (std::getenv("ARMSIGHT_FUZZ_WRITE_EXPECTED") && !fs::exists(expected_file)) {
    std::ofstream(expected_file) << Outcome(GetParam()) << "\n";
  }
  ASSERT_TRUE(fs::exists(expected_file)) << "every regression input needs its " << expected_file;
  std::string expected = ReadBytes(expected_file);
  while (!expected.empty() && expected.back() == '\n') expected.pop_back();
  EXPECT_EQ(Outcome(GetParam()), expected);
}

INSTANTIATE_TEST_SUITE_P(Fuzz, FuzzRegression, ::testing::ValuesIn(RegressionCases()), Name);

class FuzzSeed : public ::testing::TestWithParam<Case> {};

TEST_P(FuzzSeed, IsAccepted) { EXPECT_EQ(Outcome(GetParam()), "accepted"); }

INSTANTIATE_TEST_SUITE_P(Fuzz, FuzzSeed, ::testing::ValuesIn(SeedCases()), Name);

TEST(FuzzSeeds, EveryTargetHasSeeds) {
  const std::vector<Case> seeds = SeedCases();
  for (const auto& t : Targets()) {
    EXPECT_TRUE(std::any_of(seeds.begin(), seeds.end(), [&](const Case& c) {
      return c.target == t.name;
    })) << t.name;
  }
}

TEST(FuzzInput, SplitsAtTheFirstNulBytesOnly) {
  const std::uint8_t data[] = {'a', 0, 'b', 0, 'c', 0, 'd'};
  EXPECT_EQ(SplitInput(data, sizeof(data), 3),
            (std::vector<std::string>{"a", "b", std::string("c\0d", 3)}));
  EXPECT_EQ(SplitInput(data, 1, 3), (std::vector<std::string>{"a", "", ""}));
}

}  // namespace
}  // namespace armsight::fuzz
