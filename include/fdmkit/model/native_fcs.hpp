#pragma once
// A flight-control system on an fdmkit aircraft (docs/aircraft-format.md, [fcs]): the component
// library (model/fcs.hpp) plus what connects it to the simulation, bound at load:
//   sources   output channels (phi_deg, alt_msl_m, tas_mps ...) copied into slots each frame,
//             in the channel's own units;
//   pilot     the scenario's controls ([controls] and [[input]] schedules) as pilot_<channel>;
//   commands  slots that command control channels (<channel>_cmd_<unit>), held over the step.
// Its signals and states live in the model's discrete state (layout.fcs_signals, fcs_states).
#include <string>
#include <vector>

#include "fdmkit/model/fcs.hpp"

namespace fdmkit {

struct FcsChannelSource {
  std::string channel;  // an output channel name (sim/output_channels.hpp), resolved per Simulation
  int slot = -1;
};

// u[control] = scale * s[slot] (a command), or s[slot] = scale * u[control] (a pilot input).
struct FcsControlBinding {
  int slot = -1;
  int control = 0;
  double scale = 1.0;
};

struct NativeFcs {
  std::string source_file;
  FcsSystem system;
  std::vector<FcsChannelSource> sources;
  std::vector<FcsControlBinding> pilot;
  std::vector<FcsControlBinding> commands;
};

}  // namespace fdmkit
