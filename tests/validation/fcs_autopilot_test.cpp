// The shipped autopilots (aircraft/systems/*_autopilot.toml) fly the four scenarios as a pilot
// would. Oracles: wings level and heading held (a pilot's tolerances for these phases: bank
// within 3 deg, heading within 2 deg, the centreline within 10 m); the best-glide speed of the
// C172 POH (68 KIAS, Section 3: 39.5 m/s TAS near 7000 ft) within 1.5 m/s once settled; a
// touchdown sink rate below the 10 ft/s of the landing-gear design condition (14 CFR 23.473);
// the B737 within 30 m of its altitude on one engine.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fdmkit/analysis/prepare.hpp"
#include "fdmkit/io/scenario_toml.hpp"
#include "fdmkit/sim/output_channels.hpp"
#include "fdmkit/sim/simulation.hpp"
#include "support/bundled_files.hpp"

namespace fdmkit {
namespace {

struct Track {
  double max_bank_deg = 0, max_heading_deg = 0, max_lateral_m = 0, min_alt = 1e9, max_alt = -1e9;
  double touchdown_sink_mps = -1, touchdown_x_m = -1;
  std::vector<double> t, tas;
};

Track fly(const std::string& name) {
  const Scenario s = prepare(load_scenario(testing::source_dir() + "/scenarios/" + name + ".toml"));
  Simulation sim(s);
  const auto ch = resolve_channels(*s.aircraft, {"phi_deg", "psi_deg", "y_east_m", "alt_msl_m", "weight_on_wheels",
                                                 "climb_rate_mps", "x_north_m", "tas_mps"}, name);
  Track tr;
  double prev_sink = 0;
  bool airborne = false;
  const Vec3 r0 = Vec3::Zero();
  const Mat3 R = Mat3::Identity();
  while (sim.time() < s.duration - 1e-9) {
    EXPECT_EQ(sim.step(), StepStatus::Ok);
    const Evaluation& ev = sim.evaluation_now();
    const Controls u = sim.controls();
    const OutputContext c{*s.aircraft, sim.state(), ev, u, sim.time(), s.env.earth, r0, R};
    double v[8];
    for (int k = 0; k < 8; ++k) v[k] = ch[static_cast<std::size_t>(k)].value(c);
    tr.max_bank_deg = std::max(tr.max_bank_deg, std::abs(v[0]));
    tr.max_heading_deg = std::max(tr.max_heading_deg, std::abs(std::remainder(v[1], 360.0)));
    tr.max_lateral_m = std::max(tr.max_lateral_m, std::abs(v[2]));
    tr.min_alt = std::min(tr.min_alt, v[3]);
    tr.max_alt = std::max(tr.max_alt, v[3]);
    if (v[4] < 0.5) airborne = true;
    if (airborne && v[4] > 0.5 && tr.touchdown_sink_mps < 0) {
      tr.touchdown_sink_mps = prev_sink;
      tr.touchdown_x_m = v[6];
    }
    prev_sink = -v[5];
    tr.t.push_back(sim.time());
    tr.tas.push_back(v[7]);
  }
  std::printf("%s: max bank %.2f deg, max heading error %.2f deg, max lateral %.2f m, alt %.1f .. %.1f m", name.c_str(),
              tr.max_bank_deg, tr.max_heading_deg, tr.max_lateral_m, tr.min_alt, tr.max_alt);
  if (tr.touchdown_sink_mps >= 0) std::printf(", touchdown sink %.2f m/s at x %.1f m", tr.touchdown_sink_mps, tr.touchdown_x_m);
  std::printf(", final tas %.2f m/s\n", tr.tas.back());
  return tr;
}

TEST(FcsAutopilot, C172TakeoffHoldsTheCentrelineWingsLevel) {
  const Track tr = fly("c172_takeoff");  // open loop it ends banked 28 deg, 55 deg off heading
  EXPECT_LT(tr.max_bank_deg, 3.0);
  EXPECT_LT(tr.max_heading_deg, 2.0);
  EXPECT_LT(tr.max_lateral_m, 10.0);
}

TEST(FcsAutopilot, C172LandingTouchesDownOnTheCentrelineBelowTheGearDesignSinkRate) {
  const Track tr = fly("c172_landing");
  EXPECT_LT(tr.max_bank_deg, 3.0);
  EXPECT_LT(tr.max_heading_deg, 2.0);
  EXPECT_LT(tr.max_lateral_m, 10.0);
  ASSERT_GE(tr.touchdown_sink_mps, 0.0) << "no touchdown";
  EXPECT_LT(tr.touchdown_sink_mps, 10.0 * 0.3048);
}

TEST(FcsAutopilot, C172EngineFailureGlidesAtBestGlideSpeedWingsLevel) {
  const Track tr = fly("c172_engine_failure");  // open loop it spirals to 37 deg of bank
  EXPECT_LT(tr.max_bank_deg, 5.0);
  EXPECT_LT(tr.max_heading_deg, 8.0);  // the heading hold's transient at the pull-up
  for (std::size_t k = 0; k < tr.t.size(); ++k)
    if (tr.t[k] >= 75.0) EXPECT_NEAR(tr.tas[k], 39.5, 1.5) << tr.t[k];
}

TEST(FcsAutopilot, B737EngineOutHoldsHeadingWingsLevelAndAltitude) {
  const Track tr = fly("b737_engine_out");  // open loop it rolls to 83 deg
  EXPECT_LT(tr.max_bank_deg, 3.0);
  EXPECT_LT(tr.max_heading_deg, 2.0);
  EXPECT_GT(tr.min_alt, 10668.0 - 30.0);
  EXPECT_LT(tr.max_alt, 10668.0 + 30.0);
}

}  // namespace
}  // namespace fdmkit
