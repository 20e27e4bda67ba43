#pragma once
// Flying a JSBSim script (sim/jsbsim_script.hpp): its events between steps, the CSV of its
// scenario's output with the JSON sidecar.
#include <string>
#include <vector>

#include "fdmkit/run/run.hpp"
#include "fdmkit/sim/jsbsim_script.hpp"

namespace fdmkit {

struct JsbsimRunOptions {
  std::vector<std::string> jsbsim_properties;  // extra CSV columns named by JSBSim properties
  bool quiet = false;                          // no notify output
};

RunSummary run_jsbsim_script(const JsbsimScript& script, const JsbsimRunOptions& options = {});

}  // namespace fdmkit
