// `fdmkit compare` as a user runs it: exit status 0 when every channel is in its band, 1 when one
// is not, 2 for bad input (docs/errors.md), one JSON object with --json, and a PNG with --plot.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "support/bundled_files.hpp"
#include "support/cli_runner.hpp"

namespace fdmkit {
namespace {

using testing::CliResult;
using testing::Stderr;
using testing::TempDir;

CliResult compare(const std::string& args) {
  return testing::run_fdmkit("compare " + args, Stderr::Separate, testing::source_dir());
}
std::string q(const std::string& p) { return "'" + p + "'"; }

// A run 0.5 m above its reference, every other channel equal.
struct Files {
  TempDir dir{"cmd_compare"};
  std::string run, ref;
  Files() {
    std::string a = "time_s,alt_msl_m,tas_mps\n", b = a;
    for (int i = 0; i <= 10; ++i) {
      a += fmt::format("{},{},{}\n", i, 100.5 + i, 30.0);
      b += fmt::format("{},{},{}\n", i, 100.0 + i, 30.0);
    }
    run = dir.write("run.csv", a);
    ref = dir.write("ref.csv", b);
  }
};

TEST(CmdCompare, PassFailAndBadInputExitStatuses) {
  Files f;
  const std::string wide = f.dir.write("wide.toml", "[channel.alt_msl_m]\nabs = 0.75\n");
  const std::string tight = f.dir.write("tight.toml", "[default]\nabs = 0.01\n[channel.alt_msl_m]\nabs = 0.25\n");
  CliResult r = compare(q(f.run) + " " + q(f.ref) + " --tolerances " + q(wide));
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("verdict: pass (2 of 2 channels in band)"), std::string::npos) << r.out;

  r = compare(q(f.run) + " " + q(f.ref) + " --tolerances " + q(tight));
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("compare: 1 of 2 channels out of band: alt_msl_m"), std::string::npos) << r.err;

  // Bad input: 2, with the file named.
  r = compare(q(f.run) + " " + q(f.dir.file("missing.csv")));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("missing.csv: cannot open the CSV file"), std::string::npos) << r.err;
  const std::string bad = f.dir.write("bad.csv", "time_s,alt_msl_m\n0,1\n1,x1\n");
  r = compare(q(f.run) + " " + q(bad));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("bad.csv:3: key 'alt_msl_m': expected a number, got 'x1'"), std::string::npos) << r.err;
  r = compare(q(f.run) + " " + q(f.ref) + " --window-s 5");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("key '--window-s': expected A,B in seconds"), std::string::npos) << r.err;
  const std::string typo = f.dir.write("typo.toml", "[channel.tas_mp]\nabs = 1\n");
  r = compare(q(f.run) + " " + q(f.ref) + " --tolerances " + q(typo));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("typo.toml:1: key 'channel.tas_mp': no channel 'tas_mp' in either file; did you mean 'tas_mps'?"),
            std::string::npos)
      << r.err;
}

TEST(CmdCompare, JsonIsOneObjectWithEveryChannel) {
  Files f;
  const std::string tight = f.dir.write("tight.toml", "[channel.alt_msl_m]\nabs = 0.25\n");
  const CliResult r = compare(q(f.run) + " " + q(f.ref) + " --tolerances " + q(tight) + " --window-s 2,8 --json");
  EXPECT_EQ(r.status, 1);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["command"], "compare");
  EXPECT_EQ(j["verdict"], "fail");
  EXPECT_EQ(j["failed"], 1);
  EXPECT_EQ(j["compared"], 2);
  EXPECT_DOUBLE_EQ(j["start_s"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(j["end_s"].get<double>(), 8.0);
  for (const auto& c : j["channels"]) {
    EXPECT_EQ(c["samples"], 7);  // 2, 3, ..., 8
    if (c["channel"] == "alt_msl_m") {
      EXPECT_DOUBLE_EQ(c["max_abs_diff"].get<double>(), 0.5);
      EXPECT_DOUBLE_EQ(c["worst_excess"].get<double>(), 0.25);
      EXPECT_FALSE(c["pass"].get<bool>());
    } else {
      EXPECT_EQ(c["channel"], "tas_mps");
      EXPECT_DOUBLE_EQ(c["max_abs_diff"].get<double>(), 0.0);
      EXPECT_TRUE(c["pass"].get<bool>());
      EXPECT_EQ(c["tolerance"]["from"], "default");
    }
  }
}

TEST(CmdCompare, TwoFdmkitRunsCompareWithNoMap) {
  // The same scenario flown twice: every column pairs by name, and the two runs agree exactly.
  TempDir dir("cmd_compare_runs");
  for (const char* name : {"a.csv", "b.csv"}) {
    const CliResult r = testing::run_fdmkit("run scenarios/nesc/atmos_01.toml --duration-s 3 --out " + q(dir.file(name)),
                                            Stderr::Separate, testing::source_dir());
    ASSERT_EQ(r.status, 0) << r.out << r.err;
  }
  const std::string header = testing::read_text(dir.file("a.csv")).substr(0, testing::read_text(dir.file("a.csv")).find('\n'));
  const auto columns = static_cast<std::size_t>(std::count(header.begin(), header.end(), ',') + 1);
  const CliResult r = compare(q(dir.file("a.csv")) + " " + q(dir.file("b.csv")) + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["compared"].get<std::size_t>(), columns - 1);  // all but time_s
  EXPECT_TRUE(j["run_unpaired"].empty());
  for (const auto& c : j["channels"]) {
    EXPECT_EQ(c["matched_by"], "name");
    EXPECT_EQ(c["max_abs_diff"].get<double>(), 0.0) << c["channel"];
  }
}

TEST(CmdCompare, PlotWritesAPng) {
  Files f;
  const std::string png = f.dir.file("cmp.png");
  const CliResult r = compare(q(f.run) + " " + q(f.ref) + " --tolerances " +
                              q(f.dir.write("w.toml", "[default]\nabs = 1.0\n")) + " --plot " + q(png));
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const std::string bytes = testing::read_text(png);
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
}

}  // namespace
}  // namespace fdmkit
