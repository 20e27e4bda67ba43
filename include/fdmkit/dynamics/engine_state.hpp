#pragma once
// Engine states (model.layout.engine: spool, rotor speed, reverser ...).
#include "fdmkit/dynamics/derivatives.hpp"

namespace fdmkit {

void settle_engines(const AircraftModel& model, const Environment& env, double t,
                    const Controls& commands, State& x);

void engine_rates(const AircraftModel& model, const State& x, const Controls& commands,
                  const Evaluation& ev, StateDerivative& xdot);

}  // namespace fdmkit
