// The TOML parameter-set reader: the bundled files load, units in the keys are converted, and
// every kind of bad input is rejected with the file, line, key and what was expected.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "fdmkit/io/performance_toml.hpp"
#include "fdmkit/io/error.hpp"

namespace fdmkit::performance {
namespace {

const std::string kDir = std::string(FDMKIT_SOURCE_DIR) + "/aircraft/perf/";

// A valid jet file; tests break one thing at a time.
const std::string kJet = R"(name = "t"
weight_n = 711235.0
wing_area_m2 = 145.0
aspect_ratio = 7.67
oswald_efficiency = 0.8
cd0 = 0.017
cl_max = 1.4
cl_min = -2.0
engine = "jet"
thrust_available_n = 186825
tsfc_per_h = 0.8
fuel_mass_kg = 15000.0
limit_load_factor_positive = 4.0
limit_load_factor_negative = -2.0
max_speed_mps = 300.0
)";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return text.replace(pos, from.size(), to);
}

// Expects a ModelError whose message contains every fragment.
void expect_error(const std::string& text, std::initializer_list<std::string> fragments) {
  try {
    parse_performance_model(text, "test.toml");
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const ModelError& e) {
    const std::string what = e.what();
    for (const auto& f : fragments) EXPECT_NE(what.find(f), std::string::npos) << what << "\nlacks: " << f;
  }
}

TEST(PerformanceParameterFile, BundledModelsLoad) {
  const PerformanceModel jet = load_performance_model(kDir + "jet_transport.toml");
  EXPECT_EQ(jet.propulsion.kind, EngineKind::jet);
  EXPECT_DOUBLE_EQ(jet.weight_n, 711235.0);
  EXPECT_DOUBLE_EQ(jet.propulsion.thrust_sl_n, 186825.0);
  EXPECT_EQ(jet.flaps.size(), 2u);
  const PerformanceModel prop = load_performance_model(kDir + "light_propeller.toml");
  EXPECT_EQ(prop.propulsion.kind, EngineKind::propeller);
  EXPECT_EQ(prop.propulsion.propeller_thrust, PropellerThrust::linear);
  const PerformanceModel glider = load_performance_model(kDir + "sailplane.toml");
  EXPECT_EQ(glider.propulsion.kind, EngineKind::none);
  EXPECT_FALSE(glider.has_engine());
}

TEST(PerformanceParameterFile, UnitsInKeysAreConverted) {
  const PerformanceModel m = parse_performance_model(kJet, "t");
  // 0.8 N of fuel per N of thrust per hour = 0.8 / (3600 g0) kg per N per s.
  EXPECT_NEAR(m.propulsion.tsfc_kg_per_n_s, 0.8 / (3600.0 * 9.80665), 1e-18);
  const PerformanceModel s = parse_performance_model(replace(kJet, "tsfc_per_h = 0.8", "tsfc_per_s = 2e-4"), "t");
  EXPECT_NEAR(s.propulsion.tsfc_kg_per_n_s, 2e-4 / 9.80665, 1e-18);
  // Propeller: 0.45 lb/(hp h) = 0.45 * 0.45359237 kg / (745.69987 W * 3600 s).
  const std::string prop =
      replace(kJet, "engine = \"jet\"\nthrust_available_n = 186825\ntsfc_per_h = 0.8\nfuel_mass_kg = 15000.0",
              "engine = \"propeller\"\nshaft_power_w = 119312.0\npropeller_efficiency = 0.8\n"
              "static_thrust_n = 2600.0\npsfc_lb_per_hp_h = 0.45\nfuel_mass_kg = 100.0");
  const PerformanceModel p = parse_performance_model(prop, "t");
  EXPECT_NEAR(p.propulsion.psfc_kg_per_w_s, 0.45 * 0.45359237 / (745.69987158227022 * 3600.0), 1e-20);
  // Defaults: V_D = 1.25 V_C; density exponent 1; lift slope from the DATCOM formula.
  EXPECT_DOUBLE_EQ(m.max_dive_speed_mps, 375.0);
  EXPECT_DOUBLE_EQ(m.propulsion.thrust_density_exponent, 1.0);
  const double a = 2 * M_PI * 7.67 / (2 + std::sqrt(4 + 7.67 * 7.67));
  EXPECT_NEAR(m.lift_curve_slope_per_rad, a, 1e-12);
}

TEST(PerformanceParameterFile, FlapSettings) {
  const PerformanceModel m = parse_performance_model(
      kJet + "[[flap]]\nname = \"takeoff\"\ndeflection_deg = 15\ncl_max = 2.2\n"
             "[[flap]]\nname = \"landing\"\ncl_max = 2.8\n", "t");
  ASSERT_EQ(m.flaps.size(), 2u);
  EXPECT_EQ(m.flaps[0].name, "takeoff");
  EXPECT_DOUBLE_EQ(m.flaps[0].deflection_deg, 15.0);
  EXPECT_DOUBLE_EQ(m.flaps[1].cl_max, 2.8);
}

TEST(PerformanceParameterFile, UnknownKeyNamesLineAndKey) {
  expect_error(kJet + "wingspan_m = 32.9\n", {"test.toml:16", "wingspan_m", "unknown key"});
  expect_error(kJet + "[[flap]]\nname = \"a\"\ncl_max = 2.0\ncolour = 1\n", {"test.toml:19", "flap[0].colour", "unknown key"});
}

