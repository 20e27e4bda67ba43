#pragma once
// JSBSim aircraft configurations (<fdm_config>, JSBSim.xsd) read into fdmkit's model: metrics,
// mass balance, contacts, external reactions, flight-control functions and aerodynamics, with
// the system files they name found as JSBSim finds them (aircraft/<name>/Systems/, then systems/
// under the root). What fdmkit does not handle is an error naming the file, the line and the
// element, unless allowed, when it becomes a notice. docs/jsbsim.md lists what is supported.
#include <string>
#include <vector>

#include "fdmkit/model/aircraft_model.hpp"

namespace fdmkit {

struct JsbsimLoadOptions {
  std::string root;               // JSBSim root (holds aircraft/, engine/, systems/); "" = from the path
  bool allow_unsupported = false; // unsupported elements become notices instead of errors
  // The frame time the flight-control system is prepared for (filter coefficients, delays given in
  // seconds): a script's dt; JSBSim's default rate otherwise. A Simulation must step at it.
  double dt_s = 1.0 / 120.0;
  // A script's own properties: declared with a value, and read (each with where it is read, so a
  // property nothing writes is an error naming the script's line).
  std::vector<std::pair<std::string, double>> declare;
  struct Read { std::string name, file; int line = 0; };
  std::vector<Read> reads;
  // A script's <set> values written as <function>s: each compiled after the flight-control system
  // into a slot of its own (JsbsimModel::script_functions, in this order). offset: the <function>
  // element's byte offset in `file` (pugixml's offset_debug), so errors name its line.
  struct Function { std::string file; std::ptrdiff_t offset = 0; };
  std::vector<Function> functions;
  // An initialisation file's <running> engines: numbers, -1 for every engine (started at load as
  // JSBSim's RunIC starts them).
  std::vector<int> running;
};

struct JsbsimAircraft {
  AircraftModelPtr model;
  std::string root;                  // the root used
  std::vector<std::string> notices;  // what was read but not followed, file:line: why
};

JsbsimAircraft load_jsbsim_aircraft(const std::string& path, const JsbsimLoadOptions& options = {});

// Whether the file is a JSBSim XML document of this root element ("fdm_config", "runscript",
// "initialize"): the first element of the file, read without parsing the rest.
bool is_jsbsim_file(const std::string& path, const char* root_element);

// The JSBSim root above a file: the nearest folder holding aircraft/ (or "" if none).
std::string find_jsbsim_root(const std::string& path);

}  // namespace fdmkit
