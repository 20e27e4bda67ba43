// The Navion's takeoff and landing scenarios (scenarios/navion_takeoff.toml, navion_landing.toml).
// Oracles, computed here from the textbook data the aircraft file is built on (Nelson's Navion:
// W = 2750 lb, S = 184 ft^2, CL0 = W / (q0 S) and CD0 = -X_u m u0 / (2 q0 S) at the reference
// condition u0 = 176 ft/s, sea level) and the file's engine and tyre numbers:
//  - ground roll against the textbook estimate s = V_LOF^2 / (2 a) with the mean acceleration a
//    taken at 0.7 V_LOF: a = (T - D - mu (W - L)) / m (Anderson, Aircraft Performance and Design,
//    6.7), within 15 % (the estimate ignores the rotation);
//  - braking distance (from full brakes to rest) against s = V_B^2 / (2 a), a at 0.7 V_B, with the
//    brakes on the mains only and the load moved to the nose wheel by the deceleration (moments
//    about the CG: N_main = (W - L)(b_n - h mu_r) / (b_n + b_m + h (mu_b - mu_r)),
//    a = (D + mu_b N_main + mu_r (W - L - N_main)) / m), within 15 %;
//  - no wheel sinks through the ground (compression bounded, forces finite), the aircraft climbs
//    away after liftoff, and after the landing it comes to rest and stays there.
#include <gtest/gtest.h>

#include <cmath>

#include "fdmkit/analysis/prepare.hpp"
#include "fdmkit/io/scenario_toml.hpp"
#include "fdmkit/math/units.hpp"
#include "fdmkit/sim/simulation.hpp"
#include "support/bundled_files.hpp"

