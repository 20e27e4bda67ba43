// Dead reckoning through a GPS outage (src/nav/dead_reckoning.cpp) against independent oracles:
// - with the true model, no noise and no turbulence, the flight model replays the truth: it runs
//   the same integrator with the same step from the truth's state, so the integrator error
//   cancels and only the CSV's 12 significant digits remain;
// - perfect IMU samples integrate to the truth within the bound of sampling them (below);
// - a pitch-gyro bias b tilts the platform by b t, so gravity leaks into the horizontal as
//   g sin(b t) and the position error is g b t^3 / 6 (small angle);
// - white accelerometer noise sigma at step h gives a velocity random walk, position variance
//   sigma^2 h T^3 / 3 per axis: the error grows with the noise as that law says;
// - sensor noise never perturbs the truth; bad input names the file, column or flag.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <memory>
#include <string>

#include "fdmkit/io/error.hpp"
#include "fdmkit/analysis/prepare.hpp"
#include "fdmkit/io/scenario_toml.hpp"
#include "fdmkit/analysis/dead_reckoning.hpp"
#include "fdmkit/run/run.hpp"
#include "support/aerosonde_flight.hpp"
#include "support/csv_table.hpp"

namespace fdmkit {
namespace {

constexpr double kG = 9.81;
constexpr double kDeg = 3.14159265358979323846 / 180.0;
// Only what the dead reckoning reads (plus the truth velocity), to keep the CSVs small.
const char* kColumns =
    "[\"time_s\", \"lat_deg\", \"lon_deg\", \"alt_msl_m\", \"v_north_mps\", \"v_east_mps\", \"v_down_mps\", "
    "\"phi_deg\", \"theta_deg\", \"psi_deg\", \"elevator_rad\", \"aileron_rad\", \"rudder_rad\", \"throttle_frac\"]";
// A gentle elevator manoeuvre with its breakpoints on the output grid, so the recorded controls,
// replayed piecewise-linearly, are the flown ones.
const char* kManoeuvre =
    "[[input]]\nchannel = \"elevator_deg\"\ntype = \"piecewise_linear\"\n"
    "times_s = [12.0, 13.0, 15.0, 16.0]\nvalues = [0.0, -1.5, 1.5, 0.0]\n";

struct Flight {
  testing::TempDir dir{"dead_reckoning"};
  Scenario scenario;
  std::string csv;
};

// Flies the Aerosonde with the given [sensors] body; returns the scenario and its CSV.
std::unique_ptr<Flight> fly(const std::string& sensors, const std::string& extra = "", double duration = 45.0) {
  auto f = std::make_unique<Flight>();
  testing::AerosondeFlight a;
  a.duration_s = duration;
  a.sensors = "gps_rate_hz = 5.0\n" + sensors;
  a.extra = extra;
  a.csv = f->dir.file("flight.csv");
  a.columns = kColumns;
  const std::string path = f->dir.write("flight.toml", testing::aerosonde_scenario(a));
  f->scenario = prepare(load_scenario(path));
  const RunSummary r = run_scenario(f->scenario);
  EXPECT_EQ(r.status, StepStatus::Ok);
  f->csv = a.csv;
  return f;
}

DeadReckoningResult reckon(const Flight& f, double t1, double t2) {
  DeadReckoningOptions o;
  o.t1_s = t1;
  o.t2_s = t2;
  return dead_reckon(FlightLog::read(f.csv), f.scenario, o);
}

TEST(DeadReckoning, SensorNoiseDoesNotPerturbTheTruth) {
  const auto a = fly("seed = 1\ngyro_noise_degps = 0.5\naccel_noise_mps2 = 0.3\ngps_pos_noise_m = 5\n", kManoeuvre, 20.0);
  const auto b = fly("seed = 2\ngyro_bias_degps = 1.0\nadc_tas_noise_mps = 1\n", kManoeuvre, 20.0);
  const auto ta = testing::read_csv(a->csv), tb = testing::read_csv(b->csv);
  ASSERT_EQ(ta.rows.size(), tb.rows.size());
  for (const char* c : {"lat_deg", "lon_deg", "alt_msl_m", "theta_deg", "psi_deg"})
    EXPECT_EQ(ta.values(c), tb.values(c)) << c;
  EXPECT_NE(ta.values("imu_q_radps"), tb.values("imu_q_radps"));
}

TEST(DeadReckoning, FlightModelWithTheTrueModelReplaysTheTruth) {
  // The model runs the truth's integrator and step from the truth's state, so the integrator
  // error cancels; what remains is the CSV's 12 significant digits. Longitude -111.00x deg is
  // printed to 1e-9 deg (half a unit: 4.3e-5 m east at 40 deg N), latitude 40.00x deg to 1e-10
  // deg (5.6e-6 m), both in the start fix and in every truth row: at most
  // 2 * hypot(4.3e-5, 5.6e-6) = 8.7e-5 m horizontally. The rounded attitude (1e-12 rad) and
  // velocity (1e-11 m/s) of the start add at most g e T^2/2 + e T < 1e-8 m over T = 30 s (the
  // aircraft's modes are stable and do not amplify that by orders of magnitude). Altitude
  // 300.x m is printed to 1e-9 m. Bounds: 1e-4 m horizontal, 1e-6 m vertical.
  const auto f = fly("", kManoeuvre, 41.0);
  const DeadReckoningResult r = reckon(*f, 10.0, 40.0);
  EXPECT_DOUBLE_EQ(r.start_s, 10.0);
  EXPECT_DOUBLE_EQ(r.t2_s, 40.0);
  ASSERT_EQ(r.series.size(), 3001u);
  for (const auto& e : r.series) {
    EXPECT_LT(e.model_horizontal_m, 1e-4) << e.time_s;
    EXPECT_LT(std::abs(e.model_vertical_m), 1e-6) << e.time_s;
  }
  // The table: t1, every second after it, and t2.
  ASSERT_EQ(r.table.size(), 31u);
  EXPECT_DOUBLE_EQ(r.table.front().time_s, 10.0);
  EXPECT_DOUBLE_EQ(r.table.back().time_s, 40.0);
}

TEST(DeadReckoning, FlightModelWithTheTrueWindEstimateReplaysAFlightInWind) {
  // A 5 m/s westerly (blowing towards east): with the wind estimate equal to it the model replays
  // the truth within the CSV rounding bound above; without it, the model flies in the wrong air
  // mass and drifts at least by metres.
  const auto f = fly("", std::string(kManoeuvre) + "[wind]\nspeed_mps = 5.0\nfrom_deg = 270.0\n", 31.0);
  DeadReckoningOptions o;
  o.t1_s = 10.0;
  o.t2_s = 30.0;
  o.wind_estimate_N = Vec3(0.0, 5.0, 0.0);
  const DeadReckoningResult good = dead_reckon(FlightLog::read(f->csv), f->scenario, o);
  EXPECT_LT(good.max_model_horizontal_m, 1e-4);
  EXPECT_LT(std::abs(good.at_t2.model_vertical_m), 1e-6);
  o.wind_estimate_N.setZero();
  const DeadReckoningResult calm = dead_reckon(FlightLog::read(f->csv), f->scenario, o);
  EXPECT_GT(calm.at_t2.model_horizontal_m, 5.0);
}

// Sum over the rows of |second difference| h: the integral of |x''| (central differences).
double integral_abs_second_derivative(const std::vector<std::vector<double>>& axes, double h) {
  double sum = 0.0;
  for (std::size_t k = 1; k + 1 < axes[0].size(); ++k) {
    double s = 0.0;
    for (const auto& a : axes) s += std::pow((a[k + 1] - 2.0 * a[k] + a[k - 1]) / (h * h), 2);
    sum += std::sqrt(s) * h;
  }
  return sum;
}

TEST(DeadReckoning, StrapdownWithPerfectImuReproducesTheTruth) {
  // Each RK4 interval sees the samples interpolated linearly, so the velocity increment over an
  // interval is the trapezoid rule's, off by at most h^3/12 |f''| there: summed over the outage,
  // a velocity error of at most (h^2/12) integral |f''| dt, hence a position error of at most T
  // times that. The same for the rates gives an attitude error (h^2/12) integral |w''| dt, which
  // tilts gravity into the horizontal: at most g T^2 / 2 times it. f'' and w'' are measured on
  // the recorded samples (second differences of the truth's sensor columns), independently of
  // the integration. Bound = twice that sum.
  const auto f = fly("", kManoeuvre, 41.0);
  const DeadReckoningResult r = reckon(*f, 10.0, 40.0);
  const auto t = testing::read_csv(f->csv);
  std::vector<std::vector<double>> fa, wa;
  for (const char* c : {"imu_fx_mps2", "imu_fy_mps2", "imu_fz_mps2"}) {
    const auto v = t.values(c);
    fa.emplace_back(v.begin() + 1000, v.begin() + 4001);  // rows 10 s .. 40 s
  }
  for (const char* c : {"imu_p_radps", "imu_q_radps", "imu_r_radps"}) {
    const auto v = t.values(c);
    wa.emplace_back(v.begin() + 1000, v.begin() + 4001);
  }
  const double h = 0.01, T = 30.0;
  const double f2 = integral_abs_second_derivative(fa, h), w2 = integral_abs_second_derivative(wa, h);
  const double bound = 2.0 * (h * h / 12.0) * (f2 * T + kG * w2 * T * T / 2.0) + 1e-6;
  ASSERT_GT(f2, 0.0);     // the manoeuvre is not trivial
  // The bound means something (10 cm after 30 s, 750 m flown); the error itself is far below it
  // because the trapezoid errors of successive intervals alternate in sign and telescope
  // (Euler-Maclaurin), which an upper bound from |f''| cannot count on.
  EXPECT_LT(bound, 0.1);
  double worst = 0.0;
  for (const auto& e : r.series) worst = std::max({worst, e.imu_horizontal_m, std::abs(e.imu_vertical_m)});
  EXPECT_LT(worst, bound);
  std::cout << "strapdown, perfect IMU: worst error " << worst << " m, bound " << bound << " m\n";
}

TEST(DeadReckoning, PitchGyroBiasGrowsTheErrorAsGBTCubedOverSix) {
  const double b = 0.05 * kDeg;  // rad/s
  const auto f = fly("gyro_bias_degps = [0.0, 0.05, 0.0]\n", "", 41.0);
  const DeadReckoningResult r = reckon(*f, 10.0, 40.0);
  for (const auto& e : r.series) {
    const double t = e.time_s - r.start_s;
    if (t < 10.0) continue;  // the closed form is a small part of the error before that
    const double want = kG * b * t * t * t / 6.0;
    EXPECT_NEAR(e.imu_horizontal_m, want, 0.03 * want) << "t = " << t;
  }
  EXPECT_NEAR(r.at_t2.imu_horizontal_m, kG * b * 27000.0 / 6.0, 0.03 * kG * b * 27000.0 / 6.0);
}

TEST(DeadReckoning, ImuErrorGrowsWithAccelerometerNoiseAsARandomWalk) {
  // Position error per horizontal axis: sd = sigma sqrt(h) T^1.5 / sqrt(3); the horizontal error
  // (two axes) has mean sd sqrt(pi/2) (Rayleigh). Averaged over 6 seeds the mean is within a
  // factor 2 of that with overwhelming probability (Rayleigh coefficient of variation 0.52,
  // /sqrt(6) = 0.21).
  const double h = 0.01, T = 30.0;
  double previous = 0.0;
  for (double sigma : {0.02, 0.08, 0.32}) {
    double sum = 0.0;
    const int seeds = 6;
    for (int s = 1; s <= seeds; ++s) {
      const auto f = fly("seed = " + std::to_string(s) + "\naccel_noise_mps2 = [" + std::to_string(sigma) + ", " +
                             std::to_string(sigma) + ", " + std::to_string(sigma) + "]\n",
                         "", 36.0);
      sum += reckon(*f, 5.0, 35.0).at_t2.imu_horizontal_m;
    }
    const double mean = sum / seeds;
    const double want = sigma * std::sqrt(h) * std::pow(T, 1.5) / std::sqrt(3.0) * std::sqrt(3.14159265358979 / 2.0);
    EXPECT_GT(mean, previous) << "sigma " << sigma;
    EXPECT_GT(mean, want / 2.0) << "sigma " << sigma;
    EXPECT_LT(mean, want * 2.0) << "sigma " << sigma;
    previous = mean;
  }
}

TEST(DeadReckoning, ModelErrorGrowsWithGpsNoise) {
  // The flight model starts from the GPS fix: its error at t2 is at least the start position
  // error (the velocity error adds to it), so the seed-averaged error grows with the GPS noise.
  double previous = 0.0;
  for (double sigma : {0.5, 2.0, 8.0}) {
    double sum = 0.0;
    for (int s = 1; s <= 4; ++s) {
      const auto f = fly("seed = " + std::to_string(s) + "\ngps_pos_noise_m = " + std::to_string(sigma) +
                             "\ngps_vel_noise_mps = " + std::to_string(sigma / 10.0) + "\n",
                         "", 21.0);
      sum += reckon(*f, 5.0, 20.0).at_t2.model_horizontal_m;
    }
    EXPECT_GT(sum / 4.0, previous) << "sigma " << sigma;
    previous = sum / 4.0;
  }
}

std::string error_of(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const ModelError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(DeadReckoning, BadInputNamesTheFileColumnOrFlag) {
  const auto f = fly("", "", 5.0);
  const std::string csv = f->csv;
  EXPECT_NE(error_of([&] { reckon(*f, 3.0, 3.0); }).find("--outage-s"), std::string::npos);
  EXPECT_NE(error_of([&] { reckon(*f, 3.0, 2.0); }).find("expected T1 < T2"), std::string::npos);
  EXPECT_NE(error_of([&] { reckon(*f, 1.0, 9.0); }).find("outside the flight"), std::string::npos);
  EXPECT_NE(error_of([&] { reckon(*f, -1.0, 2.0); }).find("outside the flight"), std::string::npos);

  const std::string no_sensors = f->dir.write("truth_only.csv", "time_s,lat_deg,lon_deg\n0,40,-111\n1,40,-111\n");
  const std::string msg = error_of([&] { dead_reckon(FlightLog::read(no_sensors), f->scenario, {0.0, 1.0}); });
  EXPECT_NE(msg.find(no_sensors), std::string::npos) << msg;
  EXPECT_NE(msg.find("missing column(s) alt_msl_m, phi_deg"), std::string::npos) << msg;
  EXPECT_NE(msg.find("imu_fx_mps2"), std::string::npos) << msg;

  const std::string bad_cell = f->dir.write("bad.csv", "time_s,lat_deg\n0,40\n1,forty\n");
  const std::string m2 = error_of([&] { FlightLog::read(bad_cell); });
  EXPECT_NE(m2.find("bad.csv:3: key 'lat_deg': expected a finite number, got 'forty'"), std::string::npos) << m2;
  const std::string short_row = f->dir.write("short.csv", "time_s,lat_deg\n0,40\n1\n");
  EXPECT_NE(error_of([&] { FlightLog::read(short_row); }).find("short.csv:3"), std::string::npos);
  const std::string back = f->dir.write("back.csv", "time_s,lat_deg\n0,40\n0,40\n");
  EXPECT_NE(error_of([&] { FlightLog::read(back); }).find("strictly increasing"), std::string::npos);
  EXPECT_NE(error_of([&] { FlightLog::read(f->dir.file("none.csv")); }).find("cannot open"), std::string::npos);
}

}  // namespace
}  // namespace fdmkit
