// summary.json's provenance (harness/outputs/provenance.hpp): a command line the shell reads back,
// the YAML document as JSON with YAML's own scalar types, and the build's commit and version.
#include "harness/outputs/provenance.hpp"
#include "harness/scenario/yaml_json.hpp"
#include "harness/sweep/collect.hpp"
#include "harness/sweep/sweep_csv.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <vector>

namespace armsight::harness {
namespace {

TEST(Provenance, ShellQuotedArgumentsAreReadBackByTheShellAsTheyWere) {
  const std::vector<std::string> args{"run",    "scenarios/a.yaml", "--set",
                                      "seed=7", "dir with space",   "it's",
                                      "",       "a\"b$c`d\\e",      "x;y|z"};
  EXPECT_EQ(ShellQuote("scenarios/a.yaml"), "scenarios/a.yaml");
  EXPECT_EQ(ShellQuote("seed=7"), "seed=7");
  EXPECT_EQ(ShellQuote("dir with space"), "'dir with space'");
  EXPECT_EQ(ShellQuote("it's"), "'it'\\''s'");
  EXPECT_EQ(ShellQuote(""), "''");
  // The other route: /bin/sh splits the quoted line back into the arguments.
  std::string line = "printf '%s\\n'";
  for (const auto& a : args) line += " " + ShellQuote(a);
  const test::CommandResult r = test::RunCommand(line);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string expected;
  for (const auto& a : args) expected += a + "\n";
  EXPECT_EQ(r.out, expected);
}

TEST(Provenance, CommandLineIsTheRecordedArgvQuoted) {
  const char* argv[] = {"armsight", "run", "x y.yaml", "--out", "o"};
  SetCommandLine(5, argv);
  EXPECT_EQ(CommandLine(), "armsight run 'x y.yaml' --out o");
  SetCommandLine(0, argv);
  EXPECT_EQ(CommandLine(), "");
}

TEST(Provenance, YamlScalarsKeepTheirTypesAndQuotedOnesStayStrings) {
  const YAML::Node doc = YAML::Load(
      "name: paper\nseed: 7\nrate: 60.5\nexp: 1e-3\nneg: -2\nbig: 123456789012345678901234\non: "
      "true\noff: False\n"
      "word: yes\nquoted_number: '7'\nquoted_bool: \"true\"\nnothing: ~\nempty:\ninf: .inf\nlist: "
      "[1, 2.5, a]\n"
      "nested: {a: {b: 1}}\n");
  nlohmann::ordered_json j = YamlToJson(doc);
  // Too large for an integer: a number all the same.
  EXPECT_TRUE(j["big"].is_number_float());
  EXPECT_DOUBLE_EQ(j["big"].get<double>(), 123456789012345678901234.0);
  j["big"] = "BIG";
  EXPECT_EQ(
      j.dump(),
      R"({"name":"paper","seed":7,"rate":60.5,"exp":0.001,"neg":-2,"big":"BIG","on":true,"off":false,)"
      R"("word":"yes","quoted_number":"7","quoted_bool":"true","nothing":null,"empty":null,"inf":".inf",)"
      R"("list":[1,2.5,"a"],"nested":{"a":{"b":1}}})");
  EXPECT_TRUE(j["seed"].is_number_integer());
}

TEST(Provenance, TheBuildsCommitIsAFullHashOrUnknownAndTheVersionIsTheProjects) {
  EXPECT_TRUE(std::regex_match(GitCommit(), std::regex("[0-9a-f]{40}(-dirty)?|unknown")))
      << GitCommit();
  EXPECT_TRUE(std::regex_match(ArmsightVersion(), std::regex("[0-9]+\\.[0-9]+\\.[0-9]+")))
      << ArmsightVersion();
  // The binary says the same (`armsight --version`, from the same generated file).
  const test::CommandResult r = test::RunCommand(test::Armsight() + " --version");
  EXPECT_EQ(r.out, "armsight " + ArmsightVersion() + "\n");
  const nlohmann::ordered_json p = BaseProvenance();
  std::vector<std::string> keys;
  for (const auto& kv : p.items()) keys.push_back(kv.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"command_line", "armsight_version", "git_commit",
                                            "host", "cpu", "threads"}));
}

TEST(Provenance, SweepCsvKeepsWhereTheRunRanAsItsHostCpuAndRenderThreadsColumns) {
  const nlohmann::json summary = nlohmann::json::parse(
      R"j({"frames": 3, "tcp_rms_mm": 1.5, "provenance": {"command_line": "armsight run x", "git_commit": "unknown",)j"
      R"j( "host": "box", "cpu": "EPYC (2 cores)", "threads": "1", "scenario_resolved": {"seed": 7}}})j");
  const std::vector<std::string> columns = SummaryColumns(summary);
  EXPECT_EQ(columns,
            (std::vector<std::string>{"frames", "tcp_rms_mm", "cpu", "host", "render_threads"}));
  EXPECT_EQ(SummaryCells(summary, columns),
            (std::vector<std::string>{"3", "1.5", "EPYC (2 cores)", "box", "1"}));
}

}  // namespace
}  // namespace armsight::harness
