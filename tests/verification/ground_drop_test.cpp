// Drop tests of a body that has nothing but landing gear (no aerodynamics, no thrust, no
// friction), on a flat Earth with constant gravity. Oracles:
//  - undamped: the mechanical energy m g h + m v^2 / 2 + k d^2 / 2 is conserved, the body rebounds
//    to its release height, and each contact lasts (pi + 2 asin(d_s / A)) / omega, the closed form
//    of a linear spring under gravity (omega^2 = k / m, static deflection d_s = m g / k, amplitude
//    A = sqrt(d_s^2 + (v_0 / omega)^2) with v_0 the touchdown speed);
//  - damped: that energy never increases (dE/dt = -c v^2 while the damper pushes, -k d v while the
//    ground has let go and the strut extends).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fdmkit/sim/simulation.hpp"
#include "support/fp_traps.hpp"

namespace fdmkit {
namespace {

constexpr double kMass = 200.0, kG = 9.80665, kSpring = 40000.0, kLeg = 0.5, kDrop = 1.0;

// Four legs at the corners of a square under the CG: the load stays symmetric, so the motion is
// pure heave and the closed forms of one spring of stiffness 4 k apply.
AircraftModelPtr gear_only(double damping) {
  auto m = std::make_shared<AircraftModel>();
  m->name = "gear only";
  m->mass.mass = kMass;
  m->mass.inertia_B = Vec3(50.0, 60.0, 100.0).asDiagonal();
  m->mass.inertia_inv_B = m->mass.inertia_B.inverse();
  m->reference.area = 1.0;
  for (const auto& [x, y] : {std::pair{1.0, 1.0}, std::pair{1.0, -1.0}, std::pair{-1.0, 1.0}, std::pair{-1.0, -1.0}}) {
    GearContact g;
    g.name = "leg";
    g.position_B = Vec3(x, y, kLeg);
    g.spring = kSpring / 4.0;
    g.damping = g.rebound_damping = damping / 4.0;
    g.static_friction = g.rolling_friction = 0.0;
    m->gear.push_back(g);
  }
  return m;
}

Scenario drop(AircraftModelPtr m, double dt) {
  Scenario s;
  s.aircraft = std::move(m);
  s.env.earth.shape = EarthShape::Flat;
  s.env.earth.rotating = false;
  s.env.earth.gravity = GravityModel::Constant;
  s.env.earth.constant_gravity = kG;
  s.initial.position = {0.0, 0.0, kLeg + kDrop};  // the feet kDrop above the ground
  s.dt = dt;
  s.integrator = IntegratorKind::RK4;
  return s;
}

double energy(const Simulation& sim) {
  const double h = -sim.state().r_I().z();  // flat Earth: z is down from the origin at altitude 0
  const Vec3 v = sim.state().v_IB_I();
  const double d = std::max(0.0, kLeg - h);
  return kMass * kG * h + 0.5 * kMass * v.squaredNorm() + 0.5 * kSpring * d * d;
}

struct Bounce {
  double energy_error = 0.0;  // max |E - E0| / E0 over the bounce
  double apex = -1e9, contact = 0.0;
  bool past_apex = false;
};

Bounce undamped_bounce(double dt) {
  Simulation sim(drop(gear_only(0.0), dt));
  const double e0 = energy(sim);
  Bounce b;
  double t_down = -1.0, t_up = -1.0;
  bool was_on = false;
  while (sim.time() < 1.3) {  // one bounce: fall 0.45 s, contact ~0.24 s, rise 0.45 s (apex ~1.15 s)
    EXPECT_EQ(sim.step(), StepStatus::Ok);
    b.energy_error = std::max(b.energy_error, std::abs(energy(sim) - e0) / e0);
    const bool on = sim.evaluate_now().gear.on_ground > 0;
    // Touchdown and lift-off times, interpolated inside the step from the foot height.
    const double h = -sim.state().r_I().z(), vz = -sim.state().v_IB_I().z();
    if (on && !was_on) t_down = sim.time() - (kLeg - h) / -vz;
    if (!on && was_on) t_up = sim.time() - (h - kLeg) / vz;
    was_on = on;
    if (t_up > 0.0) {
      b.past_apex = vz < 0.0;
      b.apex = std::max(b.apex, h);
    }
  }
  b.contact = t_up - t_down;
  return b;
}

TEST(GroundDrop, UndampedBounceConservesEnergyAndReturnsToTheReleaseHeight) {
  testing::ScopedFpTraps traps;
  const double omega = std::sqrt(kSpring / kMass), d_s = kMass * kG / kSpring;
  const double v0 = std::sqrt(2.0 * kG * kDrop);
  const double contact = (std::numbers::pi + 2.0 * std::asin(d_s / std::hypot(d_s, v0 / omega))) / omega;
  const Bounce b = undamped_bounce(0.001), fine = undamped_bounce(0.0005);
  EXPECT_TRUE(b.past_apex);
  // The energy error is the integrator's: small, and smaller with a smaller step. (Where the
  // spring starts and stops pushing the force has a kink; a step across it is only O(dt^2)
  // accurate, with a constant that depends on where in the step the kink falls, so the error
  // shrinks with dt but not at a fixed rate.)
  EXPECT_LT(b.energy_error, 1e-5);
  EXPECT_LT(fine.energy_error, b.energy_error);
  EXPECT_NEAR(b.apex, kLeg + kDrop, 1e-5);
  EXPECT_NEAR(fine.apex, kLeg + kDrop, 1e-5);
  EXPECT_NEAR(b.contact, contact, 1e-4);
  std::printf("undamped drop: energy error %.2e of E0 (dt 1 ms), %.2e (0.5 ms); rebound to %.7f m (release %.1f m); "
              "contact %.5f s (closed form %.5f s)\n",
              b.energy_error, fine.energy_error, b.apex, kLeg + kDrop, b.contact, contact);
}

TEST(GroundDrop, DampedDropLosesEnergyMonotonically) {
  testing::ScopedFpTraps traps;
  // 30 % of critical damping for the whole body.
  const double c = 0.3 * 2.0 * std::sqrt(kSpring * kMass);
  Simulation sim(drop(gear_only(c), 0.001));
  double e_prev = energy(sim);
  const double e0 = e_prev;
  int increases = 0;
  double worst = 0.0;
  while (sim.time() < 4.0) {
    ASSERT_EQ(sim.step(), StepStatus::Ok);
    const double e = energy(sim);
    if (e > e_prev) {
      ++increases;
      worst = std::max(worst, e - e_prev);
    }
    e_prev = e;
  }
  // Increases may only be the integrator's rounding (RK4 error at the damper's switch-on).
  EXPECT_LT(worst, 1e-9 * e0) << increases << " increases";
  // At rest on the static deflection at the end: the energy of that state.
  const double d_s = kMass * kG / kSpring, h_s = kLeg - d_s;
  EXPECT_NEAR(e_prev, kMass * kG * h_s + 0.5 * kSpring * d_s * d_s, 1e-3 * e0);
  EXPECT_NEAR(-sim.state().r_I().z(), h_s, 1e-5);
}

}  // namespace
}  // namespace fdmkit
