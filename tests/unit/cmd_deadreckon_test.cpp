// `fdmkit deadreckon` as a user meets it: one JSON object with --json, a PNG with --plot, and a
// clear message and a non-zero exit for each bad flag or file.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "fdmkit/analysis/prepare.hpp"
#include "fdmkit/io/scenario_toml.hpp"
#include "fdmkit/run/run.hpp"
#include "support/aerosonde_flight.hpp"
#include "support/cli_runner.hpp"

namespace fdmkit {
namespace {

using Result = testing::CliResult;
Result deadreckon(const testing::TempDir&, const std::string& args) {
  return testing::run_fdmkit("deadreckon " + args, testing::Stderr::Separate);
}

class DeadreckonCli : public ::testing::Test {
 protected:
  void SetUp() override {
    testing::AerosondeFlight f;
    f.duration_s = 6.0;
    f.rate_hz = 50.0;
    f.sensors = "gps_rate_hz = 2\ngyro_noise_degps = 0.1\n";
    f.csv = dir.file("flight.csv");
    run_scenario(prepare(load_scenario(dir.write("flight.toml", testing::aerosonde_scenario(f)))));
    csv = f.csv;
  }
  testing::TempDir dir{"cmd_deadreckon"};
  std::string csv;
};

TEST_F(DeadreckonCli, JsonIsOneObjectWithTheErrorAtT2AndPlotWritesAPng) {
  const Result r = deadreckon(dir, "'" + csv + "' --outage-s 1,5 --json --plot '" + dir.file("e.png") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["t1_s"].get<double>(), 1.0);
  EXPECT_EQ(j["t2_s"].get<double>(), 5.0);
  EXPECT_EQ(j["start_s"].get<double>(), 1.0);  // a 2 Hz fix at 1 s
  EXPECT_EQ(j["table"].size(), 5u);             // 1, 2, 3, 4 and 5 s
  EXPECT_EQ(j["at_t2"]["time_s"].get<double>(), 5.0);
  EXPECT_TRUE(j["at_t2"].contains("imu_horizontal_m"));
  const std::string png = testing::read_text(dir.file("e.png"));
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
}

TEST_F(DeadreckonCli, BadFlagsAndFilesAreNamed) {
  Result r = deadreckon(dir, "'" + csv + "' --outage-s 4,2");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("--outage-s"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("T1 < T2"), std::string::npos) << r.err;
  r = deadreckon(dir, "'" + csv + "' --outage-s 3");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("T1,T2"), std::string::npos) << r.err;
  r = deadreckon(dir, "'" + csv + "' --outage-s 2,60");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("outside the flight"), std::string::npos) << r.err;
  r = deadreckon(dir, "'" + csv + "' --outage-s 1,2 --wind-ned-mps 1,2");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("--wind-ned-mps"), std::string::npos) << r.err;
  const std::string truth_only = dir.write("truth.csv", "time_s,lat_deg\n0,40\n1,40\n");
  r = deadreckon(dir, "'" + truth_only + "' --outage-s 0,1 --scenario '" + dir.file("flight.toml") + "'");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("truth.csv"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("missing column(s)"), std::string::npos) << r.err;
  r = deadreckon(dir, "'" + truth_only + "' --outage-s 0,1");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("sidecar"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace fdmkit
