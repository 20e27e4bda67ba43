#pragma once
// Engine failures injected from the scenario ([[failure]], docs/scenario-format.md): which engine,
// what fails, and when (at a time, or when an output channel crosses a value). The simulation
// checks the triggers after every step and latches the failure in the engine's discrete state.
#include <string>

#include "fdmkit/dynamics/propulsion.hpp"
#include "fdmkit/sim/output_channels.hpp"

namespace fdmkit {

enum class FailureTrigger { AtTime, Above, Below };

struct EngineFailureSpec {
  int engine = 0;
  EngineFailure kind = EngineFailure::EngineOut;
  FailureTrigger trigger = FailureTrigger::AtTime;
  double time = 0.0;       // s (AtTime)
  Channel channel;         // the channel watched (Above / Below), of the scenario's aircraft
  double value = 0.0;      // the channel's value it must rise above / fall below
  std::string channel_name;
};

}  // namespace fdmkit
