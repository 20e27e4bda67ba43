// Surfaces stay inside the aircraft's [controls] limits whatever is commanded, and the run says
// how long each channel was held at a limit. Oracles: the file's own limits (elevator +-30 deg in
// aircraft/aerosonde.toml) and the doublet's duration (2 x half_period_s), to within one step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "fdmkit/dynamics/actuators.hpp"
#include "fdmkit/analysis/prepare.hpp"
#include "fdmkit/io/scenario_toml.hpp"
#include "fdmkit/io/toml_reader.hpp"
#include "fdmkit/math/units.hpp"
#include "fdmkit/run/run.hpp"
#include "fdmkit/sim/simulation.hpp"
#include "support/bundled_files.hpp"
#include "support/csv_table.hpp"

namespace fdmkit {
namespace {

using testing::read_text;
using testing::replace_line;
using testing::source_dir;

constexpr double kLimit = 30.0 * units::kDegToRad;  // elevator_limits_deg = [-30.0, 30.0]

// aircraft/aerosonde_cruise.toml with its elevator doublet's amplitude replaced (and the aircraft
// file replaced, when given), written into `dir`.
std::string cruise_with_doublet(const testing::TempDir& dir, double amplitude_deg, const std::string& aircraft = "") {
  std::string text = read_text(source_dir() + "/scenarios/aerosonde_cruise.toml");
  text = replace_line(text, "amplitude = 2.0", "amplitude = " + std::to_string(amplitude_deg));
  text = replace_line(text, "aircraft =", "aircraft = '" + (aircraft.empty() ? source_dir() + "/aircraft/aerosonde.toml" : aircraft) + "'");
  text = replace_line(text, "duration_s =", "duration_s = 8.0");
  text = replace_line(text, "file =", "file = '" + dir.file("run.csv") + "'");
  text = replace_line(text, "rate_hz =", "rate_hz = 200.0");  // every step of 0.005 s
  return dir.write("cruise.toml", text);
}

// Inside the limits to 1e-12; at both stops to `reach` (an actuator's lag approaches its stop
// exponentially, a channel without one is there at once).
void expect_limits_held(const std::string& csv, double reach = 1e-12) {
  const testing::CsvTable t = testing::read_csv(csv);
  const std::vector<double> pos = t.values("elevator_pos_rad");
  ASSERT_FALSE(pos.empty());
  const auto [lo, hi] = std::minmax_element(pos.begin(), pos.end());
  EXPECT_GE(*lo, -kLimit - 1e-12) << units::to_deg(*lo) << " deg";
  EXPECT_LE(*hi, kLimit + 1e-12) << units::to_deg(*hi) << " deg";
  // It does reach both stops: the doublet drives it there.
  EXPECT_NEAR(*lo, -kLimit, reach);
  EXPECT_NEAR(*hi, kLimit, reach);
}

TEST(ControlLimits, A200DegDoubletKeepsTheElevatorInsideItsLimitsAndIsReportedSaturated) {
  testing::TempDir dir("control_limits");
  const Scenario s = prepare(load_scenario(cruise_with_doublet(dir, 200.0)));
  const RunSummary r = run_scenario(s);
  EXPECT_EQ(r.status, StepStatus::Ok);
  expect_limits_held(r.csv_path);
  // Saturated for the whole doublet (+200 deg then -200 deg, 0.5 s each), within one step.
  const double doublet_s = 2 * 0.5;
  EXPECT_NEAR(r.saturated_s[int(Control::Elevator)], doublet_s, s.dt + 1e-12);
  EXPECT_EQ(r.saturated_s[int(Control::Aileron)], 0.0);  // its 3 deg doublet stays inside +-30 deg
  const nlohmann::json j = nlohmann::json::parse(read_text(r.sidecar_path));
  ASSERT_TRUE(j.contains("saturated_s")) << j.dump(2);
  EXPECT_NEAR(j["saturated_s"]["elevator_rad"].get<double>(), doublet_s, s.dt + 1e-12);
  EXPECT_FALSE(j["saturated_s"].contains("aileron_rad"));
}

TEST(ControlLimits, AnActuatedElevatorStopsAtItsLimitsToo) {
  testing::TempDir dir("control_limits_actuated");
  std::string a = read_text(source_dir() + "/aircraft/aerosonde.toml");
  a = replace_line(a, "elevator_limits_deg =", "elevator_limits_deg = [-30.0, 30.0]\nelevator_rate_limit_degps = 600.0");
  const std::string aircraft = dir.write("a.toml", a);
  const Scenario s = prepare(load_scenario(cruise_with_doublet(dir, 200.0, aircraft)));
  ASSERT_GE(s.aircraft->layout.actuator[int(Control::Elevator)], 0);
  const RunSummary r = run_scenario(s);
  EXPECT_EQ(r.status, StepStatus::Ok);
  expect_limits_held(r.csv_path, 2e-4);  // 0.5 s at the stop closes all but ~1e-4 rad of the lag
  EXPECT_NEAR(r.saturated_s[int(Control::Elevator)], 1.0, s.dt + 1e-12);
}

TEST(ControlLimits, ADoubletInsideTheLimitsIsNotSaturated) {
  testing::TempDir dir("control_limits_inside");
  const RunSummary r = run_scenario(prepare(load_scenario(cruise_with_doublet(dir, 2.0))));
  for (double v : r.saturated_s) EXPECT_EQ(v, 0.0);
}

TEST(ControlLimits, ABaseControlPastTheLimitsIsHeldAtTheStopAndCounted) {
  // The path of UDP, Python set_control and batch controls: the base controls.
  testing::TempDir dir("control_limits_base");
  const Scenario s = prepare(load_scenario(cruise_with_doublet(dir, 2.0)));
  Simulation sim(s);
  Controls u = sim.base_controls();
  u[Control::Elevator] = units::deg(-200.0);
  u[Control::Throttle] = 3.0;  // throttle_limits_frac = [0.0, 1.0]
  sim.set_base_controls(u);
  const std::int64_t n = 400;
  for (std::int64_t i = 0; i < n; ++i) {
    ASSERT_EQ(sim.step(), StepStatus::Ok);
    const Evaluation& ev = sim.evaluation_now();
    ASSERT_GE(ev.surfaces[Control::Elevator], -kLimit - 1e-12);
    ASSERT_LE(ev.surfaces[Control::Throttle], 1.0);
  }
  EXPECT_EQ(sim.saturated_steps()[int(Control::Elevator)], n);
  EXPECT_EQ(sim.saturated_steps()[int(Control::Throttle)], n);
  EXPECT_NEAR(sim.saturated_time_s(Control::Elevator), n * s.dt, 1e-12);
  sim.reset();
  EXPECT_EQ(sim.saturated_steps()[int(Control::Elevator)], 0);
}

TEST(ControlLimits, TheTrimDiagnosisStillSeesPastTheLimits) {
  // The model copy of the trim diagnosis lets a command through past the limits; the flight
  // model does not.
  const Scenario s = prepare(load_scenario(source_dir() + "/scenarios/aerosonde_cruise.toml"));
  AircraftModel unlimited = *s.aircraft;
  unlimited.enforce_control_limits = false;
  Controls u;
  u[Control::Elevator] = units::deg(40.0);
  EXPECT_NEAR(actuator_target(unlimited, u, int(Control::Elevator)), units::deg(40.0), 1e-15);
  EXPECT_NEAR(actuator_target(*s.aircraft, u, int(Control::Elevator)), kLimit, 1e-15);
  EXPECT_TRUE(actuator_saturated(*s.aircraft, u, int(Control::Elevator)));
}

}  // namespace
}  // namespace fdmkit
