// performance::report, the one builder behind `fdmkit perf --json` and fdmkit.perf: the limit
// overrides reach the analyses (the V-n corner speed from its closed form with the new limit; V_D
// becomes 1.25 V_C, 14 CFR 23.335(b), when only V_C is given and V_D would fall below it), route
// (1a) reports say where the model came from (aerosonde.toml's own mass), and an aircraft model
// is not reported in an atmosphere it was not built for.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "fdmkit/analysis/performance/report.hpp"
#include "fdmkit/env/atmosphere.hpp"
#include "fdmkit/io/error.hpp"
#include "fdmkit/io/performance_toml.hpp"
#include "performance_test_models.hpp"

namespace {

namespace perf = fdmkit::performance;
const std::string kSrc = FDMKIT_SOURCE_DIR;

TEST(PerformanceReport, LimitOverridesReachTheVnDiagram) {
  const perf::PerformanceModel m = perf::testing::jet_transport();
  perf::ReportOptions o;
  o.alt_m = 3000.0;
  o.points = 20;
  o.limit_load_factor_positive = 2.5;
  o.max_speed_mps = 400.0;  // above the model's V_D (375): V_D follows as 1.25 V_C
  const nlohmann::json j = perf::report("vn", m, o);
  const double rho = fdmkit::Atmosphere().at_geometric(3000.0).density;
  EXPECT_EQ(double(j["limits"]["positive"]), 2.5);
  EXPECT_NEAR(double(j["speeds"]["corner_speed_mps"]),
              std::sqrt(2 * 2.5 * m.weight_n / (rho * m.wing_area_m2 * m.cl_max)), 1e-6);
  EXPECT_EQ(double(j["speeds"]["cruise_speed_mps"]), 400.0);
  EXPECT_EQ(double(j["speeds"]["dive_speed_mps"]), 1.25 * 400.0);
  o.max_speed_mps = 320.0;  // below it: V_D stays
  EXPECT_EQ(double(perf::report("vn", m, o)["speeds"]["dive_speed_mps"]), m.max_dive_speed_mps);
  EXPECT_FALSE(j["model"].contains("from_aircraft"));
  o.max_dive_speed_mps = 310.0;  // below V_C: the model's own check refuses it
  EXPECT_THROW(perf::report("vn", m, o), fdmkit::ModelError);
}

TEST(PerformanceReport, AircraftSourceIsNamedAndTiedToItsAtmosphere) {
  const perf::PerformanceSource s = perf::load_performance_source(kSrc + "/aircraft/aerosonde.toml", 0.0);
  ASSERT_TRUE(s.aircraft.has_value());
  perf::ReportOptions o;
  o.points = 20;
  const nlohmann::json j = perf::report("stall", s, o);
  EXPECT_EQ(j["model"]["from_aircraft"]["route"], "aircraft model (1a)");
  EXPECT_EQ(double(j["model"]["from_aircraft"]["mass_kg"]), 11.0);  // aerosonde.toml [mass]
  const nlohmann::json r = perf::report("endurance", s, o);
  EXPECT_EQ(r["available"], false);
  o.temperature_offset_k = 15.0;
  EXPECT_THROW(perf::report("stall", s, o), fdmkit::ModelError);
}

}  // namespace
