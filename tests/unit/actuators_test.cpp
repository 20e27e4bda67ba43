// Actuators ([controls]): first-order lag, rate limit, transition times, trim inputs. Oracles:
// the closed-form responses of the lag and of the rate limit to a step, the limits by hand, and
// the file's own drag derivatives evaluated by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "analysis_test_support.hpp"
#include "fdmkit/dynamics/actuators.hpp"
#include "fdmkit/io/aircraft_toml.hpp"
#include "fdmkit/io/toml_reader.hpp"
#include "fdmkit/math/units.hpp"
#include "fdmkit/sim/simulation.hpp"
#include "support/bundled_files.hpp"

namespace fdmkit {
namespace {

using units::kDegToRad;

// The Aerosonde with extra [controls] (and derivative) lines.
AircraftModelPtr aerosonde_with(const std::string& controls, const std::string& derivatives = "") {
  std::string text = testing::read_text(testing::source_dir() + "/aircraft/aerosonde.toml");
  text = testing::replace_line(text, "[controls]", "[controls]\n" + controls);
  if (!derivatives.empty()) text = testing::replace_line(text, "CD_q_per_rad =", "CD_q_per_rad = 0.0\n" + derivatives);
  return compile_aircraft(parse_toml_string(text, "test.toml"), "test.toml");
}

// dt = 2^-7 s, so the times below fall exactly on step boundaries. A command step is set
// between two steps (set_base_controls), so every RK4 stage after it sees it and none before
// (a schedule's step is sampled at the stage times: the last stage of the step before would
// already see it).
constexpr double kDt = 1.0 / 128.0;
constexpr double kStepAt = 0.25;

Scenario cruise(AircraftModelPtr model) {
  Scenario s;
  s.aircraft = std::move(model);
  s.initial.position = {0.0, 0.0, 1000.0};
  s.initial.v_EB_N = Vec3(25.0, 0.0, 0.0);
  s.base_controls[Control::Throttle] = 0.5;
  s.dt = kDt;
  s.duration = 100.0;
  s.integrator = IntegratorKind::RK4;
  s.stop_below_alt_msl = -1e6;
  // Flat, non-rotating Earth: the air mass does not turn, so q_hat = 0 while the body does not.
  s.env.earth.shape = EarthShape::Flat;
  s.env.earth.gravity = GravityModel::Constant;
  s.env.earth.rotating = false;
  return s;
}

// Runs to kStepAt and then commands `value` on channel c.
void step_command(Simulation& sim, Control c, double value) {
  while (sim.time() < kStepAt - 1e-12) sim.step();
  Controls u = sim.base_controls();
  u[c] = value;
  sim.set_base_controls(u);
}

double position(const Simulation& sim, Control c) { return sim.state().x[std::size_t(sim.model().layout.actuator[int(c)])]; }

// Steps until the time after the input step is at least `after`; returns that time.
double run_to(Simulation& sim, double after) {
  while (sim.time() - kStepAt < after - 1e-12) sim.step();
  return sim.time() - kStepAt;
}

// RK4 across a kink of the derivative (the ramp handing over to the lag inside a step): the
// local error is at most dt^2 / 2 times the jump of the second derivative, rate / tau; the lag
// then decays it with tau.
double kink_error(double rate, double tau, double since_kink) {
  return 0.5 * kDt * kDt * rate / tau * std::exp(-since_kink / tau) + 1e-9;
}

TEST(Actuators, FirstOrderStepFollowsTheExponential) {
  const double tau = 0.1, cmd = 0.1;
  Scenario s = cruise(aerosonde_with("elevator_time_constant_s = 0.1"));
  Simulation sim(s);
  EXPECT_EQ(position(sim, Control::Elevator), 0.0);
  step_command(sim, Control::Elevator, cmd);
  for (double after : {0.05, 0.1, 0.2, 0.5}) {
    const double t = run_to(sim, after);
    // RK4 on the lag, dt / tau = 0.078: (dt/tau)^5 / 120 = 2.4e-8 of the remaining error per
    // step, at most 1.1e-8 rad accumulated.
    EXPECT_NEAR(position(sim, Control::Elevator), cmd * (1.0 - std::exp(-t / tau)), 5e-8) << t;
    EXPECT_DOUBLE_EQ(sim.evaluate_now().surfaces[Control::Elevator], position(sim, Control::Elevator));
  }
}

TEST(Actuators, RateLimitedStepRampsAtTheRate) {
  // 20 deg/s alone: the ramp, then the lag of kRateLimitTimeConstant for the last rate x tau.
  const double rate = 20.0 * kDegToRad, cmd = 10.0 * kDegToRad, tau = 1.0 / 20.2;
  Scenario s = cruise(aerosonde_with("elevator_rate_limit_degps = 20.0"));
  Simulation sim(s);
  step_command(sim, Control::Elevator, cmd);
  const double t_arrive = cmd / rate;      // 0.5 s: the command's time at the rate
  const double t_kink = t_arrive - tau;    // the ramp hands over to the lag
  for (double after : {0.1, 0.3, t_kink - 0.01}) {
    const double t = run_to(sim, after);
    EXPECT_NEAR(position(sim, Control::Elevator), rate * t, 1e-12) << t;
  }
  // After the kink: target - rate tau exp(-(t - t_kink) / tau).
  for (double after : {t_arrive, t_arrive + 0.1, t_arrive + 0.5}) {
    const double t = run_to(sim, after);
    const double expected = cmd - rate * tau * std::exp(-(t - t_kink) / tau);
    EXPECT_NEAR(position(sim, Control::Elevator), expected, kink_error(rate, tau, t - t_kink)) << t;
  }
}

TEST(Actuators, RateLimitAndTimeConstantTogether) {
  // A 10 deg step under 20 deg/s and tau = 1/16 s: the lag asks for 160 deg/s at first, so the
  // rate limit holds until the error is 20 x 1/16 = 1.25 deg (at 0.4375 s, a step boundary),
  // then the lag closes it.
  const double rate = 20.0 * kDegToRad, tau = 0.0625, cmd = 10.0 * kDegToRad;
  Scenario s = cruise(aerosonde_with("elevator_rate_limit_degps = 20.0\nelevator_time_constant_s = 0.0625"));
  Simulation sim(s);
  step_command(sim, Control::Elevator, cmd);
  const double t_kink = (cmd - rate * tau) / rate;
  EXPECT_DOUBLE_EQ(t_kink, 0.4375);
  double t = run_to(sim, 0.25);
  EXPECT_NEAR(position(sim, Control::Elevator), rate * t, 1e-12);
  t = run_to(sim, t_kink);
  EXPECT_NEAR(position(sim, Control::Elevator), cmd - rate * tau, 1e-12);
  // RK4 on the lag from a step boundary, dt / tau = 1/8: 2e-7 of the remaining 0.022 rad per step.
  for (double after : {0.5, 0.6, 0.8}) {
    t = run_to(sim, after);
    EXPECT_NEAR(position(sim, Control::Elevator), cmd - rate * tau * std::exp(-(t - t_kink) / tau), 1e-7) << t;
  }
}

TEST(Actuators, FlapTransitionTakesItsTimeForTheFullTravel) {
  // 0 to 30 deg in 10 s: 3 deg/s.
  Scenario s = cruise(aerosonde_with("flap_limits_deg = [0.0, 30.0]\nflap_transition_time_s = 10.0"));
  Simulation sim(s);
  step_command(sim, Control::Flap, 30.0 * kDegToRad);
  run_to(sim, 5.0);
  EXPECT_NEAR(position(sim, Control::Flap), 15.0 * kDegToRad, 1e-12);
  // At 10 s it is rate x tau / e short of the full travel (the lag's tail, docs).
  const double tau = 1.0 / 20.2, rate = 3.0 * kDegToRad;
  run_to(sim, 10.0);
  EXPECT_NEAR(position(sim, Control::Flap), 30.0 * kDegToRad - rate * tau * std::exp(-1.0), kink_error(rate, tau, tau));
  run_to(sim, 11.0);
  EXPECT_NEAR(position(sim, Control::Flap), 30.0 * kDegToRad, 1e-7);
  EXPECT_NEAR(sim.evaluate_now().surfaces[Control::Flap], 30.0 * kDegToRad, 1e-7);
}

TEST(Actuators, GearRetractionTakesItsTimeAndTheDragFollowsTheGear) {
  // Gear down at the start (settled), retracted from kStepAt over 4 s; CD_gear = 0.02.
  Scenario s = cruise(aerosonde_with("gear_transition_time_s = 4.0", "CD_gear_per_frac = 0.02"));
  s.base_controls[Control::Gear] = 1.0;
  Simulation sim(s);
  EXPECT_EQ(position(sim, Control::Gear), 1.0);
  step_command(sim, Control::Gear, 0.0);
  for (double after : {1.0, 2.0, 3.0}) {
    const double t = run_to(sim, after);
    const double gear = 1.0 - t / 4.0;
    EXPECT_NEAR(position(sim, Control::Gear), gear, 1e-12) << t;
    // CD by hand: the published Aerosonde's (analysis_test_support.hpp: C_Dp + (C_L0 + C_Lalpha
    // alpha)^2 / (pi e AR) + C_Ddelta_e delta_e; C_Dq = 0) + CD_gear gear.
    const Evaluation ev = sim.evaluate_now();
    const double cd = testing::aerosonde::cd(ev.air.alpha, ev.surfaces[Control::Elevator]) + 0.02 * gear;
    EXPECT_NEAR(ev.coefficients[int(Coef::CD)], cd, 1e-11) << t;
  }
  run_to(sim, 5.0);
  EXPECT_NEAR(position(sim, Control::Gear), 0.0, 1e-7);
}

TEST(Actuators, TrimInputsAddToThePositionAndTheSumIsClamped) {
  const AircraftModelPtr m = aerosonde_with(
      "elevator_trim_limits_deg = [-10.0, 10.0]\naileron_trim_limits_deg = [-5.0, 5.0]\n"
      "rudder_trim_limits_deg = [-5.0, 5.0]\nelevator_time_constant_s = 0.1");
  Controls u;
  const auto set = [&](Control c, double deg) { u[c] = deg * kDegToRad; };
  set(Control::Elevator, 5.0);
  set(Control::ElevatorTrim, 8.0);
  set(Control::Aileron, 2.0);
  set(Control::AileronTrim, 9.0);   // clamped to its own 5 deg first
  set(Control::Rudder, 28.0);
  set(Control::RudderTrim, 4.0);    // 32 deg: clamped to the rudder's 30 deg
  const Controls p = settled_surfaces(*m, u);
  EXPECT_NEAR(p[Control::Elevator], 13.0 * kDegToRad, 1e-15);
  EXPECT_NEAR(p[Control::Aileron], 7.0 * kDegToRad, 1e-15);
  EXPECT_NEAR(p[Control::Rudder], 30.0 * kDegToRad, 1e-15);
  set(Control::Elevator, 25.0);      // 33 deg: clamped to 30
  EXPECT_NEAR(settled_surfaces(*m, u)[Control::Elevator], 30.0 * kDegToRad, 1e-15);
  // With dynamics the sum is the actuator's target: settled, the state holds it.
  State x(m->layout);
  settle_actuators(*m, u, x);
  EXPECT_NEAR(x.x[std::size_t(m->layout.actuator[int(Control::Elevator)])], 30.0 * kDegToRad, 1e-15);
  EXPECT_NEAR(surface_positions(*m, x, u)[Control::Elevator], 30.0 * kDegToRad, 1e-15);
  // And the aerodynamics see the sum: Cm = Cm0 + Cm_alpha alpha + Cm_elevator (elevator + trim).
  Scenario s = cruise(m);
  set(Control::Elevator, -3.0);
  set(Control::ElevatorTrim, 1.0);
  s.base_controls = u;
  Simulation sim(s);
  const Evaluation ev = sim.evaluate_now();
  const double cm = 0.0135 - 2.74 * ev.air.alpha - 0.99 * (-2.0 * kDegToRad);
  EXPECT_NEAR(ev.coefficients[int(Coef::Cm)], cm, 1e-12);
}

TEST(Actuators, AChannelWithoutDynamicsIsItsCommandAtOnce) {
  const AircraftModelPtr m = aerosonde_with("elevator_trim_limits_deg = [-5.0, 5.0]");
  // No state of its own: the layout gives it none.
  EXPECT_EQ(m->layout.actuator[int(Control::Elevator)], -1);
  State x(m->layout);
  Controls u;
  u[Control::Elevator] = 20.0 * kDegToRad;
  u[Control::Throttle] = 0.7;
  Controls p = surface_positions(*m, x, u);
  EXPECT_EQ(p[Control::Elevator], 20.0 * kDegToRad);
  // A command past the limits stops at the limit (30 deg), with or without the trim input.
  u[Control::Elevator] = 40.0 * kDegToRad;
  u[Control::ElevatorTrim] = 3.0 * kDegToRad;
  p = surface_positions(*m, x, u);
  EXPECT_NEAR(p[Control::Elevator], 30.0 * kDegToRad, 1e-15);
  u[Control::ElevatorTrim] = -3.0 * kDegToRad;
  EXPECT_NEAR(surface_positions(*m, x, u)[Control::Elevator], 30.0 * kDegToRad, 1e-15);
  // Only the trim diagnosis's model copy lets it through (to say how far past the limit a trim
  // would need it), and there the trim input does not push it further out.
  AircraftModel unlimited = *m;
  unlimited.enforce_control_limits = false;
  u[Control::ElevatorTrim] = 3.0 * kDegToRad;
  EXPECT_NEAR(surface_positions(unlimited, x, u)[Control::Elevator], 40.0 * kDegToRad, 1e-15);
  u[Control::ElevatorTrim] = -3.0 * kDegToRad;
  EXPECT_NEAR(surface_positions(unlimited, x, u)[Control::Elevator], 37.0 * kDegToRad, 1e-15);
  EXPECT_EQ(p[Control::Throttle], 0.7);
  StateDerivative xdot(m->layout);
  std::fill(xdot.x.begin(), xdot.x.end(), 1.0);
  actuator_rates(*m, x, u, xdot);
  for (double r : xdot.x) EXPECT_EQ(r, 1.0);  // nothing written: no channel of it has dynamics
}

TEST(Actuators, ParsedSettingsAreInSI) {
  const AircraftModelPtr m = aerosonde_with(
      "elevator_rate_limit_radps = 1.5\nthrottle_rate_limit_fracps = 0.5\nrudder_time_constant_s = 0.08\n"
      "flap_limits_deg = [-10.0, 40.0]\nflap_transition_time_s = 25.0");
  EXPECT_EQ(m->actuators[int(Control::Elevator)].rate_limit, 1.5);
  EXPECT_EQ(m->actuators[int(Control::Throttle)].rate_limit, 0.5);
  EXPECT_EQ(m->actuators[int(Control::Rudder)].time_constant, 0.08);
  EXPECT_NEAR(m->actuators[int(Control::Flap)].rate_limit, 2.0 * kDegToRad, 1e-15);
  EXPECT_FALSE(m->actuators[int(Control::Aileron)].dynamic());
}

}  // namespace
}  // namespace fdmkit
