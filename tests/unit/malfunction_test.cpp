// Malfunctions (docs/training.md) through whole runs, each against a closed form:
// - control_jam holds the surface where it was (or at position_deg) whatever is commanded;
//   actuator_runaway drives it at runaway_rate to its stop: p(t) = min(p0 + rate (t - t0), stop);
//   hydraulic_loss leaves rate_limit_fraction of the rate limit: a large step ramps at f x limit;
// - surge takes thrust_loss_fraction f of the thrust at onset and recovers as
//   1 - f exp(-(t - t0) / recovery_time) (the thrust over the healthy engine's at the same state);
//   a throttle slam (rate_above on throttle_frac) triggers it at the step that moves the lever;
// - fire turns engine_<i>_fire on with the engine running; fire_handle shuts it down, no fuel;
// - bird_strike: the thrust (1 - f) x the healthy thrust, the drag Delta C_D q S more along the
//   relative wind at the same state;
// - feather: no thrust (a windmilling propeller drags instead) and the shaft running down as
//   exp(-t / 2 s); governor_failure: the pitch frozen and the shaft where the engine's power equals
//   rho n^3 D^5 C_P(pitch, J) (bisection here on the hand-interpolated table).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <memory>
#include <string>

#include "fdmkit/analysis/prepare.hpp"
#include "fdmkit/dynamics/malfunctions.hpp"
#include "fdmkit/dynamics/propulsion.hpp"
#include "fdmkit/io/aircraft_toml.hpp"
#include "fdmkit/io/scenario_toml.hpp"
#include "fdmkit/io/toml_reader.hpp"
#include "fdmkit/sim/malfunction.hpp"
#include "fdmkit/sim/simulation.hpp"
#include "support/bundled_files.hpp"

