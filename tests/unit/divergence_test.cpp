// A run that goes non-finite says where it was last finite and why. The model made to diverge is
// the Aerosonde with a pitch damping Cm_q 500 times its own: the pitch-rate mode then has
// lambda = M_q = rho V S c^2 Cm_q / (4 Iyy) (q c / 2V scaling; the short period's other root and
// the coupling through M_alpha / M_q are three orders smaller), about -2600 rad/s at the 25 m/s
// trim, and RK4 with dt = 0.005 s has h lambda = -13, far outside its stability region (-2.785 on
// the real axis). Oracles: that closed form, the last finite time found by stepping the same
// scenario, and a rerun at the suggested step, which must complete.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "fdmkit/analysis/prepare.hpp"
#include "fdmkit/io/scenario_toml.hpp"
#include "fdmkit/sim/divergence.hpp"
#include "fdmkit/run/run.hpp"
#include "support/bundled_files.hpp"
#include "support/cli_runner.hpp"

namespace fdmkit {
namespace {

using testing::read_text;
using testing::replace_line;
using testing::source_dir;

constexpr double kCmq = -20000.0;

struct Diverging {
  testing::TempDir dir{"divergence"};
  std::string scenario;
  Diverging() {
    const std::string a = dir.write(
        "a.toml", replace_line(read_text(source_dir() + "/aircraft/aerosonde.toml"), "Cm_q_per_rad =",
                               fmt::format("Cm_q_per_rad = {}", kCmq)));
    std::string s = read_text(source_dir() + "/scenarios/aerosonde_cruise.toml");
    s = replace_line(s, "aircraft =", "aircraft = '" + a + "'");
    s = replace_line(s, "duration_s =", "duration_s = 3.0");
    s = replace_line(s, "file =", "file = '" + dir.file("run.csv") + "'");
    scenario = dir.write("s.toml", s);
  }
};

// The closed-form pitch-damping eigenvalue at the trim (US 1976 density at 300 m, TAS 25 m/s).
double pitch_damping_lambda() {
  const double h = 300.0 * 6356766.0 / (6356766.0 + 300.0);  // geopotential
  const double T = 288.15 - 0.0065 * h;
  const double rho = 1.225 * std::pow(T / 288.15, 9.80665 * 0.0289644 / (8.3144598 * 0.0065) - 1.0);
  const double V = 25.0, S = 0.55, c = 0.18994, Iyy = 1.135;
  return rho * V * S * c * c * kCmq / (4.0 * Iyy);
}

TEST(Divergence, TheReportNamesTheLastFiniteTimeAndAStepInsideTheStabilityLimit) {
  const Diverging d;
  const Scenario s = prepare(load_scenario(d.scenario));
  // The last finite time, by stepping the same scenario.
  double t_last = -1.0;
  {
    Simulation sim(s);
    StepStatus st = StepStatus::Ok;
    while (st == StepStatus::Ok && sim.time() < s.duration) {
      t_last = sim.time();
      st = sim.step();
    }
    ASSERT_EQ(st, StepStatus::NonFiniteState) << "the model was meant to diverge";
    EXPECT_NEAR(sim.last_finite_time(), t_last, 1e-12);
    EXPECT_TRUE(sim.last_finite_state().all_finite());
  }
  const RunSummary r = run_scenario(s);
  ASSERT_EQ(r.status, StepStatus::NonFiniteState);
  EXPECT_NEAR(r.last_finite_time_s, t_last, 1e-12);
  EXPECT_NE(r.divergence.find(fmt::format("Last finite state at t = {:.6g} s", t_last)), std::string::npos) << r.divergence;
  // The final numbers are those of the last finite state (far into the divergence by then), not zeros.
  EXPECT_TRUE(std::isfinite(r.final_position.alt));
  EXPECT_NE(r.final_position.alt, 0.0);
  EXPECT_GT(r.final_tas_mps, 0.0);
  // The fastest mode and the step it allows: 2.785 / |lambda| with lambda from the closed form.
  const double lambda = pitch_damping_lambda();
  const double limit = 2.785 / std::abs(lambda);
  EXPECT_NEAR(r.suggested_dt_s, 0.5 * limit, 0.02 * 0.5 * limit) << r.divergence << "\nlambda " << lambda;
  EXPECT_NE(r.divergence.find("dt = 0.005 s is above the stability limit ~2.8/|lambda_max| = "), std::string::npos)
      << r.divergence;
  EXPECT_NE(r.divergence.find(fmt::format("try --dt-s {:.3g}", r.suggested_dt_s)), std::string::npos) << r.divergence;
  EXPECT_NE(r.divergence.find("of RK4"), std::string::npos) << r.divergence;
  // The sidecar records it.
  const nlohmann::json j = nlohmann::json::parse(read_text(r.sidecar_path));
  EXPECT_EQ(j["status"], "stopped: the state became non-finite");
  EXPECT_NEAR(j["last_finite"]["time_s"].get<double>(), t_last, 1e-12);
  EXPECT_NEAR(j["suggested_dt_s"].get<double>(), r.suggested_dt_s, 1e-15);
  EXPECT_EQ(j["divergence"], r.divergence);
  // The suggested step does fly it.
  Scenario finer = s;
  finer.dt = r.suggested_dt_s;
  finer.duration = 1.0;
  finer.output.file.clear();
  EXPECT_EQ(run_scenario(finer).status, StepStatus::Ok);
}

TEST(Divergence, TheCommandPrintsTheLastFiniteStateAndExitsWithOne) {
  const Diverging d;
  const testing::CliResult r = testing::run_fdmkit("run '" + d.scenario + "'", testing::Stderr::Separate);
  EXPECT_EQ(r.status, 1) << r.out << r.err;  // a failed run on valid input (docs/errors.md)
  EXPECT_EQ(r.out.find("final: lat 0.000000 deg"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("last finite state at t = "), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("is above the stability limit ~2.8/|lambda_max|"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("try --dt-s "), std::string::npos) << r.err;
}

TEST(Divergence, TheFastestModeOfTheBundledAerosondeIsFarInsideTheStep) {
  // The unmodified aircraft: the pitch damping alone gives |lambda| ~ 5 rad/s; its fastest mode
  // (the roll subsidence or short period, a few rad/s to some tens) allows steps of 0.05 s and more.
  const Scenario s = prepare(load_scenario(source_dir() + "/scenarios/aerosonde_cruise.toml"));
  Simulation sim(s);
  const FastestMode m = fastest_mode(sim.model(), sim.environment(), sim.state(), sim.controls(), 0.0);
  ASSERT_TRUE(m.found);
  EXPECT_LT(m.magnitude * s.dt, 2.785);
  EXPECT_GT(m.magnitude, 1.0);
}

}  // namespace
}  // namespace fdmkit
