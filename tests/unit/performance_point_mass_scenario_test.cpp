// Point-mass scenarios (model = "point_mass"): the loader, the schedule and the run, checked
// against closed forms computed here from the parameter files' numbers: the steady glide at
// constant CL (tan gamma = -CD/CL, V = sqrt(2 W cos gamma / (rho S CL))) and the steady climb
// (rate = (T - D) V / W, with the acceleration factor of a constant-CL climb).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "fdmkit/analysis/performance/point_mass_scenario.hpp"
#include "fdmkit/io/error.hpp"
#include "fdmkit/io/performance_toml.hpp"

namespace {

using namespace fdmkit;
using namespace fdmkit::performance;
namespace fs = std::filesystem;

constexpr double g0 = 9.80665;

// A scratch folder per test with a parameter file and a scenario.
struct Files {
  fs::path dir;
  Files() {
    static std::atomic<int> n{0};
    dir = fs::temp_directory_path() / ("fdmkit_pm_" + std::to_string(::getpid()) + "_" + std::to_string(n++));
    fs::create_directories(dir);
  }
  ~Files() { fs::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  }
};

// A draggy light jet-like aircraft: L/D about 7 at CL 0.5, so the phugoid is well damped.
constexpr double kW = 10000.0, kS = 16.0, kAR = 7.0, kE = 0.8, kCD0 = 0.05, kT = 2000.0;
const std::string kParams = R"(
name = "test aircraft"
weight_n = 10000.0
wing_area_m2 = 16.0
aspect_ratio = 7.0
oswald_efficiency = 0.8
cd0 = 0.05
cl_max = 1.5
cl_min = -1.0
engine = "jet"
thrust_available_n = 2000.0
thrust_density_exponent = 1.0
limit_load_factor_positive = 3.8
limit_load_factor_negative = -1.5
max_speed_mps = 100.0
)";
double k_induced() { return 1.0 / (M_PI * kE * kAR); }

std::string scenario(double tas, double gamma_deg, double alt, double thrust, double cl, double duration,
                     const std::string& extra = "") {
  std::ostringstream s;
  s << "model = \"point_mass\"\nparameters = \"params.toml\"\n[initial]\ntas_mps = " << tas << "\ngamma_deg = "
    << gamma_deg << "\nalt_m = " << alt << "\n[controls]\nthrust_frac = " << thrust << "\ncl = " << cl
    << "\n[simulation]\nduration_s = " << duration << "\ndt_s = 0.02\n" << extra;
  return s.str();
}

TEST(PerformancePointMassScenario, UnpoweredGlideAtConstantCLReachesTheSteadyGlide) {
  Files f;
  f.write("params.toml", kParams);
  const double cl = 0.5;
  // Start in level flight, 30 % fast: the phugoid (damping ratio about 1 / (sqrt 2 L/D) = 0.1)
  // dies out within the 400 s.
  const PointMassScenario s = load_point_mass_scenario(f.write("glide.toml", scenario(45.0, 0.0, 3000.0, 0.0, cl, 400.0)));
  const PointMassScenarioRun r = run_point_mass_scenario(s);
  const PointMassRecord& end = r.records.back();
  const double cd = kCD0 + k_induced() * cl * cl;
  const double gamma = -std::atan(cd / cl);
  const double rho = Atmosphere().at_geometric(end.alt_m).density;
  // The air thickens on the way down (1/rho drho/dh about -1e-4 per m), so the quasi-steady
  // speed falls by V/2 * 1e-4 * sink per second: a deceleration of order 1e-3 g, which tilts the
  // path by the same order (sin gamma shifts by dV/dt / g). Hence 2e-3 rad and 3e-3 relative.
  EXPECT_NEAR(end.gamma_rad, gamma, 2e-3);
  EXPECT_NEAR(end.tas_mps, std::sqrt(2 * kW * std::cos(gamma) / (rho * kS * cl)), 3e-3 * end.tas_mps);
  EXPECT_GT(r.records.front().alt_m - end.alt_m, 500.0);  // it did glide
  EXPECT_DOUBLE_EQ(end.mass_kg, kW / g0);
  EXPECT_DOUBLE_EQ(end.thrust_n, 0.0);
}