namespace fdmkit {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
const std::string kData = std::string(FDMKIT_SOURCE_DIR) + "/tests/data/";

using testing::read_text;

// The test turbofan (no aerodynamics) with an elevator of [-20, 15] deg and a 40 deg/s actuator,
// in the throttle-step scenario (its inputs removed), plus `extra` scenario sections.
class Malfunctions : public ::testing::Test {
 protected:
  testing::TempDir dir{"malfunctions"};
  Scenario jet(double throttle, const std::string& extra = "", bool keep_inputs = false) {
    std::string a = read_text(kData + "turbofan_test.toml");
    const std::string c = "[controls]\n";
    a.insert(a.find(c) + c.size(), "elevator_limits_deg = [-20.0, 15.0]\nelevator_rate_limit_degps = 40.0\n");
    const std::string path = dir.file("jet.toml");
    std::ofstream(path) << a;
    toml::table t = parse_toml_file(kData + "turbofan_step.toml");
    t.insert_or_assign("aircraft", path);
    if (!keep_inputs) t.erase("input");
    t["controls"].as_table()->insert_or_assign("throttle_frac", throttle);
    if (!extra.empty()) {
      const toml::table more = parse_toml_string(extra, "extra.toml");
      for (const auto& [k, v] : more) t.insert_or_assign(k, v);
    }
    return compile_scenario(t, kData + "turbofan_step.toml", kData);
  }
};

double elevator(const Simulation& sim) { return sim.evaluate_now().surfaces[Control::Elevator]; }

void set_elevator(Simulation& sim, double v) {
  Controls u = sim.base_controls();
  u[Control::Elevator] = v;
  sim.set_base_controls(u);
}

TEST_F(Malfunctions, ControlJamHoldsTheSurfaceWhereItWas) {
  Scenario s = jet(0.5, "[[failure]]\nkind = \"control_jam\"\nsurface = \"elevator\"\nat_time_s = 1.0\n");
  s.base_controls[Control::Elevator] = 0.05;
  Simulation sim(s);
  sim.run(1.0);
  set_elevator(sim, -0.2);
  for (int k = 0; k < 200; ++k) {
    ASSERT_EQ(sim.step(), StepStatus::Ok);
    EXPECT_EQ(elevator(sim), 0.05) << "t = " << sim.time();
  }
  // Held at a given position from the start.
  Simulation held(jet(0.5, "[[failure]]\nkind = \"control_jam\"\nsurface = \"elevator\"\nposition_deg = 5.0\nat_time_s = 0.0\n"));
  held.run(0.5);
  EXPECT_NEAR(elevator(held), 5.0 * kDeg, 1e-15);
}

TEST_F(Malfunctions, ActuatorRunawayRampsAtItsRateToTheStop) {
  Scenario s = jet(0.5, "[[failure]]\nkind = \"actuator_runaway\"\nsurface = \"elevator\"\nrunaway_rate_degps = 10.0\nat_time_s = 1.0\n");
  s.base_controls[Control::Elevator] = 0.05;
  Simulation sim(s);
  const double stop = 15.0 * kDeg, t_stop = 1.0 + (stop - 0.05) / (10.0 * kDeg);
  while (sim.time() < 3.0) {
    const double t = sim.time();
    const double expected = t < 1.0 - 1e-9 ? 0.05 : std::min(0.05 + 10.0 * kDeg * (t - 1.0), stop);
    EXPECT_NEAR(elevator(sim), expected, 1e-12) << "t = " << t;
    ASSERT_EQ(sim.step(), StepStatus::Ok);
  }
  EXPECT_GT(sim.time(), t_stop);
  EXPECT_EQ(elevator(sim), stop);
  // The pilot's command changes nothing.
  set_elevator(sim, -0.3);
  sim.run(3.5);
  EXPECT_EQ(elevator(sim), stop);
}

TEST_F(Malfunctions, HydraulicLossCutsTheRateLimit) {
  // A 0.2 rad step: the lag asks 0.2 / 0.0495 s = 4 rad/s, far above either limit, so the surface
  // ramps at the limit (exactly: a constant derivative), 40 deg/s healthy, 10 deg/s with 25 % left.
  Simulation healthy(jet(0.5));
  Simulation failed(jet(0.5, "[[failure]]\nkind = \"hydraulic_loss\"\nrate_limit_fraction = 0.25\nat_time_s = 0.0\n"));
  set_elevator(healthy, 0.2);
  set_elevator(failed, 0.2);
  healthy.run(0.2);
  failed.run(0.5);
  EXPECT_NEAR(elevator(healthy), 40.0 * kDeg * 0.2, 1e-9);
  EXPECT_NEAR(elevator(failed), 10.0 * kDeg * 0.5, 1e-9);
}

// The turbofan's thrust at the simulation's state without any malfunction (turbofan_point, the
// healthy engine's tables).
double healthy_thrust(const Simulation& sim) {
  const Evaluation ev = sim.evaluate_now();
  EngineCondition c;
  c.rho = ev.atmosphere.density;
  c.tas = ev.air.tas;
  c.mach = ev.air.mach;
  c.alt = ev.geodetic.alt;
  c.throttle = ev.surfaces[Control::Throttle];
  std::uint64_t clamped = 0;
  return turbofan_point(sim.model().engines[0], engine_substate(sim.model(), sim.state(), 0), c, clamped).thrust;
}

TEST_F(Malfunctions, SurgeTakesItsFractionAndRecoversExponentially) {
  Simulation sim(jet(1.0, "[[failure]]\nkind = \"surge\"\nengine = 0\nthrust_loss_fraction = 0.6\nrecovery_time_s = 2.0\nat_time_s = 1.0\n"));
  while (sim.time() < 8.0) {
    const double t = sim.time();
    const double deficit = t < 1.0 - 1e-9 ? 0.0 : 0.6 * std::exp(-(t - 1.0) / 2.0);
    const double thrust = sim.evaluate_now().engine_thrust_n[0];
    EXPECT_NEAR(thrust / healthy_thrust(sim), 1.0 - deficit, 1e-9) << "t = " << t;
    EXPECT_NEAR(engine_latch(sim.model(), sim.state(), 0)[kLatchSurgeLoss], deficit, 1e-12) << "t = " << t;
    ASSERT_EQ(sim.step(), StepStatus::Ok);
  }
  // A reset clears it until the trigger fires again.
  sim.reset();
  EXPECT_EQ(engine_latch(sim.model(), sim.state(), 0)[kLatchSurgeLoss], 0.0);
}

TEST_F(Malfunctions, ThrottleSlamTriggersTheSurge) {
  // The scenario's throttle step (0 to 1 at 1 s) moves the lever at 1 / dt = 100 per s; the
  // trigger asks for more than 5 per s: it fires at the first check that sees the new lever.
  Simulation sim(jet(0.0, "[[failure]]\nkind = \"surge\"\nengine = 0\nthrust_loss_fraction = 0.5\nrecovery_time_s = 1.0\n"
                          "when = \"throttle_frac\"\nrate_above = 5.0\n", /*keep_inputs=*/true));
  double before = sim.controls()[Control::Throttle];
  while (sim.time() < 2.0) {
    ASSERT_EQ(sim.step(), StepStatus::Ok);
    const double now = sim.controls()[Control::Throttle];
    const double loss = engine_latch(sim.model(), sim.state(), 0)[kLatchSurgeLoss];
    if (now != before) {
      EXPECT_EQ(loss, 0.5) << "t = " << sim.time();
      break;
    }
    EXPECT_EQ(loss, 0.0) << "t = " << sim.time();
    before = now;
  }
  EXPECT_NEAR(sim.time(), 1.0, 0.011);
}

double channel(const Simulation& sim, const std::string& name) {
  const Evaluation& ev = sim.evaluation_now();
  const OutputContext ctx{sim.model(), sim.state(), ev, sim.controls(), sim.time(), sim.environment().earth,
                          Vec3::Zero(), Mat3::Identity()};
  for (const Channel& c : model_channels(sim.model()))
    if (c.name == name) return c.value(ctx);
  ADD_FAILURE() << "no channel " << name;
  return 0.0;
}

TEST_F(Malfunctions, FireWarnsUntilTheCrewPullsTheHandle) {
  Simulation sim(jet(1.0, "[[failure]]\nkind = \"fire\"\nengine = 0\nat_time_s = 1.0\n"
                          "[[failure]]\nkind = \"fire_handle\"\nengine = 0\nat_time_s = 3.0\n"));
  sim.run(0.5);
  EXPECT_EQ(channel(sim, "engine_0_fire"), 0.0);
  sim.run(2.0);
  EXPECT_EQ(channel(sim, "engine_0_fire"), 1.0);
  EXPECT_GT(sim.evaluate_now().fuel_flow_kgps[0], 0.0);  // the engine runs on until shut down
  EXPECT_EQ(channel(sim, "engine_0_failure"), 0.0);
  sim.run(3.0);
  EXPECT_EQ(channel(sim, "engine_0_fire"), 0.0);
  EXPECT_EQ(channel(sim, "engine_0_failure"), 3.0);  // engine_out
  EXPECT_EQ(sim.evaluate_now().fuel_flow_kgps[0], 0.0);
  // Spooling down from military with the 2 s constant: p = -1 + 2 exp(-(t - 3) / 2).
  sim.run(5.0);
  EXPECT_NEAR(engine_substate(sim.model(), sim.state(), 0)[kEngineLevel], -1.0 + 2.0 * std::exp(-1.0), 1e-8);
}

TEST(MalfunctionsCessna, BirdStrikeTakesThrustAndAddsDrag) {
  Scenario s = prepare(load_scenario(testing::source_dir() + "/scenarios/c172_cruise.toml"));
  // Without the alpha-dot terms: their second pass reads the acceleration, which the damage
  // changes (so the alpha-dot lift and moment would change too); the drag itself is the same.
  auto m = std::make_shared<AircraftModel>(*s.aircraft);
  m->aero.uses_alpha_dot = false;
  s.aircraft = m;
  Simulation sim(s);
  sim.run(1.0);
  const Evaluation before = sim.evaluate_now();
  MalfunctionSpec f;
  f.what = FailureKind::BirdStrike;
  f.engine = 0;
  f.thrust_loss_fraction = 0.3;
  f.drag_coefficient_increase = 0.01;
  ASSERT_TRUE(sim.fail(f));
  const Evaluation after = sim.evaluate_now();  // the same state, damaged
  EXPECT_NEAR(after.engine_thrust_n[0], 0.7 * before.engine_thrust_n[0], 1e-12 * std::abs(before.engine_thrust_n[0]));
  const double qS = before.air.qbar * sim.model().reference.area;
  const Vec3 wind_dir = before.air.v_AB_B / before.air.tas;
  const Vec3 dD = after.f_aero_B - before.f_aero_B;
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(dD[k], -0.01 * qS * wind_dir[k], 1e-9 * qS) << k;
  EXPECT_NEAR(after.coefficients[int(Coef::CD)] - before.coefficients[int(Coef::CD)], 0.01, 1e-15);
  // A second strike: 0.7 x 0.5 of the thrust left, the increments added.
  f.thrust_loss_fraction = 0.5;
  ASSERT_TRUE(sim.fail(f));
  EXPECT_NEAR(sim.evaluate_now().engine_thrust_n[0], 0.35 * before.engine_thrust_n[0], 1e-12 * std::abs(before.engine_thrust_n[0]));
  EXPECT_NEAR(malfunction_slots(sim.model(), sim.state())[kMalfDeltaCd], 0.02, 1e-15);
}

TEST(MalfunctionsCessna, FeatheredPropellerNeitherPullsNorDrags) {
  Scenario s = prepare(load_scenario(testing::source_dir() + "/scenarios/c172_cruise.toml"));
  s.failures.clear();
  Simulation feathered(s), windmilling(s);
  feathered.run(1.0);
  windmilling.run(1.0);
  const double omega0 = engine_substate(feathered.model(), feathered.state(), 0)[kEngineLevel];
  MalfunctionSpec f;
  f.what = FailureKind::Feather;
  f.engine = 0;
  ASSERT_TRUE(feathered.fail(f));
  ASSERT_TRUE(windmilling.fail_engine(0, EngineFailure::EngineOut));
  feathered.run(5.0);
  windmilling.run(5.0);
  const Evaluation ev = feathered.evaluate_now();
  EXPECT_EQ(ev.engine_thrust_n[0], 0.0);
  EXPECT_EQ(ev.fuel_flow_kgps[0], 0.0);
  EXPECT_LT(windmilling.evaluate_now().engine_thrust_n[0], 0.0);  // the windmill's drag, gone when feathered
  // The shaft runs down as exp(-t / kFeatherSpinDown_s).
  EXPECT_NEAR(engine_substate(feathered.model(), feathered.state(), 0)[kEngineLevel],
              omega0 * std::exp(-4.0 / kFeatherSpinDown_s), 1e-6 * omega0);
}

// A synthetic constant-speed propeller aircraft, shared with the other propeller tests.
const std::string kConstantSpeed = read_text(kData + "constant_speed_propeller.toml");

TEST(MalfunctionsPropeller, FailedGovernorLeavesTheFixedPitchBalance) {
  const auto m = compile_aircraft(parse_toml_string(kConstantSpeed, "cs.toml"), "cs.toml");
  const Engine& e = m->engines.at(0);
  constexpr double kRho = 1.225, V = 60.0, D = 2.0;
  EngineCondition c;
  c.rho = kRho;
  c.tas = V;
  c.throttle = 1.0;
  double sub[kEngineSubStates] = {0, 0};
  piston_settle(e, sub, c);  // governed at 2400 rpm, full throttle
  const double pitch = sub[kEngineAux];
  // The governor fails, then the throttle comes back to 60 %: the pitch stays, the speed falls.
  c.propeller_fault = static_cast<int>(PropellerFault::GovernorFailed);
  c.throttle = 0.6;
  double rates[kEngineSubStates] = {0, 0};
  piston_rates(e, sub, c, rates);
  EXPECT_EQ(rates[kEngineAux], 0.0);
  EXPECT_LT(rates[kEngineLevel], 0.0);
  piston_settle(e, sub, c);
  EXPECT_EQ(sub[kEngineAux], pitch);
  // By hand: 0.6 x 150 kW (0.4 + 0.6 (rpm - 1000) / 1700) = rho n^3 D^5 C_P(pitch, V / (n D)),
  // C_P bilinear in (pitch, J) on the file's corners.
  const double wp = (pitch / kDeg - 15.0) / 20.0;
  auto excess = [&](double rpm) {
    const double n = rpm / 60.0, J = V / (n * D);
    const double cp = (1 - wp) * (0.04 - 0.02 * J) + wp * (0.12 - 0.02 * J);
    return 0.6 * 150e3 * (0.4 + 0.6 * (rpm - 1000.0) / 1700.0) - kRho * n * n * n * std::pow(D, 5) * cp;
  };
  double lo = 1000.0, hi = 2400.0;
  ASSERT_GT(excess(lo), 0.0);
  ASSERT_LT(excess(hi), 0.0);
  for (int k = 0; k < 200; ++k) (excess(0.5 * (lo + hi)) > 0.0 ? lo : hi) = 0.5 * (lo + hi);
  EXPECT_NEAR(sub[kEngineLevel] * 60.0 / (2.0 * kPi), 0.5 * (lo + hi), 1e-6);
  piston_rates(e, sub, c, rates);
  EXPECT_NEAR(rates[kEngineLevel], 0.0, 1e-6);
}

TEST(MalfunctionsPropeller, MismatchesNameTheParameter) {
  const auto m = compile_aircraft(parse_toml_string(kConstantSpeed, "cs.toml"), "cs.toml");
  MalfunctionSpec f;
  f.what = FailureKind::Surge;
  f.engine = 0;
  f.thrust_loss_fraction = 0.5;
  f.recovery_time_s = 1.0;
  FailureParameter at = FailureParameter::Count;
  ASSERT_NE(malfunction_mismatch(f, *m, &at), nullptr);
  EXPECT_EQ(at, FailureParameter::Engine);  // not a turbofan
  f.what = FailureKind::GovernorFailure;
  EXPECT_EQ(malfunction_mismatch(f, *m), nullptr);
  f.what = FailureKind::HydraulicLoss;
  f.engine = -1;
  f.rate_limit_fraction = 1.5;
  ASSERT_NE(malfunction_mismatch(f, *m, &at), nullptr);
  EXPECT_EQ(at, FailureParameter::RateLimitFraction);
}

}  // namespace
}  // namespace fdmkit
