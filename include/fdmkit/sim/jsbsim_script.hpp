#pragma once
// A JSBSim run script (<runscript>, JSBSimScript.xsd) flown by fdmkit: the aircraft and its
// initialisation file, the run's start, end and step, and the events, whose conditions and
// settings act on the aircraft's property array between steps as JSBSim's FGScript does: at each
// step's start, before the flight-control system runs. Read by io/jsbsim_script_reader.hpp, flown
// by run/jsbsim_script_run.hpp.
#include <string>
#include <vector>

#include "fdmkit/model/dave_program.hpp"
#include "fdmkit/sim/scenario.hpp"

namespace fdmkit {

// One comparison of a condition: property op (number or property).
struct JsbTest {
  int lhs = -1;                         // slot
  DaveProgram::Op op = DaveProgram::Op::Eq;
  int rhs = -1;                         // slot, or -1: rhs_value
  double rhs_value = 0.0;
  std::string text;                     // as written, for messages
};

struct JsbCondition {
  bool any = false;                     // logic="OR" (default AND)
  std::vector<JsbTest> tests;
  std::vector<JsbCondition> groups;     // nested <condition>s
};

enum class JsbAction { Step, Ramp, Exp };
enum class JsbSetType { Value, Delta, Bool };
// ZeroOnly: a property fdmkit fixes for the run (atmosphere/delta-T): setting it to anything but 0
// stops the run with an error naming the script's line. Trim: simulation/do_simple_trim, the run
// trims (analysis/jsbsim_trim.hpp) with the set's value as the mode. Integrator: one of
// simulation/integrator/* (JsbSet::slot: jsbsim_integrand's number), followed with integrator = jsbsim.
// WindPsi, WindMagnitude: atmosphere/psiw-rad and wind-mag-fps, set with FGWinds' setters
// (SetWindPsi, SetWindspeed: model/jsbsim_wind.hpp), which change the steady wind's NED vector.
enum class JsbTarget { Property, Terminate, Ignored, ZeroOnly, Trim, Integrator, WindPsi, WindMagnitude };

struct JsbSet {
  JsbTarget target = JsbTarget::Property;
  std::string name;
  int slot = -1;
  JsbAction action = JsbAction::Step;
  JsbSetType type = JsbSetType::Value;
  double value = 0.0;
  double tc = 0.0;                      // s, of a ramp or an exponential
  int function = -1;                    // the value is JsbsimModel::script_functions[function]
  std::string where;                    // file:line of the <set>, for run-time errors
};

struct JsbNotify {
  std::string caption;
  int slot = -1;
};

struct JsbEvent {
  std::string name, description;
  int line = 0;
  bool persistent = false, continuous = false;
  JsbCondition condition;
  double delay = 0.0;
  std::vector<JsbSet> sets;
  bool notify = false;
  std::vector<JsbNotify> notify_properties;
};

struct JsbsimScript {
  std::string file, name, description;
  std::string root;
  Scenario scenario;                    // aircraft, environment, initial condition, dt, end
  double start_s = 0.0, end_s = 0.0;
  std::vector<JsbEvent> events;
  std::vector<std::string> notices;     // what was read and not followed
};


}  // namespace fdmkit