namespace fdmkit {
namespace {

// Nelson's Navion (../shared/reference/aircraft/navion.md): W = 2750 lb, S = 184 ft^2, X_u = -0.0451 /s
// at u0 = 176 ft/s, rho0 = 0.0023769 slug/ft^3; the file's mass is W / 32.2 ft/s^2 = 85.40373 slug.
constexpr double kFt = 0.3048, kLbf = 4.4482216152605, kSlug = 14.593902937206364;
const double kS = 184.0 * kFt * kFt;
const double kU0 = 176.0 * kFt;
const double kRho = 1.225;  // US 1976 sea level, the scenarios' runway
const double kMass = 85.40373 * kSlug;
const double kWeight = kMass * 9.80665;
const double kQ0S = 0.5 * 0.0023769 * 176.0 * 176.0 * 184.0;           // lbf
const double kCL0 = 2750.0 / kQ0S;                                      // 0.41
const double kCD0 = 0.0451 * 85.40373 * 176.0 / (2.0 * kQ0S);          // 0.05
const double kThrust = 512.0 * kLbf;                                     // the file's engine

struct Track {
  double t_liftoff = -1, x_liftoff = 0, v_liftoff = 0;
  double t_touchdown = -1, x_touchdown = 0, v_touchdown = 0, sink_touchdown = 0;
  double t_stop = -1, x_stop = 0;
  double t_brakes = -1, x_brakes = 0, v_brakes = 0;
  double max_compression = 0, max_normal = 0;
  double alt_end = 0, climb_end = 0, speed_end = 0;
  bool finite = true;
};

Track fly(const std::string& name, double ground) {
  const Scenario s = prepare(load_scenario(testing::source_dir() + "/scenarios/" + name));
  Simulation sim(s);
  Track tr;
  bool was_on = sim.evaluate_now().gear.on_ground > 0;
  while (sim.time() < s.duration - 1e-9) {
    if (sim.step() != StepStatus::Ok) {
      tr.finite = false;
      break;
    }
    const Evaluation ev = sim.evaluate_now();
    const bool on = ev.gear.on_ground > 0;
    const double x = sim.state().r_I().x(), v = ev.v_EB_N.norm();
    for (std::size_t i = 0; i < ev.gear.normal.size(); ++i) {
      if (!std::isfinite(ev.gear.normal[i])) tr.finite = false;
      tr.max_compression = std::max(tr.max_compression, ev.gear.compression[i]);
      tr.max_normal = std::max(tr.max_normal, ev.gear.normal[i]);
    }
    if (was_on && !on && tr.t_liftoff < 0) {
      tr.t_liftoff = sim.time();
      tr.x_liftoff = x;
      tr.v_liftoff = v;
    }
    if (!was_on && on && tr.t_touchdown < 0) {
      tr.t_touchdown = sim.time();
      tr.x_touchdown = x;
      tr.v_touchdown = v;
      tr.sink_touchdown = ev.v_EB_N.z();
    }
    if (tr.t_brakes < 0 && sim.controls()[Control::Brake] >= 1.0) {
      tr.t_brakes = sim.time();
      tr.x_brakes = x;
      tr.v_brakes = v;
    }
    if (tr.t_touchdown > 0 && tr.t_stop < 0 && v < 0.01) {
      tr.t_stop = sim.time();
      tr.x_stop = x;
    }
    was_on = on;
    tr.alt_end = ev.geodetic.alt - ground;
    tr.climb_end = -ev.v_EB_N.z();
    tr.speed_end = v;
  }
  return tr;
}

// Lift and drag at the ground attitude (the data's alpha = 0 axis is level on the gear).
double lift(double V) { return 0.5 * kRho * V * V * kS * kCL0; }
double drag(double V) { return 0.5 * kRho * V * V * kS * kCD0; }

TEST(GroundTakeoffLanding, TakeoffRollMatchesTheTextbookEstimate) {
  const Track tr = fly("navion_takeoff.toml", 0.0);
  ASSERT_TRUE(tr.finite);
  ASSERT_GT(tr.t_liftoff, 0.0) << "no liftoff";
  const double mu = 0.02;  // the file's rolling friction
  const double V = 0.7 * tr.v_liftoff;
  const double a = (kThrust - drag(V) - mu * (kWeight - lift(V))) / kMass;
  const double estimate = tr.v_liftoff * tr.v_liftoff / (2.0 * a);
  std::printf("takeoff: liftoff at %.2f s, %.2f m/s, ground roll %.1f m (estimate %.1f m, a = %.3f m/s^2); "
              "max compression %.4f m, max strut load %.0f N; at the end %.1f m up, climbing %.2f m/s\n",
              tr.t_liftoff, tr.v_liftoff, tr.x_liftoff, estimate, a, tr.max_compression, tr.max_normal, tr.alt_end,
              tr.climb_end);
  EXPECT_NEAR(tr.x_liftoff, estimate, 0.15 * estimate);
  // Lifts off once rotated: below the speed at which the unrotated wing (CL0) carries the weight.
  EXPECT_LT(tr.v_liftoff, kU0);
  EXPECT_LT(tr.max_compression, 0.25);
  EXPECT_GT(tr.alt_end, 15.0);
  EXPECT_GT(tr.climb_end, 0.5);
}

TEST(GroundTakeoffLanding, LandingComesToRestOnTheRunway) {
  const Track tr = fly("navion_landing.toml", 0.0);
  ASSERT_TRUE(tr.finite);
  ASSERT_GT(tr.t_touchdown, 0.0) << "no touchdown";
  ASSERT_GT(tr.t_brakes, tr.t_touchdown) << "brakes before touchdown";
  ASSERT_GT(tr.t_stop, 0.0) << "did not stop";
  // The file's gear: nose 1.80 m ahead of the CG, mains 0.35 m behind, contact points 1.25 m
  // below it, less the static compression (about 8 cm).
  const AircraftModelPtr m = prepare(load_scenario(testing::source_dir() + "/scenarios/navion_landing.toml")).aircraft;
  const double b_n = m->gear[0].position_B.x(), b_m = -m->gear[1].position_B.x();
  const double k_sum = m->gear[0].spring + m->gear[1].spring + m->gear[2].spring;
  const double h = m->gear[1].position_B.z() - kWeight / k_sum;
  const double mu_b = m->gear[1].brake_friction, mu_r = m->gear[0].rolling_friction;
  const double V = 0.7 * tr.v_brakes;
  const double w = kWeight - lift(V);
  const double n_main = w * (b_n - h * mu_r) / (b_n + b_m + h * (mu_b - mu_r));
  const double a = (drag(V) + mu_b * n_main + mu_r * (w - n_main)) / kMass;
  const double estimate = tr.v_brakes * tr.v_brakes / (2.0 * a);
  const double braking = tr.x_stop - tr.x_brakes;
  std::printf("landing: touchdown at %.2f s, %.2f m/s, sink %.2f m/s; brakes full at %.2f s, %.2f m/s; stopped at "
              "%.2f s: braking distance %.1f m (estimate %.1f m, a = %.2f m/s^2), roll from touchdown %.1f m; "
              "max compression %.4f m, max strut load %.0f N; speed at the end %.2e m/s\n",
              tr.t_touchdown, tr.v_touchdown, tr.sink_touchdown, tr.t_brakes, tr.v_brakes, tr.t_stop, braking,
              estimate, a, tr.x_stop - tr.x_touchdown, tr.max_compression, tr.max_normal, tr.speed_end);
  EXPECT_NEAR(braking, estimate, 0.15 * estimate);
  EXPECT_GT(tr.sink_touchdown, 0.0);
  EXPECT_LT(tr.max_compression, 0.3);
  EXPECT_LT(tr.speed_end, 1e-3);  // at rest, and staying there
  EXPECT_LT(std::abs(tr.climb_end), 1e-3);
}

}  // namespace
}  // namespace fdmkit
