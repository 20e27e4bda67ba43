#pragma once
// Reads a JSBSim run script and the aircraft and initialisation file it names (JSBSim's lookup:
// <root>/aircraft/<name>/<name>.xml and <root>/aircraft/<name>/<initialize>.xml) into a
// JsbsimScript fdmkit can fly (sim/jsbsim_script.hpp).
#include <string>

#include "fdmkit/io/jsbsim_initialize.hpp"
#include "fdmkit/sim/jsbsim_script.hpp"

namespace fdmkit {

struct JsbsimScriptOptions {
  std::string root;                // "" = the nearest folder above the script holding aircraft/
  bool allow_unsupported = false;
  std::string out_csv;             // "" = no CSV
  double output_rate_hz = 10.0;
};

JsbsimScript load_jsbsim_script(const std::string& path, const JsbsimScriptOptions& options = {});

}  // namespace fdmkit
