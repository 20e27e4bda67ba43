// compile_scenario with an already compiled aircraft: the model is used as it is (one model,
// many scenarios), the table's aircraft key is not read, and the scenario's control values are
// checked against the given model's limits.
#include <gtest/gtest.h>

#include <string>

#include "fdmkit/io/aircraft_toml.hpp"
#include "fdmkit/io/error.hpp"
#include "fdmkit/io/scenario_toml.hpp"

namespace fdmkit {
namespace {

const std::string kNavion = std::string(FDMKIT_SOURCE_DIR) + "/aircraft/navion.toml";

toml::table scenario(const std::string& extra) {
  const std::string text = extra + "duration_s = 1.0\ndt_s = 0.01\n[environment]\nearth = \"flat\"\n"
                                   "[initial]\nalt_msl_m = 1000.0\ntas_mps = 50.0\n";
  return toml::parse(text, std::string_view("s.toml"));
}

TEST(ScenarioGivenAircraft, TheGivenModelIsSharedAndTheKeyNotRead) {
  const AircraftModelPtr m = load_aircraft(kNavion);
  const Scenario a = compile_scenario(scenario(""), "a.toml", ".", m);
  const Scenario b = compile_scenario(scenario("aircraft = \"no/such/file.toml\"\n"), "b.toml", ".", m);
  EXPECT_EQ(a.aircraft.get(), m.get());  // the same object: nothing recompiled
  EXPECT_EQ(b.aircraft.get(), m.get());
  EXPECT_EQ(a.aircraft_file, m->source_file);
}

TEST(ScenarioGivenAircraft, WithoutAModelTheKeyIsRequired) {
  try {
    compile_scenario(scenario(""), "s.toml", ".");
    FAIL() << "expected a ModelError";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.key(), "aircraft") << e.what();
  }
}

TEST(ScenarioGivenAircraft, ControlsAreCheckedAgainstTheGivenModel) {
  // aircraft/navion.toml limits the elevator to +-25 deg.
  const AircraftModelPtr m = load_aircraft(kNavion);
  toml::table t = scenario("");
  t.insert("controls", toml::table{{"elevator_deg", 30.0}});
  try {
    compile_scenario(t, "s.toml", ".", m);
    FAIL() << "expected a ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("elevator"), std::string::npos) << e.what();
  }
  t.insert_or_assign("controls", toml::table{{"elevator_deg", 20.0}});
  EXPECT_NO_THROW(compile_scenario(t, "s.toml", ".", m));
}

}  // namespace
}  // namespace fdmkit
