// `fdmkit perf`: every subcommand on the bundled models prints one JSON object; the numbers
// the issue asks for match their closed forms; --plot writes a PNG; bad files fail with the key.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "fdmkit/env/atmosphere.hpp"

#include "support/cli_runner.hpp"

namespace {

const std::string kCli = FDMKIT_CLI_PATH;
const std::string kDir = std::string(FDMKIT_SOURCE_DIR) + "/aircraft/perf/";

using Result = fdmkit::testing::CliResult;
Result run(const std::string& args) { return fdmkit::testing::run_fdmkit(args); }
nlohmann::json run_json(const std::string& args) { return fdmkit::testing::run_fdmkit_json(args); }

class PerformanceCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(kCli)) GTEST_SKIP() << "no fdmkit command at " << kCli;
  }
};

TEST_F(PerformanceCli, JetTransportNumbersOfIssue5) {
  const double w = 711235.0, s = 145.0, k = 1.0 / (M_PI * 0.8 * 7.67), cd0 = 0.017;
  const fdmkit::Atmosphere atm;
  const double rho5 = atm.at_geometric(5000.0).density, rho10 = atm.at_geometric(10000.0).density;
  const nlohmann::json t = run_json("perf thrust-curve " + kDir + "jet_transport.toml --alt-m 5000");
  EXPECT_NEAR(double(t["summary"]["min_thrust_n"]), 2.0 * w * std::sqrt(cd0 * k), 1e-3);
  EXPECT_NEAR(double(t["summary"]["min_thrust_speed_mps"]), std::sqrt(2.0 * w / (rho5 * s * std::sqrt(cd0 / k))), 1e-5);
  EXPECT_NEAR(double(t["summary"]["stall_speed_mps"]), std::sqrt(2.0 * w / (rho5 * s * 1.4)), 1e-9);
  const nlohmann::json v = run_json("perf vn " + kDir + "jet_transport.toml --alt-m 10000");
  EXPECT_NEAR(double(v["speeds"]["corner_speed_mps"]), std::sqrt(2.0 * 4.0 * w / (rho10 * 1.4 * s)), 1e-8);
}

TEST_F(PerformanceCli, EverySubcommandOnEveryBundledModel) {
  const std::array<const char*, 12> subs = {"thrust-curve", "power-curve", "stall", "ld", "range", "endurance",
                                            "glide", "turn", "pullup", "vn", "climb", "ceiling"};
  for (const char* model : {"jet_transport.toml", "light_propeller.toml", "sailplane.toml"}) {
    for (const std::string sub : subs) {
      const bool powered_only = sub == "range" || sub == "endurance" || sub == "ceiling";
      const Result r = run("perf " + sub + " " + kDir + model + " --points 40 --json");
      if (powered_only && std::string(model) == "sailplane.toml") {
        EXPECT_NE(r.status, 0) << sub;
        EXPECT_NE(r.out.find("key 'engine'"), std::string::npos) << r.out;
        continue;
      }
      ASSERT_EQ(r.status, 0) << sub << " " << model << "\n" << r.out;
      const nlohmann::json j = nlohmann::json::parse(r.out);
      EXPECT_EQ(j["command"], "perf " + sub);
    }
  }
}

TEST_F(PerformanceCli, PlotWritesAPng) {
  if (!std::filesystem::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  const std::string png = ::testing::TempDir() + "fdmkit_perf_vn_test.png";
  std::filesystem::remove(png);
  const Result r = run("perf vn " + kDir + "light_propeller.toml --points 40 --plot " + png);
  ASSERT_EQ(r.status, 0) << r.out;
  std::ifstream in(png, std::ios::binary);
  std::string head(8, '\0');
  in.read(head.data(), 8);
  EXPECT_EQ(head, std::string("\x89PNG\r\n\x1a\n", 8));
  std::filesystem::remove(png);
}

TEST_F(PerformanceCli, BadParameterFileFailsWithFileLineAndKey) {
  const std::string path = ::testing::TempDir() + "fdmkit_perf_bad.toml";
  {
    std::ifstream in(kDir + "jet_transport.toml");
    std::ofstream out(path);
    out << "wing_span_m = 33.0\n" << in.rdbuf();  // at the top: below, it would join the last [[flap]]
  }
  const Result r = run("perf stall " + path);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("fdmkit_perf_bad.toml:1:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("key 'wing_span_m': unknown key"), std::string::npos) << r.out;
  std::filesystem::remove(path);
}

}  // namespace
