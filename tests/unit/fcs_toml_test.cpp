// The [fcs] TOML reader: names bound at load (signals, outputs, channels, pilot inputs,
// commands), and each error naming the file, the component and the key.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fdmkit/analysis/prepare.hpp"
#include "fdmkit/io/aircraft_toml.hpp"
#include "fdmkit/io/error.hpp"
#include "fdmkit/io/fcs_toml.hpp"
#include "fdmkit/io/scenario_toml.hpp"
#include "fdmkit/sim/simulation.hpp"
#include "support/bundled_files.hpp"

namespace fdmkit {
namespace {

const AircraftModel& c172() {
  static const AircraftModelPtr m = load_aircraft(testing::source_dir() + "/aircraft/c172.toml");
  return *m;
}

std::shared_ptr<const NativeFcs> parse(const std::string& text) {
  const toml::table t = parse_toml_string(text, "ap.toml");
  TomlSection root(t, "ap.toml", "");
  return parse_fcs(root, c172());
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

constexpr const char* kGood = R"(
[[signal]]
name = "target_deg"
value = 5.0
[[component]]
type = "summer"
name = "err_deg"
inputs = ["target_deg", "-phi_deg"]
[[component]]
type = "pid"
name = "ail_deg"
input = "err_deg"
kp = 0.5
clip_min = -20.0
clip_max = 20.0
output = "aileron_cmd_deg"
[[component]]
type = "summer"
name = "rud_deg"
inputs = ["pilot_rudder_deg"]
output = "rudder_cmd_deg"
)";

TEST(FcsToml, BindsSignalsChannelsPilotInputsAndCommands) {
  const auto f = parse(kGood);
  ASSERT_EQ(f->sources.size(), 1u);
  EXPECT_EQ(f->sources[0].channel, "phi_deg");
  ASSERT_EQ(f->pilot.size(), 1u);
  EXPECT_EQ(f->pilot[0].control, static_cast<int>(Control::Rudder));
  EXPECT_NEAR(f->pilot[0].scale, 180.0 / M_PI, 1e-12);  // rad -> deg
  ASSERT_EQ(f->commands.size(), 2u);
  EXPECT_EQ(f->commands[0].control, static_cast<int>(Control::Aileron));
  EXPECT_NEAR(f->commands[0].scale, M_PI / 180.0, 1e-15);
  EXPECT_EQ(f->system.components.size(), 3u);
  EXPECT_GT(f->system.state_count, 0);  // the pid's memory
}

TEST(FcsToml, TheFcsFliesTheAircraftThroughTheSimulation) {
  // Wings level from 5 deg of bank: the aileron command is 0.5 deg per deg of error, held over
  // the step, and it is what the aircraft flies (the commanded channel of the evaluation).
  const std::string dir = testing::source_dir();
  Scenario s = prepare(load_scenario(dir + "/scenarios/c172_engine_failure.toml"));
  s.aircraft = attach_fcs(s.aircraft, parse(kGood));
  Simulation sim(s);
  const StateLayout& l = s.aircraft->layout;
  ASSERT_GE(l.fcs_signals, 0);
  EXPECT_EQ(l.discrete_names[static_cast<std::size_t>(l.fcs_signals)], "fcs_target_deg");
  sim.run(1.0);
  const Evaluation& ev = sim.evaluation_now();
  const double* sig = sim.state().d.data() + l.fcs_signals;
  const double phi_deg = sig[static_cast<int>(s.aircraft->fcs->sources[0].slot)];
  EXPECT_NEAR(ev.commands[Control::Aileron], std::clamp(0.5 * (5.0 - phi_deg), -20.0, 20.0) * M_PI / 180.0, 1e-12);
}

struct Bad {
  const char* what;
  std::string text;
  const char* expect;
};

TEST(FcsToml, ErrorsNameTheComponentAndTheKey) {
  const std::string g = kGood;
  const Bad cases[] = {
      {"unknown type", "[[component]]\ntype = \"pur_gain\"\nname = \"a\"\ninput = \"phi_deg\"\n", "did you mean 'pure_gain'"},
      {"unknown signal", "[[component]]\ntype = \"pure_gain\"\nname = \"a\"\ninput = \"phi_dge\"\n", "did you mean 'phi_deg'"},
      {"written twice", g + "[[component]]\ntype = \"pure_gain\"\nname = \"b\"\ninput = \"phi_deg\"\noutput = \"aileron_cmd_deg\"\n",
       "already written by component 'ail_deg'"},
      {"writes an input", "[[component]]\ntype = \"pure_gain\"\nname = \"a\"\ninput = \"psi_deg\"\noutput = \"phi_deg\"\n",
       "an input from the simulation"},
      {"zero time constant", "[[component]]\ntype = \"lag_filter\"\nname = \"a\"\ninput = \"phi_deg\"\ntime_constant_s = 0.0\n",
       "time_constant_s"},
      {"bad condition", "[[component]]\ntype = \"switch\"\nname = \"a\"\n[[component.test]]\ncondition = \"phi_deg >> 1\"\nvalue = 1.0\n",
       "unknown comparison '>>'"},
      {"unknown output", "[[component]]\ntype = \"pure_gain\"\nname = \"a\"\ninput = \"phi_deg\"\noutput = \"elevator_cmd_rd\"\n",
       "did you mean 'elevator_cmd_rad'"},
      {"two commands of a channel",
       "[[component]]\ntype = \"pure_gain\"\nname = \"a\"\ninput = \"phi_deg\"\noutput = [\"elevator_cmd_rad\", \"elevator_cmd_deg\"]\n",
       "two commands of the channel elevator_rad"},
  };
  for (const Bad& b : cases) {
    const std::string e = error_of(b.text);
    EXPECT_NE(e.find("ap.toml"), std::string::npos) << b.what << ": " << e;
    EXPECT_NE(e.find(b.expect), std::string::npos) << b.what << ": " << e;
  }
  EXPECT_NE(error_of("[[component]]\ntype = \"pure_gain\"\nname = \"a\"\ninput = \"phi_dge\"\n").find("component 'a'"), std::string::npos);
}

TEST(FcsToml, AScenarioSetsOnlyDeclaredSignals) {
  const toml::table t = parse_toml_string("x = 1.0\nheading_target_dge = 3.0\n", "sc.toml");
  TomlSection set(t, "sc.toml", "fcs.set");
  const auto f = load_fcs_file(testing::source_dir() + "/aircraft/systems/c172_autopilot.toml", c172());
  try {
    apply_fcs_settings(set, f);
    FAIL() << "expected an error";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("not a declared [[signal]]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fdmkit
