// Physical edge cases, handled by design and checked under floating-point traps (a NaN, a division
// by zero or an overflow stops the test where it is born), with every bundled aircraft:
// zero airspeed (at rest, dropped from rest, drifting with the wind), alpha at +-180 deg and beta
// at +-90 deg, vertical flight through theta = +-90 deg, ground impact, zero span and chord, and
// tables of one breakpoint. Oracles: closed forms (free fall, rigid rotation about a principal
// axis, linear interpolation) and exact zeros where a product has a zero factor.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "fdmkit/dynamics/derivatives.hpp"
#include "fdmkit/dynamics/substates.hpp"
#include "fdmkit/io/aircraft_toml.hpp"
#include "fdmkit/io/error.hpp"
#include "fdmkit/io/scenario_toml.hpp"
#include "fdmkit/math/units.hpp"
#include "fdmkit/run/run.hpp"
#include "fdmkit/sim/simulation.hpp"
#include "support/bundled_files.hpp"
#include "support/csv_table.hpp"
#include "support/fp_traps.hpp"

namespace fdmkit {
namespace {

using testing::bundled_aircraft;
using testing::read_text;
using testing::ScopedFpTraps;
using units::kDegToRad;
using units::kPi;

constexpr double kG = 9.80665;

AircraftModelPtr compile_text(const std::string& text, const std::string& label) {
  return compile_aircraft(toml::parse(text, label), label);
}

Scenario flat_scenario(AircraftModelPtr m) {
  Scenario s;
  s.aircraft = std::move(m);
  s.env.earth.shape = EarthShape::Flat;
  s.env.earth.rotating = false;
  s.env.earth.gravity = GravityModel::Constant;
  s.env.earth.constant_gravity = kG;
  s.dt = 0.01;
  s.duration = 10.0;
  s.integrator = IntegratorKind::RK4;
  s.initial.position = {0.0, 0.0, 1000.0};
  return s;
}

// Velocity of the air relative to the body for an alpha and beta (the usual definition).
Vec3 v_body(double tas, double alpha, double beta) {
  return {tas * std::cos(alpha) * std::cos(beta), tas * std::sin(beta), tas * std::sin(alpha) * std::cos(beta)};
}

// A flat-Earth state at 1000 m with the given attitude, body velocity and body rates.
State flying_state(const EulerAngles& att, const Vec3& v_B, const Vec3& w_B) {
  EarthModel earth;
  earth.shape = EarthShape::Flat;
  earth.rotating = false;
  InitialCondition ic;
  ic.position = {0.0, 0.0, 1000.0};
  ic.attitude_N = att;
  ic.v_EB_N = quat_from_euler(att).toRotationMatrix() * v_B;
  ic.w_B = w_B;
  return initial_state(earth, ic);
}

bool finite(const Vec3& v) { return v.allFinite(); }

void expect_finite(const Evaluation& ev, const std::string& what) {
  EXPECT_TRUE(std::isfinite(ev.air.tas) && std::isfinite(ev.air.alpha) && std::isfinite(ev.air.beta) &&
              std::isfinite(ev.air.qbar) && std::isfinite(ev.air.mach))
      << what;
  EXPECT_TRUE(finite(ev.f_aero_B) && finite(ev.m_aero_B) && finite(ev.f_thrust_B) && finite(ev.m_thrust_B))
      << what;
  EXPECT_TRUE(finite(ev.a_IB_I) && finite(ev.w_dot_B)) << what;
  for (double c : ev.coefficients) EXPECT_TRUE(std::isfinite(c)) << what;
}

// Steps a simulation, checking after every step that the state and the Euler outputs are finite.
StepStatus run_checked(Simulation& sim, double until_s, const std::string& what) {
  while (sim.time() < until_s - 0.5 * sim.dt()) {
    const StepStatus st = sim.step();
    if (st != StepStatus::Ok) return st;
    const Evaluation ev = sim.evaluate_now();
    const EulerAngles e = euler_from_rotation(ev.R_IN.transpose() * ev.R_IB);
    if (!(std::isfinite(e.phi) && std::isfinite(e.theta) && std::isfinite(e.psi))) {
      ADD_FAILURE() << what << ": non-finite Euler angles at t = " << sim.time();
      return StepStatus::NonFiniteState;
    }
  }
  return StepStatus::Ok;
}

// ---- zero airspeed ----

TEST(EdgeCases, AtRestTheAirExertsNothingAndGravityAlonePulls) {
  ScopedFpTraps traps;
  for (const auto& path : bundled_aircraft()) {
    const auto m = load_aircraft(path);
    const Environment env = flat_scenario(m).env;
    for (const EulerAngles att : {EulerAngles{0, 0, 0}, EulerAngles{0.3, -1.2, 2.0}, EulerAngles{kPi, 0.5 * kPi, 0}}) {
      for (double throttle : {0.0, 1.0}) {
        Controls u{};
        u[Control::Throttle] = throttle;
        // Spinning at zero airspeed: the rate terms p b/(2V) must not divide by zero.
        for (const Vec3& w : {Vec3(0, 0, 0), Vec3(1.0, -0.5, 2.0)}) {
          State x = flying_state(att, Vec3::Zero(), w);
          initialize_substates(*m, x);  // tanks at their initial fuel: the model's mass
          Workspace ws;
          Evaluation ev;
          evaluate(*m, env, x, u, 0.0, ws, ev);
          expect_finite(ev, path);
          EXPECT_EQ(ev.air.tas, 0.0);
          EXPECT_EQ(ev.air.qbar, 0.0);
          EXPECT_EQ(ev.air.alpha, 0.0);  // zero by definition at rest
          EXPECT_EQ(ev.air.beta, 0.0);
          EXPECT_EQ(ev.f_aero_B.norm(), 0.0) << path;
          EXPECT_EQ(ev.m_aero_B.norm(), 0.0) << path;
          // Newton with thrust (an idling jet still pushes) and no air force.
          const Vec3 a_thrust = ev.R_IB * ev.f_thrust_B / m->mass.mass;
          EXPECT_NEAR((ev.a_IB_I - a_thrust - Vec3(0, 0, kG)).norm(), 0.0, 1e-9) << path;
        }
      }
    }
  }
}

TEST(EdgeCases, DriftingWithTheWindIsZeroAirspeed) {
  ScopedFpTraps traps;
  for (const auto& path : bundled_aircraft()) {
    Scenario s = flat_scenario(load_aircraft(path));
    WindFieldSpec wind;
    wind.steady_N_mps = Vec3(10.0, -5.0, 0.0);
    s.env.wind = WindField(wind);
    State x = flying_state({0, 0, 0.4}, quat_from_euler({0, 0, 0.4}).toRotationMatrix().transpose() *
                                             wind.steady_N_mps, Vec3::Zero());
    initialize_substates(*s.aircraft, x);
    Workspace ws;
    Evaluation ev;
    evaluate(*s.aircraft, s.env, x, Controls{}, 0.0, ws, ev);
    expect_finite(ev, path);
    EXPECT_NEAR(ev.air.tas, 0.0, 1e-12) << path;
    const Vec3 a_thrust = ev.R_IB * ev.f_thrust_B / s.aircraft->mass.mass;
    EXPECT_NEAR((ev.a_IB_I - a_thrust - Vec3(0, 0, kG)).norm(), 0.0, 1e-9) << path;
  }
}

TEST(EdgeCases, DroppedFromRestFallsFreelyAtFirstAndStaysFinite) {
  ScopedFpTraps traps;
  for (const auto& path : bundled_aircraft()) {
    Scenario s = flat_scenario(load_aircraft(path));
    Simulation sim(s);
    ASSERT_EQ(sim.step(), StepStatus::Ok) << path;
    // After one step the airspeed is ~0.1 m/s: the air forces are ~1e-4 of the weight.
    EXPECT_NEAR(-sim.state().r_I().z(), 1000.0 - 0.5 * kG * s.dt * s.dt, 1e-6) << path;
    // A body with no gear that falls the 1000 m within the 20 s ends its run at the ground.
    const StepStatus st = run_checked(sim, 20.0, path);
    if (st == StepStatus::GroundContact) {
      EXPECT_TRUE(s.aircraft->gear.empty()) << path;
      EXPECT_LE(-sim.state().r_I().z(), 0.0) << path;
    } else {
      EXPECT_EQ(st, StepStatus::Ok) << path;
    }
    EXPECT_TRUE(sim.state().all_finite()) << path;
  }
}

// ---- alpha and beta over the whole sphere ----

TEST(EdgeCases, AlphaAndBetaOverTheWholeSphere) {
  ScopedFpTraps traps;
  for (const auto& path : bundled_aircraft()) {
    const auto m = load_aircraft(path);
    const Environment env = flat_scenario(m).env;
    Controls u{};
    u[Control::Throttle] = 0.6;
    u[Control::Elevator] = 0.1;
    for (int a_deg = -180; a_deg <= 180; a_deg += 15) {
      for (int b_deg = -90; b_deg <= 90; b_deg += 15) {
        const double a = a_deg * kDegToRad, b = b_deg * kDegToRad;
        const State x = flying_state({0.1, 0.2, 0.3}, v_body(30.0, a, b), Vec3(0.2, -0.1, 0.3));
        Workspace ws;
        Evaluation ev;
        evaluate(*m, env, x, u, 0.0, ws, ev);
        const std::string what = path + " alpha " + std::to_string(a_deg) + " beta " + std::to_string(b_deg);
        expect_finite(ev, what);
        EXPECT_NEAR(ev.air.tas, 30.0, 1e-9) << what;
        EXPECT_NEAR(ev.air.beta, b, 1e-7) << what;
        if (std::abs(b_deg) < 90) {
          EXPECT_NEAR(std::remainder(ev.air.alpha - a, 2 * kPi), 0.0, 1e-9) << what;
        }
      }
    }
    // Exactly tail first (+180 deg, and -180 deg from a vanishing negative w) and exactly sideways.
    struct Exact { Vec3 v; double alpha, beta; };
    for (const Exact& c : {Exact{{-30.0, 0.0, 0.0}, kPi, 0.0}, Exact{{-30.0, 0.0, -1e-300}, -kPi, 0.0},
                           Exact{{0.0, 30.0, 0.0}, 0.0, 0.5 * kPi}, Exact{{0.0, -30.0, 0.0}, 0.0, -0.5 * kPi}}) {
      State x = flying_state({0, 0, 0}, Vec3::Zero(), Vec3::Zero());
      x.v_IB_I() = c.v;  // identity attitude on a flat Earth: I axes are body axes
      Workspace ws;
      Evaluation ev;
      evaluate(*m, env, x, u, 0.0, ws, ev);
      expect_finite(ev, path);
      EXPECT_EQ(ev.air.alpha, c.alpha) << path;
      EXPECT_EQ(ev.air.beta, c.beta) << path;
    }
    // Flying tail first for a while: the model tumbles, nothing becomes non-finite.
    Scenario s = flat_scenario(m);
    s.base_controls = u;
    s.initial.v_EB_N = Vec3(-30.0, 0.0, 0.0);
    Simulation sim(s);
    EXPECT_EQ(run_checked(sim, 5.0, path), StepStatus::Ok) << path;
  }
}

// ---- vertical flight ----

// With the air off, a body turning about a principal axis keeps its rate: q_NB(t) = q_NB(0) * Ry(q t).
// The pitch passes through +-90 deg; the quaternion carries on and the Euler angles stay finite.
TEST(EdgeCases, PitchingThroughTheVerticalFollowsTheRigidRotation) {
  ScopedFpTraps traps;
  for (const auto& path : bundled_aircraft()) {
    auto inert = std::make_shared<AircraftModel>(*load_aircraft(path));
    inert->aero = AeroModel{};
    inert->engines.clear();
    inert->daveml = nullptr;
    ASSERT_EQ(inert->mass.inertia_B(0, 1), 0.0);  // y is a principal axis of every bundled aircraft
    ASSERT_EQ(inert->mass.inertia_B(1, 2), 0.0);
    for (const double theta0_deg : {80.0, -80.0, 90.0}) {
      const double rate = (theta0_deg < 0 ? -0.5 : 0.5);
      Scenario s = flat_scenario(inert);
      s.initial.attitude_N = {0.0, theta0_deg * kDegToRad, 0.0};
      s.initial.w_B = Vec3(0.0, rate, 0.0);
      Simulation sim(s);
      ASSERT_EQ(run_checked(sim, 1.0, path), StepStatus::Ok);
      const Quat q_exact = quat_from_euler(s.initial.attitude_N) * Quat(Eigen::AngleAxisd(rate * 1.0, Vec3::UnitY()));
      EXPECT_GT(std::abs(sim.state().q_IB().dot(q_exact)), 1.0 - 1e-12) << path << " theta0 " << theta0_deg;
      // Past the vertical, a 3-2-1 decomposition has phi = psi = 180 deg and theta = 180 - pitch.
      const EulerAngles e = euler_from_rotation(sim.state().q_IB().toRotationMatrix());
      const double pitch = theta0_deg * kDegToRad + rate;
      EXPECT_NEAR(e.theta, (rate > 0 ? kPi : -kPi) - pitch, 1e-9) << path;
      EXPECT_NEAR(std::abs(e.phi), kPi, 1e-9) << path;
      EXPECT_NEAR(std::abs(e.psi), kPi, 1e-9) << path;
    }
    // Exactly at the vertical: theta = 90 deg and finite phi, psi.
    const EulerAngles e = euler_from_rotation(quat_from_euler({0.3, 0.5 * kPi, 0.2}).toRotationMatrix());
    EXPECT_NEAR(e.theta, 0.5 * kPi, 1e-7);
    EXPECT_TRUE(std::isfinite(e.phi) && std::isfinite(e.psi));
  }
}

TEST(EdgeCases, VerticalClimbAndDiveWithTheFullModel) {
  ScopedFpTraps traps;
  for (const auto& path : bundled_aircraft()) {
    for (const double theta_deg : {90.0, -90.0}) {
      Scenario s = flat_scenario(load_aircraft(path));
      s.initial.attitude_N = {0.0, theta_deg * kDegToRad, 0.0};
      s.initial.v_EB_N = quat_from_euler(s.initial.attitude_N).toRotationMatrix() * Vec3(25.0, 0.0, 0.0);
      s.initial.w_B = Vec3(0.0, 0.2, 0.0);
      s.base_controls[Control::Throttle] = 1.0;
      Simulation sim(s);
      EXPECT_EQ(run_checked(sim, 5.0, path), StepStatus::Ok) << path << " theta " << theta_deg;
    }
  }
}

// ---- ground impact ----

// A drop from 100 m; `stop_alt_m` (if given) is the [stop] altitude.
std::string drop_scenario(const std::string& aircraft, const std::string& earth, std::optional<double> stop_alt_m) {
  std::string s = "name = \"drop\"\naircraft = \"" + aircraft + "\"\nduration_s = 600.0\ndt_s = 0.01\n" +
                  "integrator = \"rk4\"\n\n[environment]\nearth = \"" + earth + "\"\n";
  s += (earth == "flat") ? "gravity = \"constant\"\n" : "gravity = \"j2\"\n";
  s += "\n[initial]\nlat_deg = 10.0\nlon_deg = 20.0\nalt_msl_m = 100.0\nv_ned_mps = [0.0, 0.0, 0.0]\n";
  if (stop_alt_m) s += "\n[stop]\nbelow_alt_msl_m = " + std::to_string(*stop_alt_m) + "\n";
  return s;
}

TEST(EdgeCases, GroundImpactStopsCleanly) {
  ScopedFpTraps traps;
  testing::TempDir dir("ground_impact");
  for (const auto& path : bundled_aircraft()) {
    for (const std::string earth : {"flat", "wgs84"}) {
      const std::string file = dir.write("drop.toml", drop_scenario(path, earth, 0.0));
      Scenario s = load_scenario(file);
      s.output.file = dir.file("drop.csv");
      s.output.rate_hz = 1.0 / s.dt;  // every step, so the last row is the final state
      const RunSummary r = run_scenario(s);
      const std::string what = path + " " + earth;
      ASSERT_EQ(r.status, StepStatus::BelowStopAltitude) << what;
      EXPECT_LT(r.end_time_s, 600.0) << what;
      const auto csv = testing::read_csv(s.output.file);
      ASSERT_GE(csv.rows.size(), 2u);
      for (const auto& row : csv.rows)
        for (double v : row) ASSERT_TRUE(std::isfinite(v)) << what;
      // The last row is the first sample below the ground, at most one step's fall below it.
      const double alt = csv.values("alt_msl_m").back(), vd = csv.values("v_down_mps").back();
      EXPECT_LE(alt, 0.0) << what;
      EXPECT_GT(alt, -(std::abs(vd) + 2.0 * kG * s.dt) * s.dt) << what;
      // Bodies with no lift fall no faster than in vacuum: t >= sqrt(2 h / g) (one step of slack).
      const bool no_lift = path.find("nesc_") != std::string::npos;
      if (no_lift && earth == "flat") {
        EXPECT_GE(r.end_time_s, std::sqrt(2.0 * 100.0 / kG) - s.dt) << what;
      }
      if (path.find("dragless") != std::string::npos && earth == "flat") {
        EXPECT_NEAR(r.end_time_s, std::sqrt(2.0 * 100.0 / kG), s.dt) << what;
      }
    }
  }
}

// Without landing gear and without a [stop], the ground (environment.ground_alt_msl, 0 m here)
// ends the run: it is not flown on below the ground and called completed. The crossing time is
// interpolated within the step; a dragless body in uniform gravity hits at sqrt(2 h / g).
TEST(EdgeCases, WithoutGearTheGroundEndsTheRun) {
  ScopedFpTraps traps;
  testing::TempDir dir("ground_ends");
  int gearless = 0;
  for (const auto& path : bundled_aircraft()) {
    for (const std::string earth : {"flat", "wgs84"}) {
      Scenario s = load_scenario(dir.write("drop.toml", drop_scenario(path, earth, std::nullopt)));
      const RunSummary r = run_scenario(s);
      const std::string what = path + " " + earth;
      if (!s.aircraft->gear.empty()) {
        EXPECT_NE(r.status, StepStatus::GroundContact) << what;  // the gear holds it up
        continue;
      }
      ++gearless;
      ASSERT_EQ(r.status, StepStatus::GroundContact) << what;
      EXPECT_LE(r.final_position.alt, 0.0) << what;
      EXPECT_GT(r.stop_crossing_time_s, r.end_time_s - s.dt) << what;
      EXPECT_LE(r.stop_crossing_time_s, r.end_time_s) << what;
      EXPECT_GT(r.final_sink_rate_mps, 0.0) << what;
      if (path.find("dragless") != std::string::npos && earth == "flat") {
        // Linear interpolation of the quadratic fall within one step: error <= g dt^2 / (8 v).
        const double t_hit = std::sqrt(2.0 * 100.0 / kG);
        EXPECT_NEAR(r.stop_crossing_time_s, t_hit, kG * s.dt * s.dt / (8.0 * kG * t_hit) + 1e-9) << what;
        EXPECT_NEAR(r.final_sink_rate_mps, kG * r.end_time_s, 1e-6) << what;
      }
    }
  }
  EXPECT_GE(gearless, 4);  // the NESC bodies, the point mass, the Aerosonde
}

// JSBSim's cannonball reaches a NaN quaternion once it has gone through the ground; here a body
// given a stop far below the ground falls on through the clamped atmosphere and every value stays finite.
TEST(EdgeCases, FallingThroughTheGroundStaysFinite) {
  ScopedFpTraps traps;
  testing::TempDir dir("no_stop");
  for (const auto& path : bundled_aircraft()) {
    Scenario s = load_scenario(dir.write("drop.toml", drop_scenario(path, "flat", -1.0e6)));
    Simulation sim(s);
    EXPECT_EQ(run_checked(sim, 90.0, path), StepStatus::Ok) << path;
    // Bodies without lift end well below the atmosphere's lowest level (-5 km).
    if (path.find("nesc_") != std::string::npos || path.find("point_mass") != std::string::npos) {
      EXPECT_LT(-sim.state().r_I().z(), -5000.0) << path;
    }
  }
}

// ---- reference geometry of zero span or chord ----

std::string with_line(const std::string& text, const std::string& prefix, const std::string& line) {
  return testing::replace_line(text, prefix, line);
}

TEST(EdgeCases, ZeroSpanAndZeroChordGiveFiniteMotion) {
  ScopedFpTraps traps;
  for (const auto& path : bundled_aircraft()) {
    const std::string text = read_text(path);
    // The loader accepts b = 0 and c = 0 (a body without a wing), except where dimensional
    // derivatives must be divided by them: then it says so.
    if (!testing::lines_starting_with(text, "span_").empty()) {
      const std::string zero = with_line(with_line(text, "span_", "span_m = 0.0"), "chord_", "chord_m = 0.0");
      // Ground effect depends on height over span: it needs a span too.
      if (testing::lines_starting_with(text, "[aero.dimensional]").empty() &&
          testing::lines_starting_with(text, "[aero.ground_effect]").empty()) {
        const auto m = compile_text(zero, path);
        EXPECT_EQ(m->reference.span, 0.0);
        EXPECT_EQ(m->reference.chord, 0.0);
      } else {
        EXPECT_THROW(compile_text(zero, path), ModelError) << path;
      }
    }
    const auto base = load_aircraft(path);
    auto ms = std::make_shared<AircraftModel>(*base);
    ms->reference.span = 0.0;
    auto mb = std::make_shared<AircraftModel>(*ms);
    mb->reference.chord = 0.0;
    const bool native = !(base->daveml && base->daveml->aero);  // DAVE-ML aero has its own b and c
    const Environment env = flat_scenario(ms).env;
    Controls u{};
    u[Control::Aileron] = 0.1;
    u[Control::Rudder] = -0.1;
    u[Control::Elevator] = 0.05;
    u[Control::Throttle] = 0.5;
    for (const double tas : {25.0, 0.0}) {
      const State x = flying_state({0.1, 0.05, 0.0}, v_body(tas, 0.08, 0.05), Vec3(0.3, -0.2, 0.1));
      Workspace ws;
      Evaluation ev;
      evaluate(*ms, env, x, u, 0.0, ws, ev);
      expect_finite(ev, path + " zero span");
      // Moments scale with b (roll, yaw) and c (pitch): about a reference point at the CG they vanish.
      const bool at_cg = (base->reference.aero_reference_point_B - base->mass.cg_B).norm() == 0.0;
      if (native && at_cg && !ms->aero.moments_in_stability_axes) {
        EXPECT_EQ(ev.m_aero_B.x(), 0.0) << path;
        EXPECT_EQ(ev.m_aero_B.z(), 0.0) << path;
      }
      evaluate(*mb, env, x, u, 0.0, ws, ev);
      expect_finite(ev, path + " zero span and chord");
      if (native && at_cg) {
        EXPECT_EQ(ev.m_aero_B.norm(), 0.0) << path;
      }
    }
    for (const auto& m : {AircraftModelPtr(ms), AircraftModelPtr(mb)}) {
      Scenario s = flat_scenario(m);
      s.base_controls = u;
      s.initial.v_EB_N = Vec3(25.0, 0.0, 0.0);
      s.initial.w_B = Vec3(0.3, -0.2, 0.1);
      Simulation sim(s);
      EXPECT_EQ(run_checked(sim, 5.0, path), StepStatus::Ok) << path;
    }
  }
}

// ---- tables of one breakpoint ----

// A 1-D table of one breakpoint is a constant; a 2-D table with one breakpoint along Mach is
// linear in alpha between its two alpha breakpoints and held outside them.
constexpr const char* kOneBreakpointTables = R"(
[[aero.table]]
coefficient = "CD"
inputs = ["alpha_deg"]
alpha_deg = [0.0]
values = [0.3]

[[aero.table]]
coefficient = "CY"
inputs = ["alpha_deg", "mach"]
alpha_deg = [-10.0, 10.0]
mach = [0.5]
values = [[0.1], [0.3]]

[[aero.table]]
coefficient = "CX"
inputs = ["alpha_deg", "beta_deg", "mach", "alt_msl_m"]
alpha_deg = [1.0]
beta_deg = [2.0]
mach = [3.0]
alt_msl_m = [4.0]
values = [[[[-0.02]]]]
)";

TEST(EdgeCases, TablesOfOneBreakpoint) {
  ScopedFpTraps traps;
  for (const auto& path : bundled_aircraft()) {
    const std::string text = read_text(path);
    // Without alpha-dot terms: the added CX would change alpha-dot and, through CL_alphadot and
    // the polar, CD; here each added table must add exactly its own value.
    const auto no_alpha_dot = [](AircraftModelPtr m) {
      auto c = std::make_shared<AircraftModel>(*m);
      c->aero.uses_alpha_dot = false;
      return AircraftModelPtr(c);
    };
    const auto base = no_alpha_dot(compile_text(text, path));
    if (base->daveml && base->daveml->aero) continue;  // its aerodynamics are the DAVE-ML file's
    const auto with = no_alpha_dot(compile_text(text + kOneBreakpointTables, path));
    ASSERT_EQ(with->aero.tables.size(), base->aero.tables.size() + 3);
    const Environment env = flat_scenario(base).env;
    for (const double a_deg : {-170.0, -10.0, -4.0, 0.0, 5.0, 10.0, 90.0, 180.0}) {
      const State x = flying_state({0, 0, 0}, v_body(25.0, a_deg * kDegToRad, 0.0), Vec3::Zero());
      Workspace wb, ww;
      Evaluation eb, ew;
      evaluate(*base, env, x, Controls{}, 0.0, wb, eb);
      evaluate(*with, env, x, Controls{}, 0.0, ww, ew);
      expect_finite(ew, path);
      const double alpha_deg = ew.air.alpha / kDegToRad;
      const double cy = 0.2 + 0.01 * std::clamp(alpha_deg, -10.0, 10.0);
      const auto& cb = eb.coefficients;
      const auto& cw = ew.coefficients;
      EXPECT_NEAR(cw[int(Coef::CD)] - cb[int(Coef::CD)], 0.3, 1e-12) << path << " alpha " << a_deg;
      EXPECT_NEAR(cw[int(Coef::CY)] - cb[int(Coef::CY)], cy, 1e-12) << path << " alpha " << a_deg;
      EXPECT_NEAR(cw[int(Coef::CX)] - cb[int(Coef::CX)], -0.02, 1e-12) << path << " alpha " << a_deg;
      // Only the 2-D table can be outside its breakpoints (along alpha); the others never clamp.
      // (A model with alpha-dot terms evaluates its terms twice per call.)
      const bool outside = std::abs(alpha_deg) > 10.0 + 1e-9;
      const std::uint64_t passes = with->aero.uses_alpha_dot ? 2 : 1;
      EXPECT_EQ(ww.clamped_lookups - wb.clamped_lookups, outside ? passes : 0u) << path << " alpha " << a_deg;
    }
  }
}

}  // namespace
}  // namespace fdmkit