TEST(PerformancePointMassScenario, SteadyClimbRateIsExcessPowerOverWeight) {
  Files f;
  f.write("params.toml", kParams);
  const double cl = 0.7, h0 = 1000.0;
  const Atmosphere atm;
  // Quasi-steady climb at constant CL, found here: L = W cos gamma, T - D = W sin gamma.
  const double cd = kCD0 + k_induced() * cl * cl;
  double gamma = 0, v = 0;
  for (int i = 0; i < 100; ++i) {
    const double rho = atm.at_geometric(h0).density;
    v = std::sqrt(2 * kW * std::cos(gamma) / (rho * kS * cl));
    const double thrust = kT * rho / 1.225;
    gamma = std::asin((thrust - 0.5 * rho * v * v * kS * cd) / kW);
  }
  const PointMassScenario s =
      load_point_mass_scenario(f.write("climb.toml", scenario(v, gamma * 180 / M_PI, h0, 1.0, cl, 300.0)));
  const PointMassScenarioRun r = run_point_mass_scenario(s);
  const PointMassRecord& end = r.records.back();
  const AtmosphereSample a = atm.at_geometric(end.alt_m);
  const double q = 0.5 * a.density * end.tas_mps * end.tas_mps;
  const double thrust = kT * a.density / 1.225, drag = q * kS * cd;
  const double excess = (thrust - drag) * end.tas_mps / kW;
  // At constant CL the speed grows as the air thins, V ~ rho^-1/2, so part of the excess power
  // goes into kinetic energy: excess = RC (1 + (V/g) dV/dh), dV/dh = -V/(2 rho) drho/dh.
  const double dh = 1.0;
  const double drho_dh = (atm.at_geometric(end.alt_m + dh).density - atm.at_geometric(end.alt_m - dh).density) / (2 * dh);
  const double dv_dh = -end.tas_mps / (2 * a.density) * drho_dh;
  const double factor = 1 + end.tas_mps / g0 * dv_dh;
  EXPECT_GT(end.rate_of_climb_mps, 1.0);
  EXPECT_NEAR(end.rate_of_climb_mps, excess / factor, 2e-3 * end.rate_of_climb_mps);
  // Without the factor (which is V^2 / (2 g H), H the density scale height): within it.
  EXPECT_NEAR(end.rate_of_climb_mps, excess, (factor - 1) * excess * 1.05);
  EXPECT_DOUBLE_EQ(end.thrust_n, thrust);
}

TEST(PerformancePointMassScenario, ScheduleInterpolatesAndTheCsvHasUnitColumns) {
  Files f;
  f.write("params.toml", kParams);
  const PointMassScenario s = load_point_mass_scenario(f.write(
      "s.toml", "model = \"point_mass\"\nparameters = \"params.toml\"\n[initial]\ntas_mps = 40\ngamma_deg = 0\n"
                "alt_m = 500\n[controls]\ntime_s = [0, 10, 20]\nthrust_frac = [1.0, 0.5, 0.5]\n"
                "alpha_deg = [2.0, 4.0, 4.0]\n[simulation]\nduration_s = 20\ndt_s = 0.1\n"));
  EXPECT_DOUBLE_EQ(s.schedule.thrust_frac_at(5.0), 0.75);
  EXPECT_DOUBLE_EQ(s.schedule.thrust_frac_at(50.0), 0.5);
  // CL = a alpha with the DATCOM slope of the file's aspect ratio (no sweep).
  const double a = 2 * M_PI * kAR / (2 + std::sqrt(4 + kAR * kAR));
  EXPECT_NEAR(s.schedule.cl_at(s.model, 5.0), a * 3.0 * M_PI / 180, 1e-12);
  const PointMassScenarioRun r = run_point_mass_scenario(s);
  std::ostringstream csv;
  write_point_mass_csv(r, csv);
  const std::string head = csv.str().substr(0, csv.str().find('\n'));
  EXPECT_EQ(head, "time_s,tas_mps,gamma_deg,x_m,alt_m,mass_kg,thrust_frac,thrust_n,cl,cd,lift_n,drag_n,"
                  "rate_of_climb_mps,load_factor,mach,eas_mps");
  EXPECT_EQ(r.records.size(), 201u);
}

TEST(PerformancePointMassScenario, BadInputNamesTheKey) {
  Files f;
  f.write("params.toml", kParams);
  auto expect_key = [&](const std::string& text, const std::string& key) {
    try {
      load_point_mass_scenario(f.write("bad.toml", text));
      ADD_FAILURE() << "accepted: " << text;
    } catch (const ModelError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  expect_key(scenario(40, 0, 500, 1.5, 0.5, 10), "thrust_frac");
  expect_key(scenario(-1, 0, 500, 1.0, 0.5, 10), "tas_mps");
  expect_key(scenario(40, 0, 500, 1.0, 0.5, 10, "wind_mps = 3\n"), "wind_mps");
  expect_key("model = \"six_dof\"\nparameters = \"params.toml\"\n", "model");
  expect_key("model = \"point_mass\"\nparameters = \"nowhere.toml\"\n", "parameters");
}

}  // namespace
