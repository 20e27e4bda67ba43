// The bundled engine-failure scenarios against closed forms of what a failed engine must do:
//   scenarios/b737_engine_out.toml     the failed JT8D's power level decays with the file's
//                                      spool-down time constant to -1 (shut down) and burns nothing
//   scenarios/c172_engine_failure.toml the propeller windmills: no fuel flows, and its advance ratio
//                                      settles where the file's C_P(J) table crosses zero
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "fdmkit/analysis/trim.hpp"
#include "fdmkit/dynamics/mass_state.hpp"
#include "fdmkit/dynamics/propulsion.hpp"
#include "fdmkit/analysis/prepare.hpp"
#include "fdmkit/io/scenario_toml.hpp"
#include "fdmkit/sim/simulation.hpp"
#include "support/bundled_files.hpp"

namespace fdmkit {
namespace {

// The failure fires at the end of the first step at or after at_time_s.
double failure_time(const Simulation& sim, double at_time_s) {
  return std::ceil(at_time_s / sim.dt() - 1e-9) * sim.dt();
}

TEST(EngineFailureScenarios, Boeing737FailedEngineSpoolsDownWithItsTimeConstant) {
  const Scenario s = prepare(load_scenario(testing::source_dir() + "/scenarios/b737_engine_out.toml"));
  ASSERT_EQ(s.failures.size(), 1u);
  const Engine& left = s.aircraft->engines[0];
  ASSERT_EQ(left.name, "left");
  const double tau = left.jet.spool_down_time;  // the file's spool_down_time_s
  Simulation sim(s);
  const double t_fail = failure_time(sim, 10.0);
  while (sim.time() < t_fail - 1e-9) sim.step();
  const double p0 = engine_substate(sim.model(), sim.state(), 0)[kEngineLevel];  // steady at the trim throttle
  EXPECT_NEAR(p0, s.trim->throttle_frac, 1e-9);
  const Evaluation e0 = sim.evaluate_now();
  EXPECT_EQ(e0.fuel_flow_kgps[0], 0.0);  // failed at this step's end: no fuel from now on
  EXPECT_GT(e0.fuel_flow_kgps[1], 0.0);
  for (const double dt_after : {0.5, 2.0, 6.0}) {
    while (sim.time() < t_fail + dt_after - 1e-9) sim.step();
    const double p = engine_substate(sim.model(), sim.state(), 0)[kEngineLevel];
    const double closed_form = -1.0 + (p0 + 1.0) * std::exp(-(sim.time() - t_fail) / tau);
    EXPECT_NEAR(p, closed_form, 1e-7) << "t - t_fail = " << dt_after;
    EXPECT_EQ(sim.evaluate_now().fuel_flow_kgps[0], 0.0);
  }
  // The good engine keeps running; the failed one's thrust has all but gone.
  const Evaluation e = sim.evaluate_now();
  EXPECT_GT(e.engine_thrust_n[1], 0.5 * e0.engine_thrust_n[1]);
  EXPECT_LT(std::abs(e.engine_thrust_n[0]), 0.05 * e0.engine_thrust_n[0]);
}

TEST(EngineFailureScenarios, CessnaPropellerWindmillsWhereItsPowerCoefficientVanishes) {
  const Scenario s = prepare(load_scenario(testing::source_dir() + "/scenarios/c172_engine_failure.toml"));
  const Engine& e = s.aircraft->engines[0];
  ASSERT_EQ(e.type, EngineType::PistonPropeller);
  const PropellerModel& prop = e.propeller;
  ASSERT_FALSE(prop.constant_speed) << "a fixed-pitch propeller";
  ASSERT_EQ(prop.cp.dims(), 1);
  const std::vector<double>& J_bp = prop.cp.breakpoints(0);
  const std::vector<double>& cp = prop.cp.values();
  // J where the file's C_P(J) crosses zero, by linear interpolation as the table is read.
  double j_zero = NAN;
  for (std::size_t i = 0; i + 1 < J_bp.size(); ++i) {
    const double a = cp[i], b = cp[i + 1];
    if (a > 0.0 && b <= 0.0) j_zero = J_bp[i] + a / (a - b) * (J_bp[i + 1] - J_bp[i]);
  }
  ASSERT_TRUE(std::isfinite(j_zero));
  Simulation sim(s);
  const double t_fail = failure_time(sim, 10.0);
  while (sim.time() < t_fail - 1e-9) sim.step();
  const double fuel_at_failure = total_fuel(sim.model(), sim.state());
  while (sim.time() < s.duration - 1e-9) ASSERT_EQ(sim.step(), StepStatus::Ok);
  EXPECT_EQ(total_fuel(sim.model(), sim.state()), fuel_at_failure);
  const Evaluation ev = sim.evaluate_now();
  const double n = ev.engine_rpm[0] / 60.0;  // rev/s
  ASSERT_GT(n, 0.0);
  const double J = ev.air.tas / (n * prop.diameter);
  // Quasi-steady: the glide still accelerates (~0.1 m/s^2), so J lags its equilibrium slightly.
  EXPECT_NEAR(J, j_zero, 0.01) << "rpm " << ev.engine_rpm[0] << ", TAS " << ev.air.tas;
  EXPECT_LT(ev.engine_thrust_n[0], 0.0);  // a windmilling propeller drags
}

}  // namespace
}  // namespace fdmkit
