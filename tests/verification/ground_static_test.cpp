// The Navion at rest on its tricycle gear. Oracles, computed here from the aircraft file's numbers:
//  - the textbook load split from moments about the CG (nose W (x_cg - x_main) / (x_nose - x_main))
//    and compression = load / stiffness, for a level aircraft;
//  - the exact statics of the pitched aircraft (vertical forces and pitching moment about the CG,
//    two equations in height and pitch solved here by Newton), which the on-ground trim must match;
//  - the creep speed of the regularised friction under a small thrust, v_eps atanh(T / sum mu N);
//  - a simulation started off the equilibrium settles and stays at rest (flat and WGS84 Earths).
#include <gtest/gtest.h>

#include <cmath>

#include "fdmkit/analysis/trim.hpp"
#include "fdmkit/io/aircraft_toml.hpp"
#include "fdmkit/sim/simulation.hpp"
#include "support/bundled_files.hpp"
#include "support/fp_traps.hpp"

namespace fdmkit {
namespace {

constexpr double kG = 9.80665;

AircraftModelPtr navion() {
  static const AircraftModelPtr m = load_aircraft(testing::source_dir() + "/aircraft/navion.toml");
  return m;
}

Environment flat_env() {
  Environment env;
  env.earth.shape = EarthShape::Flat;
  env.earth.rotating = false;
  env.earth.gravity = GravityModel::Constant;
  env.earth.constant_gravity = kG;
  return env;
}

TrimRequest on_ground(double throttle, double brake) {
  TrimRequest r;
  r.kind = TrimKind::OnGround;
  r.controls[Control::Gear] = 1.0;
  r.controls[Control::Brake] = brake;
  r.controls[Control::Throttle] = throttle;
  return r;
}

// Exact statics of a symmetric aircraft on its wheels (no thrust, no friction needed): with the
// pitch theta and the CG height h, wheel i (arm x_i, z_i from the CG) is compressed by
// d_i = -x_i sin(theta) + z_i cos(theta) - h and carries k_i d_i at the horizontal arm
// x_i cos(theta) + z_i sin(theta). Sum k_i d_i = W and sum k_i d_i arm_i = 0.
struct Statics {
  double h = 0.0, theta = 0.0;
  std::vector<double> load, compression;
};
Statics exact_statics(const AircraftModel& m, double W) {
  Statics s;
  s.h = 1.0;
  auto eval = [&](double h, double th, double& F, double& M) {
    F = M = 0.0;
    for (const auto& g : m.gear) {
      const Vec3 r = g.position_B - m.mass.cg_B;
      const double d = -r.x() * std::sin(th) + r.z() * std::cos(th) - h;
      const double n = d > 0.0 ? g.spring * d : 0.0;
      F += n;
      M += n * (r.x() * std::cos(th) + r.z() * std::sin(th));
    }
    F -= W;
  };
  for (int it = 0; it < 50; ++it) {
    double F, M, Fh, Mh, Ft, Mt;
    const double e = 1e-7;
    eval(s.h, s.theta, F, M);
    eval(s.h + e, s.theta, Fh, Mh);
    eval(s.h, s.theta + e, Ft, Mt);
    const double a = (Fh - F) / e, b = (Ft - F) / e, c = (Mh - M) / e, d = (Mt - M) / e;
    const double det = a * d - b * c;
    s.h -= (d * F - b * M) / det;
    s.theta -= (-c * F + a * M) / det;
  }
  for (const auto& g : m.gear) {
    const Vec3 r = g.position_B - m.mass.cg_B;
    const double d = -r.x() * std::sin(s.theta) + r.z() * std::cos(s.theta) - s.h;
    s.compression.push_back(d);
    s.load.push_back(g.spring * d);
  }
  return s;
}

TEST(GroundStatic, NavionStrutLoadsMatchTheMomentsAboutTheCg) {
  testing::ScopedFpTraps traps;
  const AircraftModel& m = *navion();
  ASSERT_EQ(m.gear.size(), 3u);
  const GearContact &nose = m.gear[0], &left = m.gear[1], &right = m.gear[2];
  const double W = m.mass.mass * kG;
  // Textbook split (level aircraft): moments about the CG.
  const double x_cg = m.mass.cg_B.x(), x_n = nose.position_B.x(), x_m = left.position_B.x();
  ASSERT_EQ(left.position_B.x(), right.position_B.x());
  const double n_nose = W * (x_cg - x_m) / (x_n - x_m);
  const double n_main = 0.5 * (W - n_nose);

  const TrimResult t = solve_trim(m, flat_env(), on_ground(0.0, 1.0));
  ASSERT_TRUE(t.converged) << t.reason;
  for (const auto& r : t.residuals) EXPECT_LT(std::abs(r.value), 1e-8) << r.name;
  ASSERT_EQ(t.gear.size(), 3u);
  // Textbook (level) values to 1 %: the static pitch of a fraction of a degree moves the arms.
  EXPECT_NEAR(t.gear[0].normal_n, n_nose, 0.01 * n_nose);
  EXPECT_NEAR(t.gear[1].normal_n, n_main, 0.01 * n_main);
  EXPECT_NEAR(t.gear[2].normal_n, n_main, 0.01 * n_main);
  EXPECT_NEAR(t.gear[0].compression_m, n_nose / nose.spring, 0.01 * n_nose / nose.spring);
  EXPECT_NEAR(t.gear[1].compression_m, n_main / left.spring, 0.01 * n_main / left.spring);
  // Exact statics of the pitched aircraft.
  const Statics s = exact_statics(m, W);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(t.gear[i].normal_n, s.load[i], 1e-6 * W) << i;
    EXPECT_NEAR(t.gear[i].compression_m, s.compression[i], 1e-9) << i;
  }
  EXPECT_NEAR(t.height_agl_m, s.h, 1e-9);
  EXPECT_NEAR(t.theta_rad, s.theta, 1e-8);
  EXPECT_NEAR(t.phi_rad, 0.0, 1e-9);
  EXPECT_NEAR(t.creep_speed_mps, 0.0, 1e-9);
  EXPECT_NEAR(t.gear[0].normal_n + t.gear[1].normal_n + t.gear[2].normal_n, W, 1e-6 * W);
  std::printf("Navion static loads: nose %.1f N (hand %.1f), mains %.1f / %.1f N (hand %.1f); compression nose "
              "%.4f m (hand %.4f), mains %.4f m (hand %.4f); theta %.4f deg, CG %.4f m above the ground\n",
              t.gear[0].normal_n, n_nose, t.gear[1].normal_n, t.gear[2].normal_n, n_main, t.gear[0].compression_m,
              n_nose / nose.spring, t.gear[1].compression_m, n_main / left.spring, t.theta_rad * 57.29577951308232,
              t.height_agl_m);
}

// Sum of mu_i N_i over the contact points with the brakes fully on, from the hand load split.
double braking_grip(const AircraftModel& m, double W) {
  const double x_n = m.gear[0].position_B.x(), x_m = m.gear[1].position_B.x(), x_cg = m.mass.cg_B.x();
  const double n_nose = W * (x_cg - x_m) / (x_n - x_m);
  return m.gear[0].rolling_friction * n_nose + m.gear[1].brake_friction * 0.5 * (W - n_nose) +
         m.gear[2].brake_friction * 0.5 * (W - n_nose);
}

TEST(GroundStatic, ThrustOnTheBrakesCreepsAtTheRegularisedFrictionSpeed) {
  testing::ScopedFpTraps traps;
  const AircraftModel& m = *navion();
  const double W = m.mass.mass * kG, throttle = 0.03;
  const TrimResult t = solve_trim(m, flat_env(), on_ground(throttle, 1.0));
  ASSERT_TRUE(t.converged) << t.reason;
  for (const auto& r : t.residuals) EXPECT_LT(std::abs(r.value), 1e-8) << r.name;
  const double T = throttle * m.engines.at(0).max_thrust;
  const double creep = m.gear[0].friction_speed * std::atanh(T / braking_grip(m, W));
  // The thrust moment moves a little load between the nose and the mains (0.3 %): 2 % on the creep.
  EXPECT_NEAR(t.creep_speed_mps, creep, 0.02 * creep);
  EXPECT_LT(t.creep_speed_mps, 1e-3);
  std::printf("creep on the brakes at 3 %% thrust: %.3e m/s (closed form %.3e m/s)\n", t.creep_speed_mps, creep);
}

// Starts 2 cm above the trimmed height rolling at 0.5 m/s, brakes on, 3 % ("idle") thrust.
void expect_settles_at_rest(const Environment& env, double ground, double lat, double lon) {
  const AircraftModelPtr model = navion();
  TrimRequest req = on_ground(0.03, 1.0);
  req.lat_rad = lat;
  req.lon_rad = lon;
  Environment e = env;
  e.ground_alt_msl = ground;
  const TrimResult t = solve_trim(*model, e, req);
  ASSERT_TRUE(t.converged) << t.reason;
  Scenario s;
  s.aircraft = model;
  s.env = e;
  s.ground_alt_msl = ground;
  s.initial = t.initial;
  s.initial.position.alt += 0.02;
  s.initial.v_EB_N = Vec3(0.5, 0.0, 0.0);
  s.base_controls = req.controls;
  s.dt = 0.005;
  s.integrator = IntegratorKind::RK4;
  Simulation sim(s);
  double max_compression = 0.0;
  while (sim.time() < 10.0 - 1e-9) {
    ASSERT_EQ(sim.step(), StepStatus::Ok);
    const Evaluation ev = sim.evaluate_now();
    for (int i = 0; i < 3; ++i) {
      ASSERT_TRUE(std::isfinite(ev.gear.normal[i]));
      max_compression = std::max(max_compression, ev.gear.compression[i]);
    }
  }
  const Evaluation ev = sim.evaluate_now();
  EXPECT_LT(ev.v_EB_N.norm(), 1e-3);
  EXPECT_NEAR(ev.geodetic.alt - ground, t.height_agl_m, 1e-4);
  EXPECT_LT(max_compression, 0.2);  // 8 cm static; the 2 cm drop adds a few
  EXPECT_EQ(ev.gear.on_ground, 3);
}

TEST(GroundStatic, StaysAtRestOnAFlatEarth) {
  testing::ScopedFpTraps traps;
  expect_settles_at_rest(flat_env(), 0.0, 0.0, 0.0);
}

TEST(GroundStatic, StaysAtRestOnTheRotatingWgs84Earth) {
  testing::ScopedFpTraps traps;
  Environment env;  // WGS84, J2, rotating
  expect_settles_at_rest(env, 350.0, 0.7, -1.2);
}

TEST(GroundStatic, OnGroundTrimSaysWhyItFails) {
  const AircraftModel& m = *navion();
  // Gear up.
  TrimRequest r = on_ground(0.0, 1.0);
  r.controls[Control::Gear] = 0.0;
  TrimResult t = solve_trim(m, flat_env(), r);
  EXPECT_FALSE(t.converged);
  EXPECT_EQ(t.failure, TrimFailure::NotSupported);
  EXPECT_NE(t.reason.find("no landing gear is down"), std::string::npos) << t.reason;
  // Full thrust with the brakes off: rolling friction (0.02 W = 245 N) cannot hold 2277 N.
  t = solve_trim(m, flat_env(), on_ground(1.0, 0.0));
  EXPECT_FALSE(t.converged);
  EXPECT_EQ(t.failure, TrimFailure::ThrustExcessive);
  EXPECT_NE(t.reason.find("the brakes cannot hold the aircraft"), std::string::npos) << t.reason;
}

}  // namespace
}  // namespace fdmkit