TEST(PerformanceParameterFile, WrongTypesAreRejected) {
  expect_error(replace(kJet, "weight_n = 711235.0", "weight_n = \"heavy\""), {"test.toml:2", "weight_n", "expected a number, got a string"});
  expect_error(replace(kJet, "engine = \"jet\"", "engine = 3"), {"test.toml:9", "engine", "expected a string, got an integer"});
  expect_error(kJet + "flap = 2\n", {"flap", "expected an array of tables"});
}

TEST(PerformanceParameterFile, BadValuesAreRejected) {
  expect_error(replace(kJet, "weight_n = 711235.0", "weight_n = 0.0"), {"test.toml:2", "weight_n", "expected a value > 0"});
  expect_error(replace(kJet, "weight_n = 711235.0", "weight_n = -5"), {"weight_n", "> 0"});
  expect_error(replace(kJet, "aspect_ratio = 7.67", "aspect_ratio = 0.0"), {"test.toml:4", "aspect_ratio", "> 0"});
  expect_error(replace(kJet, "oswald_efficiency = 0.8", "oswald_efficiency = 1.2"), {"test.toml:5", "oswald_efficiency", "(0, 1]"});
  expect_error(replace(kJet, "oswald_efficiency = 0.8", "oswald_efficiency = 0"), {"oswald_efficiency", "(0, 1]"});
  expect_error(replace(kJet, "cd0 = 0.017", "cd0 = nan"), {"cd0", "finite"});
  expect_error(replace(kJet, "cl_min = -2.0", "cl_min = 0.5"), {"test.toml:8", "cl_min", "negative"});
  expect_error(replace(kJet, "limit_load_factor_positive = 4.0", "limit_load_factor_positive = 0.5"), {"limit_load_factor_positive", ">= 1"});
  expect_error(replace(kJet, "limit_load_factor_negative = -2.0", "limit_load_factor_negative = 1"), {"limit_load_factor_negative", "<= 0"});
  expect_error(kJet + "max_dive_speed_mps = 200.0\n", {"test.toml:16", "max_dive_speed_mps", ">= max_speed_mps"});
  expect_error(replace(kJet, "fuel_mass_kg = 15000.0", "fuel_mass_kg = 80000.0"), {"test.toml:12", "fuel_mass_kg", "below weight_n"});
  expect_error(replace(kJet, "thrust_available_n = 186825", "thrust_available_n = -1"), {"test.toml:10", "thrust_available_n", "> 0"});
  expect_error(kJet + "thrust_density_exponent = 3\n", {"thrust_density_exponent", "[0, 2]"});
  expect_error(kJet + "[[flap]]\nname = \"a\"\ncl_max = -1\n", {"flap[0].cl_max", "> 0"});
  expect_error(kJet + "[[flap]]\nname = \"a\"\ncl_max = 2\n[[flap]]\nname = \"a\"\ncl_max = 3\n", {"flap[1].name", "unique"});
}

TEST(PerformanceParameterFile, MissingAndInconsistentKeys) {
  expect_error(replace(kJet, "cd0 = 0.017\n", ""), {"cd0", "missing key"});
  expect_error(replace(kJet, "engine = \"jet\"", "engine = \"rocket\""), {"engine", "\"jet\", \"propeller\" or \"none\"", "rocket"});
  expect_error(kJet + "psfc_lb_per_hp_h = 0.45\n", {"psfc_lb_per_hp_h", "not used with engine = \"jet\""});
  expect_error(kJet + "tsfc_per_s = 2e-4\n", {"tsfc_per_s", "only one of"});
  expect_error(replace(kJet, "tsfc_per_h = 0.8\n", ""), {"fuel_mass_kg", "specific fuel consumption"});
  expect_error(kJet + "lift_curve_slope_per_rad = 5\nsweep_half_chord_deg = 30\n", {"sweep_half_chord_deg", "not both"});
  const std::string glider = replace(kJet, "engine = \"jet\"\nthrust_available_n = 186825\ntsfc_per_h = 0.8\nfuel_mass_kg = 15000.0\n",
                                     "engine = \"none\"\n");
  EXPECT_NO_THROW(parse_performance_model(glider, "t"));
  expect_error(glider + "thrust_available_n = 5\n", {"thrust_available_n", "not used with engine = \"none\""});
}

TEST(PerformanceParameterFile, SyntaxErrorAndMissingFile) {
  expect_error(kJet + "cl_max = = 3\n", {"test.toml:16", "TOML syntax"});
  try {
    load_performance_model("/nonexistent/x.toml");
    ADD_FAILURE();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.toml: cannot open"), std::string::npos) << e.what();
  }
}

TEST(PerformanceParameterFile, ValidateRejectsProgrammaticModels) {
  PerformanceModel m = parse_performance_model(kJet, "t");
  m.source_file = "built.toml";
  m.wing_area_m2 = -1;
  try {
    validate(m);
    ADD_FAILURE();
  } catch (const ModelError& e) {
    EXPECT_EQ(std::string(e.what()), "built.toml: key 'wing_area_m2': expected a value > 0, got -1");
  }
}

}  // namespace
}  // namespace fdmkit::performance
