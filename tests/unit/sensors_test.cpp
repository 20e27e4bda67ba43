// The sensor models against their definitions: sample statistics of the noise within their
// confidence intervals around the configured sigma and bias, the random walk's variance growing
// as sigma^2 t, the GPS holding its fixes between its own sample times, the specific force of a
// known acceleration, and the streams reproducing from the seed.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fdmkit/nav/sensor_suite.hpp"

namespace fdmkit {
namespace {

struct Stats {
  double mean = 0.0, sd = 0.0;
};
Stats stats(const std::vector<double>& v) {
  Stats s;
  for (double x : v) s.mean += x;
  s.mean /= static_cast<double>(v.size());
  for (double x : v) s.sd += (x - s.mean) * (x - s.mean);
  s.sd = std::sqrt(s.sd / static_cast<double>(v.size() - 1));
  return s;
}

// Sample mean within 4 standard errors of mu; sample sd within 4 of its standard errors of sigma
// (for Gaussian samples, se(sd) = sigma / sqrt(2 (N - 1))).
void expect_gaussian(const std::vector<double>& v, double mu, double sigma, const char* what) {
  const Stats s = stats(v);
  const double n = static_cast<double>(v.size());
  EXPECT_NEAR(s.mean, mu, 4.0 * sigma / std::sqrt(n)) << what;
  EXPECT_NEAR(s.sd, sigma, 4.0 * sigma / std::sqrt(2.0 * (n - 1.0))) << what;
}

TEST(Imu, WhiteNoiseAndBiasStatisticsPerAxis) {
  ImuSpec spec;
  spec.gyro_bias = Vec3(0.01, -0.02, 0.005);
  spec.gyro_noise = Vec3(0.002, 0.004, 0.001);
  spec.accel_bias = Vec3(0.1, -0.05, 0.2);
  spec.accel_noise = Vec3(0.03, 0.06, 0.01);
  Imu imu(spec, NormalStream::from_seed(3));
  const ImuSample truth{Vec3(1.0, -2.0, -9.8), Vec3(0.1, 0.0, -0.3)};
  const int n = 20000;
  std::vector<std::vector<double>> g(3), a(3);
  for (int k = 0; k < n; ++k) {
    const ImuSample m = imu.measure(truth, 0.01);
    for (int i = 0; i < 3; ++i) {
      g[i].push_back(m.w_IB_B[i]);
      a[i].push_back(m.f_B[i]);
    }
  }
  for (int i = 0; i < 3; ++i) {
    expect_gaussian(g[i], truth.w_IB_B[i] + spec.gyro_bias[i], spec.gyro_noise[i], "gyro");
    expect_gaussian(a[i], truth.f_B[i] + spec.accel_bias[i], spec.accel_noise[i], "accel");
  }
  // Axes are independent: the sample correlation of two axes is within 4/sqrt(N) of zero.
  const Stats sx = stats(a[0]), sy = stats(a[1]);
  double cov = 0.0;
  for (int k = 0; k < n; ++k) cov += (a[0][k] - sx.mean) * (a[1][k] - sy.mean);
  EXPECT_LT(std::abs(cov / (n - 1) / (sx.sd * sy.sd)), 4.0 / std::sqrt(double(n)));
}

TEST(Imu, BiasRandomWalkVarianceGrowsLinearlyInTime) {
  // Var(walk(T)) = sigma_w^2 T; over M independent IMUs the sample variance has a relative
  // standard error sqrt(2 / (M - 1)).
  ImuSpec spec;
  spec.gyro_bias_walk = Vec3::Constant(0.001);  // rad/s per sqrt(s)
  const int m = 2000, steps = 100;
  const double dt = 0.1, T = steps * dt;
  std::vector<double> end;
  for (int j = 0; j < m; ++j) {
    Imu imu(spec, NormalStream::from_seed(11, static_cast<std::uint64_t>(j)));
    ImuSample last;
    for (int k = 0; k < steps; ++k) last = imu.measure(ImuSample{}, dt);
    end.push_back(last.w_IB_B.x());
  }
  const Stats s = stats(end);
  const double want = 0.001 * 0.001 * T;
  EXPECT_NEAR(s.sd * s.sd / want, 1.0, 4.0 * std::sqrt(2.0 / (m - 1)));
  EXPECT_NEAR(s.mean, 0.0, 4.0 * std::sqrt(want / m));
}

TEST(Imu, TruthIsSpecificForceInBodyAxesAndInertialRate) {
  // Level attitude rolled 90 deg right: body y points down. At rest in I with gravitation g down,
  // the accelerometers read -g along down = -g along body y.
  State x;
  x.w_IB_B() = Vec3(0.1, 0.2, 0.3);
  Evaluation ev;
  ev.R_IB = rot_x(std::acos(0.0));
  ev.gravitation_I = Vec3(0.0, 0.0, 9.81);
  ev.a_IB_I = Vec3(2.0, 0.0, 0.0);  // plus 2 m/s^2 north = body x
  const ImuSample t = imu_truth(x, ev);
  EXPECT_NEAR(t.f_B.x(), 2.0, 1e-12);
  EXPECT_NEAR(t.f_B.y(), -9.81, 1e-12);
  EXPECT_NEAR(t.f_B.z(), 0.0, 1e-12);
  EXPECT_EQ(t.w_IB_B, Vec3(0.1, 0.2, 0.3));
}

TEST(Gps, FixesAtItsRateHeldBetweenAndNoiseStatistics) {
  GpsSpec spec;
  spec.rate_hz = 5.0;
  spec.horizontal_noise = 2.0;
  spec.vertical_noise = 4.0;
  spec.velocity_noise = 0.1;
  Gps gps(spec, NormalStream::from_seed(5));
  EarthModel flat;
  flat.shape = EarthShape::Flat;
  flat.rotating = false;
  flat.gravity = GravityModel::Constant;
  State x;
  Evaluation ev;
  ev.v_EB_N = Vec3(25.0, 1.0, 0.0);
  std::vector<double> n, d, vn;
  double last_fix = -1.0;
  int fixes = 0;
  for (int k = 0; k <= 50000; ++k) {  // 100 Hz rows over 500 s
    const double t = k * 0.01;
    x.r_I() = Vec3(25.0 * t, t, -300.0);
    const GpsFix& f = gps.update(flat, x, ev, t);
    if (f.time_s != last_fix) {
      ++fixes;
      last_fix = f.time_s;
      EXPECT_NEAR(std::fmod(f.time_s + 1e-9, 0.2), 0.0, 1e-6) << "fix off the 5 Hz grid at " << f.time_s;
      const Vec3 r = flat.position_I(f.position, t);
      n.push_back(r.x() - x.r_I().x());
      d.push_back(r.z() - x.r_I().z());
      vn.push_back(f.v_EB_N.x());
    }
    EXPECT_LE(t - f.time_s, 0.2 + 1e-9);
  }
  EXPECT_EQ(fixes, 2501);
  expect_gaussian(n, 0.0, 2.0, "north");
  expect_gaussian(d, 0.0, 4.0, "down");
  expect_gaussian(vn, 25.0, 0.1, "v_north");
}

TEST(AirData, BiasAndNoiseStatistics) {
  AirDataSpec spec;
  spec.tas_bias = 0.5;
  spec.tas_noise = 0.3;
  spec.baro_alt_bias = -2.0;
  spec.baro_alt_noise = 1.5;
  AirDataSensor adc(spec, NormalStream::from_seed(9));
  Evaluation ev;
  ev.air.tas = 25.0;
  ev.geodetic.alt = 300.0;
  std::vector<double> tas, alt, alpha;
  for (int k = 0; k < 20000; ++k) {
    const AirDataSample s = adc.measure(ev);
    tas.push_back(s.tas_mps);
    alt.push_back(s.baro_alt_m);
    alpha.push_back(s.alpha_rad);
  }
  expect_gaussian(tas, 25.5, 0.3, "tas");
  expect_gaussian(alt, 298.0, 1.5, "baro");
  EXPECT_EQ(stats(alpha).sd, 0.0);  // no alpha noise configured
}

TEST(SensorSuite, ReproducesFromTheSeedAndDiffersAcrossSeeds) {
  SensorSpec spec;
  spec.imu.gyro_noise = Vec3::Constant(0.01);
  spec.gps.horizontal_noise = 1.0;
  spec.air_data.tas_noise = 0.2;
  EarthModel flat;
  flat.shape = EarthShape::Flat;
  flat.rotating = false;
  State x;
  Evaluation ev;
  auto run = [&](std::uint64_t seed) {
    spec.seed = seed;
    SensorSuite s(spec);
    std::vector<double> all;
    double row[SensorSuite::kColumns];
    for (int k = 0; k < 50; ++k) {
      s.sample(flat, x, ev, k * 0.1, row);
      all.insert(all.end(), row, row + SensorSuite::kColumns);
    }
    return all;
  };
  EXPECT_EQ(run(7), run(7));
  EXPECT_NE(run(7), run(8));
  SensorSuite restarted(spec);
  double a[SensorSuite::kColumns], b[SensorSuite::kColumns];
  restarted.sample(flat, x, ev, 0.0, a);
  restarted.restart();
  restarted.sample(flat, x, ev, 0.0, b);
  for (std::size_t i = 0; i < SensorSuite::kColumns; ++i) EXPECT_EQ(a[i], b[i]);
  EXPECT_EQ(SensorSuite::column_names().front(), "imu_fx_mps2");
}

}  // namespace
}  // namespace fdmkit
