// `fdmkit perf` on full aircraft models (route 1a) and `fdmkit perf simulate`: the command
// prints one JSON object whose numbers match closed forms computed here from the published
// coefficients (aerosonde.md, via analysis_test_support.hpp) and the files' [performance] values.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "analysis_test_support.hpp"
#include "fdmkit/env/atmosphere.hpp"

#include "support/cli_runner.hpp"

namespace {

namespace as = fdmkit::testing::aerosonde;
const std::string kCli = FDMKIT_CLI_PATH;
const std::string kSrc = FDMKIT_SOURCE_DIR;
constexpr double g0 = 9.80665;

nlohmann::json run_json(const std::string& args) { return fdmkit::testing::run_fdmkit_json(args); }

bool is_png(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(8, '\0');
  in.read(head.data(), 8);
  return head == std::string("\x89PNG\r\n\x1a\n", 8);
}

class PerformanceAircraftCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(kCli)) GTEST_SKIP() << "no fdmkit command at " << kCli;
  }
};

// The Aerosonde's trimmed CLmax: the elevator reaches -30 deg before the lift curve peaks.
double aerosonde_cl_max() {
  const double de = -30.0 * M_PI / 180;
  return as::cl(-(as::kCm0 + as::kCmde * de) / as::kCma, de);
}

TEST_F(PerformanceAircraftCli, AerosondeStallSpeedAndPlot) {
  const std::string png = ::testing::TempDir() + "fdmkit_perf_aerosonde_stall.png";
  std::filesystem::remove(png);
  const nlohmann::json j = run_json("perf stall " + kSrc + "/aircraft/aerosonde.toml --alt-m 1000 --plot " + png);
  const double rho = fdmkit::Atmosphere().at_geometric(1000.0).density, w = as::kMass * g0;
  EXPECT_NEAR(double(j["configurations"][0]["tas_mps"]), std::sqrt(2 * w / (rho * as::kS * aerosonde_cl_max())), 1e-6);
  EXPECT_EQ(j["model"]["from_aircraft"]["cl_max_limited_by"], "elevator_limit");
  EXPECT_TRUE(is_png(png));
  std::filesystem::remove(png);
}

TEST_F(PerformanceAircraftCli, NavionThrustCurveUsesItsEngineAndPerformanceSection) {
  const nlohmann::json j = run_json("perf thrust-curve " + kSrc + "/aircraft/navion.toml --alt-m 1000 --points 30");
  const double rho = fdmkit::Atmosphere().at_geometric(1000.0).density;
  const double w = 85.40373 * 14.593902937206364 * g0, s = 184.0 * 0.3048 * 0.3048;  // slug -> kg, ft^2 -> m^2
  EXPECT_NEAR(double(j["summary"]["stall_speed_mps"]), std::sqrt(2 * w / (rho * s * 1.4)), 1e-6);
  for (double t : j["curve"]["thrust_available_n"]) EXPECT_NEAR(t, 512.0 * 4.4482216152605, 1e-6);
}

TEST_F(PerformanceAircraftCli, ElectricAircraftRangeIsNotAvailable) {
  const nlohmann::json j = run_json("perf range " + kSrc + "/aircraft/aerosonde.toml");
  EXPECT_EQ(j["available"], false);
  EXPECT_NE(std::string(j["reason"]).find("battery"), std::string::npos);
}

TEST_F(PerformanceAircraftCli, AerosondeGlideScenarioEndsOnTheSteadyGlide) {
  const std::string png = ::testing::TempDir() + "fdmkit_perf_aerosonde_glide.png";
  const std::string csv = ::testing::TempDir() + "fdmkit_perf_aerosonde_glide.csv";
  const nlohmann::json j =
      run_json("perf simulate " + kSrc + "/scenarios/perf/aerosonde_glide.toml --plot " + png + " --csv " + csv);
  // Trimmed in pitch at CL 0.6 by hand: de(a) from Cm = 0, then CL(a, de(a)) = 0.6 by bisection.
  auto de_of = [](double a) { return -(as::kCm0 + as::kCma * a) / as::kCmde; };
  double lo = 0, hi = 0.19;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (as::cl(mid, de_of(mid)) < 0.6 ? lo : hi) = mid;
  }
  const double cd = as::cd(lo, de_of(lo));
  const double gamma = -std::atan(cd / 0.6);
  // Phugoid damped over the half hour of glide (L/D about 90); the thickening air leaves a 1e-3 g deceleration.
  EXPECT_NEAR(double(j["summary"]["final"]["gamma_deg"]) * M_PI / 180, gamma, 2e-3);
  EXPECT_TRUE(j["summary"]["reached_stop_altitude"]);
  EXPECT_NEAR(double(j["summary"]["final"]["alt_m"]), 0.0, 1e-6);
  EXPECT_TRUE(is_png(png));
  std::ifstream in(csv);
  std::string head;
  std::getline(in, head);
  EXPECT_EQ(head.rfind("time_s,tas_mps,gamma_deg,x_m,alt_m,mass_kg,thrust_frac,thrust_n", 0), 0u);
  std::filesystem::remove(png);
  std::filesystem::remove(csv);
}

}  // namespace
