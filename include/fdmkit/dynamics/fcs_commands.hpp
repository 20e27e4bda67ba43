#pragma once
// The commands a flight-control system holds over the step (model.fcs): the channels it commands
// replaced in u by their held values, inside the aircraft's control limits. Nothing without an FCS.
#include "fdmkit/dynamics/controls.hpp"
#include "fdmkit/dynamics/state.hpp"
#include "fdmkit/model/aircraft_model.hpp"

namespace fdmkit {

void fcs_commands(const AircraftModel& model, const State& x, Controls& u);

}  // namespace fdmkit
